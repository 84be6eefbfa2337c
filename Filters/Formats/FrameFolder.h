// SPDX-License-Identifier: BSD-3-Clause
// Recordings kept one pose per file, as Kinect's exporters and the reference toolbox's
// `individual` saves leave them: a folder, or a pattern such as `dir/*.json`, of files named
// `<anything>_<index>.<ext>` in the order of the integer index (frame_2 before frame_10).
// Each file is read by the format its content says (a Kinect frame, a one-pose JSON, a
// one-row table, ...), and the poses are joined into one recording.
#ifndef JitterFrameFolder_h
#define JitterFrameFolder_h

#include "Format.h"
#include "JointTable.h"

#include <memory>
#include <string>
#include <vector>

namespace jitter
{

// Whether reading `path` means reading a frame folder: an existing directory, or a path
// whose file part holds a '*' pattern.
bool IsFrameFolderPath(const std::string& path);

// The frames of `path`, in index order, as full paths. In a directory, files with the
// toolbox's extensions (json, csv, tsv, txt, xlsx, mat) count; a pattern takes what it
// matches. Files whose name has no `_<index>` before its first dot are skipped. Throws
// jitter::Error naming the folder when there is no frame, when frames have different
// extensions, when two have the same index, or when an index is missing between two others.
std::vector<std::string> FrameFiles(const std::string& path);

// Reads and joins the frames of `path`. The metadata is the first frame's for JSON frames
// (a Kinect tick Timestamp giving the "Date recording"), and that of every frame in turn
// for tables, as the toolbox reads them. A joint that some frame lacks is missing there
// (NaN), with a warning. Errors name the frame's file.
JointTable ReadFrameFolder(const std::string& path, const Progress* progress = nullptr);

// Reads and joins the frames `files` (full paths in one folder, in any order; each named
// `<name>_<index>.<ext>`), as ReadFrameFolder() does: what ParaView gives a reader when a
// numbered series of files is opened as one. A single file is read as it is.
JointTable ReadFrameFiles(
  const std::vector<std::string>& files, const Progress* progress = nullptr);

// Whether writing to `path` means writing a frame folder: an existing directory, a path
// ending in '/', or a pattern with one '*' in its file part.
bool IsFrameFolderTarget(const std::string& path);

// Writes one file per pose: `<dir>/pose_<index>.json` for a directory, or the pattern's
// name with the index for its '*' (`out/frame_*.tsv`). JSON frames hold one pose in the
// toolbox's layout; other extensions hold a one-pose recording of that format. The first
// frame carries the metadata. The frames appear together at Commit(), from a temporary
// folder beside them; frames of the same name with higher indices left by an earlier
// write are removed, so that the folder reads back as this recording.
std::unique_ptr<RecordingWriter> OpenFrameFolderWriter(
  const std::string& path, const JointTable& description);

// Makes every NotTracked sample of `table` a missing one (NaN), for users who want
// Kinect's own doubt to count; the toolbox itself keeps such samples.
void TreatNotTrackedAsMissing(JointTable& table);

} // namespace jitter

#endif

// SPDX-License-Identifier: BSD-3-Clause
// A file that appears whole or not at all, for every format's writer.
#ifndef JitterAtomicFile_h
#define JitterAtomicFile_h

#include <memory>
#include <string>
#include <string_view>

namespace jitter
{

// Writes a file without holding its text: into a temporary file beside the target, which
// replaces the target only at Commit(), once flushed to disk. If the object is destroyed
// before Commit(), or anything fails, the temporary is removed and whatever was at the
// target is left untouched. Failures throw jitter::Error naming the path.
class AtomicFile
{
public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Text to append to the file: append to it, then call Wrote(), which writes it out once
  // there is enough of it (formatting straight into the buffer saves a copy per row).
  std::string& Pending();
  void Wrote();
  // Appends text that is already formatted.
  void WriteText(std::string_view text);
  // Replaces bytes already written, from `offset` on: for a format whose first bytes say
  // what follows (a C3D's header), written once the rest is.
  void WriteAt(std::size_t offset, const std::string& bytes);
  void Commit();
  const std::string& Path() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

// Writes text to `path` atomically, as AtomicFile does.
void WriteFileAtomically(const std::string& path, const std::string& content);

} // namespace jitter

#endif

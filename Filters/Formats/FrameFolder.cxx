// SPDX-License-Identifier: BSD-3-Clause
#include "FrameFolder.h"

#include "AtomicFile.h"
#include "FormatRegistry.h"
#include "JitterError.h"
#include "JsonLayout.h"
#include "MetadataValue.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <dirent.h>
#include <glob.h>
#include <limits>
#include <map>
#include <sys/stat.h>
#include <unistd.h>
#include <unordered_map>

namespace jitter
{
namespace
{

constexpr double Missing = std::numeric_limits<double>::quiet_NaN();

bool IsDirectory(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

bool IsRegularFile(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

std::pair<std::string, std::string> SplitPath(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos)
  {
    return { ".", path };
  }
  return { slash == 0 ? "/" : path.substr(0, slash), path.substr(slash + 1) };
}

std::string Join(const std::string& folder, const std::string& name)
{
  return folder.empty() || folder.back() == '/' ? folder + name : folder + "/" + name;
}

std::string ExtensionOf(const std::string& name)
{
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? std::string() : name.substr(dot + 1);
}

// The index in `name_12.ext`: the digits after the last '_' of the part before the first
// dot, as the toolbox takes it; -1 without one.
long long TrailingIndex(const std::string& name)
{
  const std::string stem = name.substr(0, name.find('.'));
  const std::size_t underscore = stem.find_last_of('_');
  if (underscore == std::string::npos || underscore + 1 == stem.size())
  {
    return -1;
  }
  const std::string digits = stem.substr(underscore + 1);
  if (digits.size() > 15 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
  {
    return -1;
  }
  return std::stoll(digits);
}

bool HasPattern(const std::string& path)
{
  return SplitPath(path).second.find('*') != std::string::npos;
}

const std::vector<std::string>& FolderExtensions()
{
  static const std::vector<std::string> extensions = { "json", "csv", "mat", "tsv", "txt", "xlsx" };
  return extensions;
}

// A joined recording, built frame by frame.
class Joiner
{
public:
  explicit Joiner(const std::string& folder)
    : Folder(folder)
  {
    this->Table.Format = "frames";
  }

  void Add(JointTable frame, const std::string& file, bool firstFrame)
  {
    if (frame.Poses() != 1)
    {
      throw Error(file + ": holds " + std::to_string(frame.Poses()) +
                  " poses, but a frame of a folder holds one");
    }
    const double time = frame.Times[0];
    if (!this->Table.Times.empty() && !(time > this->Table.Times.back()))
    {
      throw Error(file + ": " + detail::TimestampOrderProblem(time, this->Table.Times.back()) +
                  " (the frame before is " + this->LastFile + ")");
    }
    if (firstFrame)
    {
      this->Table.LengthUnit = frame.LengthUnit;
      this->Table.TimeUnitStated = frame.TimeUnitStated;
      this->Table.Delimiter = frame.Delimiter;
      this->FrameFormat = frame.Format;
    }
    else if (frame.LengthUnit != this->Table.LengthUnit)
    {
      throw Error(file + ": in " + frame.LengthUnit + ", while the frames before are in " +
                  this->Table.LengthUnit);
    }
    // JSON frames: the first one's metadata (every frame repeats the sensor's); tables: each
    // frame's in turn, later values replacing earlier ones, as a dictionary update does.
    if (firstFrame || frame.Format != "json")
    {
      for (auto& [key, text] : frame.Metadata)
      {
        SetMetadata(this->Table, key, std::move(text));
      }
    }
    for (std::string& warning : frame.Warnings)
    {
      this->Table.Warnings.push_back(std::move(warning));
    }
    const std::size_t before = this->Table.Joints();
    std::vector<std::size_t> slots(frame.Joints());
    for (std::size_t j = 0; j < frame.Joints(); ++j)
    {
      slots[j] = this->Slot(frame.JointNames[j]);
    }
    const std::size_t joints = this->Table.Joints();
    if (joints > before)
    {
      this->Widen(before, joints);
    }
    const bool states = !frame.TrackingStates.empty();
    if (states && !this->HasStates)
    {
      // Frames before without states were tracked as far as anyone knows.
      this->HasStates = true;
      this->Table.TrackingStates.assign(this->Table.Poses() * joints, TrackingState::Tracked);
    }
    const std::size_t row = this->Table.Positions.size();
    this->Table.Positions.resize(row + 3 * joints, Missing);
    if (this->HasStates)
    {
      this->Table.TrackingStates.resize(
        this->Table.Poses() * joints + joints, TrackingState::NotTracked);
    }
    for (std::size_t j = 0; j < frame.Joints(); ++j)
    {
      std::copy_n(
        frame.Positions.data() + 3 * j, 3, this->Table.Positions.data() + row + 3 * slots[j]);
      if (this->HasStates)
      {
        this->Table.TrackingStates[this->Table.Poses() * joints + slots[j]] =
          states ? frame.TrackingStates[j] : TrackingState::Tracked;
      }
    }
    if (frame.Joints() < joints && this->Lacking++ == 0)
    {
      this->FirstLacking = file;
    }
    this->Table.Times.push_back(time);
    this->LastFile = file;
  }

  JointTable Finish()
  {
    if (this->Lacking > 0)
    {
      this->Table.Warnings.push_back(this->Folder + ": " + std::to_string(this->Lacking) +
                                     (this->Lacking == 1 ? " frame lacks" : " frames lack") +
                                     " some joints (the first is " + this->FirstLacking +
                                     "): those samples are missing (NaN)");
    }
    return std::move(this->Table);
  }

private:
  std::string Folder;
  JointTable Table;
  std::string FrameFormat;
  bool HasStates = false;
  std::unordered_map<std::string, std::size_t> Index;
  std::size_t Lacking = 0;
  std::string FirstLacking;
  std::string LastFile;

  std::size_t Slot(const std::string& name)
  {
    const auto known = this->Index.find(name);
    if (known != this->Index.end())
    {
      return known->second;
    }
    const std::size_t slot = this->Table.JointNames.size();
    this->Index.emplace(name, slot);
    this->Table.JointNames.push_back(name);
    return slot;
  }

  // Joints first met now are missing from every frame before.
  void Widen(std::size_t before, std::size_t joints)
  {
    const std::size_t poses = this->Table.Poses();
    if (poses == 0)
    {
      return;
    }
    AddMissingJoints(this->Table, before, joints);
    if (this->Lacking == 0)
    {
      this->FirstLacking = "the first frame";
    }
    this->Lacking += poses;
  }
};

// The frames among `names` (in `folder`), in index order, as full paths; `label` names
// them in messages. Names without an index are skipped, or refused when `everyOne`.
std::vector<std::string> OrderFrames(const std::string& label, const std::string& folder,
  const std::vector<std::string>& names, bool everyOne, const std::string& none)
{
  std::map<long long, std::string> byIndex;
  std::string extension;
  std::string extensionFile;
  for (const std::string& name : names)
  {
    const std::string ext = ExtensionOf(name);
    const long long index = TrailingIndex(name);
    if (index < 0)
    {
      if (everyOne)
      {
        throw Error(Join(folder, name) + ": not a frame of a numbered series: its name has no "
                                         "_<index> before the extension");
      }
      continue; // no `_<index>`: not a frame
    }
    if (extensionFile.empty())
    {
      extension = ext;
      extensionFile = name;
    }
    else if (ext != extension)
    {
      throw Error(label + ": frames with different extensions, " + extensionFile + " and " + name +
                  ": a folder holds the frames of one recording, in one format");
    }
    const auto placed = byIndex.emplace(index, name);
    if (!placed.second)
    {
      const std::string first = std::min(placed.first->second, name);
      const std::string second = std::max(placed.first->second, name);
      throw Error(label + ": " + first + " and " + second + " have the same index (" +
                  std::to_string(index) + ")");
    }
  }
  if (byIndex.empty())
  {
    throw Error(label + ": no frames: no file named <name>_<index>." + none);
  }
  std::vector<std::string> files;
  long long previous = -1;
  for (const auto& [index, name] : byIndex)
  {
    if (previous >= 0 && index != previous + 1)
    {
      throw Error(label + ": the frame of index " + std::to_string(previous + 1) +
                  " is missing (after " + files.back().substr(files.back().find_last_of('/') + 1) +
                  ")");
    }
    files.push_back(Join(folder, name));
    previous = index;
  }
  return files;
}

JointTable JoinFrames(
  const std::string& label, const std::vector<std::string>& ordered, const Progress* progress)
{
  Joiner joined(label);
  for (std::size_t i = 0; i < ordered.size(); ++i)
  {
    joined.Add(ReadJointTableFile(ordered[i]), ordered[i], i == 0);
    if (progress)
    {
      progress->Report(static_cast<double>(i + 1), static_cast<double>(ordered.size()));
    }
  }
  return joined.Finish();
}

} // namespace

bool IsFrameFolderPath(const std::string& path)
{
  return IsDirectory(path) || HasPattern(path);
}

std::vector<std::string> FrameFiles(const std::string& path)
{
  std::string folder;
  std::vector<std::string> names;
  const bool pattern = !IsDirectory(path);
  if (pattern)
  {
    folder = SplitPath(path).first;
    if (!IsDirectory(folder))
    {
      throw Error(path + ": the folder " + folder + " does not exist");
    }
    glob_t found{};
    const int status = ::glob(path.c_str(), 0, nullptr, &found);
    if (status == 0)
    {
      for (std::size_t i = 0; i < found.gl_pathc; ++i)
      {
        names.push_back(SplitPath(found.gl_pathv[i]).second);
      }
    }
    globfree(&found);
    if (status != 0 && status != GLOB_NOMATCH)
    {
      throw Error(path + ": cannot list the files the pattern matches");
    }
  }
  else
  {
    folder = path;
    DIR* directory = ::opendir(path.c_str());
    if (!directory)
    {
      throw Error(path + ": cannot open the folder: " + std::strerror(errno));
    }
    while (const dirent* entry = ::readdir(directory))
    {
      names.emplace_back(entry->d_name);
    }
    ::closedir(directory);
  }
  std::vector<std::string> kept;
  for (const std::string& name : names)
  {
    if (name == "." || name == ".." || !IsRegularFile(Join(folder, name)))
    {
      continue;
    }
    if (!pattern && std::find(FolderExtensions().begin(), FolderExtensions().end(),
                      detail::Lower(ExtensionOf(name))) == FolderExtensions().end())
    {
      continue;
    }
    kept.push_back(name);
  }
  return OrderFrames(path, folder, kept, false,
    pattern ? std::string("<ext> matches the pattern")
            : std::string("json (or csv, tsv, txt, xlsx, mat) in the folder"));
}

JointTable ReadFrameFiles(const std::vector<std::string>& files, const Progress* progress)
{
  if (files.size() == 1)
  {
    return ReadJointTableFile(files.front(), progress);
  }
  std::vector<std::string> names;
  std::string folder;
  for (const std::string& file : files)
  {
    const auto [parent, name] = SplitPath(file);
    if (!folder.empty() && parent != folder)
    {
      throw Error(file + ": the frames of a recording are in one folder, but " + files.front() +
                  " is in another");
    }
    folder = parent;
    names.push_back(name);
  }
  return JoinFrames(
    folder, OrderFrames(folder, folder, names, true, "<ext> among the files"), progress);
}

JointTable ReadFrameFolder(const std::string& path, const Progress* progress)
{
  return JoinFrames(path, FrameFiles(path), progress);
}

bool IsFrameFolderTarget(const std::string& path)
{
  return IsDirectory(path) || (!path.empty() && path.back() == '/') || HasPattern(path);
}

namespace
{

class FrameFolderWriter : public RecordingWriter
{
public:
  FrameFolderWriter(const std::string& path, const JointTable& description)
    : Target(path)
    , Description(description)
  {
    std::string pattern;
    if (HasPattern(path))
    {
      std::tie(this->Folder, pattern) = SplitPath(path);
      const std::size_t star = pattern.find('*');
      if (pattern.find('*', star + 1) != std::string::npos)
      {
        throw Error(path + ": a frame pattern has one '*', where the index goes");
      }
      this->Prefix = pattern.substr(0, star);
      this->Suffix = pattern.substr(star + 1);
      if (this->Prefix.empty() || this->Prefix.back() != '_')
      {
        // The toolbox finds the index after the last '_'.
        this->Prefix += '_';
      }
    }
    else
    {
      this->Folder = path;
      while (this->Folder.size() > 1 && this->Folder.back() == '/')
      {
        this->Folder.pop_back();
      }
      this->Prefix = "pose_";
      this->Suffix = ".json";
    }
    if (this->Suffix.find('.') != 0 || this->Suffix.find('/') != std::string::npos)
    {
      throw Error(path + ": a frame pattern ends with the frames' extension, as in frame_*.json");
    }
    this->Json = detail::Lower(ExtensionOf(this->Suffix)) == "json";
    if (!IsDirectory(this->Folder) && ::mkdir(this->Folder.c_str(), 0777) != 0)
    {
      throw Error(this->Folder + ": cannot create the folder: " + std::strerror(errno));
    }
    this->Staging = Join(this->Folder, ".frames-XXXXXX");
    if (!::mkdtemp(this->Staging.data()))
    {
      const std::string reason = std::strerror(errno);
      this->Staging.clear();
      throw Error(this->Folder + ": cannot write there: " + reason);
    }
    for (const std::string& name : description.JointNames)
    {
      this->QuotedNames.push_back(JsonString(name));
    }
  }

  ~FrameFolderWriter() override { this->RemoveStaging(); }

  void WriteRow(double time, const double* coordinates, std::size_t count) override
  {
    const std::string name = this->Prefix + std::to_string(this->Rows) + this->Suffix;
    const std::string staged = Join(this->Staging, name);
    const std::size_t joints = this->Description.Joints();
    const bool hasStates = this->Description.TrackingStates.size() >= (this->Rows + 1) * joints;
    if (this->Json)
    {
      std::string text = "{";
      if (this->Rows == 0)
      {
        text += detail::JsonMetadataMembers(this->Description);
      }
      std::string pose;
      detail::AppendJsonPose(pose, this->QuotedNames,
        detail::TimeInFileUnit(time, detail::PerSecondOfUnit(this->Description.TimeUnit)),
        coordinates,
        hasStates ? this->Description.TrackingStates.data() + this->Rows * joints : nullptr);
      text.append(pose, 1, std::string::npos);
      WriteFileAtomically(staged, text);
    }
    else
    {
      JointTable frame;
      frame.JointNames = this->Description.JointNames;
      frame.LengthUnit = this->Description.LengthUnit;
      frame.TimeUnit = this->Description.TimeUnit;
      if (this->Rows == 0)
      {
        frame.Metadata = this->Description.Metadata;
      }
      frame.Times.push_back(time);
      frame.Positions.assign(coordinates, coordinates + count);
      WriteJointTableFile(staged, frame);
    }
    this->Names.push_back(name);
    ++this->Rows;
  }

  void AddTrackingStates(const TrackingState* states, std::size_t joints) override
  {
    auto& kept = this->Description.TrackingStates;
    kept.insert(kept.end(), states, states + joints);
  }

  void Commit() override
  {
    for (const std::string& name : this->Names)
    {
      const std::string target = Join(this->Folder, name);
      if (std::rename(Join(this->Staging, name).c_str(), target.c_str()) != 0)
      {
        throw Error(target + ": cannot put the frame in place: " + std::strerror(errno));
      }
    }
    // Frames of an earlier, longer write would read as part of this recording.
    for (std::size_t index = this->Rows;; ++index)
    {
      const std::string stale =
        Join(this->Folder, this->Prefix + std::to_string(index) + this->Suffix);
      if (::unlink(stale.c_str()) != 0)
      {
        break;
      }
    }
    this->Names.clear();
    this->RemoveStaging();
  }

private:
  std::string Target;
  JointTable Description;
  std::string Folder;
  std::string Prefix;
  std::string Suffix;
  bool Json = true;
  std::string Staging;
  std::vector<std::string> QuotedNames;
  std::vector<std::string> Names;
  std::size_t Rows = 0;

  void RemoveStaging()
  {
    if (this->Staging.empty())
    {
      return;
    }
    for (const std::string& name : this->Names)
    {
      ::unlink(Join(this->Staging, name).c_str());
    }
    ::rmdir(this->Staging.c_str());
    this->Staging.clear();
  }
};

} // namespace

std::unique_ptr<RecordingWriter> OpenFrameFolderWriter(
  const std::string& path, const JointTable& description)
{
  return std::make_unique<FrameFolderWriter>(path, description);
}

void TreatNotTrackedAsMissing(JointTable& table)
{
  for (std::size_t i = 0; i < table.TrackingStates.size(); ++i)
  {
    if (table.TrackingStates[i] == TrackingState::NotTracked)
    {
      std::fill_n(table.Positions.data() + 3 * i, 3, Missing);
    }
  }
}

} // namespace jitter

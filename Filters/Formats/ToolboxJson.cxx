// SPDX-License-Identifier: BSD-3-Clause
// The reference toolbox's JSON, which follows the layout of Kinect's own exports:
//   {<metadata keys>, "Poses": [{"Bodies": [{"Joints": [{"JointType": "Head",
//     "Position": {"X": x, "Y": y, "Z": z}}, ...]}], "Timestamp": t}, ...]}
// and one raw Kinect frame, a single pose at the top level:
//   {"FrameID": ..., "Timestamp": <100-ns ticks>, ..., "Bodies": [{"Joints": [...]}]}
// Only the first body counts; a pose without one has every joint missing. A joint's
// TrackingState (Kinect's Tracked, Inferred, NotTracked) is kept. Files may be UTF-8,
// UTF-16 (Kinect writes UTF-16LE without a byte-order mark) or Windows-1252.
// Parsed with simdjson's On-Demand API: the chosen library (Documentation/Performance.md).
#include "Format.h"

#include "AtomicFile.h"
#include "Blocks.h"
#include "JitterError.h"
#include "JsonLayout.h"
#include "MetadataValue.h"
#include "ShortestNumber.h"
#include "TextEncoding.h"
#include "Units.h"

#include <simdjson.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <limits>
#include <unordered_map>

namespace jitter
{
namespace
{

namespace od = simdjson::ondemand;

constexpr double Missing = std::numeric_limits<double>::quiet_NaN();

// Python writes a missing float as the bare word NaN, which JSON lacks: such a file is
// rewritten with null in its place (a missing sample either way), remembering where, so
// that messages still give the places of the file itself.
struct NanRewrite
{
  std::vector<std::size_t> At; // offsets in the rewritten text of each null put in

  std::size_t OriginalOffset(std::size_t offset) const
  {
    return offset -
           static_cast<std::size_t>(
             std::lower_bound(this->At.begin(), this->At.end(), offset) - this->At.begin());
  }
};

bool RewriteNaN(std::string& text, NanRewrite& rewrite)
{
  if (text.find("NaN") == std::string::npos)
  {
    return false;
  }
  std::string out;
  out.reserve(text.size() + text.size() / 64);
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if (inString)
    {
      out += c;
      if (c == '\\' && i + 1 < text.size())
      {
        out += text[++i];
      }
      else if (c == '"')
      {
        inString = false;
      }
      continue;
    }
    if (c == '"')
    {
      inString = true;
    }
    if (c == 'N' && text.compare(i, 3, "NaN") == 0)
    {
      rewrite.At.push_back(out.size());
      out += "null";
      i += 2;
      continue;
    }
    out += c;
  }
  text = std::move(out);
  return true;
}

// What str() of Python's datetime.fromtimestamp(seconds) gives: local time, microseconds
// rounded half to even, shown only when not zero.
std::string PythonLocalDate(double seconds)
{
  double whole = 0.0;
  double fraction = std::modf(seconds, &whole) * 1e6;
  fraction = std::nearbyint(fraction); // the default rounding mode is half to even
  if (fraction >= 1e6)
  {
    fraction -= 1e6;
    whole += 1.0;
  }
  else if (fraction < 0.0)
  {
    fraction += 1e6;
    whole -= 1.0;
  }
  const auto time = static_cast<std::time_t>(whole);
  std::tm local{};
  if (!std::isfinite(seconds) || !localtime_r(&time, &local))
  {
    return std::string();
  }
  char buffer[64];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%d %H:%M:%S", &local);
  std::string text = buffer;
  const long micro = static_cast<long>(fraction);
  if (micro != 0)
  {
    char digits[16];
    std::snprintf(digits, sizeof(digits), ".%06ld", micro);
    text += digits;
  }
  return text;
}

// The toolbox's "Date recording" of a frame's Timestamp: .NET ticks (100 ns since year 1)
// above 2^31, else Unix seconds.
std::string DateOfTimestamp(const MetadataValue& stamp)
{
  if (stamp.Type == MetadataValue::Kind::Int)
  {
    long long ticks = 0;
    const auto parsed =
      std::from_chars(stamp.Integer.data(), stamp.Integer.data() + stamp.Integer.size(), ticks);
    if (parsed.ec != std::errc())
    {
      return std::string();
    }
    if (ticks > 2147483647LL)
    {
      // Python divides the two ints exactly; long double keeps the difference whole.
      const long double unix = static_cast<long double>(ticks - 621355968000000000LL) / 10000000.0L;
      return PythonLocalDate(static_cast<double>(unix));
    }
    return PythonLocalDate(static_cast<double>(ticks));
  }
  if (stamp.Type == MetadataValue::Kind::Float)
  {
    const double value = stamp.Number;
    return PythonLocalDate(
      value > 2147483647.0 ? (value - 621355968000000000.0) / 10000000.0 : value);
  }
  return std::string();
}

TrackingState ParseTrackingState(std::string_view text, bool& known)
{
  known = true;
  if (text == "Tracked" || text == "True" || text == "2")
  {
    return TrackingState::Tracked;
  }
  if (text == "Inferred" || text == "1")
  {
    return TrackingState::Inferred;
  }
  if (text == "NotTracked" || text == "False" || text == "0")
  {
    return TrackingState::NotTracked;
  }
  known = false;
  return TrackingState::NotTracked;
}

class JsonReader
{
public:
  JsonReader(simdjson::padded_string text, const std::string& source, const Progress* progress)
    : Source(source)
    , Reports(progress)
    , Padded(std::move(text))
  {
  }

  JointTable Run()
  {
    this->Table.Format = "json";
    // Only a file with another encoding, or with Python's NaN, is copied on its way in.
    const std::string_view raw(this->Padded.data(), this->Padded.size());
    const bool utf8 = detail::DetectEncoding(raw.substr(0, 1 << 16)) == detail::Encoding::Utf8 &&
                      raw.substr(0, 3) != "\xEF\xBB\xBF";
    const bool nan = raw.find("NaN") != std::string_view::npos;
    if (!utf8 || nan)
    {
      std::string text(raw);
      detail::MakeUtf8(text, this->Source);
      this->Rewritten = RewriteNaN(text, this->Rewrite);
      this->Padded = simdjson::padded_string(text);
    }
    od::document document;
    this->Check(this->Parser.iterate(this->Padded).get(document), nullptr);
    this->Document = &document;
    od::object root;
    this->Check(document.get_object().get(root), "the file is not a JSON object");
    bool sawPoses = false;
    bool sawBodies = false;
    MetadataValue frameStamp;
    for (auto field : root)
    {
      od::raw_json_string rawKey;
      this->Check(field.key().get(rawKey), nullptr);
      const char* const keyStart = rawKey.raw() - 1; // at its opening quote
      std::string_view key;
      this->Check(field.unescaped_key().get(key), nullptr);
      if ((key == "Poses" && sawPoses) || (key == "Bodies" && sawBodies))
      {
        this->Fail(keyStart,
          "a second \"" + std::string(key) + "\" key: the file would hold two recordings");
      }
      if (key == "Poses")
      {
        sawPoses = true;
        od::array poses;
        this->Check(field.value().get_array().get(poses), "\"Poses\" is not an array");
        for (auto pose : poses)
        {
          od::object object;
          this->Check(pose.get_object().get(object), "a pose is not a JSON object");
          this->ReadPose(object, nullptr);
        }
      }
      else if (key == "Bodies")
      {
        // A single pose at the top level, as a Kinect frame is.
        sawBodies = true;
        this->StartPose();
        this->ReadBodies(field.value());
      }
      else
      {
        const std::string place = this->Place(keyStart);
        MetadataValue value = this->ReadValue(field.value());
        if (key == "Timestamp")
        {
          frameStamp = value;
          this->FrameTime = this->TimeOf(value);
        }
        this->DateGivenLast =
          key == "Date recording" || (this->DateGivenLast && key != "Timestamp");
        this->AddMetadata(std::string(key), std::move(value), place);
      }
    }
    if (sawBodies)
    {
      if (sawPoses)
      {
        this->Fail(nullptr, "the file has both \"Poses\" and \"Bodies\": it is neither a "
                            "recording nor a single frame");
      }
      if (frameStamp.Type == MetadataValue::Kind::None)
      {
        this->Fail(nullptr, "the frame has no \"Timestamp\"");
      }
      this->FinishFrame(frameStamp);
    }
    else if (!sawPoses)
    {
      this->Fail(nullptr, "no \"Poses\" key: not a recording in the toolbox's JSON layout (nor a "
                          "Kinect frame, which has \"Bodies\")");
    }
    this->Finish();
    return std::move(this->Table);
  }

private:
  const std::string& Source;
  const Progress* Reports;
  JointTable Table;
  simdjson::padded_string Padded;
  od::parser Parser;
  od::document* Document = nullptr;
  bool Rewritten = false;
  NanRewrite Rewrite;
  std::unordered_map<std::string, std::size_t> JointIndex;
  std::vector<double> Row;           // the pose being read, 3 per joint known so far
  std::vector<TrackingState> States; // its tracking states
  std::vector<char> Seen;            // which joints it gave
  bool AnyState = false;
  bool PoseOpen = false;
  double FrameTime = Missing;
  // Whether "Date recording" came after the last "Timestamp" of a frame: both set the
  // toolbox's date, and the later one stays.
  bool DateGivenLast = false;
  const char* PoseStart = nullptr;    // where the pose being read starts
  bool BodySeen = false;              // whether the pose being read has a body
  std::vector<char> HadBody;          // per pose
  std::vector<std::uint32_t> Given;   // per pose: how many joints it gave
  std::vector<std::size_t> FirstPose; // per joint: the pose it first appears in
  // The first pose that lacked a joint known when it was read, and that joint.
  std::size_t EarlyLacking = std::numeric_limits<std::size_t>::max();
  std::string EarlyLackingJoint;

  [[noreturn]] void Fail(const char* at, const std::string& what)
  {
    throw Error(this->Source + ": " + this->Place(at) + what);
  }

  // "line L, column C: " of `at` in the file's own text, or of where the parser is when
  // `at` is null; empty when neither is known.
  std::string Place(const char* at)
  {
    const char* location = at;
    if (!location && this->Document)
    {
      const char* current = nullptr;
      if (!this->Document->current_location().get(current))
      {
        location = current;
      }
    }
    const char* const begin = this->Padded.data();
    if (!location || location < begin || location > begin + this->Padded.size())
    {
      return {};
    }
    const std::string_view text(begin, this->Padded.size());
    const auto offset = static_cast<std::size_t>(location - begin);
    const std::size_t newline = offset == 0 ? std::string_view::npos : text.rfind('\n', offset - 1);
    const std::size_t start = newline == std::string_view::npos ? 0 : newline + 1;
    const auto line = static_cast<std::size_t>(std::count(
                        text.begin(), text.begin() + static_cast<std::ptrdiff_t>(start), '\n')) +
                      1;
    std::size_t column = 1;
    for (std::size_t i = start; i < offset; ++i)
    {
      // Columns count characters, not the bytes of their UTF-8 form.
      column += (static_cast<unsigned char>(text[i]) & 0xC0) != 0x80;
    }
    // Each null put in for a NaN on the line is one character longer than it.
    column -= (offset - this->Rewrite.OriginalOffset(offset)) -
              (start - this->Rewrite.OriginalOffset(start));
    return "line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
  }

  void Check(simdjson::error_code error, const char* what)
  {
    if (error == simdjson::SUCCESS)
    {
      return;
    }
    std::string message = what ? std::string(what) : std::string("not valid JSON");
    switch (error)
    {
      case simdjson::INCORRECT_TYPE:
        break;
      case simdjson::NUMBER_ERROR:
        message = "a number that cannot be read";
        break;
      case simdjson::INCOMPLETE_ARRAY_OR_OBJECT:
      {
        // Found before any value is read: placed at the end, where the text stops.
        std::size_t end = this->Padded.size();
        while (end > 0 && std::isspace(static_cast<unsigned char>(this->Padded.data()[end - 1])))
        {
          --end;
        }
        this->Fail(
          this->Padded.data() + end, "the file ends inside an object or an array: it is cut short");
      }
      case simdjson::TAPE_ERROR:
        message = "malformed JSON (" + std::string(simdjson::error_message(error)) + ")";
        break;
      case simdjson::UTF8_ERROR:
        message = "broken UTF-8 text";
        break;
      default:
        if (!what)
        {
          message += std::string(" (") + simdjson::error_message(error) + ")";
        }
    }
    this->Fail(nullptr, message);
  }

  MetadataValue ReadValue(od::value value)
  {
    od::json_type type = od::json_type::null;
    this->Check(value.type().get(type), nullptr);
    std::string_view raw;
    if (type == od::json_type::array)
    {
      od::array array;
      this->Check(value.get_array().get(array), nullptr);
      this->Check(array.raw_json().get(raw), nullptr);
    }
    else if (type == od::json_type::object)
    {
      od::object object;
      this->Check(value.get_object().get(object), nullptr);
      this->Check(object.raw_json().get(raw), nullptr);
    }
    else
    {
      raw = value.raw_json_token();
    }
    MetadataValue parsed = ParseJsonValue(raw, this->Source);
    if (this->Rewritten)
    {
      this->RestoreNaN(parsed, raw);
    }
    return parsed;
  }

  // A NaN of the file came back as null; a metadata value keeps it a float.
  void RestoreNaN(MetadataValue& value, std::string_view raw)
  {
    const std::size_t begin = static_cast<std::size_t>(raw.data() - this->Padded.data());
    const std::size_t end = begin + raw.size();
    const auto first = std::lower_bound(this->Rewrite.At.begin(), this->Rewrite.At.end(), begin);
    if (first == this->Rewrite.At.end() || *first >= end)
    {
      return;
    }
    std::string original(raw);
    for (auto at = this->Rewrite.At.rbegin(); at != this->Rewrite.At.rend(); ++at)
    {
      if (*at >= begin && *at < end)
      {
        original.replace(*at - begin, 4, "NaN");
      }
    }
    value = ParseJsonValue(original, this->Source);
  }

  double TimeOf(const MetadataValue& value)
  {
    if (value.Type == MetadataValue::Kind::Int)
    {
      return std::strtod(value.Integer.c_str(), nullptr);
    }
    if (value.Type == MetadataValue::Kind::Float)
    {
      return value.Number;
    }
    this->Fail(nullptr, "the \"Timestamp\" is not a number");
  }

  void AddMetadata(const std::string& key, MetadataValue value, const std::string& place)
  {
    std::string text = MetadataText(value);
    if (IsLengthUnitKey(key))
    {
      const std::string unit =
        CanonicalLengthUnit(value.Type == MetadataValue::Kind::String ? value.Text : text);
      if (unit.empty())
      {
        this->Fail(
          nullptr, "unknown length unit " + detail::Quote(text) + " (expected m, cm or mm)");
      }
      this->Table.LengthUnit = unit;
    }
    if (!SetMetadata(this->Table, key, std::move(text)))
    {
      this->Table.Warnings.push_back(this->Source + ": " + place + "the metadata key " +
                                     detail::Quote(key) +
                                     " appears again; its later value is kept");
    }
  }

  void StartPose()
  {
    const std::size_t joints = this->Table.JointNames.size();
    this->Row.assign(3 * joints, Missing);
    this->States.assign(joints, TrackingState::NotTracked);
    this->Seen.assign(joints, 0);
    this->BodySeen = false;
    this->PoseOpen = true;
  }

  void ReadPose(od::object pose, const char*)
  {
    // Problems of the pose as a whole are placed at its start.
    const char* start = nullptr;
    if (this->Document->current_location().get(start))
    {
      start = nullptr;
    }
    this->StartPose();
    double time = Missing;
    bool hasTime = false;
    bool hasBodies = false;
    for (auto field : pose)
    {
      std::string_view key;
      this->Check(field.unescaped_key().get(key), nullptr);
      if (key == "Timestamp")
      {
        hasTime = true;
        this->Check(
          field.value().get_double().get(time), "the pose's \"Timestamp\" is not a number");
      }
      else if (key == "Bodies")
      {
        hasBodies = true;
        this->ReadBodies(field.value());
      }
    }
    const std::size_t number = this->Table.Times.size();
    if (!hasTime)
    {
      this->Fail(start, "pose " + std::to_string(number) + " has no \"Timestamp\"");
    }
    if (!hasBodies)
    {
      this->Fail(start, "pose " + std::to_string(number) + " has no \"Bodies\"");
    }
    this->PoseStart = start;
    this->EndPose(time);
    if (this->Reports && (number & 1023) == 0)
    {
      const char* at = nullptr;
      if (!this->Document->current_location().get(at))
      {
        this->Reports->Report(
          static_cast<double>(at - this->Padded.data()), static_cast<double>(this->Padded.size()));
      }
    }
  }

  void ReadBodies(od::value bodies)
  {
    od::array array;
    this->Check(bodies.get_array().get(array), "\"Bodies\" is not an array");
    bool first = true;
    for (auto body : array)
    {
      if (!first)
      {
        continue; // the toolbox reads the first body only
      }
      first = false;
      od::object object;
      this->Check(body.get_object().get(object), "a body is not a JSON object");
      bool hasJoints = false;
      for (auto field : object)
      {
        std::string_view key;
        this->Check(field.unescaped_key().get(key), nullptr);
        if (key != "Joints")
        {
          continue;
        }
        hasJoints = true;
        od::array joints;
        this->Check(field.value().get_array().get(joints), "\"Joints\" is not an array");
        for (auto joint : joints)
        {
          od::object jointObject;
          this->Check(joint.get_object().get(jointObject), "a joint is not a JSON object");
          this->ReadJoint(jointObject);
        }
      }
      if (!hasJoints)
      {
        this->Fail(nullptr, "a body has no \"Joints\"");
      }
    }
    this->BodySeen = !first;
  }

  std::size_t JointSlot(std::string_view name)
  {
    auto known = this->JointIndex.find(std::string(name));
    if (known != this->JointIndex.end())
    {
      return known->second;
    }
    // A joint first seen now: it is missing from every pose before.
    const std::size_t index = this->Table.JointNames.size();
    this->JointIndex.emplace(std::string(name), index);
    this->Table.JointNames.emplace_back(name);
    this->Row.resize(3 * (index + 1), Missing);
    this->States.resize(index + 1, TrackingState::NotTracked);
    this->Seen.resize(index + 1, 0);
    this->Widen(index + 1);
    return index;
  }

  void Widen(std::size_t joints)
  {
    const std::size_t poses = this->Table.Times.size();
    this->FirstPose.push_back(poses);
    if (poses == 0)
    {
      return;
    }
    AddMissingJoints(this->Table, joints - 1, joints);
  }

  void ReadJoint(od::object joint)
  {
    // Problems of the joint as a whole are placed at its first key.
    const char* start = nullptr;
    if (this->Document->current_location().get(start))
    {
      start = nullptr;
    }
    std::string_view name;
    bool hasName = false;
    double xyz[3] = { Missing, Missing, Missing };
    bool hasPosition = false;
    std::string state;
    bool hasState = false;
    for (auto field : joint)
    {
      std::string_view key;
      this->Check(field.unescaped_key().get(key), nullptr);
      if (key == "JointType")
      {
        this->Check(field.value().get_string().get(name), "the \"JointType\" is not a string");
        hasName = true;
      }
      else if (key == "Position")
      {
        hasPosition = true;
        od::object position;
        this->Check(field.value().get_object().get(position), "the \"Position\" is not an object");
        for (auto axis : position)
        {
          std::string_view axisKey;
          this->Check(axis.unescaped_key().get(axisKey), nullptr);
          const int a = axisKey == "X" ? 0 : (axisKey == "Y" ? 1 : (axisKey == "Z" ? 2 : -1));
          if (a < 0)
          {
            continue; // W of an orientation-like object, say
          }
          od::value value = axis.value();
          bool isNull = false;
          this->Check(value.is_null().get(isNull), nullptr);
          if (isNull)
          {
            continue; // a missing sample
          }
          double number = 0.0;
          this->Check(value.get_double().get(number),
            "the position's " + std::string(axisKey) + " is not a number or null", true);
          if (!std::isfinite(number))
          {
            this->Fail(nullptr, "the position's " + std::string(axisKey) + " is infinite");
          }
          xyz[a] = number;
        }
      }
      else if (key == "TrackingState")
      {
        hasState = true;
        od::value value = field.value();
        od::json_type type = od::json_type::null;
        this->Check(value.type().get(type), nullptr);
        if (type == od::json_type::string)
        {
          std::string_view text;
          this->Check(value.get_string().get(text), nullptr);
          state = std::string(text);
        }
        else
        {
          state = std::string(value.raw_json_token());
          while (!state.empty() && (state.back() == ' ' || state.back() == '\n' ||
                                     state.back() == '\r' || state.back() == '\t'))
          {
            state.pop_back();
          }
        }
      }
    }
    if (!hasName)
    {
      this->Fail(start, "a joint has no \"JointType\"");
    }
    if (name.empty())
    {
      this->Fail(start, "a joint's \"JointType\" is empty: every joint needs a name");
    }
    if (!hasPosition)
    {
      this->Fail(start, "the joint " + detail::Quote(name) + " has no \"Position\"");
    }
    const std::size_t slot = this->JointSlot(name);
    if (this->Seen[slot])
    {
      this->Fail(start, "the joint " + detail::Quote(name) + " appears twice in pose " +
                          std::to_string(this->Table.Times.size()));
    }
    this->Seen[slot] = 1;
    std::copy_n(xyz, 3, this->Row.data() + 3 * slot);
    if (hasState)
    {
      bool known = false;
      this->States[slot] = ParseTrackingState(state, known);
      if (!known)
      {
        this->Fail(start, "the joint " + detail::Quote(name) + " has the TrackingState " +
                            detail::Quote(state) + " (expected Tracked, Inferred or NotTracked)");
      }
      if (!this->AnyState)
      {
        this->AnyState = true;
        // Joints read before without a state were tracked as far as anyone knows.
        this->Table.TrackingStates.assign(
          this->Table.Times.size() * this->Table.JointNames.size(), TrackingState::Tracked);
      }
    }
    else
    {
      this->States[slot] = TrackingState::Tracked;
    }
  }

  void Check(simdjson::error_code error, const std::string& what, bool)
  {
    this->Check(error, what.c_str());
  }

  void EndPose(double time)
  {
    const std::size_t number = this->Table.Times.size();
    if (!std::isfinite(time))
    {
      this->Fail(this->PoseStart,
        "pose " + std::to_string(number) + ": the timestamp is not a finite number");
    }
    if (number > 0 && !(time > this->Table.Times.back()))
    {
      this->Fail(this->PoseStart, "pose " + std::to_string(number) + ": " +
                                    detail::TimestampOrderProblem(time, this->Table.Times.back()));
    }
    const std::size_t joints = this->Table.JointNames.size();
    const auto given =
      static_cast<std::size_t>(std::count(this->Seen.begin(), this->Seen.end(), 1));
    if (this->BodySeen && given<joints&& this->EarlyLacking> number)
    {
      this->EarlyLacking = number;
      const auto absent = std::find(this->Seen.begin(), this->Seen.end(), 0);
      this->EarlyLackingJoint =
        this->Table.JointNames[static_cast<std::size_t>(absent - this->Seen.begin())];
    }
    this->HadBody.push_back(this->BodySeen);
    this->Given.push_back(static_cast<std::uint32_t>(given));
    this->Table.Times.push_back(time);
    this->Table.Positions.insert(this->Table.Positions.end(), this->Row.begin(), this->Row.end());
    if (this->AnyState)
    {
      for (std::size_t j = 0; j < joints; ++j)
      {
        if (!this->Seen[j])
        {
          this->States[j] = TrackingState::NotTracked;
        }
      }
      this->Table.TrackingStates.insert(
        this->Table.TrackingStates.end(), this->States.begin(), this->States.end());
    }
    this->PoseOpen = false;
  }

  void FinishFrame(const MetadataValue& stamp)
  {
    this->EndPose(this->FrameTime);
    // The toolbox keeps a frame's Timestamp as the recording's date; a date only Kinect's
    // tick counts give (a time in seconds is no date, and stays the pose's time alone).
    const auto entry = std::find_if(this->Table.Metadata.begin(), this->Table.Metadata.end(),
      [](const auto& field) { return field.first == "Timestamp"; });
    const std::string date = stamp.Type == MetadataValue::Kind::Int &&
                                 (stamp.Integer.size() > 10 ||
                                   (stamp.Integer.size() == 10 && stamp.Integer > "2147483647"))
                               ? DateOfTimestamp(stamp)
                               : std::string();
    if (entry == this->Table.Metadata.end())
    {
      return;
    }
    const auto given = std::find_if(this->Table.Metadata.begin(), this->Table.Metadata.end(),
      [](const auto& field) { return field.first == "Date recording"; });
    if (date.empty())
    {
      this->Table.Metadata.erase(entry);
    }
    else if (given == this->Table.Metadata.end())
    {
      *entry = { "Date recording", date };
    }
    else
    {
      // One key of the dictionary, at the place of the first, with the later value.
      this->Table.Warnings.push_back(this->Source + ": the frame gives \"Date recording\" and a "
                                                    "\"Timestamp\" in ticks; the later is kept");
      const auto first = std::min(entry, given);
      first->second = this->DateGivenLast ? given->second : date;
      first->first = "Date recording";
      this->Table.Metadata.erase(std::max(entry, given));
    }
  }

  void Finish()
  {
    if (this->Table.Times.empty())
    {
      this->Fail(nullptr, "the recording has no poses");
    }
    if (this->Table.JointNames.empty())
    {
      this->Fail(nullptr, "no pose has a joint: the recording is empty");
    }
    // The toolbox fills a joint a pose lacks with a missing sample; so does this reader,
    // and it says so.
    const std::size_t joints = this->Table.JointNames.size();
    std::size_t lacking = 0;
    std::size_t withoutBody = 0;
    std::size_t firstLacking = 0;
    std::size_t firstWithoutBody = 0;
    for (std::size_t p = 0; p < this->Table.Times.size(); ++p)
    {
      if (!this->HadBody[p])
      {
        firstWithoutBody = withoutBody++ == 0 ? p : firstWithoutBody;
      }
      else if (this->Given[p] < joints)
      {
        firstLacking = lacking++ == 0 ? p : firstLacking;
      }
    }
    if (lacking > 0)
    {
      std::string joint = this->EarlyLacking == firstLacking ? this->EarlyLackingJoint : "";
      for (std::size_t j = 0; j < joints && joint.empty(); ++j)
      {
        if (this->FirstPose[j] > firstLacking)
        {
          joint = this->Table.JointNames[j];
        }
      }
      this->Table.Warnings.push_back(this->Source + ": " + std::to_string(lacking) +
                                     (lacking == 1 ? " pose lacks" : " poses lack") +
                                     " some joints (the first, pose " +
                                     std::to_string(firstLacking) + ", lacks " +
                                     detail::Quote(joint) + "): those samples are missing (NaN)");
    }
    if (withoutBody > 0)
    {
      this->Table.Warnings.push_back(
        this->Source + ": " + std::to_string(withoutBody) +
        (withoutBody == 1 ? " pose has" : " poses have") + " no body (the first, pose " +
        std::to_string(firstWithoutBody) + "): every joint is missing (NaN) there");
    }
    if (!this->Table.TrackingStates.empty() &&
        this->Table.TrackingStates.size() !=
          this->Table.Times.size() * this->Table.JointNames.size())
    {
      throw Error(this->Source + ": internal error: tracking states do not match the poses");
    }
  }
};

// The whole file, read once into the padded buffer simdjson parses in place.
simdjson::padded_string ReadWhole(FormatInput& input)
{
  if (input.Path().empty())
  {
    return simdjson::padded_string(input.Head());
  }
  simdjson::padded_string bytes;
  if (simdjson::padded_string::load(input.Path()).get(bytes))
  {
    throw Error(input.Name() + ": cannot read: " + std::strerror(errno ? errno : EIO));
  }
  return bytes;
}

bool ClaimsJson(std::string_view head)
{
  // A '{' first, once blanks and the zero bytes of UTF-16 are passed.
  for (std::size_t i = 0; i < head.size(); ++i)
  {
    const auto c = static_cast<unsigned char>(head[i]);
    if (c == 0 || c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == 0xFF || c == 0xFE ||
        c == 0xEF || c == 0xBB || c == 0xBF)
    {
      continue;
    }
    return c == '{';
  }
  return false;
}

JointTable ReadJson(FormatInput& input)
{
  return JsonReader(ReadWhole(input), input.Name(), input.GetProgress()).Run();
}

// Python's repr of a float, which json.dumps writes: the shortest round-trip digits, with
// ".0" after a whole number in positional form.
// `at` has ShortestNumberRoom bytes, and 2 more for the ".0".
char* AppendPythonNumber(char* at, double value)
{
  char* const start = at;
  at = WriteShortest(at, value);
  bool plain = true;
  for (char* c = start; c < at; ++c)
  {
    if (*c == '.' || *c == 'e' || *c == 'n' || *c == 'i')
    {
      plain = false;
      break;
    }
  }
  if (plain)
  {
    *at++ = '.';
    *at++ = '0';
  }
  return at;
}

const char* TrackingStateName(TrackingState state)
{
  switch (state)
  {
    case TrackingState::Tracked:
      return "Tracked";
    case TrackingState::Inferred:
      return "Inferred";
    case TrackingState::NotTracked:
      break;
  }
  return "NotTracked";
}

} // namespace

namespace detail
{

void AppendJsonPose(std::string& out, const std::vector<std::string>& quotedNames, double time,
  const double* coordinates, const TrackingState* states)
{
  const std::size_t joints = quotedNames.size();
  out += "{\"Bodies\": [{\"Joints\": [";
  char buffer[ShortestNumberRoom + 2];
  for (std::size_t j = 0; j < joints; ++j)
  {
    if (j > 0)
    {
      out += ", ";
    }
    out += "{\"JointType\": ";
    out += quotedNames[j];
    out += ", \"Position\": {";
    static const char* axes[3] = { "\"X\": ", ", \"Y\": ", ", \"Z\": " };
    for (int a = 0; a < 3; ++a)
    {
      out += axes[a];
      const double value = coordinates[3 * j + static_cast<std::size_t>(a)];
      if (std::isnan(value))
      {
        out += "null";
      }
      else
      {
        out.append(buffer, AppendPythonNumber(buffer, value));
      }
    }
    out += '}';
    if (states)
    {
      out += ", \"TrackingState\": \"";
      out += TrackingStateName(states[j]);
      out += '"';
    }
    out += '}';
  }
  out += "]}], \"Timestamp\": ";
  out.append(buffer, AppendPythonNumber(buffer, time));
  out += '}';
}

std::string JsonMetadataMembers(const JointTable& description)
{
  std::string out;
  bool unitWritten = false;
  for (const auto& [key, text] : description.Metadata)
  {
    out += JsonString(key);
    out += ": ";
    out += JsonText(MetadataValueOf(text));
    out += ", ";
    unitWritten = unitWritten || IsLengthUnitKey(key);
  }
  if (!unitWritten && description.LengthUnit != "m")
  {
    out += "\"LengthUnit\": " + JsonString(description.LengthUnit) + ", ";
  }
  return out;
}

} // namespace detail

namespace
{

class JsonWriter : public RecordingWriter
{
public:
  JsonWriter(const std::string& path, const JointTable& description)
    : File(path)
    , PerSecond(detail::PerSecondOfUnit(description.TimeUnit))
    , States(description.TrackingStates)
  {
    for (const std::string& name : description.JointNames)
    {
      this->Names.push_back(JsonString(name));
    }
    this->File.Pending() += "{" + detail::JsonMetadataMembers(description) + "\"Poses\": [";
    this->File.Wrote();
  }

  void WriteRow(double time, const double* coordinates, std::size_t) override
  {
    std::string& out = this->File.Pending();
    if (this->Rows > 0)
    {
      out += ", ";
    }
    const std::size_t joints = this->Names.size();
    const TrackingState* states = this->States.size() >= (this->Rows + 1) * joints
                                    ? this->States.data() + this->Rows * joints
                                    : nullptr;
    detail::AppendJsonPose(
      out, this->Names, detail::TimeInFileUnit(time, this->PerSecond), coordinates, states);
    ++this->Rows;
    this->File.Wrote();
  }

  void WriteRows(const double* times, const double* coordinates, std::size_t rows,
    std::size_t stride, std::size_t count) override
  {
    // Blocks of poses formatted apart, perhaps at once, then written in order.
    constexpr std::size_t RowsPerBlock = 2048;
    constexpr std::size_t BlocksPerBatch = 8;
    this->Blocks.resize(BlocksPerBatch);
    const std::size_t joints = this->Names.size();
    (void)count;
    for (std::size_t done = 0; done < rows;)
    {
      const std::size_t batchRows = std::min(rows - done, RowsPerBlock * BlocksPerBatch);
      const std::size_t blocks = (batchRows + RowsPerBlock - 1) / RowsPerBlock;
      const std::size_t base = this->Rows;
      RunBlocks(blocks,
        [&, done](std::size_t b)
        {
          std::string& text = this->Blocks[b];
          text.clear();
          const std::size_t from = done + b * RowsPerBlock;
          const std::size_t to = std::min(done + batchRows, from + RowsPerBlock);
          for (std::size_t r = from; r < to; ++r)
          {
            const std::size_t row = base + (r - done);
            if (row > 0)
            {
              text += ", ";
            }
            const TrackingState* states = this->States.size() >= (row + 1) * joints
                                            ? this->States.data() + row * joints
                                            : nullptr;
            detail::AppendJsonPose(text, this->Names,
              detail::TimeInFileUnit(times[r], this->PerSecond), coordinates + r * stride, states);
          }
        });
      for (std::size_t b = 0; b < blocks; ++b)
      {
        this->File.WriteText(this->Blocks[b]);
      }
      this->Rows += batchRows;
      done += batchRows;
    }
  }

  void AddTrackingStates(const TrackingState* states, std::size_t joints) override
  {
    this->States.insert(this->States.end(), states, states + joints);
  }

  void Commit() override
  {
    this->File.Pending() += "]}";
    this->File.Wrote();
    this->File.Commit();
  }

private:
  AtomicFile File;
  double PerSecond;
  std::vector<TrackingState> States;
  std::vector<std::string> Names;
  std::size_t Rows = 0;
  std::vector<std::string> Blocks;
};

std::unique_ptr<RecordingWriter> OpenJsonWriter(
  const std::string& path, const JointTable& description)
{
  return std::make_unique<JsonWriter>(path, description);
}

} // namespace

const Format& ToolboxJsonFormat()
{
  static const Format format{ "json", "toolbox JSON or Kinect frame", { "json" }, &ClaimsJson,
    &ReadJson, { "json" }, &OpenJsonWriter };
  return format;
}

} // namespace jitter

// SPDX-License-Identifier: BSD-3-Clause
// The toolbox's JSON and Kinect's frames: files laid out as the toolbox's json.dump and
// Kinect's exporter write them, read with values worked out by hand; round trips bit for
// bit; and every kind of malformed file refused with the place named.
#include "Format.h"
#include "FormatRegistry.h"
#include "FrameFolder.h"
#include "JitterError.h"
#include "MetadataValue.h"
#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

namespace
{

using jitter::MetadataValue;
using jitter::TrackingState;

jitter::JointTable ReadText(const std::string& text, const std::string& name = "take.json")
{
  jitter::FormatInput input(text, name);
  return jitter::ToolboxJsonFormat().Read(input);
}

std::string ErrorOf(const std::string& text)
{
  try
  {
    ReadText(text);
  }
  catch (const jitter::Error& error)
  {
    return error.what();
  }
  return "no error";
}

void WriteBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string Utf16LittleEndian(const std::string& ascii)
{
  std::string out;
  for (char c : ascii)
  {
    out += c;
    out += '\0';
  }
  return out;
}

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// What json.dump writes of a toolbox Sequence of 3 poses and 2 joints (to_json(): the
// metadata first, then Poses; each pose Bodies then Timestamp).
const char* const ToolboxFile =
  R"({"name": "take 7", "condition": "English", "processing_steps": [{"processing_type": )"
  R"("re_reference", "reference_joint_label": "SpineMid"}], "Number": 30, "Poses": [)"
  R"({"Bodies": [{"Joints": [{"JointType": "Head", "Position": {"X": 0.160617024, "Y": )"
  R"(0.494735048, "Z": -0.453307693}}, {"JointType": "HandRight", "Position": {"X": 1.5, )"
  R"("Y": 2.0, "Z": -3.25}}]}], "Timestamp": 0.0}, )"
  R"({"Bodies": [{"Joints": [{"JointType": "Head", "Position": {"X": NaN, "Y": null, "Z": )"
  R"(1e-05}}, {"JointType": "HandRight", "Position": {"X": 1, "Y": 2, "Z": 3}}]}], )"
  R"("Timestamp": 0.1}, )"
  R"({"Bodies": [{"Joints": [{"JointType": "HandRight", "Position": {"X": 4.0, "Y": 5.0, )"
  R"("Z": 6.0}}, {"JointType": "Head", "Position": {"X": 7.0, "Y": 8.0, "Z": 9.0}}]}], )"
  R"("Timestamp": 0.2}]})";

TEST(ToolboxJson, ReadsTheToolboxLayout)
{
  const jitter::JointTable table = ReadText(ToolboxFile);
  EXPECT_EQ(table.Format, "json");
  EXPECT_EQ(table.JointNames, (std::vector<std::string>{ "Head", "HandRight" }));
  ASSERT_EQ(table.Poses(), 3u);
  EXPECT_EQ(table.Times, (std::vector<double>{ 0.0, 0.1, 0.2 }));
  EXPECT_EQ(table.Positions[0], 0.160617024);
  EXPECT_EQ(table.Positions[2], -0.453307693);
  EXPECT_EQ(table.Positions[5], -3.25);
  // NaN (Python's missing float) and null are both missing samples.
  EXPECT_TRUE(std::isnan(table.Positions[6]));
  EXPECT_TRUE(std::isnan(table.Positions[7]));
  EXPECT_EQ(table.Positions[8], 1e-05);
  EXPECT_EQ(table.Positions[9], 1.0);
  // A pose may list its joints in another order: each goes to its own column.
  EXPECT_EQ(table.Positions[12], 7.0);
  EXPECT_EQ(table.Positions[15], 4.0);
  // The metadata in file order, as text that reads back to the same values.
  ASSERT_EQ(table.Metadata.size(), 4u);
  EXPECT_EQ(table.Metadata[0], (std::pair<std::string, std::string>{ "name", "take 7" }));
  EXPECT_EQ(table.Metadata[1], (std::pair<std::string, std::string>{ "condition", "English" }));
  EXPECT_EQ(table.Metadata[2].first, "processing_steps");
  EXPECT_EQ(table.Metadata[2].second,
    "[{'processing_type': 're_reference', 'reference_joint_label': 'SpineMid'}]");
  EXPECT_EQ(table.Metadata[3], (std::pair<std::string, std::string>{ "Number", "30" }));
  EXPECT_TRUE(table.TrackingStates.empty());
  EXPECT_TRUE(table.Warnings.empty());
}

// A raw Kinect frame: UTF-16LE without a byte-order mark, ticks of 100 ns, a tracking state
// per joint (the exporters write Tracked, Inferred, NotTracked, or True).
std::string KinectFrame(long long ticks, long long frameId, const std::string& joints)
{
  return Utf16LittleEndian(
    R"({"FrameID":)" + std::to_string(frameId) + R"(,"SensorID":0,"Timestamp":)" +
    std::to_string(ticks) +
    R"(,"ImageWidth":1920,"Floor":{"X":-0.03,"Y":0.99,"Z":-0.005,"W":0},"Bodies":[)"
    R"({"TrackingId":72057594037938664,"IsTracked":"True","Joints":[)" +
    joints + "]}]}");
}

std::string KinectJoint(const std::string& name, const std::string& state, const std::string& x)
{
  return R"({"JointType":")" + name + R"(","TrackingState":)" + state + R"(,"Position":{"X":)" + x +
         R"(,"Y":0.5,"Z":2.25},"Orientation":{"X":0,"Y":0,"Z":0,"W":1}})";
}

class ZoneUtc : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const char* zone = std::getenv("TZ");
    this->Saved = zone ? zone : "";
    this->Had = zone != nullptr;
    ::setenv("TZ", "UTC", 1);
    ::tzset();
  }
  void TearDown() override
  {
    if (this->Had)
    {
      ::setenv("TZ", this->Saved.c_str(), 1);
    }
    else
    {
      ::unsetenv("TZ");
    }
    ::tzset();
  }
  std::string Saved;
  bool Had = false;
};

using KinectFrames = ZoneUtc;

TEST_F(KinectFrames, AFrameIsOnePoseWithItsTrackingStatesAndTheSensorsMetadata)
{
  // 637641867152956553 ticks: (ticks - 621355968000000000) / 1e7 = 1628589915.2956553 s
  // since 1970, 2021-08-10 10:05:15.295655 UTC (microseconds rounded half to even).
  const std::string frame = KinectFrame(637641867152956553LL, 353954732497140001LL,
    KinectJoint("Head", "\"Tracked\"", "0.08329143") + "," +
      KinectJoint("Neck", "\"Inferred\"", "-1.5") + "," +
      KinectJoint("SpineMid", "\"NotTracked\"", "0") + "," + KinectJoint("HandTip", "2", "3"));
  const jitter::JointTable table = ReadText(frame, "frame_0.json");
  ASSERT_EQ(table.Poses(), 1u);
  EXPECT_EQ(table.Times[0], 637641867152956553.0);
  EXPECT_EQ(table.JointNames, (std::vector<std::string>{ "Head", "Neck", "SpineMid", "HandTip" }));
  EXPECT_EQ(table.Positions[0], 0.08329143);
  EXPECT_EQ(table.Positions[3], -1.5);
  EXPECT_EQ(table.Positions[11], 2.25);
  EXPECT_EQ(table.TrackingStates,
    (std::vector<TrackingState>{ TrackingState::Tracked, TrackingState::Inferred,
      TrackingState::NotTracked, TrackingState::Tracked }));
  const std::vector<std::pair<std::string, std::string>> expected = { { "FrameID",
                                                                        "353954732497140001" },
    { "SensorID", "0" }, { "Date recording", "2021-08-10 10:05:15.295655" },
    { "ImageWidth", "1920" }, { "Floor", "{'X': -0.03, 'Y': 0.99, 'Z': -0.005, 'W': 0}" } };
  EXPECT_EQ(table.Metadata, expected);
}

TEST_F(KinectFrames, AFolderIsOneRecordingInIndexOrder)
{
  const jitter_testing::TemporaryFolder folder;
  // Twelve frames 33 ms apart, named without leading zeros: frame_10 comes after frame_9.
  const long long start = 637641867152956553LL;
  for (int i = 0; i < 12; ++i)
  {
    std::string joints = KinectJoint("Head", "\"True\"", std::to_string(i));
    if (i != 4)
    {
      joints += "," + KinectJoint("Neck", i == 7 ? "\"NotTracked\"" : "\"Tracked\"", "0.25");
    }
    WriteBytes(folder.File("frame_" + std::to_string(i) + ".json"),
      KinectFrame(start + 333333LL * i, 1000 + i, joints));
  }
  WriteBytes(folder.File("notes.json"), "{\"not\": \"a frame\"}"); // no index: skipped
  for (const std::string& path : { folder.File(""), folder.File("*.json") })
  {
    const jitter::JointTable table = jitter::ReadJointTableFile(path);
    EXPECT_EQ(table.Format, "frames");
    ASSERT_EQ(table.Poses(), 12u) << path;
    for (int i = 0; i < 12; ++i)
    {
      EXPECT_EQ(
        table.Times[static_cast<std::size_t>(i)], static_cast<double>(start + 333333LL * i));
      EXPECT_EQ(table.Positions[static_cast<std::size_t>(6 * i)], static_cast<double>(i));
    }
    // Frame 4 lacks the neck: missing there, and said.
    EXPECT_TRUE(std::isnan(table.Positions[6 * 4 + 3]));
    ASSERT_EQ(table.Warnings.size(), 1u);
    EXPECT_NE(table.Warnings[0].find("1 frame lacks some joints (the first is "), std::string::npos)
      << table.Warnings[0];
    EXPECT_NE(table.Warnings[0].find("frame_4.json"), std::string::npos);
    EXPECT_EQ(table.TrackingStates[2 * 7 + 1], TrackingState::NotTracked);
    EXPECT_EQ(table.TrackingStates[2 * 4 + 1], TrackingState::NotTracked);
    EXPECT_EQ(table.TrackingStates[2 * 5 + 1], TrackingState::Tracked);
    // The first frame's metadata alone; its ticks give the date.
    EXPECT_EQ(table.Metadata[0], (std::pair<std::string, std::string>{ "FrameID", "1000" }));
    EXPECT_EQ(table.Metadata[2].first, "Date recording");
    // The toolbox's time-unit rule sees 333333 ticks between poses: 100 ns.
    jitter::JointTable seconds = table;
    jitter::ConvertTimes(seconds, "auto", path);
    EXPECT_EQ(seconds.TimeUnit, "100ns");
    EXPECT_EQ(seconds.Times[1], static_cast<double>(start + 333333LL) / 1e7);

    // NotTracked counts as missing only when asked.
    jitter::JointTable doubted = table;
    jitter::TreatNotTrackedAsMissing(doubted);
    EXPECT_TRUE(std::isnan(doubted.Positions[6 * 7 + 3]));
    EXPECT_EQ(doubted.Positions[6 * 6 + 3], 0.25);
  }
}

TEST(FrameFolder, BadFoldersAreRefusedNamingTheFiles)
{
  const std::string frame = R"({"Bodies": [{"Joints": [{"JointType": "A", "Position": {"X": 1, )"
                            R"("Y": 2, "Z": 3}}]}], "Timestamp": )";
  auto errorOf = [](const std::string& path)
  {
    try
    {
      jitter::ReadJointTableFile(path);
    }
    catch (const jitter::Error& error)
    {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  {
    const jitter_testing::TemporaryFolder folder;
    WriteBytes(folder.File("pose_0.json"), frame + "0}");
    WriteBytes(folder.File("pose_1.tsv"), "Timestamp\tA_X\tA_Y\tA_Z\n1\t1\t2\t3\n");
    EXPECT_NE(errorOf(folder.File("")).find("frames with different extensions"), std::string::npos);
  }
  {
    const jitter_testing::TemporaryFolder folder;
    WriteBytes(folder.File("pose_0.json"), frame + "0}");
    WriteBytes(folder.File("take_0.json"), frame + "1}");
    EXPECT_EQ(errorOf(folder.File("")),
      folder.File("") + ": pose_0.json and take_0.json have the same index (0)");
  }
  {
    const jitter_testing::TemporaryFolder folder;
    WriteBytes(folder.File("pose_0.json"), frame + "0}");
    WriteBytes(folder.File("pose_2.json"), frame + "1}");
    EXPECT_EQ(errorOf(folder.File("")),
      folder.File("") + ": the frame of index 1 is missing (after pose_0.json)");
  }
  {
    const jitter_testing::TemporaryFolder folder;
    WriteBytes(folder.File("pose_0.json"), frame + "0}");
    WriteBytes(folder.File("pose_1.json"), frame + "1"); // cut short
    const std::string error = errorOf(folder.File(""));
    EXPECT_EQ(error.rfind(folder.File("pose_1.json") + ": ", 0), 0u) << error;
  }
  {
    const jitter_testing::TemporaryFolder folder;
    WriteBytes(folder.File("pose_0.json"), frame + "5}");
    WriteBytes(folder.File("pose_1.json"), frame + "4}");
    EXPECT_NE(errorOf(folder.File("")).find("(the frame before is " + folder.File("pose_0.json")),
      std::string::npos);
  }
}

TEST(FrameFolder, TablesOfOneRowAreFramesToo)
{
  const jitter_testing::TemporaryFolder folder;
  WriteBytes(folder.File("take_0.tsv"), "name\tP01\nTimestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n");
  WriteBytes(folder.File("take_1.tsv"), "name\tP02\nTimestamp\tA_X\tA_Y\tA_Z\n0.5\t4\t5\t6\n");
  const jitter::JointTable table = jitter::ReadJointTableFile(folder.File(""));
  EXPECT_EQ(table.Times, (std::vector<double>{ 0.0, 0.5 }));
  EXPECT_EQ(table.Positions, (std::vector<double>{ 1, 2, 3, 4, 5, 6 }));
  // Each table's metadata updates the recording's, as a dictionary update does.
  EXPECT_EQ(
    table.Metadata, (std::vector<std::pair<std::string, std::string>>{ { "name", "P02" } }));
}

jitter::JointTable RandomTable(std::size_t poses, std::size_t joints, unsigned seed)
{
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  jitter::JointTable table;
  for (std::size_t j = 0; j < joints; ++j)
  {
    table.JointNames.push_back("Joint \"" + std::to_string(j) + "\" é");
  }
  double time = 0.0;
  for (std::size_t p = 0; p < poses; ++p)
  {
    table.Times.push_back(time);
    time += 1.0 / 120.0;
    for (std::size_t i = 0; i < 3 * joints; ++i)
    {
      table.Positions.push_back(coordinate(random));
    }
  }
  table.Positions[1] = std::numeric_limits<double>::quiet_NaN();
  table.Positions[2] = -0.0;
  table.Positions[4] = 5e-324;
  table.Positions[5] = 1e300;
  table.Metadata = { { "name", "take 1" }, { "Subject", "'30'" }, { "Rate", "120" },
    { "ratio", "0.1" }, { "flags", "[True, None, 1.5, 'x']" }, { "nested", "{'a': {'b': [1]}}" },
    { "processing_steps",
      "[{'processing_type': 'correct_jitter', 'velocity_threshold': 1.0, 'window': 5}]" },
    { "odd", "nan" } };
  return table;
}

TEST(ToolboxJson, RoundTripsBitForBit)
{
  const jitter_testing::TemporaryFolder folder;
  for (std::size_t poses : { 1u, 5000u })
  {
    jitter::JointTable table = RandomTable(poses, 3, 7);
    table.TrackingStates.assign(table.Poses() * table.Joints(), TrackingState::Inferred);
    table.TrackingStates[1] = TrackingState::NotTracked;
    const std::string path = folder.File("take.json");
    jitter::WriteJointTableFile(path, table);
    const jitter::JointTable back = jitter::ReadJointTableFile(path);
    EXPECT_EQ(back.JointNames, table.JointNames);
    ASSERT_EQ(back.Times.size(), table.Times.size());
    for (std::size_t p = 0; p < table.Poses(); ++p)
    {
      ASSERT_TRUE(SameBits(back.Times[p], table.Times[p])) << p;
    }
    ASSERT_EQ(back.Positions.size(), table.Positions.size());
    for (std::size_t i = 0; i < table.Positions.size(); ++i)
    {
      ASSERT_TRUE(SameBits(back.Positions[i], table.Positions[i]) ||
                  (std::isnan(back.Positions[i]) && std::isnan(table.Positions[i])))
        << i;
    }
    EXPECT_EQ(back.Metadata, table.Metadata);
    EXPECT_EQ(back.TrackingStates, table.TrackingStates);
  }
}

TEST(ToolboxJson, WritesTheLayoutPythonWrites)
{
  jitter::JointTable table;
  table.JointNames = { "Head" };
  table.Times = { 0.0, 0.5 };
  table.Positions = { 1.0, 0.1, std::numeric_limits<double>::quiet_NaN(), 2.0, 1e-05, 1e16 };
  table.Metadata = { { "name", "Ω" }, { "processing_steps", "[]" } };
  const jitter_testing::TemporaryFolder folder;
  jitter::WriteJointTableFile(folder.File("t.json"), table);
  std::ifstream in(folder.File("t.json"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // json.dump's separators, floats as repr (1.0, 1e-05, 1e+16), non-ASCII escaped, a
  // missing sample as null.
  EXPECT_EQ(text,
    R"({"name": "\u03a9", "processing_steps": [], "Poses": [{"Bodies": [{"Joints": [{"JointType": )"
    R"("Head", "Position": {"X": 1.0, "Y": 0.1, "Z": null}}]}], "Timestamp": 0.0}, {"Bodies": )"
    R"([{"Joints": [{"JointType": "Head", "Position": {"X": 2.0, "Y": 1e-05, "Z": 1e+16}}]}], )"
    R"("Timestamp": 0.5}]})");
}

TEST(ToolboxJson, MalformedFilesAreRefusedWithTheLineAndColumn)
{
  const std::string head = "{\"Poses\": [\n";
  const std::string pose =
    R"({"Bodies": [{"Joints": [{"JointType": "A", "Position": {"X": 1, "Y": 2, "Z": 3}}]}], )";
  // A pose's own problem is placed at its first key.
  const std::string first = pose + "\"Timestamp\": 0}, ";
  EXPECT_EQ(ErrorOf(head + first + pose + "\"Timestamp\": 0}]}"),
    "take.json: line 2, column " + std::to_string(first.size() + 2) +
      ": pose 1: " + jitter::detail::TimestampOrderProblem(0.0, 0.0));
  // The column counts the file's own text, NaN included.
  const std::string bad =
    R"({"Bodies": [{"Joints": [{"JointType": "A", "Position": {"X": NaN, "Y": "2", "Z": 3}}]}], "Timestamp": 0}]})";
  EXPECT_EQ(ErrorOf(head + bad).substr(0, 30), "take.json: line 2, column 72: ");
  EXPECT_NE(
    ErrorOf(head + bad).find("the position's Y is not a number or null"), std::string::npos);
  EXPECT_NE(ErrorOf(head + pose).find("take.json: line 2"), std::string::npos); // cut short
  EXPECT_EQ(ErrorOf("{\"name\" 1, " + head).substr(0, 24), "take.json: line 1, colum");
  EXPECT_EQ(ErrorOf("{\"name\": 1}"),
    "take.json: no \"Poses\" key: not a recording in the toolbox's JSON layout (nor a Kinect "
    "frame, which has \"Bodies\")");
  EXPECT_NE(
    ErrorOf(
      head +
      R"({"Bodies": [{"Joints": [{"JointType": "A", "Position": {"X": 1, "Y": 2, "Z": 3}}, {"JointType": "A", "Position": {"X": 1, "Y": 2, "Z": 3}}]}], "Timestamp": 0}]})")
      .find("the joint 'A' appears twice in pose 0"),
    std::string::npos);
  EXPECT_NE(
    ErrorOf(
      head +
      R"({"Bodies": [{"Joints": [{"JointType": "", "Position": {"X": 1, "Y": 2, "Z": 3}}]}], "Timestamp": 0}]})")
      .find("line 2, column 26: a joint's \"JointType\" is empty"),
    std::string::npos);
  EXPECT_NE(ErrorOf(head + R"({"Bodies": [], "Timestamp": "zero"}]})")
              .find("\"Timestamp\" is not a number"),
    std::string::npos);
  EXPECT_NE(
    ErrorOf(
      head +
      R"({"Bodies": [{"Joints": [{"JointType": "A", "TrackingState": "Maybe", "Position": {"X": 1, "Y": 2, "Z": 3}}]}], "Timestamp": 0}]})")
      .find("TrackingState 'Maybe' (expected Tracked, Inferred or NotTracked)"),
    std::string::npos);
  EXPECT_NE(
    ErrorOf(
      head +
      R"({"Bodies": [{"Joints": [{"JointType": "A", "Position": {"X": Infinity, "Y": 2, "Z": 3}}]}], "Timestamp": 0}]})")
      .find("take.json: line 2"),
    std::string::npos);
}

// Python's json.load makes a dictionary: a key met again keeps its first place and takes
// the later value. So does the reader, saying where; two recordings in one file are refused.
TEST(ToolboxJson, AKeyMetAgainKeepsItsPlaceAndTheLaterValue)
{
  const std::string poses =
    R"("Poses": [{"Bodies": [{"Joints": [{"JointType": "A", "Position": {"X": 1, "Y": 2, "Z": 3}}]}], "Timestamp": 0}])";
  const jitter::JointTable table =
    ReadText("{\"name\": \"a\", \"Number\": 3,\n \"name\": \"b\", " + poses + "}");
  const std::vector<std::pair<std::string, std::string>> expected = { { "name", "b" },
    { "Number", "3" } };
  EXPECT_EQ(table.Metadata, expected);
  ASSERT_EQ(table.Warnings.size(), 1u);
  EXPECT_EQ(table.Warnings[0].substr(0, 29), "take.json: line 2, column 2: ");
  EXPECT_NE(
    table.Warnings[0].find("the metadata key 'name' appears again; its later value is kept"),
    std::string::npos)
    << table.Warnings[0];

  EXPECT_NE(ErrorOf("{" + poses + ",\n " + poses + "}")
              .find("take.json: line 2, column 2: a second \"Poses\" key"),
    std::string::npos)
    << ErrorOf("{" + poses + ",\n " + poses + "}");
}

TEST_F(KinectFrames, AFramesDateComesFromTheLaterOfItsTimestampAndDateRecording)
{
  // 637641867152956553 ticks are 2021-08-10 10:05:15.295655 UTC.
  const std::string joint = KinectJoint("Head", "\"Tracked\"", "1");
  const std::string stamped = R"("Timestamp":637641867152956553,)";
  const std::string dated = R"("Date recording":"2020-01-01 00:00:00",)";
  const std::string bodies = R"("Bodies":[{"Joints":[)" + joint + "]}]}";
  const jitter::JointTable later = ReadText("{" + stamped + dated + bodies, "frame_0.json");
  const std::vector<std::pair<std::string, std::string>> given = { { "Date recording",
    "2020-01-01 00:00:00" } };
  EXPECT_EQ(later.Metadata, given);
  const jitter::JointTable earlier = ReadText("{" + dated + stamped + bodies, "frame_0.json");
  const std::vector<std::pair<std::string, std::string>> ticks = { { "Date recording",
    "2021-08-10 10:05:15.295655" } };
  EXPECT_EQ(earlier.Metadata, ticks);
  EXPECT_EQ(earlier.Times[0], 637641867152956553.0);
  ASSERT_EQ(earlier.Warnings.size(), 1u);
  EXPECT_NE(earlier.Warnings[0].find("the later is kept"), std::string::npos);
}

TEST(ToolboxJson, JointsAPoseLacksAreMissingAndSaid)
{
  const std::string text =
    R"({"Poses": [)"
    R"({"Bodies": [{"Joints": [{"JointType": "A", "Position": {"X": 1, "Y": 2, "Z": 3}}]}], "Timestamp": 0},)"
    R"({"Bodies": [], "Timestamp": 1},)"
    R"({"Bodies": [{"Joints": [{"JointType": "B", "Position": {"X": 4, "Y": 5, "Z": 6}}]}], "Timestamp": 2}]})";
  const jitter::JointTable table = ReadText(text);
  EXPECT_EQ(table.JointNames, (std::vector<std::string>{ "A", "B" }));
  ASSERT_EQ(table.Positions.size(), 18u);
  EXPECT_EQ(table.Positions[0], 1.0);
  EXPECT_TRUE(std::isnan(table.Positions[3])); // B before it appears
  for (std::size_t i = 6; i < 12; ++i)
  {
    EXPECT_TRUE(std::isnan(table.Positions[i])); // no body
  }
  EXPECT_TRUE(std::isnan(table.Positions[12])); // A after it is gone
  EXPECT_EQ(table.Positions[15], 4.0);
  ASSERT_EQ(table.Warnings.size(), 2u);
  EXPECT_EQ(table.Warnings[0],
    "take.json: 2 poses lack some joints (the first, pose 0, lacks 'B'): those samples are "
    "missing (NaN)");
  EXPECT_EQ(table.Warnings[1],
    "take.json: 1 pose has no body (the first, pose 1): every joint is missing (NaN) there");
}

TEST(FrameFolder, WritesFramesThatReadBackAndLeavesNothingOnFailure)
{
  const jitter_testing::TemporaryFolder folder;
  jitter::JointTable table = RandomTable(30, 2, 3);
  for (const std::string& target :
    { folder.File("out/"), folder.File("pat/take_*.json"), folder.File("tsv/take_*.tsv") })
  {
    if (target.find("pat") != std::string::npos || target.find("tsv") != std::string::npos)
    {
      std::filesystem::create_directory(target.substr(0, target.find_last_of('/')));
    }
    jitter::WriteJointTableFile(target, table);
    const jitter::JointTable back = jitter::ReadJointTableFile(
      target.back() == '/' ? target : target.substr(0, target.find_last_of('/') + 1));
    ASSERT_EQ(back.Poses(), table.Poses()) << target;
    for (std::size_t i = 0; i < table.Positions.size(); ++i)
    {
      ASSERT_TRUE(SameBits(back.Positions[i], table.Positions[i]) ||
                  (std::isnan(back.Positions[i]) && std::isnan(table.Positions[i])))
        << target << " " << i;
    }
    for (std::size_t p = 0; p < table.Poses(); ++p)
    {
      ASSERT_TRUE(SameBits(back.Times[p], table.Times[p])) << target << " " << p;
    }
    EXPECT_EQ(back.Metadata, table.Metadata) << target;
  }
  EXPECT_TRUE(std::filesystem::exists(folder.File("out/pose_29.json")));
  // A shorter recording written over a longer one leaves no stale frame behind.
  jitter::JointTable shorter = table;
  shorter.Times.resize(10);
  shorter.Positions.resize(10 * 6);
  jitter::WriteJointTableFile(folder.File("out/"), shorter);
  EXPECT_EQ(jitter::ReadJointTableFile(folder.File("out/")).Poses(), 10u);
  // A writer dropped before Commit leaves the folder as it was.
  {
    auto writer = jitter::OpenRecordingWriter(folder.File("out/"), table);
    writer->WriteRow(0.0, table.Positions.data(), 6);
  }
  EXPECT_EQ(jitter::ReadJointTableFile(folder.File("out/")).Poses(), 10u);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder.File("out")))
  {
    ++entries;
  }
  EXPECT_EQ(entries, 10u);
}

TEST(MetadataValues, TextReadsAsTheToolboxLiteralEvalReadsIt)
{
  EXPECT_EQ(jitter::MetadataValueOf("30"), MetadataValue::OfInt(30));
  EXPECT_EQ(jitter::MetadataValueOf("-1_000"), MetadataValue::OfInt(-1000));
  EXPECT_EQ(jitter::MetadataValueOf("0x1F").Integer, "31");
  EXPECT_EQ(jitter::MetadataValueOf("1e3"), MetadataValue::OfFloat(1000.0));
  EXPECT_EQ(jitter::MetadataValueOf(".5"), MetadataValue::OfFloat(0.5));
  EXPECT_EQ(jitter::MetadataValueOf("True"), MetadataValue::OfBool(true));
  EXPECT_EQ(jitter::MetadataValueOf("None"), MetadataValue());
  EXPECT_EQ(jitter::MetadataValueOf("'a' \"b\""), MetadataValue::OfString("ab"));
  EXPECT_EQ(jitter::MetadataValueOf("'\\u03a9\\n'"), MetadataValue::OfString("Ω\n"));
  // Not literals: they stay text.
  for (const char* text : { "2021-08-10 10:05:15", "007", "1+2", "Kinect", "[1,", "True2", "" })
  {
    EXPECT_EQ(jitter::MetadataValueOf(text), MetadataValue::OfString(text)) << text;
  }
  const MetadataValue list = jitter::MetadataValueOf("(1, [2.5, 'x'], {'k': None},)");
  ASSERT_EQ(list.Type, MetadataValue::Kind::List);
  EXPECT_EQ(jitter::PythonRepr(list), "[1, [2.5, 'x'], {'k': None}]");
  EXPECT_EQ(jitter::JsonText(list), "[1, [2.5, \"x\"], {\"k\": null}]");
}

TEST(MetadataValues, EveryValueKeepsItselfThroughItsText)
{
  std::vector<MetadataValue> values = { MetadataValue::OfString("30"),
    MetadataValue::OfString("True"), MetadataValue::OfString("it's"),
    MetadataValue::OfString(" padded"), MetadataValue::OfString("line\nbreak"),
    MetadataValue::OfString("nan"), MetadataValue::OfString("plain text"),
    MetadataValue::OfFloat(0.1), MetadataValue::OfFloat(-0.0), MetadataValue::OfFloat(1e16),
    MetadataValue::OfFloat(std::numeric_limits<double>::quiet_NaN()), MetadataValue::OfInt(-7),
    MetadataValue::OfBool(false), MetadataValue() };
  MetadataValue nested;
  nested.Type = MetadataValue::Kind::Dict;
  nested.Fields = { { "a'b", MetadataValue::OfString("\"q\"") }, { "list", MetadataValue() } };
  values.push_back(nested);
  for (const MetadataValue& value : values)
  {
    const std::string text = jitter::MetadataText(value);
    EXPECT_EQ(jitter::MetadataValueOf(text), value) << text;
    EXPECT_EQ(jitter::ParseJsonValue(jitter::JsonText(value), "json"), value) << text;
  }
  EXPECT_EQ(jitter::MetadataText(MetadataValue::OfString("30")), "'30'");
  EXPECT_EQ(jitter::MetadataText(MetadataValue::OfString("plain text")), "plain text");
  EXPECT_EQ(jitter::MetadataText(MetadataValue::OfString("it's")), "it's");
}

} // namespace

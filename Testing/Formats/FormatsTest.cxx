// SPDX-License-Identifier: BSD-3-Clause
// The file formats the reader knows besides wide tables (Qualisys TSV, TRC), the column
// naming variants, and the skeletons drawn between joints.
#include "FormatRegistry.h"
#include "JitterError.h"
#include "Skeleton.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

using jitter::ParseJointTable;

std::string DataFile(const std::string& name)
{
  return std::string(JITTER_DATA_DIR) + "/" + name;
}

std::string ErrorOf(const std::string& text)
{
  try
  {
    ParseJointTable(text, "take");
  }
  catch (const jitter::Error& error)
  {
    return error.what();
  }
  return "";
}

const char* const QtmHeader =
  "NO_OF_FRAMES\t2\nNO_OF_CAMERAS\t4\nNO_OF_MARKERS\t2\nFREQUENCY\t100\n"
  "NO_OF_ANALOG\t0\nDESCRIPTION\t--\nDATA_INCLUDED\t3D\n"
  "MARKER_NAMES\tLASI\tRASI\n";

TEST(QualisysTsv, ReadsTheProjectSample)
{
  const auto table = jitter::ReadJointTableFile(DataFile("sample_recording_qtm.tsv"));
  EXPECT_EQ(table.Format, "qtm");
  EXPECT_EQ(table.LengthUnit, "mm");
  EXPECT_EQ(table.Poses(), 300u);
  EXPECT_EQ(table.JointNames,
    (std::vector<std::string>{ "Head", "Neck", "SpineBase", "HandLeft", "HandRight", "FootLeft" }));
  EXPECT_EQ(table.Times[1], 1.0 / 30.0);
  EXPECT_EQ(table.Positions[0], -0.345);
  EXPECT_TRUE(table.Warnings.empty());
  EXPECT_TRUE(table.Metadata.empty()); // QTM keys are not carried into a wide table
}

TEST(QualisysTsv, FrameTimeRowWithSpaceSeparatedAxes)
{
  const auto table = ParseJointTable(
    std::string(QtmHeader) + "Frame\tTime\tLASI X\tLASI Y\tLASI Z\tRASI X\tRASI Y\tRASI Z\n"
                             "1\t0.00000\t1.5\t2.5\t3.5\t4.5\t5.5\t6.5\n"
                             "2\t0.01000\t1.6\t2.6\t3.6\t4.6\t5.6\t6.6\t\n",
    "take");
  EXPECT_EQ(table.JointNames, (std::vector<std::string>{ "LASI", "RASI" }));
  EXPECT_EQ(table.Times, (std::vector<double>{ 0.0, 0.01 }));
  EXPECT_EQ(table.Positions[11], 6.6);
}

TEST(QualisysTsv, RowsWithoutTimeFollowTheFrequency)
{
  const auto table = ParseJointTable(
    std::string(QtmHeader) + "1.5\t2.5\t3.5\t4.5\t5.5\t6.5\n1.6\t2.6\t3.6\t4.6\t5.6\t6.6\n",
    "take");
  EXPECT_EQ(table.Times, (std::vector<double>{ 0.0, 0.01 }));
  EXPECT_EQ(table.Positions.size(), 12u);
}

TEST(QualisysTsv, TheRowsPresentWinOverNoOfFramesWithAWarning)
{
  const auto table =
    ParseJointTable(std::string(QtmHeader) + "1.5\t2.5\t3.5\t4.5\t5.5\t6.5\n", "take");
  EXPECT_EQ(table.Poses(), 1u);
  ASSERT_EQ(table.Warnings.size(), 1u);
  EXPECT_EQ(
    table.Warnings[0], "take: NO_OF_FRAMES says 2 but the file has 1 data rows; the rows are used");
}

TEST(QualisysTsv, ARepeatedMarkerNamesLineReplacesTheNames)
{
  // Found by fuzzing: the names of two MARKER_NAMES lines used to add up to duplicates.
  const auto table = ParseJointTable(
    "NO_OF_FRAMES\t1\nFREQUENCY\t10\nMARKER_NAMES\tA\nMARKER_NAMES\tA\n1\t2\t3\n", "take");
  EXPECT_EQ(table.JointNames, (std::vector<std::string>{ "A" }));
}

TEST(QualisysTsv, RowsKeepTheLayoutOfTheFirstRow)
{
  // Found by fuzzing: a row with Frame and Time after rows without used to mix the clocks.
  EXPECT_EQ(ErrorOf("NO_OF_FRAMES\t2\nFREQUENCY\t10\nMARKER_NAMES\tA\n1\t2\t3\n7\t0.5\t1\t2\t3\n"),
    "take: line 5: expected 3 cells (3 per marker), found 5");
}

TEST(QualisysTsv, ErrorsNameTheLine)
{
  EXPECT_EQ(ErrorOf(std::string(QtmHeader) + "1.5\t2.5\t3.5\t4.5\t5.5\n"),
    "take: line 9: expected 6 cells (3 per marker), found 5");
  EXPECT_EQ(ErrorOf("NO_OF_FRAMES\t1\nDATA_INCLUDED\t6D\n"),
    "take: line 2: DATA_INCLUDED is '6D'; only 3D marker data can be read");
  EXPECT_EQ(ErrorOf("NO_OF_FRAMES\tmany\n"),
    "take: line 1: NO_OF_FRAMES must be a whole number, found 'many'");
  EXPECT_EQ(ErrorOf("NO_OF_FRAMES\t1\nFREQUENCY\t100\n1\t2\t3\n"),
    "take: line 3: a Qualisys TSV export needs MARKER_NAMES or a 'Frame Time <Marker> X ...' row");
  EXPECT_EQ(
    ErrorOf(std::string(QtmHeader) + "Frame\tTime\tLASI X\tLASI Y\tLASI Z\tRASI X\tRASI Y\tRASI Z\n"
                                     "1\t0\t1\t2\t3\t4\t5\t6\n2\t0\t1\t2\t3\t4\t5\t6\n"),
    "take: line 11: timestamps must increase strictly, but 0 follows 0");
  EXPECT_EQ(ErrorOf(std::string(QtmHeader) +
                    "Frame\tTime\tLASI X\tLASI Y\tLASI Z\tRBSI X\tRBSI Y\tRBSI Z\n"),
    "take: line 9: the marker columns do not match MARKER_NAMES");
}

const char* const TrcHeader = "PathFileType\t4\t(X/Y/Z)\ttake.trc\n"
                              "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
                              "100\t100\t3\t2\tcm\n"
                              "Frame#\tTime\tA\t\t\tB\t\t\n"
                              "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
                              "\n";

TEST(Trc, ReadsTheProjectSampleWithItsDropout)
{
  const auto table = jitter::ReadJointTableFile(DataFile("sample_recording.trc"));
  EXPECT_EQ(table.Format, "trc");
  EXPECT_EQ(table.LengthUnit, "mm");
  EXPECT_EQ(table.Poses(), 300u);
  ASSERT_EQ(table.Joints(), 6u);
  EXPECT_EQ(table.JointNames[5], "FootLeft");
  // FootLeft is not tracked at poses 120 to 124: empty cells, read as NaN.
  for (std::size_t p = 118; p < 127; ++p)
  {
    const bool missing = p >= 120 && p < 125;
    EXPECT_EQ(std::isnan(table.Positions[(p * 6 + 5) * 3]), missing) << "pose " << p;
    EXPECT_FALSE(std::isnan(table.Positions[(p * 6 + 4) * 3])) << "pose " << p;
  }
  EXPECT_TRUE(table.Warnings.empty());
}

TEST(Trc, EmptyCellsAndShortRowsAreMissing)
{
  const auto table =
    ParseJointTable(std::string(TrcHeader) +
                      "1\t0.00\t1\t2\t3\t4\t5\t6\n2\t0.01\t1\t\t3\t4\t5\t6\n3\t0.02\t7\t8\t9\n",
      "take");
  EXPECT_EQ(table.LengthUnit, "cm");
  EXPECT_EQ(table.JointNames, (std::vector<std::string>{ "A", "B" }));
  EXPECT_TRUE(std::isnan(table.Positions[7]));  // pose 1, A, Y
  EXPECT_TRUE(std::isnan(table.Positions[15])); // pose 2, B, X: the row stops early
  EXPECT_EQ(table.Positions[14], 9.0);
  EXPECT_TRUE(table.Warnings.empty());
}

TEST(Trc, NumFramesDisagreementIsAWarning)
{
  const auto table =
    ParseJointTable(std::string(TrcHeader) + "1\t0.00\t1\t2\t3\t4\t5\t6\n", "take");
  ASSERT_EQ(table.Warnings.size(), 1u);
  EXPECT_EQ(
    table.Warnings[0], "take: NumFrames says 3 but the file has 1 data rows; the rows are used");
}

TEST(Trc, ErrorsNameTheLine)
{
  EXPECT_EQ(ErrorOf(std::string(TrcHeader) + "1\t0.00\t1\tx\t3\n"),
    "take: line 7: column 4 (A Y): 'x' is not a number");
  EXPECT_EQ(ErrorOf(std::string(TrcHeader) + "1\t0.00\t1\t2\t3\t4\t5\t6\t7\n"),
    "take: line 7: expected at most 8 cells (Frame#, Time and 3 per marker), found 9");
  EXPECT_EQ(ErrorOf("PathFileType\t4\nDataRate\tUnits\n100\tfeet\n"),
    "take: line 3: unknown Units 'feet' (expected m, cm or mm)");
  EXPECT_EQ(ErrorOf("PathFileType\t4\nDataRate\tUnits\n"),
    "take: line 2: the file ends before the header values");
}

TEST(WideTable, ColumnNamingVariants)
{
  for (const char* header : { "Timestamp\tHead_X\tHead_Y\tHead_Z\n",
         "Timestamp\tHead X\tHead Y\tHead Z\n", "Timestamp\tHead.X\tHead.Y\tHead.Z\n",
         "timestamp\thead_x\thead_y\thead_z\n", "TIMESTAMP\tHead.x\tHead.y\tHead.z\n" })
  {
    const auto table = ParseJointTable(std::string(header) + "0\t1\t2\t3\n", "take");
    ASSERT_EQ(table.Joints(), 1u) << header;
    EXPECT_TRUE(table.JointNames[0] == "Head" || table.JointNames[0] == "head") << header;
    EXPECT_EQ(table.Positions, (std::vector<double>{ 1, 2, 3 })) << header;
  }
}

TEST(Skeleton, KinectV2HasItsTwentyFourBones)
{
  const std::vector<std::string> kinect = { "SpineBase", "SpineMid", "Neck", "Head", "ShoulderLeft",
    "ElbowLeft", "WristLeft", "HandLeft", "ShoulderRight", "ElbowRight", "WristRight", "HandRight",
    "HipLeft", "KneeLeft", "AnkleLeft", "FootLeft", "HipRight", "KneeRight", "AnkleRight",
    "FootRight", "SpineShoulder", "HandTipLeft", "ThumbLeft", "HandTipRight", "ThumbRight" };
  const auto bones = jitter::SkeletonBones(kinect);
  EXPECT_EQ(bones.size(), 24u);
  auto has = [&](std::size_t a, std::size_t b)
  {
    for (const auto& bone : bones)
    {
      if ((bone.first == a && bone.second == b) || (bone.first == b && bone.second == a))
      {
        return true;
      }
    }
    return false;
  };
  EXPECT_TRUE(has(3, 2));  // Head - Neck
  EXPECT_TRUE(has(2, 20)); // Neck - SpineShoulder
  EXPECT_TRUE(has(7, 21)); // HandLeft - HandTipLeft
  EXPECT_TRUE(has(6, 22)); // WristLeft - ThumbLeft
  EXPECT_TRUE(has(0, 16)); // SpineBase - HipRight
  EXPECT_FALSE(has(3, 0)); // Head is not joined to SpineBase directly
}

TEST(Skeleton, ASubsetJoinsEachJointToItsNearestPresentAncestor)
{
  // The joints of the golden recordings.
  const auto bones = jitter::SkeletonBones({ "Head", "Neck", "HandLeft", "HandRight", "FootLeft" });
  const std::vector<std::pair<std::size_t, std::size_t>> expected = { { 1, 0 } };
  // Head's parent Neck is present; Neck, the hands and the foot have no present ancestor
  // (SpineShoulder, SpineMid and SpineBase are absent), so only one bone remains.
  EXPECT_EQ(bones, expected);
  const auto withRoot = jitter::SkeletonBones({ "spine_base", "HEAD", "hand left" });
  // Any letter case and separators; Head and the hand join the root.
  EXPECT_EQ(withRoot, (std::vector<std::pair<std::size_t, std::size_t>>{ { 0, 1 }, { 0, 2 } }));
}

TEST(Skeleton, OtherNamesAreNoKnownSkeleton)
{
  EXPECT_TRUE(jitter::SkeletonBones({ "LASI", "RASI", "LPSI" }).empty());
  EXPECT_TRUE(jitter::SkeletonBones({ "Head", "Neck", "Tail" }).empty());
  EXPECT_TRUE(jitter::SkeletonBones({ "Head" }).empty());
  EXPECT_TRUE(jitter::SkeletonBones({ "Head", "head" }).empty());
}

} // namespace

namespace
{

TEST(WideTable, SemicolonSeparatedAsTheToolboxWritesWhereTheDecimalMarkIsAComma)
{
  const jitter::JointTable table = jitter::ParseJointTable(
    "Subject;anna\nTimestamp;Head_X;Head_Y;Head_Z\n0;1.5;-2;3e-3\n0.1;1.25;2;3\n", "take.csv");
  EXPECT_EQ(table.Delimiter, ';');
  EXPECT_EQ(table.JointNames, (std::vector<std::string>{ "Head" }));
  EXPECT_EQ(table.Times, (std::vector<double>{ 0.0, 0.1 }));
  EXPECT_EQ(table.Positions, (std::vector<double>{ 1.5, -2.0, 0.003, 1.25, 2.0, 3.0 }));
  ASSERT_EQ(table.Metadata.size(), 1u);
  EXPECT_EQ(table.Metadata[0].second, "anna");
}

TEST(WideTable, MetadataWithSeveralValuesKeepsThemAll)
{
  const jitter::JointTable table = jitter::ParseJointTable(
    "Joints\tHead\tHand\nprocessing_steps,[{'a': 1, 'b': 2}]\nDate\t2024-01-02\n"
    "Timestamp\tHead_X\tHead_Y\tHead_Z\n0\t1\t2\t3\n",
    "take.tsv");
  ASSERT_EQ(table.Metadata.size(), 3u);
  EXPECT_EQ(table.Metadata[0], (std::pair<std::string, std::string>{ "Joints", "Head\tHand" }));
  EXPECT_EQ(table.Metadata[1],
    (std::pair<std::string, std::string>{ "processing_steps", "[{'a': 1, 'b': 2}]" }));
  EXPECT_EQ(table.Metadata[2], (std::pair<std::string, std::string>{ "Date", "2024-01-02" }));
  // Written back as read: the values after the key, with the tab the writer puts after it.
  const std::string text = jitter::FormatJointTable(table, '\t');
  EXPECT_EQ(text.rfind("Joints\tHead\tHand\nprocessing_steps\t[{'a': 1, 'b': 2}]\n", 0), 0u)
    << text;
  EXPECT_EQ(jitter::ParseJointTable(text, "again.tsv").Metadata, table.Metadata);
}

TEST(WideTable, RowsBeforeTheHeaderAreNotMetadata)
{
  // A misspelt Timestamp before joint columns, and a data row with no header, are errors at
  // their line, not metadata.
  for (const char* text :
    { "Time\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n", "0\t1\t2\t3\n0.1\t1\t2\t3\n", "Time;A_X;A_Y;A_Z\n" })
  {
    try
    {
      jitter::ParseJointTable(text, "take.tsv");
      ADD_FAILURE() << "parsed " << text;
    }
    catch (const jitter::Error& error)
    {
      EXPECT_EQ(std::string(error.what()).rfind("take.tsv: line 1: expected the header row", 0), 0u)
        << error.what();
    }
  }
}

} // namespace

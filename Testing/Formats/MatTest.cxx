// SPDX-License-Identifier: BSD-3-Clause
// The MAT format against files laid out as the reference toolbox saves them with SciPy's
// savemat, made here with matio's own API or byte by byte, with expectations worked out by
// hand; round trips through the writer; and the malformed files the reader must refuse.
#include "FileContents.h"
#include "FormatRegistry.h"
#include "JitterError.h"
#include "Progress.h"
#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <matio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>
#include <vector>

namespace
{

using jitter_testing::ReadFileBytes;
using jitter_testing::TemporaryFolder;
using jitter_testing::WriteFileBytes;
using Metadata = std::vector<std::pair<std::string, std::string>>;

const double NaN = std::numeric_limits<double>::quiet_NaN();

std::uint64_t Bits(double value)
{
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

double FromBits(std::uint64_t bits)
{
  double value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

// ---------------------------------------------------------------------------------------
// Files made with matio, the way savemat lays out the toolbox's dictionary.

struct VarFree
{
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using Var = std::unique_ptr<matvar_t, VarFree>;

Var DoubleArray(const std::vector<double>& values, bool column = false)
{
  std::size_t dims[2] = { column ? values.size() : 1, column ? 1 : values.size() };
  return Var(Mat_VarCreate(
    nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(values.data()), 0));
}

Var Int64Scalar(std::int64_t value)
{
  std::size_t dims[2] = { 1, 1 };
  return Var(Mat_VarCreate(nullptr, MAT_C_INT64, MAT_T_INT64, 2, dims, &value, 0));
}

Var LogicalScalar(bool value)
{
  std::uint8_t flag = value ? 1 : 0;
  std::size_t dims[2] = { 1, 1 };
  return Var(Mat_VarCreate(nullptr, MAT_C_UINT8, MAT_T_UINT8, 2, dims, &flag, MAT_F_LOGICAL));
}

// savemat's strings: UTF-8, one row of as many characters (not bytes) as the text has.
Var Text(const std::string& text, std::size_t characters)
{
  std::size_t dims[2] = { characters == 0 ? std::size_t(0) : std::size_t(1), characters };
  return Var(
    Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(text.data()), 0));
}

Var Struct(std::vector<std::pair<std::string, Var>> fields, const char* name = nullptr)
{
  std::vector<const char*> names;
  for (const auto& field : fields)
  {
    names.push_back(field.first.c_str());
  }
  names.push_back(nullptr);
  std::size_t dims[2] = { 1, 1 };
  Var out(Mat_VarCreateStruct2(name, 2, dims, names.data()));
  for (std::size_t f = 0; f < fields.size(); ++f)
  {
    Mat_VarSetStructFieldByIndex(out.get(), f, 0, fields[f].second.release());
  }
  return out;
}

Var Cell(std::vector<Var> items)
{
  std::size_t dims[2] = { 1, items.size() };
  Var out(Mat_VarCreate(nullptr, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    Mat_VarSetCell(out.get(), static_cast<int>(i), items[i].release());
  }
  return out;
}

void WriteWithMatio(
  const std::string& path, Var data, bool compressed, const std::vector<Var>& before = {})
{
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_NE(mat, nullptr);
  for (const Var& other : before)
  {
    ASSERT_EQ(Mat_VarWrite(mat, other.get(), MAT_COMPRESSION_NONE), 0);
  }
  ASSERT_EQ(
    Mat_VarWrite(mat, data.get(), compressed ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE), 0);
  ASSERT_EQ(Mat_Close(mat), 0);
}

const std::vector<double> Times = { 0.0, 0.5, 1.25 };
const std::vector<double> HeadX = { 1.0, NaN, -0.0 };
const std::vector<double> HeadY = { 2.0, 3.0, 4.0 };
const std::vector<double> HeadZ = { 5.0, 6.0, 7.5 };
const std::vector<double> HandX = { 1e-300, 2.0, 3.0 };
const std::vector<double> HandY = { 0.1, 0.2, 0.3 };
const std::vector<double> HandZ = { -9.0, 8.0, 7.0 };

// What the toolbox's save_mat makes of a sequence of two joints with metadata, as savemat
// stores it: str as UTF-8 char rows, int as int64, float as double, bool as logical, None
// as NaN, a dict as a 1x1 struct, processing_steps as a cell of 1x1 structs, and Poses as
// a struct of 1xN double rows.
Var ToolboxData(bool columns = false)
{
  std::vector<std::pair<std::string, Var>> steps1;
  steps1.emplace_back("processing_type", Text("re_reference", 12));
  steps1.emplace_back("window", DoubleArray({ NaN }));
  std::vector<std::pair<std::string, Var>> steps2;
  steps2.emplace_back("processing_type", Text("trim", 4));
  steps2.emplace_back("start", DoubleArray({ 0.5 }));
  std::vector<Var> steps;
  steps.push_back(Struct(std::move(steps1)));
  steps.push_back(Struct(std::move(steps2)));

  std::vector<std::pair<std::string, Var>> nested;
  nested.emplace_back("a", Int64Scalar(1));

  std::vector<std::pair<std::string, Var>> poses;
  poses.emplace_back("Timestamp", DoubleArray(Times, columns));
  poses.emplace_back("Head_X", DoubleArray(HeadX, columns));
  poses.emplace_back("Head_Y", DoubleArray(HeadY, columns));
  poses.emplace_back("Head_Z", DoubleArray(HeadZ, columns));
  poses.emplace_back("Hand_X", DoubleArray(HandX, columns));
  poses.emplace_back("Hand_Y", DoubleArray(HandY, columns));
  poses.emplace_back("Hand_Z", DoubleArray(HandZ, columns));

  std::vector<std::pair<std::string, Var>> fields;
  fields.emplace_back("Date recording", Text("2024-01-02 10:11:12", 19));
  fields.emplace_back("Subject", Text("Zo\xC3\xAB \xE2\x9C\x93", 5)); // "Zoë ✓": 5 characters
  fields.emplace_back("Number of poses", Int64Scalar(3));
  fields.emplace_back("Rate", DoubleArray({ 30.0 }));
  fields.emplace_back("Mirrored", LogicalScalar(true));
  fields.emplace_back("Empty", Text("", 0));
  fields.emplace_back("Nested", Struct(std::move(nested)));
  fields.emplace_back("processing_steps", Cell(std::move(steps)));
  fields.emplace_back("Poses", Struct(std::move(poses)));
  return Struct(std::move(fields), "data");
}

const Metadata ToolboxMetadata = { { "Date recording", "2024-01-02 10:11:12" },
  { "Subject", "Zo\xC3\xAB \xE2\x9C\x93" }, { "Number of poses", "3" }, { "Rate", "30.0" },
  { "Mirrored", "True" }, { "Empty", "" }, { "Nested", "{'a': 1}" },
  { "processing_steps",
    "[{'processing_type': 're_reference', 'window': None}, {'processing_type': 'trim', "
    "'start': 0.5}]" } };

void ExpectToolboxTable(const jitter::JointTable& table)
{
  EXPECT_EQ(table.Format, "mat");
  EXPECT_EQ(table.JointNames, (std::vector<std::string>{ "Head", "Hand" }));
  EXPECT_EQ(table.LengthUnit, "m");
  EXPECT_EQ(table.Metadata, ToolboxMetadata);
  EXPECT_TRUE(table.Warnings.empty());
  ASSERT_EQ(table.Times.size(), 3u);
  ASSERT_EQ(table.Positions.size(), 3u * 2 * 3);
  const std::vector<double>* columns[6] = { &HeadX, &HeadY, &HeadZ, &HandX, &HandY, &HandZ };
  for (std::size_t p = 0; p < 3; ++p)
  {
    EXPECT_EQ(Bits(table.Times[p]), Bits(Times[p]));
    for (std::size_t c = 0; c < 6; ++c)
    {
      EXPECT_EQ(Bits(table.Positions[p * 6 + c]), Bits((*columns[c])[p]))
        << "pose " << p << " column " << c;
    }
  }
}

TEST(MatFormat, ReadsTheLayoutSavematWrites)
{
  for (const bool compressed : { false, true })
  {
    const TemporaryFolder folder;
    const std::string path = folder.File("sequence.mat");
    WriteWithMatio(path, ToolboxData(), compressed);
    SCOPED_TRACE(compressed ? "compressed" : "uncompressed");
    ExpectToolboxTable(jitter::ReadJointTableFile(path));
  }
}

TEST(MatFormat, ReadsColumnVectorsAndVariablesBeforeData)
{
  const TemporaryFolder folder;
  const std::string path = folder.File("columns.mat");
  std::vector<Var> before;
  std::size_t dims[2] = { 1, 3 };
  double values[3] = { 1, 2, 3 };
  before.emplace_back(Mat_VarCreate("other", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, values, 0));
  WriteWithMatio(path, ToolboxData(true), false, before);
  ExpectToolboxTable(jitter::ReadJointTableFile(path));
}

// The toolbox's own test_sequence_1.mat, saved on Windows: its ints are int32 (numpy's
// default integer there) and its empty processing_steps a 0x0 double (savemat's []).
TEST(MatFormat, ReadsIntegersOfAnyClassAndAnEmptyList)
{
  const TemporaryFolder folder;
  const std::string path = folder.File("windows.mat");
  std::int32_t three = 3;
  std::size_t scalar[2] = { 1, 1 };
  std::size_t empty[2] = { 0, 0 };
  std::vector<std::pair<std::string, Var>> poses;
  poses.emplace_back("Timestamp", DoubleArray({ 0.0, 0.001 }));
  poses.emplace_back("Head_X", DoubleArray({ 1, 2 }));
  poses.emplace_back("Head_Y", DoubleArray({ 3, 4 }));
  poses.emplace_back("Head_Z", DoubleArray({ 5, 6 }));
  std::vector<std::pair<std::string, Var>> fields;
  fields.emplace_back(
    "Number of poses", Var(Mat_VarCreate(nullptr, MAT_C_INT32, MAT_T_INT32, 2, scalar, &three, 0)));
  fields.emplace_back("processing_steps",
    Var(Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, empty, nullptr, 0)));
  fields.emplace_back("Poses", Struct(std::move(poses)));
  WriteWithMatio(path, Struct(std::move(fields), "data"), false);
  const jitter::JointTable table = jitter::ReadJointTableFile(path);
  EXPECT_EQ(table.Metadata, (Metadata{ { "Number of poses", "3" }, { "processing_steps", "[]" } }));
  EXPECT_EQ(table.Times, (std::vector<double>{ 0.0, 0.001 }));
  EXPECT_EQ(table.Positions, (std::vector<double>{ 1, 3, 5, 2, 4, 6 }));
}

// Points TMPDIR, where the reader and the writer make their private files, at another
// folder while it lives.
class TemporaryFolderOverride
{
public:
  explicit TemporaryFolderOverride(const std::string& folder)
  {
    const char* saved = std::getenv("TMPDIR");
    this->Had = saved != nullptr;
    this->Previous = saved ? saved : "";
    ::setenv("TMPDIR", folder.c_str(), 1);
  }
  ~TemporaryFolderOverride()
  {
    if (this->Had)
    {
      ::setenv("TMPDIR", this->Previous.c_str(), 1);
    }
    else
    {
      ::unsetenv("TMPDIR");
    }
  }
  TemporaryFolderOverride(const TemporaryFolderOverride&) = delete;
  TemporaryFolderOverride& operator=(const TemporaryFolderOverride&) = delete;

private:
  bool Had = false;
  std::string Previous;
};

TEST(MatFormat, ReadsFromMemoryThroughAPrivateFileItRemoves)
{
  const TemporaryFolder folder;
  const std::string path = folder.File("sequence.mat");
  WriteWithMatio(path, ToolboxData(), true);
  const std::string bytes = ReadFileBytes(path);

  const TemporaryFolder temporary;
  const TemporaryFolderOverride elsewhere(temporary.Path);
  ExpectToolboxTable(jitter::ParseJointTable(bytes, "memory.mat"));
  EXPECT_EQ(temporary.Entries(), 0u);
  EXPECT_THROW(
    jitter::ParseJointTable(bytes.substr(0, bytes.size() - 9), "cut.mat"), jitter::Error);
  EXPECT_EQ(temporary.Entries(), 0u);

  // Told to stop, the reading stops, and leaves no file either.
  const jitter::Progress stop([](double) { return false; });
  jitter::FormatInput input(bytes, "memory.mat");
  input.SetProgress(&stop);
  EXPECT_THROW(jitter::MatFormat().Read(input), jitter::Stopped);
  EXPECT_EQ(temporary.Entries(), 0u);
  EXPECT_THROW(jitter::ReadJointTableFile(path, &stop), jitter::Stopped);

  std::vector<double> heard;
  const jitter::Progress listen(
    [&heard](double fraction)
    {
      heard.push_back(fraction);
      return true;
    });
  ExpectToolboxTable(jitter::ReadJointTableFile(path, &listen));
  ASSERT_FALSE(heard.empty());
  EXPECT_TRUE(std::is_sorted(heard.begin(), heard.end()));
  EXPECT_LE(heard.back(), 1.0);
}

// ---------------------------------------------------------------------------------------
// Files built byte by byte, after the MAT-file format's specification: either byte order,
// and the malformed files matio's writer would never make.

class MatBytes
{
public:
  explicit MatBytes(bool big = false)
    : Big(big)
  {
  }

  std::string U32(std::uint32_t value) const
  {
    std::string out(4, '\0');
    for (int i = 0; i < 4; ++i)
    {
      out[static_cast<std::size_t>(this->Big ? 3 - i : i)] = static_cast<char>(value >> (8 * i));
    }
    return out;
  }

  std::string F64(double value) const
  {
    const std::uint64_t bits = Bits(value);
    std::string out(8, '\0');
    for (int i = 0; i < 8; ++i)
    {
      out[static_cast<std::size_t>(this->Big ? 7 - i : i)] = static_cast<char>(bits >> (8 * i));
    }
    return out;
  }

  // A data element: its tag, its bytes, padding to 8 (`declared` overrides the count).
  std::string Element(std::uint32_t type, const std::string& body, std::int64_t declared = -1) const
  {
    std::string out = this->U32(type) +
                      this->U32(declared < 0 ? static_cast<std::uint32_t>(body.size())
                                             : static_cast<std::uint32_t>(declared)) +
                      body;
    return out + std::string((8 - out.size() % 8) % 8, '\0');
  }

  // A small data element: type and count in one word, then up to 4 bytes.
  std::string Small(std::uint32_t type, const std::string& body) const
  {
    return this->U32(static_cast<std::uint32_t>(body.size()) << 16 | type) + body +
           std::string(4 - body.size(), '\0');
  }

  std::string Array(std::uint32_t type, const std::vector<std::uint32_t>& dims,
    const std::string& name, const std::string& parts, std::uint32_t flags = 0) const
  {
    std::string dimBytes;
    for (const std::uint32_t d : dims)
    {
      dimBytes += this->U32(d);
    }
    return this->Element(MAT_T_MATRIX,
      this->Element(MAT_T_UINT32, this->U32(type | flags) + this->U32(0)) +
        this->Element(MAT_T_INT32, dimBytes) + this->Element(MAT_T_INT8, name) + parts);
  }

  std::string Doubles(const std::vector<double>& values, std::int64_t declared = -1) const
  {
    std::string body;
    for (const double v : values)
    {
      body += this->F64(v);
    }
    return this->Element(MAT_T_DOUBLE, body, declared);
  }

  std::string Row(const std::vector<double>& values, const std::string& name = "") const
  {
    return this->Array(
      MAT_C_DOUBLE, { 1, static_cast<std::uint32_t>(values.size()) }, name, this->Doubles(values));
  }

  std::string Chars(const std::string& ascii) const
  {
    std::string units;
    for (const char c : ascii)
    {
      units += this->Big ? std::string{ '\0', c } : std::string{ c, '\0' };
    }
    return this->Array(MAT_C_CHAR, { 1, static_cast<std::uint32_t>(ascii.size()) }, "",
      this->Element(MAT_T_UINT16, units));
  }

  std::string Struct(const std::vector<std::pair<std::string, std::string>>& fields,
    const std::string& name = "") const
  {
    std::size_t length = 1;
    for (const auto& field : fields)
    {
      length = std::max(length, field.first.size() + 1);
    }
    std::string names;
    std::string values;
    for (const auto& field : fields)
    {
      names += field.first + std::string(length - field.first.size(), '\0');
      values += field.second;
    }
    return this->Array(MAT_C_STRUCT, { 1, 1 }, name,
      this->Small(MAT_T_INT32, this->U32(static_cast<std::uint32_t>(length))) +
        this->Element(MAT_T_INT8, names) + values);
  }

  std::string Header() const
  {
    std::string text = "MATLAB 5.0 MAT-file, Platform: test, Created by: hand";
    text.resize(116, ' ');
    text += std::string(8, '\0');
    text += this->Big ? std::string("\x01\x00", 2) + "MI" : std::string("\x00\x01", 2) + "IM";
    return text;
  }

  std::string File(const std::string& variables) const { return this->Header() + variables; }

  // The toolbox's layout with one joint, whose Poses fields are given.
  std::string Sequence(const std::vector<std::pair<std::string, std::string>>& poses,
    const std::vector<std::pair<std::string, std::string>>& metadata = {}) const
  {
    std::vector<std::pair<std::string, std::string>> fields = metadata;
    fields.emplace_back("Poses", this->Struct(poses));
    return this->File(this->Struct(fields, "data"));
  }

  std::vector<std::pair<std::string, std::string>> Poses(const std::vector<double>& times,
    const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z) const
  {
    return { { "Timestamp", this->Row(times) }, { "Head_X", this->Row(x) },
      { "Head_Y", this->Row(y) }, { "Head_Z", this->Row(z) } };
  }

  bool Big;
};

TEST(MatFormat, ReadsEitherByteOrderBuiltByHand)
{
  for (const bool big : { false, true })
  {
    const MatBytes mat(big);
    const std::string bytes =
      mat.Sequence(mat.Poses({ 0.0, 0.04 }, { 1.5, -2.0 }, { NaN, 3.0 }, { 1e300, -0.0 }),
        { { "Subject", mat.Chars("anna") }, { "Units", mat.Chars("mm") } });
    SCOPED_TRACE(big ? "big-endian" : "little-endian");
    const jitter::JointTable table = jitter::ParseJointTable(bytes, "hand.mat");
    EXPECT_EQ(table.Format, "mat");
    EXPECT_EQ(table.JointNames, std::vector<std::string>{ "Head" });
    EXPECT_EQ(table.Metadata, (Metadata{ { "Subject", "anna" }, { "Units", "mm" } }));
    EXPECT_EQ(table.LengthUnit, "mm");
    EXPECT_EQ(table.Times, (std::vector<double>{ 0.0, 0.04 }));
    ASSERT_EQ(table.Positions.size(), 6u);
    EXPECT_EQ(table.Positions[0], 1.5);
    EXPECT_EQ(table.Positions[3], -2.0);
    EXPECT_TRUE(std::isnan(table.Positions[1]));
    EXPECT_EQ(table.Positions[2], 1e300);
    EXPECT_EQ(Bits(table.Positions[5]), Bits(-0.0));
  }
}

TEST(MatFormat, ClaimsLevel5HeadersOnly)
{
  const MatBytes little(false);
  const MatBytes big(true);
  const std::string file = little.Sequence(little.Poses({ 0 }, { 1 }, { 2 }, { 3 }));
  EXPECT_STREQ(jitter::FormatOfContent(file)->Name, "mat");
  EXPECT_STREQ(
    jitter::FormatOfContent(big.Sequence(big.Poses({ 0 }, { 1 }, { 2 }, { 3 })))->Name, "mat");
  std::string version2 = file;
  version2[125] = '\x02';
  EXPECT_NE(jitter::FormatOfContent(version2), &jitter::MatFormat());
  std::string noEndian = file;
  noEndian[126] = 'X';
  EXPECT_NE(jitter::FormatOfContent(noEndian), &jitter::MatFormat());
  EXPECT_NE(jitter::FormatOfContent("MATLAB is great\tx\n"), &jitter::MatFormat());
  EXPECT_EQ(jitter::FormatForWriting("out.MAT").Name, std::string("mat"));
}

// The message of the error reading `bytes` as `name` throws.
std::string ReadError(const std::string& bytes, const std::string& name = "bad.mat")
{
  try
  {
    jitter::ParseJointTable(bytes, name);
  }
  catch (const jitter::Error& error)
  {
    return error.what();
  }
  return "no error";
}

#define EXPECT_STARTS(text, start)                                                                 \
  EXPECT_EQ(std::string(text).substr(0, std::string(start).size()), start)

TEST(MatFormat, RefusesMalformedFilesNamingTheFileAndTheVariable)
{
  const MatBytes mat;
  const auto good = mat.Poses({ 0, 1, 2 }, { 1, 2, 3 }, { 4, 5, 6 }, { 7, 8, 9 });

  auto shortY = good;
  shortY[2].second = mat.Row({ 4, 5 });
  EXPECT_EQ(ReadError(mat.Sequence(shortY)),
    "bad.mat: variable data.Poses.Head_Y: 2 values, Timestamp has 3");

  auto matrix = good;
  matrix[1].second = mat.Array(MAT_C_DOUBLE, { 3, 2 }, "", mat.Doubles({ 1, 2, 3, 4, 5, 6 }));
  EXPECT_EQ(ReadError(mat.Sequence(matrix)),
    "bad.mat: variable data.Poses.Head_X: a 3x2 double array: a matrix, not a vector");

  auto text = good;
  text[3].second = mat.Chars("abc");
  EXPECT_EQ(ReadError(mat.Sequence(text)),
    "bad.mat: variable data.Poses.Head_Z: a 1x3 char array, not numbers");

  auto decreasing = good;
  decreasing[0].second = mat.Row({ 0, 2, 1 });
  EXPECT_EQ(ReadError(mat.Sequence(decreasing)),
    "bad.mat: variable data.Poses.Timestamp: value 3: timestamps must increase strictly, but 1 "
    "follows 2");

  auto infinite = good;
  infinite[1].second = mat.Row({ 1, HUGE_VAL, 3 });
  EXPECT_EQ(
    ReadError(mat.Sequence(infinite)), "bad.mat: variable data.Poses.Head_X: value 2 is infinite");

  auto noY = good;
  noY.erase(noY.begin() + 2);
  EXPECT_EQ(ReadError(mat.Sequence(noY)),
    "bad.mat: variable data.Poses: joint 'Head' has no Y field (Head_Y)");

  auto complex = good;
  complex[2].second = mat.Array(
    MAT_C_DOUBLE, { 1, 3 }, "", mat.Doubles({ 4, 5, 6 }) + mat.Doubles({ 0, 1, 0 }), MAT_F_COMPLEX);
  EXPECT_EQ(ReadError(mat.Sequence(complex)),
    "bad.mat: variable data.Poses.Head_Y: a 1x3 double array of complex numbers");

  auto noTime = good;
  noTime.erase(noTime.begin());
  EXPECT_EQ(ReadError(mat.Sequence(noTime)), "bad.mat: variable data.Poses: no Timestamp field");

  EXPECT_EQ(ReadError(mat.File(mat.Struct({ { "Subject", mat.Chars("anna") } }, "data"))),
    "bad.mat: variable data: no field Poses (the struct of the Timestamp and joint coordinate "
    "vectors)");

  EXPECT_EQ(ReadError(mat.File(mat.Row({ 1, 2 }, "data"))),
    "bad.mat: variable data: a double array, not the struct of the toolbox's layout (metadata "
    "fields and Poses)");

  EXPECT_EQ(ReadError(mat.File(mat.Row({ 1, 2 }, "x") + mat.Row({ 3 }, "y"))),
    "bad.mat: no variable 'data' (the reference toolbox keeps a recording in one struct "
    "variable named data); the file holds: x, y");

  EXPECT_EQ(ReadError(mat.File(mat.Struct({ { "Poses", mat.Row({ 1 }) } }, "data"))),
    "bad.mat: variable data.Poses: a double array, not a struct of the Timestamp and joint "
    "coordinate vectors");

  // Cut anywhere, the file is truncated, inside the variable that was being read.
  const std::string whole = mat.Sequence(good);
  EXPECT_EQ(ReadError(whole.substr(0, whole.size() - 30)),
    "bad.mat: variable data.Poses.Head_Z: the file ends inside it: it is truncated");
  EXPECT_EQ(ReadError(whole.substr(0, 140)),
    "bad.mat: variable at byte 128: the file ends inside it: it is truncated");
  EXPECT_EQ(ReadError(whole.substr(0, 100)),
    "bad.mat: the MAT-file ends inside its 128-byte header (100 bytes): it is truncated");

  std::string hdf = whole;
  hdf.replace(0, 19, "MATLAB 7.3 MAT-file");
  EXPECT_STARTS(ReadError(hdf), "bad.mat: a MATLAB 7.3 MAT-file (HDF5): only level 5");
  jitter::FormatInput notMat("a table\n", "text.mat");
  try
  {
    jitter::MatFormat().Read(notMat);
    ADD_FAILURE() << "read";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_EQ(std::string(error.what()),
      "text.mat: not a MAT-file: it does not start with 'MATLAB 5.0 MAT-file'");
  }
}

TEST(MatFormat, RefusesCorruptOrCutCompressedData)
{
  const TemporaryFolder folder;
  const std::string path = folder.File("z.mat");
  WriteWithMatio(path, ToolboxData(), true);
  const std::string bytes = ReadFileBytes(path);
  // A bit flipped anywhere in the zlib stream: a malformed array, a stream zlib cannot
  // inflate, or one whose checksum does not match; never a table with other numbers.
  std::size_t refused = 0;
  for (std::size_t i = 136; i < bytes.size(); ++i)
  {
    std::string flipped = bytes;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x10);
    try
    {
      ExpectToolboxTable(jitter::ParseJointTable(flipped, "z.mat")); // only an unused bit
    }
    catch (const jitter::Error& error)
    {
      EXPECT_STARTS(error.what(), "z.mat: variable ");
      ++refused;
    }
  }
  EXPECT_GT(refused, (bytes.size() - 136) * 9 / 10);

  EXPECT_EQ(ReadError(bytes.substr(0, bytes.size() - 2), "z.mat"),
    "z.mat: variable data: the file ends inside it: it is truncated");
  EXPECT_STARTS(ReadError(bytes.substr(0, 300), "z.mat"), "z.mat: variable data");
  EXPECT_NE(ReadError(bytes.substr(0, 300), "z.mat").find("truncated"), std::string::npos);
}

// Runs `read` in a child process whose address space is capped, so that an allocation of
// what a header claims would fail it; gives the message of the jitter::Error it ended with.
std::string ReadWithCappedMemory(const std::string& bytes)
{
  int pipes[2];
  if (::pipe(pipes) != 0)
  {
    return "no pipe";
  }
  const pid_t child = ::fork();
  if (child == 0)
  {
    ::close(pipes[0]);
    // valgrind's own address space does not follow a client's limit.
    const char* preload = std::getenv("LD_PRELOAD");
    if (!preload || !std::strstr(preload, "vgpreload"))
    {
      struct rlimit limit;
      std::size_t pages = 0;
      if (FILE* statm = std::fopen("/proc/self/statm", "r"))
      {
        if (std::fscanf(statm, "%zu", &pages) != 1)
        {
          pages = 0;
        }
        std::fclose(statm);
      }
      limit.rlim_cur = limit.rlim_max =
        pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)) + (std::size_t(256) << 20);
      ::setrlimit(RLIMIT_AS, &limit);
    }
    std::string message = "no error";
    try
    {
      jitter::ParseJointTable(bytes, "huge.mat");
    }
    catch (const jitter::Error& error)
    {
      message = error.what();
    }
    catch (const std::bad_alloc&)
    {
      message = "out of memory";
    }
    if (::write(pipes[1], message.data(), message.size()) < 0)
    {
      ::_exit(2);
    }
    ::_exit(0);
  }
  ::close(pipes[1]);
  std::string message;
  char buffer[512];
  ssize_t got;
  while ((got = ::read(pipes[0], buffer, sizeof(buffer))) > 0)
  {
    message.append(buffer, static_cast<std::size_t>(got));
  }
  ::close(pipes[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    return "the child failed: " + message;
  }
  return message;
}

TEST(MatFormat, RefusesAbsurdDimensionsBeforeAllocating)
{
  const MatBytes mat;
  auto poses = mat.Poses({ 0, 1 }, { 1, 2 }, { 3, 4 }, { 5, 6 });

  // 2^40 doubles declared, 16 bytes present.
  auto huge = poses;
  huge[1].second = mat.Array(MAT_C_DOUBLE, { 1u << 20, 1u << 20 }, "", mat.Doubles({ 1, 2 }));
  EXPECT_EQ(ReadWithCappedMemory(mat.Sequence(huge)),
    "huge.mat: variable data.Poses.Head_X: a 1048576x1048576 double array of 1099511627776 "
    "values, but its data holds 2");

  // Data elements claiming 1.6 GB and 4 GiB in a file of a few hundred bytes.
  auto claims = poses;
  claims[1].second =
    mat.Array(MAT_C_DOUBLE, { 1, 200000000 }, "", mat.Doubles({ 1, 2 }, 1600000000));
  EXPECT_EQ(ReadWithCappedMemory(mat.Sequence(claims)),
    "huge.mat: variable data.Poses.Head_X: an element of 1600000000 bytes runs past the end of "
    "its array (16 bytes left)");
  claims[1].second =
    mat.Array(MAT_C_DOUBLE, { 1, 536870911 }, "", mat.Doubles({ 1, 2 }, 536870911ll * 8));
  EXPECT_EQ(ReadWithCappedMemory(mat.Sequence(claims)),
    "huge.mat: variable data.Poses.Head_X: a 1x536870911 double array: more than 2 GiB of data, "
    "which matio cannot read");

  // A cell of 2^31 elements, a struct of 2^31 elements: matio would allocate a pointer each.
  auto cell = poses;
  cell[1].second = mat.Array(MAT_C_CELL, { 1u << 16, 1u << 15 }, "", "");
  EXPECT_EQ(ReadWithCappedMemory(mat.Sequence(cell)),
    "huge.mat: variable data.Poses.Head_X: a 65536x32768 cell array of 2147483648 elements in 0 "
    "bytes");
  const std::string structs = mat.Array(MAT_C_STRUCT, { 1u << 16, 1u << 15 }, "data",
    mat.Small(MAT_T_INT32, mat.U32(6)) + mat.Element(MAT_T_INT8, std::string("Poses\0", 6)));
  EXPECT_EQ(ReadWithCappedMemory(mat.File(structs)),
    "huge.mat: variable data: a 65536x32768 struct with 1 "
    "fields of 2147483648 elements in 0 bytes");

  // Dimensions whose product does not fit 64 bits.
  auto overflow = poses;
  overflow[1].second =
    mat.Array(MAT_C_DOUBLE, { 0x7fffffff, 0x7fffffff, 0x7fffffff }, "", mat.Doubles({ 1, 2 }));
  EXPECT_EQ(ReadWithCappedMemory(mat.Sequence(overflow)),
    "huge.mat: variable data.Poses.Head_X: dimensions 2147483647x2147483647x2147483647 overflow");
}

// ---------------------------------------------------------------------------------------
// Writing.

jitter::JointTable RandomRecording(std::size_t poses, std::size_t joints, unsigned seed)
{
  std::mt19937_64 random(seed);
  jitter::JointTable table;
  for (std::size_t j = 0; j < joints; ++j)
  {
    table.JointNames.push_back("Joint" + std::to_string(j));
  }
  double time = 0.0;
  for (std::size_t p = 0; p < poses; ++p)
  {
    table.Times.push_back(time);
    time += std::ldexp(static_cast<double>(random() >> 11), -53) + 1e-3;
    for (std::size_t c = 0; c < 3 * joints; ++c)
    {
      double value;
      do
      {
        value = FromBits(random()); // any bits: NaNs with payloads, subnormals, huge values
      } while (std::isinf(value));
      table.Positions.push_back(value);
    }
  }
  table.Positions[0] = -0.0;
  table.Positions[1] = NaN;
  table.Positions[2] = std::numeric_limits<double>::denorm_min();
  return table;
}

TEST(MatFormat, RoundTripKeepsEveryDoubleBitForBit)
{
  const TemporaryFolder folder;
  const std::string path = folder.File("random.mat");
  const jitter::JointTable table = RandomRecording(500, 7, 42);
  jitter::WriteJointTableFile(path, table);
  const jitter::JointTable back = jitter::ReadJointTableFile(path);
  EXPECT_EQ(back.Format, "mat");
  EXPECT_EQ(back.JointNames, table.JointNames);
  ASSERT_EQ(back.Times.size(), table.Times.size());
  ASSERT_EQ(back.Positions.size(), table.Positions.size());
  for (std::size_t p = 0; p < table.Times.size(); ++p)
  {
    ASSERT_EQ(Bits(back.Times[p]), Bits(table.Times[p])) << p;
  }
  for (std::size_t i = 0; i < table.Positions.size(); ++i)
  {
    ASSERT_EQ(Bits(back.Positions[i]), Bits(table.Positions[i])) << i;
  }
  EXPECT_EQ(folder.Entries(), 1u);
}

TEST(MatFormat, RoundTripKeepsMetadataInOrderWithEachKind)
{
  const TemporaryFolder folder;
  const std::string path = folder.File("metadata.mat");
  jitter::JointTable table = RandomRecording(3, 1, 1);
  table.LengthUnit = "cm";
  // Each kind of value the toolbox's metadata holds, and the text it reads back as.
  const Metadata given = {
    { "Date recording", "2024-01-02 10:11:12.000" },
    { "Subject", "Zo\xC3\xAB \xE2\x9C\x93 \xF0\x9D\x84\x9E" },
    { "Looks like a number", "'30'" },
    { "Empty", "''" },
    { "Count", "3" },
    { "Big", "18446744073709551615" },
    { "Rate", "29.97" },
    { "Negative zero", "-0.0" },
    { "Flag", "False" },
    { "Ints", "[1, 2, -3]" },
    { "Floats", "[0.5, nan, -inf]" },
    { "Flags", "[True, False]" },
    { "Names", "['Head', 'HandRight', '']" },
    { "One", "[7]" },
    { "Nothing here", "[]" },
    { "Mixed", "[1, 'a', 2.5, None, [1, 2], {'k': 'v'}]" },
    { "Nested", "{'a': {'b': [1, 2]}, 'c': None, 'd': {}}" },
    { "processing_steps",
      "[{'processing_type': 'filter', 'window': None, 'order': 3}, {'processing_type': 'trim'}]" },
    { "Units", "cm" },
  };
  table.Metadata = given;
  jitter::WriteJointTableFile(path, table);
  const jitter::JointTable back = jitter::ReadJointTableFile(path);
  Metadata expected = given;
  expected[3].second = ""; // the empty str's own text, which reads back as the same value
  // None is stored as NaN, as the toolbox's save_mat does, and read back as nan, as its
  // loader does, except among a processing step's parameters.
  expected[15].second = "[1, 'a', 2.5, nan, [1, 2], {'k': 'v'}]";
  expected[16].second = "{'a': {'b': [1, 2]}, 'c': nan, 'd': {}}";
  EXPECT_EQ(back.Metadata, expected);
  EXPECT_EQ(back.LengthUnit, "cm");
  EXPECT_TRUE(back.Warnings.empty());

  // With no unit key, the unit is added after the other keys.
  table.Metadata = { { "Subject", "anna" } };
  table.LengthUnit = "mm";
  jitter::WriteJointTableFile(path, table);
  const jitter::JointTable unit = jitter::ReadJointTableFile(path);
  EXPECT_EQ(unit.Metadata, (Metadata{ { "Subject", "anna" }, { "LengthUnit", "mm" } }));
  EXPECT_EQ(unit.LengthUnit, "mm");
}

TEST(MatFormat, TimesAreWrittenInTheRecordingsUnit)
{
  const TemporaryFolder folder;
  const std::string path = folder.File("ms.mat");
  jitter::JointTable table;
  table.JointNames = { "Head" };
  table.TimeUnit = "ms";
  const std::vector<double> milliseconds = { 0, 33, 67, 100, 1234567 };
  for (const double ms : milliseconds)
  {
    table.Times.push_back(ms / 1e3);
    table.Positions.insert(table.Positions.end(), { 1, 2, 3 });
  }
  jitter::WriteJointTableFile(path, table);
  jitter::JointTable back = jitter::ReadJointTableFile(path);
  EXPECT_EQ(back.Times, milliseconds); // the values the file holds, in its unit
  jitter::ConvertTimes(back, "ms", path);
  for (std::size_t p = 0; p < milliseconds.size(); ++p)
  {
    EXPECT_EQ(Bits(back.Times[p]), Bits(table.Times[p]));
  }
}

std::string WriteError(const std::string& path, const jitter::JointTable& table)
{
  try
  {
    jitter::WriteJointTableFile(path, table);
  }
  catch (const jitter::Error& error)
  {
    return error.what();
  }
  return "no error";
}

TEST(MatFormat, RefusesKeysSavematCannotWriteAndWritesTheOthersAsSavematDoes)
{
  const TemporaryFolder folder;
  const std::string path = folder.File("keys.mat");
  jitter::JointTable table = RandomRecording(2, 1, 3);
  const std::string start = path + ": cannot write the metadata key ";
  const std::pair<std::string, std::string> refused[] = {
    { "_private", "'_private': it cannot be a field name: it starts with '_', and savemat (hence "
                  "the reference toolbox) leaves such fields out" },
    { "2nd take", "'2nd take': it cannot be a field name: it starts with '2', and savemat (hence "
                  "the reference toolbox) leaves such fields out" },
    { "Sujet \xC3\xA9tudi\xC3\xA9", "'Sujet \\xc3\\xa9tudi\\xc3\\xa9': it cannot be a field "
                                    "name: it holds a character other than printable ASCII, "
                                    "which savemat cannot write" },
    { std::string(64, 'k'), "'" + std::string(40, 'k') +
                              "...': it cannot be a field name: it is longer than MATLAB's 63 "
                              "characters" },
    { "Poses", "'Poses': the field Poses holds the poses themselves" },
  };
  for (const auto& [key, why] : refused)
  {
    table.Metadata = { { key, "1" } };
    EXPECT_EQ(WriteError(path, table), start + why);
    EXPECT_EQ(folder.Entries(), 0u);
  }
  table.Metadata = { { "Nested", "{'_x': 1}" } };
  EXPECT_EQ(WriteError(path, table),
    start + "'Nested': data.Nested: the key '_x' cannot be a field name: it starts with '_', and "
            "savemat (hence the reference toolbox) leaves such fields out");
  table.Metadata = { { "Huge", "123456789012345678901234567890" } };
  EXPECT_EQ(WriteError(path, table),
    start + "'Huge': data.Huge: the int 123456789012345678901234567890 does not fit 64 bits");
  table.Metadata.clear();
  table.JointNames = { "1st" };
  EXPECT_EQ(WriteError(path, table),
    path + ": cannot write the joint '1st' as the field '1st_X': it starts with '1', and savemat "
           "(hence the reference toolbox) leaves such fields out");
  EXPECT_EQ(folder.Entries(), 0u);

  // Spaces and punctuation are kept in a name, as savemat keeps them.
  table.JointNames = { "Left hand" };
  table.Metadata = { { "Date recording", "x" }, { "a-b (c)", "1" } };
  jitter::WriteJointTableFile(path, table);
  const jitter::JointTable back = jitter::ReadJointTableFile(path);
  EXPECT_EQ(back.JointNames, table.JointNames);
  EXPECT_EQ(back.Metadata, table.Metadata);
}

TEST(MatFormat, FailedWritesLeaveTheTargetUntouched)
{
  const TemporaryFolder folder;
  const jitter::JointTable table = RandomRecording(4, 2, 5);
  const std::string missing = folder.File("no such folder/out.mat");
  EXPECT_NE(WriteError(missing, table).find(missing), std::string::npos);
  EXPECT_EQ(folder.Entries(), 0u);

  const std::string target = folder.File("out.mat");
  WriteFileBytes(target, "the old content");
  {
    auto writer = jitter::OpenRecordingWriter(target, table);
    writer->WriteRows(table.Times.data(), table.Positions.data(), 4, 6, 6);
  } // abandoned before Commit()
  EXPECT_EQ(ReadFileBytes(target), "the old content");
  EXPECT_EQ(folder.Entries(), 1u);

  // matio's file cannot be made (no temporary folder) when the rows are all in.
  {
    auto writer = jitter::OpenRecordingWriter(target, table);
    writer->WriteRows(table.Times.data(), table.Positions.data(), 4, 6, 6);
    const TemporaryFolderOverride elsewhere(folder.File("missing"));
    try
    {
      writer->Commit();
      ADD_FAILURE() << "committed";
    }
    catch (const jitter::Error& error)
    {
      EXPECT_STARTS(error.what(), target + ": ");
    }
  }
  EXPECT_EQ(ReadFileBytes(target), "the old content");
  EXPECT_EQ(folder.Entries(), 1u);

  // A pose of the wrong width.
  {
    auto writer = jitter::OpenRecordingWriter(target, table);
    EXPECT_THROW(writer->WriteRow(0.0, table.Positions.data(), 5), jitter::Error);
  }
  EXPECT_EQ(ReadFileBytes(target), "the old content");

  // A folder that cannot be written into (not when running as root, who writes anyway).
  if (::geteuid() != 0)
  {
    const std::string locked = folder.File("locked");
    ASSERT_EQ(::mkdir(locked.c_str(), 0500), 0);
    EXPECT_NE(WriteError(locked + "/out.mat", table).find(locked + "/out.mat"), std::string::npos);
    ::chmod(locked.c_str(), 0700);
    EXPECT_EQ(std::filesystem::is_empty(locked), true);
  }
}

} // namespace

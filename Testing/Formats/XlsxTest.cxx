// SPDX-License-Identifier: BSD-3-Clause
// The XLSX format against workbooks built here with libzip from XML text laid out the way
// openpyxl (the reference toolbox's writer) and Excel write them, with expected values
// worked out by hand; against its own writer, bit for bit; and against broken workbooks.
#include "FileContents.h"
#include "Format.h"
#include "JitterError.h"
#include "Progress.h"
#include "TemporaryFolder.h"

#include <gtest/gtest.h>
#include <zip.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace
{

using jitter::JointTable;
using jitter_testing::ReadFileBytes;
using jitter_testing::TemporaryFolder;
using jitter_testing::WriteFileBytes;
using Entries = std::vector<std::pair<std::string, std::string>>;

const double NaN = std::numeric_limits<double>::quiet_NaN();

// A zip archive in memory holding `entries` in this order, deflated at `level`.
std::string MakeZip(const Entries& entries, int level = 6)
{
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* memory = zip_source_buffer_create(nullptr, 0, 0, &error);
  zip_t* archive = zip_open_from_source(memory, ZIP_TRUNCATE, &error);
  if (!archive)
  {
    throw std::runtime_error("cannot start a zip archive");
  }
  zip_source_keep(memory);
  for (const auto& [name, text] : entries)
  {
    zip_source_t* source = zip_source_buffer(archive, text.data(), text.size(), 0);
    const zip_int64_t index = zip_file_add(archive, name.c_str(), source, ZIP_FL_ENC_UTF_8);
    if (index < 0)
    {
      throw std::runtime_error("cannot add " + name);
    }
    zip_set_file_compression(
      archive, static_cast<zip_uint64_t>(index), ZIP_CM_DEFLATE, static_cast<zip_uint32_t>(level));
  }
  if (zip_close(archive) != 0)
  {
    throw std::runtime_error("cannot write the zip archive");
  }
  zip_stat_t stat;
  zip_stat_init(&stat);
  zip_source_stat(memory, &stat);
  std::string bytes(static_cast<std::size_t>(stat.size), '\0');
  zip_source_open(memory);
  zip_source_read(memory, bytes.data(), bytes.size());
  zip_source_close(memory);
  zip_source_free(memory);
  zip_error_fini(&error);
  return bytes;
}

const std::string Declaration = "<?xml version='1.0' encoding='UTF-8'?>\n";
const std::string Main = "http://schemas.openxmlformats.org/spreadsheetml/2006/main";
const std::string Relations = "http://schemas.openxmlformats.org/officeDocument/2006/relationships";

std::string Worksheet(const std::string& rows)
{
  return Declaration + "<worksheet xmlns=\"" + Main +
         "\"><sheetPr><outlinePr summaryBelow=\"1\" summaryRight=\"1\" /><pageSetUpPr /></sheetPr>"
         "<sheetViews><sheetView workbookViewId=\"0\"><selection activeCell=\"A1\" sqref=\"A1\" />"
         "</sheetView></sheetViews><sheetFormatPr baseColWidth=\"8\" defaultRowHeight=\"15\" />"
         "<sheetData>" +
         rows +
         "</sheetData><pageMargins left=\"0.75\" right=\"0.75\" top=\"1\" bottom=\"1\" "
         "header=\"0.5\" footer=\"0.5\" /></worksheet>";
}

// openpyxl's cells: inline strings, numbers with t="n", an empty <v> for a NaN or None.
std::string Text(const std::string& reference, const std::string& text)
{
  return "<c r=\"" + reference + "\" t=\"inlineStr\"><is><t>" + text + "</t></is></c>";
}
std::string Number(const std::string& reference, const std::string& number)
{
  return "<c r=\"" + reference + "\" t=\"n\"><v>" + number + "</v></c>";
}
std::string Row(int number, const std::string& cells)
{
  return "<row r=\"" + std::to_string(number) + "\">" + cells + "</row>";
}

// The parts openpyxl writes, in its order; sheets named and placed as it does, each sheet
// given as (name, worksheet XML).
Entries OpenpyxlWorkbook(const std::vector<std::pair<std::string, std::string>>& sheets)
{
  Entries entries = { { "docProps/app.xml",
                        "<Properties xmlns=\"http://schemas.openxmlformats.org/officeDocument/"
                        "2006/extended-properties\"><Application>Microsoft Excel</Application>"
                        "</Properties>" },
    { "docProps/core.xml", "<cp:coreProperties xmlns:cp=\"http://schemas.openxmlformats.org/"
                           "package/2006/metadata/core-properties\"/>" } };
  std::string workbook =
    "<workbook xmlns:r=\"" + Relations + "\" xmlns=\"" + Main +
    "\"><workbookPr /><workbookProtection /><bookViews><workbookView visibility=\"visible\" "
    "activeTab=\"0\" /></bookViews><sheets>";
  std::string relations =
    "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">";
  for (std::size_t i = 0; i < sheets.size(); ++i)
  {
    const std::string n = std::to_string(i + 1);
    entries.emplace_back("xl/worksheets/sheet" + n + ".xml", sheets[i].second);
    workbook += "<sheet name=\"" + sheets[i].first + "\" sheetId=\"" + n +
                "\" state=\"visible\" r:id=\"rId" + n + "\" />";
    relations += "<Relationship Type=\"" + Relations +
                 "/worksheet\" Target=\"/xl/worksheets/sheet" + n + ".xml\" Id=\"rId" + n + "\" />";
  }
  workbook +=
    "</sheets><definedNames /><calcPr calcId=\"124519\" fullCalcOnLoad=\"1\" /></workbook>";
  relations += "<Relationship Type=\"" + Relations + "/styles\" Target=\"styles.xml\" Id=\"rId" +
               std::to_string(sheets.size() + 1) + "\" /></Relationships>";
  entries.emplace_back("xl/styles.xml", "<styleSheet xmlns=\"" + Main + "\"/>");
  entries.emplace_back("_rels/.rels",
    "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
    "<Relationship Type=\"" +
      Relations + "/officeDocument\" Target=\"xl/workbook.xml\" Id=\"rId1\" /></Relationships>");
  entries.emplace_back("xl/workbook.xml", workbook);
  entries.emplace_back("xl/_rels/workbook.xml.rels", relations);
  entries.emplace_back("[Content_Types].xml",
    "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\"/>");
  return entries;
}

JointTable ReadBytes(const std::string& bytes, const std::string& name = "take.xlsx")
{
  jitter::FormatInput input(bytes, name);
  return jitter::XlsxFormat().Read(input);
}

std::string ErrorOf(const std::string& bytes)
{
  try
  {
    ReadBytes(bytes);
  }
  catch (const jitter::Error& error)
  {
    return error.what();
  }
  return "no error";
}

std::string OneSheet(const std::string& rows)
{
  return MakeZip(OpenpyxlWorkbook({ { "Sheet", Worksheet(rows) } }));
}

const std::string HeadHeader = Row(
  1, Text("A1", "Timestamp") + Text("B1", "Head_X") + Text("C1", "Head_Y") + Text("D1", "Head_Z"));

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0 || (std::isnan(a) && std::isnan(b));
}

TEST(Xlsx, ReadsTheToolboxLayoutWrittenByOpenpyxl)
{
  const std::string data =
    Row(1, Text("A1", "Timestamp") + Text("B1", "Head_X") + Text("C1", "Head_Y") +
             Text("D1", "Head_Z") + Text("E1", "HandLeft_X") + Text("F1", "HandLeft_Y") +
             Text("G1", "HandLeft_Z")) +
    Row(2, Number("A2", "0") + Number("B2", "0.160617024") + Number("C2", "0.494735048") +
             Number("D2", "-0.453307693") + Number("E2", "1.5") + Number("F2", "-2") +
             Number("G2", "3.25")) +
    // A NaN as openpyxl writes it (an empty value), and as the toolbox reads it (text).
    Row(3, Number("A3", "0.001") + "<c r=\"B3\" t=\"n\"><v></v></c>" + Text("C3", "nan") +
             Text("D3", "NaN") + Number("E3", "1e-05") + Number("F3", "-0.059736892") +
             Number("G3", "2.557279205")) +
    Row(4, Number("A4", "0.002") + Number("B4", "7") + Number("C4", "8") + Number("D4", "9") +
             Number("E4", "10") + Number("F4", "11") + Number("G4", "12"));
  const std::string steps = "[{&quot;processing_type&quot;: &quot;trim&quot;, "
                            "&quot;start&quot;: 0.5, &quot;end&quot;: null}]";
  const std::string metadata = Row(1, Text("A1", "name") + Text("B1", "take 1")) +
                               Row(2, Text("A2", "Number of poses") + Number("B2", "3")) +
                               Row(3, Text("A3", "rate") + Number("B3", "30.5")) +
                               Row(4, Text("A4", "flag") + "<c r=\"B4\" t=\"b\"><v>1</v></c>") +
                               Row(5, Text("A5", "Joints") + Text("B5", "Head") +
                                        Text("C5", "HandRight") + Text("D5", "HandLeft")) +
                               Row(6, Text("A6", "processing_steps") + Text("B6", steps)) +
                               Row(7, Text("A7", "Units") + Text("B7", "centimeters")) +
                               Row(8, Text("A8", "none")) +
                               Row(9, Text("A9", "code") + Text("B9", "30"));
  const JointTable table = ReadBytes(MakeZip(
    OpenpyxlWorkbook({ { "Sheet", Worksheet(data) }, { "Metadata", Worksheet(metadata) } })));

  EXPECT_EQ(table.Format, "xlsx");
  EXPECT_EQ(table.JointNames, (std::vector<std::string>{ "Head", "HandLeft" }));
  EXPECT_EQ(table.Times, (std::vector<double>{ 0.0, 0.001, 0.002 }));
  const std::vector<double> expected = { 0.160617024, 0.494735048, -0.453307693, 1.5, -2.0, 3.25,
    NaN, NaN, NaN, 1e-05, -0.059736892, 2.557279205, 7, 8, 9, 10, 11, 12 };
  ASSERT_EQ(table.Positions.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    EXPECT_TRUE(SameBits(table.Positions[i], expected[i]))
      << "value " << i << ": " << table.Positions[i] << " for " << expected[i];
  }
  EXPECT_EQ(table.LengthUnit, "cm");
  const std::vector<std::pair<std::string, std::string>> metadataTexts = { { "name", "take 1" },
    { "Number of poses", "3" }, { "rate", "30.5" }, { "flag", "True" },
    { "Joints", "['Head', 'HandRight', 'HandLeft']" },
    { "processing_steps", "[{'processing_type': 'trim', 'start': 0.5, 'end': None}]" },
    { "Units", "centimeters" }, { "none", "[]" }, { "code", "'30'" } };
  EXPECT_EQ(table.Metadata, metadataTexts);
  EXPECT_TRUE(table.Warnings.empty());
}

// Excel's own layout: shared strings (one in rich text runs, one with a phonetic guide),
// relative targets, 17 significant digits, exponents in capitals, styled empty cells.
TEST(Xlsx, ReadsExcelsSharedStringsAndNumbers)
{
  const std::string shared =
    Declaration + "<sst xmlns=\"" + Main +
    "\" count=\"5\" uniqueCount=\"5\"><si><t>Timestamp</t></si>"
    "<si><r><rPr><b/></rPr><t>Ne</t></r><r><t>ck_X</t></r></si>"
    "<si><t>Neck_Y</t><rPh sb=\"0\" eb=\"1\"><t>ignored</t></rPh></si>"
    "<si><t xml:space=\"preserve\">Neck_Z</t></si><si><t>frame rate</t></si></sst>";
  const std::string sheet =
    Declaration + "<worksheet xmlns=\"" + Main + "\" xmlns:r=\"" + Relations +
    "\"><dimension ref=\"A1:D3\"/><sheetData>"
    "<row r=\"1\" spans=\"1:4\"><c r=\"A1\" t=\"s\"><v>0</v></c><c r=\"B1\" t=\"s\"><v>1</v></c>"
    "<c r=\"C1\" t=\"s\"><v>2</v></c><c r=\"D1\" t=\"s\"><v>3</v></c><c r=\"E1\" s=\"1\"/></row>"
    "<row r=\"2\" spans=\"1:4\"><c r=\"A2\"><v>0</v></c><c r=\"B2\"><v>0.49473504800000001</v>"
    "</c><c r=\"C2\"><v>-5.9736892E-2</v></c><c r=\"D2\"><v>1.7694124179999999</v></c></row>"
    "<row r=\"3\" spans=\"1:4\"><c r=\"A3\"><v>1E-3</v></c><c r=\"B3\"><v>2</v></c>"
    "<c r=\"C3\"><v>3</v></c><c r=\"D3\"><v>4</v></c></row>"
    "<row r=\"40\" s=\"1\" customFormat=\"1\"><c r=\"A40\" s=\"1\"/></row>"
    "</sheetData></worksheet>";
  const std::string metadata =
    Declaration + "<worksheet xmlns=\"" + Main +
    "\"><sheetData><row r=\"1\"><c r=\"A1\" t=\"s\"><v>4</v></c><c r=\"B1\" s=\"1\"><v>30</v></c>"
    "</row></sheetData></worksheet>";
  const Entries entries = { { "[Content_Types].xml", "<Types/>" },
    { "_rels/.rels",
      "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
      "<Relationship Id=\"rId1\" Type=\"" +
        Relations + "/officeDocument\" Target=\"xl/workbook.xml\"/></Relationships>" },
    { "xl/workbook.xml",
      Declaration + "<workbook xmlns=\"" + Main + "\" xmlns:r=\"" + Relations +
        "\"><sheets><sheet name=\"Sheet\" sheetId=\"1\" r:id=\"rId1\"/>"
        "<sheet name=\"Metadata\" sheetId=\"2\" r:id=\"rId2\"/></sheets></workbook>" },
    { "xl/_rels/workbook.xml.rels",
      "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
      "<Relationship Id=\"rId2\" Type=\"" +
        Relations + "/worksheet\" Target=\"worksheets/sheet2.xml\"/><Relationship Id=\"rId1\" " +
        "Type=\"" + Relations +
        "/worksheet\" Target=\"worksheets/sheet1.xml\"/><Relationship Id=\"rId5\" Type=\"" +
        Relations + "/sharedStrings\" Target=\"sharedStrings.xml\"/></Relationships>" },
    { "xl/worksheets/sheet1.xml", sheet }, { "xl/worksheets/sheet2.xml", metadata },
    { "xl/sharedStrings.xml", shared } };
  const JointTable table = ReadBytes(MakeZip(entries));
  EXPECT_EQ(table.JointNames, std::vector<std::string>{ "Neck" });
  EXPECT_EQ(table.Times, (std::vector<double>{ 0.0, 0.001 }));
  EXPECT_EQ(table.Positions,
    (std::vector<double>{ 0.494735048, -0.059736892, 1.769412418, 2.0, 3.0, 4.0 }));
  EXPECT_EQ(
    table.Metadata, (std::vector<std::pair<std::string, std::string>>{ { "frame rate", "30" } }));
  EXPECT_EQ(table.LengthUnit, "m");
}

// The first sheet in the workbook's order is the table, whatever its name and its part.
TEST(Xlsx, SheetsGoByTheWorkbooksOrderNotByNameOrPart)
{
  Entries entries = OpenpyxlWorkbook({ { "Metadata", Worksheet(Row(1, Text("A1", "k"))) },
    { "Data", Worksheet(HeadHeader + Row(2, Number("A2", "1") + Number("B2", "2"))) } });
  for (auto& [name, text] : entries)
  {
    if (name == "xl/workbook.xml")
    {
      text = "<workbook xmlns:r=\"" + Relations + "\" xmlns=\"" + Main +
             "\"><sheets><sheet name=\"Metadata\" sheetId=\"7\" r:id=\"rId2\"/>"
             "<sheet name=\"Data\" sheetId=\"3\" r:id=\"rId1\"/></sheets></workbook>";
    }
  }
  const JointTable table = ReadBytes(MakeZip(entries));
  EXPECT_EQ(table.JointNames, std::vector<std::string>{ "Head" });
  EXPECT_EQ(table.Times, std::vector<double>{ 1.0 });
  ASSERT_EQ(table.Positions.size(), 3u);
  EXPECT_EQ(table.Positions[0], 2.0);
  EXPECT_TRUE(std::isnan(table.Positions[1]) && std::isnan(table.Positions[2]));
  EXPECT_EQ(table.Metadata, (std::vector<std::pair<std::string, std::string>>{ { "k", "[]" } }));
}

TEST(Xlsx, ReadsInlineStringsFormulaResultsAndCellsWithoutReferences)
{
  const std::string rows =
    // Rows and cells without references follow the ones before.
    "<row><c t=\"inlineStr\"><is><t>Timestamp</t></is></c>"
    "<c t=\"str\"><f>\"Head\"&amp;\"_X\"</f><v>Head_X</v></c>"
    "<c t=\"inlineStr\"><is><r><t>Head</t></r><r><t>_Y</t></r></is></c>"
    "<c t=\"str\"><v>Head_Z</v></c></row>"
    // Numbers kept as text, a formula with its saved value, a skipped row.
    "<row r=\"3\"><c r=\"A3\" t=\"inlineStr\"><is><t> 0.5 </t></is></c>"
    "<c r=\"B3\"><f>A3*2</f><v>1</v></c><c r=\"C3\" t=\"str\"><f>\"2.5\"</f><v>2.5</v></c>"
    "<c r=\"D3\" t=\"inlineStr\"><is><t>-3e2</t></is></c></row>"
    "<row><c><v>0.75</v></c><c r=\"D4\"><v>4</v></c></row>";
  const JointTable table = ReadBytes(OneSheet(rows));
  EXPECT_EQ(table.JointNames, std::vector<std::string>{ "Head" });
  EXPECT_EQ(table.Times, (std::vector<double>{ 0.5, 0.75 }));
  ASSERT_EQ(table.Positions.size(), 6u);
  EXPECT_EQ(table.Positions[0], 1.0);
  EXPECT_EQ(table.Positions[1], 2.5);
  EXPECT_EQ(table.Positions[2], -300.0);
  EXPECT_TRUE(std::isnan(table.Positions[3]) && std::isnan(table.Positions[4]));
  EXPECT_EQ(table.Positions[5], 4.0);
}

// A recording whose every double, missing sample and negative zero reads back the same.
JointTable RoundTripRecording()
{
  JointTable table;
  table.JointNames = { "Head", "Hand Left", "Foot-Right" };
  table.LengthUnit = "mm";
  table.Metadata = { { "name", "take 1" },
    { "processing_steps", "[{'processing_type': 'correct_jitter', "
                          "'window': 7, 'threshold': 0.1, 'method': None}]" },
    { "Joints", "['Head', 'Hand Left', 2, 2.5, True]" }, { "rate", "30.0" }, { "count", "12" },
    { "big", "123456789012345678901234567890" }, { "flag", "False" }, { "code", "'30'" },
    { "nested", "{'a': [1, 2], 'b': 'x'}" }, { "Units", "m" }, { "spaces", "' padded '" },
    { "markup", "a < b & c > d" } };
  std::mt19937_64 random(20240611);
  const std::size_t poses = 200;
  double time = 0.0;
  for (std::size_t p = 0; p < poses; ++p)
  {
    time += 1.0 / 3.0 + static_cast<double>(random() % 1000) * 1e-7;
    table.Times.push_back(time);
    for (std::size_t c = 0; c < 9; ++c)
    {
      double value = 0.0;
      do
      {
        const std::uint64_t bits = random();
        std::memcpy(&value, &bits, sizeof(value));
      } while (!std::isfinite(value));
      table.Positions.push_back(value);
    }
  }
  table.Positions[0] = 0.1 + 0.2;
  table.Positions[1] = 1.0 / 3.0;
  table.Positions[2] = -0.0;
  table.Positions[3] = NaN;
  table.Positions[10] = std::numeric_limits<double>::denorm_min();
  table.Positions[11] = std::numeric_limits<double>::max();
  table.Positions[12] = -std::numeric_limits<double>::min();
  for (std::size_t c = 18; c < 27; ++c)
  {
    table.Positions[c] = NaN; // a pose with every sample missing
  }
  return table;
}

void WriteTable(const std::string& path, const JointTable& table)
{
  auto writer = jitter::XlsxFormat().OpenWriter(path, table);
  const std::size_t count = 3 * table.Joints();
  writer->WriteRows(table.Times.data(), table.Positions.data(), table.Poses(), count, count);
  writer->Commit();
}

TEST(Xlsx, WritesEveryDoubleSoThatItReadsBackBitForBit)
{
  const TemporaryFolder folder;
  const JointTable table = RoundTripRecording();
  const std::string path = folder.File("take.xlsx");
  WriteTable(path, table);
  EXPECT_EQ(folder.Entries(), 1u);

  jitter::FormatInput input(path);
  EXPECT_TRUE(jitter::XlsxFormat().Claims(input.Head()));
  const JointTable back = jitter::XlsxFormat().Read(input);
  EXPECT_EQ(back.Format, "xlsx");
  EXPECT_EQ(back.JointNames, table.JointNames);
  ASSERT_EQ(back.Times.size(), table.Times.size());
  for (std::size_t p = 0; p < table.Poses(); ++p)
  {
    EXPECT_TRUE(SameBits(back.Times[p], table.Times[p])) << "pose " << p;
  }
  ASSERT_EQ(back.Positions.size(), table.Positions.size());
  for (std::size_t i = 0; i < table.Positions.size(); ++i)
  {
    EXPECT_TRUE(SameBits(back.Positions[i], table.Positions[i]))
      << "value " << i << ": " << back.Positions[i] << " for " << table.Positions[i];
  }
  EXPECT_TRUE(std::signbit(back.Positions[2]));
  EXPECT_EQ(back.LengthUnit, "mm");
  // Each value as the text of the value read back; the unit key says the recording's unit.
  const std::vector<std::pair<std::string, std::string>> expected = { { "name", "take 1" },
    { "processing_steps",
      "[{'processing_type': 'correct_jitter', 'window': 7, 'threshold': 0.1, 'method': None}]" },
    { "Joints", "['Head', 'Hand Left', 2, 2.5, True]" }, { "rate", "30.0" }, { "count", "12" },
    { "big", "123456789012345678901234567890" }, { "flag", "False" }, { "code", "'30'" },
    // A dict is written as its JSON text, which reads back as that text.
    { "nested", "'{\"a\": [1, 2], \"b\": \"x\"}'" }, { "Units", "mm" }, { "spaces", "' padded '" },
    { "markup", "a < b & c > d" } };
  EXPECT_EQ(back.Metadata, expected);
}

// The layout the toolbox's openpyxl reads: the parts, the sheet names, the cells' types.
TEST(Xlsx, WritesTheToolboxLayout)
{
  const TemporaryFolder folder;
  JointTable table;
  table.JointNames = { "Head" };
  table.Metadata = { { "rate", "5.0" }, { "ok", "True" }, { "list", "[1, 'a']" } };
  table.Times = { 0.5 };
  table.Positions = { 1.0, NaN, -0.25 };
  const std::string path = folder.File("small.xlsx");
  WriteTable(path, table);
  const std::string bytes = ReadFileBytes(path);
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* source = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
  zip_t* archive = zip_open_from_source(source, ZIP_RDONLY | ZIP_CHECKCONS, &error);
  ASSERT_NE(archive, nullptr);
  const auto part = [archive](const char* name)
  {
    zip_stat_t stat;
    zip_stat_init(&stat);
    if (zip_stat(archive, name, 0, &stat) != 0)
    {
      return std::string("missing");
    }
    std::string text(static_cast<std::size_t>(stat.size), '\0');
    zip_file_t* file = zip_fopen(archive, name, 0);
    zip_fread(file, text.data(), text.size());
    zip_fclose(file);
    return text;
  };
  EXPECT_EQ(std::string(zip_get_name(archive, 0, 0)), "[Content_Types].xml");
  EXPECT_NE(part("xl/workbook.xml")
              .find("<sheet name=\"Sheet\" sheetId=\"1\" r:id=\"rId1\"/>"
                    "<sheet name=\"Metadata\""),
    std::string::npos);
  const std::string data = part("xl/worksheets/sheet1.xml");
  EXPECT_NE(data.find("<row r=\"2\"><c r=\"A2\"><v>0.5</v></c><c r=\"B2\"><v>1</v></c>"
                      "<c r=\"C2\" t=\"inlineStr\"><is><t>nan</t></is></c>"
                      "<c r=\"D2\"><v>-0.25</v></c></row>"),
    std::string::npos)
    << data;
  const std::string metadata = part("xl/worksheets/sheet2.xml");
  EXPECT_NE(metadata.find("<c r=\"B1\"><v>5.0</v></c>"), std::string::npos) << metadata;
  EXPECT_NE(metadata.find("<c r=\"B2\" t=\"b\"><v>1</v></c>"), std::string::npos) << metadata;
  EXPECT_NE(metadata.find("<c r=\"B3\"><v>1</v></c><c r=\"C3\" t=\"inlineStr\"><is><t>a</t>"),
    std::string::npos)
    << metadata;
  zip_close(archive);
  zip_error_fini(&error);
}

TEST(Xlsx, TimestampsAreWrittenInTheFilesUnit)
{
  const TemporaryFolder folder;
  JointTable table;
  table.JointNames = { "Head" };
  table.TimeUnit = "ms";
  const std::string path = folder.File("ms.xlsx");
  auto writer = jitter::XlsxFormat().OpenWriter(path, table);
  const double row[3] = { 1, 2, 3 };
  writer->WriteRow(0.033, row, 3);
  writer->WriteRow(0.066, row, 3);
  writer->Commit();
  jitter::FormatInput input(path);
  EXPECT_EQ(jitter::XlsxFormat().Read(input).Times, (std::vector<double>{ 33.0, 66.0 }));
}

TEST(Xlsx, IsToldByItsContent)
{
  const std::string workbook = OneSheet(HeadHeader + Row(2, Number("A2", "0")));
  EXPECT_TRUE(jitter::XlsxFormat().Claims(workbook));
  // Other zip archives: a Word document, an archive with no xl/ part.
  EXPECT_FALSE(jitter::XlsxFormat().Claims(MakeZip({ { "[Content_Types].xml", "<Types/>" },
    { "_rels/.rels", "<Relationships/>" }, { "word/document.xml", "<w:document/>" } })));
  EXPECT_FALSE(jitter::XlsxFormat().Claims("Timestamp\tHead_X\tHead_Y\tHead_Z\n"));
  EXPECT_FALSE(jitter::XlsxFormat().Claims(""));
}

void ExpectError(const std::string& bytes, const std::vector<std::string>& parts)
{
  const std::string message = ErrorOf(bytes);
  EXPECT_EQ(message.rfind("take.xlsx: ", 0), 0u) << message;
  for (const std::string& part : parts)
  {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  }
}

TEST(Xlsx, BadContainersGetOneClearErrorNamingTheFile)
{
  ExpectError("Timestamp,Head_X\n", { "not an xlsx workbook", "is a zip archive" });
  ExpectError("", { "empty" });
  const std::string whole = OneSheet(HeadHeader + Row(2, Number("A2", "0")));
  ExpectError(whole.substr(0, whole.size() / 2), { "truncated" });
  ExpectError(whole.substr(0, whole.size() - 10), { "truncated" });
  ExpectError(MakeZip({ { "[Content_Types].xml", "<Types/>" }, { "xl/styles.xml", "<a/>" } }),
    { "xl/workbook.xml" });

  // A workbook whose sheet part is missing.
  Entries entries = OpenpyxlWorkbook({ { "Sheet", Worksheet(HeadHeader) } });
  entries.erase(std::find_if(entries.begin(), entries.end(),
    [](const auto& entry) { return entry.first == "xl/worksheets/sheet1.xml"; }));
  ExpectError(MakeZip(entries), { "sheet 1", "xl/worksheets/sheet1.xml", "missing" });

  // Damaged XML names the part and the line.
  ExpectError(OneSheet(HeadHeader + "<row r=\"2\"><c r=\"A2\"><v>1</v></row>"),
    { "xl/worksheets/sheet1.xml: line ", "malformed XML" });
  // A document type declaration, which could declare entities, is refused.
  ExpectError(MakeZip(OpenpyxlWorkbook(
                { { "Sheet", "<!DOCTYPE worksheet [<!ENTITY a \"aaaa\">]><worksheet xmlns=\"" +
                               Main + "\"><sheetData/></worksheet>" } })),
    { "document type declaration" });
}

TEST(Xlsx, BadCellsAreNamedBySheetAndCell)
{
  ExpectError(OneSheet(HeadHeader + Row(2, Number("A2", "0") + Number("B2", "1")) +
                       Row(7, Number("A7", "1") + "<c r=\"C7\"><f>B7*2</f></c>")),
    { "sheet 1, cell C7: a formula without a saved value (=B7*2): open and save the file in "
      "Excel" });
  // openpyxl writes a formula with an empty value.
  ExpectError(OneSheet(HeadHeader + Row(2, "<c r=\"A2\"><f>NOW()</f><v></v></c>")),
    { "sheet 1, cell A2: a formula without a saved value" });
  ExpectError(OneSheet(HeadHeader + Row(2, Number("A2", "0") + Number("B2", "1")) +
                       Row(3, Number("A3", "1") + Text("C3", "abc"))),
    { "sheet 1, cell C3: Head_Y: 'abc' is not a number" });
  ExpectError(OneSheet(HeadHeader + Row(2, Number("A2", "0") + Text("B2", "inf"))),
    { "sheet 1, cell B2: Head_X: 'inf' is infinite" });
  ExpectError(OneSheet(HeadHeader + Row(2, Number("A2", "0") + "<c r=\"D2\" t=\"b\"><v>1</v></c>")),
    { "sheet 1, cell D2: Head_Z: a boolean is not a number" });
  ExpectError(OneSheet(HeadHeader + Row(2, "<c r=\"A2\" t=\"e\"><v>#DIV/0!</v></c>")),
    { "sheet 1, cell A2: holds the error '#DIV/0!'" });
  ExpectError(OneSheet(HeadHeader + Row(2, Number("A2", "1")) + Row(3, Number("A3", "0.5"))),
    { "sheet 1, cell A3: " });
  ExpectError(OneSheet(HeadHeader + Row(2, Number("A2", "1")) + Row(3, Number("A3", "1"))),
    { "sheet 1, cell A3: " });
  ExpectError(OneSheet(HeadHeader + Row(2, Number("B2", "1"))),
    { "sheet 1, cell A2: a pose without a timestamp" });
  ExpectError(OneSheet(HeadHeader + Row(2, Number("A2", "0") + Number("E2", "1"))),
    { "sheet 1, cell E2: a value beyond the header's last column, D" });
  ExpectError(OneSheet(HeadHeader + Row(2, "<c r=\"A2\" t=\"s\"><v>3</v></c>")),
    { "sheet 1, cell A2: refers to the shared string '3', but the workbook has none" });
  ExpectError(OneSheet(HeadHeader), { "sheet 1: the header (row 1) is not followed by any pose" });
  ExpectError(OneSheet(""), { "sheet 1 is empty" });
}

TEST(Xlsx, BadHeadersAreNamedByCell)
{
  ExpectError(OneSheet(Row(1, Text("A1", "Time") + Text("B1", "Head_X"))),
    { "sheet 1, cell A1: expected the header 'Timestamp'" });
  ExpectError(OneSheet(Row(1, Number("A1", "1") + Number("B1", "2"))),
    { "sheet 1, cell A1: expected a column name in the header, found the number '1'" });
  ExpectError(OneSheet(Row(1, Text("A1", "Timestamp"))), { "no joint columns" });
  ExpectError(
    OneSheet(Row(1, Text("A1", "Timestamp") + Text("B1", "Head_X") + Text("D1", "Head_Z"))),
    { "sheet 1, cell C1: expected 'Head_Y', found an empty cell" });
  ExpectError(
    OneSheet(Row(1, Text("A1", "Timestamp") + Text("B1", "Head_X") + Text("C1", "Head_Y"))),
    { "sheet 1, cell D1: joint 'Head' has no Z column" });
  ExpectError(OneSheet(Row(1, Text("A1", "Timestamp") + Text("B1", "Head_X") +
                                Text("C1", "Head_Y") + Text("D1", "Head_Z") + Text("E1", "Head_X") +
                                Text("F1", "Head_Y") + Text("G1", "Head_Z"))),
    { "sheet 1, cell E1: joint 'Head' appears twice" });
}

TEST(Xlsx, BadMetadataIsNamedBySheetAndCell)
{
  const auto withMetadata = [](const std::string& rows)
  {
    return MakeZip(
      OpenpyxlWorkbook({ { "Sheet", Worksheet(HeadHeader + Row(2, Number("A2", "0"))) },
        { "Metadata", Worksheet(rows) } }));
  };
  ExpectError(withMetadata(Row(3, Text("A3", "processing_steps") + Text("B3", "[{]"))),
    { "sheet 2, cell B3: " });
  ExpectError(withMetadata(Row(2, Text("A2", "LengthUnit") + Text("B2", "furlongs"))),
    { "sheet 2, cell B2: unknown length unit 'furlongs'" });
  ExpectError(withMetadata(Row(4, Text("A4", "k") + "<c r=\"B4\" t=\"e\"><v>#N/A</v></c>")),
    { "sheet 2, cell B4: holds the error '#N/A'" });
  // A string the toolbox wrote starting with '=' is a formula to openpyxl, which gives the
  // toolbox back its text; a key met again keeps its later value.
  const JointTable table = ReadBytes(
    withMetadata(Row(1, Text("A1", "note") + "<c r=\"B1\"><f>1+1</f><v></v></c>") +
                 Row(2, Text("A2", "n") + Number("B2", "1")) +
                 Row(3, Text("A3", "n") + Number("B3", "2")) + Row(4, Number("B4", "9"))));
  EXPECT_EQ(table.Metadata,
    (std::vector<std::pair<std::string, std::string>>{ { "note", "=1+1" }, { "n", "2" } }));
  ASSERT_EQ(table.Warnings.size(), 2u);
  EXPECT_NE(table.Warnings[0].find("sheet 2, row 3: the metadata key 'n' appears again"),
    std::string::npos);
  EXPECT_NE(table.Warnings[1].find("sheet 2, row 4: values without a key"), std::string::npos);
}

// Finds an entry's local header and central directory record and makes both declare
// `size` bytes once inflated.
void DeclareSize(std::string& zip, const std::string& entry, std::uint32_t size)
{
  const auto put = [&zip](std::size_t at, std::uint32_t value)
  {
    for (int b = 0; b < 4; ++b)
    {
      zip[at + static_cast<std::size_t>(b)] = static_cast<char>((value >> (8 * b)) & 0xFF);
    }
  };
  const auto word = [&zip](std::size_t at)
  {
    return static_cast<std::size_t>(static_cast<unsigned char>(zip[at])) |
           static_cast<std::size_t>(static_cast<unsigned char>(zip[at + 1])) << 8;
  };
  int patched = 0;
  for (std::size_t at = zip.find("PK"); at != std::string::npos; at = zip.find("PK", at + 2))
  {
    if (zip.compare(at, 4, "PK\x03\x04") == 0 && zip.compare(at + 30, entry.size(), entry) == 0 &&
        word(at + 26) == entry.size())
    {
      put(at + 22, size);
      ++patched;
    }
    else if (zip.compare(at, 4, "PK\x01\x02") == 0 &&
             zip.compare(at + 46, entry.size(), entry) == 0 && word(at + 28) == entry.size())
    {
      put(at + 24, size);
      ++patched;
    }
  }
  ASSERT_EQ(patched, 2);
}

TEST(Xlsx, DecompressionBombsAreRefusedWithoutInflatingThem)
{
  // 80 MB of zeros deflate a thousandfold: refused from what the archive declares.
  Entries entries = OpenpyxlWorkbook({ { "Sheet", std::string(80u << 20, '\0') } });
  std::string bomb = MakeZip(entries, 1);
  entries.clear();
  EXPECT_LT(bomb.size(), 1u << 20);
  auto start = std::chrono::steady_clock::now();
  ExpectError(bomb, { "xl/worksheets/sheet1.xml: declares 83886080 bytes inflated from ",
                      "refused as a decompression bomb" });
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);

  // A small entry that declares 3 GB.
  std::string lying = OneSheet(HeadHeader + Row(2, Number("A2", "0")));
  DeclareSize(lying, "xl/worksheets/sheet1.xml", 3000000000u);
  ExpectError(lying, { "xl/worksheets/sheet1.xml: declares 3000000000 bytes", "bomb" });

  // An entry that inflates to more than it declares is stopped there.
  std::string rows = HeadHeader;
  for (int r = 2; r < 3000; ++r)
  {
    rows += Row(r, Number("A" + std::to_string(r), std::to_string(r)));
  }
  std::string longer = OneSheet(rows);
  DeclareSize(longer, "xl/worksheets/sheet1.xml", 1000);
  ExpectError(
    longer, { "xl/worksheets/sheet1.xml: inflates to more than the 1000 bytes it declares" });
}

TEST(Xlsx, DamagedDataNamesTheEntry)
{
  std::string rows = HeadHeader;
  for (int r = 2; r < 200; ++r)
  {
    rows += Row(r, Number("A" + std::to_string(r), std::to_string(r)));
  }
  std::string damaged = OneSheet(rows);
  // The entry's name first appears in its local header, 30 bytes after its start; its
  // data follows the name and the extra field.
  const std::string entry = "xl/worksheets/sheet1.xml";
  const std::size_t name = damaged.find(entry);
  ASSERT_NE(name, std::string::npos);
  const std::size_t header = name - 30;
  ASSERT_EQ(damaged.compare(header, 4, "PK\x03\x04"), 0);
  const std::size_t extra =
    static_cast<unsigned char>(damaged[header + 28]) |
    static_cast<std::size_t>(static_cast<unsigned char>(damaged[header + 29])) << 8;
  const std::size_t data = name + entry.size() + extra;
  for (std::size_t k = 100; k < 108; ++k)
  {
    damaged[data + k] = static_cast<char>(damaged[data + k] ^ 0x5A);
  }
  ExpectError(damaged, { "xl/worksheets/sheet1.xml: ", "damaged" });
}

TEST(Xlsx, ReportsHowFarTheReadingIsAndStopsWhenAsked)
{
  std::string rows = HeadHeader;
  for (int r = 2; r < 20000; ++r)
  {
    const std::string n = std::to_string(r);
    rows += Row(r, Number("A" + n, n) + Number("B" + n, "0.125") + Number("C" + n, "-1.5"));
  }
  const std::string bytes = OneSheet(rows);
  std::vector<double> heard;
  const jitter::Progress progress(
    [&heard](double fraction)
    {
      heard.push_back(fraction);
      return true;
    });
  {
    jitter::FormatInput input(bytes, "take.xlsx");
    input.SetProgress(&progress);
    EXPECT_EQ(jitter::XlsxFormat().Read(input).Poses(), 19998u);
  }
  ASSERT_GE(heard.size(), 2u);
  EXPECT_TRUE(std::is_sorted(heard.begin(), heard.end()));
  EXPECT_EQ(heard.back(), 1.0);

  const jitter::Progress stop([](double) { return false; });
  jitter::FormatInput input(bytes, "take.xlsx");
  input.SetProgress(&stop);
  EXPECT_THROW(jitter::XlsxFormat().Read(input), jitter::Stopped);
}

TEST(Xlsx, AFailedWriteLeavesTheTargetAsItWas)
{
  const TemporaryFolder folder;
  const std::string path = folder.File("take.xlsx");
  WriteFileBytes(path, "what was there");
  JointTable table = RoundTripRecording();
  const auto expectUntouched = [&]
  {
    EXPECT_EQ(ReadFileBytes(path), "what was there");
    EXPECT_EQ(folder.Entries(), 1u);
  };

  // No folder to write in.
  const std::string nowhere = folder.File("missing/take.xlsx");
  try
  {
    jitter::XlsxFormat().OpenWriter(nowhere, table);
    ADD_FAILURE() << "no error";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_EQ(std::string(error.what()).rfind(nowhere + ": ", 0), 0u) << error.what();
  }
  expectUntouched();

  // A writer dropped before Commit.
  {
    auto writer = jitter::XlsxFormat().OpenWriter(path, table);
    writer->WriteRow(table.Times[0], table.Positions.data(), 9);
  }
  expectUntouched();

  // A value no cell holds, met half way.
  {
    auto writer = jitter::XlsxFormat().OpenWriter(path, table);
    const double infinite[9] = { 0, 0, std::numeric_limits<double>::infinity(), 0, 0, 0, 0, 0, 0 };
    writer->WriteRow(1.0, table.Positions.data(), 9);
    EXPECT_THROW(writer->WriteRow(2.0, infinite, 9), jitter::Error);
  }
  expectUntouched();

  // Text XML cannot hold, refused before anything is written.
  table.Metadata.emplace_back("bell", "ring\x07");
  EXPECT_THROW(jitter::XlsxFormat().OpenWriter(path, table), jitter::Error);
  table.Metadata.pop_back();
  table.JointNames[1] = " Hand";
  EXPECT_THROW(jitter::XlsxFormat().OpenWriter(path, table), jitter::Error);
  expectUntouched();
}

} // namespace

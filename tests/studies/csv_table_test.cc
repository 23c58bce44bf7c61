#include "studies/csv_table.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/studies/scratch_file.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

fs::path WriteCsv(const std::string& name, const std::string& text) {
  return WriteScratchFile("csv", name, text);
}

std::string ErrorOf(const fs::path& path, const CsvLimits& limits = {}) {
  try {
    CsvTable::Read(path, limits);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "read without error";
  return "";
}

TEST(CsvTable, ReadsRowsAndNamesTheirPlaces) {
  const CsvTable t = CsvTable::Read(WriteCsv("a.csv", "x,y\r\n1,2.5\r\n\r\n3,-4\n"));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_DOUBLE_EQ(t.Number(1, t.Column("y")), -4.0);
  EXPECT_EQ(t.At(1, 1).line, 4);
  EXPECT_EQ(t.At(1, 1).column, 3);
}

// A line over the limit is refused where it passes the limit, without reading it whole (a
// file of one 50 MB line costs no 50 MB); so is a table of more rows than the limit.
TEST(CsvTable, LinesAndRowsOverTheLimitsAreRefusedAsTheyAreMet) {
  const fs::path long_line = WriteCsv("b.csv", "x,y\n1,2\n" + std::string(50 << 20, '7') + "\n");
  EXPECT_EQ(ErrorOf(long_line),
            long_line.string() + ":3:65537: line longer than 65536 bytes: not a CSV file throwcam reads");
  const fs::path long_header = WriteCsv("c.csv", std::string(70000, 'h'));
  EXPECT_NE(ErrorOf(long_header).find(":1:65537: line longer than 65536 bytes"), std::string::npos);
  std::string rows = "x\n";
  for (int i = 0; i < 11; ++i) rows += std::to_string(i) + "\n";
  CsvLimits ten;
  ten.max_rows = 10;
  EXPECT_EQ(ErrorOf(WriteCsv("d.csv", rows), ten),
            (fs::temp_directory_path() / ("throwcam_csv_" + std::to_string(getpid())) / "d.csv")
                    .string() +
                ":12:1: more than 10 rows, the most a CSV input may hold");
  ten.max_rows = 11;
  EXPECT_EQ(CsvTable::Read(WriteCsv("d.csv", rows), ten).rows(), 11u);
}

TEST(CsvTable, ShortRowsAndEmptyFilesAreErrors) {
  EXPECT_NE(ErrorOf(WriteCsv("e.csv", "x,y\n1\n")).find(":2:1: row has 1 fields, the header 2"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteCsv("f.csv", "")).find(":1:1: empty file"), std::string::npos);
}

// The reader gives the table's rows one at a time, with the same places and checks, and holds
// one line whatever the file's length: a million rows pass where a table stops at its limit.
TEST(CsvReader, StreamsRowsWithTheirPlacesAndNoRowLimit) {
  CsvReader r(WriteCsv("g.csv", "x,y\r\n1,2.5\r\n\r\n3,-4\n"));
  ASSERT_EQ(r.header().size(), 2u);
  ASSERT_TRUE(r.Next());
  EXPECT_DOUBLE_EQ(r.Number(r.Column("y")), 2.5);
  EXPECT_EQ(r.Integer(0), 1);
  ASSERT_TRUE(r.Next());
  EXPECT_EQ(r.At(1).line, 4);
  EXPECT_EQ(r.At(1).column, 3);
  EXPECT_FALSE(r.Next());

  std::stringstream many;
  many << "i\n";
  for (int i = 0; i < 1000000; ++i) many << i << "\n";
  CsvReader m(many, "many.csv");
  long long count = 0, sum = 0;
  while (m.Next()) {
    ++count;
    sum += m.Integer(0);
  }
  EXPECT_EQ(count, 1000000);
  EXPECT_EQ(sum, 499999500000LL);

  std::istringstream bad("x,y\n1,a\n1\n");
  CsvReader b(bad, "bad.csv");
  ASSERT_TRUE(b.Next());
  try {
    b.Number(1);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.csv:2:3: 'y' must be a finite number, found 'a'");
  }
  EXPECT_THROW(b.Next(), InputError);
}

}  // namespace
}  // namespace throwcam

// Reading the CSV files throwcam writes (and users bring: observed tracks): a header row, then
// rows of plain comma-separated fields. Every problem is an InputError at file:line:column.
#pragma once

#include <filesystem>
#include <fstream>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "studies/study_error.h"

namespace throwcam {

// What a CSV input may hold: throwcam's rows are a few hundred bytes, and a table is held in
// memory (about 0.5 KB a row), so a longer line or more rows is refused as it is met.
struct CsvLimits {
  size_t max_line_bytes = 64 << 10;
  size_t max_rows = 4000000;  // 235000 throws of 17 frames
};

// The whole of `text` as a finite number / an integer; empty otherwise (empty text included).
std::optional<double> ParseFiniteNumber(const std::string& text);
std::optional<long long> ParseInteger(const std::string& text);

// A CSV file read one row at a time, in memory bounded by its longest line whatever its row
// count: for the files `merge` joins, which may hold millions of rows. The same checks as a
// CsvTable (CsvLimits::max_rows aside).
class CsvReader {
 public:
  // InputError when the file cannot be read or has no header row.
  explicit CsvReader(const std::filesystem::path& path, const CsvLimits& limits = {});
  // From a stream; `file` names it in messages.
  CsvReader(std::istream& in, std::string file, const CsvLimits& limits = {});
  CsvReader(const CsvReader&) = delete;
  CsvReader& operator=(const CsvReader&) = delete;

  const std::vector<std::string>& header() const { return header_; }
  size_t Column(const std::string& name) const;
  bool HasColumn(const std::string& name) const;
  // The next row (blank lines skipped): false at the end; InputError when it has the wrong
  // number of fields or its line is too long.
  bool Next();
  const std::vector<std::string>& fields() const { return fields_; }
  const std::string& Text(size_t column) const { return fields_[column]; }
  bool Empty(size_t column) const { return fields_[column].empty(); }
  double Number(size_t column) const;
  long long Integer(size_t column) const;
  SourceLocation At(size_t column) const;
  int line() const { return line_; }
  const std::string& file() const { return file_; }

 private:
  void ReadHeader();

  std::ifstream own_;
  std::istream* in_;
  std::string file_;
  CsvLimits limits_;
  std::vector<std::string> header_;
  std::vector<std::string> fields_;
  std::string text_;
  int line_ = 0;
};

class CsvTable {
 public:
  // Throws InputError when the file cannot be read, is empty, a row has the wrong number of
  // fields, or a line or the row count goes over `limits` (before it is read whole).
  static CsvTable Read(const std::filesystem::path& path, const CsvLimits& limits = {});
  static CsvTable Read(CsvReader& reader, const CsvLimits& limits = {});

  size_t rows() const { return rows_.size(); }
  // Index of a column; InputError naming the file when it is missing.
  size_t Column(const std::string& name) const;
  bool HasColumn(const std::string& name) const;
  const std::string& Text(size_t row, size_t column) const { return rows_[row][column]; }
  bool Empty(size_t row, size_t column) const { return rows_[row][column].empty(); }
  // A finite number; InputError at the field otherwise.
  double Number(size_t row, size_t column) const;
  long long Integer(size_t row, size_t column) const;
  // Where a field is, for messages.
  SourceLocation At(size_t row, size_t column) const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> lines_;
};

}  // namespace throwcam

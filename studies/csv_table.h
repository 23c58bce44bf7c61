// Reading the CSV files throwcam writes (and users bring: observed tracks): a header row, then
// rows of plain comma-separated fields. Every problem is an InputError at file:line:column.
#pragma once

#include <filesystem>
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

class CsvTable {
 public:
  // Throws InputError when the file cannot be read, is empty, a row has the wrong number of
  // fields, or a line or the row count goes over `limits` (before it is read whole).
  static CsvTable Read(const std::filesystem::path& path, const CsvLimits& limits = {});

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

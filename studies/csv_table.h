// Reading the CSV files throwcam writes (and users bring: observed tracks): a header row, then
// rows of plain comma-separated fields. Every problem is an InputError at file:line:column.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "studies/study_error.h"

namespace throwcam {

class CsvTable {
 public:
  // Throws InputError when the file cannot be read, is empty, or a row has the wrong number of
  // fields.
  static CsvTable Read(const std::filesystem::path& path);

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

#include "studies/csv_table.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace throwcam {
namespace {

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  for (char c : line) {
    if (c == ',') {
      out.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  out.push_back(field);
  return out;
}

// One line into `line`, reading at most max_bytes + 1 bytes of it: false at the end of the
// file; InputError at the line when it is longer than max_bytes.
bool ReadLine(std::istream& in, std::string& line, size_t max_bytes, const std::string& file,
              int number) {
  line.clear();
  for (int c = in.get(); c != EOF; c = in.get()) {
    if (c == '\n') return true;
    if (line.size() == max_bytes) {
      throw InputError(SourceLocation{file, number, static_cast<int>(max_bytes) + 1},
                       "line longer than " + std::to_string(max_bytes) +
                           " bytes: not a CSV file throwcam reads");
    }
    line += static_cast<char>(c);
  }
  return !line.empty();
}

}  // namespace

CsvTable CsvTable::Read(const std::filesystem::path& path, const CsvLimits& limits) {
  CsvTable t;
  t.file_ = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{t.file_, 0, 0}, "cannot read this file");
  std::string line;
  if (!ReadLine(in, line, limits.max_line_bytes, t.file_, 1) || line.empty()) {
    throw InputError(SourceLocation{t.file_, 1, 1}, "empty file: a CSV header row is expected");
  }
  t.header_ = SplitFields(line);
  int number = 1;
  while (ReadLine(in, line, limits.max_line_bytes, t.file_, number + 1)) {
    ++number;
    if (line.empty() || line == "\r") continue;
    if (t.rows_.size() == limits.max_rows) {
      throw InputError(SourceLocation{t.file_, number, 1},
                       "more than " + std::to_string(limits.max_rows) +
                           " rows, the most a CSV input may hold");
    }
    std::vector<std::string> fields = SplitFields(line);
    if (fields.size() != t.header_.size()) {
      throw InputError(SourceLocation{t.file_, number, 1},
                       "row has " + std::to_string(fields.size()) + " fields, the header " +
                           std::to_string(t.header_.size()));
    }
    t.rows_.push_back(std::move(fields));
    t.lines_.push_back(number);
  }
  return t;
}

bool CsvTable::HasColumn(const std::string& name) const {
  for (const std::string& h : header_)
    if (h == name) return true;
  return false;
}

size_t CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return i;
  throw InputError(SourceLocation{file_, 1, 1}, "no column '" + name + "' in the header");
}

SourceLocation CsvTable::At(size_t row, size_t column) const {
  int col = 1;
  for (size_t i = 0; i < column; ++i) col += static_cast<int>(rows_[row][i].size()) + 1;
  return SourceLocation{file_, lines_[row], col};
}

double CsvTable::Number(size_t row, size_t column) const {
  const std::string& s = rows_[row][column];
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (s.empty() || used != s.size() || !std::isfinite(v)) {
    throw InputError(At(row, column),
                     "'" + header_[column] + "' must be a finite number, found '" + s + "'");
  }
  return v;
}

long long CsvTable::Integer(size_t row, size_t column) const {
  const std::string& s = rows_[row][column];
  size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (s.empty() || used != s.size()) {
    throw InputError(At(row, column),
                     "'" + header_[column] + "' must be an integer, found '" + s + "'");
  }
  return v;
}

}  // namespace throwcam

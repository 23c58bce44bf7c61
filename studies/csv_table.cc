#include "studies/csv_table.h"

#include <algorithm>
#include <cmath>

namespace throwcam {
namespace {

void SplitFields(const std::string& line, std::vector<std::string>& out) {
  out.clear();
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

bool HasName(const std::vector<std::string>& header, const std::string& name) {
  return std::find(header.begin(), header.end(), name) != header.end();
}

size_t FindColumn(const std::vector<std::string>& header, const std::string& name,
                  const std::string& file) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it != header.end()) return static_cast<size_t>(it - header.begin());
  throw InputError(SourceLocation{file, 1, 1}, "no column '" + name + "' in the header");
}

int ColumnOf(const std::vector<std::string>& fields, size_t column) {
  int col = 1;
  for (size_t i = 0; i < column; ++i) col += static_cast<int>(fields[i].size()) + 1;
  return col;
}

double NumberAt(const std::string& s, const std::string& name, const SourceLocation& at) {
  const std::optional<double> v = ParseFiniteNumber(s);
  if (!v) throw InputError(at, "'" + name + "' must be a finite number, found '" + s + "'");
  return *v;
}

long long IntegerAt(const std::string& s, const std::string& name, const SourceLocation& at) {
  const std::optional<long long> v = ParseInteger(s);
  if (!v) throw InputError(at, "'" + name + "' must be an integer, found '" + s + "'");
  return *v;
}

}  // namespace

std::optional<double> ParseFiniteNumber(const std::string& text) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (text.empty() || used != text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> ParseInteger(const std::string& text) {
  size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (text.empty() || used != text.size()) return std::nullopt;
  return v;
}

CsvReader::CsvReader(const std::filesystem::path& path, const CsvLimits& limits)
    : own_(path, std::ios::binary), in_(&own_), file_(path.string()), limits_(limits) {
  if (!own_) throw InputError(SourceLocation{file_, 0, 0}, "cannot read this file");
  ReadHeader();
}

CsvReader::CsvReader(std::istream& in, std::string file, const CsvLimits& limits)
    : in_(&in), file_(std::move(file)), limits_(limits) {
  ReadHeader();
}

void CsvReader::ReadHeader() {
  if (!ReadLine(*in_, text_, limits_.max_line_bytes, file_, 1) || text_.empty()) {
    throw InputError(SourceLocation{file_, 1, 1}, "empty file: a CSV header row is expected");
  }
  line_ = 1;
  SplitFields(text_, header_);
}

bool CsvReader::Next() {
  for (;;) {
    if (!ReadLine(*in_, text_, limits_.max_line_bytes, file_, line_ + 1)) return false;
    ++line_;
    if (text_.empty() || text_ == "\r") continue;
    SplitFields(text_, fields_);
    if (fields_.size() != header_.size()) {
      throw InputError(SourceLocation{file_, line_, 1},
                       "row has " + std::to_string(fields_.size()) + " fields, the header " +
                           std::to_string(header_.size()));
    }
    return true;
  }
}

size_t CsvReader::Column(const std::string& name) const { return FindColumn(header_, name, file_); }

bool CsvReader::HasColumn(const std::string& name) const { return HasName(header_, name); }

SourceLocation CsvReader::At(size_t column) const {
  return SourceLocation{file_, line_, ColumnOf(fields_, column)};
}

double CsvReader::Number(size_t column) const {
  return NumberAt(fields_[column], header_[column], At(column));
}

long long CsvReader::Integer(size_t column) const {
  return IntegerAt(fields_[column], header_[column], At(column));
}

CsvTable CsvTable::Read(const std::filesystem::path& path, const CsvLimits& limits) {
  CsvReader reader(path, limits);
  return Read(reader, limits);
}

CsvTable CsvTable::Read(CsvReader& reader, const CsvLimits& limits) {
  CsvTable t;
  t.file_ = reader.file();
  t.header_ = reader.header();
  while (reader.Next()) {
    if (t.rows_.size() == limits.max_rows) {
      throw InputError(SourceLocation{t.file_, reader.line(), 1},
                       "more than " + std::to_string(limits.max_rows) +
                           " rows, the most a CSV input may hold");
    }
    t.rows_.push_back(reader.fields());
    t.lines_.push_back(reader.line());
  }
  return t;
}

bool CsvTable::HasColumn(const std::string& name) const { return HasName(header_, name); }

size_t CsvTable::Column(const std::string& name) const { return FindColumn(header_, name, file_); }

SourceLocation CsvTable::At(size_t row, size_t column) const {
  return SourceLocation{file_, lines_[row], ColumnOf(rows_[row], column)};
}

double CsvTable::Number(size_t row, size_t column) const {
  return NumberAt(rows_[row][column], header_[column], At(row, column));
}

long long CsvTable::Integer(size_t row, size_t column) const {
  return IntegerAt(rows_[row][column], header_[column], At(row, column));
}

}  // namespace throwcam

// Minimal deterministic CSV writing: fixed formats so that the same numbers always give the
// same bytes. A CsvWriter builds its text in memory; a CsvFile streams its rows to a file as
// they come, so that long runs write in bounded memory.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace throwcam {

class CsvWriter {
 public:
  // With a `sink`, finished rows go there in 64 KiB blocks (Flush() sends the rest).
  explicit CsvWriter(const std::string& header, std::ostream* sink = nullptr)
      : text_(header + "\n"), sink_(sink) {}

  CsvWriter& Int(long long v) {
    Sep();
    text_ += std::to_string(v);
    return *this;
  }
  // Fixed-point with `decimals` digits ("%.9f" for metres keeps nanometres).
  CsvWriter& Fixed(double v, int decimals) {
    Sep();
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, v);
    text_ += buffer;
    return *this;
  }
  // Scientific with `digits` after the point ("%.4e": values across many decades).
  CsvWriter& Sci(double v, int digits) {
    Sep();
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*e", digits, v);
    text_ += buffer;
    return *this;
  }
  CsvWriter& Text(std::string_view v) {
    Sep();
    text_ += v;
    return *this;
  }
  void EndRow() {
    text_ += "\n";
    first_ = true;
    if (sink_ && text_.size() >= (64u << 10)) Flush();
  }
  void Flush() {
    if (!sink_) return;
    *sink_ << text_;
    text_.clear();
  }
  // The text not yet sent to the sink (all of it without one).
  const std::string& str() const { return text_; }

 private:
  void Sep() {
    if (!first_) text_ += ",";
    first_ = false;
  }
  std::string text_;
  std::ostream* sink_;
  bool first_ = true;
};

// A CSV file written row by row.
class CsvFile {
 public:
  CsvFile(const std::filesystem::path& path, const std::string& header)
      : path_(path), out_(path, std::ios::binary), writer_(header, &out_) {}
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  CsvWriter& row() { return writer_; }
  // Writes the rest; throws when the file could not be written.
  void Close() {
    writer_.Flush();
    out_.close();
    if (!out_) throw std::runtime_error("cannot write " + path_.string());
  }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  CsvWriter writer_;
};

}  // namespace throwcam

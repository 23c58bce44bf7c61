// Minimal deterministic CSV writing: fixed formats so that the same numbers always give the
// same bytes.
#pragma once

#include <cstdio>
#include <string>

namespace throwcam {

class CsvWriter {
 public:
  explicit CsvWriter(const std::string& header) : text_(header + "\n") {}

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
  CsvWriter& Text(const std::string& v) {
    Sep();
    text_ += v;
    return *this;
  }
  void EndRow() {
    text_ += "\n";
    first_ = true;
  }
  const std::string& str() const { return text_; }

 private:
  void Sep() {
    if (!first_) text_ += ",";
    first_ = false;
  }
  std::string text_;
  bool first_ = true;
};

}  // namespace throwcam

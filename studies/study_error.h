// A bad study file (or other user input): what() is "file:line:col: message".
#pragma once

#include <string>

#include "core/check.h"

namespace throwcam {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 = unknown
  int column = 0;  // 1-based

  std::string ToString() const {
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

class InputError : public Error {
 public:
  InputError(const SourceLocation& where, const std::string& message)
      : Error(where.ToString() + ": " + message), where_(where), message_(message) {}
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace throwcam

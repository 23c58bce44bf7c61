// A bad study file (or other user input): what() is "file:line:col: message".
#pragma once

#include <map>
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

// 'name', as messages quote what the user wrote.
inline std::string Quote(const std::string& s) { return "'" + s + "'"; }

// Where each field of a loaded study came from, by dotted path ("cameras[2].look_at_m").
struct SourceMap {
  std::string file;
  std::map<std::string, SourceLocation> fields;

  // The field's place; the file alone when the field was not in it (a default).
  SourceLocation At(const std::string& path) const {
    auto it = fields.find(path);
    if (it != fields.end()) return it->second;
    return SourceLocation{file, 0, 0};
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

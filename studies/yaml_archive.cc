#include "studies/yaml_archive.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <system_error>

namespace throwcam {
namespace {


// The scalar's text, or an error naming what was found instead.
std::string ScalarText(const YAML::Node& node, const std::string& path, const char* expected,
                       const SourceMap& source) {
  if (!node.IsScalar()) {
    const char* found = node.IsSequence() ? "a list" : node.IsMap() ? "a map" : "nothing";
    throw InputError(Locate(source, node.Mark()),
                     Quote(path) + " must be " + expected + ", found " + found);
  }
  if (node.Tag() == "!") {  // a quoted scalar is a string, even if it looks like a number
    throw InputError(
        Locate(source, node.Mark()),
        Quote(path) + " must be " + expected + ", found the string \"" + node.Scalar() + "\"");
  }
  return node.Scalar();
}

template <class T>
bool ParseWhole(const std::string& text, T& value) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end && begin != end;
}

}  // namespace

std::string FormatDouble(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  std::string s(buffer, ptr);
  // Keep it a YAML float: "2" would read back as an integer-looking scalar; "2.0" is clearer.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string DescribeRange(const Spec& spec) {
  // Bounds print as people write them: "> 0", "<= 255", "<= 1e+07".
  auto bound = [](double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.10g", v);
    return std::string(buffer);
  };
  std::string lo;
  std::string hi;
  if (std::isfinite(spec.min)) lo = (spec.min_exclusive ? "> " : ">= ") + bound(spec.min);
  if (std::isfinite(spec.max)) hi = (spec.max_exclusive ? "< " : "<= ") + bound(spec.max);
  if (lo.empty()) return hi.empty() ? "finite" : hi;
  return hi.empty() ? lo : lo + " and " + hi;
}

void YamlReader::Finish() const {
  std::map<std::string, int> counts;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YAML::Node key = it->first;
    const std::string name = key.IsScalar() ? key.Scalar() : "?";
    if (++counts[name] > 1) Fail(key.Mark(), "duplicate key " + Quote(Join(name.c_str())));
    if (!seen_.count(name)) {
      std::string known;
      for (const std::string& s : seen_) known += (known.empty() ? "" : ", ") + s;
      const std::string where = path_.empty() ? "at the top level" : "in " + Quote(path_);
      Fail(key.Mark(), "unknown key " + Quote(name) + " " + where + " (known: " + known + ")");
    }
  }
  if (!missing_.empty()) Fail(node_.Mark(), "missing required field " + Quote(missing_));
}

void YamlReader::Read(const YAML::Node& node, double& value, const Spec& spec,
                      const std::string& path) {
  const std::string text = ScalarText(node, path, "a number", *source_);
  double parsed = 0.0;
  const bool ok = ParseWhole(text, parsed);
  if (!ok) {
    static const std::set<std::string> kSpecial = {".nan", ".NaN",  ".NAN",  ".inf",  ".Inf",
                                                   ".INF", "-.inf", "-.Inf", "-.INF", "+.inf",
                                                   "nan",  "NaN",   "inf",   "-inf"};
    if (kSpecial.count(text)) {
      Fail(node.Mark(), Quote(path) + " must be a finite number, found " + text);
    }
    Fail(node.Mark(), Quote(path) + " must be a number, found " + Quote(text));
  }
  if (!std::isfinite(parsed)) {
    Fail(node.Mark(), Quote(path) + " must be a finite number, found " + text);
  }
  if (!spec.Accepts(parsed)) {
    Fail(node.Mark(), Quote(path) + " must be " + DescribeRange(spec) + ", found " + text);
  }
  value = parsed;
}

void YamlReader::Read(const YAML::Node& node, std::int64_t& value, const Spec& spec,
                      const std::string& path) {
  const std::string text = ScalarText(node, path, "an integer", *source_);
  std::int64_t parsed = 0;
  if (!ParseWhole(text, parsed)) {
    Fail(node.Mark(), Quote(path) + " must be an integer, found " + Quote(text));
  }
  if (!spec.Accepts(static_cast<double>(parsed))) {
    Fail(node.Mark(), Quote(path) + " must be " + DescribeRange(spec) + ", found " + text);
  }
  value = parsed;
}

void YamlReader::Read(const YAML::Node& node, int& value, const Spec& spec,
                      const std::string& path) {
  std::int64_t wide = 0;
  Read(node, wide, spec, path);
  if (wide < -2147483647LL || wide > 2147483647LL) {
    Fail(node.Mark(), Quote(path) + " is too large");
  }
  value = static_cast<int>(wide);
}

void YamlReader::Read(const YAML::Node& node, bool& value, const Spec& /*spec*/,
                      const std::string& path) {
  const std::string text = ScalarText(node, path, "true or false", *source_);
  if (text == "true") {
    value = true;
  } else if (text == "false") {
    value = false;
  } else {
    Fail(node.Mark(), Quote(path) + " must be true or false, found " + Quote(text));
  }
}

void YamlReader::Read(const YAML::Node& node, std::string& value, const Spec& spec,
                      const std::string& path) {
  if (!node.IsScalar()) Fail(node.Mark(), Quote(path) + " must be a text value");
  value = node.Scalar();
  if (spec.required && value.empty()) Fail(node.Mark(), Quote(path) + " must not be empty");
}

}  // namespace throwcam

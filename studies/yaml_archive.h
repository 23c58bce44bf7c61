// The archives that read, write and document option structs from their Serialize() lists:
//   YamlReader  - loads a YAML map into a struct, with file:line:col errors for unknown keys,
//                 wrong types, missing required fields and out-of-range values;
//   YamlWriter  - writes a struct back as YAML (study.resolved.yaml);
//   DocsWriter  - lists every parameter with its type, default, range and meaning.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/enum_names.h"
#include "core/params.h"
#include "core/types.h"
#include "studies/study_error.h"

namespace throwcam {

template <class T, class Archive>
concept Serializable = requires(T& t, Archive& a) {
  t.Serialize(a);
};

// A section that may also be given as one word (`rig: ideal`): T::FromPreset(name) makes it,
// PresetName() names it back (empty when it is no preset), PresetNames() lists them.
template <class T>
concept HasPresets = requires(const T& t, std::string_view name) {
  { T::FromPreset(name) } -> std::same_as<std::optional<T>>;
  { t.PresetName() } -> std::same_as<std::optional<std::string>>;
  { T::PresetNames() } -> std::same_as<std::vector<std::string>>;
};

// Shortest text that reads back as the same double ("0.0322", not "0.032199999999999999").
std::string FormatDouble(double value);
std::string DescribeRange(const Spec& spec);

// Where a YAML node is in `source`'s file.
inline SourceLocation Locate(const SourceMap& source, const YAML::Mark& mark) {
  if (mark.line < 0) return SourceLocation{source.file, 0, 0};
  return SourceLocation{source.file, mark.line + 1, mark.column + 1};
}

class YamlReader {
 public:
  YamlReader(const YAML::Node& map, SourceMap* source, std::string path)
      : node_(map), source_(source), path_(std::move(path)) {}

  template <class T>
  void Field(const char* key, T& value, const Spec& spec, const char* /*doc*/) {
    seen_.insert(key);
    const YAML::Node child = node_[key];
    const std::string path = Join(key);
    if (!child.IsDefined()) {
      // Reported by Finish(), after unknown keys: a misspelt key explains a missing one.
      if (spec.required && missing_.empty()) missing_ = path;
      return;
    }
    source_->fields[path] = Locate(*source_, child.Mark());
    Read(child, value, spec, path);
  }

  // Unknown and duplicate keys are errors: a typo must not silently fall back to a default.
  void Finish() const;

  // Reads a whole document into `value`; the top level must be a map.
  template <class T>
  static void Load(const YAML::Node& root, T& value, SourceMap* source) {
    if (!root.IsMap()) {
      throw InputError(Locate(*source, root.Mark()).line > 0 ? Locate(*source, root.Mark())
                                                            : SourceLocation{source->file, 1, 1},
                       "a study file must be a YAML map of sections");
    }
    YamlReader reader(root, source, "");
    value.Serialize(reader);
    reader.Finish();
  }

 private:
  std::string Join(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& message) const {
    throw InputError(Locate(*source_, mark), message);
  }

  void Read(const YAML::Node& node, double& value, const Spec& spec, const std::string& path);
  void Read(const YAML::Node& node, int& value, const Spec& spec, const std::string& path);
  void Read(const YAML::Node& node, std::int64_t& value, const Spec& spec, const std::string& path);
  void Read(const YAML::Node& node, bool& value, const Spec& spec, const std::string& path);
  void Read(const YAML::Node& node, std::string& value, const Spec& spec, const std::string& path);
  void Read(const YAML::Node& node, Vec3& value, const Spec& spec, const std::string& path) {
    std::array<double, 3> a{};
    Read(node, a, spec, path);
    value = Vec3(a[0], a[1], a[2]);
  }
  template <NamedEnum E>
  void Read(const YAML::Node& node, E& value, const Spec& /*spec*/, const std::string& path) {
    if (!node.IsScalar()) Fail(node.Mark(), "'" + path + "' must be " + EnumChoices<E>());
    const std::optional<E> parsed = ParseEnum<E>(node.Scalar());
    if (!parsed) {
      Fail(node.Mark(),
           "'" + path + "' must be " + EnumChoices<E>() + ", found '" + node.Scalar() + "'");
    }
    value = *parsed;
  }
  template <class T, size_t N>
  void Read(const YAML::Node& node, std::array<T, N>& value, const Spec& spec,
            const std::string& path) {
    if (!node.IsSequence() || node.size() != N) {
      Fail(node.Mark(), "'" + path + "' must be a list of " + std::to_string(N) + " values");
    }
    for (size_t i = 0; i < N; ++i) {
      Read(node[i], value[i], spec, path + "[" + std::to_string(i) + "]");
    }
  }
  template <class T>
  void Read(const YAML::Node& node, std::optional<T>& value, const Spec& spec,
            const std::string& path) {
    T inner{};
    Read(node, inner, spec, path);
    value = std::move(inner);
  }
  template <class T>
  void Read(const YAML::Node& node, std::vector<T>& value, const Spec& spec,
            const std::string& path) {
    if (!node.IsSequence()) Fail(node.Mark(), "'" + path + "' must be a list");
    value.clear();
    for (size_t i = 0; i < node.size(); ++i) {
      const std::string item_path = path + "[" + std::to_string(i) + "]";
      source_->fields[item_path] = Locate(*source_, node[i].Mark());
      T item{};
      Read(node[i], item, spec, item_path);
      value.push_back(std::move(item));
    }
  }
  template <class T>
  requires Serializable<T, YamlReader>
  void Read(const YAML::Node& node, T& value, const Spec& /*spec*/, const std::string& path) {
    if constexpr (HasPresets<T>) {
      if (node.IsScalar()) {
        const std::optional<T> preset = T::FromPreset(node.Scalar());
        if (!preset) {
          std::string names;
          for (const std::string& n : T::PresetNames()) names += (names.empty() ? "'" : ", '") + n + "'";
          Fail(node.Mark(), "'" + path + "' must be a map of fields or " + names + ", found '" +
                                node.Scalar() + "'");
        }
        value = *preset;
        return;
      }
    }
    if (!node.IsMap()) Fail(node.Mark(), "'" + path + "' must be a map of fields");
    YamlReader reader(node, source_, path);
    value.Serialize(reader);
    reader.Finish();
  }

  YAML::Node node_;
  SourceMap* source_;
  std::string path_;
  std::set<std::string> seen_;
  std::string missing_;
};

class YamlWriter {
 public:
  YamlWriter() : node_(YAML::NodeType::Map) {}

  template <class T>
  void Field(const char* key, const T& value, const Spec& /*spec*/, const char* /*doc*/) {
    if constexpr (IsOptional<T>::value) {
      if (value) node_[key] = ToNode(*value);
    } else {
      node_[key] = ToNode(value);
    }
  }

  template <class T>
  static std::string Write(T& value) {
    YamlWriter writer;
    value.Serialize(writer);
    YAML::Emitter out;
    out << writer.node_;
    return std::string(out.c_str()) + "\n";
  }

 private:
  template <class T>
  struct IsOptional : std::false_type {};
  template <class T>
  struct IsOptional<std::optional<T>> : std::true_type {};

  static YAML::Node ToNode(double v) { return YAML::Node(FormatDouble(v)); }
  static YAML::Node ToNode(int v) { return YAML::Node(v); }
  static YAML::Node ToNode(std::int64_t v) { return YAML::Node(v); }
  static YAML::Node ToNode(bool v) { return YAML::Node(v); }
  static YAML::Node ToNode(const std::string& v) { return YAML::Node(v); }
  template <NamedEnum E>
  static YAML::Node ToNode(E v) {
    return YAML::Node(std::string(ToString(v)));
  }
  static YAML::Node ToNode(const Vec3& v) {
    return ToNode(std::array<double, 3>{v.x(), v.y(), v.z()});
  }
  template <class T, size_t N>
  static YAML::Node ToNode(const std::array<T, N>& v) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const T& x : v) n.push_back(ToNode(x));
    n.SetStyle(YAML::EmitterStyle::Flow);
    return n;
  }
  template <class T>
  static YAML::Node ToNode(const std::vector<T>& v) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const T& x : v) n.push_back(ToNode(x));
    return n;
  }
  template <class T>
  requires Serializable<T, YamlWriter>
  static YAML::Node ToNode(const T& v) {
    if constexpr (HasPresets<T>) {
      if (const std::optional<std::string> preset = v.PresetName()) return YAML::Node(*preset);
    }
    YamlWriter writer;
    const_cast<T&>(v).Serialize(writer);  // Serialize is shared with the reader: not const
    return writer.node_;
  }

  YAML::Node node_;
};

// One row per parameter: dotted path, type, default, accepted range, meaning.
struct ParameterRow {
  std::string path;
  std::string type;
  std::string default_value;
  std::string range;
  std::string doc;
  bool required = false;
};

class DocsWriter {
 public:
  explicit DocsWriter(std::string path, std::vector<ParameterRow>* rows)
      : path_(std::move(path)), rows_(rows) {}

  template <class T>
  void Field(const char* key, const T& value, const Spec& spec, const char* doc) {
    const std::string path = path_.empty() ? key : path_ + "." + key;
    Describe(path, value, spec, doc);
  }

  template <class T>
  static std::vector<ParameterRow> List(T& value) {
    std::vector<ParameterRow> rows;
    DocsWriter docs("", &rows);
    value.Serialize(docs);
    return rows;
  }

 private:
  template <class T>
  void Describe(const std::string& path, const T& value, const Spec& spec, const char* doc) {
    if constexpr (Serializable<T, DocsWriter>) {
      rows_->push_back({path, "section", "", "", doc, spec.required});
      DocsWriter inner(path, rows_);
      const_cast<T&>(value).Serialize(inner);
    } else {
      rows_->push_back(
          {path, TypeName(value), DefaultText(value), RangeText(value, spec), doc, spec.required});
    }
  }
  template <class T>
  void Describe(const std::string& path, const std::optional<T>& value, const Spec& spec,
                const char* doc) {
    const size_t first = rows_->size();
    Describe(path, value ? *value : T{}, spec, doc);
    (*rows_)[first].type += " (optional)";
    if (!value) (*rows_)[first].default_value = "-";
  }
  template <class T>
  void Describe(const std::string& path, const std::vector<T>& value, const Spec& spec,
                const char* doc) {
    if constexpr (Serializable<T, DocsWriter>) {
      rows_->push_back({path, "list", "[]", "", doc, spec.required});
      DocsWriter inner(path + "[]", rows_);
      T item{};
      item.Serialize(inner);
    } else {
      std::string d = "[";
      for (size_t i = 0; i < value.size(); ++i) d += (i ? ", " : "") + DefaultText(value[i]);
      rows_->push_back({path, "list", d + "]", RangeText(T{}, spec), doc, spec.required});
    }
  }

  static std::string TypeName(double) { return "number"; }
  static std::string TypeName(int) { return "integer"; }
  static std::string TypeName(std::int64_t) { return "integer"; }
  static std::string TypeName(bool) { return "bool"; }
  static std::string TypeName(const std::string&) { return "string"; }
  static std::string TypeName(const Vec3&) { return "[x, y, z]"; }
  template <NamedEnum E>
  static std::string TypeName(E) {
    return "choice";
  }
  template <class T, size_t N>
  static std::string TypeName(const std::array<T, N>&) {
    return "list of " + std::to_string(N);
  }
  static std::string DefaultText(double v) { return FormatDouble(v); }
  static std::string DefaultText(int v) { return std::to_string(v); }
  static std::string DefaultText(std::int64_t v) { return std::to_string(v); }
  static std::string DefaultText(bool v) { return v ? "true" : "false"; }
  static std::string DefaultText(const std::string& v) { return v.empty() ? "\"\"" : v; }
  template <NamedEnum E>
  static std::string DefaultText(E v) {
    return std::string(ToString(v));
  }
  static std::string DefaultText(const Vec3& v) {
    return "[" + FormatDouble(v.x()) + ", " + FormatDouble(v.y()) + ", " + FormatDouble(v.z()) +
           "]";
  }
  template <class T, size_t N>
  static std::string DefaultText(const std::array<T, N>& v) {
    std::string s = "[";
    for (size_t i = 0; i < N; ++i) s += (i ? ", " : "") + DefaultText(v[i]);
    return s + "]";
  }
  template <class T>
  static std::string RangeText(const T&, const Spec& spec) {
    if constexpr (NamedEnum<T>) {
      std::string names;
      for (const std::string& n : EnumNameList<T>()) names += (names.empty() ? "" : ", ") + n;
      return names;
    } else if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, bool>) {
      return "";
    } else {
      return DescribeRange(spec);
    }
  }

  std::string path_;
  std::vector<ParameterRow>* rows_;
};

}  // namespace throwcam

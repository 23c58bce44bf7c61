// Named enums: one table of names per enum drives ToString, ParseEnum, the list of choices in
// messages, the study archives and the command line. Specialise EnumNames<E> beside the enum:
//   template <> struct EnumNames<SensorKind> {
//     static constexpr std::array<std::pair<SensorKind, std::string_view>, 2> kNames = {
//         {{SensorKind::kImage, "image"}, {SensorKind::kAnalytic, "analytic"}}};
//   };
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace throwcam {

template <class E>
struct EnumNames;

template <class E>
concept NamedEnum = requires { EnumNames<E>::kNames; };

template <NamedEnum E>
std::string_view ToString(E value) {
  for (const auto& [v, name] : EnumNames<E>::kNames)
    if (v == value) return name;
  return "?";
}

template <NamedEnum E>
std::optional<E> ParseEnum(std::string_view text) {
  for (const auto& [v, name] : EnumNames<E>::kNames)
    if (name == text) return v;
  return std::nullopt;
}

template <NamedEnum E>
std::vector<std::string> EnumNameList() {
  std::vector<std::string> out;
  for (const auto& entry : EnumNames<E>::kNames) out.emplace_back(entry.second);
  return out;
}

// "'image' or 'analytic'", "'a', 'b' or 'c'": for messages.
template <NamedEnum E>
std::string EnumChoices() {
  const std::vector<std::string> names = EnumNameList<E>();
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += "'" + names[i] + "'";
  }
  return out;
}

// Named enums print by name (messages, test failures).
template <NamedEnum E>
std::ostream& operator<<(std::ostream& os, E value) {
  return os << ToString(value);
}

}  // namespace throwcam

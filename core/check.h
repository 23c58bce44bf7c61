// Broken preconditions throw throwcam::Error with the offending values in the message
// (Drake's DRAKE_THROW_UNLESS in spirit). Expected outcomes use std::optional / status enums.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace throwcam {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace internal {

template <typename... Args>
std::string JoinForMessage(const Args&... args) {
  std::ostringstream out;
  out.precision(17);
  ((out << ' ' << args), ...);
  return out.str();
}

}  // namespace internal
}  // namespace throwcam

// THROWCAM_CHECK(r > 0, "radius_m =", r) throws "check failed: r > 0: radius_m = -1 (file:line)".
#define THROWCAM_CHECK(condition, ...)                                                   \
  do {                                                                                   \
    if (!(condition)) {                                                                  \
      throw ::throwcam::Error(std::string("check failed: ") + #condition + ":" +         \
                              ::throwcam::internal::JoinForMessage(__VA_ARGS__) + " (" + \
                              __FILE__ + ":" + std::to_string(__LINE__) + ")");          \
    }                                                                                    \
  } while (false)

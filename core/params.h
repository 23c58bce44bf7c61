// How a parameter is declared. Option structs list their fields once, in a
// `template <class Archive> void Serialize(Archive& a)` member, as
//   a.Field("radius_m", radius_m, Spec().Required().Positive(), "sphere radius");
// That one declaration drives loading a study file (with file:line:col errors), writing the
// resolved study and printing the parameter table (Drake's Serialize in spirit). Archives
// live in studies/; libraries only see plain structs.
#pragma once

#include <limits>

namespace throwcam {

struct Spec {
  bool required = false;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;

  Spec& Required() {
    required = true;
    return *this;
  }
  Spec& Positive() {
    min = 0.0;
    min_exclusive = true;
    return *this;
  }
  Spec& NonNegative() {
    min = 0.0;
    min_exclusive = false;
    return *this;
  }
  Spec& AtLeast(double lo) {
    min = lo;
    min_exclusive = false;
    return *this;
  }
  Spec& Below(double hi) {
    max = hi;
    max_exclusive = true;
    return *this;
  }
  Spec& AtMost(double hi) {
    max = hi;
    max_exclusive = false;
    return *this;
  }
  Spec& InRange(double lo, double hi) { return AtLeast(lo).AtMost(hi); }

  bool Accepts(double value) const {
    if (!(value == value)) return false;  // NaN
    if (min_exclusive ? !(value > min) : !(value >= min)) return false;
    if (max_exclusive ? !(value < max) : !(value <= max)) return false;
    return true;
  }
};

}  // namespace throwcam

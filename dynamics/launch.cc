#include "dynamics/launch.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/check.h"
#include "core/random.h"

namespace throwcam {

Vec3 Launch::VelocityMS() const {
  const double az = DegToRad(azimuth_deg);
  const double inc = DegToRad(inclination_deg);
  return speed_m_s *
         Vec3(std::sin(az) * std::cos(inc), std::cos(az) * std::cos(inc), std::sin(inc));
}

namespace {
// Tag so that launch jitter never shares a random stream with other seeded draws.
constexpr std::uint64_t kLaunchStreamTag = 0x6c61756e6368ULL;  // "launch"
}  // namespace

Throw DrawThrow(const LaunchOptions& options, const ObjectProperties& object, std::uint64_t seed,
                int index) {
  THROWCAM_CHECK(index >= 0, "throw index =", index);
  Rng rng(seed ^ kLaunchStreamTag, static_cast<std::uint64_t>(index));
  Throw t;
  t.index = index;
  t.launch = options.nominal;
  t.object = object;
  const LaunchJitter& j = options.jitter;
  // Draw every component in a fixed order, even when its width is zero, so that adding one
  // jitter term does not reshuffle the others.
  t.launch.speed_m_s += rng.Symmetric(j.speed_m_s);
  t.launch.azimuth_deg += rng.Symmetric(j.azimuth_deg);
  t.launch.inclination_deg += rng.Symmetric(j.inclination_deg);
  for (int k = 0; k < 3; ++k) t.launch.spin_rad_s[k] += rng.Symmetric(j.spin_rad_s[k]);
  t.object.drag_coefficient =
      std::max(0.0, t.object.drag_coefficient + rng.Symmetric(j.drag_coefficient));
  return t;
}

std::vector<Throw> DrawThrows(const LaunchOptions& options, const ObjectProperties& object,
                              std::uint64_t seed) {
  std::vector<Throw> throws;
  throws.reserve(static_cast<size_t>(options.throws));
  for (int i = 0; i < options.throws; ++i) throws.push_back(DrawThrow(options, object, seed, i));
  return throws;
}

std::vector<Throw> SpreadThrows(const LaunchOptions& options, const ObjectProperties& object) {
  const LaunchJitter& j = options.jitter;
  // The jittered components, each as the change it makes at its upper end.
  std::vector<std::function<void(Throw&, double)>> parts;
  if (j.speed_m_s > 0) {
    parts.push_back([&](Throw& t, double s) { t.launch.speed_m_s += s * j.speed_m_s; });
  }
  if (j.azimuth_deg > 0) {
    parts.push_back([&](Throw& t, double s) { t.launch.azimuth_deg += s * j.azimuth_deg; });
  }
  if (j.inclination_deg > 0) {
    parts.push_back([&](Throw& t, double s) { t.launch.inclination_deg += s * j.inclination_deg; });
  }
  for (int k = 0; k < 3; ++k) {
    if (j.spin_rad_s[k] > 0) {
      parts.push_back(
          [&, k](Throw& t, double s) { t.launch.spin_rad_s[k] += s * j.spin_rad_s[k]; });
    }
  }
  if (j.drag_coefficient > 0) {
    parts.push_back([&](Throw& t, double s) {
      t.object.drag_coefficient = std::max(0.0, t.object.drag_coefficient + s * j.drag_coefficient);
    });
  }
  std::vector<Throw> out;
  const auto add = [&](const std::vector<double>& signs) {
    Throw t;
    t.index = static_cast<int>(out.size());
    t.launch = options.nominal;
    t.object = object;
    for (size_t i = 0; i < parts.size(); ++i) {
      if (signs[i] != 0) parts[i](t, signs[i]);
    }
    out.push_back(t);
  };
  const size_t d = parts.size();
  if (d == 0) return out;
  if (d <= 4) {
    for (unsigned corner = 0; corner < (1u << d); ++corner) {
      std::vector<double> signs(d);
      for (size_t i = 0; i < d; ++i) signs[i] = (corner >> i) & 1u ? 1.0 : -1.0;
      add(signs);
    }
    return out;
  }
  for (size_t i = 0; i < d; ++i) {
    for (double s : {-1.0, 1.0}) {
      std::vector<double> signs(d, 0.0);
      signs[i] = s;
      add(signs);
    }
  }
  add(std::vector<double>(d, -1.0));
  add(std::vector<double>(d, 1.0));
  return out;
}

}  // namespace throwcam

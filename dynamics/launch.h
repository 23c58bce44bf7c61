// Launch state of a throw and the seeded jitter that makes a set of throws.
#pragma once

#include <cstdint>
#include <vector>

#include "core/params.h"
#include "core/types.h"
#include "dynamics/object.h"

namespace throwcam {

struct Launch {
  Vec3 position_m = Vec3::Zero();
  double speed_m_s = 11.0;
  double azimuth_deg = 0.0;      // heading in the X-Y plane, from +Y toward +X
  double inclination_deg = 8.0;  // above the X-Y plane
  Vec3 spin_rad_s = Vec3::Zero();

  // v = speed (sin az cos inc, cos az cos inc, sin inc)   (docs/architecture.md)
  Vec3 VelocityMS() const;
};

// Each throw draws uniformly within +/- these half-widths around the nominal launch.
struct LaunchJitter {
  double speed_m_s = 0.0;
  double azimuth_deg = 0.0;
  double inclination_deg = 0.0;
  Vec3 spin_rad_s = Vec3::Zero();  // per component
  double drag_coefficient = 0.0;   // per-throw drag variation (realistic regimes)

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("speed_m_s", speed_m_s, Spec().NonNegative(), "+/- launch speed");
    a.Field("azimuth_deg", azimuth_deg, Spec().InRange(0, 90), "+/- azimuth");
    a.Field("inclination_deg", inclination_deg, Spec().InRange(0, 90), "+/- inclination");
    a.Field("spin_rad_s", spin_rad_s, Spec().NonNegative(), "+/- spin, per component");
    a.Field("drag_coefficient", drag_coefficient, Spec().NonNegative(), "+/- drag coefficient");
  }
};

// The study's `launch` section: the nominal launch, its jitter and the number of throws.
struct LaunchOptions {
  Launch nominal;
  LaunchJitter jitter;
  int throws = 50;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("position_m", nominal.position_m, Spec(), "launch point in the world frame");
    a.Field("speed_m_s", nominal.speed_m_s, Spec().Required().Positive(), "launch speed");
    a.Field("azimuth_deg", nominal.azimuth_deg, Spec().InRange(-180, 180),
            "heading in the X-Y plane from +Y toward +X");
    a.Field("inclination_deg", nominal.inclination_deg, Spec().InRange(-89, 89),
            "angle above the X-Y plane");
    a.Field("spin_rad_s", nominal.spin_rad_s, Spec(), "spin vector (Magnus lift)");
    a.Field("jitter", jitter, Spec(), "uniform jitter between throws");
    a.Field("throws", throws, Spec().InRange(1, 10000000), "number of throws");
  }
};

// One throw: its launch and the object as flown (drag may vary between throws).
struct Throw {
  int index = 0;
  Launch launch;
  ObjectProperties object;
};

// Throw i draws from Rng(seed, i) only, so any subset of throws can be made independently
// (threads, shards) with the same result.
Throw DrawThrow(const LaunchOptions& options, const ObjectProperties& object, std::uint64_t seed,
                int index);
std::vector<Throw> DrawThrows(const LaunchOptions& options, const ObjectProperties& object,
                              std::uint64_t seed);

// The launches at the edges of the jitter box, where the ball's path is furthest from the
// nominal one: every corner over the jittered components when there are at most four (2^d
// throws), else each component alone at either end and all of them at once at either end
// (2d + 2). Components without jitter stay nominal; no jitter at all gives none.
std::vector<Throw> SpreadThrows(const LaunchOptions& options, const ObjectProperties& object);

}  // namespace throwcam

#include "world/generated_plant.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"

namespace throwcam {
namespace {

constexpr std::uint64_t kPlantTag = 0x706c616e74ULL;  // "plant"

// Distance from the box's footprint (a circle around its centre) to the flight.
bool ClearOfFlight(const Vec3& center, const Vec3& size, const std::vector<Vec3>& flight,
                   double clear) {
  const double reach = 0.5 * std::hypot(size.x(), size.y()) + clear;
  for (const Vec3& p : flight) {
    if (std::hypot(p.x() - center.x(), p.y() - center.y()) < reach &&
        p.z() > center.z() - 0.5 * size.z() - clear && p.z() < center.z() + 0.5 * size.z() + clear) {
      return false;
    }
  }
  return true;
}

std::array<int, 3> Clamp(const Vec3& c) {
  return {static_cast<int>(std::clamp(std::lround(c.x()), 0L, 255L)),
          static_cast<int>(std::clamp(std::lround(c.y()), 0L, 255L)),
          static_cast<int>(std::clamp(std::lround(c.z()), 0L, 255L))};
}

}  // namespace

std::vector<BoxSpec> GeneratePlant(const GeneratedPlantSpec& spec, const FloorSpec& floor,
                                   const WallsSpec& walls, const std::vector<Vec3>& flight,
                                   const std::array<int, 3>& ball_rgb) {
  Rng rng(static_cast<std::uint64_t>(spec.seed) ^ kPlantTag, 0);
  std::vector<BoxSpec> out;
  const double d = walls.distance_m;
  // Racks: 2 m tall shelving, 0.5 m deep, 1-3 m long, with their backs to a wall.
  for (int i = 0, tries = 0; i < spec.racks && tries < 100 * (spec.racks + 1); ++tries) {
    BoxSpec rack;
    rack.name = "rack-" + std::to_string(i + 1);
    const int wall = static_cast<int>(rng.Bits() % 4);
    const double length = rng.Uniform(1.0, 3.0);
    const double along = rng.Uniform(-d + 0.5 * length, d - 0.5 * length);
    const double height = rng.Uniform(1.6, 2.4);
    const double inset = rng.Uniform(0.3, std::max(0.31, 0.6 * d));
    const double across = d - inset;
    rack.size_m = Vec3(length, 0.5, height);
    rack.yaw_deg = wall < 2 ? 0.0 : 90.0;
    const double sign = wall % 2 == 0 ? 1.0 : -1.0;
    rack.center_m = wall < 2 ? Vec3(along, sign * across, floor.z_m + 0.5 * height)
                             : Vec3(sign * across, along, floor.z_m + 0.5 * height);
    const Vec3 footprint = wall < 2 ? rack.size_m : Vec3(0.5, length, height);
    if (!ClearOfFlight(rack.center_m, footprint, flight, spec.keep_clear_m)) continue;
    rack.color_rgb = Clamp(Vec3(rng.Uniform(150, 230), rng.Uniform(60, 110), rng.Uniform(20, 60)));
    TextureSpec shelves;
    shelves.pattern = TexturePattern::kStripes;
    shelves.scale_m = rng.Uniform(0.3, 0.5);
    shelves.color2_rgb = Clamp(Vec3(rng.Uniform(60, 120), rng.Uniform(60, 120), rng.Uniform(60, 120)));
    rack.texture = shelves;
    out.push_back(rack);
    ++i;
  }
  // Crates: cardboard, grey and blue boxes, one in six of the ball's hue.
  for (int i = 0, tries = 0; i < spec.crates && tries < 100 * (spec.crates + 1); ++tries) {
    BoxSpec crate;
    crate.name = "crate-" + std::to_string(i + 1);
    crate.size_m = Vec3(rng.Uniform(0.25, 0.7), rng.Uniform(0.25, 0.7), rng.Uniform(0.2, 0.8));
    const double x = rng.Uniform(-d + 0.5, d - 0.5);
    const double y = rng.Uniform(-d + 0.5, d - 0.5);
    crate.center_m = Vec3(x, y, floor.z_m + 0.5 * crate.size_m.z());
    crate.yaw_deg = rng.Uniform(-45, 45);
    const int kind = static_cast<int>(rng.Bits() % 6);
    const Vec3 ball(ball_rgb[0], ball_rgb[1], ball_rgb[2]);
    const Vec3 colours[6] = {Vec3(176, 132, 84),  Vec3(150, 110, 70), Vec3(120, 125, 130),
                             Vec3(60, 90, 160),   Vec3(200, 200, 195), ball};
    const double shade = rng.Uniform(0.85, 1.1);
    if (!ClearOfFlight(crate.center_m, crate.size_m, flight, spec.keep_clear_m)) continue;
    crate.color_rgb = Clamp(shade * colours[kind]);
    out.push_back(crate);
    ++i;
  }
  return out;
}

}  // namespace throwcam

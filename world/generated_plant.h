// A seeded random plant: shelving racks along the hall's walls and crates on the floor, some
// of the thrown ball's own hue, all clear of the flight.
#pragma once

#include <array>
#include <vector>

#include "world/plant.h"

namespace throwcam {

// `flight`: points of the nominal flight (nothing is placed within keep_clear_m of them).
std::vector<BoxSpec> GeneratePlant(const GeneratedPlantSpec& spec, const FloorSpec& floor,
                                   const WallsSpec& walls, const std::vector<Vec3>& flight,
                                   const std::array<int, 3>& ball_rgb);

}  // namespace throwcam

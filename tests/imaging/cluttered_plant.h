// A cluttered plant for the imaging tests and benchmarks: racks and crates (some of the ball's
// own hue) around a hall, kept clear of the line of sight from the camera to `clear_to`, so
// that balls there are seen whole over clutter.
#pragma once

#include <memory>

#include "imaging/plant_view.h"
#include "world/build.h"
#include "world/generated_plant.h"

namespace throwcam {

inline std::shared_ptr<const World> ClutteredWorld(const Vec3& camera_m, const Vec3& clear_to,
                                                   const std::array<int, 3>& ball_rgb) {
  PlantOptions plant;
  plant.walls.distance_m = 6.0;
  plant.walls.texture = TextureSpec{TexturePattern::kChecker, 0.5, {110, 115, 120}, "", nullptr};
  plant.floor.texture = TextureSpec{TexturePattern::kChecker, 0.4, {95, 95, 100}, "", nullptr};
  GeneratedPlantSpec generated;
  generated.seed = 42;
  generated.racks = 10;
  generated.crates = 80;
  generated.keep_clear_m = 0.4;
  std::vector<Vec3> clear;
  for (int i = 0; i <= 40; ++i) clear.push_back(camera_m + (clear_to - camera_m) * (i / 40.0));
  WorldParts parts;
  parts.extra_boxes = GeneratePlant(generated, plant.floor, plant.walls, clear, ball_rgb);
  return BuildWorld(plant, parts);
}

inline PlantView ClutteredView(const Camera& camera, const Vec3& clear_to,
                               const std::array<int, 3>& ball_rgb) {
  return RenderPlantView(camera, ClutteredWorld(camera.pose.Center(), clear_to, ball_rgb),
                         Vec3(0.3, -0.4, 1.0), 0.6);
}

}  // namespace throwcam

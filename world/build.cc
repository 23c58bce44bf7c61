#include "world/build.h"

namespace throwcam {
namespace {

Surface SurfaceOf(const std::string& name, const std::array<int, 3>& rgb,
                  const std::optional<TextureSpec>& texture) {
  return {name, Vec3(rgb[0], rgb[1], rgb[2]), texture};
}

void AddBox(World& world, const BoxSpec& b) {
  const int s = world.AddSurface(SurfaceOf(b.name.empty() ? "box" : b.name, b.color_rgb, b.texture));
  world.AddMesh(s, BoxMesh(b.center_m, b.size_m, DegToRad(b.yaw_deg)));
}

}  // namespace

std::shared_ptr<const World> BuildWorld(const PlantOptions& plant, const WorldParts& parts) {
  auto world = std::make_shared<World>();
  const int floor = world->AddSurface(SurfaceOf("floor", plant.floor.color_rgb, plant.floor.texture));
  world->AddMesh(floor, FloorMesh(plant.floor.z_m, plant.walls.distance_m));
  const int hall = world->AddSurface(SurfaceOf("walls", plant.walls.color_rgb, plant.walls.texture));
  world->AddMesh(hall, HallMesh(plant.walls, plant.floor.z_m));
  for (const BoxSpec& b : plant.boxes) AddBox(*world, b);
  for (const BoxSpec& b : parts.extra_boxes) AddBox(*world, b);
  for (const CylinderSpec& c : plant.cylinders) {
    const int s = world->AddSurface(SurfaceOf(c.name.empty() ? "cylinder" : c.name, c.color_rgb, c.texture));
    world->AddMesh(s, CylinderMesh(c));
  }
  for (size_t i = 0; i < plant.meshes.size() && i < parts.meshes.size(); ++i) {
    const MeshSpec& m = plant.meshes[i];
    const int s = world->AddSurface(SurfaceOf(m.name.empty() ? m.file : m.name, m.color_rgb, m.texture));
    world->AddMesh(s, Placed(parts.meshes[i], m));
  }
  world->Commit();
  return world;
}

}  // namespace throwcam

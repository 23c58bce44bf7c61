// The world of a plant section: the floor and the hall, its boxes, cylinders and meshes (read
// by the caller), its generated racks and crates, and further occluding boxes (keep-outs).
#pragma once

#include <memory>
#include <vector>

#include "world/plant.h"
#include "world/world.h"

namespace throwcam {

struct WorldParts {
  std::vector<TriangleMesh> meshes;  // one per plant.meshes entry, in its file's units
  std::vector<BoxSpec> extra_boxes;  // generated, keep-outs
};

std::shared_ptr<const World> BuildWorld(const PlantOptions& plant, const WorldParts& parts);

}  // namespace throwcam

// Builds a loaded study's plant into its 3-D world: texture images and mesh files read (each
// error at its field), the generated racks and crates, the occluding keep-out boxes; and
// refuses cameras inside a solid and plant boxes in the ball's path.
#pragma once

#include "studies/study_loader.h"

namespace throwcam {

// `flight`: the nominal flight, finely sampled.
// A network lane's nominal flight in the plant, and the study field that gives the lane.
struct LanePath {
  std::string field;  // network.lanes[i]
  std::string name;
  std::vector<Vec3> points;
};
// InputError where a camera is inside a plant box, or a box is in the path of the study's
// flight or of a lane's.
void BuildPlant(LoadedStudy& loaded, const std::vector<Vec3>& flight,
                const std::vector<LanePath>& lanes = {});

}  // namespace throwcam

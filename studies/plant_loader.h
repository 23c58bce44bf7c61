// Builds a loaded study's plant into its 3-D world: texture images and mesh files read (each
// error at its field), the generated racks and crates, the occluding keep-out boxes; and
// refuses cameras inside a solid and plant boxes in the ball's path.
#pragma once

#include "studies/study_loader.h"

namespace throwcam {

// `flight`: the nominal flight, finely sampled.
void BuildPlant(LoadedStudy& loaded, const std::vector<Vec3>& flight);

}  // namespace throwcam

// The empty scene each camera sees: the study's 3-D plant as that camera sees it (with its
// depth, so that the plant hides the ball), or an image file named by the study (the empty
// scene of a recording).
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "imaging/plant_view.h"
#include "studies/study.h"

namespace throwcam {

// The camera's view. InputError at the study's background field when its image file is
// unreadable or of the wrong size.
PlantView ViewFor(const Study& study, const Camera& camera);
// Whether the study's cameras see its 3-D plant (not image files).
bool SeesThePlant(const Study& study);
// The image file of a camera's background ({camera} replaced by its name), relative to the
// study; for a study whose background is not "plant".
std::string BackgroundPath(const Study& study, const std::string& camera_name);

// Reads a colour image, BGR 8-bit, of the given size; InputError otherwise.
cv::Mat ReadImage(const std::string& path, int width_px, int height_px);

}  // namespace throwcam

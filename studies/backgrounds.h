// The empty scene each camera sees: generated, or an image file named by the study.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "studies/study.h"

namespace throwcam {

// BGR 8-bit of the camera's resolution. Throws InputError naming the image file when it is
// unreadable or of the wrong size.
cv::Mat BackgroundFor(const Study& study, const Camera& camera, int camera_index);
std::vector<cv::Mat> BackgroundsFor(const Study& study, const std::vector<Camera>& cameras);
// The image file of a camera's background ({camera} replaced by its name), relative to the
// study; for a study whose background is not "generated".
std::string BackgroundPath(const Study& study, const std::string& camera_name);

// Reads a colour image, BGR 8-bit, of the given size; InputError otherwise.
cv::Mat ReadImage(const std::string& path, int width_px, int height_px);

}  // namespace throwcam

// Reads the YAML that OpenCV's camera calibration writes (cv::FileStorage): camera_matrix,
// distortion_coefficients (k1, k2, p1, p2[, k3]), image_width, image_height.
#pragma once

#include <string>

#include "imaging/sensor.h"

namespace throwcam {

// Throws InputError naming the file and the field at fault.
Intrinsics LoadOpenCvCalibration(const std::string& path);
// The same from text (for tests and fuzzing); `name` only names it in messages.
Intrinsics ParseOpenCvCalibration(const std::string& text, const std::string& name);

}  // namespace throwcam

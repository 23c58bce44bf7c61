// Reads a camera's calibration in the formats the tools of the field write, told apart by
// their content:
//   - OpenCV's cv::FileStorage YAML (camera calibration samples, calibrateCamera):
//     image_width, image_height, camera_matrix and distortion_coefficients as !!opencv-matrix
//     (rows, cols, dt, data) with 4, 5 or 8 coefficients;
//   - ROS's camera_info YAML (camera_calibration, camera_calibration_parsers): the same names
//     as {rows, cols, data} without dt, distortion_model plumb_bob, rational_polynomial or
//     equidistant, rectification_matrix and projection_matrix (kept for rectified images; the
//     raw image's intrinsics are camera_matrix and the distortion);
//   - OpenCV's interactive calibration (opencv_interactive-calibration): cameraResolution,
//     cameraMatrix, dist_coeffs;
//   - a Kalibr camchain (camchain.yaml): cam0, cam1, ... each with camera_model pinhole,
//     intrinsics [fu, fv, pu, pv], distortion_model radtan, equidistant or none,
//     distortion_coeffs, resolution, and from cam1 on T_cn_cnm1 (camera n from camera n-1).
// What a calibration reports of its own uncertainty is kept (the rig's budget takes it):
// OpenCV's cameraMatrix_std_dev (fx, fy, cx, cy) and dist_coeffs_std_dev; for a camchain
// camchain-<stamp>.yaml, the "projection ... +- ..." and "distortion ... +- ..." lines of the
// results-cam-<stamp>.txt Kalibr writes beside it.
// Every problem is one InputError naming the file, its line and the field.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "imaging/rig.h"
#include "imaging/sensor.h"

namespace throwcam {

enum class CalibrationFormat { kOpenCv, kRosCameraInfo, kKalibr };
const char* ToString(CalibrationFormat format);

struct Calibration {
  Intrinsics intrinsics;
  CalibrationFormat format = CalibrationFormat::kOpenCv;
  std::string camera;  // Kalibr: its name in the chain (cam0, cam1, ...)
  int index = 0;       // Kalibr: its place in the chain
  // Kalibr: this camera's frame from the previous camera's (T_cn_cnm1), from cam1 on.
  std::optional<Mat3> rotation_from_previous;
  std::optional<Vec3> translation_from_previous;
  std::optional<ReportedIntrinsicSigma> sigma;  // its own uncertainty, where it reports one
  // What its own tool would warn of, read as that tool reads it ("file: warning: ...").
  std::vector<std::string> warnings;
};

// `camera` picks a Kalibr chain's camera by name ("cam1") or index ("1"); empty: the chain's
// only camera. Other formats take no camera.
Calibration ParseCalibration(const std::string& text, const std::string& name,
                             const std::string& camera = "");
Calibration LoadCalibration(const std::string& path, const std::string& camera = "");
// Every camera of a Kalibr chain, cam0 first (InputError for any other format).
std::vector<Calibration> LoadKalibrChain(const std::string& path);
// The chain's camera by name or index (empty: its only one); InputError naming the file `name`.
const Calibration& ChainCamera(const std::vector<Calibration>& chain, const std::string& camera,
                               const std::string& name);

}  // namespace throwcam

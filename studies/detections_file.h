// Raw detections from a detections.csv of `throwcam track` (frame,camera,status,u_px,v_px,
// radius_px[,t_s][,sigma_px]; one row per camera and frame, in frame order): what the online
// estimator takes, for recordings already tracked. A found ball with an empty radius_px is a
// centre-only detection (a box detector's centre): sigma_px, where given, is its centre's
// sigma (default 1 px). t_s, where given, is each camera's exposure stamp
// on one time base (cameras may differ within a frame, frames may jitter and be dropped);
// without it frame k is at k / fps for every camera.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "imaging/detector.h"
#include "studies/study.h"

namespace throwcam {

struct DetectionsFile {
  std::vector<std::string> cameras;  // study cameras, in the order the file first names them
  std::vector<long long> frames;     // increasing
  std::vector<std::vector<Detection>> detections;  // per frame, per camera (not found if absent)
  // Per frame, per camera: its stamp (NaN where the camera has no row in the frame); empty
  // without a t_s column.
  std::vector<std::vector<double>> t_s;
};

// InputError at file:line:col: a camera the study does not have, an unknown status, a
// detection without its centre and radius, frames out of order, a camera twice in a frame;
// a camera's stamps that do not increase, a frame's stamps more than a frame period apart, a
// stamp beyond the study's flight (capture.frames periods at capture.fps after the first).
DetectionsFile ReadDetections(const std::filesystem::path& path, const Study& study);

}  // namespace throwcam

// Raw detections from a detections.csv of `throwcam track` (frame,camera,status,u_px,v_px,
// radius_px; one row per camera and frame, in frame order): what the online estimator takes,
// for recordings already tracked.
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
};

// InputError at file:line:col: a camera the study does not have, an unknown status, a
// detection without its centre and radius, frames out of order, a camera twice in a frame.
DetectionsFile ReadDetections(const std::filesystem::path& path, const Study& study);

}  // namespace throwcam

// The render workflow: the frames the cameras take of one throw, with the empty scene and the
// exact outline of the ball in each frame (the truth a detector is checked against), in the
// layout the track workflow reads.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "dynamics/trajectory.h"
#include "imaging/camera.h"
#include "imaging/measurement.h"
#include "studies/study.h"
#include "workflows/observed_camera.h"

namespace throwcam {

struct RenderedFrame {
  int frame = 0;
  double t_s = 0.0;
  // When the camera exposed it: t_s, and under a true rig that late by its clock (offset and
  // jitter); a time-stamping camera's stamp.
  double exposure_t_s = 0.0;
  cv::Mat image;                       // BGR 8-bit
  Visibility visibility = Visibility::kOutsideImage;
  std::optional<Measurement> outline;  // the exact outline in the camera's own pixels, if seen
};

// One throw's flight, and for each camera its background and frames handed to `on_frame` as
// they are rendered. Where the study's rig is not ideal the cameras are those of true rig
// `rig_draw` (rig.h): where they truly are, their clocks, the true ball and rolling shutter;
// `true_rig`, when given, receives it. The outline is the true camera's. InputError when the
// throw is not one of the study's.
Trajectory RenderThrow(const Study& study, const std::vector<ObservedCamera>& cameras,
                       int throw_index,
                       const std::function<void(const ObservedCamera&, const cv::Mat& background)>&
                           on_camera,
                       const std::function<void(const ObservedCamera&, const RenderedFrame&)>&
                           on_frame,
                       int rig_draw = 0, TrueRig* true_rig = nullptr);

// Frame `frame` of any flight (the nominal one, say) as each camera takes it, its views attached
// here; the sensor noise is that of the study's throw `throw_index` at that frame.
std::vector<cv::Mat> RenderFrame(const Study& study, std::vector<ObservedCamera> cameras,
                                 const Trajectory& flight, int frame, int throw_index = 0);

}  // namespace throwcam

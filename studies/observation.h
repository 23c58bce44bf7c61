// Observing a study's throws with its cameras: the shared core of `observe` (and of the
// planner's validation): fly each throw, measure every frame with the chosen sensor,
// reconstruct, compare with the truth.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dynamics/launch.h"
#include "dynamics/trajectory.h"
#include "imaging/camera.h"
#include "imaging/image_pipeline.h"
#include "imaging/measurement.h"
#include "imaging/reconstruction.h"
#include "planner/objective.h"
#include "studies/study.h"

namespace throwcam {

struct FrameObservation {
  std::vector<Measurement> measurements;  // one per camera
  Reconstruction reconstruction;
  std::optional<double> error_mm;            // Eq. 3.1; empty when not reconstructed
  std::optional<double> predicted_error_mm;  // analytic model's E|e| (analytic pipeline)
};

struct ThrowObservation {
  Trajectory truth;
  std::vector<FrameObservation> frames;
};

struct ObserveOptions {
  std::string pipeline = "image";  // or "analytic"
  int threads = 1;
  int first_throw = 0;         // throws first_throw .. first_throw + throws - 1
  int throws = -1;             // -1: the study's launch.throws
  bool show_progress = false;  // on stderr, when it is a terminal
};

// Ball positions over the exposure of frame k, centred on the frame time (straight motion:
// an exposure lasts a few milliseconds); one position without motion blur.
std::vector<Vec3> ExposurePositions(const Trajectory& t, int k, const RenderOptions& render);

// `cameras` are the study cameras to use (a subset is fine); `camera_indices` their indices in
// the study (for seeds and backgrounds). Deterministic in the study seed, whatever `threads`.
std::vector<ThrowObservation> ObserveThrows(const Study& study, const std::vector<Camera>& cameras,
                                            const std::vector<int>& camera_indices,
                                            const ObserveOptions& options);

// The planner's objective of observed throws: their measured errors, or with `predicted` the
// analytic model's, lost frames at `penalty_mm` (PenalisedObjective).
ObjectiveValue ObservedObjective(const std::vector<ThrowObservation>& throws, double penalty_mm,
                                 bool predicted = false);

}  // namespace throwcam

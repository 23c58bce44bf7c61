// The catch point as the robot gets it: the online estimator (prediction/catch_filter.h) fed
// each observed frame's raw measurements up to planner.decision_frame, its catch point against
// where the throw crossed the plane. What the validation of any plan reports, and the
// image-pipeline score of a plan whose objective is the catch.
#pragma once

#include <optional>
#include <vector>

#include "imaging/camera.h"
#include "planner/objective.h"
#include "studies/study.h"
#include "workflows/observe.h"

namespace throwcam {

// Per throw, the distance in the plane from the estimate after the decision frame to the true
// crossing (mm); empty when the estimator had no estimate by then (fewer than two frames
// reconstructed) or the throw did not reach the plane.
std::vector<std::optional<double>> MeasuredCatchErrors(const Study& study,
                                                       const std::vector<Camera>& cameras,
                                                       const std::vector<ThrowObservation>& throws);

// The catch objective of observed throws: total_mm (and each sub_mm) the mean catch error, a
// throw without an estimate at planner.lost_frame_penalty_mm; lost_frames those up to the
// decision frame, per throw.
ObjectiveValue ObservedCatchObjective(const Study& study, const std::vector<Camera>& cameras,
                                      const std::vector<ThrowObservation>& throws);
// The same from the throws' MeasuredCatchErrors, already run.
ObjectiveValue ObservedCatchObjective(const Study& study,
                                      const std::vector<ThrowObservation>& throws,
                                      const std::vector<std::optional<double>>& errors);

// The study's planner.objective of observed throws: ObservedObjective or the catch's.
ObjectiveValue ObservedStudyObjective(const Study& study, const std::vector<Camera>& cameras,
                                      const std::vector<ThrowObservation>& throws);

}  // namespace throwcam

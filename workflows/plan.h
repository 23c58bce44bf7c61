// The plan workflow: place k cameras with NLopt on the analytic objective, then check the plan
// through the image pipeline on fresh throws (not those it was optimised on).
#pragma once

#include <optional>
#include <vector>

#include "planner/mounting_tolerance.h"
#include "planner/pose_search.h"
#include "studies/study.h"
#include "workflows/progress.h"

namespace throwcam {

struct PlanOptions {
  int cameras = 1;
  std::optional<Aim> aim;  // empty: the study's planner.aim
  GlobalSearch global = GlobalSearch::kIsres;
  LocalSearch local = LocalSearch::kSbplx;
  Strategy strategy = Strategy::kJoint;
  int global_evaluations = 75;
  int local_evaluations = 80;
  int starts = 1;  // polishes from the global stage's basins, beside the flight line's
  int validate_throws = 20;  // fresh throws through the image pipeline; 0: no validation
  int threads = 2;           // for the validation
  ProgressFn progress;
};

// The plan measured on throws planner.objective_throws .. + throws - 1.
struct PlanValidation {
  int throws = 0;
  int first_throw = 0;
  double predicted_total_error_mm = 0.0;  // the analytic model
  double measured_total_error_mm = 0.0;   // the image pipeline, lost frames penalised
  long predicted_lost_frames = 0;
  long measured_lost_frames = 0;
};

struct PlanResult {
  PoseSearchOptions search_options;  // as the search ran (aim, seed, budgets)
  PoseSearchSummary search;
  ToleranceCheck tolerance;  // the plan within planner.pose_tolerance, on the objective's throws
  std::vector<CameraSpec> cameras;  // the plan as a study's cameras: P1, P2, ...
  std::optional<PlanValidation> validation;
};

// Where the search polishes from whatever its global stage finds: on the line of the nominal
// flight, behind the launch and beyond the catch.
std::vector<Vec3> FlightLineStarts(const Trajectory& nominal);

// InputError at the study's planner section when no feasible placement is found.
PlanResult PlanCameras(const Study& study, const PlanOptions& options);

// The study's throws first_throw .. + throws - 1 observed by `cameras` (specs not in the study)
// through the image pipeline and predicted by the analytic model.
PlanValidation ValidateCameras(const Study& study, const std::vector<CameraSpec>& cameras,
                               int first_throw, int throws, int threads,
                               const ProgressFn& progress = {});

}  // namespace throwcam

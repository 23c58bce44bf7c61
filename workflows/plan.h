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
  // Empty: greedy for two cameras or more, joint for one. Greedy measured better for three
  // cameras on both objectives and every seed (paper scene, trajectory: median 0.26 mm against
  // joint's 0.42; catch: 0.0034 against 0.0052 mm), at twice the evaluations.
  std::optional<Strategy> strategy;
  int global_evaluations = 75;
  int local_evaluations = 80;
  int starts = 1;  // polishes from the global stage's basins, beside the flight line's
  int validate_throws = 20;  // fresh throws through the image pipeline; 0: no validation
  int validate_rigs = -1;    // true rigs those throws are split among (-1: the study's rig.draws)
  // Searches at most: when validation loses a frame or measured/predicted leaves
  // [0.8, 1.25], the search runs again with a wider view margin (planner.view_margin_px, plus
  // as much again, at least 4 px, per round), validated on throws no earlier round saw.
  // 1: search once, validate once.
  int rounds = 3;
  int threads = 2;           // for the validation
  ProgressFn progress;
};

// The plan measured on throws planner.objective_throws .. + throws - 1.
struct PlanValidation {
  int throws = 0;
  int first_throw = 0;
  double predicted_total_error_mm = 0.0;  // the analytic model, expected lost frames penalised
  double measured_total_error_mm = 0.0;   // the image pipeline, lost frames penalised
  // The same without the penalties: the errors of the frames reconstructed, which the model's
  // accuracy is judged by (lost frames are counted on their own). A frame the model expects to
  // lose once in 500 throws costs 2 mm of penalty per throw: no measure of 20 throws.
  double predicted_error_mm = 0.0;
  double measured_error_mm = 0.0;
  long predicted_lost_frames = 0;
  long measured_lost_frames = 0;
  double Ratio() const { return measured_error_mm / predicted_error_mm; }  // measured / predicted
  // The catch point after planner.decision_frame frames, whatever the objective: the online
  // estimator on the image pipeline's raw measurements (mean distance to the true crossing, and
  // the throws it gave an estimate for), and the catch objective's forecast on the same throws.
  PlanObjective objective = PlanObjective::kTrajectory;  // which of the two is judged
  int decision_frame = 0;
  double measured_catch_error_mm = 0.0;
  double measured_catch_rmse_mm = 0.0;
  double predicted_catch_error_mm = 0.0;
  int catch_estimated = 0;
  long measured_lost_decision_frames = 0;  // lost up to the decision frame
  double CatchRatio() const { return measured_catch_error_mm / predicted_catch_error_mm; }
};

// One search and its validation.
struct PlanRound {
  int round = 1;
  double view_margin_px = 0.0;
  double total_error_mm = 0.0;  // the search's analytic objective
  std::vector<CameraSpec> cameras;
  std::optional<PlanValidation> validation;
  bool validated = true;  // no lost frame, measured/predicted in the band (or no validation)
};

// The band measured/predicted must keep for a plan to validate: of the trajectory error, or
// of the catch point's with objective catch (which then needs no frame lost up to the
// decision, and an estimate for every throw; frames after it do not matter to the catch).
constexpr double kValidRatioLo = 0.8;
constexpr double kValidRatioHi = 1.25;
bool Validates(const PlanValidation& v);

struct PlanResult {
  PoseSearchOptions search_options;  // as the search ran (aim, seed, budgets)
  PoseSearchSummary search;
  ToleranceCheck tolerance;  // the plan within planner.pose_tolerance, on the objective's throws
  ErrorBreakdown budget;     // its error budget under the study's rig, on the objective's throws
  std::vector<CameraSpec> cameras;  // the plan as a study's cameras: P1, P2, ...
  std::optional<PlanValidation> validation;
  std::vector<PlanRound> rounds;  // in order; the plan is the last one, or the best if none
  bool validated = true;          // false: no round validated (the plan is the best round's)
};

// Where the search polishes from whatever its global stage finds: on the line of the nominal
// flight, behind the launch and beyond the catch.
std::vector<Vec3> FlightLineStarts(const Trajectory& nominal);

// InputError at the study's planner section when no feasible placement is found.
PlanResult PlanCameras(const Study& study, const PlanOptions& options);

// The study's throws first_throw .. + throws - 1 observed by `cameras` (specs not in the study)
// through the image pipeline and predicted by the analytic model.
// With a lane frame, the study's throws are a lane's, flown in its frame and observed in the
// plant's (the cameras' and the plant's); the catch point is judged in the lane's.
PlanValidation ValidateCameras(const Study& study, const std::vector<CameraSpec>& cameras,
                               int first_throw, int throws, int threads,
                               const ProgressFn& progress = {}, int rigs = -1,
                               const LaneFrame& frame = {});

}  // namespace throwcam

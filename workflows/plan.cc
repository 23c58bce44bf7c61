#include "workflows/plan.h"

#include <algorithm>
#include <cmath>

#include "workflows/catch_error.h"
#include "workflows/observe.h"
#include "workflows/planning.h"

namespace throwcam {

PlanValidation ValidateCameras(const Study& study, const std::vector<CameraSpec>& specs,
                               int first_throw, int throws, int threads,
                               const ProgressFn& progress, int rigs, const LaneFrame& frame) {
  Study checked = study;
  checked.cameras = specs;
  checked.launch.throws = first_throw + throws;
  ObserveOptions observe;
  observe.threads = threads;
  observe.first_throw = first_throw;
  observe.throws = throws;
  observe.progress = progress;
  observe.rigs = rigs;
  observe.frame = frame;
  observe.sensor = SensorKind::kImage;
  std::vector<ThrowObservation> measured = ObserveAll(checked, StudyCameras(checked), observe);
  observe.sensor = SensorKind::kAnalytic;
  const auto predicted = ObserveAll(checked, StudyCameras(checked), observe);
  const double penalty = study.planner.lost_frame_penalty_mm;
  const ObjectiveValue m = ObservedObjective(measured, penalty);
  const ObjectiveValue p = ObservedObjective(predicted, penalty, /*predicted=*/true);
  const double n = static_cast<double>(throws);
  PlanValidation v;
  v.throws = throws;
  v.first_throw = first_throw;
  v.predicted_total_error_mm = p.total_mm;
  v.measured_total_error_mm = m.total_mm;
  v.predicted_error_mm = ObservedObjective(predicted, 0.0, /*predicted=*/true).total_mm;
  v.measured_error_mm = ObservedObjective(measured, 0.0).total_mm;
  v.measured_lost_frames = std::lround(m.lost_frames * n);
  v.predicted_lost_frames = std::lround(p.lost_frames * n);
  // The catch point, as the robot gets it, and as the catch objective forecasts it: in the
  // lane's frame, where its catch plane is.
  std::vector<Camera> cameras = CamerasOf(StudyCameras(checked));
  if (!frame.IsIdentity()) {
    const Mat3 plant_from_lane = frame.Rotation();
    for (Camera& c : cameras) {
      c.pose.translation = c.pose.rotation * frame.origin_m + c.pose.translation;
      c.pose.rotation = c.pose.rotation * plant_from_lane;
    }
    for (ThrowObservation& t : measured) t.truth = InLane(frame, std::move(t.truth));
  }
  v.objective = study.planner.objective;
  v.decision_frame = study.planner.decision_frame;
  const std::vector<std::optional<double>> errors = MeasuredCatchErrors(study, cameras, measured);
  v.measured_lost_decision_frames =
      std::lround(ObservedCatchObjective(study, measured, errors).lost_frames * n);
  double sum = 0, sum2 = 0;
  for (const std::optional<double>& e : errors) {
    if (!e) continue;
    ++v.catch_estimated;
    sum += *e;
    sum2 += *e * *e;
  }
  if (v.catch_estimated > 0) {
    v.measured_catch_error_mm = sum / v.catch_estimated;
    v.measured_catch_rmse_mm = std::sqrt(sum2 / v.catch_estimated);
  }
  std::vector<Trajectory> truths;
  for (const ThrowObservation& t : measured) truths.push_back(t.truth);
  v.predicted_catch_error_mm =
      MakeCatchObjective(study, std::move(truths), /*planning=*/false).Evaluate(cameras).total_mm;
  return v;
}

std::vector<Vec3> FlightLineStarts(const Trajectory& nominal) {
  // Behind the launch and beyond the catch, on the line of the flight, one camera sees the
  // whole throw: with a launch-aimed camera these views are a needle of the search box (a
  // few centimetres wide) that a global stage of a few hundred points finds by luck.
  const Vec3 launch = nominal.position_m.front(), end = nominal.position_m.back();
  const Vec3 along = (end - launch).normalized();
  return {launch - 0.25 * along, launch - 0.5 * along, end + 0.5 * along};
}

bool Validates(const PlanValidation& v) {
  if (v.objective == PlanObjective::kCatch) {
    if (v.measured_lost_decision_frames > 0 || v.catch_estimated < v.throws) return false;
    if (!(v.predicted_catch_error_mm > 0)) return true;
    return v.CatchRatio() >= kValidRatioLo && v.CatchRatio() <= kValidRatioHi;
  }
  if (v.measured_lost_frames > 0) return false;
  if (!(v.predicted_error_mm > 0)) return true;
  return v.Ratio() >= kValidRatioLo && v.Ratio() <= kValidRatioHi;
}

namespace {

// One search of the study's planner, its cameras as a study's, and its mounting tolerance.
void Search(const Study& study, const PlanOptions& options, PlanResult& plan) {
  PoseSearchOptions& search = plan.search_options;
  search.cameras = options.cameras;
  search.aim = options.aim.value_or(study.planner.aim);
  search.global = options.global;
  search.local = options.local;
  search.strategy =
      options.strategy.value_or(options.cameras > 1 ? Strategy::kGreedy : Strategy::kJoint);
  search.global_evaluations = options.global_evaluations;
  search.local_evaluations = options.local_evaluations;
  search.starts = options.starts;
  search.seed = static_cast<std::uint64_t>(study.seed);
  search.aim_point_m = study.launch.nominal.position_m;
  const Trajectory nominal = NominalFlight(study, 1);
  search.view_center_m = nominal.position_m[nominal.position_m.size() / 2];
  search.start_positions_m = FlightLineStarts(nominal);
  search.sensor = study.sensor;
  search.tolerance = study.planner.pose_tolerance;
  // The search's objective holds every view within the pose tolerance; the plan is judged
  // mounted off by it on the nominal objective (the views as placed).
  const std::unique_ptr<Objective> objective = MakeObjective(study);
  const std::unique_ptr<Objective> nominal_objective = MakeObjective(AtNominalMounting(study));
  search.tolerance_objective = nominal_objective.get();
  plan.search = SearchPoses(*objective, MakeConstraints(study), search);
  search.tolerance_objective = nullptr;  // kept in the result; the objective goes
  if (!plan.search.feasible) {
    throw InputError(study.Where("planner"),
                     "no feasible placement found: every pose tried breaks the search box, a "
                     "keep-out, a clearance or the visibility rule");
  }
  plan.cameras.clear();
  for (size_t i = 0; i < plan.search.cameras.size(); ++i) {
    const PlannedCamera& p = plan.search.cameras[i];
    CameraSpec spec;
    spec.name = "P" + std::to_string(i + 1);
    spec.position_m = p.position_m;
    spec.yaw_deg = RadToDeg(p.yaw_rad);
    spec.pitch_deg = RadToDeg(p.pitch_rad);
    plan.cameras.push_back(spec);
  }
  std::vector<Camera> planned;
  for (const PlannedCamera& p : plan.search.cameras) planned.push_back(p.camera);
  plan.tolerance = CheckMountingTolerance(*nominal_objective, planned,
                                          study.planner.pose_tolerance, search.seed);
  plan.budget = nominal_objective->Breakdown(planned);
}

// Whether round a held better than b: fewer lost frames, then measured/predicted nearer 1.
bool BetterRound(const PlanRound& a, const PlanRound& b) {
  if (!a.validation || !b.validation) return false;
  auto lost = [](const PlanValidation& v) {
    return v.objective == PlanObjective::kCatch ? v.measured_lost_decision_frames
                                                : v.measured_lost_frames;
  };
  if (lost(*a.validation) != lost(*b.validation)) return lost(*a.validation) < lost(*b.validation);
  auto off = [](const PlanValidation& v) {
    const double ratio = v.objective == PlanObjective::kCatch
                             ? v.CatchRatio()
                             : v.measured_total_error_mm / v.predicted_total_error_mm;
    return std::isfinite(ratio) && ratio > 0 ? std::abs(std::log(ratio)) : 0.0;
  };
  return off(*a.validation) < off(*b.validation);
}

}  // namespace

PlanResult PlanCameras(const Study& study, const PlanOptions& options) {
  THROWCAM_CHECK(options.rounds >= 1, "rounds", options.rounds);
  // Each round: a search with the margin widened, validated on throws no earlier round saw.
  std::vector<PlanResult> results;
  std::vector<PlanRound> rounds;
  for (int r = 1; r <= options.rounds; ++r) {
    Study round_study = study;
    const double base = study.planner.view_margin_px;
    round_study.planner.view_margin_px = base + (r - 1) * std::max(base, 4.0);
    PlanResult plan;
    try {
      Search(round_study, options, plan);
    } catch (const InputError&) {
      if (r == 1) throw;
      break;  // no placement keeps the wider margin: the rounds so far are all there is
    }
    PlanRound round;
    round.round = r;
    round.view_margin_px = round_study.planner.view_margin_px;
    round.total_error_mm = plan.search.total_error_mm;
    round.cameras = plan.cameras;
    if (options.validate_throws > 0) {
      const int first = study.planner.objective_throws + (r - 1) * options.validate_throws;
      plan.validation = ValidateCameras(study, plan.cameras, first, options.validate_throws,
                                        options.threads, options.progress, options.validate_rigs);
      round.validation = plan.validation;
      round.validated = Validates(*plan.validation);
    }
    plan.validated = round.validated;
    results.push_back(std::move(plan));
    rounds.push_back(std::move(round));
    if (rounds.back().validated) break;
  }
  // The plan that validated (the last round), or the best round when none did.
  size_t pick = rounds.size() - 1;
  if (!rounds.back().validated) {
    for (size_t i = 0; i < rounds.size(); ++i) {
      if (BetterRound(rounds[i], rounds[pick])) pick = i;
    }
  }
  PlanResult plan = std::move(results[pick]);
  plan.rounds = std::move(rounds);
  return plan;
}

}  // namespace throwcam

// throwcam plan: place k cameras with NLopt on the analytic error model, then re-check the
// plan with the full image pipeline on fresh throws.
#include <cmath>
#include <iostream>

#include "app/commands.h"
#include "studies/csv_writer.h"
#include "studies/plan_file.h"
#include "studies/yaml_archive.h"
#include "workflows/calibrate_rig.h"
#include "workflows/parts.h"

namespace throwcam {
namespace {

// A plan written but not validated: neither success (0) nor bad input (2).
constexpr int kExitNotValidated = 3;

struct PlanArgs {
  StudyArgs study;
  PlanOptions options;
  CLI::App* command = nullptr;  // which options were given (a part's plan has its own defaults)
  // How many calibration throws bring the plan's error budget to this fraction of it (0: not asked).
  double calibration_fraction = 0.0;
};

// calibration_throws.csv, and a line on the terminal.
void WriteCalibrationNeed(OutputDir& out, const CalibrationNeed& need) {
  CsvWriter csv("throws,budget_mm,position_sigma_mm,angle_sigma_deg,clock_sigma_us,"
                "radius_sigma_mm");
  for (const CalibrationNeedPoint& p : need.curve) {
    csv.Int(p.throws).Fixed(p.budget_mm, 4).Fixed(p.position_sigma_mm, 4);
    csv.Fixed(p.angle_sigma_deg, 5).Fixed(p.clock_sigma_us, 2).Fixed(p.radius_sigma_mm, 5).EndRow();
  }
  out.WriteText("calibration_throws.csv", csv.str());
}

void PrintCalibrationNeed(const CalibrationNeed& need) {
  const CalibrationNeedPoint& start = need.curve.front();
  if (need.curve.size() < 2) {
    std::cout << "calibration throws: none needed (the study's rig is ideal)\n";
    return;
  }
  std::string curve;
  for (const CalibrationNeedPoint& p : need.curve) {
    curve += Format("%s%d: %.2f", curve.empty() ? "" : ", ", p.throws, p.budget_mm);
  }
  if (need.throws) {
    std::cout << Format("calibration throws for the error budget to fall to %.0f %% of %.2f mm: %d "
                        "(calibrate-rig; throws: mm %s)\n",
                        100 * need.fraction, start.budget_mm, *need.throws, curve.c_str());
  } else {
    std::cout << Format("calibration throws: %d do not bring the error budget to %.0f %% of %.2f mm "
                        "(throws: mm %s)\n",
                        need.curve.back().throws, 100 * need.fraction, start.budget_mm,
                        curve.c_str());
  }
}

std::string ObjectiveName(const Study& study) {
  return study.planner.objective == PlanObjective::kCatch
             ? Format("catch-point error after frame %d", study.planner.decision_frame)
             : std::string("total trajectory error");
}

void PrintPlan(const Study& study, const PlanResult& plan) {
  const PoseSearchOptions& o = plan.search_options;
  const PoseSearchSummary& s = plan.search;
  std::cout << Format(
      "%d camera(s), %s aim, %s + %s (%s): %d evaluations in %.2f s (%s)\n"
      "predicted %s: %.*f mm\n",
      o.cameras, std::string(ToString(o.aim)).c_str(), std::string(ToString(o.global)).c_str(),
      std::string(ToString(o.local)).c_str(), std::string(ToString(o.strategy)).c_str(),
      s.evaluations, s.wall_s, s.termination.c_str(), ObjectiveName(study).c_str(),
      study.planner.objective == PlanObjective::kCatch ? 4 : 2,
      s.total_error_mm);
  for (size_t i = 0; i < s.cameras.size(); ++i) {
    const PlannedCamera& p = s.cameras[i];
    const std::string on = p.mount.empty() ? std::string() : " on " + p.mount;
    std::cout << Format("  P%zu at (%.3f, %.3f, %.3f) m%s, yaw %.1f deg, pitch %.1f deg\n", i + 1,
                        p.position_m.x(), p.position_m.y(), p.position_m.z(), on.c_str(),
                        RadToDeg(p.yaw_rad), RadToDeg(p.pitch_rad));
  }
  const bool catch_point = study.planner.objective == PlanObjective::kCatch;
  if (!study.rig.IsIdeal()) {  // an ideal rig's error is its pixel noise alone
    std::cout << "error budget (each source alone; share of the variance): "
              << BudgetText(plan.budget, catch_point, catch_point ? 4 : 2) << "\n";
  }
  const ToleranceCheck& t = plan.tolerance;
  std::cout << Format("mounted within the tolerance (%d mountings): worst %.*f mm, %.2f lost "
                      "frames per throw\n",
                      t.mountings, study.planner.objective == PlanObjective::kCatch ? 4 : 2,
                      t.worst.total_mm, t.worst.lost_frames);
  // One round: the validation line below says it all.
  for (const PlanRound& r : plan.rounds) {
    if (plan.rounds.size() < 2 || !r.validation) continue;
    std::cout << Format("round %d (view margin %.0f px): %.2f mm predicted, %.2f mm through the "
                        "image pipeline, %ld lost frames on %d fresh throws: %s\n",
                        r.round, r.view_margin_px, r.validation->predicted_error_mm,
                        r.validation->measured_error_mm, r.validation->measured_lost_frames,
                        r.validation->throws, r.validated ? "validates" : "does not validate");
  }
  if (const auto& v = plan.validation) {
    std::cout << Format(
        "validation on %d fresh throws: predicted %.2f mm, image pipeline %.2f mm (%ld lost "
        "frames)%s\n",
        v->throws, v->predicted_error_mm, v->measured_error_mm, v->measured_lost_frames,
        plan.rounds.size() > 1 && plan.validated
            ? Format(" in round %zu", plan.rounds.size()).c_str()
            : "");
    std::cout << Format(
        "catch point after frame %d (online estimator, image pipeline): %.4f mm mean (RMSE "
        "%.4f mm, %d of %d throws estimated), predicted %.4f mm\n",
        v->decision_frame, v->measured_catch_error_mm, v->measured_catch_rmse_mm,
        v->catch_estimated, v->throws, v->predicted_catch_error_mm);
  }
}

nlohmann::json PartPlanJson(const PartPlanFigures& f) {
  nlohmann::json j;
  j["predicted_catch_pose_error_mm"] = f.predicted_weighted_mm;
  j["predicted_catch_position_error_mm"] = f.predicted_position_mm;
  j["predicted_catch_orientation_error_deg"] = f.predicted_orientation_deg;
  j["predicted_lost_frames"] = f.lost_frames;
  const PartCheck& v = f.validation;
  j["validation"] = {{"throws", v.checked.launch.throws},
                     {"poses", v.poses.size()},
                     {"position_ratio_median", v.position_ratio_median},
                     {"orientation_ratio_median", v.orientation_ratio_median},
                     {"lost_frames_before_decision", f.validation_lost_frames},
                     {"measured_catch_pose_error_mm", v.measured_catch_weighted_mm},
                     {"filter_predicted_catch_pose_error_mm", v.predicted_catch_weighted_mm},
                     {"measured_catch_position_error_mm", v.measured_catch_position_mm},
                     {"measured_catch_orientation_error_deg", v.measured_catch_orientation_deg},
                     {"catch_nees_within_chi2_95", v.catch_nees_within},
                     {"catch_estimates", v.catch_estimates}};
  nlohmann::json cameras = nlohmann::json::array();
  for (const CameraSpec& c : f.cameras) {
    cameras.push_back({{"name", c.name},
                       {"position_m", JsonVec(c.position_m)},
                       {"yaw_deg", c.yaw_deg.value_or(NAN)},
                       {"pitch_deg", c.pitch_deg.value_or(NAN)}});
  }
  j["cameras"] = cameras;
  return j;
}

bool PartPlanValidated(const PartPlanFigures& f) {
  const PartCheck& v = f.validation;
  const auto within = [](double r) { return r >= kValidRatioLo && r <= kValidRatioHi; };
  return f.validation_lost_frames == 0 && !v.poses.empty() && within(v.position_ratio_median) &&
         within(v.orientation_ratio_median);
}

// A part's plan (object.shape): its catch pose at the decision frame, against the plan made as
// for a ball.
int RunPart(const PlanArgs& a, CommandRun& run) {
  const Study& study = run.study();
  PartPlanOptions options;
  const auto given = [&](const char* flag) { return a.command && a.command->count(flag) > 0; };
  // Each frame's pose from two views at least: three by default.
  if (given("--cameras") && a.options.cameras < 2) {
    throw InputError(study.Where("object.shape"),
                     "a part's plan needs --cameras 2 or more (each frame's pose from two views "
                     "at least; the part's tracker starts from two)");
  }
  if (given("--cameras")) options.cameras = a.options.cameras;
  if (given("--global-evaluations")) options.global_evaluations = a.options.global_evaluations;
  if (given("--local-evaluations")) options.local_evaluations = a.options.local_evaluations;
  if (given("--validate-throws")) options.validate_throws = std::max(1, a.options.validate_throws);
  options.threads = a.options.threads;
  options.progress = run.progress();
  const PartPlanResult plan = PlanPart(study, options);
  const bool validated = WritePartPlan(run.out(), study, plan);
  run.Commit();
  if (!run.quiet()) {
    const PartPlanFigures& p = plan.plan;
    std::cout << Format(
        "%s part: catch pose after frame %d predicted %.3f mm at the gripper's tolerances "
        "(position %.3f mm); validation on %d fresh throws: measured / model %.2f (position), "
        "%.2f (orientation), %d frames lost before the decision\n",
        std::string(ToString(study.object.shape->kind)).c_str(), study.planner.decision_frame, p.predicted_weighted_mm,
        p.predicted_position_mm, p.validation.checked.launch.throws,
        p.validation.position_ratio_median, p.validation.orientation_ratio_median,
        p.validation_lost_frames);
    if (plan.sphere_plan) {
      const PartPlanFigures& s = *plan.sphere_plan;
      std::cout << Format(
          "the plan made as for a ball of its volume (r = %.1f mm): %.3f mm (position %.3f mm), "
          "%.2fx this plan's; measured through the image pipeline and the online estimator: "
          "%.3f mm against this plan's %.3f mm\n",
          1e3 * plan.sphere_radius_m, s.predicted_weighted_mm, s.predicted_position_mm,
          s.predicted_weighted_mm / p.predicted_weighted_mm, s.validation.measured_catch_weighted_mm,
          p.validation.measured_catch_weighted_mm);
    }
  }
  run.SayWrote();
  if (!validated) {
    std::cerr << "plan: the part's plan did not validate (measured/model must be "
              << Format("%.2f-%.2f", kValidRatioLo, kValidRatioHi)
              << " with no frame lost before the decision)\n";
    return kExitNotValidated;
  }
  return 0;
}

}  // namespace

bool WritePartPlan(OutputDir& out, const Study& study, const PartPlanResult& plan) {
  PlanCamerasSection section{plan.plan.cameras};
  CsvWriter poses("camera,x_m,y_m,z_m,yaw_deg,pitch_deg");
  for (const CameraSpec& spec : plan.plan.cameras) {
    poses.Text(spec.name);
    for (int c = 0; c < 3; ++c) poses.Fixed(spec.position_m[c], 4);
    poses.Fixed(*spec.yaw_deg, 3).Fixed(*spec.pitch_deg, 3).EndRow();
  }
  out.WriteText("plan.csv", poses.str());
  out.WriteText("plan.yaml", "# Cameras chosen by throwcam plan for the part; paste into a study.\n" +
                                 YamlWriter::Write(section));
  nlohmann::json summary;
  summary["command"] = "plan";
  summary["study"] = study.name;
  summary["shape"] = ToString(study.object.shape->kind);
  summary["objective"] = "catch pose at the decision frame, weighed by the gripper";
  summary["decision_frame"] = study.planner.decision_frame;
  const GripperSpec gripper = study.gripper.value_or(GripperSpec{});
  summary["gripper"] = {{"position_tolerance_m", gripper.position_tolerance_m},
                        {"orientation_tolerance_deg", JsonVec(gripper.orientation_tolerance_deg)}};
  summary["evaluations"] = plan.search.evaluations;
  summary["search_wall_s"] = plan.search.wall_s;
  summary["wall_s"] = plan.wall_s;
  summary["plan"] = PartPlanJson(plan.plan);
  const bool validated = PartPlanValidated(plan.plan);
  summary["validated"] = validated;
  if (plan.sphere_plan) {
    summary["sphere_plan"] = PartPlanJson(*plan.sphere_plan);
    summary["sphere_plan"]["ball_radius_m"] = plan.sphere_radius_m;
  }
  WriteStandardFiles(out, study, summary);
  return validated;
}

namespace {

int Run(const PlanArgs& a) {
  CommandRun run(a.study, "plan");
  if (run.study().object.shape) return RunPart(a, run);
  PlanOptions options = a.options;
  options.progress = run.progress();
  const PlanResult plan = PlanCameras(run.study(), options);
  WritePlan(run.out(), run.study(), plan);
  std::optional<CalibrationNeed> need;
  if (a.calibration_fraction > 0) {
    need = CalibrationThrowsNeeded(run.study(), plan.cameras, a.calibration_fraction);
    WriteCalibrationNeed(run.out(), *need);
  }
  run.Commit();
  if (!run.quiet()) PrintPlan(run.study(), plan);
  if (need && !run.quiet()) PrintCalibrationNeed(*need);
  run.SayWrote();
  if (!plan.validated) {
    // Written for inspection, but not a plan to mount: one line on stderr and its own status.
    const PlanValidation& v = *plan.validation;
    if (v.objective == PlanObjective::kCatch) {
      std::cerr << Format("plan: no plan validated in %zu rounds (catch point measured/predicted "
                          "must be %.2f-%.2f with no frame lost up to frame %d); the best, "
                          "written, loses %ld of those frames on %d fresh throws with "
                          "measured/predicted %.2f\n",
                          plan.rounds.size(), kValidRatioLo, kValidRatioHi, v.decision_frame,
                          v.measured_lost_decision_frames, v.throws, v.CatchRatio());
      return kExitNotValidated;
    }
    std::cerr << Format("plan: no plan validated in %zu rounds (measured/predicted must be "
                        "%.2f-%.2f with no lost frame); the best, written, loses %ld frames on %d "
                        "fresh throws with measured/predicted %.2f\n",
                        plan.rounds.size(), kValidRatioLo, kValidRatioHi, v.measured_lost_frames,
                        v.throws, v.Ratio());
    return kExitNotValidated;
  }
  return 0;
}

}  // namespace

std::string PlanCsv(const PlanResult& plan) {
  CsvWriter poses("camera,x_m,y_m,z_m,yaw_deg,pitch_deg");
  for (const CameraSpec& spec : plan.cameras) {
    poses.Text(spec.name);
    for (int c = 0; c < 3; ++c) poses.Fixed(spec.position_m[c], 4);
    poses.Fixed(*spec.yaw_deg, 3).Fixed(*spec.pitch_deg, 3).EndRow();
  }
  return poses.str();
}

void WritePlan(OutputDir& out, const Study& study, const PlanResult& plan) {
  PlanCamerasSection section{plan.cameras};
  out.WriteText("plan.csv", PlanCsv(plan));
  out.WriteText("plan.yaml", "# Cameras chosen by throwcam plan; paste into a study.\n" +
                                 YamlWriter::Write(section));
  CsvWriter convergence("evaluation,best_total_error_mm");
  for (const auto& [e, v] : plan.search.convergence) convergence.Int(e).Fixed(v, 4).EndRow();
  out.WriteText("convergence.csv", convergence.str());
  const PoseSearchOptions& o = plan.search_options;
  const PoseSearchSummary& s = plan.search;
  nlohmann::json summary;
  summary["command"] = "plan";
  summary["study"] = study.name;
  summary["cameras"] = o.cameras;
  summary["aim"] = ToString(o.aim);
  summary["global"] = ToString(o.global);
  summary["local"] = ToString(o.local);
  summary["strategy"] = ToString(o.strategy);
  summary["termination"] = s.termination;
  summary["evaluations"] = s.evaluations;
  summary["wall_s"] = s.wall_s;
  summary["objective"] = ToString(study.planner.objective);
  if (study.planner.objective == PlanObjective::kCatch) {
    summary["decision_frame"] = study.planner.decision_frame;
  }
  summary["total_error_mm"] = s.total_error_mm;
  if (!study.rig.IsIdeal()) {
    summary["error_budget"] =
        BudgetJson(plan.budget, study.planner.objective == PlanObjective::kCatch);
  }
  summary["sub_trajectory_error_mm"] = s.value.sub_mm;
  summary["lost_frames"] = s.value.lost_frames;
  summary["validated"] = plan.validated;
  nlohmann::json rounds = nlohmann::json::array();
  for (const PlanRound& r : plan.rounds) {
    nlohmann::json j = {{"round", r.round},
                        {"view_margin_px", r.view_margin_px},
                        {"total_error_mm", r.total_error_mm},
                        {"validated", r.validated}};
    if (r.validation) {
      j["predicted_total_error_mm"] = r.validation->predicted_total_error_mm;
      j["measured_total_error_mm"] = r.validation->measured_total_error_mm;
      j["predicted_error_mm"] = r.validation->predicted_error_mm;
      j["measured_error_mm"] = r.validation->measured_error_mm;
      j["measured_lost_frames"] = r.validation->measured_lost_frames;
      j["measured_catch_error_mm"] = r.validation->measured_catch_error_mm;
      j["predicted_catch_error_mm"] = r.validation->predicted_catch_error_mm;
      j["first_throw"] = r.validation->first_throw;
      j["throws"] = r.validation->throws;
    }
    nlohmann::json cameras = nlohmann::json::array();
    for (const CameraSpec& c : r.cameras) {
      cameras.push_back({{"name", c.name}, {"position_m", JsonVec(c.position_m)},
                         {"yaw_deg", *c.yaw_deg}, {"pitch_deg", *c.pitch_deg}});
    }
    j["cameras"] = cameras;
    rounds.push_back(j);
  }
  summary["rounds"] = rounds;
  nlohmann::json restarts = nlohmann::json::array();
  double lo = INFINITY, hi = -INFINITY;
  for (const PolishRecord& r : s.polishes) {
    restarts.push_back({{"from", r.from},
                        {"start", r.start},
                        {"worst_within_tolerance_mm", std::isnan(r.worst_mm)
                                                          ? nlohmann::json(nullptr)
                                                          : nlohmann::json(r.worst_mm)},
                        {"total_error_mm", std::isfinite(r.total_error_mm)
                                               ? nlohmann::json(r.total_error_mm)
                                               : nlohmann::json(nullptr)},
                        {"evaluations", r.evaluations}});
    if (std::isfinite(r.total_error_mm)) {
      lo = std::min(lo, r.total_error_mm);
      hi = std::max(hi, r.total_error_mm);
    }
  }
  summary["restarts"] = restarts;  // each local polish: where it started, what it reached
  const PoseTolerance& tol = study.planner.pose_tolerance;
  summary["mounting_tolerance"] = {{"position_m", tol.position_m},
                                   {"angle_deg", tol.angle_deg},
                                   {"mountings", plan.tolerance.mountings},
                                   {"nominal_total_error_mm", plan.tolerance.nominal.total_mm},
                                   {"worst_total_error_mm", plan.tolerance.worst.total_mm},
                                   {"worst_lost_frames", plan.tolerance.worst.lost_frames}};
  if (std::isfinite(lo)) summary["restart_spread_mm"] = {lo, hi};
  nlohmann::json poses = nlohmann::json::array();
  for (const PlannedCamera& p : s.cameras) {
    nlohmann::json pose = {{"position_m", JsonVec(p.position_m)},
                           {"yaw_deg", RadToDeg(p.yaw_rad)},
                           {"pitch_deg", RadToDeg(p.pitch_rad)}};
    if (!p.mount.empty()) pose["mount"] = p.mount;
    poses.push_back(pose);
  }
  summary["poses"] = poses;
  if (const auto& v = plan.validation) {
    summary["validation"] = {{"throws", v->throws},
                             {"first_throw", v->first_throw},
                             {"predicted_total_error_mm", v->predicted_total_error_mm},
                             {"measured_total_error_mm", v->measured_total_error_mm},
                             {"predicted_error_mm", v->predicted_error_mm},
                             {"measured_error_mm", v->measured_error_mm},
                             {"measured_lost_frames", v->measured_lost_frames},
                             {"predicted_lost_frames", v->predicted_lost_frames},
                             {"decision_frame", v->decision_frame},
                             {"measured_catch_error_mm", v->measured_catch_error_mm},
                             {"measured_catch_rmse_mm", v->measured_catch_rmse_mm},
                             {"predicted_catch_error_mm", v->predicted_catch_error_mm},
                             {"catch_estimated", v->catch_estimated},
                             {"measured_lost_decision_frames", v->measured_lost_decision_frames}};
  }
  WriteStandardFiles(out, study, summary);
}

Command PlanCommand() {
  return {"plan",
          "place k cameras with NLopt (global + local search), then validate on fresh throws",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<PlanArgs>();
            a->command = &cmd;
            PlanOptions& o = a->options;
            AddStudyArgs(cmd, a->study);
            AddObjectiveArgs(cmd, a->study);
            cmd.add_option("--cameras", o.cameras, "how many cameras")
                ->check(CLI::Range(1, 8))
                ->capture_default_str();
            AddEnum(cmd, "--aim", o.aim,
                    "launch (aimed at the launch point) or free (yaw, pitch); default: the "
                    "study's planner.aim");
            AddEnum(cmd, "--global", o.global, "the global search");
            AddEnum(cmd, "--local", o.local, "the local polish");
            cmd.add_option_function<std::string>(
                   "--strategy",
                   [&o](const std::string& s) { o.strategy = *ParseEnum<Strategy>(s); },
                   "joint (all cameras at once) or greedy (one by one, then a joint polish); "
                   "default: greedy for two cameras or more, joint for one")
                ->check(CLI::IsMember(EnumNameList<Strategy>()));
            cmd.add_option("--global-evaluations", o.global_evaluations,
                           "budget of the global search")
                ->check(CLI::Range(10, 10000000))
                ->capture_default_str();
            cmd.add_option("--local-evaluations", o.local_evaluations,
                           "budget of each local polish")
                ->check(CLI::Range(0, 10000000))
                ->capture_default_str();
            cmd.add_option("--starts", o.starts,
                           "local polishes from distinct basins of the global stage (beside "
                           "three from the line of the flight)")
                ->check(CLI::Range(0, 1000))
                ->capture_default_str();
            cmd.add_option("--validate-throws", o.validate_throws,
                           "fresh throws for the image-pipeline check (0: none)")
                ->check(CLI::Range(0, 100000))
                ->capture_default_str();
            cmd.add_option("--validate-rigs", o.validate_rigs,
                           "true rigs the validation's throws are split among (default: the "
                           "study's rig.draws)")
                ->check(CLI::Range(1, 100000));
            cmd.add_option("--rounds", o.rounds,
                           "searches at most: a plan that loses a frame or leaves measured/"
                           "predicted 0.8-1.25 in validation is searched again with a wider "
                           "view margin, on fresh throws; exit 3 if none validates")
                ->check(CLI::Range(1, 20))
                ->capture_default_str();
            cmd.add_option("--calibration-throws", a->calibration_fraction,
                           "also say how many throws calibrate-rig needs for the plan's "
                           "error budget to fall to this fraction (calibration_throws.csv)")
                ->check(CLI::Range(0.01, 1.0));
            AddThreads(cmd, o.threads);
            return [a] { return Run(*a); };
          }};
}

}  // namespace throwcam

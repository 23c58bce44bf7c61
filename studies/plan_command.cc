// throwcam plan: place k cameras with NLopt on the analytic error model, then re-check the
// plan with the full image pipeline on fresh throws (not those it was optimised on).
#include <cstdio>
#include <iostream>

#include "planner/pose_search.h"
#include "studies/command_support.h"
#include "studies/csv.h"
#include "studies/observation.h"
#include "studies/yaml_archive.h"

namespace throwcam {

namespace {

// A study's cameras section on its own, for plan.yaml.
struct CamerasSection {
  std::vector<CameraSpec> cameras;
  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("cameras", cameras, Spec(), "the planned cameras");
  }
};

}  // namespace

int RunPlan(const CommonArgs& args, const PlanArgs& plan) {
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  OutputDir out(OutputPathFor(args, study, "plan"));
  const TrajectoryObjective objective = MakeObjective(study);
  const PlanningConstraints constraints(study.planner, NominalFlight(study, 10),
                                        study.object.radius_m);
  PoseSearchOptions options;
  options.cameras = plan.cameras;
  options.aim = plan.aim.empty() ? study.planner.aim : plan.aim;
  options.global = plan.global;
  options.local = plan.local;
  options.strategy = plan.strategy;
  options.global_evaluations = plan.global_evaluations;
  options.local_evaluations = plan.local_evaluations;
  options.starts = plan.starts;
  options.seed = static_cast<std::uint64_t>(study.seed);
  options.aim_point_m = study.launch.nominal.position_m;
  options.sensor = study.sensor;
  PoseSearchSummary result;
  try {
    result = SearchPoses(objective, constraints, options);
  } catch (const Error& e) {
    throw InputError({"plan options", 0, 0}, e.what());
  }
  if (!result.feasible) {
    throw InputError(loaded.source.At("planner"),
                     "no feasible placement found: every pose tried breaks the search box, a "
                     "keep-out, a clearance or the visibility rule");
  }

  // The plan as a study's cameras section, and its validation through the image pipeline.
  Study checked = study;
  checked.cameras.clear();
  checked.calibrated.clear();
  CsvWriter poses("camera,x_m,y_m,z_m,yaw_deg,pitch_deg");
  for (size_t i = 0; i < result.cameras.size(); ++i) {
    const PlannedCamera& p = result.cameras[i];
    CameraSpec spec;
    spec.name = "P" + std::to_string(i + 1);
    spec.position_m = p.position_m;
    spec.yaw_deg = RadToDeg(p.yaw_rad);
    spec.pitch_deg = RadToDeg(p.pitch_rad);
    checked.cameras.push_back(spec);
    poses.Text(spec.name);
    for (int c = 0; c < 3; ++c) poses.Fixed(p.position_m[c], 4);
    poses.Fixed(*spec.yaw_deg, 3).Fixed(*spec.pitch_deg, 3).EndRow();
  }
  CamerasSection section{checked.cameras};
  out.WriteText("plan.csv", poses.str());
  out.WriteText("plan.yaml", "# Cameras chosen by throwcam plan; paste into a study.\n" +
                                 YamlWriter::Write(section));
  CsvWriter convergence("evaluation,best_total_error_mm");
  for (const auto& [e, v] : result.convergence) convergence.Int(e).Fixed(v, 4).EndRow();
  out.WriteText("convergence.csv", convergence.str());

  nlohmann::json summary;
  summary["command"] = "plan";
  summary["study"] = study.name;
  summary["cameras"] = plan.cameras;
  summary["aim"] = options.aim;
  summary["global"] = options.global;
  summary["local"] = options.local;
  summary["strategy"] = options.strategy;
  summary["termination"] = result.termination;
  summary["evaluations"] = result.evaluations;
  summary["wall_s"] = result.wall_s;
  summary["total_error_mm"] = result.total_error_mm;
  summary["sub_trajectory_error_mm"] = result.value.sub_mm;
  summary["lost_frames"] = result.value.lost_frames;
  nlohmann::json pose_list = nlohmann::json::array();
  for (const PlannedCamera& p : result.cameras) {
    pose_list.push_back({{"position_m", {p.position_m.x(), p.position_m.y(), p.position_m.z()}},
                         {"yaw_deg", RadToDeg(p.yaw_rad)},
                         {"pitch_deg", RadToDeg(p.pitch_rad)}});
  }
  summary["poses"] = pose_list;
  if (plan.validate_throws > 0) {
    checked.launch.throws = study.planner.objective_throws + plan.validate_throws;
    const std::vector<Camera> cameras = checked.MakeCameras();
    std::vector<int> indices;
    for (size_t i = 0; i < cameras.size(); ++i) indices.push_back(static_cast<int>(i));
    ObserveOptions observe;
    observe.threads = plan.threads;
    observe.first_throw = study.planner.objective_throws;  // fresh throws
    observe.throws = plan.validate_throws;
    observe.pipeline = "image";
    const auto measured = ObserveThrows(checked, cameras, indices, observe);
    observe.pipeline = "analytic";
    const auto predicted = ObserveThrows(checked, cameras, indices, observe);
    const double penalty = study.planner.lost_frame_penalty_mm;
    const ObjectiveValue m = ObservedObjective(measured, penalty);
    const ObjectiveValue p = ObservedObjective(predicted, penalty, /*predicted=*/true);
    const double n = static_cast<double>(plan.validate_throws);
    summary["validation"] = {{"throws", plan.validate_throws},
                             {"first_throw", study.planner.objective_throws},
                             {"predicted_total_error_mm", p.total_mm},
                             {"measured_total_error_mm", m.total_mm},
                             {"measured_lost_frames", std::lround(m.lost_frames * n)},
                             {"predicted_lost_frames", std::lround(p.lost_frames * n)}};
  }
  WriteStandardFiles(out, study, summary);
  out.Commit();
  if (!args.quiet) {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "%d camera(s), %s aim, %s + %s (%s): %d evaluations in %.2f s (%s)\n"
                  "predicted total trajectory error: %.2f mm\n",
                  plan.cameras, options.aim.c_str(), options.global.c_str(), options.local.c_str(),
                  options.strategy.c_str(), result.evaluations, result.wall_s,
                  result.termination.c_str(), result.total_error_mm);
    std::cout << line;
    for (size_t i = 0; i < result.cameras.size(); ++i) {
      const PlannedCamera& p = result.cameras[i];
      std::snprintf(line, sizeof(line),
                    "  P%zu at (%.3f, %.3f, %.3f) m, yaw %.1f deg, pitch %.1f deg\n", i + 1,
                    p.position_m.x(), p.position_m.y(), p.position_m.z(), RadToDeg(p.yaw_rad),
                    RadToDeg(p.pitch_rad));
      std::cout << line;
    }
    if (summary.contains("validation")) {
      const auto& v = summary["validation"];
      std::snprintf(line, sizeof(line),
                    "validation on %d fresh throws: predicted %.2f mm, image pipeline %.2f mm "
                    "(%d lost frames)\n",
                    plan.validate_throws, v["predicted_total_error_mm"].get<double>(),
                    v["measured_total_error_mm"].get<double>(),
                    v["measured_lost_frames"].get<int>());
      std::cout << line;
    }
    std::cout << "wrote " << out.final_path().string()
              << "/{plan.csv, plan.yaml, convergence.csv, summary.json, study.resolved.yaml}\n";
  }
  return 0;
}

}  // namespace throwcam

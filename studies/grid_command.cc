// throwcam grid: the paper's single-camera grid search (Algorithms 1, 2, 4) on the analytic
// error model, or a dense grid at any spacing: the four best positions, one per
// sub-trajectory, with their errors and the number of objective evaluations.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "dynamics/cvode_integrator.h"
#include "imaging/trajectory_errors.h"
#include "planner/grid_search.h"
#include "studies/command_support.h"
#include "studies/csv.h"

namespace throwcam {

Trajectory NominalFlight(const Study& study, int oversample) {
  CaptureOptions dense = study.capture;
  dense.fps = study.capture.fps * oversample;
  dense.frames = (study.capture.frames - 1) * oversample + 1;
  CvodeIntegrator integrator;
  Throw nominal;
  nominal.launch = study.launch.nominal;
  nominal.object = study.object;
  return integrator.Fly(nominal, study.environment, dense);
}

std::vector<Trajectory> ObjectiveThrows(const Study& study) {
  CvodeIntegrator integrator;
  std::vector<Trajectory> out;
  const int n = std::min(study.planner.objective_throws, study.launch.throws);
  for (int i = 0; i < n; ++i) {
    out.push_back(integrator.Fly(
        DrawThrow(study.launch, study.object, static_cast<std::uint64_t>(study.seed), i),
        study.environment, study.capture));
  }
  return out;
}

TrajectoryObjective MakeObjective(const Study& study) {
  NoiseModel noise = study.imaging.noise_model;
  noise.border_margin_px = std::max(noise.border_margin_px, study.planner.view_margin_px);
  return TrajectoryObjective(ObjectiveThrows(study), study.object.radius_m, noise,
                             study.planner.lost_frame_penalty_mm);
}

int RunGrid(const CommonArgs& args, const GridArgs& grid) {
  const auto start = std::chrono::steady_clock::now();
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  if (grid.spacing_mm != 0 && grid.spacing_mm < 10) {
    throw InputError({"--spacing-mm", 0, 0}, "must be 0 (the paper's stages) or at least 10");
  }
  OutputDir out(OutputPathFor(args, study, "grid"));
  const TrajectoryObjective objective = MakeObjective(study);
  const PlanningConstraints constraints(study.planner, NominalFlight(study, 10),
                                        study.object.radius_m);
  const Vec3 aim = study.launch.nominal.position_m;
  const PlacementScore score = [&](const Vec3& p) {
    GridRecord r;
    r.position_m = p;
    // Position first: the launch point, where no aim is possible, is on the grid.
    r.feasibility = constraints.CheckPosition(p);
    if (r.feasibility != Feasibility::kOk) return r;
    Camera camera;
    camera.name = "grid";
    camera.intrinsics = Intrinsics::Ideal(study.sensor);
    camera.pose = CameraPose::LookAt(p, aim);
    r.feasibility = constraints.Check(camera);
    if (r.feasibility == Feasibility::kOk) r.value = objective.Evaluate({camera});
    return r;
  };
  const GridSearchResult result =
      grid.spacing_mm == 0 ? PaperGridSearch(study.planner, score, grid.threads)
                           : DenseGridSearch(study.planner, grid.spacing_mm, score, grid.threads);

  CsvWriter records(
      "stage,x_mm,y_mm,z_mm,feasibility,total_error_mm,sub1_error_mm,sub2_error_mm,"
      "sub3_error_mm,sub4_error_mm,lost_frames");
  int best_total = -1;
  for (size_t i = 0; i < result.records.size(); ++i) {
    const GridRecord& r = result.records[i];
    records.Int(r.stage);
    for (int c = 0; c < 3; ++c) records.Int(std::lround(r.position_m[c] * 1000));
    records.Text(ToString(r.feasibility));
    if (r.feasibility == Feasibility::kOk) {
      records.Fixed(r.value.total_mm, 3);
      for (double e : r.value.sub_mm) records.Fixed(e, 3);
      records.Fixed(r.value.lost_frames, 2);
      if (best_total < 0 ||
          r.value.total_mm < result.records[static_cast<size_t>(best_total)].value.total_mm) {
        best_total = static_cast<int>(i);
      }
    } else {
      for (int k = 0; k < 6; ++k) records.Text("");
    }
    records.EndRow();
  }
  if (best_total < 0) {
    throw InputError(loaded.source.At("planner"),
                     "no grid position is feasible: widen the search box or relax the "
                     "keep-outs and clearances");
  }
  const auto ranges = SubTrajectoryRanges(objective.frames());
  CsvWriter best("sub_trajectory,frames,x_mm,y_mm,z_mm,sub_error_mm,total_error_mm");
  nlohmann::json best_json = nlohmann::json::array();
  for (size_t s = 0; s < 4; ++s) {
    const GridRecord& r = result.records[static_cast<size_t>(result.best[s])];
    const std::string frames =
        std::to_string(ranges[s].first + 1) + "-" + std::to_string(ranges[s].second);
    best.Int(static_cast<long long>(s + 1)).Text(frames);
    for (int c = 0; c < 3; ++c) best.Int(std::lround(r.position_m[c] * 1000));
    best.Fixed(r.value.sub_mm[s], 3).Fixed(r.value.total_mm, 3).EndRow();
    best_json.push_back(
        {{"sub_trajectory", s + 1},
         {"frames", frames},
         {"position_mm",
          {std::lround(r.position_m.x() * 1000), std::lround(r.position_m.y() * 1000),
           std::lround(r.position_m.z() * 1000)}},
         {"sub_error_mm", r.value.sub_mm[s]},
         {"total_error_mm", r.value.total_mm}});
  }
  out.WriteText("grid.csv", records.str());
  out.WriteText("best.csv", best.str());
  const GridRecord& top = result.records[static_cast<size_t>(best_total)];
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json summary;
  summary["command"] = "grid";
  summary["study"] = study.name;
  summary["search"] = grid.spacing_mm == 0 ? "paper (500, 250, 100 mm)"
                                           : "dense " + std::to_string(grid.spacing_mm) + " mm";
  summary["evaluations"] = result.evaluations;
  summary["points"] = result.records.size();
  summary["wall_s"] = wall;
  summary["objective_throws"] = objective.throws().size();
  summary["total_error_mm"] = top.value.total_mm;
  summary["poses"] = {{{"position_m", {top.position_m.x(), top.position_m.y(), top.position_m.z()}},
                       {"look_at_m", {aim.x(), aim.y(), aim.z()}}}};
  summary["best_per_sub_trajectory"] = best_json;
  WriteStandardFiles(out, study, summary);
  out.Commit();
  if (!args.quiet) {
    std::cout << summary["search"].get<std::string>() << " grid: " << result.evaluations
              << " evaluations in " << wall << " s\n";
    for (const auto& b : best_json) {
      char line[200];
      std::snprintf(line, sizeof(line),
                    "best for frames %-5s: (%5ld, %5ld, %5ld) mm, sub-trajectory error %.2f mm, "
                    "total %.2f mm\n",
                    b["frames"].get<std::string>().c_str(), b["position_mm"][0].get<long>(),
                    b["position_mm"][1].get<long>(), b["position_mm"][2].get<long>(),
                    b["sub_error_mm"].get<double>(), b["total_error_mm"].get<double>());
      std::cout << line;
    }
    char line[160];
    std::snprintf(line, sizeof(line), "best total: (%ld, %ld, %ld) mm, %.2f mm\n",
                  std::lround(top.position_m.x() * 1000), std::lround(top.position_m.y() * 1000),
                  std::lround(top.position_m.z() * 1000), top.value.total_mm);
    std::cout << line << "wrote " << out.final_path().string()
              << "/{grid.csv, best.csv, summary.json, study.resolved.yaml}\n";
  }
  return 0;
}

}  // namespace throwcam

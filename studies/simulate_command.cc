// throwcam simulate: fly the study's throws and write trajectory.csv, catch.csv, summary.json.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>

#include "dynamics/cvode_integrator.h"
#include "studies/command_support.h"
#include "studies/csv.h"

namespace throwcam {

int RunSimulate(const CommonArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  OutputDir out(OutputPathFor(args, study, "simulate"));

  const std::vector<Throw> throws =
      DrawThrows(study.launch, study.object, static_cast<std::uint64_t>(study.seed));
  CvodeIntegrator integrator;
  std::vector<Trajectory> flights;
  flights.reserve(throws.size());
  double steps = 0.0;
  for (const Throw& t : throws) {
    flights.push_back(integrator.Fly(t, study.environment, study.capture));
    steps += static_cast<double>(integrator.last_summary().steps);
  }

  CsvWriter trajectory("throw,frame,t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s");
  CsvWriter catches("throw,t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s");
  int min_frames = std::numeric_limits<int>::max();
  int max_frames = 0;
  int caught = 0;
  Vec3 catch_sum = Vec3::Zero();
  Vec3 catch_sq = Vec3::Zero();
  double t_min = std::numeric_limits<double>::infinity();
  double t_max = -t_min;
  for (size_t i = 0; i < flights.size(); ++i) {
    const Trajectory& f = flights[i];
    for (int k = 0; k < f.frames(); ++k) {
      const auto s = static_cast<size_t>(k);
      trajectory.Int(static_cast<long long>(i)).Int(k).Fixed(f.t_s[s], 9);
      for (int c = 0; c < 3; ++c) trajectory.Fixed(f.position_m[s][c], 9);
      for (int c = 0; c < 3; ++c) trajectory.Fixed(f.velocity_m_s[s][c], 9);
      trajectory.EndRow();
    }
    min_frames = std::min(min_frames, f.frames());
    max_frames = std::max(max_frames, f.frames());
    if (f.catch_event) {
      const CatchEvent& c = *f.catch_event;
      catches.Int(static_cast<long long>(i)).Fixed(c.t_s, 9);
      for (int j = 0; j < 3; ++j) catches.Fixed(c.position_m[j], 9);
      for (int j = 0; j < 3; ++j) catches.Fixed(c.velocity_m_s[j], 9);
      catches.EndRow();
      ++caught;
      catch_sum += c.position_m;
      catch_sq += c.position_m.cwiseProduct(c.position_m);
      t_min = std::min(t_min, c.t_s);
      t_max = std::max(t_max, c.t_s);
    }
  }
  out.WriteText("trajectory.csv", trajectory.str());
  out.WriteText("catch.csv", catches.str());

  nlohmann::json summary;
  summary["command"] = "simulate";
  summary["study"] = study.name;
  summary["seed"] = study.seed;
  summary["throws"] = throws.size();
  summary["frames_per_throw"] = {{"min", min_frames}, {"max", max_frames}};
  summary["throws_reaching_catch_plane"] = caught;
  if (caught > 0) {
    const Vec3 mean = catch_sum / caught;
    const Vec3 var = (catch_sq / caught - mean.cwiseProduct(mean)).cwiseMax(0.0);
    summary["catch_point_m"] = {
        {"mean", {mean.x(), mean.y(), mean.z()}},
        {"std", {std::sqrt(var.x()), std::sqrt(var.y()), std::sqrt(var.z())}}};
    summary["catch_t_s"] = {{"min", t_min}, {"max", t_max}};
  }
  summary["integrator"] = {{"method", "CVODE Adams, fixed-point"},
                           {"mean_steps_per_throw", steps / static_cast<double>(throws.size())}};
  summary["wall_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteStandardFiles(out, study, summary);
  out.Commit();
  if (!args.quiet) {
    std::cout << "simulated " << throws.size() << " throws of '" << study.name << "' ("
              << min_frames << "-" << max_frames << " frames each, " << caught
              << " reach the catch plane y = " << study.capture.catch_plane_y_m << " m)\n";
    if (caught > 0) {
      const Vec3 mean = catch_sum / caught;
      char line[160];
      std::snprintf(line, sizeof(line),
                    "mean catch point: (%.4f, %.4f, %.4f) m at t = %.4f-%.4f s\n", mean.x(),
                    mean.y(), mean.z(), t_min, t_max);
      std::cout << line;
    }
    std::cout << "wrote " << out.final_path().string() << "/{trajectory.csv, catch.csv, "
              << "summary.json, study.resolved.yaml}\n";
  }
  return 0;
}

}  // namespace throwcam

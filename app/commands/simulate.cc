// throwcam simulate: fly the study's throws; trajectory.csv, catch.csv, summary.json.
#include <chrono>
#include <iostream>
#include <limits>

#include "app/commands.h"
#include "studies/csv_writer.h"
#include "workflows/parts.h"
#include "workflows/simulate.h"

namespace throwcam {

SimulateSummary WriteSimulate(OutputDir& out, const Study& study, const ProgressFn& progress,
                              bool trajectory) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<CsvFile> frames;
  if (trajectory) {
    frames.emplace(out.Path("trajectory.csv"), "throw,frame,t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s");
  }
  CsvFile catches(out.Path("catch.csv"), "throw,t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s");
  const SimulateSummary s = Simulate(
      study,
      [&](const Throw& t, const Trajectory& f) {
        for (int k = 0; frames && k < f.frames(); ++k) {
          const auto i = static_cast<size_t>(k);
          CsvWriter& row = frames->row();
          row.Int(t.index).Int(k).Fixed(f.t_s[i], 9);
          for (int c = 0; c < 3; ++c) row.Fixed(f.position_m[i][c], 9);
          for (int c = 0; c < 3; ++c) row.Fixed(f.velocity_m_s[i][c], 9);
          row.EndRow();
        }
        if (!f.catch_event) return;
        const CatchEvent& c = *f.catch_event;
        CsvWriter& row = catches.row();
        row.Int(t.index).Fixed(c.t_s, 9);
        for (int j = 0; j < 3; ++j) row.Fixed(c.position_m[j], 9);
        for (int j = 0; j < 3; ++j) row.Fixed(c.velocity_m_s[j], 9);
        row.EndRow();
      },
      progress);
  if (frames) frames->Close();
  catches.Close();
  nlohmann::json summary;
  summary["command"] = "simulate";
  summary["study"] = study.name;
  summary["seed"] = study.seed;
  summary["throws"] = s.throws;
  summary["frames_per_throw"] = {{"min", s.min_frames}, {"max", s.max_frames}};
  summary["throws_reaching_catch_plane"] = s.caught;
  if (s.caught > 0) {
    summary["catch_point_m"] = {{"mean", JsonVec(s.catch_mean_m)}, {"std", JsonVec(s.catch_std_m)}};
    summary["catch_t_s"] = {{"min", s.catch_t_min_s}, {"max", s.catch_t_max_s}};
  }
  summary["integrator"] = {{"method", "CVODE Adams, fixed-point"},
                           {"mean_steps_per_throw", s.mean_steps_per_throw}};
  summary["wall_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteStandardFiles(out, study, summary);
  return s;
}

// A part's throws (object.shape): the rigid body's pose and spin at every frame, and at the
// catch plane.
void WritePartSimulate(OutputDir& out, const Study& study, bool quiet) {
  const auto start = std::chrono::steady_clock::now();
  const ShapeSpec& shape = *study.object.shape;
  const RigidBodyModel model = PartFlightModel(study);
  const AttitudeLaunch attitude = PartAttitude(study);
  const char* header =
      "throw,frame,t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,qw,qx,qy,qz,wx_rad_s,wy_rad_s,wz_rad_s";
  CsvFile frames(out.Path("trajectory.csv"), header);
  CsvFile catches(out.Path("catch.csv"), header);
  const auto write = [](CsvWriter& row, int i, int k, double t, const RigidBodyState& x) {
    row.Int(i);
    if (k >= 0) row.Int(k); else row.Text("catch");
    row.Fixed(t, 9);
    for (int c = 0; c < 3; ++c) row.Fixed(x.position_m[c], 9);
    for (int c = 0; c < 3; ++c) row.Fixed(x.velocity_m_s[c], 9);
    const Quat q = x.orientation.normalized();
    row.Fixed(q.w(), 9).Fixed(q.x(), 9).Fixed(q.y(), 9).Fixed(q.z(), 9);
    for (int c = 0; c < 3; ++c) row.Fixed(x.angular_velocity_body_rad_s[c], 9);
    row.EndRow();
  };
  int caught = 0;
  int min_frames = std::numeric_limits<int>::max();
  int max_frames = 0;
  double worst_momentum_drift = 0;  // |L(t) - L(0)| / |L(0)|, torque-free flights
  for (int i = 0; i < study.launch.throws; ++i) {
    const RigidTrajectory f = FlyPart(study, model, attitude, i);
    const int n = static_cast<int>(f.states.size());
    min_frames = std::min(min_frames, n);
    max_frames = std::max(max_frames, n);
    for (int k = 0; k < n; ++k) write(frames.row(), i, k, f.t_s[static_cast<size_t>(k)], f.states[static_cast<size_t>(k)]);
    if (f.catch_state) {
      ++caught;
      write(catches.row(), i, -1, *f.catch_time_s, *f.catch_state);
    }
    if (!model.aero && n > 0) {
      const Vec3 l0 = model.AngularMomentumWorld(f.states.front());
      for (const RigidBodyState& x : f.states) {
        if (l0.norm() > 0) {
          worst_momentum_drift = std::max(worst_momentum_drift, (model.AngularMomentumWorld(x) - l0).norm() / l0.norm());
        }
      }
    }
  }
  frames.Close();
  catches.Close();
  nlohmann::json summary;
  summary["command"] = "simulate";
  summary["study"] = study.name;
  summary["seed"] = study.seed;
  summary["shape"] = ToString(shape.kind);
  summary["throws"] = study.launch.throws;
  summary["frames_per_throw"] = {{"min", min_frames}, {"max", max_frames}};
  summary["throws_reaching_catch_plane"] = caught;
  summary["mass_kg"] = model.mass.mass_kg;
  summary["principal_inertia_kg_m2"] = JsonVec(model.mass.principal_inertia_kg_m2);
  summary["aerodynamics"] = model.aero ? "drag on the projected area" : "none (torque-free)";
  if (!model.aero) summary["worst_relative_angular_momentum_drift"] = worst_momentum_drift;
  summary["integrator"] = "CVODE Adams, fixed-point; 13 states (position, velocity, quaternion, body rates)";
  summary["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteStandardFiles(out, study, summary);
  if (!quiet) {
    std::cout << "simulated " << study.launch.throws << " throws of the " << ToString(shape.kind)
              << " part of '" << study.name << "' (" << min_frames << "-" << max_frames
              << " frames each, " << caught << " reach the catch plane y = "
              << study.capture.catch_plane_y_m << " m)\n";
  }
}

Command SimulateCommand() {
  return {"simulate", "fly the study's throws (CVODE) and write trajectory.csv and catch.csv",
          [](CLI::App& cmd) -> RunFn {
            auto args = std::make_shared<StudyArgs>();
            AddStudyArgs(cmd, *args);
            return [args] {
              CommandRun run(*args, "simulate");
              const Study& study = run.study();
              if (study.object.shape) {
                WritePartSimulate(run.out(), study, run.quiet());
                run.Commit();
                run.SayWrote();
                return 0;
              }
              const SimulateSummary s = WriteSimulate(run.out(), study, run.progress(), true);
              run.Commit();
              if (run.quiet()) return 0;
              std::cout << "simulated " << s.throws << " throws of '" << study.name << "' ("
                        << s.min_frames << "-" << s.max_frames << " frames each, " << s.caught
                        << " reach the catch plane y = " << study.capture.catch_plane_y_m
                        << " m)\n";
              if (s.caught > 0) {
                std::cout << Format("mean catch point: (%.4f, %.4f, %.4f) m at t = %.4f-%.4f s\n",
                                    s.catch_mean_m.x(), s.catch_mean_m.y(), s.catch_mean_m.z(),
                                    s.catch_t_min_s, s.catch_t_max_s);
              }
              run.SayWrote();
              return 0;
            };
          }};
}

}  // namespace throwcam

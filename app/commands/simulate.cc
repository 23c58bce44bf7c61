// throwcam simulate: fly the study's throws; trajectory.csv, catch.csv, summary.json.
#include <chrono>
#include <iostream>

#include "app/commands.h"
#include "studies/csv_writer.h"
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

Command SimulateCommand() {
  return {"simulate", "fly the study's throws (CVODE) and write trajectory.csv and catch.csv",
          [](CLI::App& cmd) -> RunFn {
            auto args = std::make_shared<StudyArgs>();
            AddStudyArgs(cmd, *args);
            return [args] {
              CommandRun run(*args, "simulate");
              const Study& study = run.study();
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

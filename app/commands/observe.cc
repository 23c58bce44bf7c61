// throwcam observe: watch the study's throws with its cameras through the image pipeline or
// the analytic sensor, reconstruct every frame, and report the paper's errors (Eq. 3.1-3.6).
#include <chrono>
#include <iostream>

#include "app/commands.h"
#include "studies/csv_writer.h"

namespace throwcam {

ObserveSummary WriteObserve(OutputDir& out, const Study& study,
                            const std::vector<std::string>& cameras, const ObserveOptions& options,
                            bool rows) {
  const auto start = std::chrono::steady_clock::now();
  const bool analytic = options.sensor == SensorKind::kAnalytic;
  std::optional<CsvFile> measurements, errors;
  if (rows) {
    measurements.emplace(out.Path("measurements.csv"),
                         "throw,frame,camera,visible,u_px,v_px,radius_px");
    errors.emplace(out.Path("errors.csv"),
                   std::string("throw,frame,x_m,y_m,z_m,est_x_m,est_y_m,est_z_m,error_mm") +
                       (analytic ? ",predicted_error_mm" : ""));
  }
  const ObserveSummary s = ObserveThrows(
      study,
      SelectCameras(study, cameras, [](size_t) { return SourceLocation{"--cameras", 0, 0}; }),
      options, [&](const ThrowObservation& t) {
        if (!rows) return;
        for (size_t k = 0; k < t.frames.size(); ++k) {
          const FrameObservation& f = t.frames[k];
          for (const Measurement& m : f.measurements) {
            CsvWriter& row = measurements->row();
            row.Int(t.throw_index).Int(static_cast<long long>(k));
            row.Text(cameras[static_cast<size_t>(m.camera)]).Int(m.visible ? 1 : 0);
            if (m.visible) {
              row.Fixed(m.center_px.x(), 4).Fixed(m.center_px.y(), 4).Fixed(m.radius_px, 4);
            } else {
              row.Text("").Text("").Text("");
            }
            row.EndRow();
          }
          CsvWriter& row = errors->row();
          row.Int(t.throw_index).Int(static_cast<long long>(k));
          for (int c = 0; c < 3; ++c) row.Fixed(t.truth.position_m[k][c], 6);
          if (f.error_mm) {
            for (int c = 0; c < 3; ++c) row.Fixed(f.reconstruction.position_m[c], 6);
            row.Fixed(*f.error_mm, 3);
          } else {
            row.Text("").Text("").Text("").Text("");
          }
          if (analytic) {
            if (f.predicted_error_mm) {
              row.Fixed(*f.predicted_error_mm, 3);
            } else {
              row.Text("");
            }
          }
          row.EndRow();
        }
      });
  if (rows) {
    measurements->Close();
    errors->Close();
  }
  nlohmann::json summary;
  summary["command"] = "observe";
  summary["study"] = study.name;
  summary["sensor"] = ToString(options.sensor);
  summary["reconstruction"] = ToString(study.imaging.reconstruction);
  summary["detector"] = ToString(study.imaging.detector.method);
  summary["cameras"] = cameras;
  summary["throws"] = s.throws;
  nlohmann::json per_frame = nlohmann::json::array();
  for (const std::optional<double>& e : s.mean_error_mm_per_frame) {
    per_frame.push_back(e ? nlohmann::json(*e) : nlohmann::json(nullptr));
  }
  summary["mean_error_mm_per_frame"] = per_frame;    // Eq. 3.1, averaged over throws
  summary["total_error_mm"] = s.mean.total_mm;       // Eq. 3.2, averaged over throws
  summary["sub_trajectory_error_mm"] = s.mean.sub_mm;  // Eq. 3.3-3.6
  summary["lost_frames"] = s.mean.lost_frames;
  if (s.predicted_total_error_mm) summary["predicted_total_error_mm"] = *s.predicted_total_error_mm;
  summary["threads"] = options.threads;
  summary["wall_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteStandardFiles(out, study, summary);
  return s;
}

namespace {

struct ObserveArgs {
  StudyArgs study;
  std::string cameras;
  ObserveOptions options;
};

}  // namespace

Command ObserveCommand() {
  return {"observe",
          "watch the throws with the cameras (image pipeline or analytic sensor), reconstruct, "
          "and report the paper's errors",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<ObserveArgs>();
            a->options.threads = 2;
            AddStudyArgs(cmd, a->study);
            AddSensor(cmd, a->options.sensor);
            cmd.add_option("--cameras", a->cameras, "cameras to use, e.g. C1,C3,C4 (default: all)");
            AddThreads(cmd, a->options.threads);
            return [a] {
              CommandRun run(a->study, "observe");
              const Study& study = run.study();
              const std::vector<std::string> cameras = CameraNames(study, a->cameras);
              ObserveOptions options = a->options;
              options.progress = run.progress();
              const ObserveSummary s = WriteObserve(run.out(), study, cameras, options, true);
              run.Commit();
              if (run.quiet()) return 0;
              const TrajectoryErrors& m = s.mean;
              std::cout << Format(
                  "observed %d throws with %s (%s pipeline, %s reconstruction)\n"
                  "total trajectory error (Eq. 3.2): %.1f mm; sub-trajectories (Eq. 3.3-3.6): "
                  "%.1f, %.1f, %.1f, %.1f mm; lost frames: %d\n",
                  s.throws, a->cameras.empty() ? "all cameras" : a->cameras.c_str(),
                  std::string(ToString(options.sensor)).c_str(),
                  std::string(ToString(study.imaging.reconstruction)).c_str(), m.total_mm,
                  m.sub_mm[0], m.sub_mm[1], m.sub_mm[2], m.sub_mm[3], m.lost_frames);
              if (s.predicted_total_error_mm) {
                std::cout << Format("analytic model's predicted total error: %.1f mm\n",
                                    *s.predicted_total_error_mm);
              }
              run.SayWrote();
              return 0;
            };
          }};
}

}  // namespace throwcam

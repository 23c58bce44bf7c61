// throwcam observe: watch the study's throws with its cameras through the image pipeline or
// the analytic sensor, reconstruct every frame, and report the paper's errors (Eq. 3.1-3.6).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "imaging/trajectory_errors.h"
#include "studies/command_support.h"
#include "studies/csv.h"
#include "studies/observation.h"

namespace throwcam {

int RunObserve(const CommonArgs& args, const ObserveArgs& observe) {
  const auto start = std::chrono::steady_clock::now();
  if (observe.pipeline != "image" && observe.pipeline != "analytic") {
    throw InputError(SourceLocation{"--pipeline", 0, 0},
                     "must be 'image' or 'analytic', found '" + observe.pipeline + "'");
  }
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  const std::vector<int> indices = SelectCameras(study, observe.cameras);
  const std::vector<Camera> all = study.MakeCameras();
  std::vector<Camera> cameras;
  for (int i : indices) cameras.push_back(all[static_cast<size_t>(i)]);
  OutputDir out(OutputPathFor(args, study, "observe"));

  ObserveOptions options;
  options.pipeline = observe.pipeline;
  options.threads = observe.threads;
  options.show_progress = !args.quiet;
  const std::vector<ThrowObservation> throws = ObserveThrows(study, cameras, indices, options);

  const bool analytic = observe.pipeline == "analytic";
  CsvWriter measurements("throw,frame,camera,visible,u_px,v_px,radius_px");
  CsvWriter errors(analytic ? "throw,frame,x_m,y_m,z_m,est_x_m,est_y_m,est_z_m,error_mm,"
                              "predicted_error_mm"
                            : "throw,frame,x_m,y_m,z_m,est_x_m,est_y_m,est_z_m,error_mm");
  const int frames = study.capture.frames;
  std::vector<double> frame_sum(static_cast<size_t>(frames), 0.0);
  std::vector<int> frame_count(static_cast<size_t>(frames), 0);
  std::vector<double> predicted_sum(static_cast<size_t>(frames), 0.0);
  TrajectoryErrors mean;
  double predicted_total = 0.0;
  for (size_t i = 0; i < throws.size(); ++i) {
    const ThrowObservation& t = throws[i];
    std::vector<std::optional<double>> per_frame;
    for (size_t k = 0; k < t.frames.size(); ++k) {
      const FrameObservation& f = t.frames[k];
      for (const Measurement& m : f.measurements) {
        measurements.Int(static_cast<long long>(i)).Int(static_cast<long long>(k));
        measurements.Text(cameras[static_cast<size_t>(m.camera)].name).Int(m.visible ? 1 : 0);
        if (m.visible) {
          measurements.Fixed(m.center_px.x(), 4).Fixed(m.center_px.y(), 4).Fixed(m.radius_px, 4);
        } else {
          measurements.Text("").Text("").Text("");
        }
        measurements.EndRow();
      }
      const Vec3& x = t.truth.position_m[k];
      errors.Int(static_cast<long long>(i)).Int(static_cast<long long>(k));
      for (int c = 0; c < 3; ++c) errors.Fixed(x[c], 6);
      if (f.error_mm) {
        for (int c = 0; c < 3; ++c) errors.Fixed(f.reconstruction.position_m[c], 6);
        errors.Fixed(*f.error_mm, 3);
        frame_sum[k] += *f.error_mm;
        ++frame_count[k];
      } else {
        errors.Text("").Text("").Text("").Text("");
      }
      if (analytic) {
        if (f.predicted_error_mm) {
          errors.Fixed(*f.predicted_error_mm, 3);
          predicted_sum[k] += *f.predicted_error_mm;
          predicted_total += *f.predicted_error_mm;
        } else {
          errors.Text("");
        }
      }
      errors.EndRow();
      per_frame.push_back(f.error_mm);
    }
    const TrajectoryErrors e = SumTrajectoryErrors(per_frame);
    mean.total_mm += e.total_mm / static_cast<double>(throws.size());
    for (size_t s = 0; s < 4; ++s)
      mean.sub_mm[s] += e.sub_mm[s] / static_cast<double>(throws.size());
    mean.lost_frames += e.lost_frames;
  }
  out.WriteText("measurements.csv", measurements.str());
  out.WriteText("errors.csv", errors.str());

  nlohmann::json summary;
  summary["command"] = "observe";
  summary["study"] = study.name;
  summary["pipeline"] = observe.pipeline;
  summary["reconstruction"] = study.imaging.reconstruction;
  summary["detector"] = study.imaging.detector.method;
  std::vector<std::string> names;
  for (const Camera& c : cameras) names.push_back(c.name);
  summary["cameras"] = names;
  summary["throws"] = throws.size();
  nlohmann::json per_frame = nlohmann::json::array();
  for (int k = 0; k < frames; ++k) {
    const auto s = static_cast<size_t>(k);
    per_frame.push_back(frame_count[s] ? nlohmann::json(frame_sum[s] / frame_count[s])
                                       : nlohmann::json(nullptr));
  }
  summary["mean_error_mm_per_frame"] = per_frame;    // Eq. 3.1, averaged over throws
  summary["total_error_mm"] = mean.total_mm;         // Eq. 3.2, averaged over throws
  summary["sub_trajectory_error_mm"] = mean.sub_mm;  // Eq. 3.3-3.6
  summary["lost_frames"] = mean.lost_frames;
  if (analytic) {
    summary["predicted_total_error_mm"] = predicted_total / static_cast<double>(throws.size());
  }
  summary["threads"] = observe.threads;
  summary["wall_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteStandardFiles(out, study, summary);
  out.Commit();
  if (!args.quiet) {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "observed %zu throws with %s (%s pipeline, %s reconstruction)\n"
                  "total trajectory error (Eq. 3.2): %.1f mm; sub-trajectories (Eq. 3.3-3.6): "
                  "%.1f, %.1f, %.1f, %.1f mm; lost frames: %d\n",
                  throws.size(), observe.cameras.empty() ? "all cameras" : observe.cameras.c_str(),
                  observe.pipeline.c_str(), study.imaging.reconstruction.c_str(), mean.total_mm,
                  mean.sub_mm[0], mean.sub_mm[1], mean.sub_mm[2], mean.sub_mm[3], mean.lost_frames);
    std::cout << line;
    if (analytic) {
      std::snprintf(line, sizeof(line), "analytic model's predicted total error: %.1f mm\n",
                    predicted_total / static_cast<double>(throws.size()));
      std::cout << line;
    }
    std::cout << "wrote " << out.final_path().string()
              << "/{measurements.csv, errors.csv, summary.json, study.resolved.yaml}\n";
  }
  return 0;
}

}  // namespace throwcam

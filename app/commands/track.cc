// throwcam track: the detector and the reconstruction on image sequences recorded elsewhere.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

#include "app/commands.h"
#include "studies/csv_writer.h"
#include "workflows/track.h"

namespace throwcam {
namespace {

struct TrackArgs {
  StudyArgs study;
  TrackOptions options;
  std::string images;
  bool online = false;
  double window_margin_px = 12.0;
};

int Run(const TrackArgs& a) {
  CommandRun run(a.study, "track");
  const Study& study = run.study();
  TrackOptions options = a.options;
  options.images = a.images;
  options.progress = run.progress();
  std::optional<OnlineTrackResult> online;
  if (a.online) {
    OnlineTrackOptions o;
    o.images = a.images;
    o.window_margin_px = a.window_margin_px;
    o.centres_only = a.options.centres_only;
    o.progress = run.progress();
    online = TrackOnline(study, o);
  }
  const TrackResult r = online ? online->track : TrackRecordings(study, options);
  if (!run.quiet()) {
    for (const std::string& w : r.warnings) std::cerr << w << "\n";
  }
  // sigma_m: the fused reconstruction's error per axis, sqrt(trace(covariance) / 3), as the
  // prediction datasets weight their frames; empty where it has none.
  // With time stamps, detections.csv gives each camera's (predict --detections takes them) and
  // has no row where a camera dropped the frame.
  CsvWriter track("frame,t_s,x_m,y_m,z_m,cameras,sigma_m");
  // Centres only: no radius, and each centre's sigma.
  const bool centres = a.options.centres_only;
  CsvWriter detections(std::string("frame,camera,status,u_px,v_px,radius_px") +
                       (r.stamped ? ",t_s" : "") + (centres ? ",sigma_px" : ""));
  for (size_t k = 0; k < r.frames.size(); ++k) {
    const TrackedFrame& f = r.frames[k];
    const Reconstruction& rec = f.reconstruction;
    track.Int(static_cast<long long>(k)).Fixed(f.t_s, 6);
    if (rec.ok()) {
      for (int c = 0; c < 3; ++c) track.Fixed(rec.position_m[c], 6);
    } else {
      track.Text("").Text("").Text("");
    }
    track.Int(rec.cameras_used);
    const double trace = rec.covariance_m2.trace();
    if (rec.ok() && trace > 0.0) {
      track.Fixed(std::sqrt(trace / 3.0), 9);
    } else {
      track.Text("");
    }
    track.EndRow();
    for (size_t c = 0; c < r.cameras.size(); ++c) {
      if (r.stamped && !f.present[c]) continue;
      const Detection& d = f.detections[c];
      detections.Int(static_cast<long long>(k)).Text(r.cameras[c].name).Text(ToString(d.status));
      if (d.status != DetectionStatus::kNotFound) {
        detections.Fixed(d.center_px.x(), 4).Fixed(d.center_px.y(), 4);
        if (d.has_radius) {
          detections.Fixed(d.radius_px, 4);
        } else {
          detections.Text("");
        }
      } else {
        detections.Text("").Text("").Text("");
      }
      if (r.stamped) detections.Fixed(f.stamps_s[c], 6);
      if (centres) {
        if (d.status != DetectionStatus::kNotFound && !d.has_radius) {
          detections.Fixed(d.sigma_center_px, 4);
        } else {
          detections.Text("");
        }
      }
      detections.EndRow();
    }
  }
  run.out().WriteText("track.csv", track.str());
  run.out().WriteText("detections.csv", detections.str());
  if (online) {
    std::vector<long long> numbers(online->online.size());
    for (size_t k = 0; k < numbers.size(); ++k) numbers[k] = static_cast<long long>(k);
    std::vector<double> times;
    for (const TrackedFrame& f : r.frames) times.push_back(f.t_s);
    run.out().WriteText("online.csv", OnlineCsv(numbers, online->online, study.capture.fps, times));
  }
  nlohmann::json summary;
  summary["command"] = "track";
  summary["study"] = study.name;
  summary["images"] = a.images;
  summary["frames"] = r.frames.size();
  summary["tracked_frames"] = r.tracked_frames;
  summary["time_stamps"] = r.stamped ? "timestamps.csv" : "frame index / capture.fps";
  nlohmann::json used = nlohmann::json::array();
  for (const TrackedCamera& c : r.cameras) {
    used.push_back({{"camera", c.name},
                    {"frames", c.frames},
                    {"dropped_frames", c.dropped},
                    {"background", c.median_background ? "median of the sequence"
                                                       : "background.png"}});
  }
  summary["cameras"] = used;
  if (!run.quiet()) {
    std::cout << "tracked " << r.tracked_frames << " of " << r.frames.size() << " frames with "
              << r.cameras.size() << " camera(s)\n";
  }
  if (online) {
    long hits = 0, whole = 0;
    std::vector<double> latency;
    for (const OnlineFrame& o : online->online) {
      hits += o.window_hits;
      whole += o.whole_searches;
      latency.push_back(o.latency_ms);
    }
    std::sort(latency.begin(), latency.end());
    const double median = latency.empty() ? 0.0 : latency[latency.size() / 2];
    nlohmann::json j = FinalCatchJson(online->online);
    j["window_margin_px"] = a.window_margin_px;
    j["window_detections"] = hits;
    j["whole_frame_searches"] = whole;
    j["median_frame_set_ms"] = median;
    summary["online"] = j;
    if (!run.quiet()) {
      std::cout << Format("online: %ld detections in the estimator's window, %ld whole-frame "
                          "searches; median %.2f ms per frame set (files not counted)\n",
                          hits, whole, median)
                << FinalCatchLine(online->online);
    }
  }
  run.Finish(summary);
  return 0;
}

}  // namespace

std::string OnlineCsv(const std::vector<long long>& numbers, const std::vector<OnlineFrame>& frames,
                      double fps, const std::vector<double>& t_s) {
  CsvWriter csv(
      "frame,t_s,window_hits,whole_searches,updated,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,"
      "catch_x_m,catch_y_m,catch_z_m,catch_t_s,catch_sigma_x_mm,catch_sigma_z_mm,"
      "catch_t_sigma_ms");
  for (size_t k = 0; k < frames.size(); ++k) {
    const OnlineFrame& o = frames[k];
    csv.Int(numbers[k]).Fixed(t_s.empty() ? static_cast<double>(numbers[k]) / fps : t_s[k], 6);
    csv.Int(o.window_hits).Int(o.whole_searches).Int(o.updated ? 1 : 0);
    const bool state = o.estimate.has_value();
    for (int i = 0; i < 6; ++i) {
      if (state) {
        csv.Fixed(o.estimate->state[i], 6);
      } else {
        csv.Text("");
      }
    }
    if (state && o.estimate->catch_m) {
      const CatchEstimate& e = *o.estimate;
      for (int i = 0; i < 3; ++i) csv.Fixed((*e.catch_m)[i], 6);
      csv.Fixed(e.catch_t_s, 6)
          .Fixed(1000 * std::sqrt(e.catch_covariance_m2(0, 0)), 4)
          .Fixed(1000 * std::sqrt(e.catch_covariance_m2(2, 2)), 4)
          .Fixed(1000 * std::sqrt(e.catch_t_variance_s2), 4);
    } else {
      for (int i = 0; i < 7; ++i) csv.Text("");
    }
    csv.EndRow();
  }
  return csv.str();
}

namespace {

const CatchEstimate* LastCatch(const std::vector<OnlineFrame>& online) {
  const CatchEstimate* last = nullptr;
  for (const OnlineFrame& o : online) {
    if (o.estimate && o.estimate->catch_m) last = &*o.estimate;
  }
  return last;
}

}  // namespace

nlohmann::json FinalCatchJson(const std::vector<OnlineFrame>& online) {
  nlohmann::json j = nlohmann::json::object();
  if (const CatchEstimate* e = LastCatch(online)) {
    j["final_catch_m"] = JsonVec(*e->catch_m);
    j["final_catch_t_s"] = e->catch_t_s;
    j["final_catch_sigma_mm"] = {1000 * std::sqrt(e->catch_covariance_m2(0, 0)),
                                 1000 * std::sqrt(e->catch_covariance_m2(2, 2))};
  }
  return j;
}

std::string FinalCatchLine(const std::vector<OnlineFrame>& online) {
  const CatchEstimate* e = LastCatch(online);
  if (!e) return "the estimator has no catch point (fewer than two frames reconstructed)\n";
  return Format("catch point after the last frame: (%.4f, %.4f, %.4f) m at t = %.4f s, sigma "
                "%.4f x %.4f mm (x, z)\n",
                e->catch_m->x(), e->catch_m->y(), e->catch_m->z(), e->catch_t_s,
                1000 * std::sqrt(e->catch_covariance_m2(0, 0)),
                1000 * std::sqrt(e->catch_covariance_m2(2, 2)));
}

Command TrackCommand() {
  return {"track",
          "find and reconstruct the ball in recorded image sequences (DIR/<camera>/<frame>.png, "
          "optional DIR/<camera>/background.png)",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<TrackArgs>();
            AddStudyArgs(cmd, a->study);
            cmd.add_option("--images", a->images, "folder of the recordings")->required();
            cmd.add_flag("--centres-only", a->options.centres_only,
                         "use the detections' centres alone, as a box detector gives them (no "
                         "size; a position needs two cameras)");
            AddThreads(cmd, a->options.threads);
            cmd.add_flag("--online", a->online,
                         "the real-time path: frames in order, each camera's detector in a "
                         "window around the online estimator's prediction (the whole frame "
                         "when it misses), the estimator updated with every frame set; writes "
                         "online.csv, the catch point after every frame");
            cmd.add_option("--window-margin", a->window_margin_px,
                           "pixels the window reaches beyond the predicted outline and 3 sigma "
                           "of its place (--online)")
                ->check(CLI::Range(0.0, 1000.0))
                ->capture_default_str();
            return [a] { return Run(*a); };
          }};
}

}  // namespace throwcam

// throwcam track: the detector and the reconstruction on image sequences recorded elsewhere.
#include <iostream>

#include "app/commands.h"
#include "studies/csv_writer.h"
#include "workflows/track.h"

namespace throwcam {
namespace {

struct TrackArgs {
  StudyArgs study;
  TrackOptions options;
  std::string images;
};

int Run(const TrackArgs& a) {
  CommandRun run(a.study, "track");
  const Study& study = run.study();
  TrackOptions options = a.options;
  options.images = a.images;
  options.progress = run.progress();
  const TrackResult r = TrackRecordings(study, options);
  if (!run.quiet()) {
    for (const std::string& w : r.warnings) std::cerr << w << "\n";
  }
  CsvWriter track("frame,t_s,x_m,y_m,z_m,cameras");
  CsvWriter detections("frame,camera,status,u_px,v_px,radius_px");
  for (size_t k = 0; k < r.frames.size(); ++k) {
    const TrackedFrame& f = r.frames[k];
    const Reconstruction& rec = f.reconstruction;
    track.Int(static_cast<long long>(k)).Fixed(study.capture.FrameTimeS(static_cast<int>(k)), 6);
    if (rec.ok()) {
      for (int c = 0; c < 3; ++c) track.Fixed(rec.position_m[c], 6);
    } else {
      track.Text("").Text("").Text("");
    }
    track.Int(rec.cameras_used).EndRow();
    for (size_t c = 0; c < r.cameras.size(); ++c) {
      const Detection& d = f.detections[c];
      detections.Int(static_cast<long long>(k)).Text(r.cameras[c].name).Text(ToString(d.status));
      if (d.status != DetectionStatus::kNotFound) {
        detections.Fixed(d.center_px.x(), 4).Fixed(d.center_px.y(), 4).Fixed(d.radius_px, 4);
      } else {
        detections.Text("").Text("").Text("");
      }
      detections.EndRow();
    }
  }
  run.out().WriteText("track.csv", track.str());
  run.out().WriteText("detections.csv", detections.str());
  nlohmann::json summary;
  summary["command"] = "track";
  summary["study"] = study.name;
  summary["images"] = a.images;
  summary["frames"] = r.frames.size();
  summary["tracked_frames"] = r.tracked_frames;
  nlohmann::json used = nlohmann::json::array();
  for (const TrackedCamera& c : r.cameras) {
    used.push_back({{"camera", c.name},
                    {"frames", c.frames},
                    {"background", c.median_background ? "median of the sequence"
                                                       : "background.png"}});
  }
  summary["cameras"] = used;
  if (!run.quiet()) {
    std::cout << "tracked " << r.tracked_frames << " of " << r.frames.size() << " frames with "
              << r.cameras.size() << " camera(s)\n";
  }
  run.Finish(summary);
  return 0;
}

}  // namespace

Command TrackCommand() {
  return {"track",
          "find and reconstruct the ball in recorded image sequences (DIR/<camera>/<frame>.png, "
          "optional DIR/<camera>/background.png)",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<TrackArgs>();
            AddStudyArgs(cmd, a->study);
            cmd.add_option("--images", a->images, "folder of the recordings")->required();
            AddThreads(cmd, a->options.threads);
            return [a] { return Run(*a); };
          }};
}

}  // namespace throwcam

// throwcam render: the frames the cameras take of one throw, as PNG, with the empty scene and
// the true outline of the ball in each frame, in the layout `track` reads.
#include <iostream>
#include <map>

#include "app/commands.h"
#include "studies/csv_writer.h"
#include "studies/image_codecs.h"
#include "workflows/render.h"

namespace throwcam {
namespace {

struct RenderArgs {
  StudyArgs study;
  std::string cameras;
  int throw_index = 0;
  int rig = 0;
  bool stamps = false;
};

void WritePng(OutputDir& out, const std::string& name, const cv::Mat& image) {
  const std::filesystem::path path = out.Path(name);
  if (!EncodeImageFile(path.string(), image)) throw Error("cannot write " + path.string());
}

int Run(const RenderArgs& a) {
  CommandRun run(a.study, "render");
  const Study& study = run.study();
  const std::vector<std::string> names = CameraNames(study, a.cameras);
  if (a.throw_index >= study.launch.throws) {
    throw InputError({"--throw", 0, 0}, "the study has " + std::to_string(study.launch.throws) +
                                            " throws (0-" +
                                            std::to_string(study.launch.throws - 1) + ")");
  }
  OutputDir& out = run.out();
  std::map<std::string, CsvWriter> truth, stamps;
  TrueRig true_rig;
  const Trajectory flight = RenderThrow(
      study, SelectCameras(study, names, [](size_t) { return SourceLocation{"--camera", 0, 0}; }),
      a.throw_index,
      [&](const ObservedCamera& c, const cv::Mat& background) {
        out.Folder(c.camera.name);
        WritePng(out, c.camera.name + "/background.png", background);
        truth.emplace(c.camera.name, CsvWriter("frame,t_s,visibility,u_px,v_px,radius_px"));
        if (a.stamps) stamps.emplace(c.camera.name, CsvWriter("frame,t_s"));
      },
      [&](const ObservedCamera& c, const RenderedFrame& f) {
        WritePng(out, c.camera.name + "/" + std::to_string(f.frame) + ".png", f.image);
        if (a.stamps) stamps.at(c.camera.name).Int(f.frame).Fixed(f.exposure_t_s, 9).EndRow();
        CsvWriter& row = truth.at(c.camera.name);
        row.Int(f.frame).Fixed(f.t_s, 6).Text(ToString(f.visibility));
        if (f.outline) {
          row.Fixed(f.outline->center_px.x(), 4).Fixed(f.outline->center_px.y(), 4);
          row.Fixed(f.outline->radius_px, 4);
        } else {
          row.Text("").Text("").Text("");
        }
        row.EndRow();
      },
      a.rig, &true_rig);
  for (const auto& [name, csv] : truth) out.WriteText(name + "/truth.csv", csv.str());
  for (const auto& [name, csv] : stamps) out.WriteText(name + "/timestamps.csv", csv.str());
  CsvWriter positions("frame,t_s,x_m,y_m,z_m");
  for (int k = 0; k < flight.frames(); ++k) {
    positions.Int(k).Fixed(flight.t_s[static_cast<size_t>(k)], 6);
    for (int c = 0; c < 3; ++c) positions.Fixed(flight.position_m[static_cast<size_t>(k)][c], 6);
    positions.EndRow();
  }
  out.WriteText("positions.csv", positions.str());
  std::string joined;
  for (const std::string& n : names) joined += (joined.empty() ? "" : ", ") + n;
  nlohmann::json summary;
  summary["command"] = "render";
  summary["study"] = study.name;
  summary["cameras"] = joined;
  summary["throw"] = a.throw_index;
  summary["frames"] = flight.frames();
  if (!study.rig.IsIdeal()) {
    // The true rig the frames were rendered with: what a calibration would have to find.
    nlohmann::json cameras = nlohmann::json::array();
    for (size_t c = 0; c < true_rig.cameras.size(); ++c) {
      const Camera& t = true_rig.cameras[c];
      const Vec3 ypr = t.pose.YawPitchRollRad();
      cameras.push_back({{"name", t.name},
                         {"position_m", JsonVec(t.pose.Center())},
                         {"yaw_deg", RadToDeg(ypr.x())},
                         {"pitch_deg", RadToDeg(ypr.y())},
                         {"roll_deg", RadToDeg(ypr.z())},
                         {"fx_px", t.intrinsics.fx_px},
                         {"fy_px", t.intrinsics.fy_px},
                         {"cx_px", t.intrinsics.cx_px},
                         {"cy_px", t.intrinsics.cy_px},
                         {"clock_offset_s", true_rig.clock_offset_s[c]},
                         {"readout_s", true_rig.readout_s[c]}});
    }
    summary["true_rig"] = {{"draw", a.rig}, {"radius_m", true_rig.radius_m}, {"cameras", cameras}};
  }
  if (!run.quiet()) {
    std::cout << "rendered " << flight.frames() << " frames of throw " << a.throw_index
              << " seen by " << joined << " (<camera>/<frame>.png, background.png, truth.csv; "
              << "positions.csv: the true flight)\n";
  }
  run.Finish(summary);
  return 0;
}

}  // namespace

Command RenderCommand() {
  return {"render",
          "write the cameras' frames of one throw as PNG, laid out as 'track' reads them",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<RenderArgs>();
            AddStudyArgs(cmd, a->study);
            cmd.add_option("--cameras,--camera", a->cameras, "cameras, e.g. C1,C3 (default: all)");
            cmd.add_option("--throw", a->throw_index, "throw number")
                ->check(CLI::Range(0, 10000000))
                ->capture_default_str();
            cmd.add_option("--rig", a->rig,
                           "which true rig to render with, where the study's rig is not ideal "
                           "(its summary.json's true_rig)")
                ->check(CLI::Range(0, 1000000))
                ->capture_default_str();
            cmd.add_flag("--stamps", a->stamps,
                         "write each camera's timestamps.csv (frame,t_s): when it exposed each "
                         "frame, its true rig's clock included, as a time-stamping camera "
                         "reports it and `track` reads it");
            return [a] { return Run(*a); };
          }};
}

}  // namespace throwcam

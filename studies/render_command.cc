// throwcam render: the frames one camera takes of one throw, as PNG, with the empty scene and
// the true outline of the ball in each frame.
#include <cstdio>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "dynamics/cvode_integrator.h"
#include "imaging/renderer.h"
#include "imaging/sphere_model.h"
#include "imaging/sphere_projection.h"
#include "studies/backgrounds.h"
#include "studies/command_support.h"
#include "studies/csv.h"
#include "studies/observation.h"

namespace throwcam {

namespace {
constexpr std::uint64_t kRenderTag = 0x72656e646572ULL;  // "render"
}  // namespace

int RunRender(const CommonArgs& args, const RenderArgs& render) {
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  const std::vector<int> indices = SelectCameras(study, render.camera);
  if (render.throw_index >= study.launch.throws) {
    throw InputError(SourceLocation{"--throw", 0, 0},
                     "the study has " + std::to_string(study.launch.throws) + " throws (0-" +
                         std::to_string(study.launch.throws - 1) + ")");
  }
  const std::vector<Camera> cameras = study.MakeCameras();
  OutputDir out(OutputPathFor(args, study, "render"));
  const auto seed = static_cast<std::uint64_t>(study.seed);
  const Throw t = DrawThrow(study.launch, study.object, seed, render.throw_index);
  CvodeIntegrator integrator;
  const Trajectory flight = integrator.Fly(t, study.environment, study.capture);

  std::string names;
  for (int index : indices) {
    const Camera& camera = cameras[static_cast<size_t>(index)];
    names += (names.empty() ? "" : ", ") + camera.name;
    const cv::Mat background = BackgroundFor(study, camera, index);
    const Renderer renderer(
        camera, background, study.imaging.render,
        study.SensorOf(study.cameras[static_cast<size_t>(index)]).noise_sigma_dn,
        MixSeed(seed ^ kRenderTag, static_cast<std::uint64_t>(index)));
    const std::string dir = camera.name;
    std::filesystem::create_directories(out.File(dir));
    if (!cv::imwrite(out.File(dir + "/background.png").string(), background)) {
      throw Error("cannot write " + out.File(dir + "/background.png").string());
    }
    CsvWriter truth("frame,t_s,visibility,u_px,v_px,radius_px");
    for (int k = 0; k < flight.frames(); ++k) {
      const Vec3& x = flight.position_m[static_cast<size_t>(k)];
      Rng rng(seed ^ kRenderTag, (static_cast<std::uint64_t>(render.throw_index) * 1000 +
                                  static_cast<std::uint64_t>(k)) *
                                         64 +
                                     static_cast<std::uint64_t>(index));
      const cv::Mat frame = renderer.Render(ExposurePositions(flight, k, study.imaging.render),
                                            study.object.radius_m, study.object.color_rgb, rng);
      const std::string file = out.File(dir + "/" + std::to_string(k) + ".png").string();
      if (!cv::imwrite(file, frame)) throw Error("cannot write " + file);
      const SphereImage image = ProjectSphere(camera, x, study.object.radius_m);
      truth.Int(k).Fixed(flight.t_s[static_cast<size_t>(k)], 6).Text(ToString(image.visibility));
      const auto predicted = PredictSphere(camera, x, study.object.radius_m);
      if (image.Visible() && predicted) {
        Measurement m;
        m.visible = true;
        m.center_px = predicted->center_px;
        m.radius_px = predicted->radius_px;
        const Measurement seen = FromIdealPixels(camera, m);
        truth.Fixed(seen.center_px.x(), 4).Fixed(seen.center_px.y(), 4).Fixed(seen.radius_px, 4);
      } else {
        truth.Text("").Text("").Text("");
      }
      truth.EndRow();
    }
    out.WriteText(dir + "/truth.csv", truth.str());
  }
  CsvWriter positions("frame,t_s,x_m,y_m,z_m");
  for (int k = 0; k < flight.frames(); ++k) {
    positions.Int(k).Fixed(flight.t_s[static_cast<size_t>(k)], 6);
    for (int c = 0; c < 3; ++c) positions.Fixed(flight.position_m[static_cast<size_t>(k)][c], 6);
    positions.EndRow();
  }
  out.WriteText("positions.csv", positions.str());
  nlohmann::json summary;
  summary["command"] = "render";
  summary["study"] = study.name;
  summary["cameras"] = names;
  summary["throw"] = render.throw_index;
  summary["frames"] = flight.frames();
  WriteStandardFiles(out, study, summary);
  out.Commit();
  if (!args.quiet) {
    std::cout << "rendered " << flight.frames() << " frames of throw " << render.throw_index
              << " seen by " << names << "\nwrote " << out.final_path().string() << "/<camera>/{0.."
              << flight.frames() - 1
              << "}.png, background.png, truth.csv and positions.csv (the true flight)\n";
  }
  return 0;
}

}  // namespace throwcam

// throwcam calibrate-noise: measures the image pipeline's measurement noise by apparent
// radius, for the analytic error model. Renders the ball at random places in front of each
// study camera (log-uniform distances, anywhere wholly in view), detects it, and compares with
// the exact outline. Writes the fitted table as a ready `imaging.noise_model` section.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "core/parallel.h"
#include "imaging/image_pipeline.h"
#include "imaging/sphere_model.h"
#include "imaging/sphere_projection.h"
#include "studies/backgrounds.h"
#include "studies/command_support.h"
#include "studies/csv.h"
#include "studies/yaml_archive.h"

namespace throwcam {
namespace {

constexpr std::uint64_t kCalibrateTag = 0x63616c6962ULL;  // "calib"

struct Sample {
  double true_radius_px = 0;
  bool found = false;
  Vec2 center_error = Vec2::Zero();
  double radius_error = 0;
};

}  // namespace

int RunCalibrateNoise(const CommonArgs& args, const CalibrateArgs& calibrate) {
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  if (study.cameras.empty()) {
    throw InputError(loaded.source.At("cameras"), "calibrate-noise needs at least one camera");
  }
  const std::vector<Camera> cameras = study.MakeCameras();
  OutputDir out(OutputPathFor(args, study, "calibrate-noise"));
  const auto seed = static_cast<std::uint64_t>(study.seed);
  std::vector<std::uint64_t> seeds;
  std::vector<double> noise;
  for (size_t c = 0; c < cameras.size(); ++c) {
    seeds.push_back(MixSeed(seed ^ kCalibrateTag, c));
    noise.push_back(study.SensorOf(study.cameras[c]).noise_sigma_dn);
  }
  const ImagePipeline pipeline(cameras, BackgroundsFor(study, cameras), noise, seeds,
                               study.imaging.render, study.imaging.detector,
                               study.imaging.noise_model);
  const double radius_m = study.object.radius_m;
  std::vector<Sample> samples(static_cast<size_t>(calibrate.samples));
  ParallelFor(calibrate.samples, calibrate.threads, [&](int i, int) {
    Rng rng(seed ^ kCalibrateTag, static_cast<std::uint64_t>(i));
    const int c = static_cast<int>(rng.Bits() % cameras.size());
    const Camera& camera = cameras[static_cast<size_t>(c)];
    // A place wholly in view: distance log-uniform, direction uniform over the image.
    Vec3 x;
    for (;;) {
      const double distance =
          calibrate.min_distance_m *
          std::pow(calibrate.max_distance_m / calibrate.min_distance_m, rng.Uniform(0, 1));
      const Vec2 uv(rng.Uniform(0, camera.intrinsics.width_px - 1),
                    rng.Uniform(0, camera.intrinsics.height_px - 1));
      const Vec2 xy = camera.intrinsics.NormalizedFromPixel(uv);
      x = camera.pose.WorldFromCam(distance * Vec3(xy.x(), xy.y(), 1.0).normalized());
      if (ProjectSphere(camera, x, radius_m).visibility == Visibility::kInImage) break;
    }
    Measurement truth;
    truth.visible = true;
    const auto predicted = PredictSphere(camera, x, radius_m);
    truth.center_px = predicted->center_px;
    truth.radius_px = predicted->radius_px;
    truth = FromIdealPixels(camera, truth);
    const PipelineMeasurement m = pipeline.Measure(c, {x}, radius_m, study.object.color_rgb, rng);
    Sample& s = samples[static_cast<size_t>(i)];
    s.true_radius_px = truth.radius_px;
    s.found = m.measurement.visible;
    // The raw detection: the bias is measured here, not taken from the study.
    s.center_error = m.detection.center_px - truth.center_px;
    s.radius_error = m.detection.radius_px - truth.radius_px;
  });

  CsvWriter raw("sample,true_radius_px,detected,du_px,dv_px,dr_px");
  for (size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    raw.Int(static_cast<long long>(i)).Fixed(s.true_radius_px, 4).Int(s.found ? 1 : 0);
    if (s.found) {
      raw.Fixed(s.center_error.x(), 4).Fixed(s.center_error.y(), 4).Fixed(s.radius_error, 4);
    } else {
      raw.Text("").Text("").Text("");
    }
    raw.EndRow();
  }
  out.WriteText("samples.csv", raw.str());

  // Log-spaced bins of the true radius; one table row per bin with enough detections.
  const std::vector<double> edges = {1.5, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 256};
  // sigma is matched to the mean absolute error (sigma = sqrt(pi / 2) E|e| for a Gaussian):
  // the paper's objective sums Euclidean errors, and the detector's rare gross errors (clutter
  // of the ball's hue behind a small ball) would make an RMS sigma overstate every typical one.
  CsvWriter table(
      "radius_px,sigma_center_px,sigma_radius_px,rms_center_px,rms_radius_px,bias_radius_px,"
      "detected,samples");
  NoiseModel fitted;
  fitted.radius_px.clear();
  fitted.sigma_center_px.clear();
  fitted.sigma_radius_px.clear();
  fitted.bias_radius_px.clear();
  fitted.min_radius_px = study.imaging.noise_model.min_radius_px;
  nlohmann::json rows = nlohmann::json::array();
  for (size_t b = 0; b + 1 < edges.size(); ++b) {
    double sum_log_r = 0, c2 = 0, r2 = 0, bias = 0, c1 = 0, r1 = 0;
    int n = 0, found = 0;
    auto in_bin = [&](const Sample& s) {
      return s.true_radius_px >= edges[b] && s.true_radius_px < edges[b + 1];
    };
    for (const Sample& s : samples) {
      if (!in_bin(s)) continue;
      ++n;
      if (!s.found) continue;
      ++found;
      bias += s.radius_error;
    }
    if (found < 10) continue;
    bias /= found;
    for (const Sample& s : samples) {
      if (!in_bin(s) || !s.found) continue;
      sum_log_r += std::log(s.true_radius_px);
      c2 += s.center_error.squaredNorm() / 2.0;
      r2 += (s.radius_error - bias) * (s.radius_error - bias);
      c1 += (std::abs(s.center_error.x()) + std::abs(s.center_error.y())) / 2.0;
      r1 += std::abs(s.radius_error - bias);
    }
    const double r = std::exp(sum_log_r / found);
    const double sc = std::sqrt(kPi / 2.0) * c1 / found;
    const double sr = std::sqrt(kPi / 2.0) * r1 / found;
    table.Fixed(r, 3).Fixed(sc, 4).Fixed(sr, 4).Fixed(std::sqrt(c2 / found), 4);
    table.Fixed(std::sqrt(r2 / found), 4).Fixed(bias, 4).Int(found).Int(n);
    table.EndRow();
    fitted.radius_px.push_back(r);
    fitted.sigma_center_px.push_back(sc);
    fitted.sigma_radius_px.push_back(sr);
    fitted.bias_radius_px.push_back(bias);
    rows.push_back({{"radius_px", r},
                    {"sigma_center_px", sc},
                    {"sigma_radius_px", sr},
                    {"detected", found},
                    {"samples", n}});
  }
  if (fitted.radius_px.empty()) {
    throw Error("no radius bin had 10 detections; raise --samples or check the detector");
  }
  out.WriteText("noise_model.csv", table.str());
  out.WriteText(
      "noise_model.yaml",
      "# imaging.noise_model measured by throwcam calibrate-noise; paste under "
      "'imaging:'.\n" +
          std::string("noise_model:\n") + [&] {
            std::string body = YamlWriter::Write(fitted);
            std::string indented;
            size_t start = 0;
            while (start < body.size()) {
              const size_t end = body.find('\n', start);
              const std::string line = body.substr(start, end - start);
              if (!line.empty()) indented += "  " + line + "\n";
              if (end == std::string::npos) break;
              start = end + 1;
            }
            return indented;
          }());
  nlohmann::json summary;
  summary["command"] = "calibrate-noise";
  summary["study"] = study.name;
  summary["samples"] = calibrate.samples;
  summary["detector"] = study.imaging.detector.method + "/" + study.imaging.detector.refinement;
  summary["rows"] = rows;
  WriteStandardFiles(out, study, summary);
  out.Commit();
  if (!args.quiet) {
    std::cout << "radius_px  sigma_center_px  sigma_radius_px  detected/samples\n";
    for (const auto& row : rows) {
      char line[128];
      std::snprintf(line, sizeof(line), "%9.2f  %15.4f  %15.4f  %d/%d\n",
                    row["radius_px"].get<double>(), row["sigma_center_px"].get<double>(),
                    row["sigma_radius_px"].get<double>(), row["detected"].get<int>(),
                    row["samples"].get<int>());
      std::cout << line;
    }
    std::cout
        << "wrote " << out.final_path().string()
        << "/{noise_model.csv, noise_model.yaml, samples.csv, summary.json, study.resolved.yaml}\n";
  }
  return 0;
}

}  // namespace throwcam

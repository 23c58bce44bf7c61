#include "workflows/calibrate_noise.h"

#include <cmath>

#include "core/parallel.h"
#include "imaging/image_pipeline.h"
#include "imaging/sphere_model.h"
#include "imaging/sphere_projection.h"
#include "workflows/observed_camera.h"

namespace throwcam {
namespace {

constexpr std::uint64_t kCalibrateTag = 0x63616c6962ULL;  // "calib"

// Log-spaced bins of the true radius.
const std::vector<double> kBinEdgesPx = {1.5, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 256};

// A place wholly in view: distance log-uniform, direction uniform over the image.
Vec3 PlaceInView(const Camera& camera, double radius_m, const CalibrateNoiseOptions& options,
                 Rng& rng) {
  for (;;) {
    const double distance =
        options.min_distance_m *
        std::pow(options.max_distance_m / options.min_distance_m, rng.Uniform(0, 1));
    const Vec2 uv(rng.Uniform(0, camera.intrinsics.width_px - 1),
                  rng.Uniform(0, camera.intrinsics.height_px - 1));
    const Vec2 xy = camera.intrinsics.NormalizedFromPixel(uv);
    const Vec3 x = camera.pose.WorldFromCam(distance * Vec3(xy.x(), xy.y(), 1.0).normalized());
    if (ProjectSphere(camera, x, radius_m).visibility == Visibility::kInImage) return x;
  }
}

}  // namespace

std::vector<NoiseBin> BinNoiseSamples(const std::vector<NoiseSample>& samples) {
  std::vector<NoiseBin> bins;
  for (size_t b = 0; b + 1 < kBinEdgesPx.size(); ++b) {
    double sum_log_r = 0, c2 = 0, r2 = 0, bias = 0, c1 = 0, r1 = 0;
    int n = 0, found = 0;
    auto in_bin = [&](const NoiseSample& s) {
      return s.true_radius_px >= kBinEdgesPx[b] && s.true_radius_px < kBinEdgesPx[b + 1];
    };
    for (const NoiseSample& s : samples) {
      if (!in_bin(s)) continue;
      ++n;
      if (!s.found) continue;
      ++found;
      bias += s.radius_error_px;
    }
    if (found < 10) continue;
    bias /= found;
    for (const NoiseSample& s : samples) {
      if (!in_bin(s) || !s.found) continue;
      sum_log_r += std::log(s.true_radius_px);
      c2 += s.center_error_px.squaredNorm() / 2.0;
      r2 += (s.radius_error_px - bias) * (s.radius_error_px - bias);
      c1 += (std::abs(s.center_error_px.x()) + std::abs(s.center_error_px.y())) / 2.0;
      r1 += std::abs(s.radius_error_px - bias);
    }
    NoiseBin bin;
    bin.radius_px = std::exp(sum_log_r / found);
    bin.sigma_center_px = std::sqrt(kPi / 2.0) * c1 / found;
    bin.sigma_radius_px = std::sqrt(kPi / 2.0) * r1 / found;
    bin.rms_center_px = std::sqrt(c2 / found);
    bin.rms_radius_px = std::sqrt(r2 / found);
    bin.bias_radius_px = bias;
    bin.detected = found;
    bin.samples = n;
    bins.push_back(bin);
  }
  return bins;
}

NoiseCalibration CalibrateNoise(const Study& study, const CalibrateNoiseOptions& options) {
  if (study.cameras.empty()) {
    throw InputError(study.Where("cameras"), "calibrating the noise needs at least one camera");
  }
  std::vector<ObservedCamera> observed = StudyCameras(study);
  AttachViews(study, observed);
  const std::vector<Camera> cameras = CamerasOf(observed);
  const auto seed = static_cast<std::uint64_t>(study.seed);
  std::vector<std::uint64_t> seeds;
  std::vector<double> noise;
  std::vector<PlantView> views;
  for (const ObservedCamera& c : observed) {
    seeds.push_back(MixSeed(seed ^ kCalibrateTag, static_cast<std::uint64_t>(c.study_index)));
    noise.push_back(c.noise_sigma_dn);
    views.push_back(c.view);
  }
  const ImagePipeline pipeline(cameras, views, noise, seeds, study.imaging.render,
                               study.imaging.detector, study.imaging.noise_model);
  const double radius_m = study.object.radius_m;
  NoiseCalibration out;
  out.samples.resize(static_cast<size_t>(options.samples));
  ProgressCounter progress(options.progress, "calibrate-noise", options.samples);
  ParallelFor(options.samples, options.threads, [&](int i, int) {
    Rng rng(seed ^ kCalibrateTag, static_cast<std::uint64_t>(i));
    const int c = static_cast<int>(rng.Bits() % cameras.size());
    const Camera& camera = cameras[static_cast<size_t>(c)];
    const Vec3 x = PlaceInView(camera, radius_m, options, rng);
    Measurement truth;
    truth.visible = true;
    const auto predicted = PredictSphere(camera, x, radius_m);
    truth.center_px = predicted->center_px;
    truth.radius_px = predicted->radius_px;
    truth = FromIdealPixels(camera, truth);
    const PipelineMeasurement m = pipeline.Measure(c, {x}, radius_m, study.object.color_rgb, rng);
    NoiseSample& s = out.samples[static_cast<size_t>(i)];
    s.true_radius_px = truth.radius_px;
    s.found = m.measurement.visible;
    // The raw detection: the bias is measured here, not taken from the study.
    s.center_error_px = m.detection.center_px - truth.center_px;
    s.radius_error_px = m.detection.radius_px - truth.radius_px;
    progress.Tick();
  });
  out.bins = BinNoiseSamples(out.samples);
  if (out.bins.empty()) {
    throw Error("no radius bin had 10 detections: calibrate with more samples, or check the "
                "detector");
  }
  out.fitted.radius_px.clear();
  out.fitted.sigma_center_px.clear();
  out.fitted.sigma_radius_px.clear();
  out.fitted.bias_radius_px.clear();
  out.fitted.min_radius_px = study.imaging.noise_model.min_radius_px;
  for (const NoiseBin& b : out.bins) {
    out.fitted.radius_px.push_back(b.radius_px);
    out.fitted.sigma_center_px.push_back(b.sigma_center_px);
    out.fitted.sigma_radius_px.push_back(b.sigma_radius_px);
    out.fitted.bias_radius_px.push_back(b.bias_radius_px);
  }
  return out;
}

}  // namespace throwcam

#include "workflows/calibrate_noise.h"

#include <array>
#include <cmath>
#include <optional>

#include "core/parallel.h"
#include "imaging/image_pipeline.h"
#include "studies/csv_writer.h"
#include "imaging/sphere_model.h"
#include "imaging/sphere_projection.h"
#include "workflows/observed_camera.h"

namespace throwcam {
namespace {

constexpr std::uint64_t kCalibrateTag = 0x63616c6962ULL;  // "calib"

// Log-spaced bins of the true radius.
const std::vector<double> kBinEdgesPx = {1.5, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 256};

// A place wholly in view (clear of the border) and not hidden by the plant: distance
// log-uniform, direction uniform over the image.
Vec3 PlaceInView(const Camera& camera, double radius_m, const CalibrateNoiseOptions& options,
                 const NoiseModel& noise, const SceneModel& scene, Rng& rng) {
  for (;;) {
    const double distance =
        options.min_distance_m *
        std::pow(options.max_distance_m / options.min_distance_m, rng.Uniform(0, 1));
    const Vec2 uv(rng.Uniform(0, camera.intrinsics.width_px - 1),
                  rng.Uniform(0, camera.intrinsics.height_px - 1));
    const Vec2 xy = camera.intrinsics.NormalizedFromPixel(uv);
    const Vec3 x = camera.pose.WorldFromCam(distance * Vec3(xy.x(), xy.y(), 1.0).normalized());
    const ViewAssessment view = AssessView(camera, 0, x, radius_m, noise, scene);
    if (view.in_view && !view.hidden) return x;
  }
}

// The samples' errors as if taken at the reference noise and contrast.
std::vector<NoiseSample> Normalised(std::vector<NoiseSample> samples, const NoiseModel& model) {
  for (NoiseSample& s : samples) {
    const double k = 1.0 / model.SigmaScale(s.noise_dn, s.contrast_dn);
    s.center_error_px *= k;
    s.radius_error_px *= k;
  }
  return samples;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// The sigmas an outline seen by brightness alone adds: what the samples whose outline is mostly
// that measured beyond the table's (colour) share, per unit share. Robust (from the median
// error): a few outlines placed far off would otherwise set it. Empty with few such samples.
std::optional<Vec2> BrightnessSigmas(const std::vector<NoiseSample>& samples,
                                     const NoiseModel& model, int* count) {
  std::vector<double> e_c, e_r;
  double p_c = 0, p_r = 0, f2 = 0;
  for (const NoiseSample& s : samples) {
    if (!s.found || s.brightness_share < 0.5) continue;
    const double scale = model.SigmaScale(s.noise_dn, s.contrast_dn);
    e_c.push_back(std::abs(s.center_error_px.x()));
    e_c.push_back(std::abs(s.center_error_px.y()));
    e_r.push_back(std::abs(s.radius_error_px - model.BiasRadiusPx(s.true_radius_px)));
    p_c += std::pow(scale * model.SigmaCenterPx(s.true_radius_px), 2);
    p_r += std::pow(scale * model.SigmaRadiusPx(s.true_radius_px), 2);
    f2 += s.brightness_share * s.brightness_share;
  }
  *count = static_cast<int>(e_r.size());
  if (*count < 100) return std::nullopt;
  const double n = *count;
  // A Gaussian's sigma is its median absolute value / 0.6745.
  const double sc = Median(e_c) / 0.6745, sr = Median(e_r) / 0.6745;
  return Vec2(std::sqrt(std::max(0.0, sc * sc - p_c / n) / (f2 / n)),
              std::sqrt(std::max(0.0, sr * sr - p_r / n) / (f2 / n)));
}

std::vector<DetectionBin> DetectionTable(const std::vector<NoiseSample>& samples) {
  std::vector<DetectionBin> out;
  for (int eighths = 0; eighths <= 8; ++eighths) {
    DetectionBin b;
    b.distinct_share = eighths / 8.0;
    int found = 0;
    for (const NoiseSample& s : samples) {
      if (!s.changes || std::abs(s.distinct_share - b.distinct_share) > 1e-9) continue;
      ++b.samples;
      found += s.found;
    }
    if (b.samples < 20) continue;
    b.detected = static_cast<double>(found) / b.samples;
    out.push_back(b);
  }
  return out;
}

// Quartiles of contrast: the measured mean error against the model's (table and scaling).
std::vector<ContrastBin> ContrastTable(const std::vector<NoiseSample>& samples,
                                       const NoiseModel& model) {
  std::vector<double> contrasts;
  for (const NoiseSample& s : samples)
    if (s.contrast_dn > 0) contrasts.push_back(s.contrast_dn);
  std::sort(contrasts.begin(), contrasts.end());
  std::vector<ContrastBin> out;
  if (contrasts.size() < 40) return out;
  for (int q = 0; q < 4; ++q) {
    const double lo = contrasts[contrasts.size() * static_cast<size_t>(q) / 4];
    const double hi = q == 3 ? INFINITY : contrasts[contrasts.size() * static_cast<size_t>(q + 1) / 4];
    ContrastBin b;
    double log_sum = 0, measured = 0, predicted = 0;
    int found = 0;
    for (const NoiseSample& s : samples) {
      if (s.contrast_dn < lo || s.contrast_dn >= hi) continue;
      ++b.samples;
      if (!s.found) continue;
      ++found;
      log_sum += std::log(s.contrast_dn);
      measured += (std::abs(s.center_error_px.x()) + std::abs(s.center_error_px.y())) / 2;
      predicted += std::sqrt(2.0 / kPi) *
                   std::hypot(model.SigmaCenterPx(s.true_radius_px) *
                                  model.SigmaScale(s.noise_dn, s.contrast_dn) *
                                  model.OffAxisFactor(s.off_axis_deg),
                              s.brightness_share * model.brightness_sigma_center_px);
    }
    if (found == 0) continue;
    b.contrast_dn = std::exp(log_sum / found);
    b.measured_over_model = measured / predicted;
    b.detected = static_cast<double>(found) / b.samples;
    out.push_back(b);
  }
  return out;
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
  return FitNoiseCalibration(study, DrawNoiseSamples(study, options, 0, options.samples));
}

std::vector<NoiseSample> DrawNoiseSamples(const Study& study, const CalibrateNoiseOptions& options,
                                          int first, int last) {
  THROWCAM_CHECK(first >= 0 && first <= last && last <= options.samples, "samples", first, "to",
                 last, "of", options.samples);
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
  // Balls are placed, and measured, over the whole image: beyond the angle the study's model
  // trusts too.
  NoiseModel placement = study.imaging.noise_model;
  placement.max_off_axis_deg = 180.0;
  const ImagePipeline pipeline(cameras, views, noise, seeds, study.imaging.render,
                               study.imaging.detector, placement);
  const double radius_m = study.object.radius_m;
  const SceneModel scene = SceneFor(study, observed);
  std::vector<NoiseSample> samples(static_cast<size_t>(last - first));
  ProgressCounter progress(options.progress, "calibrate-noise", last - first);
  ParallelFor(last - first, options.threads, [&](int item, int) {
    const int i = first + item;
    Rng rng(seed ^ kCalibrateTag, static_cast<std::uint64_t>(i));
    const int c = static_cast<int>(rng.Bits() % cameras.size());
    const Camera& camera = cameras[static_cast<size_t>(c)];
    const Vec3 x = PlaceInView(camera, radius_m, options, placement, scene, rng);
    const ViewAssessment view =
        AssessView(camera, c, x, radius_m, study.imaging.noise_model, scene);
    Measurement truth;
    truth.visible = true;
    const auto predicted = PredictSphere(camera, x, radius_m);
    truth.center_px = predicted->center_px;
    truth.radius_px = predicted->radius_px;
    truth = FromIdealPixels(camera, truth);
    const PipelineMeasurement m = pipeline.Measure(c, {x}, radius_m, study.object.color_rgb, rng);
    NoiseSample& s = samples[static_cast<size_t>(item)];
    s.true_radius_px = truth.radius_px;
    s.off_axis_deg = OffAxisDeg(camera, x);
    s.contrast_dn = view.contrast_dn;
    s.distinct_share = view.distinct_share;
    s.brightness_share = view.brightness_share;
    s.noise_dn = scene.NoiseOf(c);
    s.changes = view.changes;
    s.found = m.measurement.visible;
    // The raw detection: the bias is measured here, not taken from the study.
    s.center_error_px = m.detection.center_px - truth.center_px;
    s.radius_error_px = m.detection.radius_px - truth.radius_px;
    progress.Tick();
  });
  return samples;
}

namespace {

// The radius table holds within this angle off the axis (a pinhole's whole field); beyond it,
// bins of angle give the factor on sigma, up to the first bin where the detector is more than
// kTrustedFactor times worse than the table (or detects less than half): max_off_axis_deg.
constexpr double kCoreOffAxisDeg = 45.0;
constexpr std::array<double, 10> kOffAxisEdgesDeg = {45, 50, 55, 60, 65, 70, 75, 80, 85, 90};
constexpr double kTrustedFactor = 4.0;
constexpr double kTrustedDetection = 0.95;

// Whether the detector had every chance: the whole outline stands out and the ball is large
// enough (a miss there is the detector's, not the plant's or the size's).
bool FullChance(const NoiseSample& s, const NoiseModel& model) {
  return s.changes && s.distinct_share >= 1.0 && s.true_radius_px >= model.min_radius_px;
}

// The smallest radius detected reliably: the lower edge of the first 0.25 px bin from which on
// every bin (up to 3 px beyond it) detects at least kTrustedDetection of the balls whose
// outline stands out, within the core angle. The study's own value without such samples.
double FitMinRadius(const std::vector<NoiseSample>& samples, double fallback) {
  constexpr double kStep = 0.25;
  std::array<int, 24> drawn{}, found{};
  for (const NoiseSample& s : samples) {
    if (!s.changes || s.distinct_share < 1.0 || s.off_axis_deg >= kCoreOffAxisDeg) continue;
    const auto b = static_cast<long>(std::floor((s.true_radius_px - 1.0) / kStep));
    if (b < 0 || b >= static_cast<long>(drawn.size())) continue;
    ++drawn[static_cast<size_t>(b)];
    found[static_cast<size_t>(b)] += s.found;
  }
  for (size_t b = drawn.size(); b-- > 0;) {
    if (drawn[b] >= 5 && found[b] < kTrustedDetection * drawn[b]) {
      return b + 1 < drawn.size() ? 1.0 + kStep * static_cast<double>(b + 1) : fallback;
    }
  }
  return fallback;
}

// Mean absolute centre and radius errors in units of the table's sigmas, over samples.
Vec2 MeanScaledError(const std::vector<NoiseSample>& samples, const NoiseModel& model,
                     double lo_deg, double hi_deg, int* detected, int* drawn) {
  double c = 0, r = 0;
  *detected = *drawn = 0;
  for (const NoiseSample& s : samples) {
    if (s.off_axis_deg < lo_deg || s.off_axis_deg >= hi_deg || s.brightness_share >= 0.5) continue;
    ++*drawn;
    if (!s.found) continue;
    ++*detected;
    const double scale = model.SigmaScale(s.noise_dn, s.contrast_dn);
    c += (std::abs(s.center_error_px.x()) + std::abs(s.center_error_px.y())) / 2.0 /
         (scale * model.SigmaCenterPx(s.true_radius_px));
    r += std::abs(s.radius_error_px - model.BiasRadiusPx(s.true_radius_px)) /
         (scale * model.SigmaRadiusPx(s.true_radius_px));
  }
  return *detected > 0 ? Vec2(c, r) / *detected : Vec2(0, 0);
}

void FitOffAxis(const std::vector<NoiseSample>& samples, NoiseCalibration* out) {
  NoiseModel& model = out->fitted;
  model.off_axis_deg.clear();
  model.off_axis_factor.clear();
  int core_detected = 0, core_drawn = 0;
  const Vec2 core = MeanScaledError(samples, model, 0.0, kCoreOffAxisDeg, &core_detected, &core_drawn);
  if (core_detected < 10 || !(core.minCoeff() > 0)) return;
  for (size_t b = 0; b + 1 < kOffAxisEdgesDeg.size(); ++b) {
    OffAxisBin bin;
    bin.off_axis_deg = kOffAxisEdgesDeg[b];
    bin.upper_deg = kOffAxisEdgesDeg[b + 1];
    const Vec2 e = MeanScaledError(samples, model, bin.off_axis_deg, bin.upper_deg, &bin.detected,
                                   &bin.samples);
    if (bin.detected < 30) break;
    bin.center_factor = std::max(1.0, e.x() / core.x());
    bin.radius_factor = std::max(1.0, e.y() / core.y());
    int chances = 0, taken = 0;
    for (const NoiseSample& s : samples) {
      if (s.off_axis_deg < bin.off_axis_deg || s.off_axis_deg >= bin.upper_deg) continue;
      if (!FullChance(s, model)) continue;
      ++chances;
      taken += s.found;
    }
    bin.detection = chances > 0 ? static_cast<double>(taken) / chances : 0.0;
    out->off_axis.push_back(bin);
  }
  if (out->off_axis.empty()) return;
  model.off_axis_deg.push_back(kCoreOffAxisDeg);
  model.off_axis_factor.push_back(1.0);
  // Beyond the last bin measured nothing is known: the trusted field ends there.
  model.max_off_axis_deg = out->off_axis.back().upper_deg;
  for (const OffAxisBin& bin : out->off_axis) {
    const double factor = std::max(bin.center_factor, bin.radius_factor);
    if (factor > kTrustedFactor || bin.detection < kTrustedDetection) {
      model.max_off_axis_deg = bin.off_axis_deg;
      break;
    }
    // The row at the bin's far edge: sigma grows across it, and the factor holds at its worst.
    model.off_axis_deg.push_back(bin.upper_deg);
    model.off_axis_factor.push_back(factor);
  }
}

}  // namespace

NoiseCalibration FitNoiseCalibration(const Study& study, std::vector<NoiseSample> samples) {
  NoiseCalibration out;
  out.samples = std::move(samples);
  // The reference: the study's sensor noise and the median contrast of what was measured.
  out.fitted = study.imaging.noise_model;
  out.fitted.reference_noise_dn = study.sensor.noise_sigma_dn;
  std::vector<double> contrasts;
  for (const NoiseSample& s : out.samples)
    if (s.found && s.contrast_dn > 0) contrasts.push_back(s.contrast_dn);
  out.fitted.reference_contrast_dn = Median(contrasts);
  // The table from outlines seen by colour; those seen mostly by brightness give its floor.
  std::vector<NoiseSample> by_colour;
  for (const NoiseSample& s : out.samples)
    if (s.brightness_share < 0.5 && s.off_axis_deg < kCoreOffAxisDeg) by_colour.push_back(s);
  out.bins = BinNoiseSamples(Normalised(by_colour, out.fitted));
  if (out.bins.empty()) {
    throw Error("no radius bin had 10 detections: calibrate with more samples, or check the "
                "detector");
  }
  out.fitted.radius_px.clear();
  out.fitted.sigma_center_px.clear();
  out.fitted.sigma_radius_px.clear();
  out.fitted.bias_radius_px.clear();
  for (const NoiseBin& b : out.bins) {
    out.fitted.radius_px.push_back(b.radius_px);
    out.fitted.sigma_center_px.push_back(b.sigma_center_px);
    out.fitted.sigma_radius_px.push_back(b.sigma_radius_px);
    out.fitted.bias_radius_px.push_back(b.bias_radius_px);
  }
  out.fitted.min_radius_px = FitMinRadius(out.samples, study.imaging.noise_model.min_radius_px);
  FitOffAxis(out.samples, &out);
  // Balls beyond the trusted angle are dropped by the pipeline, and those below the smallest
  // radius by the model: neither is missed by chance.
  std::vector<NoiseSample> trusted;
  for (const NoiseSample& s : out.samples) {
    if (s.off_axis_deg <= out.fitted.max_off_axis_deg &&
        s.true_radius_px >= out.fitted.min_radius_px) {
      trusted.push_back(s);
    }
  }
  out.detection = DetectionTable(trusted);
  out.fitted.detection_share.clear();
  out.fitted.detection_probability.clear();
  for (const DetectionBin& b : out.detection) {
    out.fitted.detection_share.push_back(b.distinct_share);
    out.fitted.detection_probability.push_back(b.detected);
  }
  if (const auto b = BrightnessSigmas(trusted, out.fitted, &out.brightness_samples)) {
    out.fitted.brightness_sigma_center_px = b->x();
    out.fitted.brightness_sigma_radius_px = b->y();
  }
  out.contrast = ContrastTable(trusted, out.fitted);
  return out;
}

namespace {

constexpr const char* kNoiseShardHeader =
    "sample,true_radius_px,off_axis_deg,contrast_dn,distinct_share,brightness_share,noise_dn,"
    "changes,found,du_px,dv_px,dr_px";

}  // namespace

std::string NoiseShardTable(int first, const std::vector<NoiseSample>& samples) {
  CsvWriter csv(kNoiseShardHeader);
  for (size_t i = 0; i < samples.size(); ++i) {
    const NoiseSample& s = samples[i];
    csv.Int(first + static_cast<long long>(i)).Text(ExactNumber(s.true_radius_px));
    csv.Text(ExactNumber(s.off_axis_deg));
    csv.Text(ExactNumber(s.contrast_dn)).Text(ExactNumber(s.distinct_share));
    csv.Text(ExactNumber(s.brightness_share)).Text(ExactNumber(s.noise_dn));
    csv.Int(s.changes ? 1 : 0).Int(s.found ? 1 : 0);
    csv.Text(ExactNumber(s.center_error_px.x())).Text(ExactNumber(s.center_error_px.y()));
    csv.Text(ExactNumber(s.radius_error_px)).EndRow();
  }
  return csv.str();
}

std::vector<NoiseSample> MergeNoiseShards(const ShardSet& set, int samples) {
  set.RequireItems(samples, "the " + std::to_string(samples) + " samples of its options");
  std::vector<NoiseSample> out;
  set.ForEachRow({"sample", "true_radius_px", "off_axis_deg", "contrast_dn", "distinct_share",
                  "brightness_share", "noise_dn", "changes", "found", "du_px", "dv_px", "dr_px"},
                 [&](const CsvReader& csv, const std::vector<size_t>& c) {
                   const auto flag = [&](size_t column) {
                     const long long v = csv.Integer(column);
                     if (v != 0 && v != 1) throw InputError(csv.At(column), "must be 0 or 1");
                     return v == 1;
                   };
                   const auto next = static_cast<long long>(out.size());
                   if (next >= samples || csv.Integer(c[0]) != next) {
                     throw InputError(csv.At(c[0]),
                                      "sample " + std::to_string(next) +
                                          " expected here (samples in order, each once)");
                   }
                   NoiseSample& s = out.emplace_back();
                   s.true_radius_px = csv.Number(c[1]);
                   s.off_axis_deg = csv.Number(c[2]);
                   s.contrast_dn = csv.Number(c[3]);
                   s.distinct_share = csv.Number(c[4]);
                   s.brightness_share = csv.Number(c[5]);
                   s.noise_dn = csv.Number(c[6]);
                   s.changes = flag(c[7]);
                   s.found = flag(c[8]);
                   s.center_error_px = Vec2(csv.Number(c[9]), csv.Number(c[10]));
                   s.radius_error_px = csv.Number(c[11]);
                 });
  set.RequireAll(static_cast<std::int64_t>(out.size()), samples, "samples");
  return out;
}

}  // namespace throwcam

#include "studies/observation.h"

#include "core/check.h"
#include "core/parallel.h"
#include "dynamics/cvode_integrator.h"
#include "imaging/error_model.h"
#include "studies/backgrounds.h"
#include "studies/progress.h"

namespace throwcam {
namespace {

constexpr std::uint64_t kObserveTag = 0x6f627365727665ULL;  // "observe"

}  // namespace

// Ball positions over the exposure of frame k, centred on the frame time (linear motion:
// the exposure lasts a few milliseconds).
std::vector<Vec3> ExposurePositions(const Trajectory& t, int k, const RenderOptions& render) {
  const Vec3& p = t.position_m[static_cast<size_t>(k)];
  if (render.exposure_s <= 0 || render.blur_samples <= 1) return {p};
  const Vec3& v = t.velocity_m_s[static_cast<size_t>(k)];
  std::vector<Vec3> out;
  for (int j = 0; j < render.blur_samples; ++j) {
    const double dt = render.exposure_s * ((j + 0.5) / render.blur_samples - 0.5);
    out.push_back(p + v * dt);
  }
  return out;
}

std::vector<ThrowObservation> ObserveThrows(const Study& study, const std::vector<Camera>& cameras,
                                            const std::vector<int>& camera_indices,
                                            const ObserveOptions& options) {
  THROWCAM_CHECK(cameras.size() == camera_indices.size(), "cameras", cameras.size(), "indices",
                 camera_indices.size());
  THROWCAM_CHECK(options.pipeline == "image" || options.pipeline == "analytic",
                 "pipeline must be 'image' or 'analytic', got", options.pipeline);
  const int throws = options.throws < 0 ? study.launch.throws : options.throws;
  const auto seed = static_cast<std::uint64_t>(study.seed);
  const double radius = study.object.radius_m;
  const ImagingOptions& im = study.imaging;

  std::unique_ptr<ImagePipeline> pipeline;
  if (options.pipeline == "image") {
    std::vector<cv::Mat> backgrounds;
    std::vector<double> noise;
    std::vector<std::uint64_t> noise_seeds;
    for (size_t c = 0; c < cameras.size(); ++c) {
      const auto study_index = static_cast<size_t>(camera_indices[c]);
      backgrounds.push_back(BackgroundFor(study, cameras[c], camera_indices[c]));
      noise.push_back(study.SensorOf(study.cameras[study_index]).noise_sigma_dn);
      // Seeded by the camera's place in the study, not in the subset.
      noise_seeds.push_back(MixSeed(seed ^ kObserveTag, study_index));
    }
    pipeline = std::make_unique<ImagePipeline>(cameras, backgrounds, noise, noise_seeds, im.render,
                                               im.detector, im.noise_model);
  }
  const AnalyticSensor analytic(cameras, im.noise_model);

  std::vector<ThrowObservation> out(static_cast<size_t>(throws));
  const int workers = std::max(1, options.threads);
  std::vector<std::unique_ptr<CvodeIntegrator>> integrators;
  for (int w = 0; w < workers; ++w) integrators.push_back(std::make_unique<CvodeIntegrator>());

  Progress progress(options.pipeline + " pipeline, throws", throws, !options.show_progress);
  ParallelFor(throws, workers, [&](int item, int worker) {
    progress.Tick();
    const int index = options.first_throw + item;
    const Throw t = DrawThrow(study.launch, study.object, seed, index);
    ThrowObservation& obs = out[static_cast<size_t>(item)];
    obs.truth = integrators[static_cast<size_t>(worker)]->Fly(t, study.environment, study.capture);
    obs.frames.resize(static_cast<size_t>(obs.truth.frames()));
    for (int k = 0; k < obs.truth.frames(); ++k) {
      FrameObservation& f = obs.frames[static_cast<size_t>(k)];
      const Vec3& x = obs.truth.position_m[static_cast<size_t>(k)];
      for (size_t c = 0; c < cameras.size(); ++c) {
        // One random stream per (throw, frame, study camera): independent of threads and of
        // which other cameras take part.
        Rng rng(seed ^ kObserveTag,
                (static_cast<std::uint64_t>(index) * 1000 + static_cast<std::uint64_t>(k)) * 64 +
                    static_cast<std::uint64_t>(camera_indices[c]));
        if (pipeline) {
          f.measurements.push_back(pipeline
                                       ->Measure(static_cast<int>(c),
                                                 ExposurePositions(obs.truth, k, im.render), radius,
                                                 study.object.color_rgb, rng)
                                       .measurement);
        } else {
          f.measurements.push_back(analytic.Measure(static_cast<int>(c), x, radius, rng));
        }
      }
      f.reconstruction = Reconstruct(im.reconstruction, cameras, f.measurements, radius);
      if (f.reconstruction.ok()) f.error_mm = 1000.0 * (f.reconstruction.position_m - x).norm();
      if (options.pipeline == "analytic") {
        const auto covariance = PredictCovariance(cameras, x, radius, im.noise_model);
        if (covariance) f.predicted_error_mm = 1000.0 * ExpectedErrorNorm(*covariance);
      }
    }
  });
  return out;
}

ObjectiveValue ObservedObjective(const std::vector<ThrowObservation>& throws, double penalty_mm,
                                 bool predicted) {
  std::vector<std::vector<std::optional<double>>> errors;
  for (const ThrowObservation& t : throws) {
    std::vector<std::optional<double>> e;
    for (const FrameObservation& f : t.frames)
      e.push_back(predicted ? f.predicted_error_mm : f.error_mm);
    errors.push_back(std::move(e));
  }
  return PenalisedObjective(errors, penalty_mm);
}

}  // namespace throwcam

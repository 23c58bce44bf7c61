#include "workflows/observe.h"

#include "core/check.h"
#include "core/parallel.h"
#include "dynamics/cvode_integrator.h"
#include "imaging/error_model.h"
#include "imaging/image_pipeline.h"

namespace throwcam {
namespace {

constexpr std::uint64_t kObserveTag = 0x6f627365727665ULL;  // "observe"

}  // namespace

ObserveAccumulator::ObserveAccumulator(int throws, int frames, bool predicted)
    : throws_(throws),
      frame_sum_(static_cast<size_t>(frames), 0.0),
      frame_count_(static_cast<size_t>(frames), 0) {
  summary_.throws = throws;
  if (predicted) summary_.predicted_total_error_mm = 0.0;
}

void ObserveAccumulator::Add(const ThrowObservation& t) {
  std::vector<std::optional<double>> per_frame;
  for (size_t k = 0; k < t.frames.size(); ++k) {
    const FrameObservation& f = t.frames[k];
    if (f.error_mm) {
      frame_sum_[k] += *f.error_mm;
      ++frame_count_[k];
    }
    if (summary_.predicted_total_error_mm && f.predicted_error_mm) {
      *summary_.predicted_total_error_mm += *f.predicted_error_mm;
    }
    per_frame.push_back(f.error_mm);
  }
  const TrajectoryErrors e = SumTrajectoryErrors(per_frame);
  const auto n = static_cast<double>(throws_);
  summary_.mean.total_mm += e.total_mm / n;
  for (size_t s = 0; s < 4; ++s) summary_.mean.sub_mm[s] += e.sub_mm[s] / n;
  summary_.mean.lost_frames += e.lost_frames;
}

ObserveSummary ObserveAccumulator::Finish() {
  for (size_t k = 0; k < frame_sum_.size(); ++k) {
    summary_.mean_error_mm_per_frame.push_back(
        frame_count_[k] ? std::optional<double>(frame_sum_[k] / frame_count_[k]) : std::nullopt);
  }
  if (summary_.predicted_total_error_mm) {
    *summary_.predicted_total_error_mm /= static_cast<double>(throws_);
  }
  return summary_;
}

std::string ObserveShardHeader() { return "throw,frame,error_mm,predicted_error_mm"; }

void ObserveShardRows(const ThrowObservation& t, CsvWriter& rows) {
  // A throw without frames still has its row (frame -1), so that merge counts it.
  if (t.frames.empty()) rows.Int(t.throw_index).Int(-1).Text("").Text("").EndRow();
  for (size_t k = 0; k < t.frames.size(); ++k) {
    const FrameObservation& f = t.frames[k];
    rows.Int(t.throw_index).Int(static_cast<long long>(k));
    rows.Text(f.error_mm ? ExactNumber(*f.error_mm) : "");
    rows.Text(f.predicted_error_mm ? ExactNumber(*f.predicted_error_mm) : "").EndRow();
  }
}

ObserveSummary MergeObserveShards(const ShardSet& set, bool predicted) {
  const Study& study = set.study.study;
  const std::int64_t throws = study.launch.throws;
  set.RequireItems(throws, "the study's launch.throws, " + std::to_string(throws));
  const auto frames = static_cast<size_t>(study.capture.frames);
  ObserveAccumulator summary(static_cast<int>(throws), study.capture.frames, predicted);
  std::int64_t next = 0;  // the throw expected next
  ThrowObservation t;
  bool open = false;
  const auto close = [&] {
    if (open) summary.Add(t);
    open = false;
  };
  set.ForEachRow({"throw", "frame", "error_mm", "predicted_error_mm"},
                 [&](const CsvReader& csv, const std::vector<size_t>& c) {
                   const long long index = csv.Integer(c[0]);
                   const long long frame = csv.Integer(c[1]);
                   if (!open || index != t.throw_index) {
                     close();
                     if (index != next) {
                       throw InputError(csv.At(c[0]),
                                        "throw " + std::to_string(next) +
                                            " expected here (throws in order, each once)");
                     }
                     ++next;
                     t = ThrowObservation{};
                     t.throw_index = static_cast<int>(index);
                     open = frame != -1;  // a throw without frames is counted, and done
                     if (!open) {
                       summary.Add(t);
                       return;
                     }
                   }
                   if (frame != static_cast<long long>(t.frames.size()) ||
                       t.frames.size() >= frames) {
                     throw InputError(csv.At(c[1]), "frame " + std::to_string(t.frames.size()) +
                                                        " of throw " + std::to_string(index) +
                                                        " expected here");
                   }
                   FrameObservation& f = t.frames.emplace_back();
                   if (!csv.Empty(c[2])) f.error_mm = csv.Number(c[2]);
                   if (!csv.Empty(c[3])) f.predicted_error_mm = csv.Number(c[3]);
                 });
  close();
  set.RequireAll(next, throws, "throws");
  return summary.Finish();
}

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

ObserveSummary ObserveThrows(const Study& study, std::vector<ObservedCamera> observed,
                             const ObserveOptions& options,
                             const std::function<void(const ThrowObservation&)>& on_throw) {
  const int throws = options.throws < 0 ? study.launch.throws : options.throws;
  const auto seed = static_cast<std::uint64_t>(study.seed);
  const double radius = study.object.radius_m;
  const ImagingOptions& im = study.imaging;
  const bool analytic = options.sensor == SensorKind::kAnalytic;
  const std::vector<Camera> cameras = CamerasOf(observed);

  std::unique_ptr<ImagePipeline> pipeline;
  if (!analytic) {
    AttachViews(study, observed);
    std::vector<PlantView> views;
    std::vector<double> noise;
    std::vector<std::uint64_t> noise_seeds;
    for (const ObservedCamera& c : observed) {
      views.push_back(c.view);
      noise.push_back(c.noise_sigma_dn);
      // Seeded by the camera's place in the study, not in the subset.
      noise_seeds.push_back(MixSeed(seed ^ kObserveTag, static_cast<std::uint64_t>(c.study_index)));
    }
    pipeline = std::make_unique<ImagePipeline>(cameras, views, noise, noise_seeds, im.render,
                                               im.detector, im.noise_model);
  }
  const SceneModel scene = SceneFor(study, observed);
  const AnalyticSensor sensor(cameras, im.noise_model, scene);

  const int workers = std::clamp(options.threads, 1, std::max(1, throws));
  std::vector<std::unique_ptr<CvodeIntegrator>> integrators;
  for (int w = 0; w < workers; ++w) integrators.push_back(std::make_unique<CvodeIntegrator>());
  ProgressCounter progress(options.progress, "observe", throws);

  const auto observe_one = [&](int item, int worker) {
    ThrowObservation obs;
    obs.throw_index = options.first_throw + item;
    const Throw t = DrawThrow(study.launch, study.object, seed, obs.throw_index);
    obs.truth = integrators[static_cast<size_t>(worker)]->Fly(t, study.environment, study.capture);
    obs.frames.resize(static_cast<size_t>(obs.truth.frames()));
    for (int k = 0; k < obs.truth.frames(); ++k) {
      FrameObservation& f = obs.frames[static_cast<size_t>(k)];
      const Vec3& x = obs.truth.position_m[static_cast<size_t>(k)];
      for (size_t c = 0; c < observed.size(); ++c) {
        // One random stream per (throw, frame, study camera): independent of threads and of
        // which other cameras take part.
        Rng rng(seed ^ kObserveTag,
                (static_cast<std::uint64_t>(obs.throw_index) * 1000 + static_cast<std::uint64_t>(k)) *
                        64 +
                    static_cast<std::uint64_t>(observed[c].study_index));
        if (pipeline) {
          f.measurements.push_back(pipeline
                                       ->Measure(static_cast<int>(c),
                                                 ExposurePositions(obs.truth, k, im.render), radius,
                                                 study.object.color_rgb, rng)
                                       .measurement);
        } else {
          f.measurements.push_back(sensor.Measure(static_cast<int>(c), x, radius, rng));
        }
      }
      f.reconstruction = Reconstruct(im.reconstruction, cameras, f.measurements, radius);
      if (f.reconstruction.ok()) f.error_mm = 1000.0 * (f.reconstruction.position_m - x).norm();
      if (analytic) {
        const auto covariance = PredictCovariance(cameras, x, radius, im.noise_model, scene,
                                                  &f.predicted_lost_probability);
        if (covariance) f.predicted_error_mm = 1000.0 * ExpectedErrorNorm(*covariance);
      }
    }
    progress.Tick();
    return obs;
  };
  ObserveAccumulator summary(throws, study.capture.frames, analytic);
  ParallelOrdered(throws, workers, 4 * workers, observe_one,
                  [&](int, ThrowObservation&& obs) {
                    summary.Add(obs);
                    if (on_throw) on_throw(obs);
                  });
  return summary.Finish();
}

std::vector<ThrowObservation> ObserveAll(const Study& study, std::vector<ObservedCamera> cameras,
                                         const ObserveOptions& options) {
  std::vector<ThrowObservation> out;
  ObserveThrows(study, std::move(cameras), options,
                [&](const ThrowObservation& t) { out.push_back(t); });
  return out;
}

ObjectiveValue ObservedObjective(const std::vector<ThrowObservation>& throws, double penalty_mm,
                                 bool predicted) {
  if (predicted) {
    std::vector<std::vector<FrameForecast>> forecasts;
    for (const ThrowObservation& t : throws) {
      std::vector<FrameForecast> f;
      for (const FrameObservation& frame : t.frames)
        f.push_back({frame.predicted_error_mm, frame.predicted_lost_probability});
      forecasts.push_back(std::move(f));
    }
    return ExpectedObjective(forecasts, penalty_mm);
  }
  std::vector<std::vector<std::optional<double>>> errors;
  for (const ThrowObservation& t : throws) {
    std::vector<std::optional<double>> e;
    for (const FrameObservation& f : t.frames)
      e.push_back(f.error_mm);
    errors.push_back(std::move(e));
  }
  return PenalisedObjective(errors, penalty_mm);
}

}  // namespace throwcam

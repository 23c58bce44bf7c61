#include "workflows/observe.h"

#include <map>
#include <memory>
#include <mutex>

#include "core/check.h"
#include "core/parallel.h"
#include "dynamics/cvode_integrator.h"
#include "dynamics/flight_model.h"
#include "imaging/error_budget.h"
#include "imaging/error_model.h"
#include "imaging/image_pipeline.h"
#include "imaging/sphere_model.h"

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

std::vector<Vec3> ExposurePositions(const Trajectory& t, int k, const RenderOptions& render,
                                    double late_s, const Vec3& acceleration) {
  Vec3 p = t.position_m[static_cast<size_t>(k)];
  Vec3 v = t.velocity_m_s[static_cast<size_t>(k)];
  if (late_s != 0.0) {
    p += v * late_s + 0.5 * late_s * late_s * acceleration;
    v += acceleration * late_s;
  }
  if (render.exposure_s <= 0 || render.blur_samples <= 1) return {p};
  std::vector<Vec3> out;
  for (int j = 0; j < render.blur_samples; ++j) {
    const double dt = render.exposure_s * ((j + 0.5) / render.blur_samples - 0.5);
    out.push_back(p + v * dt);
  }
  return out;
}

namespace {

constexpr std::uint64_t kRealRigTag = 0x7265616c726967ULL;  // "realrig"

// The sensors of one true rig: the image pipeline (its cameras rendering, the believed ones
// detecting) or the analytic sensor of the true cameras.
struct RigSensors {
  TrueRig rig;
  std::unique_ptr<ImagePipeline> pipeline;
  std::unique_ptr<AnalyticSensor> sensor;
};

RigSensors MakeRigSensors(const Study& study, const std::vector<ObservedCamera>& observed,
                          TrueRig rig, bool analytic, std::uint64_t seed) {
  RigSensors out;
  const ImagingOptions& im = study.imaging;
  std::vector<ObservedCamera> real = observed;
  for (size_t c = 0; c < real.size(); ++c) {
    if (!(real[c].camera.pose.rotation == rig.cameras[c].pose.rotation &&
          real[c].camera.pose.translation == rig.cameras[c].pose.translation)) {
      real[c].view = PlantView();  // the true camera sees the plant from where it truly is
    }
    real[c].camera = rig.cameras[c];
  }
  if (!analytic) {
    AttachViews(study, real);
    std::vector<PlantView> views;
    std::vector<double> noise;
    std::vector<std::uint64_t> noise_seeds;
    for (const ObservedCamera& c : real) {
      views.push_back(c.view);
      noise.push_back(c.noise_sigma_dn);
      // Seeded by the camera's place in the study, not in the subset.
      noise_seeds.push_back(MixSeed(seed ^ kObserveTag, static_cast<std::uint64_t>(c.study_index)));
    }
    out.pipeline = std::make_unique<ImagePipeline>(CamerasOf(real), views, noise, noise_seeds,
                                                   im.render, im.detector, im.noise_model,
                                                   CamerasOf(observed));
  }
  out.sensor = std::make_unique<AnalyticSensor>(CamerasOf(real), im.noise_model,
                                                SceneFor(study, observed));
  out.rig = std::move(rig);
  return out;
}

}  // namespace

bool ObservePredicts(const Study& study, SensorKind sensor) {
  return sensor == SensorKind::kAnalytic || !study.rig.IsIdeal();
}

ObserveSummary ObserveThrows(const Study& study, std::vector<ObservedCamera> observed,
                             const ObserveOptions& options,
                             const std::function<void(const ThrowObservation&)>& on_throw) {
  const int throws = options.throws < 0 ? study.launch.throws : options.throws;
  const auto seed = static_cast<std::uint64_t>(study.seed);
  const double radius = study.object.radius_m;
  const ImagingOptions& im = study.imaging;
  const bool analytic = options.sensor == SensorKind::kAnalytic;
  if (!analytic) AttachViews(study, observed);
  const std::vector<Camera> cameras = CamerasOf(observed);
  const SceneModel scene = SceneFor(study, observed);
  const RigBudget budget = BudgetFor(study, observed);
  const bool real = !budget.IsIdeal();
  const bool fused = im.reconstruction == ReconstructionMethod::kFused;
  // The throws' true rigs: the believed one for an ideal rig, else draws in blocks of throws.
  const int rig_first = options.rig_first < 0 ? options.first_throw : options.rig_first;
  const int rig_throws = options.rig_throws < 0 ? throws : options.rig_throws;
  const int draws = options.rigs < 0 ? study.rig.draws : std::max(1, options.rigs);
  const auto rig_of = [&](int throw_index) {
    return real ? RigOfThrow(throw_index - rig_first, rig_throws, draws) : 0;
  };
  std::vector<int> streams;
  for (const ObservedCamera& c : observed) streams.push_back(c.study_index);
  const auto sensors_of = [&](int draw) {
    return MakeRigSensors(study, observed,
                          real ? DrawTrueRig(cameras, streams, budget, radius, seed, draw)
                               : BelievedRig(cameras, radius),
                          analytic, seed);
  };

  const int workers = std::clamp(options.threads, 1, std::max(1, throws));
  std::vector<std::unique_ptr<CvodeIntegrator>> integrators;
  for (int w = 0; w < workers; ++w) integrators.push_back(std::make_unique<CvodeIntegrator>());
  ProgressCounter progress(options.progress, "observe", throws);

  const auto observe_one = [&](const RigSensors& rs, int throw_index, int worker) {
    ThrowObservation obs;
    obs.throw_index = throw_index;
    const Throw t = DrawThrow(study.launch, study.object, seed, obs.throw_index);
    obs.truth = InPlant(options.frame, integrators[static_cast<size_t>(worker)]->Fly(
                                           t, study.environment, study.capture));
    const FlightModel flight = FlightModel::Make(t.object, study.environment, t.launch.spin_rad_s);
    const int frames = obs.truth.frames();
    obs.frames.resize(static_cast<size_t>(frames));
    for (int k = 0; k < frames; ++k) {
      FrameObservation& f = obs.frames[static_cast<size_t>(k)];
      const Vec3& x = obs.truth.position_m[static_cast<size_t>(k)];
      const Vec3& v = obs.truth.velocity_m_s[static_cast<size_t>(k)];
      // (the flight model's lift is of the lane's frame)
      const Vec3 a = real ? options.frame.DirectionToPlant(flight.Acceleration(
                                options.frame.Rotation().transpose() * v))
                          : Vec3::Zero();
      for (size_t c = 0; c < observed.size(); ++c) {
        // One random stream per (throw, frame, study camera): independent of threads and of
        // which other cameras take part; the real rig's per-frame draws from a stream of its own.
        const std::uint64_t stream =
            (static_cast<std::uint64_t>(obs.throw_index) * 1000 + static_cast<std::uint64_t>(k)) *
                64 +
            static_cast<std::uint64_t>(observed[c].study_index);
        Rng rng(seed ^ kObserveTag, stream);
        double late = 0.0;
        double view_radius = radius;
        if (real) {
          Rng frame_rng(seed ^ kRealRigTag, stream);
          late = rs.rig.clock_offset_s[c] + rs.rig.jitter_sigma_s[c] * frame_rng.Normal();
          view_radius = rs.rig.radius_m + rs.rig.out_of_roundness_m * frame_rng.Normal();
        }
        if (rs.pipeline) {
          RowMotion rows;
          rows.readout_s = rs.rig.readout_s[c];
          rows.velocity_m_s = v + a * late;
          rows.acceleration_m_s2 = a;
          f.measurements.push_back(
              rs.pipeline
                  ->Measure(static_cast<int>(c), ExposurePositions(obs.truth, k, im.render, late, a),
                            view_radius, study.object.color_rgb, rng, rows)
                  .measurement);
        } else {
          f.measurements.push_back(rs.sensor->MeasureMoving(
              static_cast<int>(c), x + v * late + 0.5 * late * late * a, v + a * late, a,
              rs.rig.readout_s[c], view_radius, rng));
        }
      }
    }
    // Reconstructed with the believed rig: each frame alone, or under a real rig's budget the
    // throw's frames together.
    if (real && fused) {
      std::vector<std::vector<Measurement>> measured;
      for (const FrameObservation& f : obs.frames) measured.push_back(f.measurements);
      ThrowReconstruction r = ReconstructThrow(cameras, budget, measured, obs.truth.t_s, radius);
      for (int k = 0; k < frames; ++k) obs.frames[static_cast<size_t>(k)].reconstruction = r.frames[static_cast<size_t>(k)];
    } else {
      for (FrameObservation& f : obs.frames) {
        f.reconstruction = Reconstruct(im.reconstruction, cameras, f.measurements, radius);
      }
    }
    for (int k = 0; k < frames; ++k) {
      FrameObservation& f = obs.frames[static_cast<size_t>(k)];
      const Vec3& x = obs.truth.position_m[static_cast<size_t>(k)];
      if (f.reconstruction.ok()) f.error_mm = 1000.0 * (f.reconstruction.position_m - x).norm();
    }
    if (analytic && !real) {
      for (int k = 0; k < frames; ++k) {
        FrameObservation& f = obs.frames[static_cast<size_t>(k)];
        const Vec3& x = obs.truth.position_m[static_cast<size_t>(k)];
        const auto covariance = PredictCovariance(cameras, x, radius, im.noise_model, scene,
                                                  &f.predicted_lost_probability);
        if (covariance) f.predicted_error_mm = 1000.0 * ExpectedErrorNorm(*covariance);
      }
    } else if (real) {
      // Under a real rig the model's forecast goes beside either sensor's measured errors.
      const std::vector<FrameBudgetForecast> forecast =
          PredictFlightBudget(cameras, obs.truth.position_m, obs.truth.velocity_m_s, radius,
                              im.noise_model, scene, budget);
      for (int k = 0; k < frames; ++k) {
        FrameObservation& f = obs.frames[static_cast<size_t>(k)];
        const FrameBudgetForecast& p = forecast[static_cast<size_t>(k)];
        f.predicted_lost_probability = p.lost_probability;
        if (!p.budget) continue;
        f.predicted_error_mm = 1000.0 * ExpectedErrorNorm(p.budget->total);
        std::array<double, kErrorSources> by_source{};
        for (int s = 0; s < kErrorSources; ++s) {
          by_source[static_cast<size_t>(s)] =
              1000.0 * ExpectedErrorNorm(p.budget->by_source[static_cast<size_t>(s)]);
        }
        f.predicted_by_source_mm = by_source;
      }
    }
    progress.Tick();
    return obs;
  };
  // Each true rig's sensors are made when its first throw is taken and dropped after its
  // last: throws of one rig are consecutive, so only the rigs of the throws in flight live.
  // A rig's sensors are made by the first worker to need them, outside the table's lock: the
  // other workers go on with the rigs they have (a pipeline of large frames takes seconds to set
  // up), and wait only for the rig that is being made.
  struct LiveRig {
    std::once_flag made;
    std::shared_ptr<const RigSensors> sensors;
  };
  std::mutex rigs_mutex;
  std::map<int, std::shared_ptr<LiveRig>> live;
  std::map<int, int> remaining;
  for (int i = 0; i < throws; ++i) ++remaining[rig_of(options.first_throw + i)];
  const auto acquire = [&](int draw) {
    std::shared_ptr<LiveRig> entry;
    {
      std::lock_guard<std::mutex> lock(rigs_mutex);
      std::shared_ptr<LiveRig>& slot = live[draw];
      if (!slot) slot = std::make_shared<LiveRig>();
      entry = slot;
    }
    std::call_once(entry->made, [&] {
      entry->sensors = std::make_shared<const RigSensors>(sensors_of(draw));
    });
    return entry->sensors;
  };
  const auto release = [&](int draw) {
    std::lock_guard<std::mutex> lock(rigs_mutex);
    if (--remaining[draw] == 0) live.erase(draw);
  };
  ObserveAccumulator summary(throws, study.capture.frames, ObservePredicts(study, options.sensor));
  ParallelOrdered(
      throws, workers, 4 * workers,
      [&](int item, int worker) {
        const int index = options.first_throw + item;
        const int draw = rig_of(index);
        ThrowObservation obs = observe_one(*acquire(draw), index, worker);
        release(draw);
        return obs;
      },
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

#include "workflows/track.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/parallel.h"
#include "imaging/image_pipeline.h"
#include "imaging/sphere_model.h"
#include "studies/backgrounds.h"
#include "studies/csv_table.h"
#include "workflows/dataset.h"
#include "workflows/observed_camera.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

struct Sequence {
  Camera camera;
  fs::path dir;
  int frames = 0;              // the highest frame index + 1
  std::vector<bool> present;   // per index
  std::vector<double> stamps;  // per index (NaN where dropped); empty without timestamps.csv
  std::vector<SourceLocation> stamp_at;  // each stamp's field, for messages
  cv::Mat background;
  bool Has(int k) const { return k < frames && present[static_cast<size_t>(k)]; }
};

fs::path FramePath(const fs::path& dir, int k) { return dir / (std::to_string(k) + ".png"); }

// The frame files of one camera ("<digits>.png"; background.png and notes are not), sorted.
std::vector<int> ListFrames(const fs::path& dir) {
  std::vector<int> indices;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= 4 || name.compare(name.size() - 4, 4, ".png") != 0) continue;
    const std::string stem = name.substr(0, name.size() - 4);
    if (stem.find_first_not_of("0123456789") != std::string::npos) continue;
    if (stem.size() > 7) throw InputError({entry.path().string(), 0, 0}, "frame index too large");
    indices.push_back(std::stoi(stem));
  }
  std::sort(indices.begin(), indices.end());
  return indices;
}

std::string Seconds(double t) {
  char s[64];
  std::snprintf(s, sizeof s, "%.6f s", t);
  return s;
}

// A camera's timestamps.csv (frame,t_s): its stamps by frame index. Every frame file has one
// row and every row a file; frames and stamps increase, and a stamp is at most a frame period
// per frame index after the previous one (so that no gap is longer than the frames allow).
void ReadStamps(const fs::path& file, const std::vector<int>& indices, double period_s,
                Sequence& s) {
  const CsvTable csv = CsvTable::Read(file);
  const size_t c_frame = csv.Column("frame"), c_t = csv.Column("t_s");
  s.stamps.assign(static_cast<size_t>(s.frames), std::numeric_limits<double>::quiet_NaN());
  s.stamp_at.assign(static_cast<size_t>(s.frames), SourceLocation{file.string(), 0, 0});
  long long last_frame = -1;
  double last_t = 0.0;
  for (size_t r = 0; r < csv.rows(); ++r) {
    const long long frame = csv.Integer(r, c_frame);
    if (frame <= last_frame) {
      throw InputError(csv.At(r, c_frame),
                       "frame " + std::to_string(frame) + " after frame " +
                           std::to_string(last_frame) + ": one row per frame, in frame order");
    }
    if (frame >= s.frames || !s.present[static_cast<size_t>(frame)]) {
      throw InputError(csv.At(r, c_frame), "frame " + std::to_string(frame) + " has no " +
                                               std::to_string(frame) + ".png beside it");
    }
    const double t = csv.Number(r, c_t);
    if (std::abs(t) > 1e12) {
      throw InputError(csv.At(r, c_t), "time stamp " + Seconds(t) + " is beyond 1e12 s");
    }
    if (last_frame >= 0) {
      if (!(t > last_t)) {
        throw InputError(csv.At(r, c_t), "time stamp " + Seconds(t) +
                                             (t == last_t ? " repeats the previous frame's"
                                                          : " comes before the previous frame's (" +
                                                                Seconds(last_t) + ")"));
      }
      const double most = static_cast<double>(frame - last_frame + 1) * period_s;
      if (t - last_t > most) {
        throw InputError(csv.At(r, c_t),
                         "time stamp " + Seconds(t) + " is " + Seconds(t - last_t) +
                             " after frame " + std::to_string(last_frame) + "'s, more than " +
                             std::to_string(frame - last_frame) +
                             " frame(s) at capture.fps allow (" + Seconds(most) + ")");
      }
    }
    s.stamps[static_cast<size_t>(frame)] = t;
    s.stamp_at[static_cast<size_t>(frame)] = csv.At(r, c_t);
    last_frame = frame;
    last_t = t;
  }
  for (int k : indices) {
    if (std::isnan(s.stamps[static_cast<size_t>(k)])) {
      throw InputError({FramePath(s.dir, k).string(), 0, 0},
                       "frame " + std::to_string(k) + " has no row in " + file.string());
    }
  }
}

// One camera's frames: without time stamps numbered 0, 1, 2, ... without gaps; with them, any
// indices (the missing ones dropped), each with its stamp.
void ReadFrames(const fs::path& dir, double period_s, Sequence& s) {
  const std::vector<int> indices = ListFrames(dir);
  if (indices.empty()) throw InputError({dir.string(), 0, 0}, "no frames (0.png, 1.png, ...)");
  s.frames = indices.back() + 1;
  s.present.assign(static_cast<size_t>(s.frames), false);
  for (int k : indices) s.present[static_cast<size_t>(k)] = true;
  const fs::path stamps = dir / "timestamps.csv";
  if (fs::exists(stamps)) {
    ReadStamps(stamps, indices, period_s, s);
    return;
  }
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] != static_cast<int>(i)) {
      throw InputError({FramePath(dir, static_cast<int>(i)).string(), 0, 0},
                       "frame " + std::to_string(i) +
                           " is missing (frames must be numbered 0, 1, 2, ... without gaps, or "
                           "come with their stamps in timestamps.csv)");
    }
  }
}

cv::Mat MedianBackground(const Sequence& s, int width, int height) {
  std::vector<int> indices;
  for (int k = 0; k < s.frames; ++k) {
    if (s.Has(k)) indices.push_back(k);
  }
  const int n = static_cast<int>(indices.size());
  const int used = std::min(n, 25);
  std::vector<cv::Mat> images;
  for (int i = 0; i < used; ++i) {
    const int k = indices[static_cast<size_t>(used == 1 ? 0 : i * (n - 1) / (used - 1))];
    images.push_back(ReadImage(FramePath(s.dir, k).string(), width, height));
  }
  cv::Mat out(height, width, CV_8UC3);
  std::vector<uchar> values(images.size());
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 3; ++c) {
        for (size_t i = 0; i < images.size(); ++i) values[i] = images[i].at<cv::Vec3b>(y, x)[c];
        std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
        out.at<cv::Vec3b>(y, x)[c] = values[values.size() / 2];
      }
    }
  }
  return out;
}

// The recordings of the study's cameras under `root`, with their backgrounds.
std::vector<Sequence> FindSequences(const Study& study, const fs::path& root, TrackResult& result) {
  if (!fs::is_directory(root)) {
    throw InputError({root.string(), 0, 0}, "not a folder of image sequences");
  }
  std::vector<Sequence> sequences;
  // Every camera's stamps or none, before any is read.
  std::string with, without;
  for (const ObservedCamera& c : StudyCameras(study)) {
    const fs::path dir = root / c.camera.name;
    if (!fs::is_directory(dir)) continue;
    std::string& name = fs::exists(dir / "timestamps.csv") ? with : without;
    if (name.empty()) name = c.camera.name;
  }
  if (!with.empty() && !without.empty()) {
    throw InputError({(root / without / "timestamps.csv").string(), 0, 0},
                     "camera '" + without + "' has no time stamps and '" + with +
                         "' has: give every camera's timestamps.csv or none");
  }
  for (const ObservedCamera& c : StudyCameras(study)) {
    const fs::path dir = root / c.camera.name;
    if (!fs::is_directory(dir)) {
      result.warnings.push_back(dir.string() + ": warning: no recording of camera '" +
                                c.camera.name + "'");
      continue;
    }
    Sequence s;
    s.camera = c.camera;
    s.dir = dir;
    ReadFrames(dir, 1.0 / study.capture.fps, s);
    sequences.push_back(std::move(s));
  }
  if (sequences.empty()) {
    std::string names;
    for (const CameraSpec& c : study.cameras) names += (names.empty() ? "" : ", ") + c.name;
    throw InputError({root.string(), 0, 0}, "no folder named after a study camera (" + names + ")");
  }
  result.stamped = !sequences.front().stamps.empty();
  for (Sequence& s : sequences) {
    const Intrinsics& in = s.camera.intrinsics;
    const fs::path bg = s.dir / "background.png";
    const bool median = !fs::exists(bg);
    s.background = median ? MedianBackground(s, in.width_px, in.height_px)
                          : ReadImage(bg.string(), in.width_px, in.height_px);
    int dropped = 0;
    for (int k = 0; k < s.frames; ++k) dropped += s.Has(k) ? 0 : 1;
    result.cameras.push_back({s.camera.name, s.frames, dropped, median});
  }
  return sequences;
}

// Each frame set's cameras, stamps and time (TrackedFrame); InputError where a set's stamps
// lie more than a frame period apart (they are not one frame set).
void FrameSets(const std::vector<Sequence>& sequences, int frames, double fps,
               std::vector<TrackedFrame>& out) {
  const double period = 1.0 / fps;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.resize(static_cast<size_t>(frames));
  for (int k = 0; k < frames; ++k) {
    TrackedFrame& f = out[static_cast<size_t>(k)];
    f.t_s = nan;
    for (const Sequence& s : sequences) {
      const bool has = s.Has(k);
      f.present.push_back(has);
      const double stamp =
          !has ? nan : s.stamps.empty() ? static_cast<double>(k) / fps : s.stamps[static_cast<size_t>(k)];
      f.stamps_s.push_back(stamp);
      if (has && (std::isnan(f.t_s) || stamp < f.t_s)) f.t_s = stamp;
    }
    if (sequences.front().stamps.empty()) f.t_s = static_cast<double>(k) / fps;
    for (size_t c = 0; c < sequences.size(); ++c) {
      if (f.present[c] && f.stamps_s[c] - f.t_s > period) {
        throw InputError(sequences[c].stamp_at[static_cast<size_t>(k)],
                         "camera '" + sequences[c].camera.name + "': time stamp " +
                             Seconds(f.stamps_s[c]) + " of frame " + std::to_string(k) +
                             " is more than a frame period after another camera's " +
                             Seconds(f.t_s) + ": the frames of one index are one frame set");
      }
    }
  }
  // Sets that every camera dropped: a period on from the previous set, or back from the next.
  for (int k = 1; k < frames; ++k) {
    TrackedFrame& f = out[static_cast<size_t>(k)];
    if (std::isnan(f.t_s)) f.t_s = out[static_cast<size_t>(k - 1)].t_s + period;
  }
  for (int k = frames - 2; k >= 0; --k) {
    TrackedFrame& f = out[static_cast<size_t>(k)];
    if (std::isnan(f.t_s)) f.t_s = out[static_cast<size_t>(k + 1)].t_s - period;
  }
}

// Where the frames come with their stamps, the clocks' offsets and jitter are measured: the
// stamps are the exposures' times (a rolling shutter's rows still differ).
RigBudget StampedBudget(RigBudget budget) {
  budget.fallback.clock_sigma_s = budget.fallback.jitter_sigma_s = 0.0;
  for (CameraTolerance& c : budget.cameras) c.clock_sigma_s = c.jitter_sigma_s = 0.0;
  return budget;
}

// A detection's centre alone, with the sigma the noise model gives a ball of its size.
Detection CentreOnly(Detection d, const NoiseModel& noise) {
  if (d.status != DetectionStatus::kFound && d.status != DetectionStatus::kTouchesBorder) return d;
  d.sigma_center_px = noise.SigmaCenterPx(d.radius_px);
  d.has_radius = false;
  return d;
}

// Camera c's measurement of frame set f at its own stamp.
Measurement StampedMeasurement(const Study& study, const Camera& camera, int c,
                               const TrackedFrame& f, const Detection& d) {
  Measurement m =
      MeasurementFromDetection(c, d, study.imaging.noise_model, camera.intrinsics);
  const double stamp = f.stamps_s[static_cast<size_t>(c)];
  if (!std::isnan(stamp)) m.time_offset_s = stamp - f.t_s;
  return m;
}

// The recordings' cameras, a detector for each on its empty scene, and the longest's frames.
struct Trackers {
  std::vector<Camera> cameras;
  std::vector<BallDetector> detectors;
  int frames = 0;
  Trackers(const Study& study, const std::vector<Sequence>& sequences) {
    for (const Sequence& s : sequences) {
      cameras.push_back(s.camera);
      detectors.emplace_back(s.background, study.imaging.detector, s.camera.intrinsics);
      frames = std::max(frames, s.frames);
    }
  }
};

// Under a real rig's budget the fused reconstruction takes the throw's frames together
// (ReconstructThrow); each frame alone otherwise, as it was reconstructed.
void ReconstructTogether(const Study& study, const std::vector<Camera>& cameras,
                         TrackResult& result) {
  const RigBudget budget = result.stamped ? StampedBudget(BudgetFor(study, cameras))
                                          : BudgetFor(study, cameras);
  if (budget.IsIdeal() || study.imaging.reconstruction != ReconstructionMethod::kFused) return;
  std::vector<std::vector<Measurement>> measured;
  std::vector<double> times;
  for (size_t k = 0; k < result.frames.size(); ++k) {
    std::vector<Measurement> ms;
    const TrackedFrame& f = result.frames[k];
    for (size_t c = 0; c < f.detections.size(); ++c) {
      ms.push_back(StampedMeasurement(study, cameras[c], static_cast<int>(c), f, f.detections[c]));
    }
    measured.push_back(std::move(ms));
    times.push_back(f.t_s);
  }
  const ThrowReconstruction r =
      ReconstructThrow(cameras, budget, measured, times, study.object.radius_m);
  for (size_t k = 0; k < result.frames.size(); ++k) result.frames[k].reconstruction = r.frames[k];
}

}  // namespace

TrackResult TrackRecordings(const Study& study, const TrackOptions& options) {
  TrackResult result;
  const std::vector<Sequence> sequences = FindSequences(study, options.images, result);
  const Trackers trackers(study, sequences);
  const std::vector<Camera>& cameras = trackers.cameras;
  const std::vector<BallDetector>& detectors = trackers.detectors;
  const int frames = trackers.frames;
  FrameSets(sequences, frames, study.capture.fps, result.frames);
  ProgressCounter progress(options.progress, "track", frames);
  ParallelFor(frames, options.threads, [&](int k, int) {
    TrackedFrame& f = result.frames[static_cast<size_t>(k)];
    std::vector<Measurement> ms;
    for (size_t c = 0; c < sequences.size(); ++c) {
      const Sequence& s = sequences[c];
      Detection d;
      if (s.Has(k)) {
        const Intrinsics& in = s.camera.intrinsics;
        d = detectors[c].Detect(ReadImage(FramePath(s.dir, k).string(), in.width_px, in.height_px));
        if (options.centres_only) d = CentreOnly(d, study.imaging.noise_model);
      }
      f.detections.push_back(d);
      ms.push_back(StampedMeasurement(study, s.camera, static_cast<int>(c), f, d));
    }
    f.reconstruction =
        Reconstruct(study.imaging.reconstruction, cameras, ms, study.object.radius_m);
    progress.Tick();
  });
  ReconstructTogether(study, cameras, result);
  for (const TrackedFrame& f : result.frames) result.tracked_frames += f.reconstruction.ok();
  return result;
}

std::optional<ExpectedBall> ExpectBall(const CatchFilter& filter, double t_s) {
  if (!filter.initialised()) return std::nullopt;
  StateMat phi;
  const StateVec x = filter.Propagate(filter.state(), t_s - filter.t_s(), &phi);
  return ExpectedBall{x.head<3>(),
                      (phi * filter.covariance() * phi.transpose()).topLeftCorner<3, 3>()};
}

std::optional<cv::Rect> TrackingWindow(const Camera& camera, const ExpectedBall& ball,
                                       double radius_m, double margin_px) {
  Mat3 j;
  const auto ideal = PredictSphere(camera, ball.position_m, radius_m, &j);
  if (!ideal) return std::nullopt;
  Measurement m;
  m.visible = true;
  m.center_px = ideal->center_px;
  m.radius_px = ideal->radius_px;
  const Measurement image = FromIdealPixels(camera, m);
  const Eigen::Matrix2d uv = j.topRows<2>() * ball.covariance_m2 * j.topRows<2>().transpose();
  const double sigma = std::sqrt(std::max(
      0.0,
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(uv, Eigen::EigenvaluesOnly).eigenvalues()[1]));
  // The image's radius by the ideal one's scale there, a fifth more for the outline's shape off
  // the axis.
  const double half = 1.2 * image.radius_px + 3.0 * sigma + margin_px;
  const cv::Rect window(static_cast<int>(std::floor(image.center_px.x() - half)),
                        static_cast<int>(std::floor(image.center_px.y() - half)),
                        static_cast<int>(std::ceil(2 * half)) + 1,
                        static_cast<int>(std::ceil(2 * half)) + 1);
  const cv::Rect clipped =
      window & cv::Rect(0, 0, camera.intrinsics.width_px, camera.intrinsics.height_px);
  if (clipped.area() == 0) return std::nullopt;
  return clipped;
}

OnlineTrackResult TrackOnline(const Study& study, const OnlineTrackOptions& options) {
  OnlineTrackResult out;
  TrackResult& result = out.track;
  const std::vector<Sequence> sequences = FindSequences(study, options.images, result);
  const Trackers trackers(study, sequences);
  const std::vector<Camera>& cameras = trackers.cameras;
  const std::vector<BallDetector>& detectors = trackers.detectors;
  const int frames = trackers.frames;
  CatchFilter filter(cameras, FlightPriorOf(study));
  filter.SetBudget(result.stamped ? StampedBudget(BudgetFor(study, cameras))
                                  : BudgetFor(study, cameras));
  FrameSets(sequences, frames, study.capture.fps, result.frames);
  out.online.resize(static_cast<size_t>(frames));
  ProgressCounter progress(options.progress, "track online", frames);
  std::vector<cv::Mat> images(sequences.size());
  for (int k = 0; k < frames; ++k) {
    const double t = result.frames[static_cast<size_t>(k)].t_s;
    for (size_t c = 0; c < sequences.size(); ++c) {
      const Sequence& s = sequences[c];
      images[c] = s.Has(k)
                      ? ReadImage(FramePath(s.dir, k).string(), s.camera.intrinsics.width_px,
                                  s.camera.intrinsics.height_px)
                      : cv::Mat();
    }
    const auto start = std::chrono::steady_clock::now();
    TrackedFrame& f = result.frames[static_cast<size_t>(k)];
    OnlineFrame& o = out.online[static_cast<size_t>(k)];
    std::vector<Measurement> ms;
    const std::optional<ExpectedBall> ball = ExpectBall(filter, t);
    for (size_t c = 0; c < sequences.size(); ++c) {
      Detection d;
      if (!images[c].empty()) {
        const auto window = ball ? TrackingWindow(cameras[c], *ball, study.object.radius_m,
                                                  options.window_margin_px)
                                 : std::nullopt;
        if (window) d = detectors[c].Detect(images[c], *window);
        if (window && d.status != DetectionStatus::kNotFound) {
          ++o.window_hits;
        } else {
          d = detectors[c].Detect(images[c]);
          ++o.whole_searches;
        }
        if (options.centres_only) d = CentreOnly(d, study.imaging.noise_model);
      }
      f.detections.push_back(d);
      ms.push_back(StampedMeasurement(study, cameras[c], static_cast<int>(c), f, d));
    }
    f.reconstruction =
        Reconstruct(study.imaging.reconstruction, cameras, ms, study.object.radius_m);
    o.updated = filter.Update(t, ms);
    if (filter.initialised()) o.estimate = filter.Estimate();
    o.latency_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    progress.Tick();
  }
  ReconstructTogether(study, cameras, result);
  for (const TrackedFrame& f : result.frames) result.tracked_frames += f.reconstruction.ok();
  return out;
}

DetectionsEstimate EstimateFromDetections(const Study& study, const DetectionsFile& file) {
  // ReadDetections has checked the names against the study.
  const std::vector<Camera> cameras = CamerasOf(
      SelectCameras(study, file.cameras, [](size_t) { return SourceLocation{}; }));
  CatchFilter filter(cameras, FlightPriorOf(study));
  filter.SetBudget(file.t_s.empty() ? BudgetFor(study, cameras)
                                    : StampedBudget(BudgetFor(study, cameras)));
  DetectionsEstimate out;
  out.frames = file.frames;
  for (size_t k = 0; k < file.frames.size(); ++k) {
    const auto start = std::chrono::steady_clock::now();
    // The frame set's time: its earliest stamp (each camera's exposure after it), or k / fps.
    double t = static_cast<double>(file.frames[k]) / study.capture.fps;
    if (!file.t_s.empty()) {
      t = std::numeric_limits<double>::infinity();
      for (double s : file.t_s[k]) {
        if (!std::isnan(s)) t = std::min(t, s);
      }
    }
    out.t_s.push_back(t);
    std::vector<Measurement> ms;
    for (size_t c = 0; c < cameras.size(); ++c) {
      ms.push_back(MeasurementFromDetection(static_cast<int>(c), file.detections[k][c],
                                            study.imaging.noise_model, cameras[c].intrinsics));
      if (!file.t_s.empty() && !std::isnan(file.t_s[k][c])) ms.back().time_offset_s = file.t_s[k][c] - t;
    }
    OnlineFrame o;
    o.updated = filter.Update(t, ms);
    if (filter.initialised()) o.estimate = filter.Estimate();
    o.latency_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    out.online.push_back(o);
  }
  return out;
}

}  // namespace throwcam

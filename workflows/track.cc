#include "workflows/track.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/parallel.h"
#include "imaging/image_pipeline.h"
#include "imaging/sphere_model.h"
#include "studies/backgrounds.h"
#include "workflows/dataset.h"
#include "workflows/observed_camera.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

struct Sequence {
  Camera camera;
  fs::path dir;
  int frames = 0;
  cv::Mat background;
};

fs::path FramePath(const fs::path& dir, int k) { return dir / (std::to_string(k) + ".png"); }

// Frame files of one camera; InputError for gaps.
int CountFrames(const fs::path& dir) {
  std::vector<int> indices;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    // "<digits>.png"; anything else (background.png, notes) is not a frame.
    if (name.size() <= 4 || name.compare(name.size() - 4, 4, ".png") != 0) continue;
    const std::string stem = name.substr(0, name.size() - 4);
    if (stem.find_first_not_of("0123456789") != std::string::npos) continue;
    if (stem.size() > 7) throw InputError({entry.path().string(), 0, 0}, "frame index too large");
    indices.push_back(std::stoi(stem));
  }
  std::sort(indices.begin(), indices.end());
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] != static_cast<int>(i)) {
      throw InputError({FramePath(dir, static_cast<int>(i)).string(), 0, 0},
                       "frame " + std::to_string(i) +
                           " is missing (frames must be numbered 0, 1, 2, ... without gaps)");
    }
  }
  return static_cast<int>(indices.size());
}

cv::Mat MedianBackground(const fs::path& dir, int frames, int width, int height) {
  const int used = std::min(frames, 25);
  std::vector<cv::Mat> images;
  for (int i = 0; i < used; ++i) {
    const int k = used == 1 ? 0 : i * (frames - 1) / (used - 1);
    images.push_back(ReadImage(FramePath(dir, k).string(), width, height));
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
  for (const ObservedCamera& c : StudyCameras(study)) {
    const fs::path dir = root / c.camera.name;
    if (!fs::is_directory(dir)) {
      result.warnings.push_back(dir.string() + ": warning: no recording of camera '" +
                                c.camera.name + "'");
      continue;
    }
    Sequence s{c.camera, dir, CountFrames(dir), cv::Mat()};
    if (s.frames == 0) throw InputError({dir.string(), 0, 0}, "no frames (0.png, 1.png, ...)");
    sequences.push_back(s);
  }
  if (sequences.empty()) {
    std::string names;
    for (const CameraSpec& c : study.cameras) names += (names.empty() ? "" : ", ") + c.name;
    throw InputError({root.string(), 0, 0}, "no folder named after a study camera (" + names + ")");
  }
  for (Sequence& s : sequences) {
    const Intrinsics& in = s.camera.intrinsics;
    const fs::path bg = s.dir / "background.png";
    const bool median = !fs::exists(bg);
    s.background = median ? MedianBackground(s.dir, s.frames, in.width_px, in.height_px)
                          : ReadImage(bg.string(), in.width_px, in.height_px);
    result.cameras.push_back({s.camera.name, s.frames, median});
  }
  return sequences;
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
  const RigBudget budget = BudgetFor(study, cameras);
  if (budget.IsIdeal() || study.imaging.reconstruction != ReconstructionMethod::kFused) return;
  std::vector<std::vector<Measurement>> measured;
  std::vector<double> times;
  for (size_t k = 0; k < result.frames.size(); ++k) {
    std::vector<Measurement> ms;
    const TrackedFrame& f = result.frames[k];
    for (size_t c = 0; c < f.detections.size(); ++c) {
      ms.push_back(MeasurementFromDetection(static_cast<int>(c), f.detections[c],
                                            study.imaging.noise_model, cameras[c].intrinsics));
    }
    measured.push_back(std::move(ms));
    times.push_back(study.capture.FrameTimeS(static_cast<int>(k)));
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
  result.frames.resize(static_cast<size_t>(frames));
  ProgressCounter progress(options.progress, "track", frames);
  ParallelFor(frames, options.threads, [&](int k, int) {
    TrackedFrame& f = result.frames[static_cast<size_t>(k)];
    std::vector<Measurement> ms;
    for (size_t c = 0; c < sequences.size(); ++c) {
      const Sequence& s = sequences[c];
      Detection d;
      if (k < s.frames) {
        const Intrinsics& in = s.camera.intrinsics;
        d = detectors[c].Detect(ReadImage(FramePath(s.dir, k).string(), in.width_px, in.height_px));
      }
      f.detections.push_back(d);
      ms.push_back(MeasurementFromDetection(static_cast<int>(c), d, study.imaging.noise_model,
                                            s.camera.intrinsics));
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
  filter.SetBudget(BudgetFor(study, cameras));
  result.frames.resize(static_cast<size_t>(frames));
  out.online.resize(static_cast<size_t>(frames));
  ProgressCounter progress(options.progress, "track online", frames);
  std::vector<cv::Mat> images(sequences.size());
  for (int k = 0; k < frames; ++k) {
    const double t = study.capture.FrameTimeS(k);
    for (size_t c = 0; c < sequences.size(); ++c) {
      const Sequence& s = sequences[c];
      images[c] = k < s.frames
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
      }
      f.detections.push_back(d);
      ms.push_back(MeasurementFromDetection(static_cast<int>(c), d, study.imaging.noise_model,
                                            cameras[c].intrinsics));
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
  filter.SetBudget(BudgetFor(study, cameras));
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

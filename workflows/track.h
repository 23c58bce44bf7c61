// The track workflow: the detector and the reconstruction on image sequences recorded
// elsewhere, with the study's cameras. Layout: DIR/<camera name>/<frame index>.png from 0,
// taken at t = index / fps; the empty scene as DIR/<camera name>/background.png or, where that
// is absent, the per-pixel median of the sequence.
//
// Real time stamps: DIR/<camera name>/timestamps.csv (frame,t_s), a row per frame file, each
// camera's exposure times on one time base. With it a camera may drop frames (a frame index
// with neither file nor row), and its stamps may jitter and differ from the other cameras'.
// The frames of one index are one frame set, at the earliest of their stamps; the online
// estimator takes each camera's measurement at its own stamp. Every camera has stamps or none.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "imaging/detector.h"
#include "imaging/reconstruction.h"
#include "prediction/catch_filter.h"
#include "studies/detections_file.h"
#include "studies/study.h"
#include "workflows/progress.h"

namespace throwcam {

struct TrackOptions {
  std::filesystem::path images;
  // Use the detections' centres alone (as a box detector gives them): their sigma from the
  // noise model at the detected size, no size; a position needs two cameras.
  bool centres_only = false;
  int threads = 2;
  ProgressFn progress;
};

struct TrackedCamera {
  std::string name;
  int frames = 0;                  // its highest frame index + 1
  int dropped = 0;                 // indices below it without a frame (time-stamped recordings)
  bool median_background = false;  // no background.png: the median of the sequence
};

struct TrackedFrame {
  std::vector<Detection> detections;  // one per tracked camera
  // Per tracked camera: whether it has this frame, and its stamp (index / fps without
  // timestamps.csv; NaN where it dropped the frame).
  std::vector<bool> present;
  std::vector<double> stamps_s;
  // The frame set's time: its earliest stamp; where every camera dropped it, a frame period
  // on from the previous set's (before the first, back from the next's).
  double t_s = 0.0;
  Reconstruction reconstruction;
};

struct TrackResult {
  std::vector<TrackedCamera> cameras;
  std::vector<TrackedFrame> frames;
  int tracked_frames = 0;
  bool stamped = false;               // the recordings have timestamps.csv
  std::vector<std::string> warnings;  // study cameras without a recording
};

// InputError naming the file or folder at fault: no recordings, gaps in the frame numbers
// (without time stamps), unreadable images or images of the wrong size; a timestamps.csv whose
// frames are out of order, repeat or have no file (or a file no row), whose stamps do not
// increase or lie more than a frame period from another camera's in the same frame set, and
// recordings of which only some have stamps (at file:line:col).
TrackResult TrackRecordings(const Study& study, const TrackOptions& options);

// The real-time path (track --online): the frames in order, as a robot's tracker gets them.
// Each camera's detector looks in a window around where the online estimator expects the ball
// (its predicted outline, grown by its uncertainty and a margin), and in the whole frame
// while the estimator has no estimate or when the window misses the ball. Every frame set
// updates the estimator with the raw measurements; after each, the catch point.
struct OnlineTrackOptions {
  std::filesystem::path images;
  bool centres_only = false;  // as TrackOptions
  double window_margin_px = 12.0;  // beyond the predicted outline and 3 sigma of its place
  ProgressFn progress;
};

struct OnlineFrame {
  int window_hits = 0;      // cameras that found the ball in their window
  int whole_searches = 0;   // cameras that searched the whole frame
  bool updated = false;     // the estimator took the frame set
  double latency_ms = 0.0;  // detection, reconstruction and update, without reading the files
  std::optional<CatchEstimate> estimate;  // after the frame, once the estimator has one
};

struct OnlineTrackResult {
  TrackResult track;  // the detections and each frame's reconstruction, as TrackRecordings
  std::vector<OnlineFrame> online;
};

// Where the online estimator expects the ball at t_s, with that position's covariance: once
// per frame set, for every camera's window; empty before it has an estimate.
struct ExpectedBall {
  Vec3 position_m = Vec3::Zero();
  Mat3 covariance_m2 = Mat3::Zero();
};
std::optional<ExpectedBall> ExpectBall(const CatchFilter& filter, double t_s);

// A camera's window: the expected outline's bounding box in the image, grown by 3 sigma of its
// centre and `margin_px`; empty when the camera is not expected to see the ball.
std::optional<cv::Rect> TrackingWindow(const Camera& camera, const ExpectedBall& ball,
                                       double radius_m, double margin_px);

OnlineTrackResult TrackOnline(const Study& study, const OnlineTrackOptions& options);

// The online estimator on a recording's raw detections (a detections.csv of track): each
// frame's detections as measurements (the study's noise model), frame by frame; after each,
// the estimate (frames from the file's first, at t = frame / fps).
struct DetectionsEstimate {
  std::vector<long long> frames;
  std::vector<double> t_s;          // per frame: its time (the earliest camera's stamp, or k / fps)
  std::vector<OnlineFrame> online;  // per frame (no windows: window_hits, whole_searches 0)
};
DetectionsEstimate EstimateFromDetections(const Study& study, const DetectionsFile& detections);

}  // namespace throwcam

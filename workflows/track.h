// The track workflow: the detector and the reconstruction on image sequences recorded
// elsewhere, with the study's cameras. Layout: DIR/<camera name>/<frame index>.png from 0,
// taken at t = index / fps; the empty scene as DIR/<camera name>/background.png or, where that
// is absent, the per-pixel median of the sequence.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "imaging/detector.h"
#include "imaging/reconstruction.h"
#include "studies/study.h"
#include "workflows/progress.h"

namespace throwcam {

struct TrackOptions {
  std::filesystem::path images;
  int threads = 2;
  ProgressFn progress;
};

struct TrackedCamera {
  std::string name;
  int frames = 0;
  bool median_background = false;  // no background.png: the median of the sequence
};

struct TrackedFrame {
  std::vector<Detection> detections;  // one per tracked camera
  Reconstruction reconstruction;
};

struct TrackResult {
  std::vector<TrackedCamera> cameras;
  std::vector<TrackedFrame> frames;
  int tracked_frames = 0;
  std::vector<std::string> warnings;  // study cameras without a recording
};

// InputError naming the file or folder at fault: no recordings, gaps in the frame numbers,
// unreadable images or images of the wrong size.
TrackResult TrackRecordings(const Study& study, const TrackOptions& options);

}  // namespace throwcam

// The work a study asks for, counted before any of it is done: a study that the loader
// accepts field by field (10^7 throws, 10^5 frames) may still ask for more camera frames
// than a run can finish or its output folder can hold. Callers refuse it unless told to go on.
#pragma once

#include <string>

#include "studies/study.h"

namespace throwcam {

// Camera frames are throws x frames x cameras (a camera-less step counts one camera).
constexpr double kDefaultMaxWork = 1e8;

struct StudyWork {
  double camera_frames = 0.0;  // the larger of the two below
  double launch = 0.0;         // launch.throws x capture.frames x cameras
  double prediction = 0.0;     // (prediction.throws + the largest test set) x frames x its cameras
  std::string field;           // the field that asks for the larger: launch.throws, prediction.throws
  double throws = 0.0;         // and its factors: throws, cameras (frames are capture.frames)
  double cameras = 0.0;
};

// `observed`: whether cameras watch the throws (false: one per throw, as for simulate).
StudyWork WorkOf(const Study& study, bool observed = true);

// InputError at the field that asks for the most, naming the figure, the limit and the flag
// that lifts it (`flag` then the figure: "--max-work ", "max_work="), when the study asks for more than `max_camera_frames`.
void CheckWork(const Study& study, double max_camera_frames, const std::string& flag,
               bool observed = true);

}  // namespace throwcam

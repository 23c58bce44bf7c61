#include "studies/study_work.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "studies/study_error.h"

namespace throwcam {

namespace {

std::string Format(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

double Cameras(const Study& study, bool observed) {
  return observed ? static_cast<double>(std::max<size_t>(1, study.cameras.size())) : 1.0;
}

}  // namespace

StudyWork WorkOf(const Study& study, bool observed) {
  StudyWork w;
  const double frames = study.capture.frames;
  const double cameras = Cameras(study, observed);
  const double observing = study.prediction.cameras.empty()
                               ? cameras
                               : static_cast<double>(study.prediction.cameras.size());
  const double prediction_throws =
      static_cast<double>(study.prediction.throws) + study.prediction.TestThrows();
  w.launch = static_cast<double>(study.launch.throws) * frames * cameras;
  // The prediction dataset is made by cameras watching its throws (dataset, evaluate).
  w.prediction = observed ? prediction_throws * frames * observing : 0.0;
  w.camera_frames = std::max(w.launch, w.prediction);
  const bool launch = w.launch >= w.prediction;
  w.field = launch ? "launch.throws" : "prediction.throws";
  w.throws = launch ? study.launch.throws : prediction_throws;
  w.cameras = launch ? cameras : observing;
  return w;
}

void CheckWork(const Study& study, double max_camera_frames, const std::string& flag,
               bool observed) {
  const StudyWork w = WorkOf(study, observed);
  if (w.camera_frames <= max_camera_frames) return;
  char text[400];
  const std::string by_cameras = observed ? Format(" x %.0f cameras", w.cameras) : "";
  std::snprintf(text, sizeof(text),
                "'%s': %.0f throws x %d frames%s = %.3g %sframes, more than the limit of %.3g "
                "(%s%.0f lifts it)",
                w.field.c_str(), w.throws, study.capture.frames, by_cameras.c_str(),
                w.camera_frames, observed ? "camera " : "", max_camera_frames, flag.c_str(),
                std::ceil(w.camera_frames));
  throw InputError(study.Where(w.field), text);
}

}  // namespace throwcam

// libFuzzer target: observed positions as `predict --observed` takes them, on arbitrary bytes:
// the reader, the frames to predict, and the physics, ekf and parabola predictors on what it
// accepts. Bad input must end in an InputError (or, for a "flight" no physics can follow, a
// FlightError), never in a check failure, a crash or a hang.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "dynamics/cvode_integrator.h"
#include "prediction/catch_filter.h"
#include "prediction/physics_predictor.h"
#include "studies/observed_track_file.h"
#include "studies/study_loader.h"
#include "workflows/dataset.h"

namespace {

// The paper's scene, without cameras' plant: 17 frames at 60 fps, drag and a spin's jitter.
constexpr const char* kStudy = R"(name: fuzz
seed: 1
object: {radius_m: 0.0322, mass_kg: 0.056, drag_coefficient: 0.35, lift_coefficient: 0.2}
launch:
  position_m: [0, 0, 0]
  speed_m_s: 11.0
  azimuth_deg: 0
  inclination_deg: 8
  spin_rad_s: [0, 0, 0]
  jitter: {speed_m_s: 0.3, azimuth_deg: 2, inclination_deg: 2, drag_coefficient: 0.05,
           spin_rad_s: [10, 10, 10]}
  throws: 1
capture: {fps: 60, frames: 17, catch_plane_y_m: 2.9}
sensor: {resolution_px: [752, 480], pixel_pitch_m: 6.0e-6, focal_length_m: 6.0e-3}
cameras:
  - {name: C1, position_m: [-0.2, -0.5, 0.1], look_at_m: [0, 0, 0]}
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace throwcam;
  static const Study study = LoadStudyFromString(kStudy, "fuzz.yaml").study;
  static const FlightPrior prior = FlightPriorOf(study);
  static const PhysicsPredictor physics(prior, PhysicsOptions{});
  static const EkfPredictor ekf(prior);
  static const ParabolaPredictor parabola(prior);
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::istringstream in(bytes);
  try {
    const ObservedTrackFile o = ReadObservedTrack(in, "observed.csv", study);
    const FramesAfter after = FramesAfterObserved(o, study, study.prediction.predicted_frames);
    for (const Predictor* p : {static_cast<const Predictor*>(&physics),
                               static_cast<const Predictor*>(&ekf),
                               static_cast<const Predictor*>(&parabola)}) {
      try {
        const PredictedTrack t = p->Predict(o.track, after.t_s);
        if (t.future_m.size() != after.t_s.size()) std::abort();
      } catch (const FlightError&) {
      }
    }
  } catch (const InputError&) {
  }
  return 0;
}

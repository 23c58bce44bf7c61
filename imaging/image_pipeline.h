// The image pipeline: render the frame, detect the ball, report a Measurement. The slow,
// ground-truth sensor; AnalyticSensor (error_model.h) is its fast model.
#pragma once

#include <memory>
#include <vector>

#include "imaging/detector.h"
#include "imaging/error_model.h"
#include "imaging/measurement.h"
#include "imaging/renderer.h"

namespace throwcam {

struct PipelineMeasurement {
  Measurement measurement;
  Detection detection;
};

class ImagePipeline {
 public:
  // Per camera: the plant as it sees it (BGR 8-bit, the camera's size, and its depth where the
  // plant is 3-D), the sensor noise in DN and the seed of its noise bank. `cameras` render:
  // under a real rig, the true ones; the detector and the measurement's sigma know only the
  // believed intrinsics (`believed`, empty: the cameras' own).
  ImagePipeline(std::vector<Camera> cameras, std::vector<PlantView> views,
                const std::vector<double>& noise_sigma_dn,
                const std::vector<std::uint64_t>& noise_seeds, const RenderOptions& render,
                const DetectorOptions& detector, NoiseModel noise,
                const std::vector<Camera>& believed = {});

  // Renders camera `camera_index`'s frame of the ball over its exposure and detects it. Only
  // detections wholly inside the image are used (visible); the rest are reported, not used.
  PipelineMeasurement Measure(int camera_index, const std::vector<Vec3>& positions_world,
                              double radius_m, const std::array<int, 3>& rgb, Rng& rng,
                              const RowMotion& rows = {}) const;

  const std::vector<Camera>& cameras() const { return cameras_; }
  const Renderer& renderer(int camera_index) const {
    return *renderers_[static_cast<size_t>(camera_index)];
  }
  const BallDetector& detector(int camera_index) const {
    return *detectors_[static_cast<size_t>(camera_index)];
  }

 private:
  std::vector<Camera> cameras_;
  std::vector<Intrinsics> believed_intrinsics_;
  std::vector<std::unique_ptr<Renderer>> renderers_;
  std::vector<std::unique_ptr<BallDetector>> detectors_;
  NoiseModel noise_;
};

// Measurement from a detection: the radius less the detector's calibrated bias, sigma from
// the noise model at the detected radius.
Measurement MeasurementFromDetection(int camera_index, const Detection& d, const NoiseModel& noise,
                                     const Intrinsics& intrinsics);

}  // namespace throwcam

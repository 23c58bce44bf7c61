#include "imaging/image_pipeline.h"

#include "core/check.h"
#include "imaging/sphere_model.h"

namespace throwcam {

ImagePipeline::ImagePipeline(std::vector<Camera> cameras, std::vector<PlantView> views,
                             const std::vector<double>& noise_sigma_dn,
                             const std::vector<std::uint64_t>& noise_seeds,
                             const RenderOptions& render, const DetectorOptions& detector,
                             NoiseModel noise, const std::vector<Camera>& believed)
    : cameras_(std::move(cameras)), noise_(std::move(noise)) {
  THROWCAM_CHECK(believed.empty() || believed.size() == cameras_.size(), "believed cameras",
                 believed.size(), "of", cameras_.size());
  for (size_t i = 0; i < cameras_.size(); ++i) {
    believed_intrinsics_.push_back(believed.empty() ? cameras_[i].intrinsics
                                                    : believed[i].intrinsics);
  }
  THROWCAM_CHECK(views.size() == cameras_.size() &&
                     noise_sigma_dn.size() == cameras_.size() &&
                     noise_seeds.size() == cameras_.size(),
                 "one background and noise level per camera:", cameras_.size(), "cameras,",
                 views.size(), "views");
  for (size_t i = 0; i < cameras_.size(); ++i) {
    renderers_.push_back(std::make_unique<Renderer>(cameras_[i], views[i], render,
                                                    noise_sigma_dn[i], noise_seeds[i]));
    detectors_.push_back(
        std::make_unique<BallDetector>(views[i].image, detector, believed_intrinsics_[i]));
  }
}

Measurement MeasurementFromDetection(int camera_index, const Detection& d,
                                     const NoiseModel& noise, const Intrinsics& intrinsics) {
  Measurement m;
  m.camera = camera_index;
  m.touches_border = d.status == DetectionStatus::kTouchesBorder;
  m.visible = d.status == DetectionStatus::kFound;
  m.center_px = d.center_px;
  m.radius_px = d.radius_px - noise.BiasRadiusPx(d.radius_px);
  // Far off a fisheye's axis: noisier than the table, and beyond the trusted angle not used.
  const double off_axis = m.visible ? OffAxisDegOfPixel(intrinsics, d.center_px) : 0.0;
  if (off_axis > noise.max_off_axis_deg) m.visible = false;
  const double factor = noise.OffAxisFactor(off_axis);
  if (!d.has_radius) {
    // A centre alone: its sigma as the detector gave it (a pixel without), no size.
    m.centre_only = true;
    m.radius_px = 1.0;
    m.sigma_center_px = d.sigma_center_px > 0 ? d.sigma_center_px : 1.0;
    m.sigma_radius_px = kCentreOnlySigmaRadiusPx;
    return m;
  }
  m.sigma_center_px = factor * noise.SigmaCenterPx(d.radius_px);
  m.sigma_radius_px = factor * noise.SigmaRadiusPx(d.radius_px);
  return m;
}

PipelineMeasurement ImagePipeline::Measure(int camera_index,
                                           const std::vector<Vec3>& positions_world,
                                           double radius_m, const std::array<int, 3>& rgb,
                                           Rng& rng, const RowMotion& rows) const {
  const auto i = static_cast<size_t>(camera_index);
  const cv::Mat frame = renderers_[i]->Render(positions_world, radius_m, rgb, rng, rows);
  PipelineMeasurement out;
  out.detection = detectors_[i]->Detect(frame);
  out.measurement =
      MeasurementFromDetection(camera_index, out.detection, noise_, believed_intrinsics_[i]);
  return out;
}

}  // namespace throwcam

// Sensor intrinsics: the pinhole camera matrix and OpenCV's 5-term lens distortion.
// Pixel (0, 0) is the centre of the top-left pixel; an ideal sensor has f_px = focal / pitch
// and its principal point at ((W - 1) / 2, (H - 1) / 2).
#pragma once

#include <array>

#include "core/params.h"
#include "core/types.h"

namespace throwcam {

// The study's `sensor` section: a physical sensor and lens.
struct SensorOptions {
  std::array<int, 2> resolution_px = {752, 480};  // IDS UI-1220RE-M-GL
  double pixel_pitch_m = 6.0e-6;
  double focal_length_m = 6.0e-3;
  double noise_sigma_dn = 2.0;  // Gaussian sensor noise in 8-bit grey levels

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("resolution_px", resolution_px, Spec().Required().InRange(1, 100000), "width, height");
    a.Field("pixel_pitch_m", pixel_pitch_m, Spec().Required().Positive(), "pixel pitch");
    a.Field("focal_length_m", focal_length_m, Spec().Required().Positive(), "focal length");
    a.Field("noise_sigma_dn", noise_sigma_dn, Spec().NonNegative(),
            "sensor noise in 8-bit grey levels");
  }
};

struct Intrinsics {
  int width_px = 752;
  int height_px = 480;
  double fx_px = 1000.0;
  double fy_px = 1000.0;
  double cx_px = 375.5;
  double cy_px = 239.5;
  // OpenCV order: k1, k2, p1, p2, k3.
  std::array<double, 5> distortion = {0, 0, 0, 0, 0};

  static Intrinsics Ideal(const SensorOptions& sensor);

  Mat3 K() const;
  bool HasDistortion() const;
  double HorizontalFovRad() const;

  // Normalised image coordinates (x/z, y/z) -> distorted normalised coordinates.
  Vec2 Distort(const Vec2& xy) const;
  // d Distort / d xy, analytic.
  Mat2 DistortJacobian(const Vec2& xy) const;
  // Inverse of Distort (as cv::undistortPoints), by Newton's method.
  Vec2 Undistort(const Vec2& xy_distorted) const;
  // Normalised (undistorted) coordinates <-> pixels.
  Vec2 PixelFromNormalized(const Vec2& xy) const;
  Vec2 NormalizedFromPixel(const Vec2& uv) const;

  // Inside the sensor, pixel edges included: [-0.5, W - 0.5] x [-0.5, H - 0.5].
  bool Contains(const Vec2& uv) const {
    return uv.x() >= -0.5 && uv.y() >= -0.5 && uv.x() <= width_px - 0.5 &&
           uv.y() <= height_px - 0.5;
  }
};

}  // namespace throwcam

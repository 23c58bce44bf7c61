// Sensor intrinsics: the camera matrix and the lens: OpenCV's radial-tangential distortion (5
// terms, or 8 with the rational model: ROS's plumb_bob and rational_polynomial), or the
// equidistant fisheye model of cv::fisheye (ROS's equidistant, Kalibr's pinhole-equidistant).
// Pixel (0, 0) is the centre of the top-left pixel; an ideal sensor has f_px = focal / pitch
// and its principal point at ((W - 1) / 2, (H - 1) / 2).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/enum_names.h"
#include "core/params.h"
#include "core/types.h"

namespace throwcam {

enum class LensModel { kRadialTangential, kEquidistant };
template <>
struct EnumNames<LensModel> {
  static constexpr std::array<std::pair<LensModel, std::string_view>, 2> kNames = {
      {{LensModel::kRadialTangential, "radtan"}, {LensModel::kEquidistant, "equidistant"}}};
};

// The study's `sensor` section: a physical sensor and lens.
struct SensorOptions {
  std::array<int, 2> resolution_px = {752, 480};  // IDS UI-1220RE-M-GL
  double pixel_pitch_m = 6.0e-6;
  double focal_length_m = 6.0e-3;
  double noise_sigma_dn = 2.0;  // Gaussian sensor noise in 8-bit grey levels
  // The lens (empty: a pinhole, radtan without distortion), or an ideal equidistant fisheye
  // (r = f theta): a 180-degree lens has f = image-circle radius / (pi / 2).
  std::optional<LensModel> lens;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("resolution_px", resolution_px, Spec().Required().InRange(1, 100000), "width, height");
    a.Field("pixel_pitch_m", pixel_pitch_m, Spec().Required().Positive(), "pixel pitch");
    a.Field("focal_length_m", focal_length_m, Spec().Required().Positive(), "focal length");
    a.Field("noise_sigma_dn", noise_sigma_dn, Spec().NonNegative(),
            "sensor noise in 8-bit grey levels");
    a.Field("lens", lens, Spec(),
            "radtan (a pinhole lens, the default) or equidistant (an ideal fisheye, r = f theta)");
  }
};

struct Intrinsics {
  int width_px = 752;
  int height_px = 480;
  double fx_px = 1000.0;
  double fy_px = 1000.0;
  double cx_px = 375.5;
  double cy_px = 239.5;
  LensModel model = LensModel::kRadialTangential;
  // radtan, OpenCV's order: k1, k2, p1, p2, k3, k4, k5, k6 (k4-k6: the rational model's
  // denominator). equidistant, cv::fisheye's: k1, k2, k3, k4 (the rest 0).
  std::array<double, 8> distortion = {0, 0, 0, 0, 0, 0, 0, 0};

  static Intrinsics Ideal(const SensorOptions& sensor);

  Mat3 K() const;
  bool HasDistortion() const;
  double HorizontalFovRad() const;

  // Normalised image coordinates (x/z, y/z) -> distorted normalised coordinates; for the
  // equidistant model (theta_d / r) (x, y), theta = atan r, as cv::fisheye::distortPoints.
  Vec2 Distort(const Vec2& xy) const;
  // d Distort / d xy, analytic.
  Mat2 DistortJacobian(const Vec2& xy) const;
  // How much the distortion magnifies lengths about xy: sqrt |det DistortJacobian| (1 without).
  double LocalScale(const Vec2& xy) const;
  // Inverse of Distort (as cv::undistortPoints, cv::fisheye::undistortPoints), by Newton's
  // method. A fisheye point beyond 90 degrees from the axis has no such coordinates: it comes
  // back at the largest finite ones along its direction.
  Vec2 Undistort(const Vec2& xy_distorted) const;
  // The same from a nearby solution (a neighbouring pixel's): the same result to rounding, in
  // fewer steps.
  // `residual`: |Distort(result) - xy_distorted| (0 without distortion).
  Vec2 Undistort(const Vec2& xy_distorted, const Vec2& start, double* residual = nullptr) const;
  // NormalizedFromPixel of every pixel centre (u, v), row by row (width x height, x then y),
  // each solved from its neighbours' solutions extrapolated (from the distorted point itself
  // where that does not converge): a renderer's rays in a fraction of the time of one
  // Undistort per pixel.
  std::vector<Vec2> NormalizedGrid() const;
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

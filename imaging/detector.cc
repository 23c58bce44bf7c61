#include "imaging/detector.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <tuple>
#include <vector>

#include "core/check.h"
#include "imaging/binary_median.h"
#include "imaging/blobs.h"
#include "imaging/colour_contrast.h"
#include "imaging/foreground.h"
#include "imaging/pixel_coverage.h"

namespace throwcam {

const char* ToString(DetectionStatus s) {
  switch (s) {
    case DetectionStatus::kFound:
      return "found";
    case DetectionStatus::kTouchesBorder:
      return "touches_border";
    case DetectionStatus::kAmbiguous:
      return "ambiguous";
    case DetectionStatus::kLowContrast:
      return "low_contrast";
    case DetectionStatus::kOccluded:
      return "occluded";
    case DetectionStatus::kNotFound:
      return "not_found";
  }
  return "unknown";
}

BallDetector::BallDetector(cv::Mat background, DetectorOptions options,
                           std::optional<Intrinsics> intrinsics)
    : background_(std::move(background)),
      options_(std::move(options)),
      intrinsics_(std::move(intrinsics)) {
  THROWCAM_CHECK(background_.type() == CV_8UC3 && !background_.empty(),
                 "background must be a BGR 8-bit image");
  THROWCAM_CHECK(options_.median_kernel_px % 2 == 1, "median_kernel_px must be odd, got",
                 options_.median_kernel_px);
  cv::cvtColor(background_, background_hsv_, cv::COLOR_BGR2HSV);
}

cv::Mat BallDetector::ChangeMask(const cv::Mat& whole, const cv::Rect& region,
                                 cv::Rect* changed) const {
  const int t = static_cast<int>(std::lround(options_.change_threshold_dn));
  if (options_.method == DetectorMethod::kPaper) {
    const cv::Mat frame = whole(region);
    cv::Mat mask(frame.size(), CV_8U);
    cv::Mat hsv;
    cv::cvtColor(frame, hsv, cv::COLOR_BGR2HSV);
    for (int y = 0; y < frame.rows; ++y) {
      const auto* a = hsv.ptr<cv::Vec3b>(y);
      const auto* b = background_hsv_.ptr<cv::Vec3b>(y + region.y) + region.x;
      auto* m = mask.ptr<uchar>(y);
      for (int x = 0; x < frame.cols; ++x) {
        int dh = std::abs(a[x][0] - b[x][0]);
        dh = std::min(dh, 180 - dh);  // hue is an angle (0-179 in OpenCV)
        const bool saturated = std::max(a[x][1], b[x][1]) > 40;
        const bool differs = (saturated && dh > t / 2) || std::abs(a[x][1] - b[x][1]) > t ||
                             std::abs(a[x][2] - b[x][2]) > t;
        m[x] = differs ? 255 : 0;
      }
    }
    *changed = cv::boundingRect(mask);
    return mask;
  }
  // Changed where any channel differs from the background by more than the threshold.
  return ChangedPixels(whole, background_, region, t, changed);
}

Detection BallDetector::Detect(const cv::Mat& frame) const {
  return Detect(frame, cv::Rect(0, 0, frame.cols, frame.rows));
}

Detection BallDetector::Detect(const cv::Mat& frame, const cv::Rect& wanted) const {
  THROWCAM_CHECK(frame.type() == CV_8UC3 && frame.size() == background_.size(),
                 "frame must be BGR 8-bit of", background_.cols, "x", background_.rows, "got",
                 frame.cols, "x", frame.rows);
  Detection d;
  const cv::Rect full(0, 0, frame.cols, frame.rows);
  const cv::Rect region = wanted & full;
  if (region.area() == 0) return d;
  cv::Rect changed_in_region;
  const cv::Mat changed = ChangeMask(frame, region, &changed_in_region);
  // The median filter and the blob analysis only where something changed: the same result as
  // over the whole frame, since both leave unchanged (zero) regions zero.
  const int pad = options_.median_kernel_px + 2;
  if (changed_in_region.area() == 0) return d;
  const cv::Rect changed_box = changed_in_region + region.tl();
  const cv::Rect area_of_interest =
      cv::Rect(changed_box.x - pad, changed_box.y - pad, changed_box.width + 2 * pad,
               changed_box.height + 2 * pad) &
      region;
  cv::Mat mask;
  if (options_.median_kernel_px >= 3) {
    mask = BinaryMedian(changed(area_of_interest - region.tl()), options_.median_kernel_px);
  } else {
    mask = changed(area_of_interest - region.tl()).clone();
  }
  // The blobs where the median left anything (noise it removed may have spread the changed
  // pixels over the whole region). The paper's Hough reads the labels about its blob.
  const cv::Rect kept = cv::boundingRect(mask);
  if (kept.area() == 0) return d;
  const cv::Point offset = area_of_interest.tl() + kept.tl();
  cv::Mat labels;
  std::vector<Blob> all;
  if (options_.method == DetectorMethod::kPaper) {
    cv::Mat kept_labels;
    all = ConnectedBlobs(mask(kept), &kept_labels);
    labels = cv::Mat::zeros(mask.size(), CV_32S);
    kept_labels.copyTo(labels(kept));
  } else {
    all = ConnectedBlobs(mask(kept));
  }
  std::vector<const Blob*> blobs;
  for (const Blob& b : all) {
    const double radius = 0.5 * std::max(b.box.width, b.box.height);
    if (b.area >= options_.min_area_px && radius <= options_.max_radius_px * 1.2) {
      blobs.push_back(&b);
    }
  }
  d.blobs = static_cast<int>(blobs.size());
  if (blobs.empty()) return d;
  std::sort(blobs.begin(), blobs.end(), [](const Blob* a, const Blob* b) {
    return a->area > b->area || (a->area == b->area && a->label < b->label);
  });
  const Blob& best = *blobs[0];
  const int area = best.area;
  int comparable = 0;
  for (const Blob* b : blobs) comparable += b->area * 2 >= area ? 1 : 0;

  const cv::Rect box = best.box + offset;
  const bool border = box.x == 0 || box.y == 0 || box.x + box.width == frame.cols ||
                      box.y + box.height == frame.rows;
  // Cut by the region's edge inside the image: the ball is not wholly in the window.
  if (region != full && !border &&
      (box.x == region.x || box.y == region.y || box.x + box.width == region.x + region.width ||
       box.y + box.height == region.y + region.height)) {
    return Detection{};
  }
  const double size = 0.5 * std::max(box.width, box.height);

  // The paper's circular Hough transform on the blob's neighbourhood (the whole-frame answer
  // is the same, the ROI only saves time). The refined detector starts from the blob itself.
  const int margin = std::max(4, static_cast<int>(size));
  const cv::Rect roi =
      cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
      area_of_interest;
  d.hough_center_px = best.centroid + Vec2(offset.x, offset.y);
  d.hough_radius_px = std::sqrt(area / kPi);
  if (size >= 3.0 && options_.method == DetectorMethod::kPaper) {
    cv::Mat blob = (labels(roi - area_of_interest.tl()) == best.label);
    cv::GaussianBlur(blob, blob, cv::Size(5, 5), 1.0);
    std::vector<cv::Vec3f> circles;
    cv::HoughCircles(blob, circles, cv::HOUGH_GRADIENT, 1.0, 4.0 * size, 100.0,
                     std::max(4.0, 0.4 * size), std::max(1, static_cast<int>(0.5 * size)),
                     static_cast<int>(std::ceil(1.5 * size)) + 2);
    if (!circles.empty()) {
      d.hough_center_px = Vec2(double{circles[0][0]} + roi.x, double{circles[0][1]} + roi.y);
      d.hough_radius_px = circles[0][2];
    }
  }
  d.center_px = d.hough_center_px;
  d.radius_px = d.hough_radius_px;
  d.status = comparable > 1 ? DetectionStatus::kAmbiguous
             : border       ? DetectionStatus::kTouchesBorder
                            : DetectionStatus::kFound;
  if (options_.method == DetectorMethod::kRefined) Refine(frame, d);
  if (d.radius_px < options_.min_radius_px * 0.5 || d.radius_px > options_.max_radius_px) {
    d.status = DetectionStatus::kNotFound;
  }
  return d;
}

namespace {

// Bilinear sample of a single-channel float image; false outside it.
// `ensure(x, y)` is called for each of the four pixels read before they are read.
template <class Ensure>
bool Sample(const cv::Mat& image, double x, double y, Ensure ensure, double* value) {
  if (x < 0 || y < 0 || x > image.cols - 1 || y > image.rows - 1) return false;
  const int x0 = std::min(static_cast<int>(x), image.cols - 2);
  const int y0 = std::min(static_cast<int>(y), image.rows - 2);
  ensure(x0, y0);
  ensure(x0 + 1, y0);
  ensure(x0, y0 + 1);
  ensure(x0 + 1, y0 + 1);
  const double fx = x - x0;
  const double fy = y - y0;
  const float* r0 = image.ptr<float>(y0);
  const float* r1 = image.ptr<float>(y0 + 1);
  *value =
      (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
  return true;
}

}  // namespace

namespace {

// The pixels within `half` of `centre` along both axes (and a pixel more).
cv::Rect SquareAbout(const Vec2& centre, double half) {
  const int x0 = static_cast<int>(std::floor(centre.x() - half)) - 1;
  const int y0 = static_cast<int>(std::floor(centre.y() - half)) - 1;
  const int side = static_cast<int>(std::ceil(2.0 * half)) + 3;
  return cv::Rect(x0, y0, side, side);
}

// A brightness-only pixel's weight in the coverage fit, against its statistical precision: its
// level (the ball's local shading) is estimated, not known, so colour contrast is preferred
// where the outline has both.
constexpr double kBrightnessWeight = 0.1;

// The ball's shading, relative to its mean colour F, modelled as a sphere's: linear in its
// surface normal (ambient plus Lambert, on the lit side), fitted to the pixels well inside the
// outline. Where ball and background are parallel in RGB (a grey ball over a grey plant), a
// pixel cannot tell coverage from shading; carried out to its normal, this tells them apart.
struct BallShading {
  Eigen::Vector4d coefficients = Eigen::Vector4d(1, 0, 0, 0);  // t(n) = a + b . n
  Vec2 centre = Vec2::Zero();
  double radius = 1.0;

  // The sphere's normal seen at pixel p (camera frame, toward the camera). Near the outline, at
  // the middle of the sliver an edge pixel covers (a third of a pixel inside it): the normal
  // turns fast there, and the pixel's shade is that sliver's.
  Vec3 Normal(const Vec2& p) const {
    const Vec2 q = p - centre;
    const double rho = std::min(q.norm(), std::max(0.0, radius - 0.35));
    const Vec2 u = q.norm() > 0 ? Vec2(q * (rho / q.norm() / radius)) : Vec2(0.0, 0.0);
    return Vec3(u.x(), u.y(), -std::sqrt(std::max(0.0, 1.0 - u.squaredNorm())));
  }
  double At(const Vec2& p) const {
    const Vec3 n = Normal(p);
    const Eigen::Vector4d& s = coefficients;
    return std::max(0.0, s(0) + s(1) * n.x() + s(2) * n.y() + s(3) * n.z());
  }
};

std::optional<BallShading> FitShading(const cv::Mat& frame, const cv::Rect& window,
                                      const Vec3& ball, const Vec2& c0, double r0) {
  if (r0 < 3.0) return std::nullopt;
  BallShading shading;
  shading.centre = c0;
  shading.radius = r0;
  Eigen::Matrix4d normal_eq = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  const double ff = ball.squaredNorm();
  const cv::Rect inner = SquareAbout(c0, 0.8 * r0) & window;
  for (int y = inner.y; y < inner.y + inner.height; ++y) {
    const auto* f = frame.ptr<cv::Vec3b>(y);
    for (int x = inner.x; x < inner.x + inner.width; ++x) {
      const Vec2 p(x, y);
      if ((p - c0).norm() > 0.8 * r0) continue;
      const Vec3 n = shading.Normal(p);
      const Eigen::Vector4d row(1.0, n.x(), n.y(), n.z());
      normal_eq += row * row.transpose();
      rhs += Vec3(f[x][0], f[x][1], f[x][2]).dot(ball) / ff * row;
    }
  }
  if (normal_eq(0, 0) < 12) return std::nullopt;
  shading.coefficients = normal_eq.ldlt().solve(rhs);
  if (!shading.coefficients.allFinite()) return std::nullopt;
  return shading;
}

// Maps image points to a frame in which the sphere's outline near `centre` is a circle:
// ideal (undistorted) pixels, then a shrink by sqrt(q) along the radial direction and a
// stretch by sqrt(q) across it, q = a / b = 1 / cos(theta). Radii in that frame equal
// sqrt(a b) in ideal pixels (times radius_scale for the camera's pixels).
struct OutlineFrame {
  const std::optional<Intrinsics>* intrinsics = nullptr;
  bool distorted = false;  // the camera's lens distorts: ideal and camera pixels differ
  Vec2 pivot = Vec2::Zero();
  Mat2 to_circle = Mat2::Identity();
  Mat2 from_circle = Mat2::Identity();
  double radius_scale = 1.0;

  Vec2 Ideal(const Vec2& p) const {
    if (!distorted) return p;
    const Intrinsics& in = **intrinsics;
    const Vec2 xy = in.NormalizedFromPixel(p);
    return Vec2(in.fx_px * xy.x() + in.cx_px, in.fy_px * xy.y() + in.cy_px);
  }
  Vec2 ToCircle(const Vec2& p) const { return pivot + to_circle * (Ideal(p) - pivot); }
  Vec2 FromIdeal(const Vec2& ideal) const {
    if (!distorted) return ideal;
    const Intrinsics& in = **intrinsics;
    return in.PixelFromNormalized(
        Vec2((ideal.x() - in.cx_px) / in.fx_px, (ideal.y() - in.cy_px) / in.fy_px));
  }
  Vec2 FromCircle(const Vec2& p) const { return FromIdeal(pivot + from_circle * (p - pivot)); }
  // d Ideal / d pixel at p (the identity for a lens without distortion).
  Mat2 IdealJacobian(const Vec2& p) const {
    if (!distorted) return Mat2::Identity();
    Mat2 j;
    j.col(0) = Ideal(p + Vec2(0.5, 0)) - Ideal(p - Vec2(0.5, 0));
    j.col(1) = Ideal(p + Vec2(0, 0.5)) - Ideal(p - Vec2(0, 0.5));
    return j;
  }
};

// The columns of row `y` of `box` (window coordinates; pixel (x, y) of the window is the image's
// (x, y) + origin) whose pixels may lie in the band r_in <= |T (p - c)| <= r_out: up to two
// spans [from, to), a superset by a pixel either side, so that loops over a band about an
// outline need not visit its inside. Without distortion only (T maps pixels linearly).
struct BandRow {
  std::array<std::pair<int, int>, 2> spans;
  int count = 0;
};
BandRow BandColumns(const Mat2& T, const Vec2& c, double r_in, double r_out, const cv::Rect& box,
                    const cv::Point& origin, int y) {
  const Mat2 M = T.transpose() * T;
  const double dy = origin.y + y - c.y();
  // Roots in dx of M00 dx^2 + 2 M01 dy dx + M11 dy^2 = r^2, about dx = -M01 dy / M00.
  const double mid = -M(0, 1) * dy / M(0, 0);
  auto half_width = [&](double r) {
    const double disc = (M(0, 1) * dy) * (M(0, 1) * dy) - M(0, 0) * (M(1, 1) * dy * dy - r * r);
    return disc > 0 ? std::sqrt(disc) / M(0, 0) : -1.0;
  };
  BandRow row;
  const double outer = half_width(r_out);
  if (outer < 0) return row;
  const double x0 = c.x() + mid - origin.x;
  const int lo = std::max(box.x, static_cast<int>(std::floor(x0 - outer)) - 1);
  const int hi = std::min(box.x + box.width, static_cast<int>(std::ceil(x0 + outer)) + 2);
  const double inner = r_in > 0 ? half_width(r_in) : -1.0;
  const int in_lo = inner > 0 ? static_cast<int>(std::ceil(x0 - inner)) + 1 : hi;
  const int in_hi = inner > 0 ? static_cast<int>(std::floor(x0 + inner)) - 1 : hi;
  if (in_hi <= in_lo) {
    if (lo < hi) row.spans[static_cast<size_t>(row.count++)] = {lo, hi};
    return row;
  }
  if (lo < std::min(in_lo, hi))
    row.spans[static_cast<size_t>(row.count++)] = {lo, std::min(in_lo, hi)};
  if (std::max(in_hi + 1, lo) < hi)
    row.spans[static_cast<size_t>(row.count++)] = {std::max(in_hi + 1, lo), hi};
  return row;
}

// The window's pixels whose ideal points may lie within `reach` (in the circle frame) of the
// ideal point `ideal_centre`: a box about it, in the window's own coordinates. A bound only,
// so that loops over the pixels near an outline need not visit the whole window.
cv::Rect PixelsWithin(const OutlineFrame& f, const Vec2& ideal_centre, double reach,
                      const cv::Rect& window) {
  const Vec2 c = f.FromIdeal(ideal_centre);
  // |x - c| <= |from_circle| reach in ideal pixels; a distorting lens scales that locally.
  const double scale = f.distorted ? 1.2 * f.IdealJacobian(c).inverse().norm() : 1.0;
  const double half = reach * f.from_circle.norm() * scale + 2.0;
  if (!(half < 1e6)) return cv::Rect(0, 0, window.width, window.height);
  const cv::Rect box(
      static_cast<int>(std::floor(c.x() - half)), static_cast<int>(std::floor(c.y() - half)),
      static_cast<int>(std::ceil(2.0 * half)) + 2, static_cast<int>(std::ceil(2.0 * half)) + 2);
  return (box & window) - window.tl();
}

// Fits the outline model to the measured coverage of the pixels near the edge: the ellipse
// {x : |T (x - m)| <= rho} in ideal pixels, T the stretch the camera fixes (OutlineFrame),
// centre m and size rho free, each pixel predicted as the exact area share of it inside
// (pixel_coverage.h). Weighted Gauss-Newton, the weights the pixels' coverage precision, cut
// down for residuals far above the noise (what the background model misses). Free of the
// edge-crossing method's dependence on where the outline falls on the pixel grid.
// `ensure(x, y)` makes window pixel (x, y) of `coverage` and `precision` ready to read.
template <class Ensure>
bool FitCoverage(const cv::Mat& coverage, const cv::Mat& precision, const cv::Rect& window,
                 const OutlineFrame& frame, Ensure ensure, Vec2* m, double* rho) {
  const Mat2 T = frame.to_circle;
  constexpr double kMoves = 0.5;  // the outline may move this far before the pixels are gathered
  constexpr double kHuber = 0.1;  // residuals in coverage beyond this are down-weighted
  constexpr double kConverged = 0.02;  // px: a step below this ends the fit (below)
  struct Pixel {
    Vec2 ideal;
    Mat2 shape;    // the pixel's offsets to the circle frame: T J
    double reach;  // how far its corners lie from its centre there
    double coverage;
    double precision;
  };
  // The pixels near the outline, gathered again whenever it has moved by more than kMoves.
  std::vector<Pixel> pixels;
  Vec2 gathered_m = *m;
  double gathered_rho = *rho;
  auto gather = [&]() {
    pixels.clear();
    gathered_m = *m;
    gathered_rho = *rho;
    // Pixel reaches are below 2 in the circle frame for any stretch a camera gives.
    const cv::Rect near = PixelsWithin(frame, *m, *rho + 2.0 + kMoves, window);
    // Without distortion every pixel has the same shape and reach: a pixel is kept when its
    // distance to the outline's centre lies in a band, told by squared distances alone.
    auto reach_of = [](const Mat2& shape) {
      return std::max((shape * Vec2(0.5, 0.5)).norm(), (shape * Vec2(0.5, -0.5)).norm());
    };
    const double plain_reach = reach_of(T);
    const double band_in = std::max(0.0, *rho - plain_reach - kMoves);
    const double band_out = *rho + plain_reach + kMoves;
    const double band_in2 = band_in * band_in;
    const double band_out2 = band_out * band_out;
    for (int y = near.y; y < near.y + near.height; ++y) {
      const auto* c = coverage.ptr<float>(y);
      const auto* w = precision.ptr<float>(y);
      BandRow columns;
      if (frame.distorted) {
        columns.spans[0] = {near.x, near.x + near.width};
        columns.count = 1;
      } else {
        columns = BandColumns(T, *m, band_in, band_out, near, window.tl(), y);
      }
      for (int span = 0; span < columns.count; ++span)
        for (int x = columns.spans[static_cast<size_t>(span)].first;
             x < columns.spans[static_cast<size_t>(span)].second; ++x) {
          const Vec2 pixel(window.x + x, window.y + y);
          if (!frame.distorted) {
            const double d2 = (T * (pixel - *m)).squaredNorm();
            if (d2 < band_in2 || d2 > band_out2) continue;
            ensure(x, y);
            if (w[x] <= 0.0F) continue;
            pixels.push_back({pixel, T, plain_reach, c[x], w[x]});
            continue;
          }
          ensure(x, y);
          if (w[x] <= 0.0F) continue;
          const Vec2 ideal = frame.Ideal(pixel);
          const Mat2 shape = T * frame.IdealJacobian(pixel);
          const double reach = reach_of(shape);
          if (std::abs((T * (ideal - *m)).norm() - *rho) > reach + kMoves) continue;
          pixels.push_back({ideal, shape, reach, c[x], w[x]});
        }
    }
  };
  gather();
  for (int iteration = 0; iteration < 16; ++iteration) {
    if ((*m - gathered_m).norm() + std::abs(*rho - gathered_rho) > kMoves) gather();
    Mat3 normal = Mat3::Zero();
    Vec3 rhs = Vec3::Zero();
    for (const Pixel& p : pixels) {
      const Vec2 q = T * (p.ideal - *m);
      const double distance = q.norm() - *rho;
      double model = distance < 0 ? 1.0 : 0.0;
      Vec3 gradient = Vec3::Zero();
      if (std::abs(distance) < p.reach) {
        Vec3 g;  // d model / d (the disc's centre in the circle frame, rho)
        model = AffinePixelDiscCoverage(q, p.shape, *rho, &g);
        // m moves the disc's centre by T dm against the pixel.
        gradient.head<2>() = T.transpose() * g.head<2>();
        gradient.z() = g.z();
      }
      const double residual = p.coverage - model;
      double weight = p.precision;
      if (std::abs(residual) > kHuber) weight *= kHuber / std::abs(residual);
      normal += weight * gradient * gradient.transpose();
      rhs += weight * residual * gradient;
    }
    // Too little of the outline to fix all three (e.g. most of it over the ball's own hue).
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(normal);
    if (!(eigen.eigenvalues()(0) > 1e-6 * eigen.eigenvalues()(2)) ||
        !(eigen.eigenvalues()(2) > 0.0)) {
      return false;
    }
    const Vec3 step = normal.ldlt().solve(rhs);
    if (!step.allFinite()) return false;
    *m += step.head<2>();
    *rho += step.z();
    // Gauss-Newton converges quadratically here: after a step of s px the next is about
    // 2 s^2 (measured: 0.0005 px after 0.015 px), so after a step below kConverged the answer
    // is within a thousandth of a pixel, a twentieth of the noise's share at the least.
    if (step.norm() < kConverged) return *rho > 0;
  }
  return *rho > 0;
}

OutlineFrame MakeOutlineFrame(const std::optional<Intrinsics>& intrinsics, const Vec2& centre) {
  OutlineFrame f;
  f.intrinsics = &intrinsics;
  f.distorted = intrinsics && intrinsics->HasDistortion();
  f.pivot = f.Ideal(centre);
  if (!intrinsics) return f;  // no camera model: the outline is taken as a circle
  const Intrinsics& in = *intrinsics;
  const Vec2 xy((f.pivot.x() - in.cx_px) / in.fx_px, (f.pivot.y() - in.cy_px) / in.fy_px);
  const double tan_theta = xy.norm();
  if (tan_theta < 1e-9) return f;
  const double q = std::sqrt(1.0 + tan_theta * tan_theta);  // 1 / cos(theta)
  // Radial direction in pixels (fx, fy may differ slightly).
  const Vec2 radial = Vec2(xy.x() * in.fx_px, xy.y() * in.fy_px).normalized();
  Mat2 rot;
  rot << radial.x(), radial.y(), -radial.y(), radial.x();  // rows: radial, tangential
  const Vec2 scale(1.0 / std::sqrt(q), std::sqrt(q));
  f.to_circle = rot.transpose() * scale.asDiagonal() * rot;
  f.from_circle = rot.transpose() * scale.cwiseInverse().asDiagonal() * rot;
  // A distorted lens magnifies locally: the camera's pixels see sqrt(det J) times the ideal.
  if (f.distorted) {
    f.radius_scale = std::sqrt(std::abs(in.DistortJacobian(xy).determinant()));
  }
  return f;
}

bool CircleThrough(const Vec2& a, const Vec2& b, const Vec2& c, Vec2* centre, double* radius) {
  const Vec2 ab = b - a;
  const Vec2 ac = c - a;
  const double det = 2.0 * (ab.x() * ac.y() - ab.y() * ac.x());
  if (std::abs(det) < 1e-9) return false;
  const double ab2 = ab.squaredNorm();
  const double ac2 = ac.squaredNorm();
  const Vec2 offset((ac.y() * ab2 - ab.y() * ac2) / det, (ab.x() * ac2 - ac.x() * ab2) / det);
  *centre = a + offset;
  *radius = offset.norm();
  return true;
}

// Geometric least-squares circle (Gauss-Newton from the given start).
bool FitCircle(const std::vector<Vec2>& points, Vec2* centre, double* radius) {
  Vec3 p(centre->x(), centre->y(), *radius);
  for (int iter = 0; iter < 20; ++iter) {
    Mat3 jtj = Mat3::Zero();
    Vec3 jtr = Vec3::Zero();
    for (const Vec2& q : points) {
      const Vec2 d = q - p.head<2>();
      const double dist = d.norm();
      if (dist < 1e-9) continue;
      const Vec3 j(-d.x() / dist, -d.y() / dist, -1.0);  // d(dist - r) / d(cx, cy, r)
      jtj += j * j.transpose();
      jtr += j * (dist - p.z());
    }
    if (std::abs(jtj.determinant()) < 1e-12) return false;
    const Vec3 step = -jtj.ldlt().solve(jtr);
    p += step;
    if (step.norm() < 1e-10) break;
  }
  *centre = p.head<2>();
  *radius = p.z();
  return std::isfinite(*radius) && *radius > 0;
}

// RANSAC over deterministic triples spread around the outline, then least squares on the
// inliers of the best hypothesis: edge points displaced by clutter do not pull the circle.
bool RobustCircle(const std::vector<Vec2>& points, Vec2* centre, double* radius) {
  const size_t n = points.size();
  size_t best_inliers = 0;
  Vec2 best_c = Vec2::Zero();
  double best_r = 0;
  // The triple from i + n / 3 is (nearly, exactly where n is a multiple of 3) the one from i
  // again: the first third of the starts give every hypothesis.
  const size_t hypotheses = (n + 2) / 3;
  for (size_t i = 0; i < hypotheses; ++i) {
    Vec2 c;
    double r = 0;
    if (!CircleThrough(points[i], points[(i + n / 3) % n], points[(i + 2 * n / 3) % n], &c, &r)) {
      continue;
    }
    const double tolerance = 0.3 + 0.01 * r;
    size_t inliers = 0;
    for (const Vec2& q : points) inliers += std::abs((q - c).norm() - r) < tolerance ? 1 : 0;
    if (inliers > best_inliers) {
      best_inliers = inliers;
      best_c = c;
      best_r = r;
    }
  }
  if (best_inliers < std::max<size_t>(6, n / 3)) return false;
  std::vector<Vec2> inliers;
  const double tolerance = 0.3 + 0.01 * best_r;
  for (const Vec2& q : points) {
    if (std::abs((q - best_c).norm() - best_r) < tolerance) inliers.push_back(q);
  }
  *centre = best_c;
  *radius = best_r;
  return FitCircle(inliers, centre, radius);
}

}  // namespace

// The refinement's stages, in the order Refine runs them: the ball's colour; its coverage of
// each pixel about the first guess (CoverageField); its outline from edge points along rays and
// a robust circle (OutlineFitter::Fit, cast again until it settles); the polish of that outline
// against every pixel's coverage near it (OutlineFitter::Polish); and the checks that the
// outline accounts for the ball (CheckOutline).
namespace {

// The ball's colour: the mean over its inner disc (none when the disc holds no pixel).
std::optional<Vec3> BallColour(const cv::Mat& frame, const cv::Rect& window, const Vec2& c0,
                               double r0) {
  Vec3 ball = Vec3::Zero();
  int inner = 0;
  const double inner_r = std::max(0.75, 0.5 * r0);
  const cv::Rect inner_box = SquareAbout(c0, inner_r) & window;
  for (int y = inner_box.y; y < inner_box.y + inner_box.height; ++y) {
    const auto* row = frame.ptr<cv::Vec3b>(y);
    for (int x = inner_box.x; x < inner_box.x + inner_box.width; ++x) {
      if ((Vec2(x, y) - c0).norm() <= inner_r) {
        ball += Vec3(row[x][0], row[x][1], row[x][2]);
        ++inner;
      }
    }
  }
  if (inner == 0) return std::nullopt;
  return Vec3(ball / inner);
}

// Soft coverage of every pixel in the window, against its own background pixel. A pixel
// shows I = B + c (s F - B) for coverage c and shading s of the ball: with F and B not
// parallel, (c s, c) is the least-squares solution of [F, -B] (a, b) = I - B, free of the
// shading. Where they are nearly parallel, c is the projection on F - B (s taken as 1).
// Each pixel is worked out the first time it is read (Ensure): the rays, the fit and the checks
// read a band about the outline, under half the window.
class CoverageField {
 public:
  CoverageField(const cv::Mat& frame, const cv::Mat& background, const cv::Rect& window,
                const Vec3& ball, const Vec2& c0, double r0)
      : frame_(frame), background_(background), window_(window), ball_(ball), c0_(c0), r0_(r0),
        coverage_(window.size(), CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN())),
        precision_(window.size(), CV_32F), ff_(ball.squaredNorm()), inverse_ff_(1.0 / ff_) {}

  // Makes window pixel (x, y) of coverage() and precision() ready to read.
  void Ensure(int x, int y) {
    float& cx = coverage_.ptr<float>(y)[x];
    if (!std::isnan(cx)) return;
    float& wx = precision_.ptr<float>(y)[x];
    const cv::Vec3b& fp = frame_.ptr<cv::Vec3b>(window_.y + y)[window_.x + x];
    const cv::Vec3b& bp = background_.ptr<cv::Vec3b>(window_.y + y)[window_.x + x];
    const double b0 = bp[0];
    const double b1 = bp[1];
    const double b2 = bp[2];
    const double d0 = fp[0] - b0;
    const double d1 = fp[1] - b1;
    const double d2 = fp[2] - b2;
    const double fb = ball_.x() * b0 + ball_.y() * b1 + ball_.z() * b2;
    const double bb = b0 * b0 + b1 * b1 + b2 * b2;
    const double det = ff_ * bb - fb * fb;
    if (det > 0.05 * ff_ * bb) {
      const double bd = b0 * d0 + b1 * d1 + b2 * d2;
      const double fd = ball_.x() * d0 + ball_.y() * d1 + ball_.z() * d2;
      cx = static_cast<float>((fb * fd - ff_ * bd) / det);
      wx = static_cast<float>(det * inverse_ff_);
      return;
    }
    Parallel(x, y, Vec3(b0, b1, b2), Vec3(d0, d1, d2), &cx, &wx);
  }
  // Ensure as a callable, for the samplers and fits that take one.
  auto Ensurer() {
    return [this](int x, int y) { Ensure(x, y); };
  }

  // The coverage's centroid and the radius of its area, near the first guess; none when the
  // window holds too little coverage.
  std::optional<std::pair<Vec2, double>> Moments() {
    double m00 = 0;
    double m10 = 0;
    double m01 = 0;
    const double reach = 1.4 * r0_ + 2.0;
    for (int y = 0; y < window_.height; ++y) {
      const auto* c = coverage_.ptr<float>(y);
      for (int x = 0; x < window_.width; ++x) {
        const Vec2 p(window_.x + x, window_.y + y);
        if ((p - c0_).norm() > reach) continue;
        Ensure(x, y);
        m00 += c[x];
        m10 += c[x] * p.x();
        m01 += c[x] * p.y();
      }
    }
    if (m00 <= 0.5) return std::nullopt;
    return std::pair(Vec2(m10 / m00, m01 / m00), std::sqrt(m00 / kPi));
  }

  const cv::Mat& coverage() const { return coverage_; }
  // Each pixel's coverage precision, 1 / var(c) up to the sensor's noise variance; zero where
  // the coverage cannot be told from shading.
  const cv::Mat& precision() const { return precision_; }
  const cv::Rect& window() const { return window_; }
  const Vec3& ball() const { return ball_; }
  const Vec2& first_centre() const { return c0_; }
  double first_radius() const { return r0_; }

 private:
  // A pixel whose background is nearly parallel to the ball's colour: the projection on their
  // difference, and where brightness tells them apart, against the ball's fitted shading.
  void Parallel(int x, int y, const Vec3& bg, const Vec3& diff, float* cx, float* wx) {
    const Vec3 e = ball_ - bg;
    const double e2 = std::max(e.squaredNorm(), 100.0);
    *cx = static_cast<float>(diff.dot(e) / e2);
    *wx = 0.0F;
    if (!shading_fitted_ && BrightnessDistinct(ball_, bg)) {
      shading_ = FitShading(frame_, window_, ball_, c0_, r0_);
      shading_fitted_ = true;
    }
    if (shading_ && BrightnessDistinct(ball_, bg)) {
      // A covered pixel here shows t F: its projection on e is this level, not 1.
      const double t = shading_->At(Vec2(window_.x + x, window_.y + y));
      const double level = (t * ball_ - bg).dot(e) / e2;
      if (level > 0.25) {
        *cx = static_cast<float>(diff.dot(e) / e2 / level);
        *wx = static_cast<float>(kBrightnessWeight * e2 * level * level);
      }
    }
  }

  const cv::Mat& frame_;
  const cv::Mat& background_;
  cv::Rect window_;
  Vec3 ball_;
  Vec2 c0_;
  double r0_;
  cv::Mat coverage_;   // NaN until Ensure
  cv::Mat precision_;
  double ff_;
  double inverse_ff_;
  // The ball's shading, fitted the first time a pixel needs it (where the background's colour
  // is nearly the ball's, only brightness tells them apart).
  std::optional<BallShading> shading_;
  bool shading_fitted_ = false;
};

// Whether the outline found (d's centre and radius) accounts for the ball: just outside it, the
// coverage must be measurable and near zero; just inside it, where the background differs from
// the ball, the ball must be there. A fragment of a ball whose rest lies over clutter of its own
// hue (or that the mask cut) is low in contrast; a ball missing inside its own outline is hidden
// by something in front of it. Either is reported rather than measured.
void CheckOutline(CoverageField& field, const std::optional<Intrinsics>& intrinsics, Detection& d) {
  // Distances to the outline in the frame where it is a circle (an off-axis ball's outline is
  // an ellipse: 4 % longer one way at 16 degrees, 2 px at a radius of 100 px).
  const cv::Rect& window = field.window();
  const OutlineFrame outline = MakeOutlineFrame(intrinsics, d.center_px);
  const double rho = d.radius_px / outline.radius_scale;
  int ring = 0;
  int ball_outside = 0;
  int unknown = 0;
  int inside = 0;
  int missing = 0;
  const cv::Rect near = PixelsWithin(outline, outline.pivot, rho + 2.5, window);
  // The bands by squared distance from the outline's centre (in the circle frame).
  auto squared = [](double r) { return r > 0 ? r * r : -1.0; };
  const double inside_from2 = squared(rho - 2.5);
  const double inside_to2 = squared(rho - 0.75);
  const double ring_from2 = squared(rho + 0.75);
  const double ring_to2 = squared(rho + 2.5);
  for (int y = near.y; y < near.y + near.height; ++y) {
    const auto* c = field.coverage().ptr<float>(y);
    const auto* w = field.precision().ptr<float>(y);
    BandRow columns;
    if (outline.distorted) {
      columns.spans[0] = {near.x, near.x + near.width};
      columns.count = 1;
    } else {
      columns = BandColumns(outline.to_circle, outline.pivot, rho - 2.5, rho + 2.5, near,
                            window.tl(), y);
    }
    for (int span = 0; span < columns.count; ++span)
      for (int x = columns.spans[static_cast<size_t>(span)].first;
           x < columns.spans[static_cast<size_t>(span)].second; ++x) {
        const Vec2 pixel(window.x + x, window.y + y);
        const double d2 = outline.distorted
                              ? (outline.ToCircle(pixel) - outline.pivot).squaredNorm()
                              : (outline.to_circle * (pixel - outline.pivot)).squaredNorm();
        if (d2 > inside_from2 && d2 < inside_to2 && rho > 3.5) {
          ++inside;
          field.Ensure(x, y);
          if (w[x] > 0.0F && c[x] < 0.5F) ++missing;
          continue;
        }
        if (d2 < ring_from2 || d2 > ring_to2) continue;
        field.Ensure(x, y);
        ++ring;
        if (w[x] <= 0.0F) {
          ++unknown;
        } else if (c[x] > 0.5F) {
          ++ball_outside;
        }
      }
  }
  const bool whole =
      ring > 0 && ball_outside <= 0.15 * ring && ball_outside + unknown <= 0.5 * ring;
  if (d.status != DetectionStatus::kFound) return;
  if (inside > 0 && missing > 0.05 * inside && missing >= 3) {
    d.status = DetectionStatus::kOccluded;
  } else if (!whole) {
    d.status = DetectionStatus::kLowContrast;
  }
}

// The ball's outline from its coverage: edge points along rays, a robust circle through them
// in the frame where the outline is one, cast again until it settles, then polished against
// every pixel near it.
class OutlineFitter {
 public:
  OutlineFitter(CoverageField& field, const cv::Mat& frame, const cv::Mat& background,
                const std::optional<Intrinsics>& intrinsics)
      : field_(field), frame_(frame), background_(background), intrinsics_(intrinsics) {}

  // The outline from rays cast from (cs, rs), their samples `step` px apart; false when too
  // little of it stands out from the background to place it.
  bool Fit(const Vec2& cs, double rs, double step, Vec2* centre_out, double* radius_out) {
    const std::vector<cv::Point2f> edge = EdgePoints(cs, rs, step);
    const int rays = RayCount(rs);
    if (edge.size() < std::max<size_t>(8, static_cast<size_t>(0.5 * rays))) return false;
    // The outline of a sphere is an ellipse whose shape the camera fixes: its major axis points
    // away from the principal point and a / b = 1 / cos(theta), theta the angle of the ball off
    // the optical axis (sphere_model.h). Undoing that known stretch turns the outline into a
    // circle, so the fit has 3 parameters, not 5: a robust circle (RANSAC over point triples,
    // then least squares on the inliers) in the unstretched frame.
    const OutlineFrame frame_map = MakeOutlineFrame(intrinsics_, cs);
    std::vector<Vec2> points;
    points.reserve(edge.size());
    for (const cv::Point2f& q : edge) points.push_back(frame_map.ToCircle(Vec2(q.x, q.y)));
    Vec2 centre_circle;
    double radius = 0;
    if (!RobustCircle(points, &centre_circle, &radius)) return false;
    *centre_out = frame_map.FromCircle(centre_circle);
    *radius_out = radius * frame_map.radius_scale;
    return true;
  }

  // Fits from (centre, radius) and casts again from each fit until it moves less than
  // `settled` between passes (3 passes at most); false when no pass fits. The polish needs a
  // start within a pixel or so, not a settled one (rays cast from a pixel off the centre of a
  // ball cross its edge a few degrees off the normal, and the fit they give is within
  // hundredths of a pixel of the settled one): for it the rays sample every half pixel (the
  // edge's half-level crossing, between samples of a profile a pixel wide, to a few hundredths
  // of a pixel); to settle to kSettled, every quarter pixel.
  bool Settle(double settled, Vec2* centre, double* radius) {
    const double step = settled < kSettledForPolish ? 0.25 : 0.5;
    bool any = false;
    for (int pass = 0; pass < 3; ++pass) {
      Vec2 c;
      double r = 0;
      if (!Fit(*centre, *radius, step, &c, &r)) break;
      const double moved = (c - *centre).norm() + std::abs(r - *radius);
      *centre = c;
      *radius = r;
      any = true;
      if (moved < settled) break;
    }
    return any;
  }

  // The outline model fitted to every pixel's coverage near the edge; false (and the outline
  // left) when the fit fails or runs further off than the edge points could have been.
  bool Polish(Vec2* centre, double* radius) {
    const OutlineFrame frame_map = MakeOutlineFrame(intrinsics_, *centre);
    Vec2 m = frame_map.Ideal(*centre);
    double rho = *radius / frame_map.radius_scale;
    if (!FitCoverage(field_.coverage(), field_.precision(), field_.window(), frame_map,
                     field_.Ensurer(), &m, &rho)) {
      return false;
    }
    const Vec2 polished = frame_map.FromIdeal(m);
    const double polished_radius = rho * frame_map.radius_scale;
    // The edge points placed the outline to a fraction of a pixel; a fit that runs far off has
    // found something else.
    const double reach = 0.5 + 0.25 * *radius;
    if (!((polished - *centre).norm() < reach && std::abs(polished_radius - *radius) < reach)) {
      return false;
    }
    *centre = polished;
    *radius = polished_radius;
    return true;
  }

  static constexpr double kSettledForPolish = 1.0;
  static constexpr double kSettled = 0.05;

 private:
  static int RayCount(double rs) {
    return std::clamp(static_cast<int>(2.0 * kPi * rs / 1.5), 16, 180);
  }

  Vec3 BackgroundAt(const Vec2& p) const {
    const int x = std::clamp(static_cast<int>(std::lround(p.x())), 0, background_.cols - 1);
    const int y = std::clamp(static_cast<int>(std::lround(p.y())), 0, background_.rows - 1);
    const cv::Vec3b b = background_.at<cv::Vec3b>(y, x);
    return Vec3(b[0], b[1], b[2]);
  }

  // Edge points: along rays from the centre, where the coverage falls to half its level just
  // inside the edge (a local level, so shading across the ball does not bias the edge).
  std::vector<cv::Point2f> EdgePoints(const Vec2& cs, double rs, double step) {
    const cv::Rect& window = field_.window();
    const cv::Mat& coverage = field_.coverage();
    const auto ensure = field_.Ensurer();
    const int rays = RayCount(rs);
    std::vector<cv::Point2f> edge;
    edge.reserve(static_cast<size_t>(rays));
    for (int i = 0; i < rays; ++i) {
      const double phi = 2.0 * kPi * i / rays;
      const Vec2 dir(std::cos(phi), std::sin(phi));
      const Vec2 origin = cs - Vec2(window.x, window.y);
      double level = 0;
      int level_samples = 0;
      const double level_from = std::max(0.35 * rs, 0.75 * rs - 1.0);
      // The samples along the ray from level_from, kept for the search outward (which starts
      // there too); a NaN where the ray leaves the window, and none after it: the window is
      // convex, so the ray does not come back, and the search stops at the NaN (a radius far
      // beyond the window would otherwise cost rs / step samples per ray).
      samples_.clear();
      for (double rho = level_from; rho <= std::max(0.35 * rs, rs - 1.5); rho += step) {
        double v = 0;
        if (!Sample(coverage, origin.x() + rho * dir.x(), origin.y() + rho * dir.y(), ensure, &v)) {
          samples_.push_back(std::numeric_limits<double>::quiet_NaN());
          break;
        }
        level += v;
        ++level_samples;
        samples_.push_back(v);
      }
      if (level_samples == 0) continue;
      level /= level_samples;
      // Little contrast just inside the edge (a dark limb over a dark background, or the
      // ball's hue behind it): this ray cannot place the edge.
      if (level < 0.5) continue;
      const double half_level = 0.5 * level;
      double previous = level;
      double found = -1;
      bool inside = true;
      // From where the level was taken (the ball is there), outward.
      size_t index = 0;
      for (double rho = level_from; rho <= 1.6 * rs + 3.0; rho += step, ++index) {
        double v = 0;
        if (index < samples_.size()) {
          v = samples_[index];
          if (std::isnan(v)) {
            inside = false;
            break;
          }
        } else if (!Sample(coverage, origin.x() + rho * dir.x(), origin.y() + rho * dir.y(), ensure,
                           &v)) {
          inside = false;
          break;
        }
        if (previous >= half_level && v < half_level) {
          found = rho - step * (half_level - v) / (previous - v);
          break;
        }
        previous = v;
      }
      if (!inside || found < 0) continue;
      // The image border cuts the ball here: an edge of the frame is not an edge of the ball.
      const Vec2 p = cs + found * dir;
      if (p.x() < 1.0 || p.y() < 1.0 || p.x() > frame_.cols - 2.0 || p.y() > frame_.rows - 2.0) {
        continue;
      }
      // Where the background just outside looks like the ball (clutter of the ball's hue), the
      // coverage cannot be told from shading: such an edge point is not trusted.
      if (!ColoursDistinct(field_.ball(), BackgroundAt(p + 2.0 * dir))) continue;
      edge.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
    }
    return edge;
  }

  CoverageField& field_;
  const cv::Mat& frame_;
  const cv::Mat& background_;
  const std::optional<Intrinsics>& intrinsics_;
  std::vector<double> samples_;  // along one ray, reused
};

// The coverage's own moments as the detection (a ball too small for an outline, or one whose
// outline fit ran off).
void MomentsInto(CoverageField& field, Detection& d) {
  if (const auto m = field.Moments()) std::tie(d.center_px, d.radius_px) = *m;
}

}  // namespace

void BallDetector::Refine(const cv::Mat& frame, Detection& d) const {
  const double r0 = std::max(1.0, d.hough_radius_px);
  const Vec2 c0 = d.hough_center_px;
  const int half = static_cast<int>(std::ceil(1.6 * r0 + 4));
  const cv::Rect window = cv::Rect(static_cast<int>(c0.x()) - half, static_cast<int>(c0.y()) - half,
                                   2 * half + 1, 2 * half + 1) &
                          cv::Rect(0, 0, frame.cols, frame.rows);
  if (window.width < 3 || window.height < 3) return;
  const std::optional<Vec3> ball = BallColour(frame, window, c0, r0);
  if (!ball) return;
  CoverageField field(frame, background_, window, *ball, c0, r0);
  if (options_.refinement == Refinement::kMoments || r0 < 3.0) {
    MomentsInto(field, d);
    CheckOutline(field, intrinsics_, d);
    return;
  }
  OutlineFitter outline(field, frame, background_, intrinsics_);
  // A first guess far off (a blob or a Hough circle that clutter cut) casts poor rays: cast
  // again from the fitted outline until it settles.
  Vec2 centre = c0;
  double radius = r0;
  bool fitted = outline.Settle(OutlineFitter::kSettledForPolish, &centre, &radius);
  if (!fitted) {
    // A first guess off by a third of the radius (an edge the mask cut, a shaded limb) casts
    // its rays from so far off centre that half of them start outside the ball. The coverage's
    // own moments place the ball better: cast again from them once.
    if (const auto m = field.Moments()) {
      std::tie(centre, radius) = *m;
      const double shift = (centre - c0).norm() + std::abs(radius - r0);
      if (shift > 0.5 && radius > 0.5 * r0 && radius < 2.0 * r0) {
        fitted = outline.Settle(OutlineFitter::kSettledForPolish, &centre, &radius);
      }
    }
  }
  if (!fitted) {
    // The blob is there, but its outline cannot be told from a background of the ball's own
    // colour: a measurement now would be a guess, so none is made.
    if (d.status == DetectionStatus::kFound) d.status = DetectionStatus::kLowContrast;
    return;
  }
  if (!(radius > 0.5 * r0 && radius < 2.0 * r0 + 2.0)) {
    MomentsInto(field, d);
    CheckOutline(field, intrinsics_, d);
    return;
  }
  // No polish: the edge points' own fit, settled.
  if (!outline.Polish(&centre, &radius)) outline.Settle(OutlineFitter::kSettled, &centre, &radius);
  d.center_px = centre;
  d.radius_px = radius;
  CheckOutline(field, intrinsics_, d);
}

}  // namespace throwcam

#include "imaging/detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/check.h"

namespace throwcam {

const char* ToString(DetectionStatus s) {
  switch (s) {
    case DetectionStatus::kFound:
      return "found";
    case DetectionStatus::kTouchesBorder:
      return "touches_border";
    case DetectionStatus::kAmbiguous:
      return "ambiguous";
    case DetectionStatus::kNotFound:
      return "not_found";
  }
  return "unknown";
}

BallDetector::BallDetector(cv::Mat background, DetectorOptions options)
    : background_(std::move(background)), options_(std::move(options)) {
  THROWCAM_CHECK(background_.type() == CV_8UC3 && !background_.empty(),
                 "background must be a BGR 8-bit image");
  THROWCAM_CHECK(options_.method == "refined" || options_.method == "paper",
                 "detector method must be 'refined' or 'paper', got", options_.method);
  THROWCAM_CHECK(options_.refinement == "edge_ellipse" || options_.refinement == "moments",
                 "refinement must be 'edge_ellipse' or 'moments', got", options_.refinement);
  THROWCAM_CHECK(options_.median_kernel_px % 2 == 1, "median_kernel_px must be odd, got",
                 options_.median_kernel_px);
  cv::cvtColor(background_, background_hsv_, cv::COLOR_BGR2HSV);
}

cv::Mat BallDetector::ChangeMask(const cv::Mat& frame) const {
  cv::Mat mask(frame.size(), CV_8U);
  const int t = static_cast<int>(std::lround(options_.change_threshold_dn));
  if (options_.method == "paper") {
    cv::Mat hsv;
    cv::cvtColor(frame, hsv, cv::COLOR_BGR2HSV);
    for (int y = 0; y < frame.rows; ++y) {
      const auto* a = hsv.ptr<cv::Vec3b>(y);
      const auto* b = background_hsv_.ptr<cv::Vec3b>(y);
      auto* m = mask.ptr<uchar>(y);
      for (int x = 0; x < frame.cols; ++x) {
        int dh = std::abs(a[x][0] - b[x][0]);
        dh = std::min(dh, 180 - dh);  // hue is an angle (0-179 in OpenCV)
        const bool saturated = std::max(a[x][1], b[x][1]) > 40;
        const bool changed = (saturated && dh > t / 2) || std::abs(a[x][1] - b[x][1]) > t ||
                             std::abs(a[x][2] - b[x][2]) > t;
        m[x] = changed ? 255 : 0;
      }
    }
  } else {
    cv::Mat diff;
    cv::absdiff(frame, background_, diff);
    cv::Mat channels[3];
    cv::split(diff, channels);
    cv::max(channels[0], channels[1], mask);
    cv::max(mask, channels[2], mask);
    cv::threshold(mask, mask, t, 255, cv::THRESH_BINARY);
  }
  if (options_.median_kernel_px >= 3) cv::medianBlur(mask, mask, options_.median_kernel_px);
  return mask;
}

Detection BallDetector::Detect(const cv::Mat& frame) const {
  THROWCAM_CHECK(frame.type() == CV_8UC3 && frame.size() == background_.size(),
                 "frame must be BGR 8-bit of", background_.cols, "x", background_.rows, "got",
                 frame.cols, "x", frame.rows);
  Detection d;
  const cv::Mat mask = ChangeMask(frame);
  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<int> blobs;
  for (int i = 1; i < n; ++i) {
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH);
    const int h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    const double radius = 0.5 * std::max(w, h);
    if (stats.at<int>(i, cv::CC_STAT_AREA) >= options_.min_area_px &&
        radius <= options_.max_radius_px * 1.2) {
      blobs.push_back(i);
    }
  }
  d.blobs = static_cast<int>(blobs.size());
  if (blobs.empty()) return d;
  std::sort(blobs.begin(), blobs.end(), [&](int a, int b) {
    return stats.at<int>(a, cv::CC_STAT_AREA) > stats.at<int>(b, cv::CC_STAT_AREA);
  });
  const int best = blobs[0];
  const int area = stats.at<int>(best, cv::CC_STAT_AREA);
  int comparable = 0;
  for (int i : blobs) comparable += stats.at<int>(i, cv::CC_STAT_AREA) * 2 >= area ? 1 : 0;

  const cv::Rect box(stats.at<int>(best, cv::CC_STAT_LEFT), stats.at<int>(best, cv::CC_STAT_TOP),
                     stats.at<int>(best, cv::CC_STAT_WIDTH),
                     stats.at<int>(best, cv::CC_STAT_HEIGHT));
  const bool border = box.x == 0 || box.y == 0 || box.x + box.width == frame.cols ||
                      box.y + box.height == frame.rows;
  const double size = 0.5 * std::max(box.width, box.height);

  // Circular Hough transform on the blob's neighbourhood (the whole-frame answer is the same,
  // the ROI only saves time).
  const int margin = std::max(4, static_cast<int>(size));
  const cv::Rect roi =
      cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
      cv::Rect(0, 0, frame.cols, frame.rows);
  d.hough_center_px = Vec2(centroids.at<double>(best, 0), centroids.at<double>(best, 1));
  d.hough_radius_px = std::sqrt(area / kPi);
  if (size >= 3.0) {
    cv::Mat blob = (labels(roi) == best);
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
  if (options_.method == "refined") Refine(frame, d);
  if (d.radius_px < options_.min_radius_px * 0.5 || d.radius_px > options_.max_radius_px) {
    d.status = DetectionStatus::kNotFound;
  }
  return d;
}

namespace {

// Bilinear sample of a single-channel float image; false outside it.
bool Sample(const cv::Mat& image, double x, double y, double* value) {
  if (x < 0 || y < 0 || x > image.cols - 1 || y > image.rows - 1) return false;
  const int x0 = std::min(static_cast<int>(x), image.cols - 2);
  const int y0 = std::min(static_cast<int>(y), image.rows - 2);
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

// Whether ball and background colours differ enough for the coverage to be measured: not
// parallel in RGB (then shading and coverage separate), or far apart.
bool Distinct(const Vec3& ball, const Vec3& bg) {
  const double ff = ball.squaredNorm();
  const double bb = bg.squaredNorm();
  const double fb = ball.dot(bg);
  return ff * bb - fb * fb > 0.05 * ff * bb || (ball - bg).norm() > 60.0;
}

// Approximate distance of a point from an ellipse: radial distance in the ellipse's own
// scaled frame, times the mean semi-axis.
double EllipseResidual(const cv::RotatedRect& e, const cv::Point2f& p) {
  const double a = 0.5 * e.size.width;
  const double b = 0.5 * e.size.height;
  const double t = e.angle * kPi / 180.0;
  const double dx = p.x - e.center.x;
  const double dy = p.y - e.center.y;
  const double x = std::cos(t) * dx + std::sin(t) * dy;
  const double y = -std::sin(t) * dx + std::cos(t) * dy;
  const double rho = std::sqrt((x / a) * (x / a) + (y / b) * (y / b));
  return std::abs(rho - 1.0) * 0.5 * (a + b);
}

}  // namespace

void BallDetector::Refine(const cv::Mat& frame, Detection& d) const {
  auto BackgroundAt = [&](const Vec2& p) {
    const int x = std::clamp(static_cast<int>(std::lround(p.x())), 0, background_.cols - 1);
    const int y = std::clamp(static_cast<int>(std::lround(p.y())), 0, background_.rows - 1);
    const cv::Vec3b b = background_.at<cv::Vec3b>(y, x);
    return Vec3(b[0], b[1], b[2]);
  };
  const double r0 = std::max(1.0, d.hough_radius_px);
  const Vec2 c0 = d.hough_center_px;
  const int half = static_cast<int>(std::ceil(1.6 * r0 + 4));
  const cv::Rect window = cv::Rect(static_cast<int>(c0.x()) - half, static_cast<int>(c0.y()) - half,
                                   2 * half + 1, 2 * half + 1) &
                          cv::Rect(0, 0, frame.cols, frame.rows);
  if (window.width < 3 || window.height < 3) return;

  // The ball's colour: the mean over its inner disc.
  Vec3 ball = Vec3::Zero();
  int inner = 0;
  const double inner_r = std::max(0.75, 0.5 * r0);
  for (int y = window.y; y < window.y + window.height; ++y) {
    const auto* row = frame.ptr<cv::Vec3b>(y);
    for (int x = window.x; x < window.x + window.width; ++x) {
      if ((Vec2(x, y) - c0).norm() <= inner_r) {
        ball += Vec3(row[x][0], row[x][1], row[x][2]);
        ++inner;
      }
    }
  }
  if (inner == 0) return;
  ball /= inner;

  // Soft coverage of every pixel in the window, against its own background pixel. A pixel
  // shows I = B + c (s F - B) for coverage c and shading s of the ball: with F and B not
  // parallel, (c s, c) is the least-squares solution of [F, -B] (a, b) = I - B, free of the
  // shading. Where they are nearly parallel, c is the projection on F - B (s taken as 1).
  cv::Mat coverage(window.size(), CV_32F);
  const double ff = ball.squaredNorm();
  for (int y = 0; y < window.height; ++y) {
    const auto* f = frame.ptr<cv::Vec3b>(window.y + y) + window.x;
    const auto* b = background_.ptr<cv::Vec3b>(window.y + y) + window.x;
    auto* c = coverage.ptr<float>(y);
    for (int x = 0; x < window.width; ++x) {
      const Vec3 bg(b[x][0], b[x][1], b[x][2]);
      const Vec3 diff = Vec3(f[x][0], f[x][1], f[x][2]) - bg;
      const double fb = ball.dot(bg);
      const double bb = bg.squaredNorm();
      const double det = ff * bb - fb * fb;
      if (det > 0.05 * ff * bb) {
        c[x] = static_cast<float>((ff * -bg.dot(diff) + fb * ball.dot(diff)) / det);
      } else {
        const Vec3 e = ball - bg;
        c[x] = static_cast<float>(diff.dot(e) / std::max(e.squaredNorm(), 100.0));
      }
    }
  }

  auto moments = [&]() {
    double m00 = 0;
    double m10 = 0;
    double m01 = 0;
    const double reach = 1.4 * r0 + 2.0;
    for (int y = 0; y < window.height; ++y) {
      const auto* c = coverage.ptr<float>(y);
      for (int x = 0; x < window.width; ++x) {
        const Vec2 p(window.x + x, window.y + y);
        if ((p - c0).norm() > reach) continue;
        m00 += c[x];
        m10 += c[x] * p.x();
        m01 += c[x] * p.y();
      }
    }
    if (m00 <= 0.5) return;
    d.center_px = Vec2(m10 / m00, m01 / m00);
    d.radius_px = std::sqrt(m00 / kPi);
  };

  if (options_.refinement == "moments" || r0 < 3.0) {
    moments();
    return;
  }
  // Edge points: along rays from the centre, where the coverage falls to half its level just
  // inside the edge (a local level, so shading across the ball does not bias the edge).
  const int rays = std::clamp(static_cast<int>(2.0 * kPi * r0 / 1.5), 16, 180);
  std::vector<cv::Point2f> edge;
  edge.reserve(static_cast<size_t>(rays));
  const double step = 0.25;
  for (int i = 0; i < rays; ++i) {
    const double phi = 2.0 * kPi * i / rays;
    const Vec2 dir(std::cos(phi), std::sin(phi));
    const Vec2 origin = c0 - Vec2(window.x, window.y);
    double level = 0;
    int level_samples = 0;
    for (double rho = std::max(0.35 * r0, 0.75 * r0 - 1.0); rho <= std::max(0.35 * r0, r0 - 1.5);
         rho += step) {
      double v = 0;
      if (Sample(coverage, origin.x() + rho * dir.x(), origin.y() + rho * dir.y(), &v)) {
        level += v;
        ++level_samples;
      }
    }
    if (level_samples == 0) continue;
    level = std::max(0.3, level / level_samples);
    const double half_level = 0.5 * level;
    double previous = level;
    double found = -1;
    bool inside = true;
    for (double rho = 0.5 * r0; rho <= 1.6 * r0 + 3.0; rho += step) {
      double v = 0;
      if (!Sample(coverage, origin.x() + rho * dir.x(), origin.y() + rho * dir.y(), &v)) {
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
    const Vec2 p = c0 + found * dir;
    if (p.x() < 1.0 || p.y() < 1.0 || p.x() > frame.cols - 2.0 || p.y() > frame.rows - 2.0) {
      continue;
    }
    // Where the background just outside looks like the ball (clutter of the ball's hue), the
    // coverage cannot be told from shading: such an edge point is not trusted.
    if (!Distinct(ball, BackgroundAt(p + 2.0 * dir))) continue;
    edge.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  if (edge.size() < 8) {
    if (d.status != DetectionStatus::kTouchesBorder) moments();
    return;
  }
  cv::RotatedRect fit = cv::fitEllipseDirect(edge);
  // One pass of outlier rejection: drop points far from the first fit, refit.
  std::vector<double> residuals;
  residuals.reserve(edge.size());
  for (const cv::Point2f& q : edge) residuals.push_back(EllipseResidual(fit, q));
  std::vector<double> sorted = residuals;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double limit = std::max(0.15, 3.0 * sorted[sorted.size() / 2]);
  std::vector<cv::Point2f> kept;
  for (size_t i = 0; i < edge.size(); ++i) {
    if (residuals[i] <= limit) kept.push_back(edge[i]);
  }
  if (kept.size() >= 8 && kept.size() < edge.size()) fit = cv::fitEllipseDirect(kept);
  const double radius = 0.5 * std::sqrt(static_cast<double>(fit.size.width) * fit.size.height);
  if (!(radius > 0.5 * r0 && radius < 2.0 * r0 + 2.0)) {
    moments();
    return;
  }
  d.center_px = Vec2(fit.center.x, fit.center.y);
  d.radius_px = radius;
}

}  // namespace throwcam

#include "imaging/renderer.h"

#include <algorithm>
#include <cmath>
#include <list>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "core/check.h"
#include "imaging/pixel_coverage.h"
#include "imaging/rig.h"
#include "imaging/sphere_projection.h"

namespace throwcam {
namespace {

constexpr int kBankCount = 4;
constexpr int kBankPad = 64;
// Sub-rows per pixel of the coverage quadrature (midpoint rule on the outline's exact chords).
constexpr int kCoverageRows = 32;

std::vector<cv::Mat> MakeNoiseBanks(std::uint64_t seed, double sigma_dn, int width, int height) {
  std::vector<cv::Mat> banks;
  for (int b = 0; b < kBankCount; ++b) {
    Rng rng(seed, static_cast<std::uint64_t>(b));
    cv::Mat bank(height + kBankPad, width + kBankPad, CV_16SC3);
    for (int y = 0; y < bank.rows; ++y) {
      auto* row = bank.ptr<short>(y);
      for (int x = 0; x < bank.cols * 3; ++x) {
        row[x] = static_cast<short>(std::lround(sigma_dn * rng.Normal()));
      }
    }
    banks.push_back(std::move(bank));
  }
  return banks;
}

// The banks of (seed, sigma, size), made once and kept: the most recently used sets stay while
// they fit in kKeptBankBytes (the newest always), so the renderers of one camera's true rigs,
// made one after the other, share one set (at 1920 x 1200 a set takes 1 s to draw, 60 MB).
constexpr size_t kKeptBankBytes = size_t{256} << 20;

std::shared_ptr<const std::vector<cv::Mat>> NoiseBanks(std::uint64_t seed, double sigma_dn,
                                                       const Intrinsics& in) {
  using Key = std::tuple<std::uint64_t, double, int, int>;
  using Banks = std::shared_ptr<const std::vector<cv::Mat>>;
  static std::mutex mutex;
  static std::list<std::pair<Key, Banks>> kept;  // the most recently used first
  const Key key{seed, sigma_dn, in.width_px, in.height_px};
  const auto find = [&]() -> Banks {
    for (auto it = kept.begin(); it != kept.end(); ++it) {
      if (it->first != key) continue;
      kept.splice(kept.begin(), kept, it);
      return kept.front().second;
    }
    return nullptr;
  };
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (Banks banks = find()) return banks;
  }
  // Drawn outside the lock (two threads may draw the same set at once: the same numbers).
  Banks made = std::make_shared<const std::vector<cv::Mat>>(
      MakeNoiseBanks(seed, sigma_dn, in.width_px, in.height_px));
  std::lock_guard<std::mutex> lock(mutex);
  if (Banks banks = find()) return banks;
  kept.emplace_front(key, made);
  size_t bytes = 0;
  for (auto it = kept.begin(); it != kept.end();) {
    size_t set_bytes = 0;
    for (const cv::Mat& bank : *it->second) set_bytes += bank.total() * bank.elemSize();
    bytes += set_bytes;
    it = (it != kept.begin() && bytes > kKeptBankBytes) ? kept.erase(it) : std::next(it);
  }
  return made;
}

// The rays (x, y, 1) that meet the sphere of radius r centred at c (camera frame, c_z > r)
// form the cone Q(d) = (d . c)^2 - |d|^2 (|c|^2 - r^2) >= 0: the outline is the conic Q = 0.
bool InsideOutline(const Vec2& xy, const Vec3& c, double r) {
  const Vec3 d(xy.x(), xy.y(), 1.0);
  const double dc = d.dot(c);
  return dc * dc - d.squaredNorm() * (c.squaredNorm() - r * r) >= 0.0;
}

}  // namespace

Renderer::Renderer(const Camera& camera, PlantView view, RenderOptions options,
                   double noise_sigma_dn, std::uint64_t noise_seed)
    : camera_(camera),
      view_(std::move(view)),
      options_(std::move(options)),
      noise_sigma_dn_(noise_sigma_dn) {
  const Intrinsics& in = camera_.intrinsics;
  const cv::Mat& background = view_.image;
  THROWCAM_CHECK(background.type() == CV_8UC3 && background.cols == in.width_px &&
                     background.rows == in.height_px,
                 "background must be", in.width_px, "x", in.height_px, "BGR, got", background.cols,
                 "x", background.rows);
  THROWCAM_CHECK(options_.supersampling >= 1 && noise_sigma_dn >= 0,
                 "supersampling =", options_.supersampling, "noise_sigma_dn =", noise_sigma_dn);
  background.convertTo(background16_, CV_16SC3);
  if (!view_.depth_m.empty() && view_.world) {
    THROWCAM_CHECK(view_.depth_m.size() == background.size() && view_.depth_m.type() == CV_32F,
                   "the depth must be CV_32F of the image's size");
    cv::erode(view_.depth_m, near_depth_, cv::Mat(), cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  }
  if (in.HasDistortion()) {
    ray_lut_.create(in.height_px, in.width_px, CV_64FC2);
    const std::vector<Vec2> grid = in.NormalizedGrid();
    for (int v = 0; v < in.height_px; ++v) {
      auto* row = ray_lut_.ptr<cv::Vec2d>(v);
      const Vec2* xy = &grid[static_cast<size_t>(v) * static_cast<size_t>(in.width_px)];
      for (int u = 0; u < in.width_px; ++u) row[u] = cv::Vec2d(xy[u].x(), xy[u].y());
    }
  }
  if (noise_sigma_dn_ > 0) noise_bank_ = NoiseBanks(noise_seed, noise_sigma_dn_, in);
}

Vec2 Renderer::Ray(double u, double v) const {
  const Intrinsics& in = camera_.intrinsics;
  if (ray_lut_.empty()) return Vec2((u - in.cx_px) / in.fx_px, (v - in.cy_px) / in.fy_px);
  // Bilinear interpolation between pixel centres.
  const double uc = std::clamp(u, 0.0, in.width_px - 1.000001);
  const double vc = std::clamp(v, 0.0, in.height_px - 1.000001);
  const int u0 = static_cast<int>(uc);
  const int v0 = static_cast<int>(vc);
  const double fu = uc - u0;
  const double fv = vc - v0;
  const cv::Vec2d a = ray_lut_.at<cv::Vec2d>(v0, u0);
  const cv::Vec2d b = ray_lut_.at<cv::Vec2d>(v0, u0 + 1);
  const cv::Vec2d c = ray_lut_.at<cv::Vec2d>(v0 + 1, u0);
  const cv::Vec2d d = ray_lut_.at<cv::Vec2d>(v0 + 1, u0 + 1);
  const cv::Vec2d m = (1 - fv) * ((1 - fu) * a + fu * b) + fv * ((1 - fu) * c + fu * d);
  // Outside the pixel grid, extrapolate linearly with the ideal model's slope.
  return Vec2(m[0] + (u - uc) / in.fx_px, m[1] + (v - vc) / in.fy_px);
}

cv::Mat Renderer::Render(const std::vector<Vec3>& positions_world, double radius_m,
                         const std::array<int, 3>& rgb, Rng& rng, const RowMotion& rows) const {
  THROWCAM_CHECK(!positions_world.empty() && radius_m > 0, "positions =", positions_world.size(),
                 "radius_m =", radius_m);
  const Intrinsics& in = camera_.intrinsics;
  const cv::Rect image_rect(0, 0, in.width_px, in.height_px);
  const bool rolling = rows.readout_s > 0;
  // How far the ball has moved on when row v is exposed (a rolling shutter's rows).
  const auto moved_at_row = [&](double v) {
    const double tau = RowTimeS(in, rows.readout_s, v);
    return Vec3(rows.velocity_m_s * tau + 0.5 * tau * tau * rows.acceleration_m_s2);
  };
  const auto positions_at_row = [&](double v) {
    std::vector<Vec3> out = positions_world;
    for (Vec3& p : out) p += moved_at_row(v);
    return out;
  };
  // The region the ball can touch, over all positions of the exposure (and, with a rolling
  // shutter, over the rows it spans: where it is at the rows of its bounds at the frame time).
  cv::Rect region;
  std::vector<Vec3> centres_cam;
  std::vector<Vec3> seen_world;  // the positions in view at the frame's time
  const auto add_bounds = [&](const std::vector<Vec3>& positions, bool at_frame) {
    for (const Vec3& p : positions) {
      const SphereImage image = ProjectSphere(camera_, p, radius_m);
      if (!image.Visible()) continue;
      const Vec4& b = image.bounds_px;
      const cv::Rect r(static_cast<int>(std::floor(b[0])) - 2,
                       static_cast<int>(std::floor(b[1])) - 2,
                       static_cast<int>(std::ceil(b[2] - b[0])) + 5,
                       static_cast<int>(std::ceil(b[3] - b[1])) + 5);
      region = region.area() == 0 ? r : (region | r);
      if (!at_frame) continue;
      centres_cam.push_back(camera_.pose.CamFromWorld(p));
      seen_world.push_back(p);
    }
  };
  add_bounds(positions_world, true);
  if (rolling && region.area() > 0) {
    const cv::Rect at_frame = region;
    add_bounds(positions_at_row(at_frame.y), false);
    add_bounds(positions_at_row(at_frame.y + at_frame.height), false);
  }
  region &= image_rect;

  cv::Mat frame;
  AddNoise(frame, rng);
  if (region.area() == 0 || centres_cam.empty()) return frame;

  const Vec3 light = camera_.pose.rotation * options_.light_direction.normalized();
  const int n = options_.supersampling;
  const double r2 = radius_m * radius_m;
  const Vec3 colour(rgb[2], rgb[1], rgb[0]);  // BGR
  // Colour of the ray (x, y, 1) for a ball centred at c (camera frame), or nothing.
  auto trace = [&](const Vec2& xy, const Vec3& c, Vec3* out) {
    const Vec3 d(xy.x(), xy.y(), 1.0);
    const double dc = d.dot(c);
    const double dd = d.squaredNorm();
    const double disc = dc * dc - dd * (c.squaredNorm() - r2);
    if (disc < 0) return false;
    const double t = (dc - std::sqrt(disc)) / dd;
    const Vec3 normal = (t * d - c) / radius_m;
    *out =
        (options_.ambient + (1.0 - options_.ambient) * std::max(0.0, normal.dot(light))) * colour;
    return true;
  };
  // Which pixel corners see the ball (per position): a pixel whose four corners do is wholly
  // covered (the outline is convex), and one sample at its centre gives its shade. Corner rows
  // j0 .. j1 of the region for the ball centred at `centres`.
  const int cw = region.width + 1;
  const int ch = region.height + 1;
  std::vector<unsigned char> corner_hit(static_cast<size_t>(cw * ch) * centres_cam.size());
  const auto hit_corners = [&](const std::vector<Vec3>& centres, int j0, int j1) {
    for (size_t b = 0; b < centres.size(); ++b) {
      for (int j = j0; j <= j1; ++j) {
        for (int i = 0; i < cw; ++i) {
          corner_hit[(b * ch + j) * cw + i] =
              InsideOutline(Ray(region.x + i - 0.5, region.y + j - 0.5), centres[b], radius_m)
                  ? 1
                  : 0;
        }
      }
    }
  };
  // A global shutter's rows all see the ball where it was at the frame's time; a rolling
  // shutter's each where it was when that row was exposed.
  const std::vector<Vec3>* row_centres = &centres_cam;
  std::vector<Vec3> moved_centres;
  if (!rolling) hit_corners(centres_cam, 0, ch - 1);
  const double positions = static_cast<double>(positions_world.size());
  // Positions not in view count as background for their share of the exposure.
  const double missing = positions - static_cast<double>(centres_cam.size());
  for (int v = region.y; v < region.y + region.height; ++v) {
    auto* row = frame.ptr<cv::Vec3b>(v);
    const auto* bg_row = view_.image.ptr<cv::Vec3b>(v);
    const float* near_row = near_depth_.empty() ? nullptr : near_depth_.ptr<float>(v);
    const int j = v - region.y;
    if (rolling) {
      moved_centres.clear();
      for (const Vec3& p : seen_world) moved_centres.push_back(camera_.pose.CamFromWorld(p + moved_at_row(v)));
      hit_corners(moved_centres, j, j + 1);
      row_centres = &moved_centres;
    }
    for (int u = region.x; u < region.x + region.width; ++u) {
      const int i = u - region.x;
      const Vec3 bg(bg_row[u][0], bg_row[u][1], bg_row[u][2]);
      Vec3 sum = missing * bg;
      bool any = false;
      for (size_t b = 0; b < row_centres->size(); ++b) {
        const Vec3& c = (*row_centres)[b];
        const unsigned char* hits = &corner_hit[b * ch * cw];
        const int corners = hits[j * cw + i] + hits[j * cw + i + 1] + hits[(j + 1) * cw + i] +
                            hits[(j + 1) * cw + i + 1];
        // A plant surface nearer than the ball's far side may hide some of it.
        const double visible = near_row != nullptr && near_row[u] < c.norm() + radius_m
                                   ? VisibleShare(u, v, c, radius_m)
                                   : 1.0;
        Vec3 shade;
        if (corners == 4 && trace(Ray(u, v), c, &shade)) {
          sum += (1.0 - visible) * bg + visible * shade;
          any = true;
          continue;
        }
        // The outline crosses the pixel: its area share exactly (up to the row quadrature),
        // the shade as the mean over the covered ones of n x n rays.
        const double coverage = PixelCoverage(u, v, c, radius_m);
        if (coverage <= 0.0) {
          sum += bg;
          continue;
        }
        Vec3 covered_shade = Vec3::Zero();
        int covered = 0;
        for (int sy = 0; sy < n; ++sy) {
          for (int sx = 0; sx < n; ++sx) {
            if (trace(Ray(u + (sx + 0.5) / n - 0.5, v + (sy + 0.5) / n - 0.5), c, &shade)) {
              covered_shade += shade;
              ++covered;
            }
          }
        }
        if (covered > 0) {
          covered_shade /= covered;
        } else {
          // A sliver between the rays: the shade just inside the outline, on the way from the
          // pixel's ray toward the ball's centre.
          const Vec2 outside = Ray(u, v);
          const Vec2 centre(c.x() / c.z(), c.y() / c.z());
          double lo = 0.0;
          double hi = 1.0;
          for (int step = 0; step < 30; ++step) {
            const double mid = 0.5 * (lo + hi);
            (InsideOutline(outside + mid * (centre - outside), c, radius_m) ? hi : lo) = mid;
          }
          if (!trace(outside + hi * (centre - outside), c, &covered_shade)) {
            covered_shade = options_.ambient * colour;
          }
        }
        const double seen = coverage * visible;
        sum += (1.0 - seen) * bg + seen * covered_shade;
        any = true;
      }
      if (!any) continue;  // background pixel: its noise is already in the frame
      const Vec3 value = sum / positions;
      for (int c = 0; c < 3; ++c) {
        const double noise = noise_sigma_dn_ > 0 ? noise_sigma_dn_ * rng.Normal() : 0.0;
        row[u][c] = cv::saturate_cast<uchar>(value[c] + noise);
      }
    }
  }
  return frame;
}

cv::Mat Renderer::RenderPart(const PartGeometry& part, const PartLook& look,
                             const std::vector<PartPose>& poses, Rng& rng) const {
  THROWCAM_CHECK(!poses.empty(), "no pose to draw the part at");
  const Intrinsics& in = camera_.intrinsics;
  cv::Mat frame;
  AddNoise(frame, rng);
  cv::Rect region;
  for (const PartPose& pose : poses) {
    const cv::Rect b = PartPixelBounds(camera_, part, pose);
    if (b.area() == 0) continue;
    const cv::Rect r(b.x - 2, b.y - 2, b.width + 4, b.height + 4);
    region = region.area() == 0 ? r : (region | r);
  }
  region &= cv::Rect(0, 0, in.width_px, in.height_px);
  if (region.area() == 0) return frame;
  cv::Mat value = cv::Mat::zeros(region.size(), CV_64FC3);
  cv::Mat coverage = cv::Mat::zeros(region.size(), CV_64F);
  for (const PartPose& pose : poses) {
    const PartRaster raster = RasterPart(camera_, part, look, pose, view_.image, region);
    value += raster.value;
    coverage += raster.coverage;
  }
  value /= static_cast<double>(poses.size());
  // The plant hides the part where a surface is nearer than its bounding sphere's far side:
  // the share of the rays through that sphere it stops before the sphere's near side.
  const double bound = part.BoundingRadiusM();
  const Vec3 centre = camera_.pose.CamFromWorld(poses[poses.size() / 2].position_m);
  for (int j = 0; j < region.height; ++j) {
    const int v = region.y + j;
    auto* row = frame.ptr<cv::Vec3b>(v);
    const auto* bg_row = view_.image.ptr<cv::Vec3b>(v);
    const float* near_row = near_depth_.empty() ? nullptr : near_depth_.ptr<float>(v);
    const auto* value_row = value.ptr<cv::Vec3d>(j);
    const double* cover_row = coverage.ptr<double>(j);
    for (int i = 0; i < region.width; ++i) {
      if (cover_row[i] <= 0.0) continue;
      const int u = region.x + i;
      const double visible = near_row != nullptr && near_row[u] < centre.norm() + bound
                                 ? VisibleShare(u, v, centre, bound)
                                 : 1.0;
      for (int c = 0; c < 3; ++c) {
        const double shown = bg_row[u][c] + visible * (value_row[i][c] - bg_row[u][c]);
        const double noise = noise_sigma_dn_ > 0 ? noise_sigma_dn_ * rng.Normal() : 0.0;
        row[u][c] = cv::saturate_cast<uchar>(shown + noise);
      }
    }
  }
  return frame;
}

double Renderer::PixelCoverage(int u, int v, const Vec3& c, double r) const {
  // The pixel's rays as an affine map of its offsets (a, b) in [-1/2, 1/2]^2: exact for a lens
  // without distortion, to second order in the pixel size with one.
  const Intrinsics& in = camera_.intrinsics;
  Vec3 d0;
  Vec3 eu;
  Vec3 ev;
  if (ray_lut_.empty()) {
    d0 = Vec3((u - in.cx_px) / in.fx_px, (v - in.cy_px) / in.fy_px, 1.0);
    eu = Vec3(1.0 / in.fx_px, 0.0, 0.0);
    ev = Vec3(0.0, 1.0 / in.fy_px, 0.0);
  } else {
    const Vec2 centre = Ray(u, v);
    d0 = Vec3(centre.x(), centre.y(), 1.0);
    const Vec2 du = Ray(u + 0.5, v) - Ray(u - 0.5, v);
    const Vec2 dv = Ray(u, v + 0.5) - Ray(u, v - 0.5);
    eu = Vec3(du.x(), du.y(), 0.0);
    ev = Vec3(dv.x(), dv.y(), 0.0);
  }
  // The cone Q(d) = d^T (c c^T - k I) d >= 0 (see InsideOutline) in the pixel's offsets.
  Mat3 E;
  E << eu, ev, d0;
  const Mat3 K = c * c.transpose() - (c.squaredNorm() - r * r) * Mat3::Identity();
  return ConicPixelCoverage(E.transpose() * K * E, kCoverageRows);
}

double Renderer::VisibleShare(int u, int v, const Vec3& c, double r) const {
  const int n = std::max(4, options_.supersampling);
  const Vec3 origin = camera_.pose.Center();
  const Mat3 world_from_cam = camera_.pose.rotation.transpose();
  int hits = 0;
  int hidden = 0;
  for (int sy = 0; sy < n; ++sy) {
    for (int sx = 0; sx < n; ++sx) {
      const Vec2 xy = Ray(u + (sx + 0.5) / n - 0.5, v + (sy + 0.5) / n - 0.5);
      const Vec3 d(xy.x(), xy.y(), 1.0);
      const double dc = d.dot(c);
      const double dd = d.squaredNorm();
      const double disc = dc * dc - dd * (c.squaredNorm() - r * r);
      if (disc < 0) continue;
      // The distance to the ball's near side along the unit ray.
      const double t = (dc - std::sqrt(disc)) / std::sqrt(dd);
      ++hits;
      if (view_.world->Occluded(origin, world_from_cam * d.normalized(), t)) ++hidden;
    }
  }
  if (hits == 0) {
    // A sliver between the sub-rays: the ray toward the ball's centre decides.
    const double t = c.norm() - r;
    return view_.world->Occluded(origin, world_from_cam * c.normalized(), t) ? 0.0 : 1.0;
  }
  return 1.0 - static_cast<double>(hidden) / hits;
}

void Renderer::AddNoise(cv::Mat& frame, Rng& rng) const {
  if (!noise_bank_) {
    view_.image.copyTo(frame);
    return;
  }
  const Intrinsics& in = camera_.intrinsics;
  const cv::Mat& bank = (*noise_bank_)[rng.Bits() % noise_bank_->size()];
  const int ox = static_cast<int>(rng.Bits() % kBankPad);
  const int oy = static_cast<int>(rng.Bits() % kBankPad);
  cv::Mat sum;
  cv::add(background16_, bank(cv::Rect(ox, oy, in.width_px, in.height_px)), sum);
  sum.convertTo(frame, CV_8UC3);
}

}  // namespace throwcam

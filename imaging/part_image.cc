#include "imaging/part_image.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "imaging/polygon_coverage.h"

namespace throwcam {
namespace {

// Rim samples of a cylinder's outline, and straight edges cut into pieces so that a lens's
// distortion bends them as it bends the part's edges.
constexpr int kRimSamples = 96;
constexpr int kEdgePieces = 4;
// Nearer than this to the camera's plane is not in front of it.
constexpr double kMinDepthM = 1e-6;

Vec3 Bgr(const std::array<int, 3>& rgb) { return Vec3(rgb[2], rgb[1], rgb[0]); }

double Lambert(const PartLook& look, const Vec3& normal_world) {
  const Vec3 light = look.light_direction.normalized();
  return look.ambient + (1.0 - look.ambient) * std::max(0.0, normal_world.dot(light));
}

// Andrew's monotone chain: the convex hull, counter-clockwise in (u, v).
std::vector<Vec2> ConvexHull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  const auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Vec2> hull(2 * points.size());
  size_t k = 0;
  for (const Vec2& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

// The part's surface as the camera sees it: the outline, the flat faces that face the camera
// with their shades, and for a cylinder its side.
struct PartProjection {
  bool in_front = false;
  std::vector<Vec2> silhouette;
  std::vector<std::vector<Vec2>> faces;
  std::vector<Vec3> face_bgr;  // shaded
  bool side = false;           // a cylinder: the silhouette less its faces is the side
};

class Projector {
 public:
  Projector(const Camera& camera, const PartPose& pose)
      : camera_(camera), rotation_(pose.orientation.normalized().toRotationMatrix()),
        position_(pose.position_m) {}

  Vec3 World(const Vec3& body) const { return position_ + rotation_ * body; }
  // The pixel of a body point; false when it is not in front of the camera.
  bool Pixel(const Vec3& body, Vec2* pixel) const {
    const Vec3 p = camera_.pose.CamFromWorld(World(body));
    if (!(p.z() > kMinDepthM)) return false;
    *pixel = camera_.intrinsics.PixelFromNormalized(Vec2(p.x() / p.z(), p.y() / p.z()));
    return true;
  }
  Vec3 CameraInBody() const { return rotation_.transpose() * (camera_.pose.Center() - position_); }
  const Mat3& rotation() const { return rotation_; }

 private:
  const Camera& camera_;
  Mat3 rotation_;
  Vec3 position_;
};

PartProjection ProjectPart(const Camera& camera, const PartGeometry& part, const PartLook& look,
                           const PartPose& pose) {
  THROWCAM_CHECK(static_cast<int>(look.face_rgb.size()) == part.FaceCount(), "the look has",
                 look.face_rgb.size(), "face colours for", part.FaceCount(), "faces");
  const Projector projector(camera, pose);
  const Vec3 eye = projector.CameraInBody();
  PartProjection out;
  std::vector<Vec2> all;
  const auto add = [&](const Vec3& body, std::vector<Vec2>* polygon) {
    Vec2 px;
    if (!projector.Pixel(body, &px)) return false;
    polygon->push_back(px);
    return true;
  };
  if (part.kind == PartKind::kCylinder) {
    const double r = part.radius_m;
    const double h = 0.5 * part.length_m;
    // Samples from the direction the camera looks from, so that none turns with the roll.
    const double phi0 = std::hypot(eye.x(), eye.y()) > 0 ? std::atan2(eye.y(), eye.x()) : 0.0;
    std::vector<Vec2> rims[2];
    for (int side = 0; side < 2; ++side) {
      const double z = side == 0 ? h : -h;
      for (int k = 0; k < kRimSamples; ++k) {
        const double phi = phi0 + 2.0 * kPi * k / kRimSamples;
        if (!add(Vec3(r * std::cos(phi), r * std::sin(phi), z), &rims[side])) return {};
      }
      all.insert(all.end(), rims[side].begin(), rims[side].end());
    }
    for (int side = 0; side < 2; ++side) {
      const double s = side == 0 ? 1.0 : -1.0;
      if (s * eye.z() <= h) continue;
      out.faces.push_back(rims[side]);
      out.face_bgr.push_back(Lambert(look, projector.rotation() * Vec3(0, 0, s)) *
                             Bgr(look.face_rgb[1 + side]));
    }
    out.side = std::hypot(eye.x(), eye.y()) > r;
  } else {
    const Vec3 half = 0.5 * part.edges_m;
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = 0; side < 2; ++side) {
        const double s = side == 0 ? 1.0 : -1.0;
        // Its four corners in order: the two other axes' signs around the square.
        const int a = (axis + 1) % 3;
        const int b = (axis + 2) % 3;
        Vec3 corners[4];
        const double signs[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
        for (int c = 0; c < 4; ++c) {
          corners[c][axis] = s * half[axis];
          corners[c][a] = signs[c][0] * half[a];
          corners[c][b] = signs[c][1] * half[b];
        }
        std::vector<Vec2> polygon;
        for (int c = 0; c < 4; ++c) {
          for (int piece = 0; piece < kEdgePieces; ++piece) {
            const double t = static_cast<double>(piece) / kEdgePieces;
            if (!add((1 - t) * corners[c] + t * corners[(c + 1) % 4], &polygon)) return {};
          }
        }
        all.insert(all.end(), polygon.begin(), polygon.end());
        if (s * eye[axis] <= half[axis]) continue;
        Vec3 normal = Vec3::Zero();
        normal[axis] = s;
        out.faces.push_back(std::move(polygon));
        out.face_bgr.push_back(Lambert(look, projector.rotation() * normal) *
                               Bgr(look.face_rgb[2 * axis + side]));
      }
    }
  }
  out.silhouette = ConvexHull(std::move(all));
  out.in_front = true;
  return out;
}

// The cylinder side's shade along the ray through pixel (u, v): the normal where the ray meets
// the side, or where it passes nearest the axis when it misses (the outline's normal there).
Vec3 SideShade(const Camera& camera, const PartGeometry& part, const PartLook& look,
               const PartPose& pose, double u, double v) {
  const Intrinsics& in = camera.intrinsics;
  const Vec2 xy = in.Undistort(Vec2((u - in.cx_px) / in.fx_px, (v - in.cy_px) / in.fy_px));
  const Mat3 body_from_world = pose.orientation.normalized().toRotationMatrix().transpose();
  const Vec3 d = body_from_world * (camera.pose.rotation.transpose() * Vec3(xy.x(), xy.y(), 1.0));
  const Vec3 o = body_from_world * (camera.pose.Center() - pose.position_m);
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = 2.0 * (o.x() * d.x() + o.y() * d.y());
  const double c = o.x() * o.x() + o.y() * o.y() - part.radius_m * part.radius_m;
  const double disc = b * b - 4.0 * a * c;
  const double t = a > 0 ? (disc >= 0 ? (-b - std::sqrt(disc)) / (2.0 * a) : -b / (2.0 * a)) : 0.0;
  const Vec3 at = o + t * d;
  Vec3 normal(at.x(), at.y(), 0.0);
  normal = normal.norm() > 0 ? normal.normalized() : Vec3::UnitX();
  return Lambert(look, pose.orientation.normalized() * normal) * Bgr(look.face_rgb[0]);
}

}  // namespace

PartGeometry PartGeometry::Cylinder(double radius_m, double length_m) {
  PartGeometry g;
  g.kind = PartKind::kCylinder;
  g.radius_m = radius_m;
  g.length_m = length_m;
  return g;
}

PartGeometry PartGeometry::Box(const Vec3& edges_m) {
  PartGeometry g;
  g.kind = PartKind::kBox;
  g.edges_m = edges_m;
  return g;
}

double PartGeometry::BoundingRadiusM() const {
  return kind == PartKind::kCylinder ? std::hypot(radius_m, 0.5 * length_m) : 0.5 * edges_m.norm();
}

std::vector<Vec2> PartSilhouette(const Camera& camera, const PartGeometry& part,
                                 const PartPose& pose) {
  PartLook look;
  look.face_rgb.assign(static_cast<size_t>(part.FaceCount()), {0, 0, 0});
  return ProjectPart(camera, part, look, pose).silhouette;
}

cv::Rect PartPixelBounds(const Camera& camera, const PartGeometry& part, const PartPose& pose) {
  return PolygonPixelBounds(PartSilhouette(camera, part, pose));
}

PartRaster RasterPart(const Camera& camera, const PartGeometry& part, const PartLook& look,
                      const PartPose& pose, const cv::Mat& background, const cv::Rect& roi) {
  const Intrinsics& in = camera.intrinsics;
  THROWCAM_CHECK(background.type() == CV_8UC3 && background.cols == in.width_px &&
                     background.rows == in.height_px,
                 "the background must be", in.width_px, "x", in.height_px, "BGR");
  PartRaster out;
  out.roi = roi & cv::Rect(0, 0, in.width_px, in.height_px);
  out.coverage = cv::Mat::zeros(out.roi.size(), CV_64F);
  background(out.roi).convertTo(out.value, CV_64FC3);
  if (out.roi.area() == 0) return out;
  const PartProjection projection = ProjectPart(camera, part, look, pose);
  if (!projection.in_front) return out;
  std::vector<cv::Mat> faces(projection.faces.size());
  cv::Mat faces_sum = cv::Mat::zeros(out.roi.size(), CV_64F);
  for (size_t f = 0; f < faces.size(); ++f) {
    AddPolygonCoverage(projection.faces[f], out.roi, faces[f]);
    faces_sum += faces[f];
  }
  cv::Mat silhouette;
  if (projection.side) {
    AddPolygonCoverage(projection.silhouette, out.roi, silhouette);
  } else {
    silhouette = cv::min(faces_sum, 1.0);
  }
  for (int j = 0; j < out.roi.height; ++j) {
    auto* value = out.value.ptr<cv::Vec3d>(j);
    const double* cover = silhouette.ptr<double>(j);
    const double* face_cover = faces_sum.ptr<double>(j);
    double* coverage = out.coverage.ptr<double>(j);
    for (int i = 0; i < out.roi.width; ++i) {
      if (cover[i] <= 0.0) continue;
      coverage[i] = cover[i];
      Vec3 sum = (1.0 - cover[i]) * Vec3(value[i][0], value[i][1], value[i][2]);
      for (size_t f = 0; f < faces.size(); ++f) {
        const double share = faces[f].at<double>(j, i);
        if (share > 0) sum += share * projection.face_bgr[f];
      }
      const double side = projection.side ? std::max(0.0, cover[i] - face_cover[i]) : 0.0;
      if (side > 0) {
        sum += side * SideShade(camera, part, look, pose, out.roi.x + i, out.roi.y + j);
      }
      value[i] = cv::Vec3d(sum.x(), sum.y(), sum.z());
    }
  }
  return out;
}

PartRaster RasterPart(const Camera& camera, const PartGeometry& part, const PartLook& look,
                      const PartPose& pose, const cv::Mat& background, int margin_px) {
  cv::Rect bounds = PartPixelBounds(camera, part, pose);
  if (bounds.area() > 0) {
    bounds = cv::Rect(bounds.x - margin_px, bounds.y - margin_px, bounds.width + 2 * margin_px,
                      bounds.height + 2 * margin_px);
  }
  return RasterPart(camera, part, look, pose, background, bounds);
}

}  // namespace throwcam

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

// Convex polygons in the camera's normalized image plane (x/z, y/z), counter-clockwise: where a
// mesh's hidden surfaces are removed (straight there, whatever the lens).
using Polygon = std::vector<Vec2>;

double SignedArea(const Polygon& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& w = p[(i + 1) % p.size()];
    a += u.x() * w.y() - w.x() * u.y();
  }
  return 0.5 * a;
}

Vec2 Centroid(const Polygon& p) {
  Vec2 c = Vec2::Zero();
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& w = p[(i + 1) % p.size()];
    const double cross = u.x() * w.y() - w.x() * u.y();
    a += cross;
    c += cross * (u + w);
  }
  return c / (3.0 * a);
}

// The part of `p` left of the directed line a -> b (`left`), or right of it.
Polygon ClipToSide(const Polygon& p, const Vec2& a, const Vec2& b, bool left) {
  const Vec2 d = b - a;
  const auto side = [&](const Vec2& q) {
    const double s = d.x() * (q.y() - a.y()) - d.y() * (q.x() - a.x());
    return left ? s : -s;
  };
  Polygon out;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& w = p[(i + 1) % p.size()];
    const double su = side(u);
    const double sw = side(w);
    if (su >= 0) out.push_back(u);
    if ((su >= 0) != (sw >= 0)) out.push_back(u + (su / (su - sw)) * (w - u));
  }
  return out;
}

// Overlaps smaller than this (normalized units squared: about 1e-8 of a pixel) are edges shared.
constexpr double kMinOverlap = 1e-14;

// `p` less the convex triangle `t`: up to three convex pieces, each outside one of its edges.
void Subtract(const Polygon& p, const std::array<Vec2, 3>& t, std::vector<Polygon>* out) {
  Polygon rest = p;
  for (int e = 0; e < 3 && rest.size() >= 3; ++e) {
    Polygon outside = ClipToSide(rest, t[e], t[(e + 1) % 3], false);
    if (outside.size() >= 3 && SignedArea(outside) > kMinOverlap) out->push_back(std::move(outside));
    rest = ClipToSide(rest, t[e], t[(e + 1) % 3], true);
  }
}

Polygon Overlap(const Polygon& p, const std::array<Vec2, 3>& t) {
  Polygon q = p;
  for (int e = 0; e < 3 && q.size() >= 3; ++e) q = ClipToSide(q, t[e], t[(e + 1) % 3], true);
  return q;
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

// A mesh's triangles that face the camera, each less what nearer ones hide, as pixel polygons
// with their shades; every projected point into `all` (for the outline). False when a vertex is
// not in front of the camera.
bool ProjectMesh(const Camera& camera, const TriangleMesh& mesh, const PartLook& look,
                 const Projector& projector, PartProjection* out, std::vector<Vec2>* all) {
  std::vector<Vec3> in_camera(mesh.vertices.size());
  std::vector<Vec2> normalized(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3 p = camera.pose.CamFromWorld(projector.World(mesh.vertices[i]));
    if (!(p.z() > kMinDepthM)) return false;
    in_camera[i] = p;
    normalized[i] = Vec2(p.x() / p.z(), p.y() / p.z());
  }
  const auto pixel = [&](const Vec2& xy) { return camera.intrinsics.PixelFromNormalized(xy); };
  struct Facing {
    size_t triangle;
    std::array<Vec2, 3> corners;  // counter-clockwise
    Vec3 normal;                  // camera frame, outward
    double offset;                // the plane: normal . p = offset
  };
  std::vector<Facing> facing;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3& a = in_camera[tri[0]];
    const Vec3 n = (in_camera[tri[1]] - a).cross(in_camera[tri[2]] - a);
    // Every edge into the outline (cut as the box's are, for the lens to bend).
    for (int e = 0; e < 3; ++e) {
      const Vec2& u = normalized[tri[static_cast<size_t>(e)]];
      const Vec2& w = normalized[tri[static_cast<size_t>((e + 1) % 3)]];
      for (int piece = 0; piece < kEdgePieces; ++piece) {
        all->push_back(pixel(u + (static_cast<double>(piece) / kEdgePieces) * (w - u)));
      }
    }
    if (!(n.dot(a) < 0)) continue;  // seen from behind, or edge on
    Facing f{t, {normalized[tri[0]], normalized[tri[1]], normalized[tri[2]]}, n, n.dot(a)};
    const Polygon corners(f.corners.begin(), f.corners.end());
    if (SignedArea(corners) < 0) std::swap(f.corners[1], f.corners[2]);
    if (std::abs(SignedArea(corners)) <= kMinOverlap) continue;
    facing.push_back(f);
  }
  // The depth along the ray through a normalized point to a facing triangle's plane.
  const auto depth = [](const Facing& f, const Vec2& xy) {
    return f.offset / f.normal.dot(Vec3(xy.x(), xy.y(), 1.0));
  };
  const Mat3 world_from_camera = camera.pose.rotation.transpose();
  for (const Facing& f : facing) {
    std::vector<Polygon> pieces = {Polygon(f.corners.begin(), f.corners.end())};
    for (const Facing& g : facing) {
      if (&g == &f) continue;
      const Polygon overlap = Overlap(Polygon(f.corners.begin(), f.corners.end()), g.corners);
      if (overlap.size() < 3 || SignedArea(overlap) <= kMinOverlap) continue;
      const Vec2 at = Centroid(overlap);
      if (!(depth(g, at) < depth(f, at))) continue;  // g is behind f there
      std::vector<Polygon> left;
      for (const Polygon& p : pieces) {
        const Polygon o = Overlap(p, g.corners);
        if (o.size() < 3 || SignedArea(o) <= kMinOverlap) {
          left.push_back(p);
        } else {
          Subtract(p, g.corners, &left);
        }
      }
      pieces = std::move(left);
      if (pieces.empty()) break;
    }
    if (pieces.empty()) continue;
    const Vec3 normal_world = (world_from_camera * f.normal).normalized();
    const Vec3 shade = Lambert(look, normal_world) * Bgr(look.face_rgb[f.triangle]);
    for (const Polygon& p : pieces) {
      std::vector<Vec2> drawn;
      for (size_t i = 0; i < p.size(); ++i) {
        const Vec2& u = p[i];
        const Vec2& w = p[(i + 1) % p.size()];
        for (int piece = 0; piece < kEdgePieces; ++piece) {
          drawn.push_back(pixel(u + (static_cast<double>(piece) / kEdgePieces) * (w - u)));
        }
      }
      out->faces.push_back(std::move(drawn));
      out->face_bgr.push_back(shade);
    }
  }
  return true;
}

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
  } else if (part.kind == PartKind::kMesh) {
    if (!ProjectMesh(camera, *part.mesh, look, projector, &out, &all)) return {};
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

PartGeometry PartGeometry::Mesh(const TriangleMesh& mesh) {
  THROWCAM_CHECK(!mesh.triangles.empty(), "a mesh part needs triangles");
  double volume = 0;
  for (const auto& t : mesh.triangles) {
    for (std::uint32_t i : t) THROWCAM_CHECK(i < mesh.vertices.size(), "a triangle's vertex", i, "is not in the mesh");
    volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  THROWCAM_CHECK(volume != 0, "a mesh part must enclose a volume");
  TriangleMesh outward = mesh;
  if (volume < 0) {
    for (auto& t : outward.triangles) std::swap(t[1], t[2]);
  }
  PartGeometry g;
  g.kind = PartKind::kMesh;
  g.mesh = std::make_shared<const TriangleMesh>(std::move(outward));
  return g;
}

double PartGeometry::BoundingRadiusM() const {
  switch (kind) {
    case PartKind::kCylinder:
      return std::hypot(radius_m, 0.5 * length_m);
    case PartKind::kBox:
      return 0.5 * edges_m.norm();
    case PartKind::kMesh: {
      double r = 0;
      for (const Vec3& v : mesh->vertices) r = std::max(r, v.norm());
      return r;
    }
  }
  return 0;
}

int PartGeometry::FaceCount() const {
  switch (kind) {
    case PartKind::kCylinder:
      return 3;
    case PartKind::kBox:
      return 6;
    case PartKind::kMesh:
      return static_cast<int>(mesh->triangles.size());
  }
  return 0;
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

cv::Mat PartCoverage(const Camera& camera, const PartGeometry& part, const PartPose& pose,
                     const cv::Rect& roi) {
  cv::Mat coverage = cv::Mat::zeros(roi.size(), CV_64F);
  if (part.kind != PartKind::kMesh) {
    AddPolygonCoverage(PartSilhouette(camera, part, pose), roi, coverage);
    return coverage;
  }
  PartLook look;
  look.face_rgb.assign(static_cast<size_t>(part.FaceCount()), {0, 0, 0});
  const PartProjection projection = ProjectPart(camera, part, look, pose);
  for (const std::vector<Vec2>& face : projection.faces) AddPolygonCoverage(face, roi, coverage);
  return cv::min(coverage, 1.0);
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

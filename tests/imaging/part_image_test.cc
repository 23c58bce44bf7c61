#include "imaging/part_image.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"
#include "imaging/plant_view.h"
#include "imaging/polygon_coverage.h"
#include "imaging/renderer.h"
#include "tests/imaging/part_meshes.h"
#include "world/world.h"

namespace throwcam {
namespace {

// An independent truth for a pixel's share: the polygon clipped to the pixel's square
// (Sutherland-Hodgman, four half-planes), its area by the shoelace formula. Clipping a simple
// polygon against a convex window keeps its area even where the output has degenerate edges.
double ClippedArea(std::vector<Vec2> poly, double u0, double v0, double u1, double v1) {
  const auto clip = [&](auto inside, auto cut) {
    std::vector<Vec2> out;
    for (size_t i = 0; i < poly.size(); ++i) {
      const Vec2& a = poly[i];
      const Vec2& b = poly[(i + 1) % poly.size()];
      if (inside(b)) {
        if (!inside(a)) out.push_back(cut(a, b));
        out.push_back(b);
      } else if (inside(a)) {
        out.push_back(cut(a, b));
      }
    }
    poly = out;
  };
  const auto at_u = [](double u) {
    return [u](const Vec2& a, const Vec2& b) {
      const double t = (u - a.x()) / (b.x() - a.x());
      return Vec2(u, a.y() + t * (b.y() - a.y()));
    };
  };
  const auto at_v = [](double v) {
    return [v](const Vec2& a, const Vec2& b) {
      const double t = (v - a.y()) / (b.y() - a.y());
      return Vec2(a.x() + t * (b.x() - a.x()), v);
    };
  };
  clip([&](const Vec2& p) { return p.x() >= u0; }, at_u(u0));
  if (!poly.empty()) clip([&](const Vec2& p) { return p.x() <= u1; }, at_u(u1));
  if (!poly.empty()) clip([&](const Vec2& p) { return p.y() >= v0; }, at_v(v0));
  if (!poly.empty()) clip([&](const Vec2& p) { return p.y() <= v1; }, at_v(v1));
  double area = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return std::abs(area) / 2;
}

TEST(PolygonCoverage, EveryPixelsShareIsThePolygonClippedToIt) {
  Rng rng(3, 0);
  for (int trial = 0; trial < 40; ++trial) {
    // A star-shaped (simple, often concave) polygon about a random centre, some of it outside
    // the roi.
    const Vec2 centre(20 + rng.Symmetric(8), 15 + rng.Symmetric(8));
    const int n = 3 + trial % 9;
    std::vector<Vec2> poly;
    for (int k = 0; k < n; ++k) {
      const double angle = 2 * kPi * (k + 0.4 * rng.Uniform(0, 1)) / n;
      const double radius = 3 + 10 * rng.Uniform(0, 1);
      poly.push_back(centre + radius * Vec2(std::cos(angle), std::sin(angle)));
    }
    if (trial % 2) std::reverse(poly.begin(), poly.end());
    const cv::Rect roi(10, 5, 24, 20);
    cv::Mat coverage;
    AddPolygonCoverage(poly, roi, coverage);
    for (int j = 0; j < roi.height; ++j) {
      for (int i = 0; i < roi.width; ++i) {
        const double u = roi.x + i;
        const double v = roi.y + j;
        ASSERT_NEAR(coverage.at<double>(j, i), ClippedArea(poly, u - 0.5, v - 0.5, u + 0.5, v + 0.5),
                    1e-12)
            << "trial " << trial << " pixel " << u << ", " << v;
      }
    }
  }
}

TEST(PolygonCoverage, SumsToTheAreaAndAddsToWhatIsThere) {
  const std::vector<Vec2> triangle = {{2.3, 1.7}, {17.9, 4.2}, {6.1, 13.6}};
  const double area = 0.5 * std::abs((17.9 - 2.3) * (13.6 - 1.7) - (6.1 - 2.3) * (4.2 - 1.7));
  const cv::Rect roi(0, 0, 20, 16);
  cv::Mat coverage = cv::Mat::ones(roi.size(), CV_64F);
  AddPolygonCoverage(triangle, roi, coverage);
  EXPECT_NEAR(cv::sum(coverage)[0] - roi.area(), area, 1e-10);
  EXPECT_EQ(PolygonPixelBounds(triangle), cv::Rect(2, 2, 17, 13));
}

struct PartScene {
  Camera camera;
  cv::Mat background;
};

PartScene PartSceneOf() {
  PartScene s;
  s.camera.intrinsics = Intrinsics::Ideal(SensorOptions{});
  s.camera.pose = CameraPose::LookAt(Vec3(0.2, -0.3, 0.4), Vec3(0, 1.0, 0.2));
  s.background = cv::Mat(480, 752, CV_8UC3, cv::Scalar(120, 110, 100));
  return s;
}

PartLook FaceLook(const PartGeometry& part) {
  PartLook look;
  const std::array<int, 3> colours[6] = {{200, 60, 40}, {40, 200, 60}, {60, 40, 200},
                                         {200, 200, 40}, {40, 200, 200}, {200, 40, 200}};
  for (int f = 0; f < part.FaceCount(); ++f) look.face_rgb.push_back(colours[f % 6]);
  return look;
}

// The part as a triangle mesh in the world, for Embree to cast rays at.
TriangleMesh WorldMesh(const PartGeometry& part, const PartPose& pose) {
  TriangleMesh mesh;
  const auto add = [&](const Vec3& body) {
    mesh.vertices.push_back(pose.position_m + pose.orientation * body);
    return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  };
  if (part.kind == PartKind::kMesh) {
    for (const Vec3& v : part.mesh->vertices) add(v);
    mesh.triangles = part.mesh->triangles;
    return mesh;
  }
  if (part.kind == PartKind::kBox) {
    const Vec3 h = 0.5 * part.edges_m;
    for (int i = 0; i < 8; ++i) {
      add(Vec3(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z()));
    }
    const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
      mesh.triangles.push_back({q[0], q[1], q[2]});
      mesh.triangles.push_back({q[0], q[2], q[3]});
    }
    return mesh;
  }
  const int n = 2048;
  const double h = 0.5 * part.length_m;
  const std::uint32_t top = add(Vec3(0, 0, h));
  const std::uint32_t bottom = add(Vec3(0, 0, -h));
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    add(Vec3(part.radius_m * std::cos(a), part.radius_m * std::sin(a), h));
    add(Vec3(part.radius_m * std::cos(a), part.radius_m * std::sin(a), -h));
  }
  for (int k = 0; k < n; ++k) {
    const std::uint32_t a0 = 2 + 2 * k;
    const std::uint32_t a1 = 2 + 2 * ((k + 1) % n);
    mesh.triangles.push_back({top, a0, a1});
    mesh.triangles.push_back({bottom, a1 + 1, a0 + 1});
    mesh.triangles.push_back({a0, a0 + 1, a1 + 1});
    mesh.triangles.push_back({a0, a1 + 1, a1});
  }
  return mesh;
}

// Drawn exactly, the part covers each pixel as a dense grid of rays cast at its mesh finds, and
// a pixel it covers wholly has the shade of the surface the pixel's ray meets.
TEST(PartImage, CoverageAndShadeAreWhatRaysCastAtItsMeshFind) {
  const PartScene s = PartSceneOf();
  Rng rng(11, 0);
  for (const PartGeometry& part :
       {PartGeometry::Cylinder(0.01, 0.06), PartGeometry::Box(Vec3(0.04, 0.03, 0.015)),
        PartGeometry::Mesh(LBracketMesh())}) {
    const PartLook look = FaceLook(part);
    const bool mesh = part.kind == PartKind::kMesh;
    int self_hidden = 0;
    // The bracket's legs hide each other from many sides: more turns of it.
    for (int trial = 0; trial < (mesh ? 8 : 4); ++trial) {
      PartPose pose;
      pose.position_m = Vec3(rng.Symmetric(0.1), 0.9 + rng.Symmetric(0.1), 0.2 + rng.Symmetric(0.1));
      pose.orientation = Quat(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal()).normalized();
      const PartRaster raster = RasterPart(s.camera, part, look, pose, s.background);
      ASSERT_GT(raster.roi.area(), 100);
      World world;
      const TriangleMesh in_world = WorldMesh(part, pose);
      if (mesh) {
        // Each triangle its own surface: the ray's hit names the triangle.
        for (const auto& t : in_world.triangles) {
          TriangleMesh one;
          for (std::uint32_t i : t) one.vertices.push_back(in_world.vertices[i]);
          one.triangles.push_back({0, 1, 2});
          world.AddMesh(world.AddSurface(Surface{"face", Vec3(128, 128, 128), std::nullopt}), one);
        }
      } else {
        world.AddMesh(world.AddSurface(Surface{"part", Vec3(128, 128, 128), std::nullopt}), in_world);
      }
      world.Commit();
      const int n = 32;  // n x n rays per edge pixel
      double worst = 0;
      double area_rays = 0;
      double area_exact = 0;
      int whole = 0;
      for (int j = 0; j < raster.roi.height; ++j) {
        for (int i = 0; i < raster.roi.width; ++i) {
          const int u = raster.roi.x + i;
          const int v = raster.roi.y + j;
          const double exact = raster.coverage.at<double>(j, i);
          const bool centre_hit =
              world.Occluded(s.camera.pose.Center(), PixelRay(s.camera, u, v), 10.0);
          // Wholly in or out: the centre's ray agrees (the dense grid only where an edge is).
          if (exact == 0.0 || exact == 1.0) {
            EXPECT_EQ(centre_hit, exact == 1.0) << "pixel " << u << ", " << v;
            area_rays += exact;
            area_exact += exact;
            if (exact == 0.0) continue;
          }
          int hits = 0;
          for (int sy = 0; sy < n && exact < 1.0; ++sy) {
            for (int sx = 0; sx < n; ++sx) {
              const Vec3 dir = PixelRay(s.camera, u + (sx + 0.5) / n - 0.5, v + (sy + 0.5) / n - 0.5);
              if (world.Occluded(s.camera.pose.Center(), dir, 10.0)) ++hits;
            }
          }
          if (exact < 1.0) {
            const double rays = static_cast<double>(hits) / (n * n);
            worst = std::max(worst, std::abs(rays - exact));
            area_rays += rays;
            area_exact += exact;
            continue;
          }
          // Wholly covered by one face (its corners' rays and its centre's meet the same one):
          // the shade of the surface the centre ray meets.
          const auto face_at = [&](double pu, double pv, Vec3* normal) {
            const auto hit = world.Intersect(s.camera.pose.Center(), PixelRay(s.camera, pu, pv));
            if (!hit) return -1;
            *normal = hit->normal;
            if (mesh) return hit->surface;
            const Vec3 b = pose.orientation.conjugate() * hit->normal;
            if (part.kind == PartKind::kBox) {
              int axis = 0;
              b.cwiseAbs().maxCoeff(&axis);
              return 2 * axis + (b[axis] > 0 ? 0 : 1);
            }
            if (std::abs(b.z()) > 0.999) return b.z() > 0 ? 1 : 2;
            return std::abs(b.z()) < 1e-3 ? 0 : -1;  // -1: the mesh's cap ring
          };
          Vec3 normal;
          const int face = face_at(u, v, &normal);
          Vec3 unused;
          if (face < 0 || face_at(u - 0.5, v - 0.5, &unused) != face ||
              face_at(u + 0.5, v - 0.5, &unused) != face ||
              face_at(u - 0.5, v + 0.5, &unused) != face ||
              face_at(u + 0.5, v + 0.5, &unused) != face) {
            continue;
          }
          const Vec3 light = look.light_direction.normalized();
          const double lit = look.ambient + (1 - look.ambient) * std::max(0.0, normal.dot(light));
          const auto& rgb = look.face_rgb[static_cast<size_t>(face)];
          const cv::Vec3d value = raster.value.at<cv::Vec3d>(j, i);
          // The mesh's 2048 facets against the exact side: their normals differ by 0.1 degree.
          EXPECT_NEAR(value[0], lit * rgb[2], 0.2);
          EXPECT_NEAR(value[1], lit * rgb[1], 0.2);
          EXPECT_NEAR(value[2], lit * rgb[0], 0.2);
          ++whole;
        }
      }
      EXPECT_GT(whole, 20);
      if (mesh) {
        // Whether the bracket hides part of itself here: its front faces' projected areas sum to
        // more than its silhouette's.
        double front = 0;
        for (const auto& t : in_world.triangles) {
          const Vec3& a = in_world.vertices[t[0]];
          const Vec3 normal = (in_world.vertices[t[1]] - a).cross(in_world.vertices[t[2]] - a);
          if (normal.dot(s.camera.pose.Center() - a) <= 0) continue;
          const Vec2 p0 = ProjectPoint(s.camera, a).pixel;
          const Vec2 p1 = ProjectPoint(s.camera, in_world.vertices[t[1]]).pixel;
          const Vec2 p2 = ProjectPoint(s.camera, in_world.vertices[t[2]]).pixel;
          front += 0.5 * std::abs((p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x());
        }
        if (front > 1.02 * area_exact) ++self_hidden;
      }
      // The rays' grid resolves 1/1024 of a pixel; a pixel's edge crossing them can differ by
      // about one row of them.
      EXPECT_LT(worst, 2.5 / n) << "trial " << trial;
      EXPECT_NEAR(area_rays, area_exact, 2e-3 * area_exact) << "trial " << trial;
    }
    // The bracket's turns include views where one leg hides part of the other.
    if (mesh) {
      EXPECT_GE(self_hidden, 2);
    }
  }
}

// A box given as a triangle mesh is drawn as the box is: its triangles' hidden-surface removal
// leaves the faces that face the camera, whole.
TEST(PartImage, AMeshBoxIsDrawnAsTheBoxIs) {
  const PartScene s = PartSceneOf();
  const Vec3 edges(0.04, 0.03, 0.015);
  const PartGeometry box = PartGeometry::Box(edges);
  const PartGeometry mesh = PartGeometry::Mesh(BoxMesh(edges));
  const PartLook box_look = FaceLook(box);
  PartLook mesh_look = box_look;
  mesh_look.face_rgb.clear();
  for (const auto& rgb : box_look.face_rgb) mesh_look.face_rgb.insert(mesh_look.face_rgb.end(), 2, rgb);
  Rng rng(3, 0);
  for (int trial = 0; trial < 10; ++trial) {
    PartPose pose;
    pose.position_m = Vec3(rng.Symmetric(0.1), 0.9 + rng.Symmetric(0.1), 0.2 + rng.Symmetric(0.1));
    pose.orientation = Quat(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal()).normalized();
    const PartRaster a = RasterPart(s.camera, box, box_look, pose, s.background);
    const PartRaster b = RasterPart(s.camera, mesh, mesh_look, pose, s.background, a.roi);
    ASSERT_GT(a.roi.area(), 100);
    EXPECT_LT(cv::norm(a.coverage, b.coverage, cv::NORM_INF), 1e-9) << "trial " << trial;
    EXPECT_LT(cv::norm(a.value, b.value, cv::NORM_INF), 1e-6) << "trial " << trial;
    EXPECT_LT(cv::norm(PartCoverage(s.camera, mesh, pose, a.roi), a.coverage, cv::NORM_INF), 1e-9);
  }
  // Wound inward, the mesh is turned outward.
  TriangleMesh inward = BoxMesh(edges);
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  PartPose pose;
  pose.position_m = Vec3(0.0, 0.9, 0.2);
  const PartRaster a = RasterPart(s.camera, mesh, mesh_look, pose, s.background);
  const PartRaster b = RasterPart(s.camera, PartGeometry::Mesh(inward), mesh_look, pose, s.background, a.roi);
  EXPECT_LT(cv::norm(a.value, b.value, cv::NORM_INF), 1e-9);
}

// Nothing in a cylinder's image turns with its roll about its own axis.
TEST(PartImage, ACylindersRollIsNotInItsImage) {
  const PartScene s = PartSceneOf();
  const PartGeometry part = PartGeometry::Cylinder(0.01, 0.06);
  const PartLook look = FaceLook(part);
  PartPose pose;
  pose.position_m = Vec3(0.03, 0.9, 0.25);
  pose.orientation = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 0.5).normalized()));
  PartPose rolled = pose;
  rolled.orientation = pose.orientation * Quat(Eigen::AngleAxisd(1.234, Vec3::UnitZ()));
  const PartRaster a = RasterPart(s.camera, part, look, pose, s.background);
  const PartRaster b = RasterPart(s.camera, part, look, rolled, s.background, a.roi);
  ASSERT_EQ(a.roi, b.roi);
  EXPECT_LT(cv::norm(a.value, b.value, cv::NORM_INF), 1e-9);
  EXPECT_LT(cv::norm(a.coverage, b.coverage, cv::NORM_INF), 1e-12);
  // A box's does.
  const PartGeometry box = PartGeometry::Box(Vec3(0.04, 0.03, 0.015));
  const PartRaster c = RasterPart(s.camera, box, FaceLook(box), pose, s.background);
  const PartRaster d = RasterPart(s.camera, box, FaceLook(box), rolled, s.background, c.roi);
  EXPECT_GT(cv::norm(c.value, d.value, cv::NORM_INF), 10.0);
}

TEST(PartImage, APartNotWhollyInFrontDrawsNothing) {
  const PartScene s = PartSceneOf();
  const PartGeometry part = PartGeometry::Box(Vec3(0.04, 0.03, 0.015));
  PartPose pose;
  pose.position_m = s.camera.pose.Center();  // the camera inside the part
  EXPECT_EQ(PartPixelBounds(s.camera, part, pose).area(), 0);
  const PartRaster r = RasterPart(s.camera, part, FaceLook(part), pose, s.background, cv::Rect(0, 0, 50, 40));
  EXPECT_EQ(cv::countNonZero(r.coverage), 0);
}

// The renderer's frame of a part is the drawn image plus the sensor's noise, rounded.
TEST(PartImage, TheRenderersFrameIsTheDrawnImageWithItsNoise) {
  const PartScene s = PartSceneOf();
  const PartGeometry part = PartGeometry::Cylinder(0.01, 0.06);
  const PartLook look = FaceLook(part);
  PartPose pose;
  pose.position_m = Vec3(0.0, 0.8, 0.2);
  pose.orientation = Quat(Eigen::AngleAxisd(1.1, Vec3(0.3, 1, 0.2).normalized()));
  const PartRaster raster = RasterPart(s.camera, part, look, pose, s.background);
  Renderer quiet(s.camera, ImageView(s.background), RenderOptions{}, 0.0, 5);
  Rng rng(1, 2);
  const cv::Mat frame = quiet.RenderPart(part, look, {pose}, rng);
  cv::Mat rounded;
  raster.value.convertTo(rounded, CV_8UC3);
  EXPECT_EQ(cv::norm(frame(raster.roi), rounded, cv::NORM_INF), 0.0);
  Renderer noisy(s.camera, ImageView(s.background), RenderOptions{}, 2.0, 5);
  cv::Mat diff;
  cv::Mat(noisy.RenderPart(part, look, {pose}, rng)(raster.roi)).convertTo(diff, CV_64FC3);
  diff -= raster.value;
  cv::Scalar mean, sd;
  cv::meanStdDev(diff.reshape(1), mean, sd);
  EXPECT_NEAR(sd[0], std::sqrt(4.0 + 1.0 / 12), 0.12);
  EXPECT_NEAR(mean[0], 0.0, 0.1);
}

}  // namespace
}  // namespace throwcam

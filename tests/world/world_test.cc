// The world's ray casting against independent truths (slab tests, closed-form cylinders),
// and mesh files written by the test read back through Assimp; bad files refused.
#include "world/world.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/random.h"
#include "world/build.h"
#include "world/generated_plant.h"
#include "world/mesh_file.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

// The entry distance of origin + t dir into a yawed box, by slabs in the box's own frame.
std::optional<double> SlabHit(const Vec3& center, const Vec3& size, double yaw, const Vec3& origin,
                              const Vec3& dir) {
  const Eigen::AngleAxisd to_box(-yaw, Vec3::UnitZ());
  const Vec3 o = to_box * (origin - center);
  const Vec3 d = to_box * dir;
  double lo = -INFINITY, hi = INFINITY;
  for (int k = 0; k < 3; ++k) {
    const double a = (-0.5 * size[k] - o[k]) / d[k];
    const double b = (0.5 * size[k] - o[k]) / d[k];
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  if (hi < lo || hi <= 0) return std::nullopt;
  return lo > 0 ? lo : hi;
}

TEST(World, RaysMeetAYawedBoxWhereSlabsSay) {
  const Vec3 center(0.4, 2.0, 0.3), size(0.5, 1.2, 0.8);
  const double yaw = DegToRad(27.0);
  World world;
  world.AddMesh(world.AddSurface({"box", Vec3(200, 90, 40), std::nullopt}),
                BoxMesh(center, size, yaw));
  world.Commit();
  Rng rng(3, 0);
  int hits = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 origin(rng.Uniform(-1, 1), rng.Uniform(-1, 0), rng.Uniform(-0.5, 1));
    const Vec3 target = center + Vec3(rng.Symmetric(0.5), rng.Symmetric(0.8), rng.Symmetric(0.6));
    const Vec3 dir = (target - origin).normalized();
    const std::optional<double> truth = SlabHit(center, size, yaw, origin, dir);
    const std::optional<WorldHit> hit = world.Intersect(origin, dir);
    // Rays that graze an edge within float precision may go either way.
    if (truth.has_value() != hit.has_value()) {
      const double t = truth ? *truth : hit->t_m;
      const Vec3 p = Eigen::AngleAxisd(-yaw, Vec3::UnitZ()) * (origin + t * dir - center);
      const Vec3 slack = (0.5 * size - p.cwiseAbs()).cwiseAbs();
      EXPECT_LT(slack.minCoeff(), 1e-5) << i;
      continue;
    }
    if (!truth) continue;
    ++hits;
    EXPECT_NEAR(hit->t_m, *truth, 2e-6) << i;
    EXPECT_EQ(world.Occluded(origin, dir, *truth + 1e-4), true) << i;
    EXPECT_EQ(world.Occluded(origin, dir, *truth - 1e-4), false) << i;
    EXPECT_LT(hit->normal.dot(dir), 0.0) << "the normal faces the ray's origin";
  }
  EXPECT_GT(hits, 1000);
}

// The ray streams answer as the single rays do: small (on the stack) and large (on the heap).
TEST(World, StreamsOfRaysAnswerAsSingleRays) {
  const Vec3 center(0.4, 2.0, 0.3), size(0.5, 1.2, 0.8);
  World world;
  world.AddMesh(world.AddSurface({"box", Vec3(200, 90, 40), std::nullopt}),
                BoxMesh(center, size, DegToRad(27.0)));
  world.Commit();
  Rng rng(4, 0);
  for (size_t n : {size_t{8}, size_t{300}}) {
    const Vec3 origin(rng.Uniform(-1, 1), rng.Uniform(-1, 0), rng.Uniform(-0.5, 1));
    std::vector<Vec3> dirs(n);
    std::vector<double> t_max(n);
    for (size_t i = 0; i < n; ++i) {
      dirs[i] = (center + Vec3(rng.Symmetric(0.5), rng.Symmetric(0.8), rng.Symmetric(0.6)) -
                 origin).normalized();
      t_max[i] = rng.Uniform(0.5, 3.5);
    }
    std::vector<std::optional<WorldHit>> hits(n);
    world.IntersectMany(origin, dirs, hits);
    std::unique_ptr<bool[]> occluded(new bool[n]);
    world.OccludedMany(origin, dirs, t_max, std::span<bool>(occluded.get(), n));
    int hit_count = 0;
    int occluded_count = 0;
    for (size_t i = 0; i < n; ++i) {
      const std::optional<WorldHit> single = world.Intersect(origin, dirs[i]);
      ASSERT_EQ(hits[i].has_value(), single.has_value()) << n << " " << i;
      if (single) {
        ++hit_count;
        EXPECT_NEAR(hits[i]->t_m, single->t_m, 1e-6) << n << " " << i;
        EXPECT_EQ(hits[i]->surface, single->surface);
      }
      EXPECT_EQ(occluded[i], world.Occluded(origin, dirs[i], t_max[i])) << n << " " << i;
      occluded_count += occluded[i] ? 1 : 0;
    }
    EXPECT_GT(hit_count, 0);
    EXPECT_GT(occluded_count, 0);
    EXPECT_LT(occluded_count, static_cast<int>(n)) << "some rays end before the box";
  }
}

TEST(World, CylindersAreCloseToTheirClosedFormAndTexturesAlternate) {
  CylinderSpec c;
  c.base_m = Vec3(0, 3, -1);
  c.radius_m = 0.2;
  c.height_m = 2.0;
  World world;
  TextureSpec checker{TexturePattern::kChecker, 0.1, {0, 0, 0}, "", nullptr};
  world.AddMesh(world.AddSurface({"pillar", Vec3(250, 250, 250), checker}), CylinderMesh(c, 96));
  world.Commit();
  for (double z : {-0.5, 0.0, 0.7}) {
    const auto hit = world.Intersect(Vec3(0, 0, z), Vec3(0, 1, 0));
    ASSERT_TRUE(hit.has_value());
    // 96 facets: the chord sits at most r (1 - cos(pi / 96)) inside the circle.
    EXPECT_NEAR(hit->t_m, 3.0 - 0.2, 0.2 * (1 - std::cos(kPi / 96)) + 1e-6);
  }
  // A checker of 0.1 m squares: colours alternate along the wall.
  const Vec3 a = world.Albedo(*world.Intersect(Vec3(0.0, 0, 0.05), Vec3(0, 1, 0)));
  const Vec3 b = world.Albedo(*world.Intersect(Vec3(0.0, 0, 0.15), Vec3(0, 1, 0)));
  EXPECT_NE(a, b);
}

TEST(World, AnEmptyPlantIsAFloorAndWallsAllAround) {
  const auto world = BuildWorld(PlantOptions{}, {});
  for (int i = 0; i < 64; ++i) {
    const double phi = 2 * kPi * i / 64;
    for (double up : {-0.6, 0.0, 0.6}) {
      const Vec3 dir = Vec3(std::cos(phi), std::sin(phi), up).normalized();
      EXPECT_TRUE(world->Intersect(Vec3::Zero(), dir).has_value()) << i;
    }
  }
  const auto down = world->Intersect(Vec3::Zero(), Vec3(0, 0, -1));
  ASSERT_TRUE(down.has_value());
  EXPECT_NEAR(down->t_m, 1.0, 1e-6);  // the floor at z = -1 m
  EXPECT_EQ(world->surfaces()[static_cast<size_t>(down->surface)].name, "floor");
}

TEST(GeneratedPlant, IsSeededAndKeepsClearOfTheFlight) {
  GeneratedPlantSpec spec;
  spec.seed = 9;
  spec.racks = 6;
  spec.crates = 40;
  std::vector<Vec3> flight;
  for (int i = 0; i <= 30; ++i) flight.push_back(Vec3(0, 0.1 * i, 0));
  const auto a = GeneratePlant(spec, FloorSpec{}, WallsSpec{}, flight, {206, 222, 60});
  const auto b = GeneratePlant(spec, FloorSpec{}, WallsSpec{}, flight, {206, 222, 60});
  ASSERT_EQ(a.size(), 46u);
  int own_hue = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].center_m, b[i].center_m);
    for (const Vec3& p : flight) {
      const double r = 0.5 * std::hypot(a[i].size_m.x(), a[i].size_m.y());
      EXPECT_GT(std::hypot(p.x() - a[i].center_m.x(), p.y() - a[i].center_m.y()) - r + 1e-9,
                0.0) << a[i].name;
    }
    const Vec3 c(a[i].color_rgb[0], a[i].color_rgb[1], a[i].color_rgb[2]);
    own_hue += (c.normalized() - Vec3(206, 222, 60).normalized()).norm() < 0.02;
  }
  EXPECT_GT(own_hue, 0) << "some clutter has the ball's own hue";
}

class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mesh_files_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(MeshFiles, AnObjAndABinaryStlWrittenHereReadBack) {
  // A unit tetrahedron as OBJ.
  std::ofstream(dir_ / "tet.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                     "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const TriangleMesh obj = LoadMeshFile((dir_ / "tet.obj").string());
  EXPECT_EQ(obj.triangles.size(), 4u);
  EXPECT_EQ(obj.vertices.size(), 4u);
  // A square of two triangles as binary STL.
  std::ofstream stl(dir_ / "square.stl", std::ios::binary);
  char header[80] = {};
  stl.write(header, 80);
  const std::uint32_t count = 2;
  stl.write(reinterpret_cast<const char*>(&count), 4);
  const float tris[2][12] = {{0, 0, 1, 0, 0, 0, 2, 0, 0, 2, 2, 0}, {0, 0, 1, 0, 0, 0, 2, 2, 0, 0, 2, 0}};
  for (const auto& t : tris) {
    stl.write(reinterpret_cast<const char*>(t), sizeof(t));
    const std::uint16_t attribute = 0;
    stl.write(reinterpret_cast<const char*>(&attribute), 2);
  }
  stl.close();
  const TriangleMesh square = LoadMeshFile((dir_ / "square.stl").string());
  EXPECT_EQ(square.triangles.size(), 2u);
  // Placed in a world: scaled, turned and moved; a ray finds it where it was put.
  MeshSpec spec;
  spec.position_m = Vec3(0, 3, -0.5);
  spec.scale = 0.5;
  spec.yaw_deg = 90;
  World world;
  world.AddMesh(world.AddSurface({"square", Vec3(1, 1, 1), std::nullopt}), Placed(square, spec));
  world.Commit();
  // The 2 x 2 square becomes 1 x 1 at z = -0.5, turned to x in [-1, 0], y in [3, 4].
  const auto hit = world.Intersect(Vec3(-0.5, 3.5, 1.0), Vec3(0, 0, -1));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t_m, 1.5, 1e-6);
  EXPECT_FALSE(world.Intersect(Vec3(0.5, 3.5, 1.0), Vec3(0, 0, -1)).has_value());
}

TEST_F(MeshFiles, BadMissingAndHugeFilesAreRefusedWithTheirNames) {
  auto message = [](const std::string& path) {
    try {
      LoadMeshFile(path);
    } catch (const MeshError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = (dir_ / "missing.stl").string();
  EXPECT_EQ(message(missing), missing + ": mesh file not found");
  std::ofstream(dir_ / "garbage.obj") << "this is not a mesh\n";
  EXPECT_NE(message((dir_ / "garbage.obj").string()).find("garbage.obj: "), std::string::npos);
  // A 100-byte binary STL whose header declares 10^8 triangles: refused from its header.
  std::ofstream huge(dir_ / "huge.stl", std::ios::binary);
  char header[80] = {};
  huge.write(header, 80);
  const std::uint32_t count = 100'000'000;
  huge.write(reinterpret_cast<const char*>(&count), 4);
  huge.write(header, 16);
  huge.close();
  EXPECT_NE(message((dir_ / "huge.stl").string())
                .find("declares 100000000 triangles, more than the limit of 2000000"),
            std::string::npos);
  std::ofstream(dir_ / "huge.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nelement face "
                                      "100000000\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_NE(message((dir_ / "huge.ply").string()).find("declares 100000000 faces"),
            std::string::npos);
}

// The page draws the plant from the world's own buffers: every mesh comes back as it was added,
// in order, with its surface.
TEST(World, GivesBackItsMeshesForDrawing) {
  World world;
  const int floor = world.AddSurface({"floor", Vec3(1, 2, 3), std::nullopt});
  const int crate = world.AddSurface({"crate", Vec3(4, 5, 6), std::nullopt});
  const TriangleMesh floor_mesh = FloorMesh(-1.0, 5.0);
  const TriangleMesh box = BoxMesh(Vec3(1.0, 2.0, 0.5), Vec3(0.4, 0.6, 0.8), 0.3);
  world.AddMesh(floor, floor_mesh);
  world.AddMesh(crate, box);
  world.Commit();
  const std::vector<WorldMesh> meshes = world.Meshes();
  ASSERT_EQ(meshes.size(), 2u);
  const std::array<const TriangleMesh*, 2> given = {&floor_mesh, &box};
  for (size_t m = 0; m < 2; ++m) {
    EXPECT_EQ(meshes[m].surface, static_cast<int>(m));
    ASSERT_EQ(meshes[m].xyz.size(), 3 * given[m]->vertices.size());
    ASSERT_EQ(meshes[m].triangles.size(), 3 * given[m]->triangles.size());
    for (size_t v = 0; v < given[m]->vertices.size(); ++v) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(meshes[m].xyz[3 * v + static_cast<size_t>(c)], given[m]->vertices[v][c], 1e-6);
      }
    }
    for (size_t t = 0; t < given[m]->triangles.size(); ++t) {
      for (size_t c = 0; c < 3; ++c) {
        EXPECT_EQ(meshes[m].triangles[3 * t + c], given[m]->triangles[t][c]);
      }
    }
  }
}

}  // namespace
}  // namespace throwcam

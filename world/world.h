// The 3-D plant as one world that every camera sees: surfaces made of triangles (boxes,
// cylinders, floor, the hall, meshes from CAD), ray-cast with Embree. Built once per study,
// then shared read-only by every thread (Embree's queries are thread-safe).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/types.h"
#include "world/plant.h"

namespace throwcam {

// A mesh file that cannot be read or is too large; the study loader names its field.
class MeshError : public Error {
 public:
  using Error::Error;
};

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

struct Surface {
  std::string name;
  Vec3 rgb = Vec3(128, 128, 128);  // 0-255
  std::optional<TextureSpec> texture;
};

// One mesh of a committed world as Embree holds it (single precision): for drawing the plant.
struct WorldMesh {
  int surface = -1;
  std::span<const float> xyz;                 // x, y, z per vertex
  std::span<const std::uint32_t> triangles;  // three vertex indices per triangle
};

struct WorldHit {
  double t_m = 0.0;  // along the ray (the direction is a unit vector)
  Vec3 point_m = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit, facing the ray's origin
  int surface = -1;
};

class World {
 public:
  World();
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Building: surfaces and their triangles, then Commit() once.
  int AddSurface(Surface surface);
  void AddMesh(int surface, const TriangleMesh& mesh);
  void Commit();

  // The nearest surface along origin + t dir, 0 < t < t_max; `dir` a unit vector.
  std::optional<WorldHit> Intersect(const Vec3& origin, const Vec3& dir,
                                    double t_max = std::numeric_limits<double>::infinity()) const;
  // Intersect for many rays from one origin at once (a row of pixels, a ball's rim): Embree's
  // coherent ray stream, several times faster per ray than one by one. out[i] for dirs[i];
  // precondition: out.size() == dirs.size().
  void IntersectMany(const Vec3& origin, std::span<const Vec3> dirs,
                     std::span<std::optional<WorldHit>> out) const;
  // Whether any surface lies along origin + t dir, 0 < t < t_max.
  bool Occluded(const Vec3& origin, const Vec3& dir, double t_max) const;
  // Occluded for many rays from one origin (a coherent stream): out[i] for dirs[i], t_max[i].
  void OccludedMany(const Vec3& origin, std::span<const Vec3> dirs, std::span<const double> t_max,
                    std::span<bool> out) const;
  // The surface's colour at a hit, its texture applied (RGB 0-255, unlit).
  Vec3 Albedo(const WorldHit& hit) const;
  // Lit as the ball is: ambient plus Lambert toward `light` (unit, world frame).
  Vec3 Shade(const WorldHit& hit, const Vec3& light, double ambient) const;

  const std::vector<Surface>& surfaces() const { return surfaces_; }
  size_t triangles() const { return triangle_count_; }
  // Every mesh in the order it was added (a surface may have several); views into Embree's
  // buffers, valid while the world lives.
  std::vector<WorldMesh> Meshes() const;

 private:
  struct Embree;
  std::unique_ptr<Embree> embree_;
  std::vector<Surface> surfaces_;
  std::vector<int> geometry_surface_;  // Embree geometry id -> surface
  struct GeometrySize {
    unsigned id = 0;
    size_t vertices = 0;
    size_t triangles = 0;
  };
  std::vector<GeometrySize> geometry_sizes_;  // in the order added
  size_t triangle_count_ = 0;
  bool committed_ = false;
};

// The triangles of the plant's primitives.
TriangleMesh BoxMesh(const Vec3& center_m, const Vec3& size_m, double yaw_rad);
TriangleMesh CylinderMesh(const CylinderSpec& cylinder, int segments = 48);
// The floor as a square of `half_extent_m` about the origin; the hall's walls and ceiling.
TriangleMesh FloorMesh(double z_m, double half_extent_m);
TriangleMesh HallMesh(const WallsSpec& walls, double floor_z_m);
// A mesh in the world: scaled, turned by yaw about +Z, moved to position.
TriangleMesh Placed(TriangleMesh mesh, const MeshSpec& spec);

}  // namespace throwcam

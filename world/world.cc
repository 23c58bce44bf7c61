#include "world/world.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>

namespace throwcam {

struct World::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

World::World() : embree_(std::make_unique<Embree>()) {
  // One thread for the scene's build: throwcam parallelises its own loops.
  embree_->device = rtcNewDevice("threads=1");
  THROWCAM_CHECK(embree_->device != nullptr, "cannot start Embree");
  embree_->scene = rtcNewScene(embree_->device);
  rtcSetSceneBuildQuality(embree_->scene, RTC_BUILD_QUALITY_HIGH);
}

World::~World() = default;

int World::AddSurface(Surface surface) {
  THROWCAM_CHECK(!committed_, "the world is committed");
  surfaces_.push_back(std::move(surface));
  return static_cast<int>(surfaces_.size()) - 1;
}

void World::AddMesh(int surface, const TriangleMesh& mesh) {
  THROWCAM_CHECK(!committed_, "the world is committed");
  THROWCAM_CHECK(surface >= 0 && surface < static_cast<int>(surfaces_.size()), "surface", surface);
  if (mesh.triangles.empty()) return;
  RTCGeometry g = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                        mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int c = 0; c < 3; ++c) v[3 * i + c] = static_cast<float>(mesh.vertices[i][c]);
  }
  auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0,
                                                           RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                           mesh.triangles.size()));
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      THROWCAM_CHECK(mesh.triangles[i][c] < mesh.vertices.size(), "triangle", i, "vertex",
                     mesh.triangles[i][c], "of", mesh.vertices.size());
      t[3 * i + c] = mesh.triangles[i][c];
    }
  }
  rtcCommitGeometry(g);
  const unsigned id = rtcAttachGeometry(embree_->scene, g);
  rtcReleaseGeometry(g);
  if (geometry_surface_.size() <= id) geometry_surface_.resize(id + 1, -1);
  geometry_surface_[id] = surface;
  geometry_sizes_.push_back({id, mesh.vertices.size(), mesh.triangles.size()});
  triangle_count_ += mesh.triangles.size();
}

std::vector<WorldMesh> World::Meshes() const {
  std::vector<WorldMesh> meshes;
  for (const GeometrySize& g : geometry_sizes_) {
    RTCGeometry geometry = rtcGetGeometry(embree_->scene, g.id);
    const auto* v = static_cast<const float*>(
        rtcGetGeometryBufferData(geometry, RTC_BUFFER_TYPE_VERTEX, 0));
    const auto* t = static_cast<const std::uint32_t*>(
        rtcGetGeometryBufferData(geometry, RTC_BUFFER_TYPE_INDEX, 0));
    meshes.push_back({geometry_surface_[g.id], {v, 3 * g.vertices}, {t, 3 * g.triangles}});
  }
  return meshes;
}

void World::Commit() {
  rtcCommitScene(embree_->scene);
  committed_ = true;
}

namespace {

RTCRay MakeRay(const Vec3& origin, const Vec3& dir, double t_max) {
  RTCRay ray{};
  ray.org_x = static_cast<float>(origin.x());
  ray.org_y = static_cast<float>(origin.y());
  ray.org_z = static_cast<float>(origin.z());
  ray.dir_x = static_cast<float>(dir.x());
  ray.dir_y = static_cast<float>(dir.y());
  ray.dir_z = static_cast<float>(dir.z());
  ray.tnear = 1e-6f;
  ray.tfar = std::isfinite(t_max) ? static_cast<float>(t_max) : std::numeric_limits<float>::infinity();
  ray.mask = 0xFFFFFFFFu;
  ray.flags = 0;
  return ray;
}

}  // namespace

namespace {

RTCRayHit MakeRayHit(const Vec3& origin, const Vec3& dir, double t_max) {
  RTCRayHit rh{};
  rh.ray = MakeRay(origin, dir, t_max);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

std::optional<WorldHit> HitOf(const RTCRayHit& rh, const Vec3& origin, const Vec3& dir,
                              const std::vector<int>& geometry_surface) {
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  WorldHit hit;
  hit.t_m = rh.ray.tfar;
  hit.point_m = origin + hit.t_m * dir;
  Vec3 n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  n.normalize();
  hit.normal = n.dot(dir) > 0 ? -n : n;
  hit.surface = geometry_surface[rh.hit.geomID];
  return hit;
}

}  // namespace

std::optional<WorldHit> World::Intersect(const Vec3& origin, const Vec3& dir, double t_max) const {
  THROWCAM_CHECK(committed_, "commit the world before casting rays");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = MakeRayHit(origin, dir, t_max);
  rtcIntersect1(embree_->scene, &context, &rh);
  return HitOf(rh, origin, dir, geometry_surface_);
}

namespace {

// Embree's stream buffers: on the stack for a ball's rim, on the heap for a row of pixels.
template <class Ray>
class RayBuffer {
 public:
  explicit RayBuffer(size_t n) : n_(n) {
    if (n > kInline) heap_.resize(n);
  }
  Ray* data() { return n_ > kInline ? heap_.data() : inline_.data(); }
  Ray& operator[](size_t i) { return data()[i]; }

 private:
  static constexpr size_t kInline = 16;
  size_t n_;
  std::array<Ray, kInline> inline_;
  std::vector<Ray> heap_;
};

}  // namespace

void World::IntersectMany(const Vec3& origin, std::span<const Vec3> dirs,
                          std::span<std::optional<WorldHit>> out) const {
  THROWCAM_CHECK(committed_, "commit the world before casting rays");
  THROWCAM_CHECK(out.size() == dirs.size(), "IntersectMany: out has", out.size(), "rows, dirs",
                 dirs.size());
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  RayBuffer<RTCRayHit> rays(dirs.size());
  for (size_t i = 0; i < dirs.size(); ++i) rays[i] = MakeRayHit(origin, dirs[i], INFINITY);
  rtcIntersect1M(embree_->scene, &context, rays.data(), static_cast<unsigned>(dirs.size()),
                 sizeof(RTCRayHit));
  for (size_t i = 0; i < dirs.size(); ++i) out[i] = HitOf(rays[i], origin, dirs[i], geometry_surface_);
}

void World::OccludedMany(const Vec3& origin, std::span<const Vec3> dirs,
                         std::span<const double> t_max, std::span<bool> out) const {
  THROWCAM_CHECK(committed_, "commit the world before casting rays");
  THROWCAM_CHECK(out.size() == dirs.size() && t_max.size() == dirs.size(),
                 "OccludedMany: out has", out.size(), "rows, t_max", t_max.size(), "dirs",
                 dirs.size());
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  RayBuffer<RTCRay> rays(dirs.size());
  for (size_t i = 0; i < dirs.size(); ++i) rays[i] = MakeRay(origin, dirs[i], t_max[i]);
  rtcOccluded1M(embree_->scene, &context, rays.data(), static_cast<unsigned>(dirs.size()),
                sizeof(RTCRay));
  for (size_t i = 0; i < dirs.size(); ++i) out[i] = rays[i].tfar < 0.0f;
}

bool World::Occluded(const Vec3& origin, const Vec3& dir, double t_max) const {
  THROWCAM_CHECK(committed_, "commit the world before casting rays");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray = MakeRay(origin, dir, t_max);
  rtcOccluded1(embree_->scene, &context, &ray);
  return ray.tfar < 0.0f;  // Embree marks an occluded ray with tfar = -inf
}

Vec3 World::Albedo(const WorldHit& hit) const {
  const Surface& s = surfaces_[static_cast<size_t>(hit.surface)];
  if (!s.texture) return s.rgb;
  const TextureSpec& t = *s.texture;
  // Triplanar: the two world axes across the face's dominant normal.
  const Vec3 a = hit.normal.cwiseAbs();
  int u_axis = 0, v_axis = 1;
  if (a.x() >= a.y() && a.x() >= a.z()) {
    u_axis = 1;
    v_axis = 2;
  } else if (a.y() >= a.z()) {
    u_axis = 0;
    v_axis = 2;
  }
  const double u = hit.point_m[u_axis] / t.scale_m;
  const double v = hit.point_m[v_axis] / t.scale_m;
  const Vec3 second(t.color2_rgb[0], t.color2_rgb[1], t.color2_rgb[2]);
  switch (t.pattern) {
    case TexturePattern::kChecker:
      return (static_cast<long long>(std::floor(u)) + static_cast<long long>(std::floor(v))) % 2 == 0
                 ? s.rgb
                 : second;
    case TexturePattern::kStripes:
      return static_cast<long long>(std::floor(u)) % 2 == 0 ? s.rgb : second;
    case TexturePattern::kImage:
      break;
  }
  if (!t.image || t.image->width <= 0) return s.rgb;
  const TextureImage& im = *t.image;
  const double fu = u - std::floor(u), fv = v - std::floor(v);
  const int x = std::clamp(static_cast<int>(fu * im.width), 0, im.width - 1);
  const int y = std::clamp(static_cast<int>((1.0 - fv) * im.height), 0, im.height - 1);
  const size_t i = 3 * (static_cast<size_t>(y) * static_cast<size_t>(im.width) + static_cast<size_t>(x));
  return Vec3(im.rgb[i], im.rgb[i + 1], im.rgb[i + 2]);
}

Vec3 World::Shade(const WorldHit& hit, const Vec3& light, double ambient) const {
  return (ambient + (1.0 - ambient) * std::max(0.0, hit.normal.dot(light))) * Albedo(hit);
}

TriangleMesh BoxMesh(const Vec3& center_m, const Vec3& size_m, double yaw_rad) {
  const Eigen::AngleAxisd yaw(yaw_rad, Vec3::UnitZ());
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
    m.vertices.push_back(center_m + yaw * corner.cwiseProduct(size_m));
  }
  // Two triangles per face, wound outward.
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TriangleMesh CylinderMesh(const CylinderSpec& c, int segments) {
  TriangleMesh m;
  const auto n = static_cast<std::uint32_t>(segments);
  for (std::uint32_t i = 0; i < n; ++i) {
    const double phi = 2.0 * kPi * i / n;
    const Vec3 rim(c.radius_m * std::cos(phi), c.radius_m * std::sin(phi), 0.0);
    m.vertices.push_back(c.base_m + rim);
    m.vertices.push_back(c.base_m + rim + Vec3(0, 0, c.height_m));
  }
  m.vertices.push_back(c.base_m);
  m.vertices.push_back(c.base_m + Vec3(0, 0, c.height_m));
  const std::uint32_t bottom = 2 * n, top = 2 * n + 1;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t a = 2 * i, b = 2 * ((i + 1) % n);
    m.triangles.push_back({a, b, a + 1});
    m.triangles.push_back({b, b + 1, a + 1});
    m.triangles.push_back({bottom, b, a});
    m.triangles.push_back({top, a + 1, b + 1});
  }
  return m;
}

TriangleMesh FloorMesh(double z_m, double half_extent_m) {
  const double e = half_extent_m;
  TriangleMesh m;
  m.vertices = {Vec3(-e, -e, z_m), Vec3(e, -e, z_m), Vec3(e, e, z_m), Vec3(-e, e, z_m)};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TriangleMesh HallMesh(const WallsSpec& walls, double floor_z_m) {
  // A box around the launch point, seen from inside: its faces but the floor.
  TriangleMesh box = BoxMesh(Vec3(0, 0, floor_z_m + 0.5 * walls.height_m),
                             Vec3(2 * walls.distance_m, 2 * walls.distance_m, walls.height_m), 0.0);
  TriangleMesh m;
  m.vertices = box.vertices;
  for (const auto& t : box.triangles) {
    const bool floor = box.vertices[t[0]].z() < floor_z_m + 1e-9 &&
                       box.vertices[t[1]].z() < floor_z_m + 1e-9 &&
                       box.vertices[t[2]].z() < floor_z_m + 1e-9;
    if (!floor) m.triangles.push_back(t);
  }
  return m;
}

TriangleMesh Placed(TriangleMesh mesh, const MeshSpec& spec) {
  const Eigen::AngleAxisd yaw(DegToRad(spec.yaw_deg), Vec3::UnitZ());
  for (Vec3& v : mesh.vertices) v = spec.position_m + yaw * (spec.scale * v);
  return mesh;
}

}  // namespace throwcam

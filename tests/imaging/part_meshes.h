// Triangle meshes of parts for the imaging tests: a box (its faces' triangles in the order of a
// box part's face colours, so that the two can be drawn alike) and the L-shaped bracket of
// studies/parts/bracket.obj (not convex: its legs hide each other).
#pragma once

#include <array>
#include <cstdint>

#include "world/world.h"

namespace throwcam {

// A box's 12 triangles about its centre, wound outward: triangles 2k and 2k + 1 are face k of a
// box part (+x, -x, +y, -y, +z, -z).
inline TriangleMesh BoxMesh(const Vec3& edges_m) {
  TriangleMesh mesh;
  const Vec3 h = 0.5 * edges_m;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (const int sign : {1, -1}) {
      const int a = (axis + 1) % 3;
      const int b = (axis + 2) % 3;
      // The face's corners around it: the other two axes' signs in turn.
      const int around[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
      std::array<std::uint32_t, 4> quad{};
      for (int c = 0; c < 4; ++c) {
        int index = 0;
        const auto set = [&](int ax, int s) { if (s > 0) index |= 1 << ax; };
        set(axis, sign);
        set(a, around[c][0]);
        set(b, around[c][1]);
        quad[static_cast<size_t>(c)] = static_cast<std::uint32_t>(index);
      }
      Vec3 normal = Vec3::Zero();
      normal[axis] = sign;
      const Vec3& p0 = mesh.vertices[quad[0]];
      if ((mesh.vertices[quad[1]] - p0).cross(mesh.vertices[quad[2]] - p0).dot(normal) < 0) {
        std::swap(quad[1], quad[3]);
      }
      mesh.triangles.push_back({quad[0], quad[1], quad[2]});
      mesh.triangles.push_back({quad[0], quad[2], quad[3]});
    }
  }
  return mesh;
}

// The bracket of studies/parts/bracket.obj in metres: legs of 50 and 30 mm, 5 mm thick, 20 mm
// wide, about the centre of its vertices.
inline TriangleMesh LBracketMesh() {
  TriangleMesh mesh;
  const double mm = 1e-3;
  const double xz[6][2] = {{0, 0}, {50, 0}, {50, 5}, {5, 5}, {5, 30}, {0, 30}};
  for (const double y : {0.0, 20.0}) {
    for (const auto& p : xz) mesh.vertices.emplace_back(p[0] * mm, y * mm, p[1] * mm);
  }
  Vec3 centre = Vec3::Zero();
  for (const Vec3& v : mesh.vertices) centre += v / static_cast<double>(mesh.vertices.size());
  for (Vec3& v : mesh.vertices) v -= centre;
  const std::uint32_t faces[20][3] = {
      {1, 2, 3}, {7, 9, 8},   {1, 3, 4},  {7, 10, 9}, {1, 4, 5},  {7, 11, 10}, {1, 5, 6},
      {7, 12, 11}, {1, 8, 2}, {1, 7, 8},  {2, 9, 3},  {2, 8, 9},  {3, 10, 4},  {3, 9, 10},
      {4, 11, 5}, {4, 10, 11}, {5, 12, 6}, {5, 11, 12}, {6, 7, 1}, {6, 12, 7}};
  for (const auto& f : faces) mesh.triangles.push_back({f[0] - 1, f[1] - 1, f[2] - 1});
  return mesh;
}

}  // namespace throwcam

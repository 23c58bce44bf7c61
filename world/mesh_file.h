// Meshes from CAD exports (OBJ, STL, PLY, glTF) through Assimp, triangulated. A file is
// refused before it is parsed when it is larger than the limits allow, or when its header
// (binary STL, PLY) declares more triangles or vertices than they allow.
#pragma once

#include <cstddef>
#include <string>

#include "world/world.h"

namespace throwcam {

struct MeshLimits {
  std::size_t max_file_bytes = 256u << 20;
  std::size_t max_triangles = 2'000'000;
  std::size_t max_vertices = 2'000'000;
};

// The file's triangles in its own units and frame; MeshError naming the file and the limit
// or what is wrong with it.
TriangleMesh LoadMeshFile(const std::string& path, const MeshLimits& limits = {});

}  // namespace throwcam

#include "world/mesh_file.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace throwcam {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& message) {
  throw MeshError(path + ": " + message);
}

// What the header of a binary STL or a PLY declares, checked before the file is parsed.
void CheckHeader(const std::string& path, std::uintmax_t size, const MeshLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  char head[84] = {};
  in.read(head, sizeof(head));
  const std::streamsize got = in.gcount();
  const std::string ext = std::filesystem::path(path).extension().string();
  if ((ext == ".stl" || ext == ".STL") && got == 84 && std::strncmp(head, "solid", 5) != 0) {
    std::uint32_t count = 0;
    std::memcpy(&count, head + 80, 4);
    if (count > limits.max_triangles) {
      Fail(path, "declares " + std::to_string(count) + " triangles, more than the limit of " +
                     std::to_string(limits.max_triangles));
    }
    if (84 + 50ull * count != size) {
      Fail(path, "declares " + std::to_string(count) + " triangles but holds " +
                     std::to_string(size) + " bytes (a binary STL of them has " +
                     std::to_string(84 + 50ull * count) + ")");
    }
  }
  if (got >= 3 && std::strncmp(head, "ply", 3) == 0) {
    in.seekg(0);
    std::string line;
    int lines = 0;
    while (std::getline(in, line) && line.rfind("end_header", 0) != 0 && ++lines < 1000) {
      std::istringstream words(line);
      std::string element, kind;
      std::uint64_t count = 0;
      if (!(words >> element >> kind >> count) || element != "element") continue;
      if (kind == "face" && count > limits.max_triangles) {
        Fail(path, "declares " + std::to_string(count) + " faces, more than the limit of " +
                       std::to_string(limits.max_triangles));
      }
      if (kind == "vertex" && count > limits.max_vertices) {
        Fail(path, "declares " + std::to_string(count) + " vertices, more than the limit of " +
                       std::to_string(limits.max_vertices));
      }
    }
  }
}

}  // namespace

TriangleMesh LoadMeshFile(const std::string& path, const MeshLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) Fail(path, "mesh file not found");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) Fail(path, "cannot read the mesh file");
  if (size > limits.max_file_bytes) {
    Fail(path, "the mesh file is " + std::to_string(size) + " bytes, more than the limit of " +
                   std::to_string(limits.max_file_bytes));
  }
  CheckHeader(path, size, limits);
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                aiProcess_PreTransformVertices);
  if (scene == nullptr || scene->mNumMeshes == 0) {
    Fail(path, std::string("not a mesh Assimp can read (") + importer.GetErrorString() + ")");
  }
  TriangleMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (out.vertices.size() + mesh->mNumVertices > limits.max_vertices ||
        out.triangles.size() + mesh->mNumFaces > limits.max_triangles) {
      Fail(path, "holds more than " + std::to_string(limits.max_triangles) + " triangles or " +
                     std::to_string(limits.max_vertices) + " vertices");
    }
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Vec3 q(p.x, p.y, p.z);
      if (!q.allFinite()) Fail(path, "a vertex is not finite");
      out.vertices.push_back(q);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1],
                               base + face.mIndices[2]});
    }
  }
  if (out.triangles.empty()) Fail(path, "holds no triangles");
  return out;
}

}  // namespace throwcam

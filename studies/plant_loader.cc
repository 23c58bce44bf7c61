#include "studies/plant_loader.h"

#include <opencv2/imgcodecs.hpp>

#include "studies/image_codecs.h"
#include "studies/image_header.h"
#include "studies/yaml_archive.h"
#include "world/build.h"
#include "world/generated_plant.h"
#include "world/mesh_file.h"

namespace throwcam {
namespace {


constexpr long long kMaxTexturePx = 8192;

void LoadTexture(const Study& study, std::optional<TextureSpec>& texture, const std::string& at) {
  if (!texture || texture->pattern != TexturePattern::kImage) return;
  if (texture->file.empty()) {
    throw InputError(study.Where(at), "an image texture needs its 'file'");
  }
  const std::string path = study.PathInStudy(texture->file);
  // The size first, from the header: a decoder allocates what the header declares.
  const std::optional<ImageHeader> header = ReadImageHeader(path);
  if (!header) {
    throw InputError(study.Where(at + ".file"),
                     "the texture " + path + " is not a PNG, JPEG, BMP or PNM image");
  }
  if (header->width_px > kMaxTexturePx || header->height_px > kMaxTexturePx) {
    throw InputError(study.Where(at + ".file"),
                     "the texture image " + path + " declares " + std::to_string(header->width_px) +
                         " x " + std::to_string(header->height_px) + " px, more than " +
                         std::to_string(kMaxTexturePx) + " x " + std::to_string(kMaxTexturePx) +
                         " (not decoded)");
  }
  const cv::Mat image = DecodeImageFile(path, cv::IMREAD_COLOR);
  if (image.empty()) {
    throw InputError(study.Where(at + ".file"), "cannot read the texture image " + path);
  }
  auto pixels = std::make_shared<TextureImage>();
  pixels->width = image.cols;
  pixels->height = image.rows;
  pixels->rgb.reserve(static_cast<size_t>(image.cols) * static_cast<size_t>(image.rows) * 3);
  for (int y = 0; y < image.rows; ++y) {
    const auto* row = image.ptr<cv::Vec3b>(y);
    for (int x = 0; x < image.cols; ++x) {
      for (int c = 2; c >= 0; --c) pixels->rgb.push_back(row[x][c]);
    }
  }
  texture->image = std::move(pixels);
}

bool Inside(const BoxSpec& b, const Vec3& p, double margin) {
  const Eigen::AngleAxisd yaw(-DegToRad(b.yaw_deg), Vec3::UnitZ());
  const Vec3 q = yaw * (p - b.center_m);
  return (q.cwiseAbs().array() < (0.5 * b.size_m.array() + margin)).all();
}

// Cameras must not sit inside a solid, and the ball must not fly through one.
void CheckPlacements(const LoadedStudy& loaded, const std::vector<BoxSpec>& boxes,
                     const std::vector<Vec3>& flight, bool from_study,
                     const std::vector<LanePath>& lanes = {}) {
  const Study& s = loaded.study;
  for (size_t b = 0; b < boxes.size(); ++b) {
    const BoxSpec& box = boxes[b];
    const std::string at = "plant.boxes[" + std::to_string(b) + "]";
    for (size_t i = 0; i < s.cameras.size(); ++i) {
      if (!Inside(box, s.cameras[i].position_m, 0.0)) continue;
      throw InputError(s.Where("cameras[" + std::to_string(i) + "].position_m"),
                       "camera " + Quote(s.cameras[i].name) + " is inside plant box " +
                           Quote(box.name.empty() ? at : box.name));
    }
    if (!from_study) continue;
    for (const Vec3& p : flight) {
      if (!Inside(box, p, s.object.radius_m)) continue;
      throw InputError(s.Where(at), "plant box " + Quote(box.name.empty() ? at : box.name) +
                                        " is in the ball's path");
    }
    for (const LanePath& lane : lanes) {
      for (const Vec3& p : lane.points) {
        if (!Inside(box, p, s.object.radius_m)) continue;
        throw InputError(s.Where(lane.field),
                         "lane " + Quote(lane.name) + " flies through plant box " +
                             Quote(box.name.empty() ? at : box.name) + " (its nominal flight at " +
                             FormatDouble(p.x()) + ", " + FormatDouble(p.y()) + ", " +
                             FormatDouble(p.z()) + " m in the plant)");
      }
    }
  }
}

}  // namespace

void BuildPlant(LoadedStudy& loaded, const std::vector<Vec3>& flight,
                const std::vector<LanePath>& lanes) {
  Study& s = loaded.study;
  PlantOptions& p = s.plant;
  LoadTexture(s, p.floor.texture, "plant.floor.texture");
  LoadTexture(s, p.walls.texture, "plant.walls.texture");
  for (size_t i = 0; i < p.boxes.size(); ++i) {
    LoadTexture(s, p.boxes[i].texture, "plant.boxes[" + std::to_string(i) + "].texture");
  }
  for (size_t i = 0; i < p.cylinders.size(); ++i) {
    LoadTexture(s, p.cylinders[i].texture, "plant.cylinders[" + std::to_string(i) + "].texture");
  }
  WorldParts parts;
  for (size_t i = 0; i < p.meshes.size(); ++i) {
    const std::string at = "plant.meshes[" + std::to_string(i) + "]";
    LoadTexture(s, p.meshes[i].texture, at + ".texture");
    try {
      parts.meshes.push_back(LoadMeshFile(s.PathInStudy(p.meshes[i].file)));
    } catch (const MeshError& e) {
      throw InputError(s.Where(at + ".file"), e.what());
    }
  }
  CheckPlacements(loaded, p.boxes, flight, true, lanes);
  if (p.generated) {
    // Clear of the flight and of the study's cameras.
    std::vector<Vec3> clear = flight;
    for (const CameraSpec& c : s.cameras) clear.push_back(c.position_m);
    parts.extra_boxes = GeneratePlant(*p.generated, p.floor, p.walls, clear, s.object.color_rgb);
  }
  for (const KeepOutBox& k : s.planner.keep_out) {
    if (!k.occludes) continue;
    BoxSpec box;
    box.name = k.name.empty() ? "keep-out" : k.name;
    box.center_m = 0.5 * (k.min_m + k.max_m);
    box.size_m = (k.max_m - k.min_m).cwiseMax(1e-3);
    box.color_rgb = {90, 90, 95};
    parts.extra_boxes.push_back(box);
  }
  s.world = BuildWorld(p, parts);
}

}  // namespace throwcam

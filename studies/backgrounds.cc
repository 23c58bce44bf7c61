#include "studies/backgrounds.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "studies/image_codecs.h"
#include "studies/image_header.h"
#include "studies/study_error.h"

namespace throwcam {

cv::Mat ReadImage(const std::string& path, int width_px, int height_px) {
  const SourceLocation where{path, 0, 0};
  if (!std::filesystem::exists(path)) throw InputError(where, "image file not found");
  // The size first, from the header: a decoder allocates what the header declares.
  const std::optional<ImageHeader> header = ReadImageHeader(path);
  if (!header) {
    throw InputError(where, "not a PNG, JPEG, BMP or PNM image (the formats throwcam reads)");
  }
  if (header->width_px != width_px || header->height_px != height_px) {
    throw InputError(where, header->format + " image of " + std::to_string(header->width_px) +
                                "x" + std::to_string(header->height_px) +
                                " px, the camera's sensor is " + std::to_string(width_px) + "x" +
                                std::to_string(height_px) + " (not decoded)");
  }
  std::string decoder;
  const cv::Mat image = DecodeImageFile(path, cv::IMREAD_COLOR, &decoder);
  if (image.empty()) {
    throw InputError(where, decoder.empty() ? "cannot read the image (not a PNG/JPEG/... file?)"
                                            : "cannot read the image (" + decoder + ")");
  }
  if (image.cols != width_px || image.rows != height_px) {
    throw InputError(where, "image is " + std::to_string(image.cols) + "x" +
                                std::to_string(image.rows) + " px, the camera's sensor is " +
                                std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  return image;
}

bool SeesThePlant(const Study& study) { return study.imaging.render.background == "plant"; }

PlantView ViewFor(const Study& study, const Camera& camera) {
  const Intrinsics& in = camera.intrinsics;
  if (SeesThePlant(study)) {
    THROWCAM_CHECK(study.world != nullptr, "the study's plant was not built (load it with LoadStudy)");
    return RenderPlantView(camera, study.world, study.imaging.render.light_direction,
                           study.imaging.render.ambient);
  }
  const std::string path = BackgroundPath(study, camera.name);
  try {
    return ImageView(ReadImage(path, in.width_px, in.height_px));
  } catch (const InputError& e) {
    throw InputError(study.Where("imaging.render.background"),
                     "'imaging.render.background' of camera '" + camera.name + "': " + e.what());
  }
}

std::string BackgroundPath(const Study& study, const std::string& camera_name) {
  std::string path = study.imaging.render.background;
  const size_t at = path.find("{camera}");
  if (at != std::string::npos) path.replace(at, 8, camera_name);
  return study.PathInStudy(path);
}

}  // namespace throwcam

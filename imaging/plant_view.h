// The plant as one camera sees it: the colour of the nearest surface through every pixel's
// centre, lit as the ball is (ambient plus Lambert toward the light), and its distance along
// the pixel's ray, so that the renderer can hide the ball behind whatever is nearer. A view
// made from an image file (a recording's empty scene) has no depth and hides nothing.
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "imaging/camera.h"
#include "world/world.h"

namespace throwcam {

struct PlantView {
  cv::Mat image;    // BGR 8-bit, the camera's size
  cv::Mat depth_m;  // CV_32F, distance from the camera centre along each pixel's ray; empty: none
  std::shared_ptr<const World> world;  // for the sub-pixel occlusion of the ball; may be null
};

// `light` toward the light in the world frame (normalised here); `ambient` in [0, 1].
PlantView RenderPlantView(const Camera& camera, std::shared_ptr<const World> world,
                          const Vec3& light, double ambient);
// A view of an image file's empty scene: no depth, nothing hides the ball.
PlantView ImageView(cv::Mat image);

// The unit direction, in the world frame, of the ray through pixel (u, v) (lens distortion
// honoured).
Vec3 PixelRay(const Camera& camera, double u, double v);

}  // namespace throwcam

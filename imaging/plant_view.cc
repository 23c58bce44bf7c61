#include "imaging/plant_view.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace throwcam {

Vec3 PixelRay(const Camera& camera, double u, double v) {
  const Vec2 xy = camera.intrinsics.NormalizedFromPixel(Vec2(u, v));
  return camera.pose.rotation.transpose() * Vec3(xy.x(), xy.y(), 1.0).normalized();
}

PlantView RenderPlantView(const Camera& camera, std::shared_ptr<const World> world,
                          const Vec3& light, double ambient) {
  THROWCAM_CHECK(world != nullptr, "no world to render");
  const Intrinsics& in = camera.intrinsics;
  PlantView view;
  view.image.create(in.height_px, in.width_px, CV_8UC3);
  view.depth_m.create(in.height_px, in.width_px, CV_32F);
  const Vec3 l = light.normalized();
  const Vec3 origin = camera.pose.Center();
  std::vector<Vec3> dirs(static_cast<size_t>(in.width_px));
  std::vector<std::optional<WorldHit>> hits(dirs.size());
  // Every pixel's ray, as PixelRay's (to rounding), the lens's inverse solved pixel to pixel.
  const std::vector<Vec2> grid = in.NormalizedGrid();
  const Mat3 world_from_camera = camera.pose.rotation.transpose();
  for (int v = 0; v < in.height_px; ++v) {
    auto* row = view.image.ptr<cv::Vec3b>(v);
    auto* depth = view.depth_m.ptr<float>(v);
    const Vec2* xy = &grid[static_cast<size_t>(v) * static_cast<size_t>(in.width_px)];
    for (int u = 0; u < in.width_px; ++u) {
      dirs[static_cast<size_t>(u)] = world_from_camera * Vec3(xy[u].x(), xy[u].y(), 1.0).normalized();
    }
    world->IntersectMany(origin, dirs, hits);
    for (int u = 0; u < in.width_px; ++u) {
      const std::optional<WorldHit>& hit = hits[static_cast<size_t>(u)];
      if (!hit) {
        row[u] = cv::Vec3b(0, 0, 0);
        depth[u] = std::numeric_limits<float>::infinity();
        continue;
      }
      const Vec3 rgb = world->Shade(*hit, l, ambient);
      for (int c = 0; c < 3; ++c) {
        row[u][c] = static_cast<uchar>(std::clamp(std::lround(rgb[2 - c]), 0L, 255L));  // BGR
      }
      depth[u] = static_cast<float>(hit->t_m);
    }
  }
  view.world = std::move(world);
  return view;
}

PlantView ImageView(cv::Mat image) {
  PlantView view;
  view.image = std::move(image);
  return view;
}

}  // namespace throwcam

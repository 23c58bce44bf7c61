// What a camera sees of a part that is not a sphere: a solid cylinder, box or triangle mesh,
// drawn exactly. A convex body's faces that face the camera tile its silhouette without overlap,
// so each pixel is the background where nothing covers it and, where faces do, each face's
// shade for the exact share of the pixel it covers (polygon coverage, imaging/polygon_coverage.h).
// A mesh need not be convex: each triangle that faces the camera is drawn less the parts of it
// that nearer triangles hide (exact hidden-surface removal in the image plane: two triangles
// that do not cross keep one depth order over all of their overlap, so each overlap is decided
// at one point and cut away by the nearer triangle's edges). What is left tiles the silhouette.
// A box's faces are flat and each has one shade (ambient plus Lambert toward the light, as the
// ball's surface). A cylinder's caps are flat; its side is shaded by the normal where the
// pixel's ray meets it, and its outline is sampled on the rims from the direction the camera
// looks from, so that nothing in the image turns with the cylinder's roll about its axis: the
// roll is not in the image, and nothing fitted to the image can invent it.
#pragma once

#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "core/types.h"
#include "imaging/camera.h"
#include "world/world.h"

namespace throwcam {

enum class PartKind { kCylinder, kBox, kMesh };

// A part in its body frame: the centre at the origin; a cylinder's axis along z, a box's edges
// along x, y, z; a mesh's vertices about its centre of mass.
struct PartGeometry {
  PartKind kind = PartKind::kCylinder;
  double radius_m = 0.01;             // cylinder
  double length_m = 0.06;             // cylinder
  Vec3 edges_m = Vec3(0.04, 0.03, 0.015);  // box
  std::shared_ptr<const TriangleMesh> mesh;  // a closed solid, its triangles wound outward

  static PartGeometry Cylinder(double radius_m, double length_m);
  static PartGeometry Box(const Vec3& edges_m);
  // A closed triangle mesh (either winding: it is turned outward by its signed volume).
  static PartGeometry Mesh(const TriangleMesh& mesh);
  // The radius of the smallest sphere about the centre that holds the part.
  double BoundingRadiusM() const;
  // The number of faces a look colours: a cylinder's side, +z cap, -z cap; a box's +x, -x,
  // +y, -y, +z, -z faces; a mesh's triangles.
  int FaceCount() const;
};

// The part's colours (RGB 0-255, one per face: FaceCount()) and the light, as the ball's.
struct PartLook {
  std::vector<std::array<int, 3>> face_rgb;
  double ambient = 0.6;
  Vec3 light_direction = Vec3(0.3, -0.4, 1.0);  // toward the light, world frame
};

struct PartPose {
  Vec3 position_m = Vec3::Zero();        // the centre, world
  Quat orientation = Quat::Identity();   // body to world
};

// The part's image in one camera: the exact share of each pixel of `roi` it covers, and each
// pixel's value (BGR, float) over the background (8-bit BGR, the camera's full image) there.
struct PartRaster {
  cv::Rect roi;
  cv::Mat coverage;  // CV_64F
  cv::Mat value;     // CV_64FC3
};

// The pixel rectangle the part's silhouette touches (empty when it is not wholly in front of
// the camera).
cv::Rect PartPixelBounds(const Camera& camera, const PartGeometry& part, const PartPose& pose);

// The part's outline in pixels (a convex polygon, counter-clockwise in the image: a mesh's is its
// convex hull), empty when it is not wholly in front of the camera.
std::vector<Vec2> PartSilhouette(const Camera& camera, const PartGeometry& part,
                                 const PartPose& pose);

// The exact share of each pixel of `roi` that the part covers (CV_64F, roi's size; a mesh's
// concavities are not covered): zero when it is not wholly in front of the camera.
cv::Mat PartCoverage(const Camera& camera, const PartGeometry& part, const PartPose& pose,
                     const cv::Rect& roi);

// The part drawn into `roi` (clipped to the image): a part not wholly in front of the camera
// draws nothing (coverage 0, the background).
PartRaster RasterPart(const Camera& camera, const PartGeometry& part, const PartLook& look,
                      const PartPose& pose, const cv::Mat& background, const cv::Rect& roi);

// The same over the part's own bounds and `margin_px` about them.
PartRaster RasterPart(const Camera& camera, const PartGeometry& part, const PartLook& look,
                      const PartPose& pose, const cv::Mat& background, int margin_px = 2);

}  // namespace throwcam

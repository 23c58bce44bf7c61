// Renders the frames a camera would take of the ball: per-pixel area coverage of the sphere's
// exact outline (so off-axis balls are ellipses and balls at the border are cut), Lambertian
// shading plus ambient light, the object's colour over the plant as the camera sees it, hidden
// wherever a plant surface is nearer than the ball (to the sub-pixel), optional motion blur over
// the exposure, Gaussian sensor noise and 8-bit quantisation.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/params.h"
#include "core/random.h"
#include "core/types.h"
#include "imaging/camera.h"
#include "imaging/part_image.h"
#include "imaging/plant_view.h"

namespace throwcam {

struct RenderOptions {
  int supersampling = 4;    // n x n rays per edge pixel give its shade (coverage is exact)
  double exposure_s = 0.0;  // 0: no motion blur
  int blur_samples = 8;     // ball positions averaged over the exposure
  double ambient = 0.6;     // share of light that does not depend on the surface normal
  Vec3 light_direction = Vec3(0.3, -0.4, 1.0);  // toward the light, world frame
  std::string background = "plant";  // the study's 3-D plant, or an image file per camera

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("supersampling", supersampling, Spec().InRange(1, 16),
            "n x n rays per edge pixel for its shade; its coverage is exact");
    a.Field("exposure_s", exposure_s, Spec().InRange(0, 0.1), "exposure time (motion blur)");
    a.Field("blur_samples", blur_samples, Spec().InRange(1, 64),
            "positions averaged over the exposure");
    a.Field("ambient", ambient, Spec().InRange(0, 1), "ambient share of the shading");
    a.Field("light_direction", light_direction, Spec(), "direction toward the light (world)");
    a.Field("background", background, Spec(),
            "'plant' (the study's 3-D plant as each camera sees it) or an image file of the "
            "empty scene per camera, {camera} standing for its name (recordings)");
  }
};

// A rolling shutter's rows, each exposed at its own time: row v at RowTimeS(v) (rig.h) after
// the frame's time, when the ball has moved on by velocity tau + acceleration tau^2 / 2.
struct RowMotion {
  double readout_s = 0.0;  // 0: a global shutter (every row at once)
  Vec3 velocity_m_s = Vec3::Zero();
  Vec3 acceleration_m_s2 = Vec3::Zero();
};

class Renderer {
 public:
  // `view.image` is BGR 8-bit of the camera's resolution; with a depth and a world, the plant
  // hides the ball where it is nearer. `noise_seed` fixes the noise bank.
  Renderer(const Camera& camera, PlantView view, RenderOptions options, double noise_sigma_dn,
           std::uint64_t noise_seed);

  // One frame with the ball at `positions_world` (one position: no blur; several: averaged
  // over the exposure), at the frame's time; with a rolling shutter, each row where the ball
  // was when that row was exposed. `rng` draws this frame's noise.
  cv::Mat Render(const std::vector<Vec3>& positions_world, double radius_m,
                 const std::array<int, 3>& rgb, Rng& rng, const RowMotion& rows = {}) const;

  // One frame of a part that is not a sphere (imaging/part_image.h) at `poses` (one: no blur;
  // several: averaged over the exposure), drawn exactly over the background, the plant hiding
  // it where it is nearer; the same noise as the ball's frames.
  cv::Mat RenderPart(const PartGeometry& part, const PartLook& look,
                     const std::vector<PartPose>& poses, Rng& rng) const;

  const cv::Mat& background() const { return view_.image; }
  const Camera& camera() const { return camera_; }

 private:
  // Normalised ray (x, y) through pixel coordinates (u, v), honouring distortion.
  Vec2 Ray(double u, double v) const;
  // Share of pixel (u, v) the ball centred at c (camera frame) covers: the exact chords of
  // its outline along 32 sub-rows.
  double PixelCoverage(int u, int v, const Vec3& c, double r) const;
  // Background plus a window of the noise bank.
  void AddNoise(cv::Mat& frame, Rng& rng) const;
  // The share of the ball's part of pixel (u, v) that no plant surface hides, for the ball
  // centred at c (camera frame): n x n sub-rays that meet the ball, each tested for a surface
  // before it.
  double VisibleShare(int u, int v, const Vec3& c, double r) const;

  Camera camera_;
  PlantView view_;
  cv::Mat near_depth_;  // per pixel, the nearest plant over it and its 8 neighbours (or empty)
  cv::Mat background16_;
  RenderOptions options_;
  double noise_sigma_dn_;
  // Undistorted normalised coordinates at every pixel centre (lenses with distortion only).
  cv::Mat ray_lut_;
  // Banks of integer Gaussian noise larger than the frame; each frame adds a randomly chosen,
  // randomly shifted window of one (exactly round(bg + n) for the integer background), and
  // fresh Gaussian noise to the float value wherever the ball covers a pixel.
  // A bank is a function of the noise's seed, sigma and the frame's size alone, so renderers of
  // the same camera (one per true rig drawn) share it: made once while one of them lives.
  std::shared_ptr<const std::vector<cv::Mat>> noise_bank_;
};

}  // namespace throwcam

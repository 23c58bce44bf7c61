#include "workflows/render.h"

#include "dynamics/cvode_integrator.h"
#include "imaging/renderer.h"
#include "imaging/sphere_model.h"
#include "imaging/sphere_projection.h"
#include "workflows/observe.h"

namespace throwcam {
namespace {
constexpr std::uint64_t kRenderTag = 0x72656e646572ULL;  // "render"

Renderer RendererOf(const Study& study, const ObservedCamera& oc) {
  return Renderer(oc.camera, oc.view, study.imaging.render, oc.noise_sigma_dn,
                  MixSeed(static_cast<std::uint64_t>(study.seed) ^ kRenderTag,
                          static_cast<std::uint64_t>(oc.study_index)));
}

// Frame k of the flight as the camera takes it; the noise of throw `throw_index`'s frame k.
cv::Mat RenderImage(const Study& study, const ObservedCamera& oc, const Renderer& renderer,
                    const Trajectory& flight, int throw_index, int k) {
  Rng rng(static_cast<std::uint64_t>(study.seed) ^ kRenderTag,
          (static_cast<std::uint64_t>(throw_index) * 1000 + static_cast<std::uint64_t>(k)) * 64 +
              static_cast<std::uint64_t>(oc.study_index));
  return renderer.Render(ExposurePositions(flight, k, study.imaging.render), study.object.radius_m,
                         study.object.color_rgb, rng);
}

}  // namespace

Trajectory RenderThrow(const Study& study, const std::vector<ObservedCamera>& cameras,
                       int throw_index,
                       const std::function<void(const ObservedCamera&, const cv::Mat&)>& on_camera,
                       const std::function<void(const ObservedCamera&, const RenderedFrame&)>&
                           on_frame) {
  THROWCAM_CHECK(throw_index >= 0 && throw_index < study.launch.throws, "throw", throw_index,
                 "of", study.launch.throws);
  const auto seed = static_cast<std::uint64_t>(study.seed);
  CvodeIntegrator integrator;
  const Trajectory flight = integrator.Fly(DrawThrow(study.launch, study.object, seed, throw_index),
                                           study.environment, study.capture);
  std::vector<ObservedCamera> observed = cameras;
  AttachViews(study, observed);
  for (const ObservedCamera& oc : observed) {
    const Camera& camera = oc.camera;
    const Renderer renderer = RendererOf(study, oc);
    if (on_camera) on_camera(oc, oc.view.image);
    for (int k = 0; k < flight.frames(); ++k) {
      const Vec3& x = flight.position_m[static_cast<size_t>(k)];
      RenderedFrame f;
      f.frame = k;
      f.t_s = flight.t_s[static_cast<size_t>(k)];
      f.image = RenderImage(study, oc, renderer, flight, throw_index, k);
      const SphereImage image = ProjectSphere(camera, x, study.object.radius_m);
      f.visibility = image.visibility;
      const auto predicted = PredictSphere(camera, x, study.object.radius_m);
      if (image.Visible() && predicted) {
        Measurement m;
        m.visible = true;
        m.center_px = predicted->center_px;
        m.radius_px = predicted->radius_px;
        f.outline = FromIdealPixels(camera, m);
      }
      on_frame(oc, f);
    }
  }
  return flight;
}

std::vector<cv::Mat> RenderFrame(const Study& study, std::vector<ObservedCamera> cameras,
                                 const Trajectory& flight, int frame, int throw_index) {
  THROWCAM_CHECK(frame >= 0 && frame < flight.frames(), "frame", frame, "of", flight.frames());
  AttachViews(study, cameras);
  std::vector<cv::Mat> images;
  for (const ObservedCamera& oc : cameras) {
    images.push_back(RenderImage(study, oc, RendererOf(study, oc), flight, throw_index, frame));
  }
  return images;
}

}  // namespace throwcam

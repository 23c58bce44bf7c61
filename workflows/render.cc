#include "workflows/render.h"

#include "dynamics/cvode_integrator.h"
#include "dynamics/flight_model.h"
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

constexpr std::uint64_t kRenderRigTag = 0x72656e64726967ULL;  // "rendrig"

std::uint64_t FrameStream(const ObservedCamera& oc, int throw_index, int k) {
  return (static_cast<std::uint64_t>(throw_index) * 1000 + static_cast<std::uint64_t>(k)) * 64 +
         static_cast<std::uint64_t>(oc.study_index);
}

// How late camera c of a true rig exposes frame k, and the ball's radius in that view.
std::pair<double, double> TrueExposure(const Study& study, const ObservedCamera& oc,
                                       const TrueRig& rig, size_t c, int throw_index, int k) {
  Rng rng(static_cast<std::uint64_t>(study.seed) ^ kRenderRigTag, FrameStream(oc, throw_index, k));
  const double late = rig.clock_offset_s[c] + rig.jitter_sigma_s[c] * rng.Normal();
  const double radius = rig.radius_m + rig.out_of_roundness_m * rng.Normal();
  return {late, radius};
}

// Frame k of the flight as the camera takes it; the noise of throw `throw_index`'s frame k.
// With a true rig's camera c of it: at its clock, its radius and its rows' times.
cv::Mat RenderImage(const Study& study, const ObservedCamera& oc, const Renderer& renderer,
                    const Trajectory& flight, int throw_index, int k, const TrueRig* rig = nullptr,
                    size_t c = 0, const FlightModel* model = nullptr) {
  Rng rng(static_cast<std::uint64_t>(study.seed) ^ kRenderTag, FrameStream(oc, throw_index, k));
  if (rig == nullptr) {
    return renderer.Render(ExposurePositions(flight, k, study.imaging.render),
                           study.object.radius_m, study.object.color_rgb, rng);
  }
  const auto [late, radius] = TrueExposure(study, oc, *rig, c, throw_index, k);
  const Vec3& v = flight.velocity_m_s[static_cast<size_t>(k)];
  const Vec3 a = model->Acceleration(v);
  RowMotion rows;
  rows.readout_s = rig->readout_s[c];
  rows.velocity_m_s = v + a * late;
  rows.acceleration_m_s2 = a;
  return renderer.Render(ExposurePositions(flight, k, study.imaging.render, late, a), radius,
                         study.object.color_rgb, rng, rows);
}

}  // namespace

Trajectory RenderThrow(const Study& study, const std::vector<ObservedCamera>& cameras,
                       int throw_index,
                       const std::function<void(const ObservedCamera&, const cv::Mat&)>& on_camera,
                       const std::function<void(const ObservedCamera&, const RenderedFrame&)>&
                           on_frame,
                       int rig_draw, TrueRig* true_rig) {
  THROWCAM_CHECK(throw_index >= 0 && throw_index < study.launch.throws, "throw", throw_index,
                 "of", study.launch.throws);
  const auto seed = static_cast<std::uint64_t>(study.seed);
  CvodeIntegrator integrator;
  const Throw t = DrawThrow(study.launch, study.object, seed, throw_index);
  const Trajectory flight = integrator.Fly(t, study.environment, study.capture);
  const FlightModel model = FlightModel::Make(t.object, study.environment, t.launch.spin_rad_s);
  std::vector<ObservedCamera> observed = cameras;
  const RigBudget budget = BudgetFor(study, cameras);
  std::optional<TrueRig> rig;
  if (!budget.IsIdeal()) {
    std::vector<int> streams;
    for (const ObservedCamera& c : cameras) streams.push_back(c.study_index);
    rig = DrawTrueRig(CamerasOf(cameras), streams, budget, study.object.radius_m, seed, rig_draw);
    for (size_t c = 0; c < observed.size(); ++c) observed[c].camera = rig->cameras[c];
  }
  if (true_rig) *true_rig = rig ? *rig : BelievedRig(CamerasOf(cameras), study.object.radius_m);
  AttachViews(study, observed);
  for (size_t c = 0; c < observed.size(); ++c) {
    const ObservedCamera& oc = observed[c];
    const Camera& camera = oc.camera;
    const Renderer renderer = RendererOf(study, oc);
    if (on_camera) on_camera(oc, oc.view.image);
    for (int k = 0; k < flight.frames(); ++k) {
      const Vec3& x = flight.position_m[static_cast<size_t>(k)];
      RenderedFrame f;
      f.frame = k;
      f.t_s = flight.t_s[static_cast<size_t>(k)];
      f.exposure_t_s = f.t_s;
      f.image = RenderImage(study, oc, renderer, flight, throw_index, k, rig ? &*rig : nullptr, c,
                            &model);
      // The outline as rendered: under a true rig, where the ball was when this camera exposed
      // it (its clock; a rolling shutter's rows aside), with the view's radius.
      Vec3 at = x;
      double radius = study.object.radius_m;
      if (rig) {
        const auto [late, view_radius] = TrueExposure(study, oc, *rig, c, throw_index, k);
        const Vec3& v = flight.velocity_m_s[static_cast<size_t>(k)];
        at = x + v * late + 0.5 * late * late * model.Acceleration(v);
        radius = view_radius;
        f.exposure_t_s = f.t_s + late;
      }
      const SphereImage image = ProjectSphere(camera, at, radius);
      f.visibility = image.visibility;
      const auto predicted = PredictSphere(camera, at, radius);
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

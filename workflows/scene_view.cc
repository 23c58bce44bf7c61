#include "workflows/scene_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dynamics/cvode_integrator.h"
#include "dynamics/launch.h"
#include "dynamics/rigid_body.h"
#include "imaging/sphere_projection.h"
#include "imaging/part_pose.h"
#include "imaging/renderer.h"
#include "studies/backgrounds.h"
#include "workflows/network.h"
#include "workflows/parts.h"
#include "workflows/observed_camera.h"
#include "workflows/render.h"

namespace throwcam {
namespace {

// The kinds of the world's surfaces, in the order the plant loader adds them
// (world/build.cc): floor, walls, the plant's boxes, generated boxes, occluding keep-outs,
// cylinders, meshes.
std::vector<std::string> SurfaceKinds(const Study& study, size_t surfaces) {
  const PlantOptions& p = study.plant;
  size_t keep_out = 0;
  for (const KeepOutBox& k : study.planner.keep_out) keep_out += k.occludes ? 1 : 0;
  std::vector<std::string> kinds = {"floor", "walls"};
  kinds.insert(kinds.end(), p.boxes.size(), "box");
  const size_t fixed = 2 + p.boxes.size() + keep_out + p.cylinders.size() + p.meshes.size();
  const size_t generated = surfaces > fixed ? surfaces - fixed : 0;
  kinds.insert(kinds.end(), generated, "generated");
  kinds.insert(kinds.end(), keep_out, "keep-out");
  kinds.insert(kinds.end(), p.cylinders.size(), "cylinder");
  kinds.insert(kinds.end(), p.meshes.size(), "mesh");
  kinds.resize(surfaces, "mesh");
  return kinds;
}

// The axis-aligned box around a surface's vertices, as 8 vertices and 12 triangles.
void ToBoundingBox(SceneSurface& s) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  for (size_t i = 0; i + 2 < s.xyz.size(); i += 3) {
    const Eigen::Vector3f p(s.xyz[i], s.xyz[i + 1], s.xyz[i + 2]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  s.xyz.clear();
  for (int corner = 0; corner < 8; ++corner) {
    s.xyz.push_back((corner & 1) ? hi.x() : lo.x());
    s.xyz.push_back((corner & 2) ? hi.y() : lo.y());
    s.xyz.push_back((corner & 4) ? hi.z() : lo.z());
  }
  s.triangles = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  s.simplified = true;
}

// Keeps the page's triangles under `max`: the largest surfaces become their bounding boxes.
void Simplify(std::vector<SceneSurface>& surfaces, size_t max) {
  size_t total = 0;
  for (const SceneSurface& s : surfaces) total += s.triangles.size() / 3;
  std::vector<size_t> order(surfaces.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return surfaces[a].triangles.size() > surfaces[b].triangles.size();
  });
  for (size_t i : order) {
    if (total <= max) break;
    const size_t before = surfaces[i].triangles.size() / 3;
    if (before <= 12) break;
    ToBoundingBox(surfaces[i]);
    total -= before - 12;
  }
}

std::vector<SceneSurface> Surfaces(const Study& study) {
  std::vector<SceneSurface> out;
  if (!study.world) return out;
  const World& world = *study.world;
  const std::vector<std::string> kinds = SurfaceKinds(study, world.surfaces().size());
  for (size_t i = 0; i < world.surfaces().size(); ++i) {
    const Surface& s = world.surfaces()[i];
    SceneSurface v;
    v.name = s.name;
    v.kind = kinds[i];
    for (int c = 0; c < 3; ++c) v.rgb[static_cast<size_t>(c)] = static_cast<int>(std::lround(s.rgb[c]));
    out.push_back(std::move(v));
  }
  for (size_t b = 0; b < study.plant.boxes.size(); ++b) out[2 + b].center_m = study.plant.boxes[b].center_m;
  for (const WorldMesh& m : world.Meshes()) {
    SceneSurface& v = out[static_cast<size_t>(m.surface)];
    const auto base = static_cast<std::uint32_t>(v.xyz.size() / 3);
    v.xyz.insert(v.xyz.end(), m.xyz.begin(), m.xyz.end());
    for (std::uint32_t t : m.triangles) v.triangles.push_back(base + t);
    v.source_triangles += m.triangles.size() / 3;
  }
  return out;
}

SceneCameraView CameraView(const Camera& camera, const CameraSpec& spec, const std::string& group) {
  SceneCameraView v;
  v.name = camera.name;
  v.group = group;
  v.position_m = spec.position_m;  // as the file gives it (the pose's centre to 1e-16 m)
  v.world_from_camera = camera.pose.rotation.transpose();
  const Vec3 angles = camera.pose.YawPitchRollRad();
  v.yaw_deg = RadToDeg(angles.x());
  v.pitch_deg = RadToDeg(angles.y());
  v.roll_deg = spec.roll_deg;  // as the file gives it (the pose's to 1e-16 degrees)
  const Intrinsics& k = camera.intrinsics;
  v.width_px = k.width_px;
  v.height_px = k.height_px;
  v.fx_px = k.fx_px;
  v.fy_px = k.fy_px;
  v.cx_px = k.cx_px;
  v.cy_px = k.cy_px;
  const std::array<Vec2, 4> corners = {Vec2(-0.5, -0.5), Vec2(k.width_px - 0.5, -0.5),
                                       Vec2(k.width_px - 0.5, k.height_px - 0.5),
                                       Vec2(-0.5, k.height_px - 0.5)};
  for (size_t c = 0; c < 4; ++c) {
    const Vec3 ray((corners[c].x() - k.cx_px) / k.fx_px, (corners[c].y() - k.cy_px) / k.fy_px, 1.0);
    v.corner_rays[c] = (v.world_from_camera * ray).normalized();
  }
  return v;
}

// The surface on the line of sight from the camera to the ball's centre, if any.
std::string HiddenBy(const Study& study, const Vec3& from, const Vec3& to) {
  if (!study.world) return {};
  const Vec3 d = to - from;
  const double length = d.norm();
  const auto hit = study.world->Intersect(from, d / length, length);
  return hit ? study.world->surfaces()[static_cast<size_t>(hit->surface)].name : std::string();
}

SceneModel OneCameraScene(const SceneModel& scene, int index) {
  SceneModel one = scene;
  one.camera_noise_dn = {scene.NoiseOf(index)};
  return one;
}

}  // namespace

namespace {

// The part's surface in its body frame, each triangle with its face's colour.
ScenePart PartSurface(const StudyPart& part) {
  ScenePart out;
  const PartGeometry& g = part.geometry;
  const auto add = [&](const Vec3& v) {
    for (int c = 0; c < 3; ++c) out.xyz.push_back(static_cast<float>(v[c]));
    return static_cast<std::uint32_t>(out.xyz.size() / 3 - 1);
  };
  const auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, int face) {
    out.triangles.insert(out.triangles.end(), {a, b, c});
    out.triangle_rgb.push_back(part.look.face_rgb[static_cast<size_t>(face)]);
  };
  switch (g.kind) {
    case PartKind::kCylinder: {
      out.kind = "cylinder";
      constexpr int kSides = 32;
      const double h = 0.5 * g.length_m;
      const std::uint32_t top = add(Vec3(0, 0, h));
      const std::uint32_t bottom = add(Vec3(0, 0, -h));
      for (int k = 0; k < kSides; ++k) {
        const double a = 2 * kPi * k / kSides;
        add(Vec3(g.radius_m * std::cos(a), g.radius_m * std::sin(a), h));
        add(Vec3(g.radius_m * std::cos(a), g.radius_m * std::sin(a), -h));
      }
      for (int k = 0; k < kSides; ++k) {
        const auto a0 = static_cast<std::uint32_t>(2 + 2 * k);
        const auto a1 = static_cast<std::uint32_t>(2 + 2 * ((k + 1) % kSides));
        triangle(top, a0, a1, 1);
        triangle(bottom, a1 + 1, a0 + 1, 2);
        triangle(a0, a0 + 1, a1 + 1, 0);
        triangle(a0, a1 + 1, a1, 0);
      }
      break;
    }
    case PartKind::kBox: {
      out.kind = "box";
      const Vec3 h = 0.5 * g.edges_m;
      for (int axis = 0; axis < 3; ++axis) {
        for (const int sign : {1, -1}) {
          const int a = (axis + 1) % 3;
          const int b = (axis + 2) % 3;
          const double around[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
          std::uint32_t corners[4];
          for (int c = 0; c < 4; ++c) {
            Vec3 v;
            v[axis] = sign * h[axis];
            v[a] = around[c][0] * h[a];
            v[b] = around[c][1] * h[b];
            corners[c] = add(v);
          }
          const int face = 2 * axis + (sign > 0 ? 0 : 1);
          // Wound outward: (a, b, axis) is right-handed.
          if (sign > 0) {
            triangle(corners[0], corners[1], corners[2], face);
            triangle(corners[0], corners[2], corners[3], face);
          } else {
            triangle(corners[0], corners[2], corners[1], face);
            triangle(corners[0], corners[3], corners[2], face);
          }
        }
      }
      break;
    }
    case PartKind::kMesh: {
      out.kind = "mesh";
      for (const Vec3& v : g.mesh->vertices) add(v);
      for (size_t t = 0; t < g.mesh->triangles.size(); ++t) {
        const auto& tri = g.mesh->triangles[t];
        triangle(tri[0], tri[1], tri[2], static_cast<int>(t));
      }
      break;
    }
  }
  out.roll_unobservable = UnobservableRotationAxis(g, Quat::Identity()).has_value();
  return out;
}

// The nominal launch (no jitter) of a part, flown as the rigid body at `fps`, `frames` frames.
RigidTrajectory NominalPartFlight(const Study& study, const StudyPart& part, int oversample) {
  CaptureOptions capture = study.capture;
  capture.fps = study.capture.fps * oversample;
  capture.frames = (study.capture.frames - 1) * oversample + 1;
  RigidBodyIntegrator integrator;
  return integrator.Fly(part.model, NominalPartLaunch(study, part), capture);
}

SceneView BuildPartSceneView(const Study& study, const SceneViewOptions& options) {
  if (!options.networks.empty()) {
    throw InputError(study.Where("object.shape"),
                     "a part's view shows the study's cameras and a plan's; networks are the "
                     "ball's only");
  }
  const StudyPart part = PartOfStudy(study);
  SceneView view;
  view.study = study.name;
  view.ball_radius_m = part.geometry.BoundingRadiusM();
  view.ball_rgb = study.object.color_rgb;
  view.catch_plane_y_m = study.capture.catch_plane_y_m;
  view.surfaces = Surfaces(study);
  Simplify(view.surfaces, options.max_triangles);
  view.part = PartSurface(part);
  const RigidTrajectory nominal = NominalPartFlight(study, part, 1);
  std::vector<PartPose> poses;
  std::vector<PartExposure> exposures;  // each frame's motion over the exposure
  const RenderOptions& render = study.imaging.render;
  for (size_t k = 0; k < nominal.states.size(); ++k) {
    const RigidBodyState& x = nominal.states[k];
    view.frame_t_s.push_back(nominal.t_s[k]);
    view.frames_m.push_back(x.position_m);
    view.part->orientations.push_back(x.orientation);
    poses.push_back({x.position_m, x.orientation});
    exposures.push_back(ExposureOf(render, x));
  }
  const RigidTrajectory curve = NominalPartFlight(study, part, std::max(1, options.curve_oversample));
  for (const RigidBodyState& x : curve.states) view.curve_m.push_back(x.position_m);
  if (curve.catch_state) {
    view.curve_m.push_back(curve.catch_state->position_m);
    view.catch_point_m = curve.catch_state->position_m;
  }
  const int frames = static_cast<int>(poses.size());
  view.image_frame = options.image_frame < 0 ? frames / 2 : options.image_frame;
  if (view.image_frame >= frames) {
    throw InputError({"--frame", 0, 0}, "the nominal flight has " + std::to_string(frames) +
                                            " frames (0-" + std::to_string(frames - 1) + ")");
  }
  const int cloud = std::min(options.cloud_throws, study.launch.throws);
  for (int i = 0; i < cloud; ++i) {
    const RigidTrajectory t = FlyPart(study, part.model, part.attitude, i);
    std::vector<Vec3> centres;
    for (const RigidBodyState& x : t.states) centres.push_back(x.position_m);
    view.throws_m.push_back(std::move(centres));
  }
  // The study's cameras, then the plan's.
  std::vector<CameraSpec> specs = study.cameras;
  specs.insert(specs.end(), options.plan.begin(), options.plan.end());
  const size_t study_count = study.cameras.size();
  std::vector<Camera> cameras;
  std::vector<PlantView> plants;
  std::vector<double> sigmas;
  for (const CameraSpec& spec : specs) {
    cameras.push_back(MakeCamera(spec, study.sensor));
    plants.push_back(ViewFor(study, cameras.back()));
    sigmas.push_back(study.SensorOf(spec).noise_sigma_dn);
  }
  ProgressCounter progress(options.progress, "view", static_cast<long>(cameras.size()));
  for (size_t c = 0; c < cameras.size(); ++c) {
    const Camera& camera = cameras[c];
    SceneCameraView v = CameraView(camera, specs[c], c >= study_count ? "plan" : "study");
    const Intrinsics& in = camera.intrinsics;
    for (size_t k = 0; k < poses.size(); ++k) {
      const PartPose& pose = poses[k];
      CameraFrameView f;
      const cv::Rect b = PartPixelBounds(camera, part.geometry, pose);
      const cv::Rect sensor(0, 0, in.width_px, in.height_px);
      const Visibility visibility = b.area() == 0                ? Visibility::kBehindCamera
                                    : (b & sensor) == b          ? Visibility::kInImage
                                    : (b & sensor).area() > 0    ? Visibility::kPartlyInImage
                                                                 : Visibility::kOutsideImage;
      f.visibility = ToString(visibility);
      const PointProjection p = ProjectPoint(camera, pose.position_m);
      if (p.visibility != Visibility::kBehindCamera) f.pixel = p.pixel;
      f.radius_px = 0.5 * std::max(b.width, b.height);
      f.hidden_by = HiddenBy(study, camera.pose.Center(), pose.position_m);
      f.hidden = !f.hidden_by.empty();
      f.seen = visibility == Visibility::kInImage && !f.hidden;
      f.detect_probability = f.seen ? 1.0 : 0.0;
      if (f.seen) {
        const PartPoseUncertainty u = PartPoseInformation(
            {{&camera, &plants[c].image, nullptr, sigmas[c], exposures[k]}}, part.geometry, part.look, pose);
        if (u.covariance.size() > 0) f.error_mm = 1e3 * std::sqrt(u.PositionCovariance().trace());
      }
      v.frames.push_back(std::move(f));
    }
    view.cameras.push_back(std::move(v));
    progress.Tick();
  }
  const auto add_set = [&](const std::string& name, size_t first, size_t last) {
    if (first == last) return;
    SceneSet set;
    set.name = name;
    for (size_t c = first; c < last; ++c) set.cameras.push_back(cameras[c].name);
    for (size_t k = 0; k < poses.size(); ++k) {
      SetFrameView f;
      std::vector<PartView> seeing;
      for (size_t c = first; c < last; ++c) {
        if (!view.cameras[c].frames[k].seen) continue;
        f.seen_by.push_back(cameras[c].name);
        seeing.push_back({&cameras[c], &plants[c].image, nullptr, sigmas[c], exposures[k]});
      }
      // As the planner and the check count them: two views at least.
      if (seeing.size() >= 2) {
        const PartPoseUncertainty u = PartPoseInformation(seeing, part.geometry, part.look, poses[k]);
        if (u.covariance.size() > 0) {
          f.error_mm = 1e3 * std::sqrt(u.PositionCovariance().trace());
          f.orientation_deg = RadToDeg(std::sqrt(u.RotationCovariance().trace()));
          f.lost_probability = 0.0;
        }
      }
      if (f.error_mm) {
        set.total_error_mm += *f.error_mm;
      } else {
        ++set.lost_frames;
      }
      set.frames.push_back(std::move(f));
    }
    view.sets.push_back(std::move(set));
  };
  add_set("study", 0, study_count);
  add_set("plan", study_count, cameras.size());
  if (options.images) {
    const size_t shown_k = static_cast<size_t>(view.image_frame);
    for (size_t c = 0; c < cameras.size(); ++c) {
      const Renderer renderer(cameras[c], plants[c], study.imaging.render, sigmas[c],
                              static_cast<std::uint64_t>(study.seed) * 131 + c);
      Rng rng(static_cast<std::uint64_t>(study.seed), static_cast<std::uint64_t>(c));
      view.cameras[c].image = renderer.RenderPart(part.geometry, part.look,
                                                  exposures[shown_k].Poses(poses[shown_k]), rng);
    }
  }
  return view;
}

}  // namespace

SceneView BuildSceneView(const Study& study, const SceneViewOptions& options) {
  if (study.object.shape) return BuildPartSceneView(study, options);
  SceneView view;
  view.study = study.name;
  view.ball_radius_m = study.object.radius_m;
  view.ball_rgb = study.object.color_rgb;
  view.catch_plane_y_m = study.capture.catch_plane_y_m;
  view.surfaces = Surfaces(study);
  Simplify(view.surfaces, options.max_triangles);

  const Trajectory nominal = NominalFlight(study, 1);
  view.frame_t_s = nominal.t_s;
  view.frames_m = nominal.position_m;
  const Trajectory curve = NominalFlight(study, std::max(1, options.curve_oversample));
  // A network's lanes, each in its colour, where they are in the plant.
  for (const Lane& lane : study.network.lanes) {
    const Trajectory path =
        InPlant(lane.frame, NominalFlight(LaneStudy(study, lane), options.curve_oversample));
    SceneLane l;
    l.name = lane.name;
    l.rgb = lane.color_rgb;
    l.curve_m = path.position_m;
    if (path.catch_event) l.curve_m.push_back(path.catch_event->position_m);
    view.lanes.push_back(std::move(l));
  }
  view.curve_m = curve.position_m;
  if (curve.catch_event) {
    view.curve_m.push_back(curve.catch_event->position_m);
    view.catch_point_m = curve.catch_event->position_m;
  }
  const int frames = nominal.frames();
  view.image_frame = options.image_frame < 0 ? frames / 2 : options.image_frame;
  if (view.image_frame >= frames) {
    throw InputError({"--frame", 0, 0}, "the nominal flight has " + std::to_string(frames) +
                                            " frames (0-" + std::to_string(frames - 1) + ")");
  }

  CvodeIntegrator integrator;
  const int cloud = std::min(options.cloud_throws, study.launch.throws);
  for (int i = 0; i < cloud; ++i) {
    const Trajectory t = integrator.Fly(
        DrawThrow(study.launch, study.object, static_cast<std::uint64_t>(study.seed), i),
        study.environment, study.capture);
    view.throws_m.push_back(t.position_m);
  }

  // The study's cameras, then the plan's (numbered after them, as the planner's candidates).
  std::vector<ObservedCamera> cameras = StudyCameras(study);
  const size_t study_count = cameras.size();
  // Then each network's, as if the plan's: spec and network by camera.
  std::vector<const CameraSpec*> specs;
  std::vector<std::string> network_of;
  for (const CameraSpec& c : study.cameras) specs.push_back(&c);
  network_of.resize(specs.size());
  for (const CameraSpec& c : options.plan) {
    specs.push_back(&c);
    network_of.emplace_back();
  }
  for (const SceneNetwork& n : options.networks) {
    for (const CameraSpec& c : n.cameras) {
      specs.push_back(&c);
      network_of.push_back(n.name);
    }
  }
  for (size_t i = study_count; i < specs.size(); ++i) {
    cameras.push_back(CandidateCamera(study, MakeCamera(*specs[i], study.sensor), static_cast<int>(i)));
  }
  const SceneModel scene = SceneFor(study, cameras);
  const RigBudget budget = BudgetFor(study, cameras);
  const bool real = !budget.IsIdeal();
  // A camera set's frames of the nominal flight under the rig's budget, its breakdown.
  const auto under_budget = [&](const std::vector<ObservedCamera>& members, ErrorBreakdown* b) {
    const std::vector<FrameBudgetForecast> f =
        PredictFlightBudget(CamerasOf(members), nominal.position_m, nominal.velocity_m_s,
                            study.object.radius_m, study.imaging.noise_model,
                            SceneFor(study, members), BudgetFor(study, members));
    std::vector<std::optional<FrameErrorBudget>> budgets;
    for (const FrameBudgetForecast& p : f) budgets.push_back(p.budget);
    std::array<double, kErrorSources> variance{};
    AddToBreakdown(budgets, 1.0, *b, variance);
    FinishBreakdown(variance, *b);
    return f;
  };
  ProgressCounter progress(options.progress, "view", static_cast<long>(cameras.size()));
  const NoiseModel& noise = study.imaging.noise_model;
  const double r = study.object.radius_m;
  for (size_t c = 0; c < cameras.size(); ++c) {
    const bool planned = c >= study_count;
    SceneCameraView v = CameraView(cameras[c].camera, *specs[c], planned ? "plan" : "study");
    v.network = network_of[c];
    const SceneModel one = OneCameraScene(scene, static_cast<int>(c));
    for (int k = 0; k < frames; ++k) {
      const Vec3& x = nominal.position_m[static_cast<size_t>(k)];
      CameraFrameView f;
      const SphereImage image = ProjectSphere(cameras[c].camera, x, r);
      f.visibility = ToString(image.visibility);
      if (image.visibility != Visibility::kBehindCamera &&
          image.visibility != Visibility::kCameraInsideSphere) {
        const PointProjection p = ProjectPoint(cameras[c].camera, x);
        if (p.visibility != Visibility::kBehindCamera) f.pixel = p.pixel;
      }
      const ViewAssessment a =
          AssessView(cameras[c].camera, static_cast<int>(c), x, r, noise, scene);
      f.seen = a.measurement.has_value();
      f.hidden = a.hidden;
      f.detect_probability = a.detect_probability;
      if (a.measurement) f.radius_px = a.measurement->radius_px;
      if (a.hidden) f.hidden_by = HiddenBy(study, v.position_m, x);
      double lost = 1.0;
      if (!real) {
        if (const auto cov = PredictCovariance({cameras[c].camera}, x, r, noise, one, &lost)) {
          f.error_mm = 1000.0 * ExpectedErrorNorm(*cov);
        }
      }
      v.frames.push_back(std::move(f));
    }
    if (real) {
      ErrorBreakdown b;
      const std::vector<FrameBudgetForecast> alone = under_budget({cameras[c]}, &b);
      for (int k = 0; k < frames; ++k) {
        const auto& p = alone[static_cast<size_t>(k)].budget;
        if (p) v.frames[static_cast<size_t>(k)].error_mm = 1000.0 * ExpectedErrorNorm(p->total);
      }
      v.budget = b;
    }
    view.cameras.push_back(std::move(v));
    progress.Tick();
  }

  auto add_set = [&](const std::string& name, size_t first, size_t last) {
    if (first == last) return;
    SceneSet set;
    set.name = name;
    std::vector<Camera> members;
    std::vector<ObservedCamera> observed(cameras.begin() + static_cast<long>(first),
                                         cameras.begin() + static_cast<long>(last));
    for (const ObservedCamera& oc : observed) {
      members.push_back(oc.camera);
      set.cameras.push_back(oc.camera.name);
    }
    const SceneModel set_scene = SceneFor(study, observed);
    std::vector<FrameBudgetForecast> fused;
    if (real) {
      ErrorBreakdown b;
      fused = under_budget(observed, &b);
      set.budget = b;
    }
    for (int k = 0; k < frames; ++k) {
      SetFrameView f;
      for (size_t c = first; c < last; ++c) {
        if (view.cameras[c].frames[static_cast<size_t>(k)].seen) f.seen_by.push_back(cameras[c].camera.name);
      }
      const Vec3& x = nominal.position_m[static_cast<size_t>(k)];
      std::optional<Mat3> cov;
      if (real) {
        f.lost_probability = fused[static_cast<size_t>(k)].lost_probability;
        if (fused[static_cast<size_t>(k)].budget) cov = fused[static_cast<size_t>(k)].budget->total;
      } else {
        cov = PredictCovariance(members, x, r, noise, set_scene, &f.lost_probability);
      }
      if (cov) {
        f.error_mm = 1000.0 * ExpectedErrorNorm(*cov);
        set.total_error_mm += *f.error_mm;
      } else {
        ++set.lost_frames;
      }
      set.frames.push_back(std::move(f));
    }
    view.sets.push_back(std::move(set));
  };
  add_set("study", 0, study_count);
  const size_t plan_end = study_count + options.plan.size();
  add_set("plan", study_count, plan_end);
  size_t first = plan_end;
  for (const SceneNetwork& n : options.networks) {
    add_set(n.name, first, first + n.cameras.size());
    first += n.cameras.size();
  }

  if (options.images) {
    size_t drawn = plan_end;
    for (size_t n = 0; n < options.networks.size() && n < options.image_networks; ++n) {
      drawn += options.networks[n].cameras.size();
    }
    const std::vector<ObservedCamera> shown(cameras.begin(), cameras.begin() + static_cast<long>(drawn));
    const std::vector<cv::Mat> images = RenderFrame(study, shown, nominal, view.image_frame);
    for (size_t c = 0; c < images.size(); ++c) view.cameras[c].image = images[c];
  }
  return view;
}

}  // namespace throwcam

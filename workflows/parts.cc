#include "workflows/parts.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>

#include "core/parallel.h"
#include "core/random.h"
#include "imaging/part_pose.h"
#include "imaging/renderer.h"
#include "prediction/part_filter.h"
#include "studies/backgrounds.h"
#include "studies/study_error.h"
#include "workflows/plan.h"
#include "workflows/planning.h"

namespace throwcam {
namespace {

const ShapeSpec& ShapeOf(const Study& study) {
  THROWCAM_CHECK(study.object.shape.has_value(), "the study's object is a sphere");
  return *study.object.shape;
}

// A closed mesh's area shown to the flow along u: half the sum of |n . u| over its triangles'
// areas (exact for a convex mesh; an upper bound otherwise).
double MeshProjectedArea(const TriangleMesh& mesh, const Vec3& u) {
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    area += 0.25 * std::abs(n.dot(u));
  }
  return area;
}

double PartRatioMedian(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

RigidBodyModel PartFlightModel(const Study& study) {
  const ShapeSpec& shape = ShapeOf(study);
  const ObjectProperties& object = study.object;
  RigidBodyModel model;
  model.gravity_m_s2 = Vec3(0, 0, -study.environment.gravity_m_s2);
  RigidBodyAero aero;
  aero.air_density_kg_m3 = study.environment.air_density_kg_m3;
  aero.drag_coefficient = object.drag_coefficient;
  switch (shape.kind) {
    case ShapeKind::kCylinder: {
      model.mass = SolidCylinder(object.mass_kg, shape.radius_m, shape.length_m);
      const double r = shape.radius_m;
      const double l = shape.length_m;
      aero.projected_area_m2 = [r, l](const Vec3& u) { return CylinderProjectedArea(r, l, u); };
      break;
    }
    case ShapeKind::kBox: {
      model.mass = SolidBox(object.mass_kg, shape.edges_m);
      const Vec3 e = shape.edges_m;
      aero.projected_area_m2 = [e](const Vec3& u) { return BoxProjectedArea(e, u); };
      break;
    }
    case ShapeKind::kMesh: {
      THROWCAM_CHECK(study.part_mesh != nullptr, "the mesh part's file is not loaded");
      const std::shared_ptr<const TriangleMesh> mesh = study.part_mesh;
      const MeshMassProperties unit = MeshMass(mesh->vertices, mesh->triangles, 1.0);
      const MeshMassProperties m =
          MeshMass(mesh->vertices, mesh->triangles, object.mass_kg / unit.volume_m3);
      model.mass = m.principal;
      aero.projected_area_m2 = [mesh](const Vec3& u) { return MeshProjectedArea(*mesh, u); };
      break;
    }
  }
  if (object.drag_coefficient > 0 && study.environment.air_density_kg_m3 > 0) model.aero = aero;
  return model;
}

AttitudeLaunch PartAttitude(const Study& study) {
  const ShapeSpec& shape = ShapeOf(study);
  AttitudeLaunch attitude;
  attitude.attitude_deg = shape.attitude_deg;
  attitude.attitude_jitter_deg = shape.attitude_jitter_deg;
  attitude.angular_velocity_body_rad_s = shape.spin_rad_s;
  attitude.angular_velocity_jitter_rad_s = shape.spin_jitter_rad_s;
  return attitude;
}

StudyPart PartOfStudy(const Study& study) {
  const ShapeSpec& shape = ShapeOf(study);
  StudyPart part;
  part.model = PartFlightModel(study);
  part.attitude = PartAttitude(study);
  switch (shape.kind) {
    case ShapeKind::kCylinder:
      part.geometry = PartGeometry::Cylinder(shape.radius_m, shape.length_m);
      break;
    case ShapeKind::kBox:
      part.geometry = PartGeometry::Box(shape.edges_m);
      break;
    case ShapeKind::kMesh:
      THROWCAM_CHECK(study.part_mesh != nullptr, "the mesh part's file is not loaded");
      part.geometry = PartGeometry::Mesh(*study.part_mesh);
      break;
  }
  part.look.face_rgb = shape.face_colors_rgb;
  if (part.look.face_rgb.size() == 1) {
    // One colour for all of a mesh's triangles.
    part.look.face_rgb.assign(static_cast<size_t>(part.geometry.FaceCount()), shape.face_colors_rgb[0]);
  }
  if (part.look.face_rgb.empty()) {
    part.look.face_rgb.assign(static_cast<size_t>(part.geometry.FaceCount()), study.object.color_rgb);
  }
  part.look.ambient = study.imaging.render.ambient;
  part.look.light_direction = study.imaging.render.light_direction;
  return part;
}

RigidBodyState NominalPartLaunch(const Study& study, const StudyPart& part) {
  Throw nominal;
  nominal.launch = study.launch.nominal;
  nominal.object = study.object;
  AttitudeLaunch attitude = part.attitude;
  attitude.attitude_jitter_deg = Vec3::Zero();
  attitude.angular_velocity_jitter_rad_s = Vec3::Zero();
  return RigidLaunchOf(nominal, attitude, 0);
}

PartExposure ExposureOf(const RenderOptions& render, const Vec3& velocity_m_s,
                        const Vec3& angular_velocity_rad_s) {
  PartExposure e;
  e.exposure_s = render.exposure_s;
  e.samples = render.blur_samples;
  e.velocity_m_s = velocity_m_s;
  e.angular_velocity_rad_s = angular_velocity_rad_s;
  return e;
}

PartExposure ExposureOf(const RenderOptions& render, const RigidBodyState& state) {
  return ExposureOf(render, state.velocity_m_s, state.orientation * state.angular_velocity_body_rad_s);
}

RigidTrajectory FlyPart(const Study& study, const RigidBodyModel& model,
                        const AttitudeLaunch& attitude, int throw_index) {
  const std::uint64_t seed = static_cast<std::uint64_t>(study.seed);
  const Throw t = DrawThrow(study.launch, study.object, seed, throw_index);
  // On to the catch plane even past the last frame taken (the catch is where it crosses).
  CaptureOptions capture = study.capture;
  capture.frames = std::max(capture.frames, 1) * 10;
  RigidBodyIntegrator integrator;
  RigidTrajectory flight = integrator.Fly(model, RigidLaunchOf(t, attitude, seed), capture);
  const size_t frames = static_cast<size_t>(study.capture.frames);
  if (flight.states.size() > frames) {
    flight.states.resize(frames);
    flight.t_s.resize(frames);
  }
  return flight;
}

PartCheck CheckPartModel(const Study& study, const PartCheckOptions& options) {
  THROWCAM_CHECK(options.throws >= 1 && options.draws >= 1, "throws =", options.throws,
                 "draws =", options.draws);
  const StudyPart part = PartOfStudy(study);
  if (!study.rig.IsIdeal()) {
    throw InputError(study.Where("rig"),
                     "a part's check draws no true rigs yet (its pose model has no rig budget): "
                     "give 'rig: ideal'");
  }
  PartCheck out;
  out.checked = study;
  out.checked.launch.throws = std::min(options.throws, study.launch.throws);
  out.roll_unobservable = UnobservableRotationAxis(part.geometry, Quat::Identity()).has_value();
  const std::vector<Camera> cameras = study.MakeCameras();
  std::vector<PlantView> views;
  std::vector<double> sigmas;
  for (size_t c = 0; c < cameras.size(); ++c) {
    views.push_back(ViewFor(study, cameras[c]));
    sigmas.push_back(study.SensorOf(study.cameras[c]).noise_sigma_dn);
  }
  const int throws = out.checked.launch.throws;
  const int first = options.first_throw;
  struct ThrowResult {
    std::vector<PartPoseCheck> poses;
    double position_nees = 0;
    double orientation_nees = 0;
    int fits = 0;
    int catches = 0;
    int within = 0;
    double nees = 0;
    double position_err2 = 0, position_var = 0;
    double orientation_err2 = 0, orientation_var = 0;
    double weighted_err2 = 0, weighted_var = 0;
    std::vector<PartCatchCheck> records;
  };
  const int decision = study.planner.decision_frame;
  const GripperSpec gripper = study.gripper.value_or(GripperSpec{});
  const Vec3 nominal_velocity = NominalPartLaunch(study, part).velocity_m_s;
  const bool cylinder = part.geometry.kind == PartKind::kCylinder;
  const int catch_dof = cylinder ? 4 : 5;  // the crossing's x and z, and the observable turns
  // Chi-square 95 % two-sided bounds of 4 and 5 degrees of freedom.
  const double nees_lo = cylinder ? 0.4844 : 0.8312;
  const double nees_hi = cylinder ? 11.1433 : 12.8325;
  std::vector<ThrowResult> results(static_cast<size_t>(throws));
  ProgressCounter progress(options.progress, "throws", throws);
  ParallelFor(throws, options.threads, [&](int item, int) {
    const int i = first + item;
    const RigidTrajectory flight = FlyPart(study, part.model, part.attitude, i);
    ThrowResult& result = results[static_cast<size_t>(item)];
    // The frames to check, each with the cameras that see the part whole and unhidden.
    struct Frame {
      int k = 0;
      PartPose truth;
      PartExposure motion;  // the truth's over the exposure
      std::vector<size_t> cameras;
      PartPoseUncertainty model;
    };
    const RenderOptions& render = study.imaging.render;
    std::vector<Frame> frames;
    for (size_t k = 0; k < flight.states.size(); ++k) {
      Frame f;
      f.k = static_cast<int>(k);
      f.truth = {flight.states[k].position_m, flight.states[k].orientation};
      f.motion = ExposureOf(render, flight.states[k]);
      for (size_t c = 0; c < cameras.size(); ++c) {
        const Intrinsics& in = cameras[c].intrinsics;
        const cv::Rect b = PartPixelBounds(cameras[c], part.geometry, f.truth);
        if (b.area() == 0 || (b & cv::Rect(0, 0, in.width_px, in.height_px)) != b) continue;
        // Hidden anywhere by a plant surface nearer than the part's far side: not whole.
        const double far = (f.truth.position_m - cameras[c].pose.Center()).norm() +
                           part.geometry.BoundingRadiusM();
        double nearest = std::numeric_limits<double>::infinity();
        if (!views[c].depth_m.empty()) {
          double lo = 0;
          cv::minMaxLoc(views[c].depth_m(b), &lo);
          nearest = lo;
        }
        if (nearest < far) continue;
        f.cameras.push_back(c);
      }
      if (f.cameras.size() < 2) continue;
      std::vector<PartView> pv;
      for (size_t c : f.cameras) pv.push_back({&cameras[c], &views[c].image, nullptr, sigmas[c], f.motion});
      f.model = PartPoseInformation(pv, part.geometry, part.look, f.truth);
      if (f.model.covariance.size() == 0) continue;
      frames.push_back(std::move(f));
    }
    std::vector<double> position_err2(frames.size(), 0.0);
    std::vector<double> rotation_err2(frames.size(), 0.0);
    std::vector<int> cold(frames.size(), 0);
    for (int d = 0; d < options.draws; ++d) {
      std::vector<Renderer> renderers;
      for (size_t c = 0; c < cameras.size(); ++c) {
        renderers.emplace_back(cameras[c], views[c], study.imaging.render, sigmas[c],
                               static_cast<std::uint64_t>(study.seed) * 131 + c);
      }
      Rng rng(static_cast<std::uint64_t>(study.seed) ^ 0x706172742d636865ULL,  // "part-che"
              static_cast<std::uint64_t>(i) * 1000 + static_cast<std::uint64_t>(d));
      std::vector<PartPoseFit> track;  // this draw's fits of the frames so far, in order
      std::vector<int> track_k;
      PartFilter filter(part.model, study.capture.catch_plane_y_m, study.capture.fps);
      for (size_t f = 0; f < frames.size(); ++f) {
        const Frame& frame = frames[f];
        std::vector<cv::Mat> images;
        std::vector<PartView> pv;
        images.reserve(frame.cameras.size());
        for (size_t c : frame.cameras) {
          images.push_back(
              renderers[c].RenderPart(part.geometry, part.look, frame.motion.Poses(frame.truth), rng));
        }
        // The motion over the exposure as the track knows it: from its last two poses, or the
        // launch's velocity and no turn before it has them.
        const size_t n = track.size();
        PartExposure motion = ExposureOf(render, nominal_velocity, Vec3::Zero());
        if (n >= 2 && track_k[n - 1] == frame.k - 1 && track_k[n - 2] == frame.k - 2) {
          const PartPose& a = track[n - 2].pose;
          PartPose b = track[n - 1].pose;
          b.orientation = NearestSymmetric(part.geometry, part.look, a.orientation, b.orientation);
          const Eigen::AngleAxisd turn(b.orientation * a.orientation.conjugate());
          motion = ExposureOf(render, (b.position_m - a.position_m) * study.capture.fps,
                              turn.angle() * turn.axis() * study.capture.fps);
        }
        for (size_t j = 0; j < frame.cameras.size(); ++j) {
          const size_t c = frame.cameras[j];
          pv.push_back({&cameras[c], &views[c].image, &images[j], sigmas[c], motion});
        }
        std::optional<PartPoseFit> fit;
        if (n >= 1 && track_k[n - 1] == frame.k - 1) {
          // Predicted from the last two poses' motion (the last one's alone after one).
          PartPose predicted = track[n - 1].pose;
          if (n >= 2 && track_k[n - 2] == frame.k - 2) {
            const PartPose& a = track[n - 2].pose;
            PartPose b = track[n - 1].pose;
            b.orientation = NearestSymmetric(part.geometry, part.look, a.orientation, b.orientation);
            const double dt = 1.0 / study.capture.fps;
            predicted.position_m = 2.0 * b.position_m - a.position_m +
                                   part.model.gravity_m_s2 * dt * dt;
            predicted.orientation = (b.orientation * a.orientation.conjugate() * b.orientation).normalized();
          }
          PartPoseFit tracked = FitPartPose(pv, part.geometry, part.look, predicted);
          // A track that no longer explains the images to within the noise is lost.
          if (tracked.converged && tracked.rms < 1.5) fit = std::move(tracked);
        }
        if (!fit) {
          fit = InitialPartPose(pv, part.geometry, part.look);
          ++cold[f];
          // Nor is a start that does not explain the images: the frame is lost.
          if (fit && !(fit->converged && fit->rms < 1.5)) fit.reset();
          if (!fit) {
            track.clear();
            track_k.clear();
            continue;
          }
        }
        const Vec3 dp = fit->pose.position_m - frame.truth.position_m;
        const Vec3 dr = OrientationError(part.geometry, part.look, frame.truth.orientation,
                                         fit->pose.orientation);
        position_err2[f] += dp.squaredNorm();
        rotation_err2[f] += dr.squaredNorm();
        result.position_nees += dp.dot(frame.model.PositionCovariance().ldlt().solve(dp));
        const Eigen::Index m = static_cast<Eigen::Index>(frame.model.axes.size());
        Eigen::VectorXd e(m);
        for (Eigen::Index a = 0; a < m; ++a) e(a) = frame.model.axes[static_cast<size_t>(a)].dot(dr);
        const Eigen::MatrixXd cov = frame.model.covariance.bottomRightCorner(m, m);
        result.orientation_nees += e.dot(cov.ldlt().solve(e));
        ++result.fits;
        if (frame.k < decision && fit->uncertainty.covariance.size() > 0) {
          PartPoseMeasurement z;
          z.t_s = flight.t_s[static_cast<size_t>(frame.k)];
          z.position_m = fit->pose.position_m;
          // On the symmetric equal the estimator has been following.
          z.orientation = filter.started()
                              ? NearestSymmetric(part.geometry, part.look, filter.last_orientation(),
                                                 fit->pose.orientation)
                              : fit->pose.orientation;
          z.axes = fit->uncertainty.axes;
          z.covariance = fit->uncertainty.covariance;
          filter.Update(z, flight.states.front().velocity_m_s);
        }
        track.push_back(std::move(*fit));
        track_k.push_back(frame.k);
      }
      // The catch pose after the decision frame, against the true crossing.
      if (!filter.started() || !flight.catch_state) continue;
      const std::optional<PartCatchEstimate> c = filter.PredictCatch();
      if (!c) continue;
      const RigidBodyState& at = *flight.catch_state;
      const std::vector<Vec3> axes = ObservableRotationAxes(part.geometry, at.orientation);
      // Where it crosses the plane (x, z: both crossings lie on it), and the turns.
      const Eigen::Index m = 2 + static_cast<Eigen::Index>(axes.size());
      Eigen::MatrixXd p = Eigen::MatrixXd::Zero(m, 6);
      p(0, 0) = 1;
      p(1, 2) = 1;
      for (Eigen::Index a = 0; a < m - 2; ++a) p.block<1, 3>(2 + a, 3) = axes[static_cast<size_t>(a)].transpose();
      const Vec3 turn = OrientationError(part.geometry, part.look, at.orientation, c->state.orientation);
      Eigen::VectorXd e(m);
      e(0) = c->state.position_m.x() - at.position_m.x();
      e(1) = c->state.position_m.z() - at.position_m.z();
      for (Eigen::Index a = 0; a < m - 2; ++a) e(2 + a) = axes[static_cast<size_t>(a)].dot(turn);
      const Eigen::MatrixXd cov = p * c->covariance * p.transpose();
      const double nees = e.dot(cov.ldlt().solve(e));
      result.records.push_back({i, d, filter.measurements(), 1e3 * e(0), 1e3 * e(1),
                                RadToDeg(e.tail(m - 2).norm()), nees});
      ++result.catches;
      result.nees += nees;
      if (nees >= nees_lo && nees <= nees_hi) ++result.within;
      result.position_err2 += e.head<2>().squaredNorm();
      result.position_var += cov.topLeftCorner<2, 2>().trace();
      result.orientation_err2 += e.tail(m - 2).squaredNorm();
      result.orientation_var += cov.bottomRightCorner(m - 2, m - 2).trace();
      // Weighed per body axis at the catch (a cylinder's roll is not one of them).
      double w_err = e.head<2>().squaredNorm();
      double w_var = cov.topLeftCorner<2, 2>().trace();
      const Mat3 r = at.orientation.normalized().toRotationMatrix();
      for (int b = 0; b < 3; ++b) {
        if (cylinder && b == 2) continue;
        const Vec3 axis = r.col(b);
        const double tol = DegToRad(gripper.orientation_tolerance_deg[b]);
        const double scale = std::pow(gripper.position_tolerance_m / tol, 2);
        w_err += scale * std::pow(axis.dot(turn), 2);
        w_var += scale * axis.dot(c->covariance.bottomRightCorner<3, 3>() * axis);
      }
      result.weighted_err2 += w_err;
      result.weighted_var += w_var;
    }
    for (size_t f = 0; f < frames.size(); ++f) {
      PartPoseCheck p;
      p.throw_index = i;
      p.frame = frames[f].k;
      p.position_m = frames[f].truth.position_m;
      p.cameras = static_cast<int>(frames[f].cameras.size());
      p.predicted_position_mm = 1e3 * std::sqrt(frames[f].model.PositionCovariance().trace());
      p.measured_position_mm = 1e3 * std::sqrt(position_err2[f] / options.draws);
      p.predicted_orientation_deg = RadToDeg(std::sqrt(frames[f].model.RotationCovariance().trace()));
      p.measured_orientation_deg = RadToDeg(std::sqrt(rotation_err2[f] / options.draws));
      p.cold_starts = cold[f];
      result.poses.push_back(p);
    }
    progress.Tick();
  });
  std::vector<double> position_ratios;
  std::vector<double> orientation_ratios;
  out.decision_frame = decision;
  out.catch_dof = catch_dof;
  double position_err2 = 0, position_var = 0, orientation_err2 = 0, orientation_var = 0;
  double weighted_err2 = 0, weighted_var = 0;
  for (const ThrowResult& r : results) {
    out.poses.insert(out.poses.end(), r.poses.begin(), r.poses.end());
    out.catches.insert(out.catches.end(), r.records.begin(), r.records.end());
    out.position_nees += r.position_nees;
    out.orientation_nees += r.orientation_nees;
    out.fits += r.fits;
    out.catch_estimates += r.catches;
    out.catch_nees_within += r.within;
    out.catch_nees_mean += r.nees;
    position_err2 += r.position_err2;
    position_var += r.position_var;
    orientation_err2 += r.orientation_err2;
    orientation_var += r.orientation_var;
    weighted_err2 += r.weighted_err2;
    weighted_var += r.weighted_var;
  }
  if (out.catch_estimates > 0) {
    const double n = out.catch_estimates;
    out.catch_nees_mean /= n;
    out.measured_catch_position_mm = 1e3 * std::sqrt(position_err2 / n);
    out.predicted_catch_position_mm = 1e3 * std::sqrt(position_var / n);
    out.measured_catch_orientation_deg = RadToDeg(std::sqrt(orientation_err2 / n));
    out.predicted_catch_orientation_deg = RadToDeg(std::sqrt(orientation_var / n));
    out.measured_catch_weighted_mm = 1e3 * std::sqrt(weighted_err2 / n);
    out.predicted_catch_weighted_mm = 1e3 * std::sqrt(weighted_var / n);
  }
  for (const PartPoseCheck& p : out.poses) {
    position_ratios.push_back(p.PositionRatio());
    orientation_ratios.push_back(p.OrientationRatio());
    out.cold_starts += p.cold_starts;
  }
  if (out.fits > 0) {
    out.position_nees /= out.fits;
    out.orientation_nees /= out.fits;
  }
  if (!out.poses.empty()) {
    out.position_ratio_median = PartRatioMedian(position_ratios);
    out.orientation_ratio_median = PartRatioMedian(orientation_ratios);
    out.position_ratio_min = *std::min_element(position_ratios.begin(), position_ratios.end());
    out.position_ratio_max = *std::max_element(position_ratios.begin(), position_ratios.end());
    out.orientation_ratio_min = *std::min_element(orientation_ratios.begin(), orientation_ratios.end());
    out.orientation_ratio_max = *std::max_element(orientation_ratios.begin(), orientation_ratios.end());
  }
  return out;
}

std::vector<PartFlight> PartFlights(const Study& study, const StudyPart& part, int first,
                                    int count) {
  std::vector<PartFlight> flights;
  for (int i = first; i < first + count; ++i) {
    const RigidTrajectory r = FlyPart(study, part.model, part.attitude, i);
    PartFlight f;
    f.t_s = r.t_s;
    const RenderOptions& render = study.imaging.render;
    for (const RigidBodyState& x : r.states) {
      f.poses.push_back({x.position_m, x.orientation});
      f.centre.position_m.push_back(x.position_m);
      f.centre.velocity_m_s.push_back(x.velocity_m_s);
      // Blurred frames: the planner judges them as the camera takes them.
      if (const PartExposure e = ExposureOf(render, x); e.Blurs()) f.exposures.push_back(e);
    }
    f.centre.t_s = r.t_s;
    const RigidBodyState& last = r.catch_state ? *r.catch_state : r.states.back();
    f.catch_t_s = r.catch_time_s.value_or(r.t_s.back());
    f.catch_pose = {last.position_m, last.orientation};
    if (r.catch_state) {
      CatchEvent c;
      c.t_s = *r.catch_time_s;
      c.position_m = last.position_m;
      c.velocity_m_s = last.velocity_m_s;
      f.centre.catch_event = c;
    }
    flights.push_back(std::move(f));
  }
  return flights;
}

PartCatchObjective MakePartObjective(const Study& study, const StudyPart& part, int throws) {
  const std::array<int, 3>& floor = study.plant.floor.color_rgb;
  return PartCatchObjective(part.geometry, part.look, PartFlights(study, part, 0, throws),
                            study.planner.decision_frame, study.gripper.value_or(GripperSpec{}),
                            cv::Scalar(floor[2], floor[1], floor[0]), study.sensor.noise_sigma_dn,
                            study.planner.lost_frame_penalty_mm);
}

namespace {

// The frames before planner.decision_frame of the check's throws that the image pipeline had no
// pose for (no fit in some draw).
int LostFramesBeforeDecision(const Study& study, const PartCheck& check,
                             const PartCheckOptions& options) {
  // Every throw's frames 0 .. decision - 1 that reached no fit in some draw.
  std::map<std::pair<int, int>, bool> seen;
  for (const PartPoseCheck& p : check.poses) seen[{p.throw_index, p.frame}] = true;
  const std::vector<PartFlight> flights =
      PartFlights(study, PartOfStudy(study), options.first_throw, options.throws);
  int lost = 0;
  for (size_t t = 0; t < flights.size(); ++t) {
    const int frames = std::min(study.planner.decision_frame, static_cast<int>(flights[t].poses.size()));
    for (int k = 0; k < frames; ++k) {
      if (!seen.count({options.first_throw + static_cast<int>(t), k})) ++lost;
    }
  }
  return lost;
}


// A plan's cameras judged by the part's objective and through the image pipeline.
PartPlanFigures Judge(const Study& study, const PartCatchObjective& objective,
                      const std::vector<CameraSpec>& specs, const PartPlanOptions& options) {
  PartPlanFigures f;
  f.cameras = specs;
  std::vector<Camera> cameras;
  for (const CameraSpec& s : specs) cameras.push_back(MakeCamera(s, study.sensor));
  double weighted2 = 0;
  double position2 = 0;
  std::vector<double> orientation2;
  for (size_t i = 0; i < objective.flights().size(); ++i) {
    const CatchPoseForecast c = objective.Forecast(cameras, i);
    weighted2 += c.weighted_mm * c.weighted_mm;
    position2 += c.position_mm * c.position_mm;
    orientation2.resize(c.orientation_sigma_rad.size(), 0.0);
    for (size_t a = 0; a < c.orientation_sigma_rad.size(); ++a) {
      orientation2[a] += std::pow(RadToDeg(c.orientation_sigma_rad[a]), 2);
    }
  }
  const double n = static_cast<double>(objective.flights().size());
  f.predicted_weighted_mm = std::sqrt(weighted2 / n);
  f.predicted_position_mm = std::sqrt(position2 / n);
  for (double o : orientation2) f.predicted_orientation_deg.push_back(std::sqrt(o / n));
  f.lost_frames = objective.Evaluate(cameras).lost_frames;
  PartValidation v =
      ValidatePartCameras(study, specs, static_cast<int>(objective.flights().size()), options);
  f.validation = std::move(v.check);
  f.validation_lost_frames = v.lost_frames;
  return f;
}

}  // namespace

PartValidation ValidatePartCameras(const Study& study, const std::vector<CameraSpec>& cameras,
                                   int first_throw, const PartPlanOptions& options) {
  Study checked = study;
  checked.cameras = cameras;
  PartCheckOptions check;
  check.first_throw = first_throw;
  check.throws = options.validate_throws;
  check.draws = options.draws;
  check.threads = options.threads;
  checked.launch.throws = std::max(checked.launch.throws, check.first_throw + check.throws);
  PartValidation out;
  out.check = CheckPartModel(checked, check);
  out.lost_frames = LostFramesBeforeDecision(checked, out.check, check);
  return out;
}


PartPlanResult PlanPart(const Study& study, const PartPlanOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const StudyPart part = PartOfStudy(study);
  if (!study.rig.IsIdeal()) {
    throw InputError(study.Where("rig"),
                     "a part's plan draws no true rigs yet (its pose model has no rig budget): "
                     "give 'rig: ideal'");
  }
  const PartCatchObjective objective = MakePartObjective(study, part, options.objective_throws);
  PoseSearchOptions search;
  search.cameras = options.cameras;
  search.aim = study.planner.aim;
  // Every frame needs two views: one camera placed alone sees nothing of the objective.
  search.strategy = Strategy::kJoint;
  search.global_evaluations = options.global_evaluations;
  search.local_evaluations = options.local_evaluations;
  search.seed = static_cast<std::uint64_t>(study.seed);
  search.aim_point_m = study.launch.nominal.position_m;
  const Trajectory& nominal = objective.flights().front().centre;
  search.view_center_m = nominal.position_m[nominal.position_m.size() / 2];
  search.start_positions_m = FlightLineStarts(nominal);
  search.sensor = study.sensor;
  PartPlanResult out;
  out.search = SearchPoses(objective, MakeConstraints(study), search);
  if (!out.search.feasible) {
    throw InputError(study.Where("planner"),
                     "no feasible placement found: every pose tried breaks the search box, a "
                     "keep-out, a clearance or the visibility rule");
  }
  std::vector<CameraSpec> specs;
  for (size_t i = 0; i < out.search.cameras.size(); ++i) {
    const PlannedCamera& p = out.search.cameras[i];
    CameraSpec spec;
    spec.name = "P" + std::to_string(i + 1);
    spec.position_m = p.position_m;
    spec.yaw_deg = RadToDeg(p.yaw_rad);
    spec.pitch_deg = RadToDeg(p.pitch_rad);
    specs.push_back(spec);
  }
  out.plan = Judge(study, objective, specs, options);
  if (options.compare_sphere_plan) {
    // The plan throwcam makes for a ball: the sphere objective, for a ball of the part's volume
    // on the same launches.
    Study sphere = study;
    const ShapeSpec& shape = *study.object.shape;
    const double volume =
        shape.kind == ShapeKind::kCylinder ? kPi * shape.radius_m * shape.radius_m * shape.length_m
        : shape.kind == ShapeKind::kBox
            ? shape.edges_m.prod()
            : MeshMass(study.part_mesh->vertices, study.part_mesh->triangles, 1.0).volume_m3;
    out.sphere_radius_m = std::cbrt(3.0 * volume / (4.0 * kPi));
    sphere.object.shape.reset();
    sphere.object.radius_m = out.sphere_radius_m;
    PlanOptions plan;
    plan.cameras = options.cameras;
    plan.validate_throws = 0;
    plan.rounds = 1;
    plan.threads = options.threads;
    const PlanResult sphere_plan = PlanCameras(sphere, plan);
    out.sphere_plan = Judge(study, objective, sphere_plan.cameras, options);
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace throwcam

namespace throwcam {

PartPosePrediction PredictPartPoses(const Study& study, const ObservedPosesFile& observed) {
  const auto start = std::chrono::steady_clock::now();
  const StudyPart part = PartOfStudy(study);
  const ObservedTrackFile& track = observed.positions;
  const double fps = study.capture.fps;
  PartPosePrediction out;
  // The launch's velocity, nominal: the estimator's weak prior.
  const Vec3 launch_velocity = NominalPartLaunch(study, part).velocity_m_s;
  PartFilter filter(part.model, study.capture.catch_plane_y_m, fps);
  constexpr double kDefaultSigmaM = 1e-4;
  constexpr double kDefaultSigmaDeg = 0.1;
  for (size_t i = 0; i < track.track.position_m.size(); ++i) {
    const ObservedOrientation& o = observed.orientations[i];
    PartPoseMeasurement z;
    // On the frame clock from the first row (ReadObservedPoses): frame k at k / fps.
    z.t_s = static_cast<double>(track.frames[i] - track.first_frame) / fps;
    z.position_m = track.track.position_m[i];
    z.orientation = filter.started()
                        ? NearestSymmetric(part.geometry, part.look, filter.last_orientation(), o.orientation)
                        : o.orientation;
    z.axes = ObservableRotationAxes(part.geometry, z.orientation);
    const double sp = track.track.sigma_m[i] > 0 ? track.track.sigma_m[i] : kDefaultSigmaM;
    const double so = DegToRad(o.sigma_deg > 0 ? o.sigma_deg : kDefaultSigmaDeg);
    const Eigen::Index n = 3 + static_cast<Eigen::Index>(z.axes.size());
    z.covariance = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index k = 0; k < n; ++k) z.covariance(k, k) = k < 3 ? sp * sp : so * so;
    filter.Update(z, launch_velocity);
    out.position_sigma_m = sp;
    out.orientation_sigma_deg = RadToDeg(so);
    ++out.observed;
  }
  const double t0 = track.first_t_s;
  if (const std::optional<PartCatchEstimate> c = filter.PredictCatch()) {
    out.catches = true;
    out.catch_t_s = t0 + c->t_s;
    out.catch_state = c->state;
    out.catch_sigma_m = Vec2(std::sqrt(c->covariance(0, 0)), std::sqrt(c->covariance(2, 2)));
    const Mat3 turn = c->covariance.bottomRightCorner<3, 3>();
    const Mat3 r = c->state.orientation.normalized().toRotationMatrix();
    // About the part's own body axes at the catch (a cylinder's roll is not one).
    for (int a = 0; a < 3; ++a) {
      if (part.geometry.kind == PartKind::kCylinder && a == 2) continue;
      out.catch_axes.push_back(r.col(a));
      out.catch_axis_sigma_deg.push_back(RadToDeg(std::sqrt(r.col(a).dot(turn * r.col(a)))));
    }
  }
  // The frames after the last observed one, to the end of the study's capture.
  const long long last = track.frames.back();
  const int remaining = static_cast<int>(study.capture.frames - 1 - (last - track.first_frame));
  if (remaining > 0) {
    CaptureOptions capture = study.capture;
    capture.frames = remaining + 1;  // those before the catch plane
    RigidBodyIntegrator integrator;
    const RigidTrajectory ahead = integrator.Fly(part.model, filter.state(), capture);
    for (size_t k = 1; k < ahead.states.size(); ++k) {
      out.frames.push_back(last + static_cast<long long>(k));
      out.t_s.push_back(track.last_t_s + ahead.t_s[k]);
      out.states.push_back(ahead.states[k]);
    }
  }
  out.latency_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace throwcam

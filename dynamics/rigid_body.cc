#include "dynamics/rigid_body.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <string>

#include "core/check.h"
#include "core/random.h"
#include "dynamics/adams_cvode.h"
#include "dynamics/trajectory.h"

namespace throwcam {

MassProperties SolidCylinder(double mass_kg, double radius_m, double length_m) {
  THROWCAM_CHECK(mass_kg > 0 && radius_m > 0 && length_m > 0, "cylinder mass", mass_kg,
                 "radius", radius_m, "length", length_m);
  const double across = mass_kg * (3 * radius_m * radius_m + length_m * length_m) / 12.0;
  return {mass_kg, Vec3(across, across, mass_kg * radius_m * radius_m / 2.0)};
}

MassProperties SolidBox(double mass_kg, const Vec3& edges_m) {
  THROWCAM_CHECK(mass_kg > 0 && (edges_m.array() > 0).all(), "box mass", mass_kg, "edges",
                 edges_m.x(), edges_m.y(), edges_m.z());
  const Vec3 e2 = edges_m.cwiseProduct(edges_m);
  return {mass_kg, mass_kg / 12.0 * Vec3(e2.y() + e2.z(), e2.x() + e2.z(), e2.x() + e2.y())};
}

MeshMassProperties MeshMass(const std::vector<Vec3>& vertices,
                            const std::vector<std::array<std::uint32_t, 3>>& triangles,
                            double density_kg_m3) {
  if (!(density_kg_m3 > 0)) throw Error("a mesh's density must be positive");
  if (triangles.size() < 4) throw Error("a closed mesh has at least 4 triangles");
  // Closed and consistently wound: every directed edge once, and its reverse once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (size_t t = 0; t < triangles.size(); ++t) {
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = triangles[t][static_cast<size_t>(i)];
      if (a >= vertices.size()) {
        throw Error("triangle " + std::to_string(t) + " names vertex " + std::to_string(a) +
                    " of " + std::to_string(vertices.size()));
      }
      ++edges[{a, triangles[t][static_cast<size_t>((i + 1) % 3)]}];
    }
  }
  for (const auto& [edge, count] : edges) {
    const auto back = edges.find({edge.second, edge.first});
    if (count != 1 || back == edges.end() || back->second != 1) {
      throw Error("the mesh is not closed and consistently wound: its edge from vertex " +
                  std::to_string(edge.first) + " to " + std::to_string(edge.second) +
                  " is not shared by exactly two triangles, once each way");
    }
  }
  // Each triangle (a, b, c) with the origin: volume a . (b x c) / 6, first moment V s / 4 and
  // second moment V (a a^T + b b^T + c c^T + s s^T) / 20, s = a + b + c. The vertices are taken
  // about their mean first, so that a part far from the mesh's origin loses no digits.
  Vec3 mean = Vec3::Zero();
  for (const Vec3& v : vertices) mean += v;
  mean /= static_cast<double>(vertices.size());
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (const auto& t : triangles) {
    const Vec3 a = vertices[t[0]] - mean;
    const Vec3 b = vertices[t[1]] - mean;
    const Vec3 c = vertices[t[2]] - mean;
    const double v = a.dot(b.cross(c)) / 6.0;
    const Vec3 s = a + b + c;
    volume += v;
    first += v * s / 4.0;
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() +
                          s * s.transpose());
  }
  if (volume < 0) {  // wound inward throughout: the same solid
    volume = -volume;
    first = -first;
    second = -second;
  }
  if (!(volume > 0)) throw Error("the mesh encloses no volume");
  MeshMassProperties out;
  out.volume_m3 = volume;
  const Vec3 centre = first / volume;
  out.centre_of_mass_m = mean + centre;
  const double mass = density_kg_m3 * volume;
  const Mat3 about_centre = density_kg_m3 * (second - volume * centre * centre.transpose());
  out.inertia_kg_m2 = about_centre.trace() * Mat3::Identity() - about_centre;
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(out.inertia_kg_m2);
  out.principal = {mass, eig.eigenvalues()};
  out.principal_axes = eig.eigenvectors();
  if (out.principal_axes.determinant() < 0) out.principal_axes.col(2) *= -1.0;
  return out;
}

double CylinderProjectedArea(double radius_m, double length_m, const Vec3& u) {
  const Vec3 d = u.normalized();
  return kPi * radius_m * radius_m * std::abs(d.z()) +
         2.0 * radius_m * length_m * std::sqrt(std::max(0.0, 1.0 - d.z() * d.z()));
}

double BoxProjectedArea(const Vec3& edges_m, const Vec3& u) {
  const Vec3 d = u.normalized().cwiseAbs();
  return d.x() * edges_m.y() * edges_m.z() + d.y() * edges_m.x() * edges_m.z() +
         d.z() * edges_m.x() * edges_m.y();
}

namespace {

// The air's force on the body (world axes) and its torque (body axes) at state s.
void AeroLoads(const RigidBodyModel& model, const RigidBodyState& s, Vec3* force_world,
               Vec3* torque_body) {
  force_world->setZero();
  torque_body->setZero();
  if (!model.aero) return;
  const RigidBodyAero& aero = *model.aero;
  const double speed = s.velocity_m_s.norm();
  if (speed == 0.0 || !aero.projected_area_m2) return;
  const Mat3 to_world = s.orientation.normalized().toRotationMatrix();
  const Vec3 flow_body = to_world.transpose() * (s.velocity_m_s / speed);
  const double area = aero.projected_area_m2(flow_body);
  *force_world = -0.5 * aero.air_density_kg_m3 * aero.drag_coefficient * area * speed *
                 s.velocity_m_s;
  *torque_body = aero.pressure_centre_body_m.cross(to_world.transpose() * *force_world);
}

}  // namespace

void RigidBodyModel::Derivatives(const RigidBodyState& s, Vec3* acceleration,
                                 Vec3* angular_acceleration) const {
  Vec3 force;
  Vec3 torque;
  AeroLoads(*this, s, &force, &torque);
  *acceleration = gravity_m_s2 + force / mass.mass_kg;
  const Vec3& inertia = mass.principal_inertia_kg_m2;
  const Vec3& w = s.angular_velocity_body_rad_s;
  *angular_acceleration = ((inertia.cwiseProduct(w)).cross(w) + torque).cwiseQuotient(inertia);
}

Vec3 RigidBodyModel::Acceleration(const RigidBodyState& s) const {
  Vec3 a;
  Vec3 alpha;
  Derivatives(s, &a, &alpha);
  return a;
}

Vec3 RigidBodyModel::AngularAcceleration(const RigidBodyState& s) const {
  Vec3 a;
  Vec3 alpha;
  Derivatives(s, &a, &alpha);
  return alpha;
}

double RigidBodyModel::RotationalEnergyJ(const RigidBodyState& s) const {
  const Vec3& w = s.angular_velocity_body_rad_s;
  return 0.5 * w.dot(mass.principal_inertia_kg_m2.cwiseProduct(w));
}

Vec3 RigidBodyModel::AngularMomentumWorld(const RigidBodyState& s) const {
  return s.orientation.normalized() *
         Vec3(mass.principal_inertia_kg_m2.cwiseProduct(s.angular_velocity_body_rad_s));
}

Quat AttitudeOf(const Vec3& yaw_pitch_roll_deg) {
  const Vec3 a = yaw_pitch_roll_deg * kPi / 180.0;
  return Quat(Eigen::AngleAxisd(a.x(), Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
              Eigen::AngleAxisd(a.z(), Vec3::UnitX()));
}

RigidBodyState RigidLaunchOf(const Throw& t, const AttitudeLaunch& attitude, std::uint64_t seed) {
  constexpr std::uint64_t kAttitudeTag = 0x6174746974756465ULL;  // "attitude"
  Rng rng(seed ^ kAttitudeTag, static_cast<std::uint64_t>(t.index));
  Vec3 angles = attitude.attitude_deg;
  Vec3 w = attitude.angular_velocity_body_rad_s;
  // Every component drawn, in a fixed order, whatever its width.
  for (int i = 0; i < 3; ++i) angles[i] += rng.Symmetric(attitude.attitude_jitter_deg[i]);
  for (int i = 0; i < 3; ++i) w[i] += rng.Symmetric(attitude.angular_velocity_jitter_rad_s[i]);
  RigidBodyState s;
  s.position_m = t.launch.position_m;
  s.velocity_m_s = t.launch.VelocityMS();
  s.orientation = AttitudeOf(angles);
  s.angular_velocity_body_rad_s = w;
  return s;
}

namespace {

constexpr int kStates = 13;  // p (3), v (3), q (w, x, y, z), w_body (3)

RigidBodyState StateOf(const realtype* s) {
  RigidBodyState out;
  out.position_m = Vec3(s[0], s[1], s[2]);
  out.velocity_m_s = Vec3(s[3], s[4], s[5]);
  out.orientation = Quat(s[6], s[7], s[8], s[9]);
  out.angular_velocity_body_rad_s = Vec3(s[10], s[11], s[12]);
  return out;
}

}  // namespace

struct RigidBodyIntegrator::Impl {
  explicit Impl(const RigidCvodeOptions& o)
      : ode(kStates, &Rhs, &Root, this, o.relative_tolerance, o.absolute_tolerance, o.max_steps,
            /*max_order=*/12) {
    ode.State()[6] = 1.0;  // the identity quaternion
  }
  const RigidBodyModel* model = nullptr;
  double catch_plane_y_m = 0.0;
  AdamsCvode ode;

  static int Rhs(realtype /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
    const auto* self = static_cast<const Impl*>(user_data);
    const realtype* s = N_VGetArrayPointer(y);
    realtype* d = N_VGetArrayPointer(ydot);
    const RigidBodyState state = StateOf(s);
    Vec3 a;
    Vec3 alpha;
    self->model->Derivatives(state, &a, &alpha);
    // q' = q (x) (0, w) / 2, on the quaternion as integrated (its norm drifts only with the
    // tolerance).
    const Quat& q = state.orientation;
    const Quat dq = q * Quat(0.0, s[10], s[11], s[12]);
    for (int i = 0; i < 3; ++i) {
      d[i] = s[3 + i];
      d[3 + i] = a[i];
      d[10 + i] = alpha[i];
    }
    d[6] = 0.5 * dq.w();
    d[7] = 0.5 * dq.x();
    d[8] = 0.5 * dq.y();
    d[9] = 0.5 * dq.z();
    return 0;
  }

  static int Root(realtype /*t*/, N_Vector y, realtype* g, void* user_data) {
    g[0] = N_VGetArrayPointer(y)[1] - static_cast<const Impl*>(user_data)->catch_plane_y_m;
    return 0;
  }
};

RigidBodyIntegrator::RigidBodyIntegrator(RigidCvodeOptions options)
    : impl_(std::make_unique<Impl>(options)) {}

RigidBodyIntegrator::~RigidBodyIntegrator() = default;

RigidTrajectory RigidBodyIntegrator::Fly(const RigidBodyModel& model,
                                         const RigidBodyState& launch,
                                         const CaptureOptions& capture) {
  THROWCAM_CHECK(capture.fps > 0 && capture.frames >= 1, "fps =", capture.fps,
                 "frames =", capture.frames);
  THROWCAM_CHECK(launch.position_m.y() < capture.catch_plane_y_m, "launch y_m =",
                 launch.position_m.y(), "is not before the catch plane y_m =",
                 capture.catch_plane_y_m);
  THROWCAM_CHECK(model.mass.mass_kg > 0 && (model.mass.principal_inertia_kg_m2.array() > 0).all(),
                 "mass and moments must be positive");
  Impl& m = *impl_;
  m.model = &model;
  m.catch_plane_y_m = capture.catch_plane_y_m;
  m.ode.errors.last.clear();
  realtype* s = m.ode.State();
  const Quat q = launch.orientation.normalized();
  const double values[kStates] = {launch.position_m.x(), launch.position_m.y(),
                                  launch.position_m.z(), launch.velocity_m_s.x(),
                                  launch.velocity_m_s.y(), launch.velocity_m_s.z(),
                                  q.w(), q.x(), q.y(), q.z(),
                                  launch.angular_velocity_body_rad_s.x(),
                                  launch.angular_velocity_body_rad_s.y(),
                                  launch.angular_velocity_body_rad_s.z()};
  for (int i = 0; i < kStates; ++i) s[i] = values[i];
  m.ode.errors.Check(CVodeReInit(m.ode.cvode, 0.0, m.ode.state), "CVodeReInit");
  RigidTrajectory out;
  const auto current = [&] {
    RigidBodyState state = StateOf(s);
    state.orientation.normalize();
    return state;
  };
  out.t_s.push_back(0.0);
  out.states.push_back(current());
  for (int k = 1; k < capture.frames; ++k) {
    realtype reached = 0.0;
    const int flag = CVode(m.ode.cvode, capture.FrameTimeS(k), m.ode.state, &reached, CV_NORMAL);
    m.ode.errors.CheckStep(flag, "CVode");
    if (flag == CV_ROOT_RETURN) {
      out.catch_time_s = reached;
      out.catch_state = current();
      break;
    }
    out.t_s.push_back(reached);
    out.states.push_back(current());
  }
  m.model = nullptr;
  return out;
}

}  // namespace throwcam

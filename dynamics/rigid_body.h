// The flight of a rigid body (a part that is not a sphere): thirteen states, the centre of
// mass's position p and velocity v (world), the orientation q (a unit quaternion taking body
// to world) and the angular velocity w in the body's own axes. The body's axes are its
// principal axes, I = diag(I1, I2, I3) about the centre of mass:
//   p' = v
//   v' = g + F / m                     (F: the air's force, zero without an aerodynamic model)
//   q' = q (x) (0, w) / 2
//   I w' = (I w) x w + tau             (Euler's equations; tau: the air's torque, body axes)
// Torque-free by default. With an aerodynamic model the air pushes back with quadratic drag on
// the area the body shows the flow, F = -rho C_d A(u) |v| v / 2 with u the flow's direction in
// body axes, applied at a centre of pressure r_cp off the centre of mass (tau = r_cp x F in
// body axes; zero for r_cp = 0, the symmetric parts).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/types.h"
#include "dynamics/launch.h"
#include "dynamics/trajectory.h"

namespace throwcam {

using Quat = Eigen::Quaterniond;

struct RigidBodyState {
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_m_s = Vec3::Zero();
  Quat orientation = Quat::Identity();  // body to world
  Vec3 angular_velocity_body_rad_s = Vec3::Zero();
};

// The body's mass properties: its mass and its principal moments of inertia about the centre
// of mass, along the body's x, y, z axes.
struct MassProperties {
  double mass_kg = 0.0;
  Vec3 principal_inertia_kg_m2 = Vec3::Zero();
};

// Closed forms of the solid, uniform shapes (their axes: a cylinder's along z, a box's edges
// along x, y, z).
MassProperties SolidCylinder(double mass_kg, double radius_m, double length_m);
MassProperties SolidBox(double mass_kg, const Vec3& edges_m);

// A closed triangle mesh's mass properties at a uniform density (kg/m^3), by the divergence
// theorem over the tetrahedra its triangles make with the origin (exact for the polyhedron):
// its volume, centre of mass and inertia tensor about it, in the mesh's own frame, and the
// principal moments with the rotation whose columns are the principal axes (body to mesh
// frame; a right-handed frame, the moments ascending). Refused with an Error naming what is
// wrong: a triangle's index past the vertices, a mesh that is not closed (an edge that is
// not shared by exactly two triangles, once each way), or no volume.
struct MeshMassProperties {
  double volume_m3 = 0.0;
  Vec3 centre_of_mass_m = Vec3::Zero();
  Mat3 inertia_kg_m2 = Mat3::Zero();  // about the centre of mass, mesh axes
  MassProperties principal;
  Mat3 principal_axes = Mat3::Identity();
};
MeshMassProperties MeshMass(const std::vector<Vec3>& vertices,
                            const std::vector<std::array<std::uint32_t, 3>>& triangles,
                            double density_kg_m3);

// The area a convex shape shows a flow along the unit direction u (body axes), exact: a
// cylinder's pi r^2 |u_z| + 2 r L sqrt(1 - u_z^2); a box's sum over its axes of |u_i| times
// the face across it.
double CylinderProjectedArea(double radius_m, double length_m, const Vec3& u);
double BoxProjectedArea(const Vec3& edges_m, const Vec3& u);

struct RigidBodyAero {
  double air_density_kg_m3 = 1.204;
  double drag_coefficient = 1.0;
  std::function<double(const Vec3&)> projected_area_m2;  // of the flow's direction, body axes
  Vec3 pressure_centre_body_m = Vec3::Zero();
};

struct RigidBodyModel {
  MassProperties mass;
  Vec3 gravity_m_s2 = Vec3(0, 0, -9.81);
  std::optional<RigidBodyAero> aero;  // empty: in vacuum, torque-free

  // The state's derivative: v' and w' at that state, the air's force and torque worked out
  // once for both; each alone.
  void Derivatives(const RigidBodyState& s, Vec3* acceleration, Vec3* angular_acceleration) const;
  Vec3 Acceleration(const RigidBodyState& s) const;
  Vec3 AngularAcceleration(const RigidBodyState& s) const;
  // Kinetic energy of the rotation, and the angular momentum in world axes.
  double RotationalEnergyJ(const RigidBodyState& s) const;
  Vec3 AngularMomentumWorld(const RigidBodyState& s) const;
};

// A part's launch beyond its centre's (the throw's Launch): its attitude, the body axes turned
// from the world's by yaw about Z, then pitch about Y, then roll about X (degrees; q = Rz(yaw)
// Ry(pitch) Rx(roll)), and its angular velocity in body axes, each with a uniform jitter per
// component. Throw i draws them from a stream of its own, so the centre's draws (DrawThrow)
// are what they are without it.
struct AttitudeLaunch {
  Vec3 attitude_deg = Vec3::Zero();  // yaw, pitch, roll
  Vec3 angular_velocity_body_rad_s = Vec3::Zero();
  Vec3 attitude_jitter_deg = Vec3::Zero();
  Vec3 angular_velocity_jitter_rad_s = Vec3::Zero();
};
Quat AttitudeOf(const Vec3& yaw_pitch_roll_deg);
RigidBodyState RigidLaunchOf(const Throw& t, const AttitudeLaunch& attitude, std::uint64_t seed);

struct RigidTrajectory {
  std::vector<double> t_s;
  std::vector<RigidBodyState> states;
  std::optional<double> catch_time_s;  // where the centre of mass crossed the catch plane
  std::optional<RigidBodyState> catch_state;
};

struct RigidCvodeOptions {
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-10;  // on every state: m, m/s, quaternion, rad/s
  long max_steps = 500000;
};

// Integrates the rigid body's flight with SUNDIALS CVODE (Adams-Moulton, fixed-point
// iterations: not stiff), frames at t = k / fps, the catch plane by root finding as for the
// sphere; the quaternion is renormalised in each output (CVODE keeps its norm to the
// tolerance, not exactly). Not thread-safe: one per thread.
class RigidBodyIntegrator {
 public:
  explicit RigidBodyIntegrator(RigidCvodeOptions options = {});
  ~RigidBodyIntegrator();
  RigidBodyIntegrator(const RigidBodyIntegrator&) = delete;
  RigidBodyIntegrator& operator=(const RigidBodyIntegrator&) = delete;

  // Precondition: the launch is before the catch plane and its moments are positive.
  RigidTrajectory Fly(const RigidBodyModel& model, const RigidBodyState& launch,
                      const CaptureOptions& capture);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace throwcam

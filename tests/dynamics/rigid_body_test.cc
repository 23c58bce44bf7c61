#include "dynamics/rigid_body.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/check.h"
#include "dynamics/trajectory.h"

namespace throwcam {
namespace {

// A capture that samples the flight `frames` times at `fps`, its catch plane out of reach.
CaptureOptions Sampling(double fps, int frames) {
  CaptureOptions c;
  c.fps = fps;
  c.frames = frames;
  c.catch_plane_y_m = 1e9;
  return c;
}

RigidBodyModel InVacuum(const MassProperties& mass, double g = 0.0) {
  RigidBodyModel m;
  m.mass = mass;
  m.gravity_m_s2 = Vec3(0, 0, -g);
  return m;
}

RigidCvodeOptions Tight() {
  RigidCvodeOptions o;
  o.relative_tolerance = 1e-12;
  o.absolute_tolerance = 1e-12;
  return o;
}

TEST(RigidBody, MassPropertiesAndProjectedAreasAreTheClosedForms) {
  // An aluminium cylinder 20 mm x 60 mm: m = rho pi r^2 L.
  const double mass = 2700.0 * kPi * 0.01 * 0.01 * 0.06;
  const MassProperties c = SolidCylinder(mass, 0.01, 0.06);
  EXPECT_DOUBLE_EQ(c.principal_inertia_kg_m2.z(), mass * 1e-4 / 2);
  EXPECT_DOUBLE_EQ(c.principal_inertia_kg_m2.x(), mass * (3e-4 + 0.0036) / 12);
  const MassProperties b = SolidBox(0.05, Vec3(0.04, 0.03, 0.015));
  EXPECT_DOUBLE_EQ(b.principal_inertia_kg_m2.x(), 0.05 * (0.03 * 0.03 + 0.015 * 0.015) / 12);
  EXPECT_DOUBLE_EQ(b.principal_inertia_kg_m2.z(), 0.05 * (0.04 * 0.04 + 0.03 * 0.03) / 12);
  // Along an axis a shape shows its face; a box seen along a space diagonal shows
  // (ab + bc + ca) / sqrt(3); a cylinder across its axis its 2 r L rectangle.
  EXPECT_DOUBLE_EQ(BoxProjectedArea(Vec3(0.04, 0.03, 0.015), Vec3(0, 0, 1)), 0.04 * 0.03);
  EXPECT_NEAR(BoxProjectedArea(Vec3(1, 2, 3), Vec3(1, 1, 1)), (2 + 6 + 3) / std::sqrt(3.0),
              1e-15);
  EXPECT_DOUBLE_EQ(CylinderProjectedArea(0.01, 0.06, Vec3(0, 0, -2)), kPi * 1e-4);
  EXPECT_DOUBLE_EQ(CylinderProjectedArea(0.01, 0.06, Vec3(1, 0, 0)), 2 * 0.01 * 0.06);
}

// Free of torque, a symmetric top's body-frame angular velocity turns about its symmetry axis
// at Omega = (I3 - I1) / I1 w3, and its symmetry axis turns about the fixed angular momentum
// at |L| / I1 (Landau & Lifshitz, Mechanics, section 33): both to 1e-6.
TEST(RigidBody, ATorqueFreeSymmetricTopPrecessesAtTheRatesOfTheClosedForm) {
  const MassProperties top{0.1, Vec3(2e-4, 2e-4, 0.5e-4)};  // prolate, a cylinder's kind
  const RigidBodyModel model = InVacuum(top);
  RigidBodyState launch;
  launch.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 0).normalized()));
  const double w_perp = 4.0;
  const double w3 = 30.0;
  launch.angular_velocity_body_rad_s = Vec3(w_perp, 0.0, w3);
  RigidBodyIntegrator integrator(Tight());
  const RigidTrajectory flight = integrator.Fly(model, launch, Sampling(200.0, 401));
  ASSERT_EQ(flight.states.size(), 401u);
  const double omega = (top.principal_inertia_kg_m2.z() - top.principal_inertia_kg_m2.x()) /
                       top.principal_inertia_kg_m2.x() * w3;
  const Vec3 l = model.AngularMomentumWorld(launch);
  const double precession = l.norm() / top.principal_inertia_kg_m2.x();
  // A frame about L: the symmetry axis's azimuth in it advances at the precession rate.
  const Vec3 ez = l.normalized();
  const Vec3 ex = ez.unitOrthogonal();
  const Vec3 ey = ez.cross(ex);
  const auto azimuth = [&](const RigidBodyState& s) {
    const Vec3 axis = s.orientation * Vec3::UnitZ();
    return std::atan2(axis.dot(ey), axis.dot(ex));
  };
  const double a0 = azimuth(flight.states.front());
  const double tilt0 = std::acos((launch.orientation * Vec3::UnitZ()).dot(ez));
  double unwrapped = a0;
  double previous = a0;
  for (size_t k = 0; k < flight.states.size(); ++k) {
    const double t = flight.t_s[k];
    const RigidBodyState& s = flight.states[k];
    const Vec3 expected(w_perp * std::cos(omega * t), w_perp * std::sin(omega * t), w3);
    EXPECT_LT((s.angular_velocity_body_rad_s - expected).norm(), 1e-6 * expected.norm())
        << "t = " << t;
    const double a = azimuth(s);
    unwrapped += std::remainder(a - previous, 2 * kPi);
    previous = a;
    if (k > 0) {
      EXPECT_NEAR((unwrapped - a0) / t, precession, 1e-6 * precession) << "t = " << t;
    }
    EXPECT_NEAR(std::acos((s.orientation * Vec3::UnitZ()).dot(ez)), tilt0, 1e-8);
  }
}

// An asymmetric body tumbling free keeps its rotational energy and its angular momentum
// (world axes) to 1e-9, and in vacuum its centre of mass flies the parabola exactly.
TEST(RigidBody, AFreeTumbleKeepsItsEnergyAndAngularMomentumAndFliesTheParabola) {
  const MassProperties box = SolidBox(0.05, Vec3(0.04, 0.03, 0.015));
  const RigidBodyModel model = InVacuum(box, 9.81);
  RigidBodyState launch;
  launch.velocity_m_s = Vec3(0.2, 10.0, 2.0);
  launch.orientation = Quat(Eigen::AngleAxisd(1.1, Vec3(0.3, -0.5, 0.8).normalized()));
  launch.angular_velocity_body_rad_s = Vec3(12.0, -25.0, 7.0);
  RigidBodyIntegrator integrator(Tight());
  const RigidTrajectory flight = integrator.Fly(model, launch, Sampling(100.0, 201));
  ASSERT_EQ(flight.states.size(), 201u);
  const double e0 = model.RotationalEnergyJ(launch);
  const Vec3 l0 = model.AngularMomentumWorld(launch);
  for (size_t k = 0; k < flight.states.size(); ++k) {
    const RigidBodyState& s = flight.states[k];
    const double t = flight.t_s[k];
    EXPECT_NEAR(model.RotationalEnergyJ(s), e0, 1e-9 * e0) << "t = " << t;
    EXPECT_LT((model.AngularMomentumWorld(s) - l0).norm(), 1e-9 * l0.norm()) << "t = " << t;
    const Vec3 parabola = launch.velocity_m_s * t + 0.5 * t * t * model.gravity_m_s2;
    EXPECT_LT((s.position_m - parabola).norm(), 1e-9 * (1 + parabola.norm())) << "t = " << t;
  }
}

// Spun about its intermediate axis (I1 < I2 < I3), a body's small wobble grows as
// exp(lambda t) with lambda = w2 sqrt((I2 - I1)(I3 - I2) / (I1 I3)) (the Dzhanibekov
// effect): the growth rate measured on the integrated flight is the linearised one to 5 %.
// About its largest and smallest axes the wobble stays small.
TEST(RigidBody, SpunAboutItsIntermediateAxisItTumblesAtTheRateTheoryGives) {
  const MassProperties box = SolidBox(0.05, Vec3(0.04, 0.03, 0.015));
  const Vec3& inertia = box.principal_inertia_kg_m2;  // x smallest (short edges), z largest
  ASSERT_LT(inertia.x(), inertia.y());
  ASSERT_LT(inertia.y(), inertia.z());
  const RigidBodyModel model = InVacuum(box);
  const double w2 = 40.0;
  RigidBodyState launch;
  launch.angular_velocity_body_rad_s = Vec3(1e-6 * w2, w2, 1e-6 * w2);
  RigidBodyIntegrator integrator(Tight());
  const double lambda = w2 * std::sqrt((inertia.y() - inertia.x()) * (inertia.z() - inertia.y()) /
                                       (inertia.x() * inertia.z()));
  const RigidTrajectory flight = integrator.Fly(model, launch, Sampling(2000.0, 4001));
  // The wobble's size: the angular velocity off the spin axis. Its growth rate between where
  // it is 1e-4 and 1e-2 of the spin (the exponential phase, the decaying mode long gone).
  std::vector<std::pair<double, double>> phase;
  for (size_t k = 0; k < flight.states.size(); ++k) {
    const Vec3& w = flight.states[k].angular_velocity_body_rad_s;
    const double wobble = std::hypot(w.x(), w.z()) / w2;
    if (wobble >= 1e-2) break;  // (it comes back small where the spin has reversed)
    if (wobble > 1e-4) phase.push_back({flight.t_s[k], std::log(wobble)});
  }
  ASSERT_GE(phase.size(), 20u);
  double st = 0;
  double sl = 0;
  double stt = 0;
  double stl = 0;
  for (const auto& [t, l] : phase) {
    st += t;
    sl += l;
    stt += t * t;
    stl += t * l;
  }
  const double n = static_cast<double>(phase.size());
  const double slope = (n * stl - st * sl) / (n * stt - st * st);
  EXPECT_NEAR(slope, lambda, 0.05 * lambda);
  // It flips: the spin about y reverses within the flight.
  double least = w2;
  for (const RigidBodyState& s : flight.states) {
    least = std::min(least, s.angular_velocity_body_rad_s.y());
  }
  EXPECT_LT(least, -0.5 * w2);
  // About the largest and the smallest axes the same wobble stays within a few times itself.
  for (int axis : {0, 2}) {
    RigidBodyState stable;
    stable.angular_velocity_body_rad_s = Vec3::Constant(1e-4 * w2);
    stable.angular_velocity_body_rad_s[axis] = w2;
    const RigidTrajectory spun = integrator.Fly(model, stable, Sampling(200.0, 201));
    for (const RigidBodyState& s : spun.states) {
      Vec3 off = s.angular_velocity_body_rad_s;
      off[axis] = 0.0;
      EXPECT_LT(off.norm(), 1e-2 * w2) << "axis " << axis;
    }
  }
}

// In air a flat box falls slower face first than edge first (the area the flow sees), and a
// centre of pressure off the centre of mass gives the torque r_cp x F.
TEST(RigidBody, TheAirsDragIsOnTheAreaTheFlowSeesAndItsTorqueAtTheCentreOfPressure) {
  const Vec3 edges(0.04, 0.03, 0.015);
  RigidBodyModel model = InVacuum(SolidBox(0.05, edges), 9.81);
  RigidBodyAero aero;
  aero.drag_coefficient = 1.05;
  aero.projected_area_m2 = [edges](const Vec3& u) { return BoxProjectedArea(edges, u); };
  model.aero = aero;
  RigidBodyState falling;
  falling.velocity_m_s = Vec3(0, 0, -8.0);
  const Vec3 face_first = model.Acceleration(falling);
  const double k = 0.5 * aero.air_density_kg_m3 * aero.drag_coefficient / 0.05;
  EXPECT_NEAR(face_first.z(), -9.81 + k * 0.04 * 0.03 * 64.0, 1e-12);
  falling.orientation = Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()));  // the 40 x 15 face
  EXPECT_NEAR(model.Acceleration(falling).z(), -9.81 + k * 0.04 * 0.015 * 64.0, 1e-12);
  EXPECT_DOUBLE_EQ(model.AngularAcceleration(falling).norm(), 0.0);
  model.aero->pressure_centre_body_m = Vec3(0.005, 0, 0);
  const Vec3 force_body = falling.orientation.inverse() * (k * 0.05 * 0.04 * 0.015 * 64.0 *
                                                           Vec3::UnitZ());
  const Vec3 expected = Vec3(0.005, 0, 0).cross(force_body).cwiseQuotient(
      model.mass.principal_inertia_kg_m2);
  EXPECT_LT((model.AngularAcceleration(falling) - expected).norm(), 1e-9 * expected.norm());
}

TEST(RigidBody, ItsFlightEndsAtTheCatchPlane) {
  const RigidBodyModel model = InVacuum(SolidCylinder(0.05, 0.01, 0.06), 9.81);
  RigidBodyState launch;
  launch.velocity_m_s = Vec3(0, 10.0, 1.0);
  launch.angular_velocity_body_rad_s = Vec3(0, 20, 0);
  CaptureOptions capture;
  capture.fps = 60;
  capture.frames = 40;
  capture.catch_plane_y_m = 2.45;
  RigidBodyIntegrator integrator;
  const RigidTrajectory flight = integrator.Fly(model, launch, capture);
  ASSERT_TRUE(flight.catch_time_s.has_value());
  EXPECT_NEAR(*flight.catch_time_s, 0.245, 1e-8);
  EXPECT_NEAR(flight.catch_state->position_m.y(), 2.45, 1e-8);
  EXPECT_EQ(flight.states.size(), 15u);  // frames at 0, 1/60, ..., 14/60 < 0.245 s
}


using Triangles = std::vector<std::array<std::uint32_t, 3>>;

// A box's 8 corners (index x + 2y + 4z) and its 12 triangles wound outward.
std::pair<std::vector<Vec3>, Triangles> BoxMesh(const Vec3& edges, const Mat3& turn,
                                                const Vec3& at) {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    v.push_back(at + turn * corner.cwiseProduct(edges));
  }
  const Triangles t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return {v, t};
}

// A box mesh anywhere, turned any way, has the solid box's volume, centre and principal
// moments, its principal axes the box's edges.
TEST(RigidBody, AMeshsMassPropertiesAreTheSolidsForABox) {
  const Vec3 edges(0.04, 0.03, 0.015);
  const Mat3 turn = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  const Vec3 at(1.0, -2.0, 30.0);
  const auto [vertices, triangles] = BoxMesh(edges, turn, at);
  const double density = 2700.0;
  const MeshMassProperties m = MeshMass(vertices, triangles, density);
  const double volume = edges.prod();
  EXPECT_NEAR(m.volume_m3, volume, 1e-12 * volume);
  EXPECT_LT((m.centre_of_mass_m - at).norm(), 1e-12);
  const MassProperties solid = SolidBox(density * volume, edges);
  EXPECT_NEAR(m.principal.mass_kg, solid.mass_kg, 1e-12 * solid.mass_kg);
  // Ascending: x (the 30 x 15 face across it) is the smallest, z the largest.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(m.principal.principal_inertia_kg_m2[i], solid.principal_inertia_kg_m2[i],
                1e-9 * solid.principal_inertia_kg_m2[i]);
    EXPECT_NEAR(std::abs(m.principal_axes.col(i).dot(turn.col(i))), 1.0, 1e-9);
  }
  EXPECT_NEAR(m.principal_axes.determinant(), 1.0, 1e-12);
  // Wound inward throughout it is the same solid.
  Triangles inward = triangles;
  for (auto& t : inward) std::swap(t[1], t[2]);
  EXPECT_NEAR(MeshMass(vertices, inward, density).volume_m3, volume, 1e-12 * volume);
}

// A cylinder tessellated with 720 sides: the prism's volume exactly, the solid cylinder's
// moments to its polygon's (2 pi / N)^2 / 6.
TEST(RigidBody, AMeshsMassPropertiesConvergeToTheSolidsForACylinder) {
  const int sides = 720;
  const double r = 0.01;
  const double length = 0.06;
  std::vector<Vec3> v = {Vec3(0, 0, -length / 2), Vec3(0, 0, length / 2)};
  for (int i = 0; i < sides; ++i) {
    const double a = 2 * kPi * i / sides;
    v.emplace_back(r * std::cos(a), r * std::sin(a), -length / 2);
    v.emplace_back(r * std::cos(a), r * std::sin(a), length / 2);
  }
  Triangles t;
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(sides); ++i) {
    const std::uint32_t j = (i + 1) % static_cast<std::uint32_t>(sides);
    const std::uint32_t b0 = 2 + 2 * i, t0 = 3 + 2 * i, b1 = 2 + 2 * j, t1 = 3 + 2 * j;
    t.push_back({0, b1, b0});
    t.push_back({1, t0, t1});
    t.push_back({b0, b1, t1});
    t.push_back({b0, t1, t0});
  }
  const MeshMassProperties m = MeshMass(v, t, 2700.0);
  const double prism = 0.5 * sides * r * r * std::sin(2 * kPi / sides) * length;
  EXPECT_NEAR(m.volume_m3, prism, 1e-12 * prism);
  EXPECT_LT(m.centre_of_mass_m.norm(), 1e-15);
  const MassProperties solid = SolidCylinder(m.principal.mass_kg, r, length);
  // Ascending: the axis's first (a long cylinder), then the two across it.
  const Vec3& moments = m.principal.principal_inertia_kg_m2;
  EXPECT_NEAR(moments[0], solid.principal_inertia_kg_m2.z(), 1e-4 * moments[0]);
  EXPECT_NEAR(moments[1], solid.principal_inertia_kg_m2.x(), 1e-4 * moments[1]);
  EXPECT_NEAR(moments[2], solid.principal_inertia_kg_m2.y(), 1e-4 * moments[2]);
  EXPECT_NEAR(std::abs(m.principal_axes.col(0).z()), 1.0, 1e-9);
}

TEST(RigidBody, AMeshThatIsNotAClosedSolidIsRefusedSayingWhy) {
  auto [vertices, triangles] = BoxMesh(Vec3(1, 1, 1), Mat3::Identity(), Vec3::Zero());
  Triangles open = triangles;
  open.pop_back();
  EXPECT_THROW(
      {
        try {
          MeshMass(vertices, open, 1000.0);
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
          throw;
        }
      },
      Error);
  Triangles flipped = triangles;
  std::swap(flipped[3][1], flipped[3][2]);  // one triangle wound against the others
  EXPECT_THROW(MeshMass(vertices, flipped, 1000.0), Error);
  Triangles past = triangles;
  past[0][0] = 99;
  EXPECT_THROW(MeshMass(vertices, past, 1000.0), Error);
  EXPECT_THROW(MeshMass(vertices, triangles, 0.0), Error);
}


// A part's launch: its centre's is the throw's; its attitude yaw, pitch, roll in that order;
// the jitter within its bounds, the same for the same throw and seed, apart for other throws.
TEST(RigidBody, APartsLaunchIsTheThrowsWithItsAttitudeAndSpinJittered) {
  LaunchOptions options;
  options.jitter.speed_m_s = 0.1;
  const Throw t = DrawThrow(options, ObjectProperties{}, 7, 3);
  AttitudeLaunch a;
  a.attitude_deg = Vec3(90, 0, 0);
  const RigidBodyState nominal = RigidLaunchOf(t, a, 7);
  EXPECT_EQ(nominal.position_m, t.launch.position_m);
  EXPECT_EQ(nominal.velocity_m_s, t.launch.VelocityMS());
  EXPECT_LT((nominal.orientation * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-15);  // yawed 90
  const Quat ypr = AttitudeOf(Vec3(30, 20, 10));
  const Quat composed(Eigen::AngleAxisd(kPi / 6, Vec3::UnitZ()) *
                      Eigen::AngleAxisd(kPi / 9, Vec3::UnitY()) *
                      Eigen::AngleAxisd(kPi / 18, Vec3::UnitX()));
  EXPECT_NEAR(std::abs(ypr.dot(composed)), 1.0, 1e-15);
  a.attitude_jitter_deg = Vec3(5, 5, 5);
  a.angular_velocity_body_rad_s = Vec3(0, 0, 30);
  a.angular_velocity_jitter_rad_s = Vec3(1, 1, 2);
  const RigidBodyState drawn = RigidLaunchOf(t, a, 7);
  const RigidBodyState again = RigidLaunchOf(t, a, 7);
  EXPECT_EQ(drawn.orientation.coeffs(), again.orientation.coeffs());
  EXPECT_EQ(drawn.angular_velocity_body_rad_s, again.angular_velocity_body_rad_s);
  EXPECT_LE(drawn.orientation.angularDistance(nominal.orientation), 3 * 5 * kPi / 180);
  const Vec3 dw = drawn.angular_velocity_body_rad_s - a.angular_velocity_body_rad_s;
  EXPECT_TRUE((dw.cwiseAbs().array() <= a.angular_velocity_jitter_rad_s.array()).all());
  Throw other = t;
  other.index = 4;
  EXPECT_NE(RigidLaunchOf(other, a, 7).angular_velocity_body_rad_s,
            drawn.angular_velocity_body_rad_s);
}

}  // namespace
}  // namespace throwcam

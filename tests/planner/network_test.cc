// The network planner's parts: which body and lens make a camera, the hosts a network needs,
// a body's sensor noise from its EMVA figures, a lane's frame in the plant, the lanes'
// objectives combined, the front of price against error.
#include "planner/network.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/cvode_integrator.h"
#include "imaging/camera.h"
#include "planner/objective.h"
#include "tests/planner/paper_flight.h"

namespace throwcam {
namespace {

CameraBody Body(const std::string& name, const std::string& mount, double fps,
                const std::string& interface = "usb3") {
  CameraBody b;
  b.name = name;
  b.model = name;
  b.resolution_px = {1440, 1080};
  b.pixel_pitch_m = 3.45e-6;  // a 6.2 mm diagonal
  b.max_fps = fps;
  b.interface = interface;
  b.mount = mount;
  b.price = 400;
  return b;
}

Lens LensOf(const std::string& name, const std::string& mount, double circle_m) {
  Lens l;
  l.name = name;
  l.model = name;
  l.focal_length_m = 8e-3;
  l.mount = mount;
  l.image_circle_m = circle_m;
  l.price = 100;
  return l;
}

HardwareCatalogue Catalogue() {
  HardwareCatalogue c;
  c.per_camera_cost = 50;
  c.bodies = {Body("c-body", "c", 200), Body("cs-body", "cs", 200), Body("slow", "c", 30),
              Body("gige", "c", 200, "gige")};
  c.lenses = {LensOf("c-lens", "c", 11e-3), LensOf("cs-lens", "cs", 11e-3),
              LensOf("small-circle", "c", 4e-3)};
  HostInterface usb3;
  usb3.name = "usb3";
  usb3.host = "controller";
  usb3.bandwidth_gbit_s = 3.2;
  usb3.max_cameras = 2;
  usb3.price = 60;
  HostInterface gige;
  gige.name = "gige";
  gige.host = "port";
  gige.bandwidth_gbit_s = 0.95;
  gige.max_cameras = 1;
  gige.price = 50;
  c.interfaces = {usb3, gige};
  return c;
}

TEST(Hardware, OnlyLensesThatFitCoverAndRunFastEnoughMakeCameras) {
  const HardwareCatalogue c = Catalogue();
  std::vector<std::pair<std::string, std::string>> refused;
  const std::vector<HardwareOption> options = HardwareOptions(c, 60.0, 2.0, &refused);
  std::vector<std::string> keys;
  for (const HardwareOption& o : options) keys.push_back(o.key);
  // C on C, C on CS (with the ring), CS on CS; never CS on C, a lens too small, a slow body,
  // or a GigE camera that sends more at 60 fps than its port carries (1440 x 1080 x 8 x 60 =
  // 0.75 Gbit/s fits; nothing else is refused for bandwidth here).
  EXPECT_EQ(keys, (std::vector<std::string>{"c-body+c-lens", "cs-body+c-lens", "cs-body+cs-lens",
                                            "gige+c-lens"}));
  auto why = [&](const std::string& key) {
    for (const auto& [k, w] : refused) {
      if (k == key) return w;
    }
    return std::string();
  };
  EXPECT_NE(why("c-body+cs-lens").find("does not fit"), std::string::npos);
  EXPECT_NE(why("c-body+small-circle").find("does not cover"), std::string::npos);
  EXPECT_NE(why("slow+c-lens").find("at most 30 fps"), std::string::npos);
  // At 120 fps the GigE camera needs 1.49 Gbit/s of its 0.95.
  refused.clear();
  for (const HardwareOption& o : HardwareOptions(c, 120.0, 2.0, &refused)) {
    EXPECT_NE(o.key, "gige+c-lens");
  }
  EXPECT_NE(why("gige+c-lens").find("Gbit/s"), std::string::npos);
  // Price: body, lens and the per-camera mount; the sensor: the body's with the lens's focal.
  EXPECT_DOUBLE_EQ(options[0].price, 400 + 100 + 50);
  EXPECT_EQ(options[0].sensor.resolution_px[0], 1440);
  EXPECT_DOUBLE_EQ(options[0].sensor.focal_length_m, 8e-3);
  EXPECT_NEAR(options[0].horizontal_fov_deg,
              2 * std::atan(0.5 * 1440 * 3.45e-6 / 8e-3) * 180 / kPi, 1e-12);
}

TEST(Hardware, SensorNoiseFromTheEmvaFiguresAtHalfTheFullWell) {
  CameraBody b = Body("b", "c", 100);
  EXPECT_DOUBLE_EQ(b.NoiseDn(1.7), 1.7);  // unknown: the study's
  b.saturation_e = 10000;
  b.read_noise_e = 3;
  // Shot noise of 5000 electrons and 3 of read noise, over 10000 electrons as 255 grey levels.
  EXPECT_NEAR(b.NoiseDn(1.7), 255.0 * std::sqrt(5000.0 + 9.0) / 10000.0, 1e-12);
}

TEST(Hardware, HostsArePackedByBandwidthAndCameraCount) {
  const HardwareCatalogue c = Catalogue();
  const std::vector<HardwareOption> o = HardwareOptions(c, 60.0, 2.0);
  // Three USB 3 cameras: two per controller; two GigE cameras: a port each.
  const std::vector<HardwareOption> network = {o[0], o[0], o[1], o[3], o[3]};
  const std::vector<HostCount> hosts = HostsFor(c, network);
  ASSERT_EQ(hosts.size(), 2u);
  EXPECT_EQ(hosts[0].interface, "usb3");
  EXPECT_EQ(hosts[0].hosts, 2);
  EXPECT_EQ(hosts[1].interface, "gige");
  EXPECT_EQ(hosts[1].hosts, 2);
  EXPECT_NEAR(hosts[0].bandwidth_gbit_s, 3 * 8.0 * 1440 * 1080 * 60 / 1e9, 1e-9);
  EXPECT_DOUBLE_EQ(NetworkPrice(c, network), 3 * 550 + 2 * 550 + 2 * 60 + 2 * 50);
}

TEST(Hardware, ABodyWithoutATriggerRunsFreeAndARollingShutterKeepsItsReadout) {
  HardwareCatalogue c = Catalogue();
  c.bodies[0].trigger_input = false;
  c.bodies[0].shutter = Shutter::kRolling;
  c.bodies[0].readout_s = 0.008;
  c.lenses[0].distortion = Distortion::kHigh;
  const HardwareOption o = HardwareOptions(c, 60.0, 2.0)[0];
  RigOptions rig;  // hardware trigger
  const std::optional<CameraToleranceOverride> over = OptionOverride(c, o, rig, "N1");
  ASSERT_TRUE(over.has_value());
  EXPECT_EQ(over->trigger, Trigger::kFreeRunning);
  EXPECT_DOUBLE_EQ(*over->readout_s, 0.008);
  EXPECT_DOUBLE_EQ((*over->distortion_sigma)[0], 2.0 * rig.intrinsics.distortion_sigma[0]);
  EXPECT_FALSE(OptionOverride(c, o, RigOptions::Ideal(), "N1").has_value());
}

TEST(LaneFrame, MovesFlightsIntoThePlantAndBack) {
  LaneFrame f;
  f.origin_m = Vec3(-1.7, 1.8, 0.5);
  f.heading_deg = 90.0;  // the lane's +Y is the plant's +X
  EXPECT_TRUE((f.DirectionToPlant(Vec3(0, 1, 0)) - Vec3(1, 0, 0)).norm() < 1e-15);
  EXPECT_TRUE((f.DirectionToPlant(Vec3(1, 0, 0)) - Vec3(0, -1, 0)).norm() < 1e-15);
  EXPECT_TRUE((f.ToPlant(Vec3::Zero()) - f.origin_m).norm() < 1e-15);
  const Trajectory lane = PaperFlight().throws[0];
  const Trajectory plant = InPlant(f, lane);
  const Trajectory back = InLane(f, plant);
  for (size_t k = 0; k < lane.position_m.size(); ++k) {
    EXPECT_NEAR((back.position_m[k] - lane.position_m[k]).norm(), 0.0, 1e-12);
    EXPECT_NEAR((back.velocity_m_s[k] - lane.velocity_m_s[k]).norm(), 0.0, 1e-12);
    // The flight keeps its shape, its height and its speed.
    EXPECT_NEAR(plant.position_m[k].z(), lane.position_m[k].z() + 0.5, 1e-12);
    EXPECT_NEAR(plant.velocity_m_s[k].norm(), lane.velocity_m_s[k].norm(), 1e-12);
  }
  // A camera moved as validation moves it into the lane's frame sees the same pixels.
  Camera c;
  c.pose = CameraPose::LookAt(Vec3(0.3, 0.2, 1.2), plant.position_m[5]);
  Camera in_lane = c;
  in_lane.pose.translation = c.pose.rotation * f.origin_m + c.pose.translation;
  in_lane.pose.rotation = c.pose.rotation * f.Rotation();
  for (size_t k = 0; k < lane.position_m.size(); ++k) {
    const PointProjection a = ProjectPoint(c, plant.position_m[k]);
    const PointProjection b = ProjectPoint(in_lane, lane.position_m[k]);
    EXPECT_NEAR((a.pixel - b.pixel).norm(), 0.0, 1e-9);
  }
}

// Two lanes of one flight, the second twice as long in frames: per frame, worst and weighted.
TEST(NetworkObjective, CombinesTheLanesPerFrame) {
  const Trajectory flight = PaperFlight().throws[0];
  Trajectory longer = flight;
  for (size_t k = 0; k < flight.position_m.size(); ++k) {
    longer.t_s.push_back(flight.t_s[k]);
    longer.position_m.push_back(flight.position_m[k]);
    longer.velocity_m_s.push_back(flight.velocity_m_s[k]);
  }
  Camera camera;
  camera.intrinsics = Intrinsics::Ideal(SensorOptions{});
  camera.pose = CameraPose::LookAt(Vec3(4.5, 1.45, 0.3), flight.position_m[8]);
  Camera other = camera;
  other.pose = CameraPose::LookAt(Vec3(-4.0, 1.2, 1.0), flight.position_m[8]);
  const std::vector<Camera> pair = {camera, other};
  const TrajectoryObjective a({flight}, 0.0322, NoiseModel{}, 1000.0);
  const TrajectoryObjective b({longer}, 0.0322, NoiseModel{}, 1000.0);
  ASSERT_EQ(a.Evaluate(pair).lost_frames, 0.0);
  const double per_a = a.Evaluate(pair).total_mm / a.frames();
  const double per_b = b.Evaluate(pair).total_mm / b.frames();
  EXPECT_NEAR(per_a, per_b, 1e-9 * per_a);  // the same frames twice: the same per frame
  std::vector<std::unique_ptr<Objective>> lanes;
  lanes.push_back(std::make_unique<TrajectoryObjective>(a));
  lanes.push_back(std::make_unique<TrajectoryObjective>(
      TrajectoryObjective({flight}, 0.0322, NoiseModel{}, 1000.0,
                          [] {
                            SceneModel s;
                            s.noise_sigma_dn = 6.0;  // three times the noise
                            return s;
                          }())));
  const NetworkObjective worst(std::move(lanes), {1.0, 3.0}, LaneCombination::kWorst);
  const std::vector<ObjectiveValue> v = worst.Lanes(pair);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(v[0].total_mm, per_a, 1e-12);
  EXPECT_GT(v[1].total_mm, 2.5 * v[0].total_mm);
  EXPECT_DOUBLE_EQ(worst.Evaluate(pair).total_mm, v[1].total_mm);
  std::vector<std::unique_ptr<Objective>> again;
  again.push_back(std::make_unique<TrajectoryObjective>(a));
  again.push_back(std::make_unique<TrajectoryObjective>(b));
  const NetworkObjective weighted(std::move(again), {1.0, 3.0}, LaneCombination::kWeighted);
  EXPECT_NEAR(weighted.Evaluate(pair).total_mm, 0.25 * per_a + 0.75 * per_b, 1e-12);
}

// A camera's own sensor noise by its name: the same camera named for a noisier body errs by the
// noise's ratio (the model's sigma scales with it, 8-bit rounding included).
TEST(NetworkObjective, EachCameraHasItsBodysNoise) {
  const Trajectory flight = PaperFlight().throws[0];
  Camera c1;
  c1.intrinsics = Intrinsics::Ideal(SensorOptions{});
  c1.pose = CameraPose::LookAt(Vec3(4.5, 1.45, 0.3), flight.position_m[8]);
  Camera c2 = c1;
  c2.pose = CameraPose::LookAt(Vec3(-4.0, 1.2, 1.0), flight.position_m[8]);
  c1.name = c2.name = "quiet";
  TrajectoryObjective objective({flight}, 0.0322, NoiseModel{}, 1000.0);
  const double base = objective.Evaluate({c1, c2}).total_mm;
  objective.SetCameraNoise({{"quiet", 2.0}, {"loud", 6.0}});
  EXPECT_NEAR(objective.Evaluate({c1, c2}).total_mm, base, 1e-12 * base);
  c1.name = c2.name = "loud";
  const NoiseModel noise;
  const double scale = noise.SigmaScale(6.0, 0.0) / noise.SigmaScale(2.0, 0.0);
  EXPECT_NEAR(objective.Evaluate({c1, c2}).total_mm, scale * base, 1e-6 * base);
}

TEST(Network, TheFrontKeepsWhatNothingCheaperBeats) {
  std::vector<NetworkPoint> points(5);
  const double price[] = {500, 800, 800, 1200, 1500};
  const double error[] = {3.0, 2.0, 2.5, 2.2, 1.0};
  for (size_t i = 0; i < 5; ++i) {
    points[i].price = price[i];
    points[i].error_mm = error[i];
  }
  EXPECT_EQ(ParetoFront(points), (std::vector<size_t>{0, 1, 4}));
}

}  // namespace
}  // namespace throwcam

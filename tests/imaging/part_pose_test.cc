#include "imaging/part_pose.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/random.h"
#include "imaging/renderer.h"
#include "tests/imaging/cluttered_plant.h"
#include "tests/imaging/part_meshes.h"

namespace throwcam {
namespace {

const Vec3 kCentre(0.0, 1.6, 0.3);

struct PartRig {
  std::vector<Camera> cameras;
  std::vector<PlantView> views;
};

// Three cameras 1.2-1.7 m from the part, from the side, from the front and from above, over a
// cluttered plant.
const PartRig& ThreeCameras() {
  static const PartRig rig = [] {
    PartRig r;
    const Vec3 places[3] = {Vec3(-1.3, 1.2, 0.5), Vec3(0.3, 0.1, 0.6), Vec3(0.8, 2.2, 1.5)};
    for (int c = 0; c < 3; ++c) {
      Camera camera;
      camera.name = "C" + std::to_string(c + 1);
      camera.intrinsics = Intrinsics::Ideal(SensorOptions{});
      camera.pose = CameraPose::LookAt(places[c], kCentre);
      r.views.push_back(ClutteredView(camera, kCentre, {200, 200, 200}));
      r.cameras.push_back(camera);
    }
    return r;
  }();
  return rig;
}

PartLook AluminiumCylinder() {
  PartLook look;
  look.face_rgb = {{190, 192, 198}, {150, 152, 158}, {150, 152, 158}};
  return look;
}

PartLook ColouredBox() {
  PartLook look;
  look.face_rgb = {{220, 90, 40}, {220, 90, 40}, {60, 170, 220},
                   {60, 170, 220}, {230, 220, 80}, {230, 220, 80}};
  return look;
}

// Steel grey all over, as studies/parts/bracket.yaml: its faces told apart by their shading.
PartLook SteelBracket() {
  PartLook look;
  look.face_rgb.assign(LBracketMesh().triangles.size(), {120, 124, 130});
  return look;
}

Quat RandomOrientation(Rng& rng) {
  return Quat(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal()).normalized();
}

struct Ratios {
  std::vector<double> position;
  std::vector<double> orientation;
  double position_nees = 0;  // mean over fits
  double orientation_nees = 0;
  int fits = 0;
  int converged = 0;
};

// Held-out poses, each rendered `draws` times with fresh noise and fitted from a tracker's
// prediction off by millimetres and degrees; per pose, the RMS error against the model's.
Ratios MeasureFits(const PartGeometry& part, const PartLook& look, int poses, int draws,
               std::uint64_t seed) {
  const PartRig& rig = ThreeCameras();
  std::vector<Renderer> renderers;
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    renderers.emplace_back(rig.cameras[c], rig.views[c], RenderOptions{}, 2.0, 17 + c);
  }
  Rng rng(seed, 0);
  Ratios out;
  for (int p = 0; p < poses; ++p) {
    PartPose truth;
    truth.position_m = kCentre + Vec3(rng.Symmetric(0.15), rng.Symmetric(0.15), rng.Symmetric(0.15));
    truth.orientation = RandomOrientation(rng);
    std::vector<PartView> views;
    for (size_t c = 0; c < rig.cameras.size(); ++c) {
      views.push_back({&rig.cameras[c], &rig.views[c].image, nullptr, 2.0, {}});
    }
    const PartPoseUncertainty model = PartPoseInformation(views, part, look, truth);
    EXPECT_GT(model.covariance.size(), 0) << "pose " << p;
    if (model.covariance.size() == 0) continue;
    const Mat3 position_cov = model.PositionCovariance();
    const Mat3 rotation_cov = model.RotationCovariance();
    const Eigen::Index k = static_cast<Eigen::Index>(model.axes.size());
    double position_err2 = 0;
    double rotation_err2 = 0;
    for (int d = 0; d < draws; ++d) {
      std::vector<cv::Mat> frames;
      for (Renderer& r : renderers) frames.push_back(r.RenderPart(part, look, {truth}, rng));
      for (size_t c = 0; c < views.size(); ++c) views[c].frame = &frames[c];
      PartPose start = truth;
      start.position_m += Vec3(rng.Symmetric(0.003), rng.Symmetric(0.003), rng.Symmetric(0.003));
      const Vec3 turn(rng.Symmetric(0.05), rng.Symmetric(0.05), rng.Symmetric(0.05));
      start.orientation = Quat(Eigen::AngleAxisd(turn.norm(), turn.normalized())) * truth.orientation;
      const PartPoseFit fit = FitPartPose(views, part, look, start);
      ++out.fits;
      out.converged += fit.converged ? 1 : 0;
      const Vec3 dp = fit.pose.position_m - truth.position_m;
      const Vec3 dr = OrientationError(part, look, truth.orientation, fit.pose.orientation);
      position_err2 += dp.squaredNorm();
      rotation_err2 += dr.squaredNorm();
      out.position_nees += dp.dot(position_cov.ldlt().solve(dp));
      // The turn in the model's observable axes.
      Eigen::VectorXd e(k);
      for (Eigen::Index i = 0; i < k; ++i) e(i) = model.axes[static_cast<size_t>(i)].dot(dr);
      const Eigen::MatrixXd cov = model.covariance.bottomRightCorner(k, k);
      out.orientation_nees += e.dot(cov.ldlt().solve(e));
    }
    out.position.push_back(std::sqrt(position_err2 / draws / position_cov.trace()));
    out.orientation.push_back(std::sqrt(rotation_err2 / draws / rotation_cov.trace()));
  }
  out.position_nees /= out.fits;
  out.orientation_nees /= out.fits;
  return out;
}

double MedianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// The fit is the images' efficient estimate: over held-out poses its position and orientation
// errors are what the images' Fisher information predicts.
TEST(PartPose, ACylindersFitIsAsGoodAsItsImagesInformationSays) {
  const PartGeometry part = PartGeometry::Cylinder(0.01, 0.06);
  const Ratios r = MeasureFits(part, AluminiumCylinder(), 30, 4, 5);
  const double pos = MedianOf(r.position);
  const double rot = MedianOf(r.orientation);
  std::printf("cylinder: position %.3f, orientation %.3f (median measured / model over %zu poses); "
              "NEES %.2f (3), %.2f (2); %d of %d converged\n",
              pos, rot, r.position.size(), r.position_nees, r.orientation_nees, r.converged, r.fits);
  EXPECT_GE(pos, 0.8);
  EXPECT_LE(pos, 1.25);
  EXPECT_GE(rot, 0.8);
  EXPECT_LE(rot, 1.25);
  EXPECT_EQ(r.converged, r.fits);
}

TEST(PartPose, ABoxsFitIsAsGoodAsItsImagesInformationSays) {
  const PartGeometry part = PartGeometry::Box(Vec3(0.04, 0.03, 0.015));
  const Ratios r = MeasureFits(part, ColouredBox(), 30, 4, 6);
  const double pos = MedianOf(r.position);
  const double rot = MedianOf(r.orientation);
  std::printf("box: position %.3f, orientation %.3f (median measured / model over %zu poses); "
              "NEES %.2f (3), %.2f (3); %d of %d converged\n",
              pos, rot, r.position.size(), r.position_nees, r.orientation_nees, r.converged, r.fits);
  EXPECT_GE(pos, 0.8);
  EXPECT_LE(pos, 1.25);
  EXPECT_GE(rot, 0.8);
  EXPECT_LE(rot, 1.25);
  EXPECT_EQ(r.converged, r.fits);
}

// A mesh part that is not convex (the L-shaped bracket, one grey all over, its legs hiding each
// other): its fit too is what its images' information says.
TEST(PartPose, AMeshsFitIsAsGoodAsItsImagesInformationSays) {
  const PartGeometry part = PartGeometry::Mesh(LBracketMesh());
  const Ratios r = MeasureFits(part, SteelBracket(), 30, 4, 18);
  const double pos = MedianOf(r.position);
  const double rot = MedianOf(r.orientation);
  std::printf("bracket: position %.3f, orientation %.3f (median measured / model over %zu poses); "
              "NEES %.2f (3), %.2f (3); %d of %d converged\n",
              pos, rot, r.position.size(), r.position_nees, r.orientation_nees, r.converged, r.fits);
  EXPECT_GE(pos, 0.8);
  EXPECT_LE(pos, 1.25);
  EXPECT_GE(rot, 0.8);
  EXPECT_LE(rot, 1.25);
  EXPECT_EQ(r.converged, r.fits);
}

// A part moving and turning during a 1 ms exposure (as thrown: 11 m/s, spinning at 20 rad/s)
// is drawn as the average over the exposure. Fitted with that motion in its model, the
// mid-exposure pose is as good as the blurred images' information says; fitted as if the
// frame were still, its error is many of its sigmas.
TEST(PartPose, ABlurredFrameIsFittedWithItsMotion) {
  const PartRig& rig = ThreeCameras();
  const PartGeometry part = PartGeometry::Cylinder(0.01, 0.06);
  const PartLook look = AluminiumCylinder();
  std::vector<Renderer> renderers;
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    renderers.emplace_back(rig.cameras[c], rig.views[c], RenderOptions{}, 2.0, 23 + c);
  }
  Rng rng(31, 0);
  std::vector<double> ratios;
  std::vector<double> still_errors;  // over the model's sigma
  double nees = 0;
  int fits = 0;
  for (int p = 0; p < 12; ++p) {
    PartPose truth;
    truth.position_m = kCentre + Vec3(rng.Symmetric(0.15), rng.Symmetric(0.15), rng.Symmetric(0.15));
    truth.orientation = RandomOrientation(rng);
    PartExposure motion;
    motion.exposure_s = 1e-3;
    motion.samples = 8;
    motion.velocity_m_s = Vec3(0.3, 11.0, 1.0);
    motion.angular_velocity_rad_s = truth.orientation * Vec3(1.0, 2.0, 20.0);
    std::vector<PartView> views;
    for (size_t c = 0; c < rig.cameras.size(); ++c) {
      views.push_back({&rig.cameras[c], &rig.views[c].image, nullptr, 2.0, motion});
    }
    const PartPoseUncertainty model = PartPoseInformation(views, part, look, truth);
    ASSERT_GT(model.covariance.size(), 0);
    const Mat3 position_cov = model.PositionCovariance();
    double err2 = 0;
    const int draws = 3;
    for (int d = 0; d < draws; ++d) {
      std::vector<cv::Mat> frames;
      for (Renderer& r : renderers) frames.push_back(r.RenderPart(part, look, motion.Poses(truth), rng));
      for (size_t c = 0; c < views.size(); ++c) views[c].frame = &frames[c];
      PartPose start = truth;
      start.position_m += Vec3(0.002, -0.001, 0.001);
      const PartPoseFit fit = FitPartPose(views, part, look, start);
      EXPECT_TRUE(fit.converged);
      const Vec3 dp = fit.pose.position_m - truth.position_m;
      err2 += dp.squaredNorm();
      nees += dp.dot(position_cov.ldlt().solve(dp));
      ++fits;
      // The same frame fitted as a still one.
      std::vector<PartView> still = views;
      for (PartView& v : still) v.exposure = PartExposure{};
      const PartPoseFit naive = FitPartPose(still, part, look, start);
      still_errors.push_back((naive.pose.position_m - truth.position_m).norm() /
                             std::sqrt(position_cov.trace()));
    }
    ratios.push_back(std::sqrt(err2 / draws / position_cov.trace()));
  }
  const double ratio = MedianOf(ratios);
  const double still = MedianOf(still_errors);
  std::printf("blurred cylinder: measured / model %.3f over %zu poses, NEES %.2f (3); fitted as "
              "still: %.1f sigma off (median)\n", ratio, ratios.size(), nees / fits, still);
  EXPECT_GE(ratio, 0.8);
  EXPECT_LE(ratio, 1.25);
  EXPECT_GT(still, 3.0);
}

// With no prediction to start from, the silhouettes alone find the pose: the fit from there is
// the one a tracker's prediction reaches.
TEST(PartPose, ColdStartFindsThePoseFromTheSilhouettesAlone) {
  const PartRig& rig = ThreeCameras();
  Rng rng(77, 0);
  for (const int kind : {0, 1, 2}) {
    const PartGeometry part = kind == 0   ? PartGeometry::Cylinder(0.01, 0.06)
                              : kind == 1 ? PartGeometry::Box(Vec3(0.04, 0.03, 0.015))
                                          : PartGeometry::Mesh(LBracketMesh());
    const PartLook look = kind == 0 ? AluminiumCylinder() : kind == 1 ? ColouredBox() : SteelBracket();
    int found = 0;
    const int poses = 12;
    for (int p = 0; p < poses; ++p) {
      PartPose truth;
      truth.position_m = kCentre + Vec3(rng.Symmetric(0.15), rng.Symmetric(0.15), rng.Symmetric(0.15));
      truth.orientation = RandomOrientation(rng);
      std::vector<cv::Mat> frames;
      std::vector<PartView> views;
      for (size_t c = 0; c < rig.cameras.size(); ++c) {
        Renderer r(rig.cameras[c], rig.views[c], RenderOptions{}, 2.0, 40 + c);
        frames.push_back(r.RenderPart(part, look, {truth}, rng));
      }
      for (size_t c = 0; c < rig.cameras.size(); ++c) {
        views.push_back({&rig.cameras[c], &rig.views[c].image, &frames[c], 2.0, {}});
      }
      const auto fit = InitialPartPose(views, part, look);
      ASSERT_TRUE(fit.has_value());
      const double dp = (fit->pose.position_m - truth.position_m).norm();
      const double dr = OrientationError(part, look, truth.orientation, fit->pose.orientation).norm();
      const double sp = std::sqrt(fit->uncertainty.PositionCovariance().trace());
      const double sr = std::sqrt(fit->uncertainty.RotationCovariance().trace());
      // Within five of its own sigmas: the fit's basin, not a neighbouring one.
      if (dp < 5 * sp && dr < 5 * sr) ++found;
      else std::printf("%s pose %d: %.2f mm (sigma %.3f), %.2f deg (sigma %.3f)\n",
                       kind == 0 ? "cylinder" : kind == 1 ? "box" : "bracket", p, dp * 1e3, sp * 1e3, RadToDeg(dr), RadToDeg(sr));
    }
    EXPECT_EQ(found, poses) << "kind " << kind;
  }
}

// A cylinder's roll is not estimated: two turns, across its axis, and the axis reported.
TEST(PartPose, ACylindersRollIsReportedUnobservable) {
  const PartGeometry part = PartGeometry::Cylinder(0.01, 0.06);
  const Quat q(Eigen::AngleAxisd(0.8, Vec3(1, -1, 2).normalized()));
  const auto axes = ObservableRotationAxes(part, q);
  ASSERT_EQ(axes.size(), 2u);
  const auto roll = UnobservableRotationAxis(part, q);
  ASSERT_TRUE(roll.has_value());
  EXPECT_LT((*roll - q * Vec3::UnitZ()).norm(), 1e-12);
  for (const Vec3& a : axes) EXPECT_NEAR(a.dot(*roll), 0.0, 1e-12);
  EXPECT_FALSE(UnobservableRotationAxis(PartGeometry::Box(Vec3(0.04, 0.03, 0.015)), q));
  // A pure roll is no error.
  const Quat rolled = q * Quat(Eigen::AngleAxisd(2.0, Vec3::UnitZ()));
  EXPECT_LT(OrientationError(part, AluminiumCylinder(), q, rolled).norm(), 1e-12);
  // And the fit, started with the wrong roll, keeps it: the images say nothing of it.
  const PartRig& rig = ThreeCameras();
  PartPose truth{kCentre, q};
  std::vector<cv::Mat> frames;
  std::vector<PartView> views;
  Rng rng(9, 9);
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    Renderer r(rig.cameras[c], rig.views[c], RenderOptions{}, 2.0, 3);
    frames.push_back(r.RenderPart(part, AluminiumCylinder(), {truth}, rng));
  }
  for (size_t c = 0; c < rig.cameras.size(); ++c) views.push_back({&rig.cameras[c], &rig.views[c].image, &frames[c], 2.0, {}});
  PartPose start{truth.position_m + Vec3(0.002, -0.001, 0.001), rolled};
  const PartPoseFit fit = FitPartPose(views, part, AluminiumCylinder(), start);
  EXPECT_TRUE(fit.converged);
  EXPECT_LT(OrientationError(part, AluminiumCylinder(), q, fit.pose.orientation).norm(), 0.01);
  const Vec3 x_truth = rolled * Vec3::UnitX();
  const Vec3 x_fit = fit.pose.orientation * Vec3::UnitX();
  EXPECT_GT(x_truth.dot(x_fit), 0.99);  // the roll it started from
  EXPECT_EQ(fit.uncertainty.axes.size(), 2u);
}

TEST(PartPose, SymmetriesAreTheTurnsThatLeaveThePartAndItsLookAlone) {
  const PartGeometry box = PartGeometry::Box(Vec3(0.04, 0.03, 0.015));
  // Opposite faces alike: the three half turns.
  EXPECT_EQ(PartSymmetries(box, ColouredBox()).size(), 4u);
  PartLook distinct = ColouredBox();
  distinct.face_rgb[1] = {10, 10, 10};
  EXPECT_EQ(PartSymmetries(box, distinct).size(), 2u);  // the half turn about x keeps +x, -x
  PartLook grey;
  grey.face_rgb.assign(6, {128, 128, 128});
  EXPECT_EQ(PartSymmetries(PartGeometry::Box(Vec3(0.03, 0.03, 0.03)), grey).size(), 24u);
  EXPECT_EQ(PartSymmetries(PartGeometry::Box(Vec3(0.03, 0.03, 0.05)), grey).size(), 8u);
  EXPECT_EQ(PartSymmetries(PartGeometry::Cylinder(0.01, 0.06), AluminiumCylinder()).size(), 2u);
  // A mesh's: those of its vertices and colours. A box as a mesh has the box's; the L-shaped
  // bracket has none.
  const Vec3 edges(0.04, 0.03, 0.015);
  PartLook mesh_grey;
  mesh_grey.face_rgb.assign(12, {128, 128, 128});
  EXPECT_EQ(PartSymmetries(PartGeometry::Mesh(BoxMesh(edges)), mesh_grey).size(), 4u);
  mesh_grey.face_rgb[0] = mesh_grey.face_rgb[1] = {10, 10, 10};  // the +x face
  EXPECT_EQ(PartSymmetries(PartGeometry::Mesh(BoxMesh(edges)), mesh_grey).size(), 2u);
  EXPECT_EQ(PartSymmetries(PartGeometry::Mesh(LBracketMesh()), SteelBracket()).size(), 1u);
  EXPECT_EQ(ObservableRotationAxes(PartGeometry::Mesh(LBracketMesh()), Quat::Identity()).size(), 3u);
  // A symmetric turn is no error.
  const Quat q(Eigen::AngleAxisd(0.4, Vec3(2, 1, -1).normalized()));
  const Quat half = q * Quat(Eigen::AngleAxisd(kPi, Vec3::UnitY()));
  EXPECT_LT(OrientationError(box, ColouredBox(), q, half).norm(), 1e-9);
  EXPECT_NEAR(OrientationError(box, distinct, q, half).norm(), kPi, 1e-9);
  // Nor is a cylinder turned end over end when its caps look alike.
  const Quat flipped = q * Quat(Eigen::AngleAxisd(kPi, Vec3::UnitX()));
  EXPECT_LT(OrientationError(PartGeometry::Cylinder(0.01, 0.06), AluminiumCylinder(), q, flipped).norm(), 1e-9);
}

}  // namespace
}  // namespace throwcam

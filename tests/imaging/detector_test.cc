#include "imaging/detector.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "core/check.h"
#include "imaging/binary_median.h"
#include "imaging/blobs.h"
#include "imaging/renderer.h"
#include "imaging/rig.h"
#include "imaging/sphere_model.h"
#include "tests/imaging/cluttered_plant.h"

namespace throwcam {
namespace {

constexpr double kBallRadiusM = 0.0322;
const std::array<int, 3> kYellow = {206, 222, 60};

struct Scene {
  Camera camera;
  cv::Mat background;
  PlantView view;
};

Scene MakeScene(bool plant) {
  Scene s;
  s.camera.intrinsics = Intrinsics::Ideal(SensorOptions{});
  s.camera.pose = CameraPose::LookAt(Vec3(0, -0.5, 0.1), Vec3(0, 2, 0.1));
  s.view = plant ? ClutteredView(s.camera, Vec3(0, 3.5, 0.1), kYellow)
                 : ImageView(cv::Mat(480, 752, CV_8UC3, cv::Scalar(120, 120, 120)));
  s.background = s.view.image;
  return s;
}

struct Errors {
  double center_rms = 0;
  double radius_rms = 0;
  int found = 0;
};

// Renders the ball at `trials` places at distance `distance` in front of the camera and
// measures the detector against the sphere model's exact outline.
Errors Measure(const Scene& s, const DetectorOptions& options, double distance, int trials,
               double noise_dn = 2.0) {
  Renderer renderer(s.camera, s.view, RenderOptions{}, noise_dn, 7);
  BallDetector detector(s.background, options);
  Rng rng(51, static_cast<std::uint64_t>(distance * 1000));
  Errors e;
  for (int i = 0; i < trials; ++i) {
    const Vec3 x(rng.Symmetric(0.2) * distance, distance - 0.5,
                 0.1 + rng.Symmetric(0.12) * distance);
    const auto truth = PredictSphere(s.camera, x, kBallRadiusM);
    const Detection d = detector.Detect(renderer.Render({x}, kBallRadiusM, kYellow, rng));
    if (d.status != DetectionStatus::kFound) continue;
    ++e.found;
    e.center_rms += (d.center_px - truth->center_px).squaredNorm() / 2;  // per axis
    e.radius_rms += std::pow(d.radius_px - truth->radius_px, 2);
  }
  e.center_rms = std::sqrt(e.center_rms / e.found);
  e.radius_rms = std::sqrt(e.radius_rms / e.found);
  return e;
}

TEST(Detector, RefinedRecoversTheOutlineToThousandthsOfAPixel) {
  const Scene s = MakeScene(false);
  for (double distance : {1.0, 3.0}) {
    const Errors e = Measure(s, DetectorOptions{}, distance, 20);
    EXPECT_GE(e.found, 15);
    EXPECT_LT(e.center_rms, 0.01) << distance;
    EXPECT_LT(e.radius_rms, 0.01) << distance;
  }
}

// Wherever the outline falls on the pixel grid, the refined detector finds it without bias:
// noise-free frames of the ball stepped across one pixel, at three sizes.
TEST(Detector, RefinedIsUnbiasedWhereverTheOutlineFallsOnThePixelGrid) {
  const Scene s = MakeScene(false);
  Renderer renderer(s.camera, s.view, RenderOptions{}, 0.0, 7);
  BallDetector detector(s.background, DetectorOptions{}, s.camera.intrinsics);
  Rng rng(54, 1);
  for (double distance : {0.8, 2.0, 4.5}) {
    double worst_center = 0;
    double worst_radius = 0;
    const double pixel_m = distance / 1000.0;  // one pixel at this distance (f = 1000 px)
    for (int step = 0; step < 16; ++step) {
      const Vec3 x(0.03 + pixel_m * (step % 4) / 4.0, distance - 0.5,
                   0.1 + 0.02 + pixel_m * (step / 4) / 4.0);
      const auto truth = PredictSphere(s.camera, x, kBallRadiusM);
      const Detection d = detector.Detect(renderer.Render({x}, kBallRadiusM, kYellow, rng));
      ASSERT_EQ(d.status, DetectionStatus::kFound) << distance << " " << step;
      worst_center = std::max(worst_center, (d.center_px - truth->center_px).norm());
      worst_radius = std::max(worst_radius, std::abs(d.radius_px - truth->radius_px));
    }
    // 8-bit rounding of the edge pixels, without noise to dither it, leaves up to 2.5 mpx
    // (the edge-crossing fit alone: 30 mpx).
    EXPECT_LT(worst_center, 0.003) << distance;
    EXPECT_LT(worst_radius, 0.003) << distance;
  }
}

// A near ball far off the optical axis of a wide lens (f = 500 px): an outline of 60 px
// radius that is 10 % longer one way than the other. Found, and placed to the noise (the
// fragment check works in the ellipse's own frame; on a circle of radius sqrt(a b) the ball
// would reach 3 px beyond it and be taken for a fragment).
// A tracker's window: the ball wholly inside it is the whole frame's answer to the last bit,
// on a cluttered plant and with both detector methods; a window that cuts the ball, or misses
// it, finds nothing (the tracker then searches the whole frame).
TEST(Detector, InAWindowAroundTheBallTheAnswerIsTheWholeFramesAndACutBallIsNotFound) {
  for (const DetectorMethod method : {DetectorMethod::kRefined, DetectorMethod::kPaper}) {
    const Scene s = MakeScene(true);
    Renderer renderer(s.camera, s.view, RenderOptions{}, 2.0, 7);
    DetectorOptions options;
    options.method = method;
    BallDetector detector(s.background, options, s.camera.intrinsics);
    Rng rng(61, static_cast<std::uint64_t>(method));
    int compared = 0;
    for (int i = 0; i < 12; ++i) {
      const Vec3 x(rng.Symmetric(0.4), 1.0 + rng.Uniform(0, 1.5), 0.1 + rng.Symmetric(0.2));
      const cv::Mat frame = renderer.Render({x}, kBallRadiusM, kYellow, rng);
      const Detection whole = detector.Detect(frame);
      if (whole.status != DetectionStatus::kFound) continue;
      ++compared;
      const auto truth = PredictSphere(s.camera, x, kBallRadiusM);
      const int half = static_cast<int>(1.2 * truth->radius_px) + 12;
      const cv::Rect window(static_cast<int>(truth->center_px.x()) - half,
                            static_cast<int>(truth->center_px.y()) - half, 2 * half + 1,
                            2 * half + 1);
      const Detection in = detector.Detect(frame, window);
      ASSERT_EQ(in.status, DetectionStatus::kFound) << i;
      EXPECT_EQ(in.center_px, whole.center_px) << i;
      EXPECT_EQ(in.radius_px, whole.radius_px) << i;
      // Cut through the ball's centre, or well away from it.
      const cv::Rect cut(static_cast<int>(truth->center_px.x()), window.y, window.width,
                         window.height);
      EXPECT_EQ(detector.Detect(frame, cut).status, DetectionStatus::kNotFound) << i;
      const cv::Rect away = window + cv::Point(4 * half, 0);
      EXPECT_EQ(detector.Detect(frame, away).status, DetectionStatus::kNotFound) << i;
    }
    EXPECT_GE(compared, 8);
  }
}

TEST(Detector, ALargeOffAxisBallIsFoundAndPlacedToTheNoise) {
  Scene s = MakeScene(false);
  SensorOptions wide;
  wide.focal_length_m = 3e-3;
  s.camera.intrinsics = Intrinsics::Ideal(wide);
  s.camera.pose = CameraPose::LookAt(Vec3::Zero(), Vec3(0, 1, 0));
  Renderer renderer(s.camera, s.view, RenderOptions{}, 2.0, 7);
  BallDetector detector(s.background, DetectorOptions{}, s.camera.intrinsics);
  Rng rng(57, 1);
  for (const Vec3& x : {Vec3(-0.12, 0.27, -0.03), Vec3(0.115, 0.26, 0.04)}) {
    const auto truth = PredictSphere(s.camera, x, kBallRadiusM);
    ASSERT_GT(truth->radius_px, 55.0);
    const Detection d = detector.Detect(renderer.Render({x}, kBallRadiusM, kYellow, rng));
    ASSERT_EQ(d.status, DetectionStatus::kFound);
    EXPECT_LT((d.center_px - truth->center_px).norm(), 0.01);
    EXPECT_LT(std::abs(d.radius_px - truth->radius_px), 0.01);
  }
}

// Through a lens with strong barrel distortion the outline is no longer an ellipse in the
// camera's pixels: the renderer maps each edge pixel through the lens, the detector undoes
// it, and the result matches the exact outline as the distorted sensor sees it
// (FromIdealPixels: the ideal centre distorted, the radius times the lens's local scale).
TEST(Detector, ThroughADistortingLensTheOutlineIsRecovered) {
  Scene s = MakeScene(false);
  s.camera.intrinsics.distortion = {-0.25, 0.08, 0.001, -0.0015, -0.01};
  s.camera.pose = CameraPose::LookAt(Vec3::Zero(), Vec3(0, 1, 0));
  Renderer renderer(s.camera, s.view, RenderOptions{}, 2.0, 7);
  BallDetector detector(s.background, DetectorOptions{}, s.camera.intrinsics);
  Rng rng(59, 1);
  for (const Vec3& x : {Vec3(0.0, 0.8, 0.0), Vec3(0.2, 1.0, 0.1), Vec3(-0.35, 1.2, -0.2),
                        Vec3(0.5, 2.0, 0.3), Vec3(-0.1, 0.5, 0.05)}) {
    const auto ideal = PredictSphere(s.camera, x, kBallRadiusM);
    Measurement m;
    m.visible = true;
    m.center_px = ideal->center_px;
    m.radius_px = ideal->radius_px;
    const Measurement truth = FromIdealPixels(s.camera, m);
    const Detection d = detector.Detect(renderer.Render({x}, kBallRadiusM, kYellow, rng));
    ASSERT_EQ(d.status, DetectionStatus::kFound) << x.transpose();
    EXPECT_LT((d.center_px - truth.center_px).norm(), 0.01) << x.transpose();
    EXPECT_LT(std::abs(d.radius_px - truth.radius_px), 0.01) << x.transpose();
  }
}

// Half of the outline over a patch of the ball's own colour: either the rest places it to
// the noise, or the detector says it cannot; never a fragment passed off as the ball.
TEST(Detector, ABallOverItsOwnColourIsMeasuredOrReportedNeverGuessed) {
  Scene s = MakeScene(false);
  const cv::Scalar own(kYellow[2], kYellow[1], kYellow[0]);
  Rng rng(56, 1);
  int measured = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const Vec3 x(rng.Symmetric(0.05), 1.0 + rng.Uniform(0, 1.5), 0.1 + rng.Symmetric(0.05));
    const auto truth = PredictSphere(s.camera, x, kBallRadiusM);
    cv::Mat background = s.background.clone();
    // A patch of the ball's colour up to a line through the ball, a varying share of it.
    const int cut = static_cast<int>(truth->center_px.x() + rng.Symmetric(0.8) * truth->radius_px);
    cv::rectangle(background, cv::Rect(0, 0, cut, 480), own, cv::FILLED);
    Renderer renderer(s.camera, ImageView(background), RenderOptions{}, 2.0, 7);
    BallDetector detector(background, DetectorOptions{}, s.camera.intrinsics);
    const Detection d = detector.Detect(renderer.Render({x}, kBallRadiusM, kYellow, rng));
    if (d.status != DetectionStatus::kFound) {
      EXPECT_EQ(d.status, DetectionStatus::kLowContrast) << trial;
      continue;
    }
    ++measured;
    EXPECT_LT((d.center_px - truth->center_px).norm(), 0.1) << trial;
    EXPECT_LT(std::abs(d.radius_px - truth->radius_px), 0.1) << trial;
  }
  EXPECT_GE(measured, 6);
}

// Most of the outline over a cardboard box whose colour is nearly parallel to the ball's in
// RGB (little contrast once shading is taken out): still measured, to the noise, in at least
// three trials of four.
TEST(Detector, ABallOverANearlyMatchingBoxIsStillMeasured) {
  Scene s = MakeScene(false);
  const cv::Scalar cardboard(80, 125, 170);  // BGR
  Rng rng(58, 1);
  int measured = 0;
  const int trials = 16;
  for (int trial = 0; trial < trials; ++trial) {
    const Vec3 x(rng.Symmetric(0.05), 1.0 + rng.Uniform(0, 1.5), 0.1 + rng.Symmetric(0.05));
    const auto truth = PredictSphere(s.camera, x, kBallRadiusM);
    cv::Mat background = s.background.clone();
    const int cut =
        static_cast<int>(truth->center_px.x() + rng.Uniform(0.3, 0.7) * truth->radius_px);
    cv::rectangle(background, cv::Rect(0, 0, cut, 480), cardboard, cv::FILLED);
    Renderer renderer(s.camera, ImageView(background), RenderOptions{}, 2.0, 7);
    BallDetector detector(background, DetectorOptions{}, s.camera.intrinsics);
    const Detection d = detector.Detect(renderer.Render({x}, kBallRadiusM, kYellow, rng));
    if (d.status != DetectionStatus::kFound) continue;
    ++measured;
    EXPECT_LT((d.center_px - truth->center_px).norm(), 0.05) << trial;
    EXPECT_LT(std::abs(d.radius_px - truth->radius_px), 0.05) << trial;
  }
  EXPECT_GE(measured, trials * 3 / 4);
}

// Seen from above and against the light, the ball's lower half is shaded to the wall's grey
// (only its blue tells them apart). The circular Hough transform on its change mask then now
// and then answers with a circle 1-3 px high and too large, from which half the outline's rays
// start outside the ball; the outline is still placed, from the coverage's moments. (The paper
// scene's camera P1 of a three-camera plan lost frame 8 of one throw in three so; the ball,
// the wall and the pose here are that camera's.)
TEST(Detector, ABallWhoseShadedHalfMatchesTheWallIsStillPlaced) {
  Scene s;
  s.camera.intrinsics = Intrinsics::Ideal(SensorOptions{});
  s.camera.pose =
      CameraPose::FromYawPitch(Vec3(1.5, 3.5, 1.458), -156.8 * kPi / 180, -20.96 * kPi / 180);
  s.view = ImageView(cv::Mat(480, 752, CV_8UC3, cv::Scalar(126, 123, 123)));
  s.background = s.view.image;
  Renderer renderer(s.camera, s.view, RenderOptions{}, 2.0, 7);
  BallDetector detector(s.background, DetectorOptions{}, s.camera.intrinsics);
  Rng rng(61, 1);
  const int trials = 200;
  int found = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const Vec3 x(rng.Symmetric(0.0005), 1.4394 + rng.Symmetric(0.0005),
                 0.1156 + rng.Symmetric(0.0005));
    const auto truth = PredictSphere(s.camera, x, kBallRadiusM);
    const Detection d = detector.Detect(renderer.Render({x}, kBallRadiusM, kYellow, rng));
    if (d.status != DetectionStatus::kFound) {
      ADD_FAILURE() << trial << ": " << ToString(d.status) << " at r " << truth->radius_px;
      continue;
    }
    ++found;
    EXPECT_LT((d.center_px - truth->center_px).norm(), 0.05) << trial;
    EXPECT_LT(std::abs(d.radius_px - truth->radius_px), 0.05) << trial;
  }
  EXPECT_EQ(found, trials);
}

TEST(Detector, RefinedBeatsThePapersHoughOnAClutteredPlant) {
  const Scene s = MakeScene(true);
  DetectorOptions paper;
  paper.method = DetectorMethod::kPaper;
  for (double distance : {1.5, 3.0}) {
    const Errors refined = Measure(s, DetectorOptions{}, distance, 20);
    const Errors hough = Measure(s, paper, distance, 20);
    EXPECT_GE(refined.found, 14);
    EXPECT_LT(refined.center_rms, 0.5 * hough.center_rms) << distance;
    EXPECT_LT(refined.radius_rms, 0.5 * hough.radius_rms) << distance;
  }
}

TEST(Detector, ReportsNoBallTwoBallsAndABallAtTheBorder) {
  const Scene s = MakeScene(true);
  Renderer renderer(s.camera, s.view, RenderOptions{}, 2.0, 7);
  BallDetector detector(s.background, DetectorOptions{});
  Rng rng(52, 1);
  // Nothing but noise.
  const cv::Mat empty = renderer.Render({Vec3(0, -3, 0)}, kBallRadiusM, kYellow, rng);
  EXPECT_EQ(detector.Detect(empty).status, DetectionStatus::kNotFound);
  // Two balls: the second rendered over the first.
  const cv::Mat one = renderer.Render({Vec3(-0.2, 1.5, 0.1)}, kBallRadiusM, kYellow, rng);
  Renderer over(s.camera, ImageView(one), RenderOptions{}, 0.0, 8);
  const cv::Mat two = over.Render({Vec3(0.2, 1.5, 0.1)}, kBallRadiusM, kYellow, rng);
  const Detection both = detector.Detect(two);
  EXPECT_EQ(both.status, DetectionStatus::kAmbiguous);
  EXPECT_EQ(both.blobs, 2);
  // Half out of the frame on the right.
  const double x_edge = 2.0 * (376.0 / 1000.0);
  const Detection cut =
      detector.Detect(renderer.Render({Vec3(x_edge, 1.5, 0.1)}, kBallRadiusM, kYellow, rng));
  EXPECT_EQ(cut.status, DetectionStatus::kTouchesBorder);
}

// A random mask of `min_side` + [0, extra) pixels a side: a disc of radius r_lo..r_hi (with
// `rings`, a ring around a hole that holds a smaller disc), and a share up to max_flip of the
// pixels flipped.
struct MaskDraw {
  int min_side;
  double extra;
  double r_lo;
  double r_hi;
  double max_flip;
  bool rings;
};
cv::Mat SpeckledMask(Rng& rng, const MaskDraw& m) {
  const int rows = m.min_side + static_cast<int>(rng.Uniform(0, m.extra));
  const int cols = m.min_side + static_cast<int>(rng.Uniform(0, m.extra));
  cv::Mat mask(rows, cols, CV_8U);
  const double cx = rng.Uniform(0, cols);
  const double cy = rng.Uniform(0, rows);
  const double r = rng.Uniform(m.r_lo, m.r_hi);
  const double flip = rng.Uniform(0, m.max_flip);
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      const double d = std::hypot(x - cx, y - cy);
      const bool in = d < r && (!m.rings || d > 0.6 * r || d < 0.3 * r);
      mask.at<uchar>(y, x) = (in != (rng.Uniform(0, 1) < flip)) ? 255 : 0;
    }
  }
  return mask;
}

TEST(BinaryMedian, EqualsOpenCvsMedianBlurOnMasksAndTheirRegions) {
  Rng rng(91, 1);
  for (int trial = 0; trial < 40; ++trial) {
    // Blobs and speckle: a disc, plus a share of pixels flipped.
    const cv::Mat mask = SpeckledMask(rng, {8, 60, 2, 20, 0.4, false});
    const int rows = mask.rows;
    const int cols = mask.cols;
    const cv::Rect region(static_cast<int>(rng.Uniform(0, 4)), static_cast<int>(rng.Uniform(0, 4)),
                          cols - 4, rows - 4);
    for (int k : {1, 3, 5, 7}) {
      for (const cv::Mat& m : {mask, mask(region)}) {
        cv::Mat expected;
        cv::medianBlur(m, expected, k);
        EXPECT_EQ(cv::countNonZero(BinaryMedian(m, k) != expected), 0) << trial << " k " << k;
      }
    }
  }
  EXPECT_THROW(BinaryMedian(cv::Mat(5, 5, CV_8U), 4), Error);
}

TEST(Detector, RejectsFramesOfTheWrongSize) {
  const Scene s = MakeScene(false);
  BallDetector detector(s.background, DetectorOptions{});
  EXPECT_THROW(detector.Detect(cv::Mat(100, 100, CV_8UC3)), Error);
  DetectorOptions bad;
  bad.median_kernel_px = 4;
  EXPECT_THROW(BallDetector(s.background, bad), Error);
}

TEST(Renderer, CoverageIsExactlyTheOutlineArea) {
  Scene s = MakeScene(false);
  s.camera.pose = CameraPose::LookAt(Vec3(0, -0.5, 0.1), Vec3(0.4, 2, 0.3));
  RenderOptions flat;
  flat.ambient = 1.0;  // no shading: every covered sample has the ball's colour
  flat.supersampling = 8;
  Renderer renderer(s.camera, s.view, flat, 0.0, 1);
  Rng rng(53, 1);
  const Vec3 x(0.05, 1.0, 0.12);  // well off-axis: an ellipse
  const cv::Mat frame = renderer.Render({x}, kBallRadiusM, kYellow, rng);
  cv::Mat diff;
  cv::absdiff(frame, s.background, diff);
  const double green_contrast = kYellow[1] - 120.0;
  const double area = cv::sum(diff)[1] / green_contrast;
  const auto truth = PredictSphere(s.camera, x, kBallRadiusM);
  // Coverage is exact; what is left is 8-bit rounding of the edge pixels.
  EXPECT_NEAR(area, kPi * truth->radius_px * truth->radius_px, 1e-4 * area);
}

TEST(Renderer, MotionBlurSpreadsTheBallAlongItsPathAndKeepsItsArea) {
  const Scene s = MakeScene(false);
  RenderOptions flat;
  flat.ambient = 1.0;
  Renderer renderer(s.camera, s.view, flat, 0.0, 1);
  Rng rng(55, 1);
  std::vector<Vec3> path;
  for (int j = 0; j < 8; ++j) path.push_back(Vec3(-0.05 + 0.1 * j / 7.0, 1.5, 0.1));
  const cv::Mat frame = renderer.Render(path, kBallRadiusM, kYellow, rng);
  cv::Mat diff;
  cv::absdiff(frame, s.background, diff);
  cv::Mat green;
  cv::extractChannel(diff, green, 1);
  green.convertTo(green, CV_64F, 1.0 / (kYellow[1] - 120.0));
  const cv::Moments m = cv::moments(green);
  double expected_area = 0;
  Vec2 expected_centre = Vec2::Zero();
  for (const Vec3& p : path) {
    const auto o = PredictSphere(s.camera, p, kBallRadiusM);
    expected_area += kPi * o->radius_px * o->radius_px / static_cast<double>(path.size());
    expected_centre += o->center_px / static_cast<double>(path.size());
  }
  EXPECT_NEAR(m.m00, expected_area, 0.02 * expected_area);
  EXPECT_NEAR(m.m10 / m.m00, expected_centre.x(), 0.2);
  EXPECT_NEAR(m.m01 / m.m00, expected_centre.y(), 0.2);
  // Smeared: wider than one ball, as tall as one.
  EXPECT_GT(std::sqrt(m.mu20 / m.m00), 1.5 * std::sqrt(m.mu02 / m.m00));
}

TEST(Renderer, WithoutBallOrNoiseTheFrameIsTheBackground) {
  const Scene s = MakeScene(true);
  Renderer renderer(s.camera, s.view, RenderOptions{}, 0.0, 1);
  Rng rng(54, 1);
  const cv::Mat frame = renderer.Render({Vec3(0, -3, 0)}, kBallRadiusM, kYellow, rng);
  EXPECT_EQ(cv::norm(frame, s.background, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace throwcam

namespace throwcam {
namespace {

// Balls of other colours over the cluttered plant, and grey balls over a grey plant: measured
// to the noise where they stand out from what lies behind them, never a wrong measurement.
TEST(Detector, BallsOfAnyColourAreMeasuredWhereTheyStandOut) {
  struct Case {
    const char* what;
    std::array<int, 3> rgb;
    bool plant;                 // the cluttered plant, or a plain grey
    int grey;                   // that grey
    int at_least;               // of 20 trials measured
    double tolerance_px = 0.1;  // by colour contrast; by brightness alone the shading is estimated
  };
  // A white ball over the hall's grey walls differs from them in brightness about as much as
  // its own shading varies: there it is refused, over coloured clutter measured.
  const std::vector<Case> cases = {
      {"red", {200, 40, 40}, true, 0, 16},
      {"blue", {40, 60, 200}, true, 0, 16},
      {"white", {240, 240, 240}, true, 0, 4, 0.25},
      {"light grey over dark grey", {200, 200, 200}, false, 70, 18, 0.25},
      {"dark grey over grey", {50, 50, 50}, false, 120, 18, 0.25}};
  for (const Case& c : cases) {
    Scene s = MakeScene(c.plant);
    if (c.plant) {
      s.view = ClutteredView(s.camera, Vec3(0, 3.5, 0.1), c.rgb);
    } else {
      s.view = ImageView(cv::Mat(480, 752, CV_8UC3, cv::Scalar(c.grey, c.grey, c.grey)));
    }
    s.background = s.view.image;
    Renderer renderer(s.camera, s.view, RenderOptions{}, 2.0, 7);
    BallDetector detector(s.background, DetectorOptions{}, s.camera.intrinsics);
    Rng rng(61, 1);
    int measured = 0;
    for (int trial = 0; trial < 20; ++trial) {
      const Vec3 x(rng.Symmetric(0.3), 1.0 + rng.Uniform(0, 1.5), 0.1 + rng.Symmetric(0.15));
      const auto truth = PredictSphere(s.camera, x, kBallRadiusM);
      const Detection d = detector.Detect(renderer.Render({x}, kBallRadiusM, c.rgb, rng));
      if (d.status != DetectionStatus::kFound) continue;
      ++measured;
      EXPECT_LT((d.center_px - truth->center_px).norm(), c.tolerance_px) << c.what << " " << trial;
      EXPECT_LT(std::abs(d.radius_px - truth->radius_px), c.tolerance_px) << c.what << " " << trial;
    }
    EXPECT_GE(measured, c.at_least) << c.what;
  }
}

TEST(ConnectedBlobs, EqualsOpenCvsConnectedComponentsWithStats) {
  Rng rng(92, 1);
  for (int trial = 0; trial < 60; ++trial) {
    // Discs, rings (a blob around a hole that holds another) and speckle.
    const cv::Mat mask = SpeckledMask(rng, {1, 70, 1, 25, 0.5, true});
    const int rows = mask.rows;
    const int cols = mask.cols;
    const cv::Rect region(0, 0, std::max(1, cols - 3), std::max(1, rows - 2));
    for (const cv::Mat& m : {mask, mask(region)}) {
      cv::Mat labels;
      const std::vector<Blob> blobs = ConnectedBlobs(m, &labels);
      cv::Mat cv_labels;
      cv::Mat stats;
      cv::Mat centroids;
      const int n = cv::connectedComponentsWithStats(m, cv_labels, stats, centroids, 8, CV_32S);
      ASSERT_EQ(static_cast<int>(blobs.size()), n - 1) << trial;
      // The same partition of the pixels: each of OpenCV's components is one of ours.
      for (int i = 1; i < n; ++i) {
        const cv::Mat component = cv_labels == i;
        double lo = 0;
        double hi = 0;
        cv::minMaxLoc(labels, &lo, &hi, nullptr, nullptr, component);
        ASSERT_EQ(lo, hi) << trial << " component " << i;
        const Blob& b = blobs[static_cast<size_t>(lo) - 1];
        EXPECT_EQ(b.label, static_cast<int>(lo));
        EXPECT_EQ(b.area, stats.at<int>(i, cv::CC_STAT_AREA));
        EXPECT_EQ(
            b.box,
            cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                     stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT)));
        EXPECT_NEAR(b.centroid.x(), centroids.at<double>(i, 0), 1e-9);
        EXPECT_NEAR(b.centroid.y(), centroids.at<double>(i, 1), 1e-9);
      }
      EXPECT_EQ(cv::countNonZero(labels == 0), cv::countNonZero(m == 0));
    }
  }
  EXPECT_TRUE(ConnectedBlobs(cv::Mat(4, 4, CV_8U, cv::Scalar(0))).empty());
  EXPECT_THROW(ConnectedBlobs(cv::Mat(4, 4, CV_32F)), Error);
}

// A rolling shutter's row v sees the ball where it was at that row's time: row for row the
// frame equals global-shutter frames of the ball moved on by each row's time.
TEST(Renderer, ARollingShuttersRowsEachSeeTheBallAtTheirOwnTime) {
  const Scene s = MakeScene(false);
  RenderOptions flat;
  flat.ambient = 1.0;
  Renderer renderer(s.camera, s.view, flat, 0.0, 1);
  RowMotion rows;
  rows.readout_s = 0.01;
  rows.velocity_m_s = Vec3(6.0, 1.0, -3.0);
  rows.acceleration_m_s2 = Vec3(0, 0, -9.81);
  const Vec3 x(0.02, 1.2, 0.12);
  Rng rng(57, 1);
  const cv::Mat frame = renderer.Render({x}, kBallRadiusM, kYellow, rng, rows);
  int rows_with_ball = 0;
  for (int v = 0; v < frame.rows; ++v) {
    const double tau = RowTimeS(s.camera.intrinsics, rows.readout_s, v);
    const Vec3 at = x + rows.velocity_m_s * tau + 0.5 * tau * tau * rows.acceleration_m_s2;
    Rng global_rng(57, 1);
    const cv::Mat global = renderer.Render({at}, kBallRadiusM, kYellow, global_rng);
    cv::Mat diff;
    cv::absdiff(frame.row(v), global.row(v), diff);
    double max_diff = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &max_diff);
    ASSERT_LE(max_diff, 1.0) << "row " << v;
    cv::Mat ball;
    cv::absdiff(global.row(v), s.background.row(v), ball);
    if (cv::countNonZero(ball.reshape(1)) > 0) ++rows_with_ball;
  }
  EXPECT_GT(rows_with_ball, 20);
}

// Where a rolling shutter's row saw the ball that is at x at the frame's time: the fixed point
// at = x + v tau + a tau^2 / 2 with tau the row time of at's centre, after `steps` steps.
Vec3 WhereItsRowSawIt(const Camera& camera, const Vec3& x, const RowMotion& rows, int steps) {
  Vec3 at = x;
  for (int step = 0; step < steps; ++step) {
    const double tau = RowTimeS(camera.intrinsics, rows.readout_s,
                                PredictSphere(camera, at, kBallRadiusM)->center_px.y());
    at = x + rows.velocity_m_s * tau + 0.5 * tau * tau * rows.acceleration_m_s2;
  }
  return at;
}

// The detector finds a rolling shutter's ball where the ball's own row saw it: the centre that
// is the fixed point v = centre(x + v tau(v)), which the reconstruction corrects for, to the
// outline's first-order deformation (RollingShutterOutlineOffset). (A ball sheared sideways by
// more than a few per cent is reported occluded, never guessed: the detector fits circles.)
TEST(Detector, ARollingShuttersBallIsFoundWhereItsOwnRowSawIt) {
  const Scene s = MakeScene(false);
  Renderer renderer(s.camera, s.view, RenderOptions{}, 2.0, 7);
  BallDetector detector(s.background, DetectorOptions{});
  RowMotion rows;
  rows.readout_s = 0.01;
  rows.acceleration_m_s2 = Vec3(0, 0, -9.81);
  Rng rng(59, 1);
  for (const Vec3& velocity : {Vec3(0, 10, 0), Vec3(0, -10, 0), Vec3(0.5, 11, 1)}) {
    rows.velocity_m_s = velocity;
    for (int i = 0; i < 10; ++i) {
      const Vec3 x(rng.Symmetric(0.2), 0.8 + rng.Symmetric(0.3), 0.1 + rng.Symmetric(0.15));
      const Vec3 at = WhereItsRowSawIt(s.camera, x, rows, 6);
      const auto truth = PredictSphere(s.camera, at, kBallRadiusM);
      const Detection d = detector.Detect(renderer.Render({x}, kBallRadiusM, kYellow, rng, rows));
      ASSERT_EQ(d.status, DetectionStatus::kFound);
      EXPECT_LT((d.center_px - truth->center_px).norm(), 0.3);
      EXPECT_LT(std::abs(d.radius_px - truth->radius_px), 0.03 * truth->radius_px);
    }
  }
}

// The rolling shutter's first-order outline (RollingShutterOutlineOffset) is the detector's
// own change of the radius to a few per cent of it: noise-free balls moving up, down and away
// at 3-11 m/s, against the radius the ball's own row would see.
TEST(Detector, TheRollingShuttersOutlineIsTheFormulasToAFewPerCent) {
  const Scene s = MakeScene(false);
  Renderer renderer(s.camera, s.view, RenderOptions{}, 0.0, 7);
  BallDetector detector(s.background, DetectorOptions{});
  RowMotion rows;
  rows.readout_s = 0.01;
  Rng rng(59, 1);
  std::vector<double> share;
  for (const Vec3& velocity : {Vec3(0, 0, 3), Vec3(0, 0, -3), Vec3(0, 0, 6), Vec3(0, 0, -6),
                               Vec3(0, 10, 0), Vec3(0.5, 11, 1)}) {
    rows.velocity_m_s = velocity;
    for (int i = 0; i < 4; ++i) {
      const Vec3 x(rng.Symmetric(0.2), 0.8 + rng.Symmetric(0.3), 0.1 + rng.Symmetric(0.15));
      const Vec3 at = WhereItsRowSawIt(s.camera, x, rows, 8);
      const auto truth = PredictSphere(s.camera, at, kBallRadiusM);
      const MeasurementSensitivity sens =
          *SensitivityOf(s.camera, at, kBallRadiusM, velocity, RigVector::Zero());
      const Vec2 off = RollingShutterOutlineOffset(sens, rows.readout_s, velocity);
      const Detection d = detector.Detect(renderer.Render({x}, kBallRadiusM, kYellow, rng, rows));
      if (d.status != DetectionStatus::kFound) continue;  // sheared past a circle: occluded
      const double change = d.radius_px - truth->radius_px;
      ASSERT_GT(std::abs(off.y()), 0.05);
      EXPECT_GT(change * off.y(), 0.0) << "the same sign";
      share.push_back(std::abs(change - off.y()) / std::abs(off.y()));
    }
  }
  ASSERT_GE(share.size(), 18u);
  std::sort(share.begin(), share.end());
  EXPECT_LT(share[share.size() / 2], 0.07);
  EXPECT_LT(share.back(), 0.2);
}

// What the first-order outline leaves of the detector's circle is the model's random residual
// (RowShapeResidualPx) to within 0.8-1.25 in each of u, v and r, and the detector loses a
// ball sheared past a circle as often as RowShapeDetectProbability says: balls 0.4-2 m away
// moving every way at up to 12 m/s under a 10 ms readout, noise-free.
TEST(Detector, WhatTheRollingShuttersOutlineLeavesAndLosesIsTheModels) {
  const Scene s = MakeScene(false);
  Renderer renderer(s.camera, s.view, RenderOptions{}, 0.0, 7);
  BallDetector detector(s.background, DetectorOptions{});
  RowMotion rows;
  rows.readout_s = 0.01;
  Rng rng(61, 1);
  double expected_found = 0.0;
  int found = 0;
  int trials = 0;
  Vec3 measured2 = Vec3::Zero();
  Vec3 model2 = Vec3::Zero();
  int deformed = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double distance = rng.Uniform(0.4, 2.0);
    const Vec3 velocity =
        Vec3(rng.Normal(), rng.Normal(), rng.Normal()).normalized() * rng.Uniform(0, 12);
    const Vec3 x(rng.Symmetric(0.1) * distance, distance - 0.5,
                 0.1 + rng.Symmetric(0.08) * distance);
    rows.velocity_m_s = velocity;
    const Vec3 at = WhereItsRowSawIt(s.camera, x, rows, 8);
    const auto truth = PredictSphere(s.camera, at, kBallRadiusM);
    ASSERT_TRUE(truth.has_value());
    const MeasurementSensitivity sens =
        *SensitivityOf(s.camera, at, kBallRadiusM, velocity, RigVector::Zero());
    ++trials;
    expected_found += RowShapeDetectProbability(sens, rows.readout_s, velocity);
    const Detection d = detector.Detect(renderer.Render({x}, kBallRadiusM, kYellow, rng, rows));
    if (d.status != DetectionStatus::kFound) continue;
    ++found;
    const Vec3 sigma = RowShapeResidualPx(sens, rows.readout_s, velocity);
    if (sigma.norm() < 0.01) continue;  // the sampling's own, not the shutter's
    const Vec2 off = RollingShutterOutlineOffset(sens, rows.readout_s, velocity);
    const Vec3 e(d.center_px.x() - truth->center_px.x(),
                 d.center_px.y() - truth->center_px.y() - off.x(),
                 d.radius_px - truth->radius_px - off.y());
    measured2 += e.cwiseProduct(e);
    model2 += sigma.cwiseProduct(sigma);
    ++deformed;
  }
  ASSERT_GE(deformed, 80);
  for (int i = 0; i < 3; ++i) {
    const double ratio = std::sqrt(measured2[i] / model2[i]);
    EXPECT_GT(ratio, 0.8) << "coordinate " << i;
    EXPECT_LT(ratio, 1.25) << "coordinate " << i;
  }
  EXPECT_GT(found, 100);
  EXPECT_LT(found, trials - 40) << "some balls sheared past a circle";
  EXPECT_NEAR(found, expected_found, 0.08 * expected_found);
}

}  // namespace
}  // namespace throwcam

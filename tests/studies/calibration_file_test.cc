#include "studies/calibration_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "imaging/camera.h"
#include "studies/study_error.h"
#include "studies/study_loader.h"
#include "tests/app/cli_support.h"

namespace throwcam {
namespace {

// A calibration file as OpenCV's own calibration writes it.
std::string WrittenByOpenCv(int width, int height, const cv::Mat& k, const cv::Mat& d) {
  cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "image_width" << width << "image_height" << height << "camera_matrix" << k
     << "distortion_coefficients" << d;
  return fs.releaseAndGetString();
}

std::string CalibrationErrorOf(const std::string& text) {
  try {
    ParseCalibration(text, "calib.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "parsed";
  return "";
}

TEST(CalibrationFile, ReadsWhatOpenCvWrites) {
  const cv::Mat k = (cv::Mat_<double>(3, 3) << 1012.5, 0, 380.2, 0, 1010.1, 236.7, 0, 0, 1);
  const cv::Mat d = (cv::Mat_<double>(1, 5) << -0.21, 0.08, 0.001, -0.0005, -0.01);
  const Calibration c = ParseCalibration(WrittenByOpenCv(752, 480, k, d), "calib.yaml");
  EXPECT_EQ(c.format, CalibrationFormat::kOpenCv);
  const Intrinsics& in = c.intrinsics;
  EXPECT_EQ(in.width_px, 752);
  EXPECT_EQ(in.height_px, 480);
  EXPECT_DOUBLE_EQ(in.fx_px, 1012.5);
  EXPECT_DOUBLE_EQ(in.cy_px, 236.7);
  EXPECT_DOUBLE_EQ(in.distortion[0], -0.21);
  EXPECT_DOUBLE_EQ(in.distortion[4], -0.01);
}

TEST(CalibrationFile, NamesTheFileAndFieldAtFault) {
  const cv::Mat k = (cv::Mat_<double>(3, 3) << 1000, 0, 376, 0, 1000, 240, 0, 0, 1);
  const cv::Mat d5 = cv::Mat::zeros(1, 5, CV_64F);
  EXPECT_EQ(CalibrationErrorOf("not: [yaml"), "calib.yaml:1:1: not a calibration file (end of sequence flow not found)");
  std::string text = WrittenByOpenCv(752, 480, k, d5);
  EXPECT_EQ(CalibrationErrorOf(text.substr(0, text.find("camera_matrix"))),
            "calib.yaml: not a calibration file: no 'camera_matrix' (OpenCV, ROS camera_info), no "
            "'cameraMatrix' (OpenCV's interactive calibration) and no 'cam0' (Kalibr camchain)");
  EXPECT_EQ(CalibrationErrorOf(WrittenByOpenCv(752, 480, k, cv::Mat::zeros(1, 12, CV_64F))),
            "calib.yaml:9:26: 'distortion_coefficients' must hold 4, 5 or 8 values (k1 k2 p1 p2 "
            "[k3 [k4 k5 k6]]), got 12");
  const cv::Mat negative = (cv::Mat_<double>(3, 3) << -1000, 0, 376, 0, 1000, 240, 0, 0, 1);
  EXPECT_EQ(CalibrationErrorOf(WrittenByOpenCv(752, 480, negative, d5)),
            "calib.yaml:4:16: 'camera_matrix' focal lengths must be > 0");
  EXPECT_EQ(CalibrationErrorOf(WrittenByOpenCv(0, 480, k, d5)),
            "calib.yaml:2:14: 'image_width' must be in 1-100000");
}

TEST(CalibrationFile, MissingFileIsAnInputError) {
  EXPECT_THROW(LoadCalibration("/nonexistent/calib.yaml"), InputError);
}

// Found by fuzz/calibration_fuzz: `cols: ~` made OpenCV allocate gigabytes.
TEST(CalibrationFile, FuzzRegressionMatrixWithoutShape) {
  const std::string text =
      throwcam_cli::ReadSourceFile("tests/data/fuzz-regressions/calibration-cols-null.yaml");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(CalibrationErrorOf(text).substr(CalibrationErrorOf(text).find(": ")),
            ": 'distortion_coefficients' is not an OpenCV matrix (rows, cols, dt, data)");
  std::string wrong = text;
  wrong.replace(wrong.find("cols: ~"), 7, "cols: 4");
  EXPECT_EQ(CalibrationErrorOf(wrong).substr(CalibrationErrorOf(wrong).find(": ")),
            ": 'distortion_coefficients' is not an OpenCV matrix: rows and cols must be 1-16 and "
            "match the data");
}

// Found by fuzz/calibration_fuzz: a key written `:dt d` made OpenCV's parser throw
// std::length_error, which escaped as a crash.
TEST(CalibrationFile, FuzzRegressionMalformedKey) {
  const std::string text =
      throwcam_cli::ReadSourceFile("tests/data/fuzz-regressions/calibration-bad-key.yaml");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(CalibrationErrorOf(text).rfind("calib.yaml", 0), 0u);
}

// Found by fuzz/calibration_fuzz: OpenCV's own parser did not return on this input.
TEST(CalibrationFile, FuzzRegressionParserHang) {
  const std::string text =
      throwcam_cli::ReadSourceFile("tests/data/fuzz-regressions/calibration-parser-hang.yaml");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(CalibrationErrorOf(text).rfind("calib.yaml", 0), 0u);
}

// A camera with these intrinsics looking down +z from the origin.
Camera AtOrigin(const Intrinsics& in) {
  Camera c;
  c.intrinsics = in;
  return c;
}

// Points across the camera's field (within `max_deg` of the axis).
std::vector<cv::Point3d> FieldPoints(double max_deg) {
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 60; ++i) {
    const double theta = DegToRad(max_deg) * (i % 10) / 9.0, phi = 0.37 * i;
    points.push_back({std::sin(theta) * std::cos(phi) * 2.0, std::sin(theta) * std::sin(phi) * 2.0,
                      std::cos(theta) * 2.0});
  }
  return points;
}

// Every point projects where OpenCV (or cv::fisheye) projects it, to 1e-9 px.
void ExpectOpenCvPixels(const Intrinsics& in, double max_deg) {
  const cv::Mat k = (cv::Mat_<double>(3, 3) << in.fx_px, 0, in.cx_px, 0, in.fy_px, in.cy_px, 0, 0, 1);
  const std::vector<cv::Point3d> points = FieldPoints(max_deg);
  std::vector<cv::Point2d> pixels;
  if (in.model == LensModel::kEquidistant) {
    const cv::Mat d = (cv::Mat_<double>(1, 4) << in.distortion[0], in.distortion[1],
                       in.distortion[2], in.distortion[3]);
    cv::fisheye::projectPoints(points, pixels, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, d);
  } else {
    const cv::Mat d(1, 8, CV_64F, const_cast<double*>(in.distortion.data()));
    cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, d, pixels);
  }
  for (size_t i = 0; i < points.size(); ++i) {
    const PointProjection p = ProjectPoint(AtOrigin(in), Vec3(points[i].x, points[i].y, points[i].z));
    EXPECT_LT((p.pixel - Vec2(pixels[i].x, pixels[i].y)).norm(), 1e-9) << i;
  }
}

// ROS's camera_calibration writes this (camera_calibration_parsers, YAML): the layout of a
// real 800x600 camera's file.
std::string RosCameraInfo(const std::string& model, const std::string& d) {
  return "image_width: 800\nimage_height: 600\ncamera_name: narrow_stereo\ncamera_matrix:\n"
         "  rows: 3\n  cols: 3\n  data: [ 6.3544e+02, 0., 4.0312e+02, 0., 6.3691e+02, "
         "2.9634e+02, 0., 0., 1. ]\n"
         "distortion_model: " + model + "\ndistortion_coefficients:\n  rows: 1\n  cols: " +
         std::to_string(std::count(d.begin(), d.end(), ',') + 1) + "\n  data: [ " + d + " ]\n"
         "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]\n"
         "projection_matrix:\n  rows: 3\n  cols: 4\n  data: [ 5.6e+02, 0., 4.0e+02, 0., 0., 5.9e+02, "
         "2.9e+02, 0., 0., 0., 1., 0. ]\n";
}

TEST(CalibrationFile, ReadsRosCameraInfoAndProjectsAsOpenCv) {
  const Calibration plumb = ParseCalibration(
      RosCameraInfo("plumb_bob", "-0.3412, 0.1221, 0.0012, -0.0007, -0.0201"), "ros800.yml");
  EXPECT_EQ(plumb.format, CalibrationFormat::kRosCameraInfo);
  EXPECT_EQ(plumb.intrinsics.width_px, 800);
  EXPECT_EQ(plumb.intrinsics.fx_px, 635.44);
  EXPECT_EQ(plumb.intrinsics.cy_px, 296.34);
  EXPECT_EQ(plumb.intrinsics.model, LensModel::kRadialTangential);
  EXPECT_EQ(plumb.intrinsics.distortion[4], -0.0201);
  ExpectOpenCvPixels(plumb.intrinsics, 30);

  const Calibration rational = ParseCalibration(
      RosCameraInfo("rational_polynomial",
                    "-0.3412, 0.1221, 0.0012, -0.0007, -0.0201, 0.0123, 0.0456, -0.0089"),
      "ros800.yml");
  EXPECT_EQ(rational.intrinsics.distortion[7], -0.0089);
  ExpectOpenCvPixels(rational.intrinsics, 30);

  const Calibration fisheye = ParseCalibration(
      RosCameraInfo("equidistant", "-0.0134, 0.0021, -0.0007, 0.0001"), "ros800.yml");
  EXPECT_EQ(fisheye.intrinsics.model, LensModel::kEquidistant);
  ExpectOpenCvPixels(fisheye.intrinsics, 80);

  EXPECT_EQ(CalibrationErrorOf(RosCameraInfo("fov", "0.9")),
            "calib.yaml:8:19: 'distortion_model' fov is not one throwcam models (plumb_bob, "
            "rational_polynomial, equidistant)");
  EXPECT_EQ(CalibrationErrorOf(RosCameraInfo("rational_polynomial", "-0.34, 0.12, 0.001, -0.0007, -0.02")),
            "calib.yaml:10:3: 'distortion_coefficients' of rational_polynomial must hold 8 values "
            "(k1 k2 p1 p2 k3 k4 k5 k6), got 5 values");
}

// camera_info files as real repositories hold them: written before ROS had distortion_model
// (a Point Grey camera's, 800x600, as ROS's camera_calibration wrote it then), and ROS 2's
// without camera_name. camera_calibration_parsers reads the first as plumb_bob with a warning,
// and needs no camera_name.
const char* const kRosWithoutModel =
    "image_width: 800\n"
    "image_height: 600\n"
    "camera_name: 00b09d0100990bb6\n"
    "camera_matrix:\n"
    "  rows: 3\n"
    "  cols: 3\n"
    "  data: [538.63, 0, 457.698, 0, 539.723, 297.003, 0, 0, 1]\n"
    "distortion_coefficients:\n"
    "  rows: 1\n"
    "  cols: 5\n"
    "  data: [-0.30678, 0.0825017, 0.0028784, -0.00015829, 0]\n"
    "rectification_matrix:\n"
    "  rows: 3\n"
    "  cols: 3\n"
    "  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
    "projection_matrix:\n"
    "  rows: 3\n"
    "  cols: 4\n"
    "  data: [538.63, 0, 457.698, 0, 0, 539.723, 297.003, 0, 0, 0, 1, 0]\n";

TEST(CalibrationFile, ReadsRosCameraInfoAsRosReadsItWithoutModelOrName) {
  const Calibration old = ParseCalibration(kRosWithoutModel, "pg2_800x600_calib.yml");
  EXPECT_EQ(old.format, CalibrationFormat::kRosCameraInfo);
  EXPECT_EQ(old.intrinsics.model, LensModel::kRadialTangential);
  EXPECT_EQ(old.intrinsics.fx_px, 538.63);
  EXPECT_EQ(old.intrinsics.distortion[0], -0.30678);
  ExpectOpenCvPixels(old.intrinsics, 30);
  ASSERT_EQ(old.warnings.size(), 1u);
  EXPECT_EQ(old.warnings[0],
            "pg2_800x600_calib.yml: warning: Camera calibration file did not specify distortion "
            "model, assuming plumb bob");
  // Neither a model nor a name: still ROS's layout (its projection_matrix), still plumb_bob.
  std::string nameless = kRosWithoutModel;
  nameless.erase(nameless.find("camera_name:"), nameless.find("camera_matrix:") - nameless.find("camera_name:"));
  const Calibration bare = ParseCalibration(nameless, "bare.yaml");
  EXPECT_EQ(bare.format, CalibrationFormat::kRosCameraInfo);
  EXPECT_EQ(bare.intrinsics.distortion[1], 0.0825017);
  EXPECT_EQ(bare.warnings.size(), 1u);
  // With its model and without a name (ROS 2's camera_info_manager files): no warning.
  std::string ros2 = RosCameraInfo("plumb_bob", "-0.3412, 0.1221, 0.0012, -0.0007, -0.0201");
  ros2.erase(ros2.find("camera_name:"), ros2.find("camera_matrix:") - ros2.find("camera_name:"));
  const Calibration named = ParseCalibration(ros2, "ros2.yaml");
  EXPECT_EQ(named.intrinsics.distortion[4], -0.0201);
  EXPECT_TRUE(named.warnings.empty());
  // What ROS refuses stays refused: a model it does not know, coefficients that do not fit.
  std::string five_for_rational = kRosWithoutModel;
  five_for_rational.insert(five_for_rational.find("distortion_coefficients:"),
                           "distortion_model: rational_polynomial\n");
  EXPECT_EQ(CalibrationErrorOf(five_for_rational),
            "calib.yaml:10:3: 'distortion_coefficients' of rational_polynomial must hold 8 values "
            "(k1 k2 p1 p2 k3 k4 k5 k6), got 5 values");
  std::string eight_for_plumb = kRosWithoutModel;
  eight_for_plumb.replace(eight_for_plumb.find("cols: 5"), 7, "cols: 8");
  eight_for_plumb.replace(eight_for_plumb.find("-0.00015829, 0]"), 15, "-0.00015829, 0, 0, 0, 0]");
  EXPECT_NE(CalibrationErrorOf(eight_for_plumb).find("of plumb_bob must hold 5 values"),
            std::string::npos)
      << CalibrationErrorOf(eight_for_plumb);
}

// Kalibr's camchain.yaml as kalibr_calibrate_cameras writes it: a stereo pair, radtan and
// equidistant, the second with T_cn_cnm1 (a rotation of 0.8 degrees, written to 16 digits).
Mat3 ChainRotation() {
  return Eigen::AngleAxisd(DegToRad(0.8), Vec3(0.8, 0.02, -0.13).normalized()).toRotationMatrix();
}

std::string Camchain() {
  const Mat3 r = ChainRotation();
  const Vec3 t(-0.1100738623090093, 0.0003991202505493, -0.0008537671010616);
  std::string rows;
  char line[256];
  for (int i = 0; i < 3; ++i) {
    std::snprintf(line, sizeof(line), "  - [%.16f, %.16f, %.16f, %.16f]\n", r(i, 0), r(i, 1), r(i, 2), t[i]);
    rows += line;
  }
  return "cam0:\n"
         "  cam_overlaps: [1]\n"
         "  camera_model: pinhole\n"
         "  distortion_coeffs: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]\n"
         "  distortion_model: radtan\n"
         "  intrinsics: [458.654, 457.296, 367.215, 248.375]\n"
         "  resolution: [752, 480]\n"
         "  rostopic: /cam0/image_raw\n"
         "cam1:\n"
         "  T_cn_cnm1:\n" + rows +
         "  - [0.0, 0.0, 0.0, 1.0]\n"
         "  cam_overlaps: [0]\n"
         "  camera_model: pinhole\n"
         "  distortion_coeffs: [-0.0134, 0.0021, -0.0007, 0.0001]\n"
         "  distortion_model: equidistant\n"
         "  intrinsics: [457.587, 456.134, 379.999, 255.238]\n"
         "  resolution: [752, 480]\n"
         "  rostopic: /cam1/image_raw\n";
}
const std::string kCamchain = Camchain();

TEST(CalibrationFile, ReadsAKalibrCamchainByNameOrIndex) {
  const Calibration cam0 = ParseCalibration(kCamchain, "camchain.yaml", "cam0");
  EXPECT_EQ(cam0.format, CalibrationFormat::kKalibr);
  EXPECT_EQ(cam0.index, 0);
  EXPECT_EQ(cam0.intrinsics.fx_px, 458.654);
  EXPECT_EQ(cam0.intrinsics.cy_px, 248.375);
  EXPECT_EQ(cam0.intrinsics.distortion[3], 1.76187114e-05);
  EXPECT_EQ(cam0.intrinsics.distortion[4], 0.0);
  EXPECT_FALSE(cam0.rotation_from_previous.has_value());
  ExpectOpenCvPixels(cam0.intrinsics, 25);
  const Calibration cam1 = ParseCalibration(kCamchain, "camchain.yaml", "1");
  EXPECT_EQ(cam1.camera, "cam1");
  EXPECT_EQ(cam1.intrinsics.model, LensModel::kEquidistant);
  ExpectOpenCvPixels(cam1.intrinsics, 60);
  ASSERT_TRUE(cam1.rotation_from_previous.has_value());
  EXPECT_LT((*cam1.rotation_from_previous - ChainRotation()).norm(), 1e-15);
  EXPECT_EQ(cam1.translation_from_previous->x(), -0.1100738623090093);
  EXPECT_THROW(LoadKalibrChain("/nonexistent/camchain.yaml"), InputError);
}

TEST(CalibrationFile, ABadCamchainNamesItsLineAndField) {
  auto error = [](const std::string& text, const std::string& camera) {
    try {
      ParseCalibration(text, "camchain.yaml", camera);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("parsed");
  };
  EXPECT_EQ(error(kCamchain, ""),
            "camchain.yaml: the Kalibr camchain holds cam0, cam1: give the camera "
            "(calibration_camera)");
  EXPECT_EQ(error(kCamchain, "cam2"), "camchain.yaml: no camera 'cam2' in the Kalibr camchain (cam0, cam1)");
  std::string omni = kCamchain;
  omni.replace(omni.find("camera_model: pinhole"), 21, "camera_model: omni");
  EXPECT_EQ(error(omni, "cam0"),
            "camchain.yaml:3:17: 'cam0.camera_model' must be pinhole (omni, eucm and ds are not "
            "modelled)");
  std::string three = kCamchain;
  three.replace(three.find("[-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]"), 53, "[-0.28, 0.07, 0.0002]");
  EXPECT_EQ(error(three, "cam0"),
            "camchain.yaml:4:22: 'cam0.distortion_coeffs' of radtan must hold 4 values, got 3");
  std::string skew = kCamchain;
  skew.replace(skew.find("[0.0, 0.0, 0.0, 1.0]"), 20, "[0.0, 0.0, 1.0, 1.0]");
  EXPECT_EQ(error(skew, "cam1"), "camchain.yaml:14:5: 'cam1.T_cn_cnm1''s last row must be [0, 0, 0, 1]");
  EXPECT_EQ(error(std::string(kCamchain) + "imu0: {}\n", "cam0"),
            "camchain.yaml:22:1: a Kalibr camchain holds cam0, cam1, ...; found 'imu0'");
  EXPECT_EQ(error(RosCameraInfo("plumb_bob", "0, 0, 0, 0, 0"), "cam1"),
            "camchain.yaml: only a Kalibr camchain holds several cameras; this file holds one: "
            "give no calibration_camera");
}

}  // namespace
}  // namespace throwcam

namespace throwcam {
namespace {

// A stereo pair from a Kalibr chain: the left camera placed by the study, the right one by the
// chain's T_cn_cnm1 after it.
class ChainedStudy : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("throwcam-chain-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "camchain.yaml") << kCamchain;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Study(const std::string& right) const {
    std::string text = throwcam_cli::PaperSceneText();
    const std::string chain = (dir_ / "camchain.yaml").string();
    text = text.substr(0, text.find("cameras:")) +
           "cameras:\n  - name: left\n    position_m: [-0.2, -0.5, 0.1]\n"
           "    look_at_m: [0.0, 1.0, 0.0]\n    calibration_file: " + chain +
           "\n    calibration_camera: cam0\n  - name: right\n    calibration_file: " + chain +
           "\n" + right + text.substr(text.find("plant_file:"));
    return text;
  }
  std::string CalibrationErrorOf(const std::string& text) const {
    try {
      LoadStudyFromString(text, "chain.yaml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "loaded";
  }
  std::filesystem::path dir_;
};

TEST_F(ChainedStudy, TheSecondCameraSitsWhereTheChainPutsIt) {
  const LoadedStudy loaded = LoadStudyFromString(
      Study("    calibration_camera: cam1\n    pose_from: chain\n"), "chain.yaml");
  const std::vector<Camera> cameras = loaded.study.MakeCameras();
  ASSERT_EQ(cameras.size(), 2u);
  const Mat3 r10 = ChainRotation();
  const Vec3 t10(-0.1100738623090093, 0.0003991202505493, -0.0008537671010616);
  for (const Vec3& x : {Vec3(0, 1, 0), Vec3(0.3, 2.5, -0.2), Vec3(-1, 0.2, 0.8)}) {
    const Vec3 expected = r10 * cameras[0].pose.CamFromWorld(x) + t10;
    EXPECT_LT((cameras[1].pose.CamFromWorld(x) - expected).norm(), 1e-12);
  }
  EXPECT_EQ(cameras[1].intrinsics.model, LensModel::kEquidistant);
  // The resolved study gives the pose explicitly, and loads to the same camera.
  const std::string resolved = ResolvedStudyYaml(loaded.study);
  EXPECT_EQ(resolved.find("pose_from"), std::string::npos);
  const std::vector<Camera> again = LoadStudyFromString(resolved, "resolved.yaml").study.MakeCameras();
  EXPECT_LT((again[1].pose.rotation - cameras[1].pose.rotation).norm(), 1e-12);
  EXPECT_LT((again[1].pose.translation - cameras[1].pose.translation).norm(), 1e-12);
}

// A study's camera calibrated by a camera_info without distortion_model loads, with ROS's
// warning among the study's warnings, and is observed through its lens.
TEST_F(ChainedStudy, ACameraInfoWithoutItsModelLoadsWithRossWarning) {
  std::ofstream(dir_ / "pg2.yml") << kRosWithoutModel;
  std::string text = throwcam_cli::PaperSceneText();
  text = text.substr(0, text.find("cameras:")) +
         "cameras:\n  - name: old\n    position_m: [-0.2, -0.5, 0.1]\n"
         "    look_at_m: [0.0, 1.0, 0.0]\n    calibration_file: " + (dir_ / "pg2.yml").string() +
         "\n" + text.substr(text.find("plant_file:"));
  const LoadedStudy loaded = LoadStudyFromString(text, "ros.yaml");
  const Camera camera = loaded.study.MakeCameras()[0];
  EXPECT_EQ(camera.intrinsics.width_px, 800);
  EXPECT_EQ(camera.intrinsics.model, LensModel::kRadialTangential);
  EXPECT_EQ(camera.intrinsics.distortion[0], -0.30678);
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_EQ(loaded.warnings[0], (dir_ / "pg2.yml").string() +
                                    ": warning: Camera calibration file did not specify "
                                    "distortion model, assuming plumb bob");
}

TEST_F(ChainedStudy, AChainedCameraNeedsTheChainsFirstCameraAndNoPoseOfItsOwn) {
  EXPECT_NE(CalibrationErrorOf(Study("    calibration_camera: cam1\n    pose_from: chain\n    position_m: [0, 0, 0]\n"))
                .find("camera 'right' takes its pose from the chain (pose_from: chain): give no "
                      "position_m"),
            std::string::npos);
  std::string no_anchor = Study("    calibration_camera: cam1\n    pose_from: chain\n");
  no_anchor.replace(no_anchor.find("calibration_camera: cam0"), 24, "calibration_camera: cam1");
  EXPECT_NE(CalibrationErrorOf(no_anchor).find("no camera of the study takes its cam0"), std::string::npos)
      << CalibrationErrorOf(no_anchor);
  EXPECT_NE(CalibrationErrorOf(Study("    calibration_camera: cam0\n    pose_from: chain\n")).find("is the chain's cam0"),
            std::string::npos);
  EXPECT_NE(CalibrationErrorOf(Study("    calibration_camera: cam1\n")).find("camera 'right' needs position_m"),
            std::string::npos);
}

}  // namespace
}  // namespace throwcam

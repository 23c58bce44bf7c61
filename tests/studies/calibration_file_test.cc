#include "studies/calibration_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>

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

std::string ErrorOf(const std::string& text) {
  try {
    ParseOpenCvCalibration(text, "calib.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "parsed";
  return "";
}

TEST(CalibrationFile, ReadsWhatOpenCvWrites) {
  const cv::Mat k = (cv::Mat_<double>(3, 3) << 1012.5, 0, 380.2, 0, 1010.1, 236.7, 0, 0, 1);
  const cv::Mat d = (cv::Mat_<double>(1, 5) << -0.21, 0.08, 0.001, -0.0005, -0.01);
  const Intrinsics in = ParseOpenCvCalibration(WrittenByOpenCv(752, 480, k, d), "calib.yaml");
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
  EXPECT_EQ(ErrorOf("not: [yaml").rfind("calib.yaml: not an OpenCV calibration file", 0), 0u);
  std::string text = WrittenByOpenCv(752, 480, k, d5);
  EXPECT_EQ(ErrorOf(text.substr(0, text.find("camera_matrix"))),
            "calib.yaml: missing 'camera_matrix'");
  EXPECT_EQ(ErrorOf(WrittenByOpenCv(752, 480, k, cv::Mat::zeros(1, 8, CV_64F))),
            "calib.yaml: 'distortion_coefficients' must hold 4 or 5 values (k1 k2 p1 p2 [k3]), "
            "got 8");
  const cv::Mat negative = (cv::Mat_<double>(3, 3) << -1000, 0, 376, 0, 1000, 240, 0, 0, 1);
  EXPECT_EQ(ErrorOf(WrittenByOpenCv(752, 480, negative, d5)),
            "calib.yaml: 'camera_matrix' focal lengths must be > 0");
  EXPECT_EQ(ErrorOf(WrittenByOpenCv(0, 480, k, d5)),
            "calib.yaml: 'image_width' must be in 1-100000");
}

TEST(CalibrationFile, MissingFileIsAnInputError) {
  EXPECT_THROW(LoadOpenCvCalibration("/nonexistent/calib.yaml"), InputError);
}

// Found by fuzz/calibration_fuzz: `cols: ~` made OpenCV allocate gigabytes.
TEST(CalibrationFile, FuzzRegressionMatrixWithoutShape) {
  const std::string text =
      throwcam_cli::ReadSourceFile("tests/data/fuzz-regressions/calibration-cols-null.yaml");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(ErrorOf(text),
            "calib.yaml: 'distortion_coefficients' is not an OpenCV matrix (rows, cols, dt, "
            "data)");
  std::string wrong = text;
  wrong.replace(wrong.find("cols: ~"), 7, "cols: 4");
  EXPECT_EQ(ErrorOf(wrong),
            "calib.yaml: 'distortion_coefficients' is not an OpenCV matrix: rows and cols must be "
            "1-16 and match the data");
}

// Found by fuzz/calibration_fuzz: a key written `:dt d` made OpenCV's parser throw
// std::length_error, which escaped as a crash.
TEST(CalibrationFile, FuzzRegressionMalformedKey) {
  const std::string text =
      throwcam_cli::ReadSourceFile("tests/data/fuzz-regressions/calibration-bad-key.yaml");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(ErrorOf(text).rfind("calib.yaml: ", 0), 0u);
}

// Found by fuzz/calibration_fuzz: OpenCV's own parser did not return on this input.
TEST(CalibrationFile, FuzzRegressionParserHang) {
  const std::string text =
      throwcam_cli::ReadSourceFile("tests/data/fuzz-regressions/calibration-parser-hang.yaml");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(ErrorOf(text).rfind("calib.yaml: ", 0), 0u);
}

}  // namespace
}  // namespace throwcam

#include "studies/calibration_file.h"

#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>

#include "studies/study_error.h"

namespace throwcam {
namespace {

[[noreturn]] void Fail(const std::string& name, const std::string& message) {
  throw InputError(SourceLocation{name, 0, 0}, message);
}

cv::Mat ReadMatrix(const cv::FileStorage& fs, const std::string& name, const char* key) {
  const cv::FileNode node = fs[key];
  if (node.empty()) Fail(name, std::string("missing '") + key + "'");
  // Check the shape before OpenCV allocates it: a bad 'rows' or 'cols' (fuzzing found
  // `cols: ~`) would otherwise make it allocate gigabytes.
  const std::string bad = std::string("'") + key + "' is not an OpenCV matrix";
  if (!node.isMap() || !node["rows"].isInt() || !node["cols"].isInt() || !node["data"].isSeq() ||
      !node["dt"].isString()) {
    Fail(name, bad + " (rows, cols, dt, data)");
  }
  const int rows = static_cast<int>(node["rows"]), cols = static_cast<int>(node["cols"]);
  if (rows < 1 || rows > 16 || cols < 1 || cols > 16 ||
      node["data"].size() != static_cast<size_t>(rows) * static_cast<size_t>(cols)) {
    Fail(name, bad + ": rows and cols must be 1-16 and match the data");
  }
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception&) {
    Fail(name, std::string("'") + key + "' is not an OpenCV matrix");
  }
  if (m.empty()) Fail(name, std::string("'") + key + "' is not an OpenCV matrix");
  m.convertTo(m, CV_64F);
  for (int i = 0; i < static_cast<int>(m.total()); ++i) {
    if (!std::isfinite(m.at<double>(i))) Fail(name, std::string("'") + key + "' is not finite");
  }
  return m;
}

int ReadPositiveInt(const cv::FileStorage& fs, const std::string& name, const char* key) {
  const cv::FileNode node = fs[key];
  if (node.empty()) Fail(name, std::string("missing '") + key + "'");
  if (!node.isInt()) Fail(name, std::string("'") + key + "' must be an integer");
  const int v = static_cast<int>(node);
  if (v <= 0 || v > 100000) Fail(name, std::string("'") + key + "' must be in 1-100000");
  return v;
}

}  // namespace

Intrinsics ParseOpenCvCalibration(const std::string& text, const std::string& name) {
  cv::FileStorage fs;
  try {
    if (!fs.open(text,
                 cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML)) {
      Fail(name, "not an OpenCV calibration file");
    }
  } catch (const cv::Exception& e) {
    Fail(name, "not an OpenCV calibration file (" + e.err + ")");
  } catch (const std::exception&) {
    // OpenCV's parser lets std::length_error out of some malformed keys (found by fuzzing).
    Fail(name, "not an OpenCV calibration file");
  }
  try {
    Intrinsics in;
    in.width_px = ReadPositiveInt(fs, name, "image_width");
    in.height_px = ReadPositiveInt(fs, name, "image_height");
    const cv::Mat k = ReadMatrix(fs, name, "camera_matrix");
    if (k.rows != 3 || k.cols != 3) Fail(name, "'camera_matrix' must be 3x3");
    in.fx_px = k.at<double>(0, 0);
    in.fy_px = k.at<double>(1, 1);
    in.cx_px = k.at<double>(0, 2);
    in.cy_px = k.at<double>(1, 2);
    if (!(in.fx_px > 0 && in.fy_px > 0)) Fail(name, "'camera_matrix' focal lengths must be > 0");
    if (k.at<double>(0, 1) != 0.0 || k.at<double>(1, 0) != 0.0 || k.at<double>(2, 0) != 0.0 ||
        k.at<double>(2, 1) != 0.0 || k.at<double>(2, 2) != 1.0) {
      Fail(name, "'camera_matrix' must be [fx 0 cx; 0 fy cy; 0 0 1] (no skew)");
    }
    if (std::abs(in.cx_px) > 10.0 * in.width_px || std::abs(in.cy_px) > 10.0 * in.height_px) {
      Fail(name, "'camera_matrix' principal point lies far outside the image");
    }
    const cv::FileNode dist_node = fs["distortion_coefficients"];
    if (!dist_node.empty()) {
      const cv::Mat d = ReadMatrix(fs, name, "distortion_coefficients");
      const int n = static_cast<int>(d.total());
      if (n != 4 && n != 5) {
        Fail(name, "'distortion_coefficients' must hold 4 or 5 values (k1 k2 p1 p2 [k3]), got " +
                       std::to_string(n));
      }
      for (int i = 0; i < n; ++i) in.distortion[static_cast<size_t>(i)] = d.at<double>(i);
    }
    return in;
  } catch (const cv::Exception& e) {
    Fail(name, "cannot read the calibration (" + e.err + ")");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception&) {
    Fail(name, "cannot read the calibration");
  }
}

Intrinsics LoadOpenCvCalibration(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "cannot open the calibration file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseOpenCvCalibration(text.str(), path);
}

}  // namespace throwcam

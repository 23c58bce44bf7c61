#include "studies/calibration_file.h"

#include <cmath>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "studies/study_error.h"
#include "studies/text_file.h"

namespace throwcam {
namespace {

// The file is parsed with yaml-cpp, not cv::FileStorage: fuzzing found inputs on which
// OpenCV 4.6's parser allocates gigabytes, throws std::length_error or does not return. What
// OpenCV writes is YAML 1.0 with a "%YAML:1.0" first line, which yaml-cpp reads once that line
// is dropped; the "!!opencv-matrix" tags are kept as plain tags.

[[noreturn]] void Fail(const std::string& name, const std::string& message) {
  throw InputError(SourceLocation{name, 0, 0}, message);
}

bool IsInt(const YAML::Node& n) {
  if (!n || !n.IsScalar()) return false;
  try {
    (void)n.as<long long>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

std::vector<double> ReadMatrix(const YAML::Node& root, const std::string& name, const char* key,
                               int* rows_out, int* cols_out) {
  const YAML::Node node = root[key];
  if (!node) Fail(name, std::string("missing '") + key + "'");
  const std::string bad = std::string("'") + key + "' is not an OpenCV matrix";
  if (!node.IsMap() || !IsInt(node["rows"]) || !IsInt(node["cols"]) || !node["data"] ||
      !node["data"].IsSequence() || !node["dt"] || !node["dt"].IsScalar()) {
    Fail(name, bad + " (rows, cols, dt, data)");
  }
  const long long rows = node["rows"].as<long long>(), cols = node["cols"].as<long long>();
  const YAML::Node data = node["data"];
  if (rows < 1 || rows > 16 || cols < 1 || cols > 16 ||
      data.size() != static_cast<size_t>(rows * cols)) {
    Fail(name, bad + ": rows and cols must be 1-16 and match the data");
  }
  std::vector<double> m;
  for (size_t i = 0; i < data.size(); ++i) {
    double v = 0.0;
    try {
      v = data[i].as<double>();
    } catch (const YAML::Exception&) {
      Fail(name, bad + ": its data must be numbers");
    }
    if (!std::isfinite(v)) Fail(name, std::string("'") + key + "' is not finite");
    m.push_back(v);
  }
  *rows_out = static_cast<int>(rows);
  *cols_out = static_cast<int>(cols);
  return m;
}

int ReadPositiveInt(const YAML::Node& root, const std::string& name, const char* key) {
  const YAML::Node node = root[key];
  if (!node) Fail(name, std::string("missing '") + key + "'");
  if (!IsInt(node)) Fail(name, std::string("'") + key + "' must be an integer");
  const long long v = node.as<long long>();
  if (v <= 0 || v > 100000) Fail(name, std::string("'") + key + "' must be in 1-100000");
  return static_cast<int>(v);
}

}  // namespace

Intrinsics ParseOpenCvCalibration(const std::string& text, const std::string& name) {
  std::string yaml = text;
  if (yaml.rfind("%YAML", 0) == 0) {  // OpenCV's "%YAML:1.0" is not a YAML 1.2 directive
    const size_t eol = yaml.find('\n');
    yaml = eol == std::string::npos ? "" : yaml.substr(eol + 1);
  }
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    Fail(name, "not an OpenCV calibration file (" + e.msg + ")");
  }
  if (!root.IsMap()) Fail(name, "not an OpenCV calibration file (no map of fields)");
  try {
    Intrinsics in;
    in.width_px = ReadPositiveInt(root, name, "image_width");
    in.height_px = ReadPositiveInt(root, name, "image_height");
    int rows = 0, cols = 0;
    const std::vector<double> k = ReadMatrix(root, name, "camera_matrix", &rows, &cols);
    if (rows != 3 || cols != 3) Fail(name, "'camera_matrix' must be 3x3");
    in.fx_px = k[0];
    in.fy_px = k[4];
    in.cx_px = k[2];
    in.cy_px = k[5];
    if (!(in.fx_px > 0 && in.fy_px > 0)) Fail(name, "'camera_matrix' focal lengths must be > 0");
    if (k[1] != 0.0 || k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || k[8] != 1.0) {
      Fail(name, "'camera_matrix' must be [fx 0 cx; 0 fy cy; 0 0 1] (no skew)");
    }
    if (std::abs(in.cx_px) > 10.0 * in.width_px || std::abs(in.cy_px) > 10.0 * in.height_px) {
      Fail(name, "'camera_matrix' principal point lies far outside the image");
    }
    if (root["distortion_coefficients"]) {
      const std::vector<double> d =
          ReadMatrix(root, name, "distortion_coefficients", &rows, &cols);
      const int n = static_cast<int>(d.size());
      if (n != 4 && n != 5) {
        Fail(name, "'distortion_coefficients' must hold 4 or 5 values (k1 k2 p1 p2 [k3]), got " +
                       std::to_string(n));
      }
      for (int i = 0; i < n; ++i) in.distortion[static_cast<size_t>(i)] = d[static_cast<size_t>(i)];
    }
    return in;
  } catch (const YAML::Exception& e) {
    Fail(name, "cannot read the calibration (" + e.msg + ")");
  }
}

Intrinsics LoadOpenCvCalibration(const std::string& path) {
  return ParseOpenCvCalibration(ReadTextFile(path, "calibration file", 1u << 20), path);
}

}  // namespace throwcam

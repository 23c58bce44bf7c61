#include "studies/calibration_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "studies/study_error.h"
#include "studies/text_file.h"

namespace throwcam {
namespace {

// The files are parsed with yaml-cpp, not cv::FileStorage: fuzzing found inputs on which
// OpenCV 4.6's parser allocates gigabytes, throws std::length_error or does not return. What
// OpenCV writes is YAML 1.0 with a "%YAML:1.0" first line, which yaml-cpp reads once that line
// is dropped; the "!!opencv-matrix" tags are kept as plain tags.

SourceLocation At(const std::string& name, const YAML::Node& node) {
  if (!node.IsDefined()) return {name, 0, 0};
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return {name, 0, 0};
  return {name, mark.line + 1, mark.column + 1};
}

[[noreturn]] void Fail(const std::string& name, const YAML::Node& at, const std::string& message) {
  throw InputError(At(name, at), message);
}

std::string Quoted(const std::string& field) { return "'" + field + "'"; }

bool IsInt(const YAML::Node& n) {
  if (!n || !n.IsScalar()) return false;
  try {
    (void)n.as<long long>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

// A field that must be there.
YAML::Node Need(const std::string& name, const YAML::Node& map, const std::string& key,
                const std::string& path) {
  const YAML::Node node = map[key];
  if (!node) Fail(name, map, "missing " + Quoted(path));
  return node;
}

// A list of finite numbers, of one of the allowed lengths.
std::vector<double> Numbers(const std::string& name, const YAML::Node& node,
                            const std::string& field) {
  if (!node.IsSequence()) Fail(name, node, Quoted(field) + " must be a list of numbers");
  if (node.size() > 64) Fail(name, node, Quoted(field) + " holds too many values");
  std::vector<double> v;
  for (size_t i = 0; i < node.size(); ++i) {
    double x = 0.0;
    try {
      x = node[i].as<double>();
    } catch (const YAML::Exception&) {
      Fail(name, node[i], Quoted(field) + " must hold numbers");
    }
    if (!std::isfinite(x)) Fail(name, node[i], Quoted(field) + " is not finite");
    v.push_back(x);
  }
  return v;
}

int PositiveInt(const std::string& name, const YAML::Node& node, const std::string& field) {
  if (!IsInt(node)) Fail(name, node, Quoted(field) + " must be an integer");
  const long long v = node.as<long long>();
  if (v <= 0 || v > 100000) Fail(name, node, Quoted(field) + " must be in 1-100000");
  return static_cast<int>(v);
}

// An OpenCV matrix (rows, cols, dt, data) or ROS's (rows, cols, data).
std::vector<double> Matrix(const std::string& name, const YAML::Node& root, const std::string& key,
                           bool opencv, int* rows_out, int* cols_out) {
  const YAML::Node node = Need(name, root, key, key);
  const std::string kind = opencv ? " is not an OpenCV matrix" : " is not a matrix";
  if (!node.IsMap() || !IsInt(node["rows"]) || !IsInt(node["cols"]) || !node["data"] ||
      !node["data"].IsSequence() || (opencv && (!node["dt"] || !node["dt"].IsScalar()))) {
    Fail(name, node, Quoted(key) + kind + (opencv ? " (rows, cols, dt, data)" : " (rows, cols, data)"));
  }
  const long long rows = node["rows"].as<long long>(), cols = node["cols"].as<long long>();
  const YAML::Node data = node["data"];
  if (rows < 1 || rows > 16 || cols < 1 || cols > 16 ||
      data.size() != static_cast<size_t>(rows * cols)) {
    Fail(name, node, Quoted(key) + kind + ": rows and cols must be 1-16 and match the data");
  }
  *rows_out = static_cast<int>(rows);
  *cols_out = static_cast<int>(cols);
  return Numbers(name, data, key + ".data");
}

// fx, fy, cx, cy checked as every format needs them.
void SetCameraMatrix(Intrinsics& in, double fx, double fy, double cx, double cy,
                     const std::string& name, const YAML::Node& at, const std::string& field) {
  if (!(fx > 0 && fy > 0)) Fail(name, at, Quoted(field) + " focal lengths must be > 0");
  if (std::abs(cx) > 10.0 * in.width_px || std::abs(cy) > 10.0 * in.height_px) {
    Fail(name, at, Quoted(field) + " principal point lies far outside the image");
  }
  in.fx_px = fx;
  in.fy_px = fy;
  in.cx_px = cx;
  in.cy_px = cy;
}

void SetDistortion(Intrinsics& in, LensModel model, const std::vector<double>& d) {
  in.model = model;
  for (size_t i = 0; i < d.size() && i < in.distortion.size(); ++i) in.distortion[i] = d[i];
}

// OpenCV's and ROS's: image size, a 3x3 camera matrix without skew, a distortion vector.
Intrinsics ReadMatrices(const std::string& name, const YAML::Node& root, bool opencv) {
  Intrinsics in;
  in.width_px = PositiveInt(name, Need(name, root, "image_width", "image_width"), "image_width");
  in.height_px = PositiveInt(name, Need(name, root, "image_height", "image_height"), "image_height");
  int rows = 0, cols = 0;
  const std::vector<double> k = Matrix(name, root, "camera_matrix", opencv, &rows, &cols);
  if (rows != 3 || cols != 3) Fail(name, root["camera_matrix"], "'camera_matrix' must be 3x3");
  if (k[1] != 0.0 || k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || k[8] != 1.0) {
    Fail(name, root["camera_matrix"], "'camera_matrix' must be [fx 0 cx; 0 fy cy; 0 0 1] (no skew)");
  }
  SetCameraMatrix(in, k[0], k[4], k[2], k[5], name, root["camera_matrix"], "camera_matrix");
  return in;
}

// OpenCV's stdDeviationsIntrinsics as the interactive calibration writes them:
// cameraMatrix_std_dev (fx, fy, cx, cy) and dist_coeffs_std_dev (k1, k2, p1, p2, k3).
std::optional<ReportedIntrinsicSigma> ReadOpenCvSigma(const std::string& name,
                                                      const YAML::Node& root) {
  if (!root["cameraMatrix_std_dev"]) return std::nullopt;
  int rows = 0, cols = 0;
  const std::vector<double> k = Matrix(name, root, "cameraMatrix_std_dev", true, &rows, &cols);
  if (k.size() != 4) Fail(name, root["cameraMatrix_std_dev"], "'cameraMatrix_std_dev' must hold 4 values (fx fy cx cy)");
  for (double v : k) {
    if (v < 0) Fail(name, root["cameraMatrix_std_dev"], "'cameraMatrix_std_dev' must not be negative");
  }
  ReportedIntrinsicSigma s;
  s.focal_px = Vec2(k[0], k[1]);
  s.principal_point_px = Vec2(k[2], k[3]);
  if (root["dist_coeffs_std_dev"]) {
    const std::vector<double> d = Matrix(name, root, "dist_coeffs_std_dev", true, &rows, &cols);
    if (d.size() > 8) Fail(name, root["dist_coeffs_std_dev"], "'dist_coeffs_std_dev' holds more than 8 values");
    for (double v : d) {
      if (v < 0) Fail(name, root["dist_coeffs_std_dev"], "'dist_coeffs_std_dev' must not be negative");
    }
    s.distortion = d;
  }
  return s;
}

Calibration ReadOpenCv(const std::string& name, const YAML::Node& root) {
  Calibration c;
  c.format = CalibrationFormat::kOpenCv;
  c.intrinsics = ReadMatrices(name, root, true);
  if (root["distortion_coefficients"]) {
    int rows = 0, cols = 0;
    const std::vector<double> d = Matrix(name, root, "distortion_coefficients", true, &rows, &cols);
    if (d.size() != 4 && d.size() != 5 && d.size() != 8) {
      Fail(name, root["distortion_coefficients"],
           "'distortion_coefficients' must hold 4, 5 or 8 values (k1 k2 p1 p2 [k3 [k4 k5 k6]]), "
           "got " + std::to_string(d.size()));
    }
    SetDistortion(c.intrinsics, LensModel::kRadialTangential, d);
  }
  c.sigma = ReadOpenCvSigma(name, root);
  return c;
}

// opencv_interactive-calibration's file: cameraResolution, cameraMatrix, dist_coeffs.
Calibration ReadOpenCvInteractive(const std::string& name, const YAML::Node& root) {
  Calibration c;
  c.format = CalibrationFormat::kOpenCv;
  const YAML::Node res = Need(name, root, "cameraResolution", "cameraResolution");
  const std::vector<double> wh = Numbers(name, res, "cameraResolution");
  if (wh.size() != 2) Fail(name, res, "'cameraResolution' must be [width, height]");
  c.intrinsics.width_px = PositiveInt(name, res[0], "cameraResolution");
  c.intrinsics.height_px = PositiveInt(name, res[1], "cameraResolution");
  int rows = 0, cols = 0;
  const std::vector<double> k = Matrix(name, root, "cameraMatrix", true, &rows, &cols);
  if (rows != 3 || cols != 3) Fail(name, root["cameraMatrix"], "'cameraMatrix' must be 3x3");
  if (k[1] != 0.0 || k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || k[8] != 1.0) {
    Fail(name, root["cameraMatrix"], "'cameraMatrix' must be [fx 0 cx; 0 fy cy; 0 0 1] (no skew)");
  }
  SetCameraMatrix(c.intrinsics, k[0], k[4], k[2], k[5], name, root["cameraMatrix"], "cameraMatrix");
  if (root["dist_coeffs"]) {
    const std::vector<double> d = Matrix(name, root, "dist_coeffs", true, &rows, &cols);
    if (d.size() != 4 && d.size() != 5 && d.size() != 8) {
      Fail(name, root["dist_coeffs"], "'dist_coeffs' must hold 4, 5 or 8 values, got " +
                                          std::to_string(d.size()));
    }
    SetDistortion(c.intrinsics, LensModel::kRadialTangential, d);
  }
  c.sigma = ReadOpenCvSigma(name, root);
  return c;
}

// ROS's camera_info (camera_calibration_parsers' YAML).
Calibration ReadRos(const std::string& name, const YAML::Node& root) {
  Calibration c;
  c.format = CalibrationFormat::kRosCameraInfo;
  c.intrinsics = ReadMatrices(name, root, false);
  // camera_calibration_parsers reads a file without a distortion model as plumb_bob, for files
  // older than the field, with a warning; throwcam reads it so and warns with ROS's words.
  const YAML::Node model_node = root["distortion_model"];
  std::string model = "plumb_bob";
  if (model_node) {
    if (!model_node.IsScalar()) Fail(name, model_node, "'distortion_model' must be a name");
    model = model_node.Scalar();
  } else {
    c.warnings.push_back(name +
                         ": warning: Camera calibration file did not specify distortion model, "
                         "assuming plumb bob");
  }
  int rows = 0, cols = 0;
  const std::vector<double> d = Matrix(name, root, "distortion_coefficients", false, &rows, &cols);
  const YAML::Node at = root["distortion_coefficients"];
  auto need = [&](std::initializer_list<size_t> sizes, const char* names) {
    for (size_t n : sizes) {
      if (d.size() == n) return;
    }
    Fail(name, at, "'distortion_coefficients' of " + model + " must hold " + names + ", got " +
                       std::to_string(d.size()) + " values");
  };
  if (model == "plumb_bob") {
    need({4, 5}, "5 values (k1 k2 p1 p2 k3)");
    SetDistortion(c.intrinsics, LensModel::kRadialTangential, d);
  } else if (model == "rational_polynomial") {
    need({8}, "8 values (k1 k2 p1 p2 k3 k4 k5 k6)");
    SetDistortion(c.intrinsics, LensModel::kRadialTangential, d);
  } else if (model == "equidistant") {
    need({4}, "4 values (k1 k2 k3 k4)");
    SetDistortion(c.intrinsics, LensModel::kEquidistant, d);
  } else {
    Fail(name, model_node, "'distortion_model' " + model +
                               " is not one throwcam models (plumb_bob, rational_polynomial, "
                               "equidistant)");
  }
  for (const char* key : {"rectification_matrix", "projection_matrix"}) {
    if (root[key]) (void)Matrix(name, root, key, false, &rows, &cols);  // well-formed if given
  }
  return c;
}

// One camera of a Kalibr chain.
Calibration ReadKalibrCamera(const std::string& name, const YAML::Node& node,
                             const std::string& camera, int index) {
  Calibration c;
  c.format = CalibrationFormat::kKalibr;
  c.camera = camera;
  c.index = index;
  if (!node.IsMap()) Fail(name, node, Quoted(camera) + " must be a map of fields");
  const std::string p = camera + ".";
  const YAML::Node model = Need(name, node, "camera_model", p + "camera_model");
  if (!model.IsScalar() || model.Scalar() != "pinhole") {
    Fail(name, model, Quoted(p + "camera_model") + " must be pinhole (omni, eucm and ds are not modelled)");
  }
  const std::vector<double> res = Numbers(name, Need(name, node, "resolution", p + "resolution"), p + "resolution");
  if (res.size() != 2) Fail(name, node["resolution"], Quoted(p + "resolution") + " must be [width, height]");
  c.intrinsics.width_px = PositiveInt(name, node["resolution"][0], p + "resolution");
  c.intrinsics.height_px = PositiveInt(name, node["resolution"][1], p + "resolution");
  const YAML::Node k_node = Need(name, node, "intrinsics", p + "intrinsics");
  const std::vector<double> k = Numbers(name, k_node, p + "intrinsics");
  if (k.size() != 4) Fail(name, k_node, Quoted(p + "intrinsics") + " must be [fu, fv, pu, pv]");
  SetCameraMatrix(c.intrinsics, k[0], k[1], k[2], k[3], name, k_node, p + "intrinsics");
  const YAML::Node d_model = Need(name, node, "distortion_model", p + "distortion_model");
  const std::string dm = d_model.IsScalar() ? d_model.Scalar() : "";
  const YAML::Node d_node = node["distortion_coeffs"];
  const std::vector<double> d =
      d_node ? Numbers(name, d_node, p + "distortion_coeffs") : std::vector<double>{};
  if (dm == "radtan" || dm == "equidistant") {
    if (d.size() != 4) {
      Fail(name, d_node ? d_node : node, Quoted(p + "distortion_coeffs") + " of " + dm +
                                             " must hold 4 values, got " + std::to_string(d.size()));
    }
    SetDistortion(c.intrinsics, dm == "radtan" ? LensModel::kRadialTangential : LensModel::kEquidistant, d);
  } else if (dm != "none") {
    Fail(name, d_model, Quoted(p + "distortion_model") + " must be radtan, equidistant or none");
  }
  if (const YAML::Node t = node["T_cn_cnm1"]) {
    const std::string field = p + "T_cn_cnm1";
    if (!t.IsSequence() || t.size() != 4) Fail(name, t, Quoted(field) + " must be 4 rows of 4 numbers");
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r) {
      const std::vector<double> row = Numbers(name, t[static_cast<size_t>(r)], field);
      if (row.size() != 4) Fail(name, t[static_cast<size_t>(r)], Quoted(field) + " must be 4 rows of 4 numbers");
      for (int col = 0; col < 4; ++col) m(r, col) = row[static_cast<size_t>(col)];
    }
    const Mat3 rot = m.topLeftCorner<3, 3>();
    if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) {
      Fail(name, t[3], Quoted(field) + "'s last row must be [0, 0, 0, 1]");
    }
    if ((rot * rot.transpose() - Mat3::Identity()).norm() > 1e-6 || rot.determinant() < 0) {
      Fail(name, t, Quoted(field) + " is not a rotation and a translation");
    }
    c.rotation_from_previous = rot;
    c.translation_from_previous = m.topRightCorner<3, 1>();
  }
  return c;
}

std::vector<Calibration> ReadKalibr(const std::string& name, const YAML::Node& root) {
  std::map<int, std::pair<std::string, YAML::Node>> cameras;
  for (const auto& entry : root) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    int n = -1;
    if (key.size() > 3 && key.rfind("cam", 0) == 0 &&
        key.find_first_not_of("0123456789", 3) == std::string::npos && key.size() < 8) {
      n = std::stoi(key.substr(3));
    }
    if (n < 0) Fail(name, entry.first, "a Kalibr camchain holds cam0, cam1, ...; found " + Quoted(key));
    cameras[n] = {key, entry.second};
  }
  std::vector<Calibration> chain;
  for (const auto& [n, entry] : cameras) {
    if (n != static_cast<int>(chain.size())) {
      Fail(name, entry.second, "the chain's cameras must be cam0, cam1, ... without a gap: no cam" +
                                   std::to_string(chain.size()));
    }
    chain.push_back(ReadKalibrCamera(name, entry.second, entry.first, n));
  }
  return chain;
}

YAML::Node Parse(const std::string& text, const std::string& name) {
  std::string yaml = text;
  if (yaml.rfind("%YAML", 0) == 0) {  // OpenCV's "%YAML:1.0" is not a YAML 1.2 directive
    const size_t eol = yaml.find('\n');
    yaml = eol == std::string::npos ? "" : yaml.substr(eol + 1);
  }
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw InputError({name, e.mark.line + 1, e.mark.column + 1},
                     "not a calibration file (" + e.msg + ")");
  } catch (const YAML::Exception& e) {
    throw InputError({name, 0, 0}, "not a calibration file (" + e.msg + ")");
  }
  if (!root.IsMap()) {
    throw InputError({name, 0, 0}, "not a calibration file (no map of fields)");
  }
  return root;
}

bool IsKalibr(const YAML::Node& root) { return root["cam0"].IsDefined(); }
bool IsRos(const YAML::Node& root) {
  return root["distortion_model"].IsDefined() || root["camera_name"].IsDefined() ||
         root["projection_matrix"].IsDefined();
}

}  // namespace

const char* ToString(CalibrationFormat format) {
  switch (format) {
    case CalibrationFormat::kOpenCv: return "OpenCV";
    case CalibrationFormat::kRosCameraInfo: return "ROS camera_info";
    case CalibrationFormat::kKalibr: return "Kalibr camchain";
  }
  return "?";
}

Calibration ParseCalibration(const std::string& text, const std::string& name,
                             const std::string& camera) {
  const YAML::Node root = Parse(text, name);
  try {
    if (IsKalibr(root)) return ChainCamera(ReadKalibr(name, root), camera, name);
    if (!camera.empty()) {
      throw InputError({name, 0, 0}, "only a Kalibr camchain holds several cameras; this file "
                                     "holds one: give no calibration_camera");
    }
    if (IsRos(root)) return ReadRos(name, root);
    if (root["cameraMatrix"]) return ReadOpenCvInteractive(name, root);
    if (!root["camera_matrix"]) {
      throw InputError({name, 0, 0},
                       "not a calibration file: no 'camera_matrix' (OpenCV, ROS camera_info), "
                       "no 'cameraMatrix' (OpenCV's interactive calibration) and no 'cam0' "
                       "(Kalibr camchain)");
    }
    return ReadOpenCv(name, root);
  } catch (const YAML::Exception& e) {
    throw InputError({name, 0, 0}, "cannot read the calibration (" + e.msg + ")");
  }
}

const Calibration& ChainCamera(const std::vector<Calibration>& chain, const std::string& camera,
                               const std::string& name) {
  std::string names;
  for (const Calibration& c : chain) names += (names.empty() ? "" : ", ") + c.camera;
  if (camera.empty()) {
    if (chain.size() == 1) return chain.front();
    throw InputError({name, 0, 0}, "the Kalibr camchain holds " + names +
                                       ": give the camera (calibration_camera)");
  }
  for (const Calibration& c : chain) {
    if (c.camera == camera || std::to_string(c.index) == camera) return c;
  }
  throw InputError({name, 0, 0},
                   "no camera " + Quoted(camera) + " in the Kalibr camchain (" + names + ")");
}

namespace {

// "[ a b c ] +- [ d e f ]" after `key:` on a line: the values after "+-".
std::optional<std::vector<double>> PlusMinus(const std::string& line, const std::string& key) {
  const size_t at = line.find(key + ":");
  if (at == std::string::npos) return std::nullopt;
  const size_t pm = line.find("+-", at);
  if (pm == std::string::npos) return std::nullopt;
  const size_t open = line.find('[', pm), close = line.find(']', pm);
  if (open == std::string::npos || close == std::string::npos || close < open) return std::nullopt;
  std::istringstream in(line.substr(open + 1, close - open - 1));
  std::vector<double> out;
  double v = 0;
  while (in >> v) {
    if (!std::isfinite(v) || v < 0 || out.size() >= 8) return std::nullopt;
    out.push_back(v);
  }
  return out;
}

// Kalibr's results-cam-<stamp>.txt beside camchain-<stamp>.yaml: each camera's "projection
// [fu fv pu pv] +- [...]" and "distortion [...] +- [...]" in its "camN (topic):" block.
void ReadKalibrResults(const std::string& camchain, std::vector<Calibration>& chain) {
  const std::filesystem::path path(camchain);
  const std::string file = path.filename().string();
  if (file.rfind("camchain", 0) != 0) return;
  const std::filesystem::path results =
      path.parent_path() / ("results-cam" + path.stem().string().substr(8) + ".txt");
  if (!std::filesystem::is_regular_file(results)) return;
  std::istringstream text(ReadTextFile(results.string(), "Kalibr results", 1u << 20));
  std::string line;
  int camera = -1;
  int number = 0;
  while (std::getline(text, line)) {
    ++number;
    const size_t first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line.compare(first, 3, "cam") == 0) {
      const size_t digits = line.find_first_not_of("0123456789", first + 3);
      if (digits != first + 3 && digits != std::string::npos &&
          (line[digits] == ' ' || line[digits] == ':')) {
        camera = std::stoi(line.substr(first + 3, digits - first - 3));
        continue;
      }
    }
    if (camera < 0 || camera >= static_cast<int>(chain.size())) continue;
    Calibration& c = chain[static_cast<size_t>(camera)];
    if (const auto p = PlusMinus(line, "projection")) {
      if (p->size() != 4) {
        throw InputError({results.string(), number, 1},
                         "'projection' +- must give 4 sigmas (fu fv pu pv)");
      }
      if (!c.sigma) c.sigma = ReportedIntrinsicSigma{};
      c.sigma->focal_px = Vec2((*p)[0], (*p)[1]);
      c.sigma->principal_point_px = Vec2((*p)[2], (*p)[3]);
    } else if (const auto d = PlusMinus(line, "distortion")) {
      if (!c.sigma) c.sigma = ReportedIntrinsicSigma{};
      c.sigma->distortion = *d;
    }
  }
}

}  // namespace

Calibration LoadCalibration(const std::string& path, const std::string& camera) {
  const std::string text = ReadTextFile(path, "calibration file", 1u << 20);
  if (IsKalibr(Parse(text, path))) {
    std::vector<Calibration> chain = LoadKalibrChain(path);
    return ChainCamera(chain, camera, path);
  }
  return ParseCalibration(text, path, camera);
}

std::vector<Calibration> LoadKalibrChain(const std::string& path) {
  const YAML::Node root = Parse(ReadTextFile(path, "calibration file", 1u << 20), path);
  if (!IsKalibr(root)) throw InputError({path, 0, 0}, "not a Kalibr camchain (no 'cam0')");
  std::vector<Calibration> chain;
  try {
    chain = ReadKalibr(path, root);
  } catch (const YAML::Exception& e) {
    throw InputError({path, 0, 0}, "cannot read the calibration (" + e.msg + ")");
  }
  ReadKalibrResults(path, chain);
  return chain;
}

}  // namespace throwcam

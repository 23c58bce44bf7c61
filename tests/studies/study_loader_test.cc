#include "studies/study_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "studies/study_work.h"
#include "tests/app/cli_support.h"

namespace throwcam {
namespace {

std::string PaperSceneText() { return throwcam_cli::PaperSceneText(); }

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The error of loading `text`; fails the test if it loads.
std::string StudyErrorOf(const std::string& text) {
  try {
    LoadStudyFromString(text, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "loaded without error";
  return "";
}

TEST(StudyLoader, AcceptsThePaperSceneAsWritten) {
  const LoadedStudy loaded = LoadStudyFromString(PaperSceneText(), "scene.yaml");
  const Study& s = loaded.study;
  EXPECT_EQ(s.name, "paper-scene");
  EXPECT_EQ(s.seed, 42);
  EXPECT_DOUBLE_EQ(s.object.radius_m, 0.0322);
  EXPECT_DOUBLE_EQ(s.object.mass_kg, 0.056);
  EXPECT_EQ(s.object.color_rgb[1], 222);
  EXPECT_DOUBLE_EQ(s.launch.nominal.speed_m_s, 11.0);
  EXPECT_DOUBLE_EQ(s.launch.jitter.azimuth_deg, 0.001);
  EXPECT_EQ(s.launch.throws, 50);
  EXPECT_EQ(s.capture.frames, 17);
  EXPECT_EQ(s.sensor.resolution_px[0], 752);
  ASSERT_EQ(s.cameras.size(), 4u);
  EXPECT_EQ(s.cameras[2].name, "C3");
  EXPECT_DOUBLE_EQ(s.cameras[2].position_m.y(), 2.9);
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
}

TEST(StudyLoader, ResolvedStudyReadsBackToTheSameStudy) {
  const LoadedStudy loaded = LoadStudyFromString(PaperSceneText(), "scene.yaml");
  const std::string resolved = ResolvedStudyYaml(loaded.study);
  const LoadedStudy again = LoadStudyFromString(resolved, "resolved.yaml");
  EXPECT_EQ(ResolvedStudyYaml(again.study), resolved);
  EXPECT_NE(resolved.find("radius_m: 0.0322"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("drag_coefficient: 0.0"), std::string::npos);  // jitter default
}

TEST(StudyLoader, FillsDefaultsForOptionalSections) {
  const std::string text = Replace(PaperSceneText(),
                                   "environment:\n  gravity_m_s2: 9.81\n"
                                   "  air_density_kg_m3: 1.204\n",
                                   "");
  const LoadedStudy loaded = LoadStudyFromString(text, "scene.yaml");
  EXPECT_DOUBLE_EQ(loaded.study.environment.gravity_m_s2, 9.81);
}

// A fisheye's off-axis rows: one factor per angle, angles increasing; errors at their line.
TEST(StudyLoader, OffAxisRowsMustPairUpAndIncrease) {
  const std::string base = PaperSceneText() + "\nimaging:\n  noise_model:\n";
  const auto lines = std::count(base.begin(), base.end(), '\n');
  const std::string short_factors =
      StudyErrorOf(base + "    off_axis_deg: [45, 55]\n    off_axis_factor: [1.0]\n");
  EXPECT_EQ(short_factors.rfind("bad.yaml:" + std::to_string(lines + 2) + ":", 0), 0u)
      << short_factors;
  EXPECT_NE(short_factors.find("'imaging.noise_model.off_axis_factor' must have one row per "
                               "off_axis_deg (2), got 1"),
            std::string::npos)
      << short_factors;
  const std::string decreasing =
      StudyErrorOf(base + "    off_axis_deg: [55, 45]\n    off_axis_factor: [1.0, 2.0]\n");
  EXPECT_NE(decreasing.find("'imaging.noise_model.off_axis_deg' must increase"), std::string::npos)
      << decreasing;
  const LoadedStudy fine = LoadStudyFromString(
      base + "    off_axis_deg: [45, 55]\n    off_axis_factor: [1.0, 2.0]\n    max_off_axis_deg: 60\n",
      "fine.yaml");
  EXPECT_EQ(fine.study.imaging.noise_model.OffAxisFactor(50), 1.5);
  EXPECT_EQ(fine.study.imaging.noise_model.max_off_axis_deg, 60);
}

struct BadCase {
  const char* what;
  const char* from;
  const char* to;
  const char* expected;  // "line:col: message" part
};

class BadStudy : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadStudy, FailsWithFileLineColumnAndMessage) {
  const BadCase& c = GetParam();
  const std::string error = StudyErrorOf(Replace(PaperSceneText(), c.from, c.to));
  EXPECT_EQ(error.rfind(std::string("bad.yaml:") + c.expected, 0), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
}

// Line numbers refer to studies/paper/scene.yaml.
INSTANTIATE_TEST_SUITE_P(
    StudyLoader, BadStudy,
    ::testing::Values(
        BadCase{"unknown key", "  mass_kg: 0.056", "  mass_kgs: 0.056",
                "9:3: unknown key 'mass_kgs' in 'object'"},
        BadCase{"wrong type", "  radius_m: 0.0322", "  radius_m: big",
                "8:13: 'object.radius_m' must be a number, found 'big'"},
        BadCase{"quoted number", "  fps: 60", "  fps: \"60\"",
                "31:8: 'capture.fps' must be a number, found the string"},
        BadCase{"integer expected", "  frames: 17", "  frames: 17.5",
                "32:11: 'capture.frames' must be an integer"},
        BadCase{"missing required", "  speed_m_s: 11.0\n", "",
                "19:3: missing required field 'launch.speed_m_s'"},
        BadCase{"missing section",
                "capture:", "captures:", "30:1: unknown key 'captures' at the top level"},
        BadCase{"non-positive radius", "  radius_m: 0.0322", "  radius_m: -0.0322",
                "8:13: 'object.radius_m' must be > 0, found -0.0322"},
        BadCase{"zero mass", "  mass_kg: 0.056", "  mass_kg: 0",
                "9:12: 'object.mass_kg' must be > 0, found 0"},
        BadCase{"zero fps", "  fps: 60", "  fps: 0", "31:8: 'capture.fps' must be > 0"},
        BadCase{"NaN", "  drag_coefficient: 0.35", "  drag_coefficient: .nan",
                "10:21: 'object.drag_coefficient' must be a finite number, found .nan"},
        BadCase{"infinity", "  speed_m_s: 11.0", "  speed_m_s: .inf",
                "20:14: 'launch.speed_m_s' must be a finite number"},
        BadCase{"wrong list length", "  position_m: [0.0, 0.0, 0.0]", "  position_m: [0.0, 0.0]",
                "19:15: 'launch.position_m' must be a list of 3 values"},
        BadCase{"camera at its look-at point", "    position_m: [-0.2, -0.5, 0.1]",
                "    position_m: [0.0, 0.0, 0.0]",
                "44:16: camera 'C1' is placed at its own look-at point"},
        BadCase{"camera in the ball's path", "    position_m: [0.2, 2.9, 0.2]\n    look_at_m",
                "    position_m: [0.0, 1.5, 0.12]\n    look_at_m",
                "49:17: camera 'C3' is inside the ball's path"},
        BadCase{"camera in a keep-out", "cameras:",
                "planner:\n  keep_out:\n    - {name: thrower, min_m: [-0.5, -1, -0.5], max_m: "
                "[0, -0.3, 0.5]}\ncameras:",
                "46:17: camera 'C1' is inside keep-out 'thrower'"},
        BadCase{"pole mount of no length", "cameras:",
                "planner:\n  mounts:\n    - {kind: pole, base_m: [0, 3, 0], top_m: [0, 3, 0]}\n"
                "cameras:",
                "43:46: a pole mount needs 'base_m' and a different 'top_m'"},
        BadCase{"rect mount of parallel edges", "cameras:",
                "planner:\n  mounts:\n    - {name: wall, corner_m: [2, 0, 0], edge_u_m: [0, 1, 0], "
                "edge_v_m: [0, 2, 0]}\ncameras:",
                "43:72: a rect mount needs 'corner_m' and two edges"},
        BadCase{"decision after the last frame", "cameras:",
                "planner:\n  objective: catch\n  decision_frame: 18\ncameras:",
                "43:19: 'planner.decision_frame' (18) is beyond the throw's last frame"},
        BadCase{"unknown objective", "cameras:", "planner:\n  objective: catchpoint\ncameras:",
                "42:14: 'planner.objective' must be 'trajectory' or 'catch'"},
        BadCase{"unknown mount kind", "cameras:",
                "planner:\n  mounts:\n    - {kind: wall}\ncameras:",
                "43:14: 'planner.mounts[0].kind' must be 'rect' or 'pole'"},
        BadCase{"duplicate camera name", "  - name: C2", "  - name: C1",
                "45:11: camera name 'C1' is used twice"},
        BadCase{"gravity out of range", "  gravity_m_s2: 9.81", "  gravity_m_s2: 1e16",
                "15:17: 'environment.gravity_m_s2' must be >= 0 and <= 100, found 1e16"},
        BadCase{"duplicate key", "  fps: 60", "  fps: 60\n  fps: 61",
                "32:3: duplicate key 'capture.fps'"},
        BadCase{"syntax error", "  fps: 60", "  fps: [60", "32:9: YAML syntax error"}),
    [](const ::testing::TestParamInfo<BadCase>& p) {
      std::string name = p.param.what;
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

TEST(StudyLoader, AnEmptyFileIsNotAStudy) {
  EXPECT_EQ(StudyErrorOf("").rfind("bad.yaml:1:1: a study file must be a YAML map", 0), 0u);
}

TEST(StudyLoader, ACameraThatSeesNothingIsAWarning) {
  const std::string text =
      Replace(PaperSceneText(), "    position_m: [0.1, 3.0, 0.4]\n    look_at_m: [0.0, 0.0, 0.0]",
              "    position_m: [0.1, 3.0, 0.4]\n    look_at_m: [0.1, 5.0, 0.4]");
  const LoadedStudy loaded = LoadStudyFromString(text, "scene.yaml");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_NE(loaded.warnings[0].find("warning: camera 'C4' sees none of the nominal flight"),
            std::string::npos)
      << loaded.warnings[0];
}

TEST(StudyLoader, CamerasTakeIntrinsicsFromOpenCvCalibrationFiles) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("throwcam_calib_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  {
    cv::FileStorage fs((dir / "c1.yaml").string(), cv::FileStorage::WRITE);
    fs << "image_width" << 752 << "image_height" << 480;
    fs << "camera_matrix" << (cv::Mat_<double>(3, 3) << 1005, 0, 370, 0, 1003, 241, 0, 0, 1);
    fs << "distortion_coefficients" << (cv::Mat_<double>(1, 5) << -0.2, 0.05, 0, 0, 0);
  }
  std::string text = Replace(PaperSceneText(), "    position_m: [-0.2, -0.5, 0.1]\n",
                             "    position_m: [-0.2, -0.5, 0.1]\n    calibration_file: c1.yaml\n");
  std::ofstream(dir / "study.yaml") << text;
  const LoadedStudy loaded = LoadStudy((dir / "study.yaml").string());
  const std::vector<Camera> cameras = loaded.study.MakeCameras();
  EXPECT_DOUBLE_EQ(cameras[0].intrinsics.fx_px, 1005);
  EXPECT_DOUBLE_EQ(cameras[0].intrinsics.distortion[0], -0.2);
  EXPECT_DOUBLE_EQ(cameras[1].intrinsics.fx_px, 1000);  // the others keep the shared sensor
  text = Replace(text, "calibration_file: c1.yaml", "calibration_file: missing.yaml");
  std::ofstream(dir / "study.yaml") << text;
  try {
    LoadStudy((dir / "study.yaml").string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "missing.yaml").string() + ": cannot open the calibration file");
  }
  std::filesystem::remove_all(dir);
}

// prediction.model_error: identify's field, read beside the study; a missing file is the
// field's mistake, a bad row the file's own (at its line), and a residual no capture makes is
// refused.
TEST(StudyLoader, ThePredictionsModelErrorFieldIsReadAndCheckedAtItsLine) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("throwcam_model_error_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string text = PaperSceneText() + "prediction: {model_error: field.csv}\n";
  std::ofstream(dir / "study.yaml") << text;
  std::ofstream(dir / "field.csv") << "x_m,y_m,z_m,dx_mm,dy_mm,dz_mm\n0,1,0.5,1.5,0,-0.5\n"
                                      "0,1.02,0.5,1.0,0,-0.25\n";
  const LoadedStudy loaded = LoadStudy((dir / "study.yaml").string());
  ASSERT_TRUE(loaded.study.model_error);
  ASSERT_EQ(loaded.study.model_error->at_m.size(), 2u);
  EXPECT_DOUBLE_EQ(loaded.study.model_error->residual_m[1].x(), 1.0e-3);
  const auto error_of = [&](const std::string& csv) {
    std::ofstream(dir / "field.csv") << csv;
    try {
      LoadStudy((dir / "study.yaml").string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  const std::string file = (dir / "field.csv").string();
  EXPECT_EQ(error_of("x_m,y_m,z_m,dx_mm,dy_mm,dz_mm\n0,1,0.5,1.5,0,-0.5\n0,1,x,1,0,0\n")
                .rfind(file + ":3:", 0),
            0u);
  EXPECT_NE(error_of("x_m,y_m,z_m,dx_mm,dy_mm,dz_mm\n0,1,0.5,150,0,0\n").find(file + ":2:"),
            std::string::npos);
  EXPECT_NE(error_of("x_m,y_m,z_m,dx_mm,dy_mm\n0,1,0.5,1,0\n").find("dz_mm"), std::string::npos);
  EXPECT_NE(error_of("x_m,y_m,z_m,dx_mm,dy_mm,dz_mm\n").find("no rows"), std::string::npos);
  std::ofstream(dir / "study.yaml") << Replace(text, "field.csv", "none.csv");
  const std::string missing = error_of("");
  EXPECT_EQ(missing.rfind((dir / "study.yaml").string() + ":", 0), 0u) << missing;
  EXPECT_NE(missing.find("none.csv"), std::string::npos) << missing;
  std::filesystem::remove_all(dir);
}

// A texture image is sized from its header before it is decoded: one that declares more than
// 8192 x 8192 px is refused at its field, however small the file.
TEST(StudyLoader, TextureImagesAreBoundedFromTheirHeaders) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("throwcam_texture_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(cv::imwrite((dir / "wall.png").string(), cv::Mat(16, 16, CV_8UC3, cv::Scalar(90, 100, 110))));
  std::ofstream(dir / "plant.yaml")
      << "floor:\n  z_m: -1.0\n  color_rgb: [120, 120, 125]\n"
         "  texture: {pattern: image, file: wall.png, scale_m: 1.0}\n";
  std::string text = PaperSceneText();
  const size_t at = text.find("plant_file: ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, "plant_file: plant.yaml");
  std::ofstream(dir / "study.yaml") << text;
  const LoadedStudy loaded = LoadStudy((dir / "study.yaml").string());
  EXPECT_TRUE(loaded.study.world != nullptr);
  // 9000 x 9000 px of RGB declared in a header of 33 bytes.
  std::string png = "\x89PNG\r\n\x1a\n";
  png += std::string("\0\0\0\x0dIHDR\0\0\x23\x28\0\0\x23\x28\x08\x02\0\0\0\0\0\0\0", 25);
  std::ofstream(dir / "wall.png", std::ios::binary) << png;
  try {
    LoadStudy((dir / "study.yaml").string());
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("plant.yaml:4:"), std::string::npos) << message;
    EXPECT_NE(message.find("wall.png declares 9000 x 9000 px, more than 8192 x 8192 (not decoded)"),
              std::string::npos)
        << message;
  }
  std::filesystem::remove_all(dir);
}

// The work a study asks for is throws x frames x cameras, for its launch and for its
// prediction dataset; over the limit, the error names the field, the figure and the flag.
TEST(StudyWork, CountsCameraFramesAndNamesTheFlagThatLiftsTheLimit) {
  std::string text = Replace(PaperSceneText(), "  throws: 50", "  throws: 3000000");
  const Study study = LoadStudyFromString(text, "big.yaml").study;
  ASSERT_EQ(study.cameras.size(), 4u);
  const StudyWork w = WorkOf(study);
  EXPECT_DOUBLE_EQ(w.launch, 3000000.0 * study.capture.frames * 4);
  const double observing = study.prediction.cameras.empty()
                               ? 4.0
                               : static_cast<double>(study.prediction.cameras.size());
  EXPECT_DOUBLE_EQ(w.prediction, (study.prediction.throws + study.prediction.TestThrows()) *
                                     static_cast<double>(study.capture.frames) * observing);
  EXPECT_EQ(w.field, "launch.throws");
  EXPECT_DOUBLE_EQ(WorkOf(study, false).launch, 3000000.0 * study.capture.frames);
  EXPECT_NO_THROW(CheckWork(study, 3e8, "--max-work "));
  try {
    CheckWork(study, 1e8, "--max-work ");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string at = ":" + std::to_string(study.Where("launch.throws").line) + ":";
    EXPECT_EQ(std::string(e.what()),
              "big.yaml" + at + "11: 'launch.throws': 3000000 throws x 17 frames x 4 cameras = "
              "2.04e+08 camera frames, more than the limit of 1e+08 (--max-work 204000000 lifts it)");
  }
  EXPECT_NO_THROW(CheckWork(study, 1e8, "--max-work ", false)) << "5.1e7 frames, no cameras";
}

TEST(StudyLoader, UnreadableFile) {
  try {
    LoadStudy("/nonexistent/study.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/study.yaml: cannot open the study file");
  }
}

// Found by fuzz/study_loader_fuzz: gravity of 1e16 m/s^2 made CVODE give up inside the
// loader's own nominal flight, and its error escaped as a crash. It is now out of range; and a
// flight CVODE cannot follow with values each in range is an InputError at 'launch'.
TEST(StudyLoader, FuzzRegressionHugeGravity) {
  const std::string text =
      throwcam_cli::ReadSourceFile("tests/data/fuzz-regressions/study-huge-gravity.yaml");
  ASSERT_FALSE(text.empty());
  EXPECT_THROW(LoadStudyFromString(text, "fuzz.yaml"), InputError);
}

// A part's study: the sphere's object with a shape in place of its radius.
namespace fs = std::filesystem;

std::string PartText(const std::string& shape) {
  return Replace(PaperSceneText(), "  radius_m: 0.0322\n", "  shape:\n" + shape);
}

TEST(StudyLoader, APartsShapeLoadsAndResolvesBackWithoutASphereRadius) {
  const LoadedStudy loaded = LoadStudyFromString(
      PartText("    kind: cylinder\n    radius_m: 0.01\n    length_m: 0.06\n"
               "    spin_rad_s: [0, 0, 20]\n"),
      "part.yaml");
  ASSERT_TRUE(loaded.study.object.shape.has_value());
  const ShapeSpec& shape = *loaded.study.object.shape;
  EXPECT_EQ(shape.kind, ShapeKind::kCylinder);
  EXPECT_DOUBLE_EQ(shape.length_m, 0.06);
  EXPECT_DOUBLE_EQ(shape.spin_rad_s.z(), 20.0);
  const std::string resolved = ResolvedStudyYaml(loaded.study);
  EXPECT_NE(resolved.find("kind: cylinder"), std::string::npos) << resolved;
  EXPECT_EQ(resolved.find("radius_m: 0.0322"), std::string::npos) << resolved;
  EXPECT_EQ(ResolvedStudyYaml(LoadStudyFromString(resolved, "resolved.yaml").study), resolved);
  // A sphere's resolved study has no shape at all.
  const std::string sphere = ResolvedStudyYaml(LoadStudyFromString(PaperSceneText(), "s.yaml").study);
  EXPECT_EQ(sphere.find("shape"), std::string::npos);
}

TEST(StudyLoader, APartsShapeIsRefusedAtItsFieldWhenItIsNotWhole) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"    kind: cylinder\n    radius_m: 0.01\n",
       "a cylinder part needs its length_m > 0 ('length_m' is missing)"},
      {"    kind: box\n    edges_m: [0.04, 0.0, 0.015]\n",
       "a box part needs every one of its edges_m > 0"},
      {"    kind: box\n    edges_m: [0.04, 0.03, 0.015]\n    radius_m: 0.01\n",
       "'object.shape.radius_m' is not a field of a box part"},
      {"    kind: cylinder\n    radius_m: 0.01\n    length_m: 0.06\n"
       "    face_colors_rgb: [[1, 2, 3], [4, 5, 6]]\n",
       "a cylinder part takes 3 colours (found 2)"},
      {"    kind: mesh\n", "a mesh part needs its 'file'"},
      {"    kind: mesh\n    file: no-such-part.obj\n", "no-such-part.obj"},
      {"    kind: sphere\n", "kind"},
  };
  for (const auto& [shape, message] : cases) {
    const std::string error = StudyErrorOf(PartText(shape));
    EXPECT_NE(error.find("bad.yaml:"), std::string::npos) << error;
    EXPECT_NE(error.find(message), std::string::npos) << error;
  }
  // A sphere's radius beside a shape is a key a part does not have.
  const std::string both = StudyErrorOf(Replace(
      PaperSceneText(), "  radius_m: 0.0322\n",
      "  radius_m: 0.0322\n  shape:\n    kind: box\n    edges_m: [0.04, 0.03, 0.015]\n"));
  EXPECT_NE(both.find("unknown key 'radius_m' in 'object'"), std::string::npos) << both;
}

// A mesh part's file must be a closed solid; its mass properties come from it, about its centre
// of mass and along its principal axes.
TEST(StudyLoader, AMeshPartIsAClosedSolidInItsPrincipalAxes) {
  const fs::path dir = fs::temp_directory_path() / ("throwcam_mesh_part_" + std::to_string(getpid()));
  fs::create_directories(dir);
  // A 4 x 2 x 1 box turned 30 degrees about z and moved: its principal axes are the box's.
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  std::ofstream obj(dir / "part.obj");
  obj.precision(17);
  for (int i = 0; i < 8; ++i) {
    const double x = i & 1 ? 2 : -2, y = i & 2 ? 1 : -1, z = i & 4 ? 0.5 : -0.5;
    obj << "v " << 10 + c * x - s * y << " " << 5 + s * x + c * y << " " << 3 + z << "\n";
  }
  obj << "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\n"
         "f 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";
  obj.close();
  std::ofstream open(dir / "open.obj");
  open << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n";
  open.close();
  const auto study = [&](const std::string& file) {
    const fs::path path = dir / "study.yaml";
    std::ofstream(path) << PartText("    kind: mesh\n    file: " + file + "\n    scale: 0.01\n");
    return path.string();
  };
  const LoadedStudy loaded = LoadStudy(study("part.obj"));
  ASSERT_TRUE(loaded.study.part_mesh != nullptr);
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (const Vec3& v : loaded.study.part_mesh->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // Ascending moments: the least about the longest edge, body x; the most about the shortest
  // (to the single precision Assimp reads the file in).
  EXPECT_NEAR((hi - lo).x(), 0.04, 1e-7);
  EXPECT_NEAR((hi - lo).y(), 0.02, 1e-7);
  EXPECT_NEAR((hi - lo).z(), 0.01, 1e-7);
  EXPECT_NEAR((hi + lo).norm(), 0.0, 1e-7);
  try {
    LoadStudy(study("open.obj"));
    ADD_FAILURE() << "an open mesh loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a closed solid"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("study.yaml:"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace throwcam

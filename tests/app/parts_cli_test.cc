// The part studies (object.shape) from the command line: their flights, their pose check, and
// a clear refusal from the commands that handle the sphere only.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/app/cli_support.h"

namespace throwcam_cli {
namespace {

std::string Studies() { return std::string(THROWCAM_SOURCE_DIR) + "/studies/parts/"; }

fs::path OutPath(const std::string& name) {
  return fs::temp_directory_path() / ("throwcam_parts_" + std::to_string(getpid())) / name;
}

// A fresh output folder.
fs::path Out(const std::string& name) {
  const fs::path out = OutPath(name);
  fs::remove_all(out);
  return out;
}

TEST(PartsCli, SimulateFliesEachShapeAsARigidBody) {
  for (const std::string name : {"cylinder", "box", "bracket"}) {
    const fs::path out = Out("simulate-" + name);
    const RunResult r = RunThrowcam("simulate " + Studies() + name + ".yaml --quiet --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rows = ReadCsv(out / "trajectory.csv");
    ASSERT_GT(rows.size(), 10u);
    ASSERT_EQ(rows[0].size(), 16u);
    EXPECT_EQ(rows[0][9], "qw");
    // Each orientation a unit quaternion.
    for (size_t i = 1; i < rows.size(); ++i) {
      double n2 = 0;
      for (int c = 9; c < 13; ++c) n2 += std::pow(std::stod(rows[i][static_cast<size_t>(c)]), 2);
      ASSERT_NEAR(n2, 1.0, 1e-8) << name << " row " << i;
    }
    const nlohmann::json summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
    EXPECT_EQ(summary["shape"], name == "bracket" ? "mesh" : name);
    EXPECT_EQ(summary["throws_reaching_catch_plane"], 10);
    // The resolved study keeps the shape and no sphere radius.
    const std::string resolved = ReadFile(out / "study.resolved.yaml");
    EXPECT_NE(resolved.find("shape:"), std::string::npos);
    EXPECT_EQ(resolved.find("radius_m: 0.0322"), std::string::npos);
  }
  // The bracket's mass properties are its mesh's: 7500 mm^3 of steel.
  const nlohmann::json bracket =
      nlohmann::json::parse(ReadFile(OutPath("simulate-bracket") / "summary.json"));
  EXPECT_NEAR(bracket["mass_kg"].get<double>(), 0.0589, 1e-12);
}

TEST(PartsCli, CheckModelTracksAPartThroughTheCameras) {
  const fs::path out = Out("check-cylinder");
  const RunResult r = RunThrowcam("check-model " + Studies() +
                                  "cylinder.yaml --throws 1 --draws 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("roll about its axis is unobservable"), std::string::npos) << r.out;
  const auto rows = ReadCsv(out / "part_check.csv");
  ASSERT_GT(rows.size(), 5u);
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(summary["roll_unobservable"], true);
  EXPECT_EQ(summary["nees_mean"]["orientation_dof"], 2);
  const double ratio = summary["position_ratio_measured_over_predicted"]["median"];
  EXPECT_GT(ratio, 0.5);
  EXPECT_LT(ratio, 2.0);
}

// A mesh part (the L-shaped bracket) is seen and tracked as the cylinder and the box are: three
// turns observable, no symmetric equal.
TEST(PartsCli, CheckModelTracksAMeshPart) {
  const fs::path out = Out("check-bracket");
  const RunResult r = RunThrowcam("check-model " + Studies() +
                                  "bracket.yaml --throws 1 --draws 1 --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(summary["roll_unobservable"], false);
  EXPECT_EQ(summary["nees_mean"]["orientation_dof"], 3);
  const double ratio = summary["position_ratio_measured_over_predicted"]["median"];
  EXPECT_GT(ratio, 0.4);
  EXPECT_LT(ratio, 2.5);
  EXPECT_GT(ReadCsv(out / "part_check.csv").size(), 5u);
}

// The study's camera subsets scored for the part's catch pose: every subset of two and the
// three, the three best (more views of each frame), and each pair's figure finite.
TEST(PartsCli, SubsetsScoresThePartsCatchPose) {
  const fs::path out = Out("subsets-cylinder");
  const RunResult r = RunThrowcam("subsets " + Studies() + "cylinder.yaml --min-size 2 --max-size 3 "
                                  "--quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  ASSERT_EQ(summary["subsets"].size(), 4u);
  double best_pair = INFINITY;
  for (const auto& row : summary["subsets"]) {
    const double e = row["total_error_mm"];
    EXPECT_TRUE(std::isfinite(e)) << row.dump();
    EXPECT_GT(e, 0.0);
    if (row["cameras"].get<std::string>().size() == 5) best_pair = std::min(best_pair, e);
  }
  const double three = summary["best_by_size"]["3"]["total_error_mm"];
  EXPECT_LE(three, best_pair);
  EXPECT_EQ(summary["objective"], "catch pose at the decision frame, weighed by the gripper");
}

// The 3-D page of a part's study: the part drawn at each frame of its nominal flight, turned as
// it flies, with who sees it and its pose's predicted error.
TEST(PartsCli, ViewDrawsThePartAtEachFrame) {
  const fs::path out = Out("view-bracket");
  const RunResult r = RunThrowcam("view " + Studies() + "bracket.yaml --cloud-throws 3 --quiet --out " +
                                  out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = ReadFile(out / "view.html");
  const std::string open = "<script id=\"scene-data\" type=\"application/json\">";
  const size_t begin = html.find(open) + open.size();
  const nlohmann::json data =
      nlohmann::json::parse(html.substr(begin, html.find("</script>", begin) - begin));
  ASSERT_TRUE(data.contains("part"));
  EXPECT_EQ(data["part"]["kind"], "mesh");
  EXPECT_EQ(data["part"]["triangles"].size(), 60u);  // bracket.obj's 20
  EXPECT_EQ(data["part"]["triangle_rgb"].size(), 20u);
  ASSERT_EQ(data["part"]["orientations_wxyz"].size(), data["flight"]["frames_m"].size());
  EXPECT_EQ(data["flight"]["frames_m"].size(), 17u);
  EXPECT_EQ(data["flight"]["throws_m"].size(), 3u);
  // It tumbles: its orientation at the last frame is not its first.
  const auto& q0 = data["part"]["orientations_wxyz"][0];
  const auto& q1 = data["part"]["orientations_wxyz"][16];
  double dot = 0;
  for (int i = 0; i < 4; ++i) dot += q0[i].get<double>() * q1[i].get<double>();
  EXPECT_LT(std::abs(dot), 0.99);
  // The study's three cameras see the middle frames: a pose error in millimetres and degrees.
  const auto& frame = data["sets"][0]["frames"][8];
  ASSERT_FALSE(frame["error_mm"].is_null()) << frame.dump();
  EXPECT_GT(frame["error_mm"].get<double>(), 0.0);
  EXPECT_LT(frame["error_mm"].get<double>(), 1.0);
  EXPECT_GT(frame["orientation_deg"].get<double>(), 0.0);
  EXPECT_TRUE(fs::is_regular_file(out / "images" / "C1.png"));
}

// predict on a part's study: the rigid body's estimator on the first nine poses of a simulated
// throw gives its catch pose, against where simulate's flight crosses the plane.
TEST(PartsCli, PredictGivesAPartsCatchPoseFromObservedPoses) {
  const fs::path sim = Out("predict-sim");
  ASSERT_EQ(RunThrowcam("simulate " + Studies() + "cylinder.yaml --quiet --out " + sim.string()).exit_code, 0);
  const auto rows = ReadCsv(sim / "trajectory.csv");
  const fs::path observed = OutPath("predict-observed.csv");
  {
    std::ofstream f(observed);
    for (size_t i = 0; i < 10; ++i) {  // the header and frames 0-8 of throw 0
      std::string line;
      for (const std::string& cell : rows[i]) line += (line.empty() ? "" : ",") + cell;
      f << line << "\n";
    }
  }
  const fs::path out = Out("predict");
  const RunResult r = RunThrowcam("predict " + Studies() + "cylinder.yaml --observed " +
                                  observed.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("catch pose (y = 2.900 m"), std::string::npos) << r.out;
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(summary["observed_frames"], 9);
  const nlohmann::json& c = summary["catch"];
  const auto truth = ReadCsv(sim / "catch.csv")[1];  // throw 0
  const double sx = c["sigma_x_m"], sz = c["sigma_z_m"];
  EXPECT_GT(sx, 0.0);
  EXPECT_LT(sx, 1e-3);
  EXPECT_NEAR(c["position_m"][0].get<double>(), std::stod(truth[3]), 3 * sx);
  EXPECT_NEAR(c["position_m"][2].get<double>(), std::stod(truth[5]), 3 * sz);
  EXPECT_NEAR(c["t_s"].get<double>(), std::stod(truth[2]), 1e-4);
  // Its axis (body z) where the flight's is, within three of its sigmas.
  const auto axis = [](double w, double x, double y, double z) {
    return std::array<double, 3>{2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
  };
  const auto& q = c["orientation_wxyz"];
  const auto a = axis(q[0], q[1], q[2], q[3]);
  const auto b = axis(std::stod(truth[9]), std::stod(truth[10]), std::stod(truth[11]), std::stod(truth[12]));
  const double angle_deg = std::acos(std::min(1.0, std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]))) * 180 / M_PI;
  ASSERT_EQ(c["orientation_axes"].size(), 2u);  // its roll is not among them
  const double sigma = std::max(c["orientation_axes"][0]["sigma_deg"].get<double>(),
                                c["orientation_axes"][1]["sigma_deg"].get<double>());
  EXPECT_LT(angle_deg, 3 * sigma) << angle_deg << " deg, sigma " << sigma;
  EXPECT_GT(ReadCsv(out / "predictions.csv").size(), 2u);
  // A quaternion that is not a unit one is refused at its row.
  const fs::path bad = OutPath("predict-bad.csv");
  std::ofstream(bad) << "frame,x_m,y_m,z_m,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n1,0,0.18,0.02,2,0,0,0\n"
                        "2,0,0.36,0.03,1,0,0,0\n";
  const RunResult refused = RunThrowcam("predict " + Studies() + "cylinder.yaml --observed " +
                                        bad.string() + " --quiet --out " + Out("predict-bad").string());
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("predict-bad.csv:3:"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("unit quaternion"), std::string::npos) << refused.err;
}

// A part's cameras go to the robot as a ball's do.
TEST(PartsCli, ExportWritesAPartStudysCameras) {
  const fs::path out = Out("export-box");
  const RunResult r = RunThrowcam("export " + Studies() + "box.yaml --format json,ros2 --quiet --out " +
                                  out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json cameras = nlohmann::json::parse(ReadFile(out / "cameras.json"));
  EXPECT_NE(cameras.dump().find("\"C1\""), std::string::npos) << cameras.dump();
  EXPECT_TRUE(fs::exists(out / "cameras.launch.py"));
}

TEST(PartsCli, CommandsThatHandleTheSphereOnlyRefuseAPart) {
  for (const std::string command : {"observe", "dataset"}) {
    const RunResult r = RunThrowcam(command + " " + Studies() + "cylinder.yaml --quiet");
    EXPECT_NE(r.exit_code, 0) << command;
    EXPECT_NE(r.err.find("cylinder.yaml:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'" + command + "' handles the sphere only"), std::string::npos) << r.err;
  }
  // The sphere's check options are not a part's.
  const RunResult poses = RunThrowcam("check-model " + Studies() + "box.yaml --poses 5 --quiet");
  EXPECT_NE(poses.exit_code, 0);
  EXPECT_NE(poses.err.find("--poses, --rigs and --shard are the sphere's"), std::string::npos)
      << poses.err;
}

}  // namespace
}  // namespace throwcam_cli

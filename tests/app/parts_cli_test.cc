// The part studies (object.shape) from the command line: their flights, their pose check, and
// a clear refusal from the commands that handle the sphere only.
#include <gtest/gtest.h>

#include <cmath>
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

TEST(PartsCli, CommandsThatHandleTheSphereOnlyRefuseAPart) {
  for (const std::string command : {"subsets", "observe", "dataset", "view"}) {
    const RunResult r = RunThrowcam(command + " " + Studies() + "cylinder.yaml --quiet");
    EXPECT_NE(r.exit_code, 0) << command;
    EXPECT_NE(r.err.find("cylinder.yaml:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'" + command + "' handles the sphere only"), std::string::npos) << r.err;
  }
  // A mesh part flies, but the cameras do not see it yet.
  const RunResult mesh = RunThrowcam("check-model " + Studies() + "bracket.yaml --quiet --out " +
                                     Out("check-bracket").string());
  EXPECT_NE(mesh.exit_code, 0);
  EXPECT_NE(mesh.err.find("bracket.yaml:"), std::string::npos) << mesh.err;
  EXPECT_NE(mesh.err.find("images are not drawn yet"), std::string::npos) << mesh.err;
  EXPECT_FALSE(fs::exists(OutPath("check-bracket") / "summary.json"));
  // The sphere's check options are not a part's.
  const RunResult poses = RunThrowcam("check-model " + Studies() + "box.yaml --poses 5 --quiet");
  EXPECT_NE(poses.exit_code, 0);
  EXPECT_NE(poses.err.find("--poses, --rigs and --shard are the sphere's"), std::string::npos)
      << poses.err;
}

}  // namespace
}  // namespace throwcam_cli

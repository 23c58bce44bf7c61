// network as a user runs it: the paper's scene with the paper's camera alone in the catalogue,
// two cameras given, placed and validated; its files; the network's study exported for ROS 2;
// and the input it refuses. (Not a Cli.* test: TSan runs those; Release only, as it renders.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/cli_support.h"

namespace network_cli_test {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

class NetworkEndToEnd : public Cli {
 protected:
  std::string Study(const std::string& network) const {
    std::string text = ReadSourceFile("studies/paper/scene.yaml");
    text.replace(text.find("throws: 50"), 10, "throws: 40");
    const std::string from = "plant_file: lab.yaml";
    text.replace(text.find(from), from.size(),
                 "plant_file: " + std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/lab.yaml");
    text += network;
    const fs::path path = work_ / "scene.yaml";
    std::ofstream(path) << text;
    return path.string();
  }
};

TEST_F(NetworkEndToEnd, PlacesPricesValidatesAndExportsTheCamerasGiven) {
  const std::string study = Study("network: {catalogue: " + std::string(THROWCAM_SOURCE_DIR) +
                                  "/studies/paper/paper-camera-catalogue.yaml}\n");
  const fs::path out = work_ / "net";
  const RunResult r = RunThrowcam("network " + study +
                                  " --hardware ids-ui-1220re-m-gl+lens-6mm ids-ui-1220re-m-gl+lens-6mm"
                                  " --validate-throws 4 --validate-rigs 2 --out " + out.string());
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.err;
  for (const char* f : {"visited.csv", "pareto.csv", "refused.csv", "bom.csv", "mounts.csv",
                        "network.yaml", "network-study.yaml", "catalogue.yaml", "summary.json",
                        "study.resolved.yaml"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const nlohmann::json s = nlohmann::json::parse(ReadFile(out / "summary.json"));
  ASSERT_EQ(s["networks"].size(), 1u);
  const nlohmann::json& n = s["networks"][0];
  EXPECT_EQ(n["role"], "given");
  EXPECT_DOUBLE_EQ(n["price"].get<double>(), 2 * (350 + 120 + 60) + 2 * 25);  // a USB 2 host each
  ASSERT_EQ(n["lanes"].size(), 1u);
  EXPECT_EQ(n["lanes"][0]["throws"], 4);
  EXPECT_EQ(n["lanes"][0]["validated"].get<bool>(), r.exit_code == 0);
  // The bill of materials: two bodies, two lenses, two mounts, two hosts.
  const std::string bom = ReadFile(out / "bom.csv");
  EXPECT_NE(bom.find("ids-ui-1220re-m-gl,body,IDS uEye UI-1220RE-M-GL,2,350.00,700.00"),
            std::string::npos) << bom;
  EXPECT_NE(bom.find("host-usb2,host,"), std::string::npos) << bom;
  // The network's study loads as it is written, and exports for the robot.
  const RunResult e = RunThrowcam("export " + (out / "network-study.yaml").string() +
                                  " --format ros2 --quiet --out " + (work_ / "ros").string());
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(ReadFile(work_ / "ros/transforms.yaml").find("N2_link"), std::string::npos);
}

TEST_F(NetworkEndToEnd, RefusesWhatItCannotPlan) {
  // No catalogue.
  RunResult r = RunThrowcam("network " + Study("") + " --out " + (work_ / "a").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("names no hardware catalogue"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work_ / "a"));
  // A camera the catalogue does not hold.
  const std::string study = Study("network: {catalogue: " + std::string(THROWCAM_SOURCE_DIR) +
                                  "/studies/paper/paper-camera-catalogue.yaml}\n");
  r = RunThrowcam("network " + study + " --hardware ids+none --out " + (work_ / "b").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'ids+none' is not a camera of the catalogue"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work_ / "b"));
  // A lane the study does not have.
  r = RunThrowcam("network " + study + " --lane Z --out " + (work_ / "c").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no lane 'Z'"), std::string::npos) << r.err;
}

}  // namespace network_cli_test

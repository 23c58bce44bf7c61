// throwcam view as a user runs it: one page with its scripts and images beside it, the plan's
// cameras where plan.yaml puts them, and bad input refused before anything is written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/app/cli_support.h"

namespace {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

const char* kPlan =
    "# Cameras chosen by throwcam plan; paste into a study.\ncameras:\n"
    "  - name: P1\n    position_m: [0.048840084815635273, -0.17412374494274435, 0.0258919231063391]\n"
    "    yaw_deg: -20.320396415928254\n    pitch_deg: -7.191369051402704\n    roll_deg: 0.0\n"
    "  - name: P2\n    position_m: [1.4206607133425968, 0.074827325959648, -0.17685724502112476]\n"
    "    yaw_deg: -46.60067934953626\n    pitch_deg: -1.9165800083803457\n    roll_deg: 0.0\n";

// The scene data the page draws, as view.cc wrote it into view.html.
nlohmann::json PageData(const fs::path& html) {
  const std::string text = ReadFile(html);
  const std::string open = "<script id=\"scene-data\" type=\"application/json\">";
  const size_t begin = text.find(open) + open.size();
  return nlohmann::json::parse(text.substr(begin, text.find("</script>", begin) - begin));
}

TEST_F(Cli, ViewWritesOnePageWithThePlansCamerasAndTheirImages) {
  fs::create_directories(work_ / "plan");
  std::ofstream(work_ / "plan" / "plan.yaml") << kPlan;
  const fs::path out = work_ / "view";
  const RunResult r = RunThrowcam("view " + SmallScene(work_, 4) + " --plan " +
                                  (work_ / "plan").string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("6 cameras"), std::string::npos) << r.out;
  for (const char* f : {"view.html", "three/three.min.js", "three/OrbitControls.js",
                        "three/LICENSE", "images/C1.png", "images/C4.png", "images/P1.png",
                        "images/P2.png", "summary.json", "study.resolved.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  const nlohmann::json data = PageData(out / "view.html");
  ASSERT_EQ(data["cameras"].size(), 6u);
  const nlohmann::json& p1 = data["cameras"][4];
  EXPECT_EQ(p1["name"], "P1");
  EXPECT_EQ(p1["group"], "plan");
  EXPECT_EQ(p1["position_m"][0].get<double>(), 0.048840084815635273);
  EXPECT_EQ(p1["position_m"][1].get<double>(), -0.17412374494274435);
  EXPECT_EQ(p1["position_m"][2].get<double>(), 0.0258919231063391);
  EXPECT_EQ(p1["image"], "images/P1.png");
  EXPECT_EQ(data["cameras"][0]["group"], "study");
  EXPECT_EQ(data["flight"]["frames_m"].size(), 17u);
  EXPECT_EQ(data["flight"]["throws_m"].size(), 4u);
  EXPECT_EQ(data["sets"].size(), 2u);
  EXPECT_EQ(data["image_frame"], 8);
  // Nothing from the network: three.js is the file beside the page.
  const std::string html = ReadFile(out / "view.html");
  EXPECT_NE(html.find("<script src=\"three/three.min.js\"></script>"), std::string::npos);
  // The only URL in the page is the SVG namespace, which names and loads nothing.
  for (size_t at = html.find("http"); at != std::string::npos; at = html.find("http", at + 1)) {
    EXPECT_EQ(html.compare(at, 26, "http://www.w3.org/2000/svg"), 0) << html.substr(at, 60);
  }
}

TEST_F(Cli, ViewRefusesABadPlanFrameOrObserveFolderAndWritesNothing) {
  const std::string scene = SmallScene(work_, 2);
  const fs::path out = work_ / "view";
  fs::create_directories(work_ / "plan");
  const fs::path plan = work_ / "plan" / "plan.yaml";
  std::ofstream(plan) << "cameras:\n  - name: C1\n    position_m: [0, 0, 0]\n    yaw_deg: 1\n"
                         "    pitch_deg: 2\n";
  RunResult r = RunThrowcam("view " + scene + " --plan " + (work_ / "plan").string() +
                            " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, plan.string() + ":2:11: camera name 'C1' is also a camera of the study "
                                   "'paper-scene'\n");
  EXPECT_FALSE(fs::exists(out));

  r = RunThrowcam("view " + scene + " --frame 17 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "--frame: the nominal flight has 17 frames (0-16)\n");
  EXPECT_FALSE(fs::exists(out));

  fs::create_directories(work_ / "sim");
  std::ofstream(work_ / "sim" / "summary.json") << "{\"command\": \"simulate\", \"study\": \"x\"}";
  r = RunThrowcam("view " + scene + " --observe " + (work_ / "sim").string() + " --out " +
                  out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (work_ / "sim" / "summary.json").string() +
                       ": the summary of 'simulate', not of observe\n");
  std::ofstream(work_ / "sim" / "summary.json") << "{\"command\": ";
  r = RunThrowcam("view " + scene + " --observe " + (work_ / "sim").string() + " --out " +
                  out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind((work_ / "sim" / "summary.json").string() + ": not JSON", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, ViewShowsWhatObserveMeasured) {
  const std::string scene = SmallScene(work_, 3);
  const fs::path observed = work_ / "observe";
  ASSERT_EQ(RunThrowcam("observe " + scene + " --cameras C1,C3,C4 --sensor analytic --quiet --out " +
                        observed.string())
                .exit_code,
            0);
  const fs::path out = work_ / "view";
  const RunResult r = RunThrowcam("view " + scene + " --observe " + observed.string() +
                                  " --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(observed / "summary.json"));
  const nlohmann::json data = PageData(out / "view.html");
  EXPECT_EQ(data["observed"]["cameras"], summary["cameras"]);
  EXPECT_EQ(data["observed"]["mean_error_mm_per_frame"], summary["mean_error_mm_per_frame"]);
  EXPECT_EQ(data["observed"]["throws"], 3);
}

}  // namespace

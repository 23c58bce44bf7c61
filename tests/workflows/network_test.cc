// The network workflow: with the paper's camera alone in the catalogue its network of k cameras
// is the plan's for k; lanes elsewhere in the plant are planned and validated in its frame; a
// catalogue's and a network section's mistakes are refused at their line.
#include "workflows/network.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "studies/study_loader.h"
#include "tests/workflows/test_studies.h"
#include "workflows/plan.h"

namespace throwcam {
namespace {

std::string PaperCatalogue() {
  return std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/paper-camera-catalogue.yaml";
}

TEST(Network, ThePapersCameraAloneIsThePlansPlacement) {
  const Study study = LoadStudyFromString(PaperSceneText(12, /*real_rig=*/true) +
                                              "network: {catalogue: " + PaperCatalogue() + "}\n",
                                          "scene.yaml")
                          .study;
  for (int k : {1, 2}) {
    PlanOptions plan_options;
    plan_options.cameras = k;
    plan_options.validate_throws = 0;
    plan_options.rounds = 1;
    const PlanResult plan = PlanCameras(study, plan_options);
    NetworkPlanOptions options;
    options.hardware.assign(static_cast<size_t>(k), "ids-ui-1220re-m-gl+lens-6mm");
    options.validate_throws = 0;
    options.validate_points = 0;
    const NetworkPlan network = PlanNetwork(study, options);
    ASSERT_EQ(network.placed.size(), 1u);
    const PlacedNetwork& n = network.placed[0];
    ASSERT_EQ(n.cameras.size(), plan.cameras.size());
    for (size_t i = 0; i < n.cameras.size(); ++i) {
      EXPECT_NEAR((n.cameras[i].position_m - plan.cameras[i].position_m).norm(), 0.0, 1e-9) << k;
      EXPECT_NEAR(*n.cameras[i].yaw_deg, *plan.cameras[i].yaw_deg, 1e-7);
      EXPECT_NEAR(*n.cameras[i].pitch_deg, *plan.cameras[i].pitch_deg, 1e-7);
    }
    // Its error per frame is the plan's total over the frames.
    EXPECT_NEAR(n.point.error_mm, plan.search.total_error_mm / study.capture.frames,
                1e-9 * plan.search.total_error_mm);
    EXPECT_DOUBLE_EQ(n.point.price, k * (350.0 + 120.0 + 60.0 + 25.0));
  }
}

// Two lanes: the paper's, and the same throw turned to fly along +X beside it. The cheapest
// network for a per-frame target sees both, and validates on each through the image pipeline
// (the crossing lane's frames flown in its frame and rendered in the plant's).
TEST(Network, TwoLanesShareANetworkThatValidatesOnEach) {
  const Study study =
      LoadStudyFromString(PaperSceneText(14) + "network:\n  catalogue: " + PaperCatalogue() +
                              "\n  target_mm: 5.0\n  max_cameras: 3\n  lanes:\n"
                              "    - {name: along}\n"
                              "    - {name: across, frame: {origin_m: [-1.2, 1.6, 0.6], "
                              "heading_deg: 90}}\n",
                          "scene.yaml")
          .study;
  NetworkPlanOptions options;
  options.validate_throws = 2;
  options.validate_points = 0;
  options.global_evaluations = 40;
  options.local_evaluations = 30;
  const NetworkPlan plan = PlanNetwork(study, options);
  ASSERT_TRUE(plan.unmet.empty()) << plan.unmet;
  ASSERT_TRUE(plan.chosen.has_value());
  const PlacedNetwork& n = plan.placed[*plan.chosen];
  EXPECT_EQ(n.role, "target");
  ASSERT_EQ(n.lanes.size(), 2u);
  for (size_t l = 0; l < 2; ++l) {
    EXPECT_LE(n.point.lane_mm[l], 5.0);
    EXPECT_EQ(n.lanes[l].validation.measured_lost_frames, 0) << n.lanes[l].lane;
    EXPECT_GT(n.lanes[l].validation.Ratio(), 0.5) << n.lanes[l].lane;
    EXPECT_LT(n.lanes[l].validation.Ratio(), 2.0) << n.lanes[l].lane;
  }
  // Every lane is served by some camera.
  std::set<std::string> served;
  for (const auto& s : n.serves) served.insert(s.begin(), s.end());
  EXPECT_EQ(served, (std::set<std::string>{"along", "across"}));
}

// The target's network is the cheapest of the placed ones that meets the target on every lane,
// and no two cameras of any placed network are closer than planner.camera_spacing_m.
TEST(Network, TheTargetIsTheCheapestPlacedNetworkMeetingItAndCamerasKeepApart) {
  // The small catalogue's study (three bodies, two lenses, at most three cameras, 3 mm).
  const Study study =
      LoadStudy(std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/network-small.yaml").study;
  NetworkPlanOptions options;
  options.validate_throws = 0;
  options.validate_points = 5;
  const NetworkPlan plan = PlanNetwork(study, options);
  ASSERT_TRUE(plan.unmet.empty()) << plan.unmet;
  ASSERT_TRUE(plan.chosen.has_value());
  const PlacedNetwork& chosen = plan.placed[*plan.chosen];
  EXPECT_EQ(chosen.role, "target");
  EXPECT_GT(plan.placed.size(), 1u);
  for (const PlacedNetwork& n : plan.placed) {
    bool meets = n.point.lost_frames < 0.01;
    for (double mm : n.point.lane_mm) meets &= mm <= 3.0;  // the study's target_mm
    if (meets) {
      EXPECT_GE(n.point.price, chosen.point.price - 1e-9) << n.role;
    }
    for (size_t a = 0; a < n.cameras.size(); ++a) {
      for (size_t b = a + 1; b < n.cameras.size(); ++b) {
        EXPECT_GE((n.cameras[a].position_m - n.cameras[b].position_m).norm(),
                  study.planner.camera_spacing_m - 1e-9)
            << n.role << " " << n.cameras[a].name << " " << n.cameras[b].name;
      }
    }
  }
}

void ExpectRefused(const std::string& yaml, const std::string& message, int line) {
  try {
    LoadStudyFromString(yaml, "net.yaml");
    FAIL() << "accepted: " << message;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    if (line > 0) {
      EXPECT_EQ(e.where().line, line) << e.what();
    }
  }
}

TEST(Network, MistakesAreRefusedAtTheirLine) {
  const std::string base = PaperSceneText(3);
  const int after = static_cast<int>(std::count(base.begin(), base.end(), '\n'));
  ExpectRefused(base + "network:\n  catalogue: " + PaperCatalogue() +
                    "\n  prices: [{name: no-such-lens, price: 10}]\n",
                "is not a body, lens or interface", after + 3);
  ExpectRefused(base + "network:\n  catalogue: " + PaperCatalogue() +
                    "\n  lanes:\n    - {name: a}\n    - {name: a}\n",
                "lane name 'a' is used twice", 0);
  ExpectRefused(base + "network:\n  catalogue: " + PaperCatalogue() +
                    "\n  lanes:\n    - {name: a, catch_plane_y_m: -1.0}\n",
                "not before its catch plane", 0);
  ExpectRefused(base + "network:\n  lanes:\n    - {name: a}\n", "give 'network.catalogue'", 0);
  // A plant box clear of the study's own flight but in a lane's, at the lane's line.
  {
    std::string boxed = base;
    const size_t at = boxed.find("plant_file: ");
    boxed.replace(at, boxed.find('\n', at) - at,
                  "plant:\n  boxes:\n    - {name: rack, center_m: [-0.2, 1.6, 0.7], size_m: [0.2, 0.2, 0.2]}");
    const int lines = static_cast<int>(std::count(boxed.begin(), boxed.end(), '\n'));
    const std::string lanes = "network:\n  catalogue: " + PaperCatalogue() +
                              "\n  lanes:\n    - {name: along}\n"
                              "    - {name: across, frame: {origin_m: [-1.2, 1.6, 0.6], heading_deg: 90}}\n";
    LoadStudyFromString(boxed + "network: {catalogue: " + PaperCatalogue() + "}\n", "net.yaml");
    ExpectRefused(boxed + lanes, "lane 'across' flies through plant box 'rack'", lines + 5);
  }
  ExpectRefused(base + "network:\n  catalogue: /no/such/catalogue.yaml\n", "catalogue", 0);
  // A catalogue's own mistake, at its own file's line.
  std::ifstream in(PaperCatalogue());
  std::stringstream text;
  text << in.rdbuf();
  std::string broken = text.str();
  broken.replace(broken.find("interface: usb2"), 15, "interface: usb9");
  const std::string path = testing::TempDir() + "/broken-catalogue.yaml";
  std::ofstream(path) << broken;
  try {
    LoadStudyFromString(base + "network: {catalogue: " + path + "}\n", "net.yaml");
    FAIL() << "accepted an unknown interface";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("which the catalogue's interfaces do not list"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, 16);
  }
}

}  // namespace
}  // namespace throwcam

// track on a real capture's time stamps: frames rendered at each camera's own clock (free-running
// cameras 2 ms apart, every frame's stamp jittered), a fifth of them dropped, each camera's
// timestamps.csv beside its frames. The online estimator's catch point equals that of the same
// throw on a regular clock to within its sigma. (Not a Cli.* test: TSan runs those, and this one
// runs no thread of its own.)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_support.h"

namespace track_stamps_test {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

class TrackStamps : public Cli {};

// The last row of online.csv with a catch point: x, z (m) and their sigmas (mm).
struct FinalCatch {
  double x = 0, z = 0, sigma_x_mm = 0, sigma_z_mm = 0;
};
FinalCatch LastCatch(const fs::path& online) {
  const auto rows = ReadCsv(online);
  for (size_t k = rows.size() - 1; k > 0; --k) {
    if (rows[k].size() > 16 && !rows[k][11].empty()) {
      return {std::stod(rows[k][11]), std::stod(rows[k][13]), std::stod(rows[k][15]),
              std::stod(rows[k][16])};
    }
  }
  ADD_FAILURE() << online << " has no catch point";
  return {};
}

// A camera's frames without those where (3 k + camera) % 5 == 1 (a fifth), and their rows.
int DropFrames(const fs::path& dir, int camera) {
  const auto rows = ReadCsv(dir / "timestamps.csv");
  std::string kept = "frame,t_s\n";
  int dropped = 0;
  for (size_t r = 1; r < rows.size(); ++r) {
    const int k = std::stoi(rows[r][0]);
    if ((3 * k + camera) % 5 == 1) {
      fs::remove(dir / (std::to_string(k) + ".png"));
      ++dropped;
    } else {
      kept += rows[r][0] + "," + rows[r][1] + "\n";
    }
  }
  std::ofstream(dir / "timestamps.csv") << kept;
  return dropped;
}

TEST_F(TrackStamps, JitteredOffsetAndDroppedFramesGiveTheRegularClocksCatchPoint) {
  const std::string regular = SmallScene(work_, 1);
  // The same scene whose cameras run free: each its own clock (sigma 2 ms), every frame's
  // exposure jittered (1.5 ms); nothing else of the rig differs from the study's.
  std::string text = ReadFile(regular);
  const std::string ideal = "rig: ideal\n";
  ASSERT_NE(text.find(ideal), std::string::npos);
  text.replace(text.find(ideal), ideal.size(),
               "rig:\n"
               "  extrinsics: {position_sigma_m: 0, angle_sigma_deg: 0}\n"
               "  intrinsics: {focal_sigma: 0, principal_point_sigma_px: 0, "
               "distortion_sigma: [0, 0, 0, 0, 0]}\n"
               "  object: {radius_sigma_m: 0, out_of_roundness_m: 0}\n"
               "  time: {trigger: free-running, sync_sigma_s: 0.002, timestamp_jitter_s: 0.0015}\n");
  const std::string timed = (work_ / "timed.yaml").string();
  std::ofstream(timed) << text;

  const fs::path stamped = work_ / "stamped", plain = work_ / "plain";
  ASSERT_EQ(RunThrowcam("render " + timed + " --camera C1,C3,C4 --stamps --quiet --out " +
                        stamped.string())
                .exit_code,
            0);
  ASSERT_EQ(RunThrowcam("render " + regular + " --camera C1,C3,C4 --quiet --out " + plain.string())
                .exit_code,
            0);
  // The stamps are each camera's exposures: off the frame clock, by a different amount each.
  const auto c1 = ReadCsv(stamped / "C1" / "timestamps.csv");
  const auto c3 = ReadCsv(stamped / "C3" / "timestamps.csv");
  ASSERT_GT(c1.size(), 10u);
  EXPECT_GT(std::abs(std::stod(c1[5][1]) - 4.0 / 60.0), 1e-5);
  EXPECT_GT(std::abs(std::stod(c1[5][1]) - std::stod(c3[5][1])), 1e-5);
  int dropped = 0;
  const char* cameras[] = {"C1", "C3", "C4"};
  for (int c = 0; c < 3; ++c) dropped += DropFrames(stamped / cameras[c], c);
  EXPECT_GE(dropped, 9);  // of 3 x 17

  const RunResult s = RunThrowcam("track " + timed + " --online --images " + stamped.string() +
                                  " --quiet --out " + (work_ / "ts").string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const RunResult p = RunThrowcam("track " + regular + " --online --images " + plain.string() +
                                  " --quiet --out " + (work_ / "tp").string());
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const FinalCatch a = LastCatch(work_ / "ts" / "online.csv");
  const FinalCatch b = LastCatch(work_ / "tp" / "online.csv");
  const double sx = std::hypot(a.sigma_x_mm, b.sigma_x_mm), sz = std::hypot(a.sigma_z_mm, b.sigma_z_mm);
  EXPECT_LT(1000.0 * std::abs(a.x - b.x), 3.0 * sx) << "sigma " << a.sigma_x_mm << " mm";
  EXPECT_LT(1000.0 * std::abs(a.z - b.z), 3.0 * sz) << "sigma " << a.sigma_z_mm << " mm";
  EXPECT_LT(a.sigma_x_mm, 20.0);
  EXPECT_LT(a.sigma_z_mm, 20.0);

  // track.csv's times are the frame sets' (their earliest stamp), detections.csv has each
  // camera's and no row where it dropped the frame; predict --detections replays them.
  const auto track = ReadCsv(work_ / "ts" / "track.csv");
  ASSERT_EQ(track.size(), 18u);
  EXPECT_NE(track[5][1], "0.083333");
  const auto det = ReadCsv(work_ / "ts" / "detections.csv");
  ASSERT_EQ(det[0].back(), "t_s");
  EXPECT_EQ(det.size(), 1u + 3u * 17u - static_cast<size_t>(dropped));
  const RunResult r = RunThrowcam("predict " + timed + " --detections " +
                                  (work_ / "ts" / "detections.csv").string() + " --quiet --out " +
                                  (work_ / "replay").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const FinalCatch replay = LastCatch(work_ / "replay" / "online.csv");
  EXPECT_NEAR(replay.x, a.x, 2e-5);
  EXPECT_NEAR(replay.z, a.z, 2e-5);

  // Bad stamps: one message at file:line:col, exit 2, nothing written.
  const fs::path file = stamped / "C3" / "timestamps.csv";
  const std::string good = ReadFile(file);
  auto refused = [&](const std::string& bad, const std::string& where, const std::string& what) {
    std::ofstream(file) << bad;
    const RunResult t = RunThrowcam("track " + timed + " --images " + stamped.string() +
                                    " --out " + (work_ / "bad").string());
    EXPECT_EQ(t.exit_code, 2) << bad;
    EXPECT_NE(t.err.find(where), std::string::npos) << t.err;
    EXPECT_NE(t.err.find(what), std::string::npos) << t.err;
    EXPECT_FALSE(fs::exists(work_ / "bad"));
  };
  std::vector<std::string> lines;
  std::istringstream in(good);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  auto joined = [](const std::vector<std::string>& v) {
    std::string all;
    for (const std::string& l : v) all += l + "\n";
    return all;
  };
  std::vector<std::string> repeat = lines;
  repeat[3] = repeat[3].substr(0, repeat[3].find(',')) + repeat[2].substr(repeat[2].find(','));
  refused(joined(repeat), "timestamps.csv:4:", "repeats the previous frame's");
  std::vector<std::string> swapped = lines;
  std::swap(swapped[2], swapped[3]);
  refused(joined(swapped), "timestamps.csv:4:", "one row per frame, in frame order");
  std::vector<std::string> missing = lines;
  missing.erase(missing.begin() + 2);
  refused(joined(missing), ".png", "has no row in");
  std::vector<std::string> late = lines;
  late[4] = late[4].substr(0, late[4].find(',')) + ",1000.0";
  refused(joined(late), "timestamps.csv:5:", "frame(s) at capture.fps allow");
  fs::remove(file);
  const RunResult none = RunThrowcam("track " + timed + " --images " + stamped.string() +
                                     " --out " + (work_ / "bad").string());
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("C3/timestamps.csv"), std::string::npos) << none.err;
  EXPECT_NE(none.err.find("give every camera's timestamps.csv or none"), std::string::npos)
      << none.err;
  std::ofstream(file) << good;
}

}  // namespace track_stamps_test

namespace track_stamps_test {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

class TrackCentres : public Cli {};

// Centres alone from three cameras (a box detector's output): the frames reconstruct from the
// rays, the online estimator predicts the catch point, and its sigma holds over throws (NEES),
// as does predict --detections on the centres track writes.
TEST_F(TrackCentres, ThreeCamerasCentresAloneReconstructAndPredictWithConsistentSigma) {
  constexpr int kThrows = 6;
  const std::string study = SmallScene(work_, kThrows);
  ASSERT_EQ(RunThrowcam("simulate " + study + " --quiet --out " + (work_ / "sim").string()).exit_code, 0);
  const auto truth = ReadCsv(work_ / "sim" / "catch.csv");  // throw,t_s,x_m,y_m,z_m,...
  ASSERT_EQ(truth.size(), static_cast<size_t>(kThrows + 1));
  double nees = 0.0, frame_nees = 0.0;
  int frames = 0;
  for (int i = 0; i < kThrows; ++i) {
    const fs::path rec = work_ / ("rec" + std::to_string(i));
    const fs::path out = work_ / ("track" + std::to_string(i));
    ASSERT_EQ(RunThrowcam("render " + study + " --camera C1,C3,C4 --throw " + std::to_string(i) +
                          " --quiet --out " + rec.string())
                  .exit_code,
              0);
    const RunResult t = RunThrowcam("track " + study + " --online --centres-only --images " +
                                    rec.string() + " --quiet --out " + out.string());
    ASSERT_EQ(t.exit_code, 0) << t.err;
    const FinalCatch c = LastCatch(out / "online.csv");
    const double dx = 1000.0 * (c.x - std::stod(truth[static_cast<size_t>(i) + 1][2]));
    const double dz = 1000.0 * (c.z - std::stod(truth[static_cast<size_t>(i) + 1][4]));
    nees += dx * dx / (c.sigma_x_mm * c.sigma_x_mm) + dz * dz / (c.sigma_z_mm * c.sigma_z_mm);
    EXPECT_LT(std::hypot(dx, dz), 5.0) << "throw " << i;
    // Each frame seen by two or more cameras is reconstructed from the rays.
    const auto positions = ReadCsv(rec / "positions.csv");
    const auto track = ReadCsv(out / "track.csv");
    ASSERT_EQ(track.size(), positions.size());
    for (size_t k = 1; k < track.size(); ++k) {
      if (track[k][2].empty()) {
        EXPECT_LT(std::stoi(track[k][5]), 2) << "frame " << k - 1;
        continue;
      }
      ASSERT_GE(std::stoi(track[k][5]), 2) << "frame " << k - 1 << ": a centre alone has no depth";
      double e2 = 0;
      for (int a = 0; a < 3; ++a) e2 += std::pow(std::stod(track[k][2 + a]) - std::stod(positions[k][2 + a]), 2);
      const double s = std::stod(track[k][6]);
      frame_nees += e2 / (s * s);  // 3 axes at their mean variance
      ++frames;
    }
    if (i == 0) {
      // The centres track writes, replayed: no radius, each centre's sigma.
      const auto det = ReadCsv(out / "detections.csv");
      ASSERT_EQ(det[0].back(), "sigma_px");
      const RunResult p = RunThrowcam("predict " + study + " --detections " +
                                      (out / "detections.csv").string() + " --quiet --out " +
                                      (work_ / "replay").string());
      ASSERT_EQ(p.exit_code, 0) << p.err;
      const FinalCatch r = LastCatch(work_ / "replay" / "online.csv");
      EXPECT_NEAR(r.x, c.x, 2e-5);
      EXPECT_NEAR(r.z, c.z, 2e-5);
    }
  }
  // Mean NEES of the catch point (x, z): 2 if its sigma is right; the chi-square's 99 % range
  // for 6 throws is 0.51-4.72.
  nees /= kThrows;
  EXPECT_GT(nees, 0.51);
  EXPECT_LT(nees, 4.72);
  // The frames': 3 per frame (loosely: the axes at their mean variance, the frames apart).
  ASSERT_GT(frames, 40);
  frame_nees /= frames;
  EXPECT_GT(frame_nees, 1.5);
  EXPECT_LT(frame_nees, 6.0);
}

}  // namespace track_stamps_test

namespace fuzz_corpus_test {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

class FuzzCorpus : public Cli {};

// The fuzzers' committed inputs through the commands users run on such files: each ends in a
// result or in one message and exit 2, never in a check failure or a crash.
TEST_F(FuzzCorpus, EveryRecordingInputEndsInAResultOrOneMessage) {
  const fs::path corpus = fs::path(THROWCAM_SOURCE_DIR) / "fuzz" / "corpus";
  const std::string study = SmallScene(work_, 1);
  int runs = 0;
  auto check = [&](const std::string& arguments, const fs::path& input) {
    const RunResult r = RunThrowcam(arguments + " --quiet --out " + (work_ / "out").string());
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << input << ": exit " << r.exit_code << "\n"
                                                      << r.err;
    EXPECT_EQ(r.err.find("check failed"), std::string::npos) << input << "\n" << r.err;
    if (r.exit_code == 2) {
      EXPECT_NE(r.err.find(':'), std::string::npos) << input << "\n" << r.err;
    }
    fs::remove_all(work_ / "out");
    ++runs;
  };
  for (const auto& entry : fs::directory_iterator(corpus / "observed_track")) {
    check("predict " + study + " --observed " + entry.path().string(), entry.path());
  }
  // recordings: the first byte picks the reader (fuzz/recordings_fuzz.cc).
  const char* extensions[] = {".csv", ".csv", ".json", ".tsv"};
  const std::string launcher =
      std::string(THROWCAM_SOURCE_DIR) + "/studies/ballbutler/launcher.yaml";
  int n = 0;
  for (const auto& entry : fs::directory_iterator(corpus / "recordings")) {
    const std::string bytes = ReadFile(entry.path());
    if (bytes.empty()) continue;
    const int kind = static_cast<unsigned char>(bytes[0]) % 4;
    const fs::path input = work_ / ("input" + std::to_string(n++) + extensions[kind]);
    std::ofstream(input, std::ios::binary) << bytes.substr(1);
    if (kind == 0) {
      check("predict " + study + " --detections " + input.string(), entry.path());
    } else {
      check("identify " + launcher + " --align --flights " + input.string(), entry.path());
    }
  }
  EXPECT_GE(runs, 7);
}

}  // namespace fuzz_corpus_test

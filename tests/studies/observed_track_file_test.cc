#include "studies/observed_track_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/check.h"
#include "tests/studies/scratch_file.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

fs::path WriteTrack(const std::string& name, const std::string& text) {
  return WriteScratchFile("observed", name, text);
}

Study FourFrames() {
  Study s;
  s.prediction.observed_frames = 4;
  s.capture.fps = 60.0;
  return s;
}

TEST(ObservedTrackFile, ReadsTrackCsvsSigmaAndTakesAnEmptyOneAsUnknown) {
  const fs::path p = WriteTrack("track.csv",
                           "frame,t_s,x_m,y_m,z_m,cameras,sigma_m\n"
                           "0,0.000000,0.0,0.0,0.0,3,0.000012000\n"
                           "1,0.016667,0.0,0.18,0.02,3,\n"
                           "2,0.033333,,,,1,\n"
                           "3,0.050000,0.0,0.54,0.05,3,0.000020000\n"
                           "4,0.066667,0.0,0.72,0.06,3,0.000021000\n");
  const ObservedTrackFile f = ReadObservedTrack(p, FourFrames());
  ASSERT_EQ(f.track.frames(), 3);  // frames 0-3, frame 2 lost
  EXPECT_EQ(f.lost_frames, 1);
  EXPECT_FALSE(f.complete);
  EXPECT_DOUBLE_EQ(f.track.sigma_m[0], 12e-6);
  EXPECT_EQ(f.track.sigma_m[1], 0.0);  // unknown
  EXPECT_DOUBLE_EQ(f.track.sigma_m[2], 20e-6);
  // Without the column every sigma is unknown.
  const ObservedTrackFile plain = ReadObservedTrack(
      WriteTrack("plain.csv", "frame,x_m,y_m,z_m\n0,0,0,0\n1,0,0.18,0.02\n2,0,0.36,0.04\n"),
      FourFrames());
  EXPECT_EQ(plain.track.sigma_m, std::vector<double>(3, 0.0));
}

TEST(ObservedTrackFile, ANegativeOrZeroSigmaIsRefusedAtItsField) {
  for (const char* bad : {"-0.00001", "0"}) {
    const fs::path p = WriteTrack("bad.csv", std::string("frame,x_m,y_m,z_m,sigma_m\n"
                                                    "0,0,0,0,0.00001\n"
                                                    "1,0,0.18,0.02,") +
                                            bad + "\n2,0,0.36,0.04,0.00001\n");
    try {
      ReadObservedTrack(p, FourFrames());
      ADD_FAILURE() << "read without error";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("bad.csv:3:"), std::string::npos) << m;
      EXPECT_NE(m.find("sigma_m must be positive"), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace throwcam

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
  ASSERT_EQ(f.track.frames(), 4);  // every row, frame 2 lost
  EXPECT_EQ(f.rows, 5);
  EXPECT_EQ(f.lost_frames, 1);
  EXPECT_EQ(f.frames, (std::vector<long long>{0, 1, 3, 4}));
  EXPECT_TRUE(f.on_clock);  // 6 decimals of 1/60 s are on the clock
  EXPECT_FALSE(f.complete);
  EXPECT_DOUBLE_EQ(f.track.sigma_m[0], 12e-6);
  EXPECT_EQ(f.track.sigma_m[1], 0.0);  // unknown
  EXPECT_DOUBLE_EQ(f.track.sigma_m[2], 20e-6);
  // --frames 4: the first four rows.
  const ObservedTrackFile first = ReadObservedTrack(p, FourFrames(), 4);
  EXPECT_EQ(first.rows, 4);
  EXPECT_EQ(first.track.frames(), 3);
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

Study Flight(int frames) {
  Study s = FourFrames();
  s.capture.frames = frames;
  return s;
}

TEST(ObservedTrackFile, TakesJitteredStampsDroppedFramesAndNoFrameColumn) {
  // A real tracker's output at about 180 Hz: no frame numbers, stamps jittered, a frame
  // dropped (0.0167 -> 0.0276).
  const ObservedTrackFile f = ReadObservedTrack(
      WriteTrack("real.csv", "t_s,x_m,y_m,z_m\n"
                             "10.0000,0,0,0\n10.0058,0,0.06,0.01\n10.0109,0,0.12,0.02\n"
                             "10.0167,0,0.18,0.02\n10.0276,0,0.30,0.03\n"),
      Flight(20));
  EXPECT_EQ(f.track.frames(), 5);
  EXPECT_FALSE(f.on_clock);
  EXPECT_FALSE(f.complete);
  EXPECT_EQ(f.frames, (std::vector<long long>{0, 1, 2, 3, 4}));
  EXPECT_DOUBLE_EQ(f.first_t_s, 10.0);
  EXPECT_DOUBLE_EQ(f.last_t_s, 10.0276);
  // The study's window of frames on its clock is complete.
  const ObservedTrackFile window = ReadObservedTrack(
      WriteTrack("window.csv", "frame,x_m,y_m,z_m\n3,0,0,0\n4,0,0.18,0.02\n5,0,0.36,0.04\n"
                               "6,0,0.54,0.05\n"),
      Flight(20));
  EXPECT_TRUE(window.complete);
  EXPECT_EQ(window.first_frame, 3);
}

TEST(ObservedTrackFile, RefusesStampsThatRepeatGoBackOrLieBeyondTheFlightAtTheirField) {
  struct Case {
    const char* text;
    const char* where;
    const char* says;
  };
  const Case cases[] = {
      {"t_s,x_m,y_m,z_m\n0,0,0,0\n0.02,0,0.2,0\n0.02,0,0.4,0\n", "bad.csv:4:1",
       "repeats the previous row's"},
      {"t_s,x_m,y_m,z_m\n0,0,0,0\n0.04,0,0.2,0\n0.02,0,0.4,0\n", "bad.csv:4:1",
       "time stamps must increase"},
      {"frame,t_s,x_m,y_m,z_m\n0,0,0,0,0\n1,0.02,0,0.2,0\n1,0.03,0,0.4,0\n", "bad.csv:4:3",
       "frames must increase"},
      // The study's flight: 10 frames at 60 fps, 0.158 s from the first stamp.
      {"t_s,x_m,y_m,z_m\n0,0,0,0\n0.02,0,0.2,0\n0.5,0,0.4,0\n", "bad.csv:4:1",
       "beyond the study's flight"},
      {"t_s,x_m,y_m,z_m\n0,0,0,0\n,0,0.2,0\n0.03,0,0.4,0\n", "bad.csv:3:1",
       "a position needs its time stamp"},
      {"t_s,x_m,y_m,z_m\n0,0,0,0\n0.01,0,,0\n0.03,0,0.4,0\n", "bad.csv:3:",
       "all of x_m, y_m and z_m, or none"},
      {"x_m,y_m,z_m\n0,0,0\n0,0.2,0\n0,0.4,0\n", "bad.csv:1:1", "needs a frame or a t_s"},
      {"t_s,x_m,y_m,z_m\nnan,0,0,0\n0.01,0,0.2,0\n0.03,0,0.4,0\n", "bad.csv:2:1", ""},
      {"frame,x_m,y_m,z_m\n-1,0,0,0\n0,0,0.2,0\n1,0,0.4,0\n", "bad.csv:2:1",
       "a frame number is 0 or more"},
      // 185 m in a sixtieth of a second (a fuzzer's input that kept CVODE busy).
      {"frame,x_m,y_m,z_m\n0,0,0,1\n1,0,185,0.024\n2,0,0.31,0604\n", "bad.csv:3:1",
       "over the 100 m/s a thrown part moves"},
  };
  for (const Case& c : cases) {
    try {
      ReadObservedTrack(WriteTrack("bad.csv", c.text), Flight(10));
      ADD_FAILURE() << "read without error: " << c.text;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(c.where), std::string::npos) << m;
      EXPECT_NE(m.find(c.says), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace throwcam

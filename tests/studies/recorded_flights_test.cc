// Recorded flights: Qualisys QTM JSON and TSV exports and CSV tracks read into tracks, and the
// free flights found in them, on small files built here (a ball at rest, thrown, caught) and
// on the real Ball Butler captures in data/real/jugglebot.
#include "studies/recorded_flights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "tests/studies/scratch_file.h"

namespace throwcam {
namespace recorded_flights {
namespace {

namespace fs = std::filesystem;

// At rest at (0.1, 0.2, 1.0) m for 0.2 s, then thrown (1, 2, 3) m/s for 0.5 s under 9.81,
// then held where it was caught: positions in mm at `hz`.
std::vector<Vec3> RestThrowCatchMm(double hz, int* flight_start = nullptr) {
  std::vector<Vec3> out;
  const Vec3 p0(0.1, 0.2, 1.0), v0(1, 2, 3);
  const int rest = static_cast<int>(0.2 * hz), flight = static_cast<int>(0.5 * hz);
  if (flight_start) *flight_start = rest;
  for (int k = 0; k < rest; ++k) out.push_back(1000 * p0);
  Vec3 last = p0;
  for (int k = 0; k <= flight; ++k) {
    const double t = k / hz;
    last = p0 + v0 * t + 0.5 * Vec3(0, 0, -9.81) * t * t;
    out.push_back(1000 * last);
  }
  for (int k = 0; k < rest; ++k) out.push_back(1000 * last);
  return out;
}

std::string QtmJson(const std::vector<Vec3>& mm, double hz, int start = 1) {
  std::ostringstream s;
  s << "{\"Timebase\":{\"Frequency\":" << hz << "},\"Markers\":[{\"Name\":\"b0\",\"Parts\":[{"
    << "\"Range\":{\"Start\":" << start << ",\"End\":" << start + static_cast<int>(mm.size()) - 1
    << "},\"Values\":[";
  for (size_t i = 0; i < mm.size(); ++i) {
    char v[128];
    std::snprintf(v, sizeof v, "%s[%.6f,%.6f,%.6f,0.5]", i ? "," : "", mm[i].x(), mm[i].y(),
                  mm[i].z());
    s << v;
  }
  s << "]}]}]}";
  return s.str();
}

TEST(RecordedFlights, AQtmJsonTrackSplitsIntoItsFreeFlight) {
  int start = 0;
  const std::vector<Vec3> mm = RestThrowCatchMm(300, &start);
  const fs::path p = WriteScratchFile("recorded", "one.json", QtmJson(mm, 300));
  const std::vector<RecordedTrack> tracks = ReadRecording(p);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].t_s.size(), mm.size());
  EXPECT_NEAR(tracks[0].position_m[0].z(), 1.0, 1e-9);
  EXPECT_NEAR(tracks[0].t_s[1] - tracks[0].t_s[0], 1 / 300.0, 1e-12);
  EXPECT_NE(tracks[0].name.find("one.json: b0 frames 1-"), std::string::npos) << tracks[0].name;
  const std::vector<RecordedFlight> flights = SplitFlights(tracks[0]);
  ASSERT_EQ(flights.size(), 1u);
  const RecordedFlight& f = flights[0];
  EXPECT_TRUE(f.seen_from_start);
  EXPECT_FALSE(f.after_impact);
  // The free flight lasts 0.5 s; the split loses at most a window's worth at its ends.
  const double duration = f.t_s.back() - f.t_s.front();
  EXPECT_GT(duration, 0.5 - 2.0 / 30);
  EXPECT_LE(duration, 0.5 + 1e-9);
  EXPECT_GE(f.t_s.front(), tracks[0].t_s[static_cast<size_t>(start)] - 1e-9);
}

TEST(RecordedFlights, ABounceIsFlaggedAndAGapSplitsATrack) {
  // Thrown, then bouncing straight back up off what stopped it (velocity reversed in z).
  std::vector<Vec3> mm = RestThrowCatchMm(300);
  mm.resize(mm.size() - 60);  // no rest after the catch: the bounce follows at once
  const Vec3 p = mm.back() / 1000.0;
  for (int k = 1; k <= 120; ++k) {
    const double t = k / 300.0;
    mm.push_back(1000 * (p + Vec3(0.5, 1.0, 2.0) * t + 0.5 * Vec3(0, 0, -9.81) * t * t));
  }
  const std::vector<RecordedFlight> flights =
      SplitFlights(ReadRecording(WriteScratchFile("recorded", "bounce.json", QtmJson(mm, 300)))[0]);
  ASSERT_EQ(flights.size(), 2u);
  EXPECT_FALSE(flights[0].after_impact);
  EXPECT_TRUE(flights[1].after_impact);
  // A CSV in mm whose stamps skip 50 ms: two tracks' worth of samples, two flights.
  std::string csv = "t_s,x_mm,y_mm,z_mm\n";
  for (int k = 0; k <= 150; ++k) {
    if (k > 60 && k < 75) continue;  // 47 ms lost
    const double t = k / 300.0;
    char row[96];
    std::snprintf(row, sizeof row, "%.6f,%.4f,%.4f,%.4f\n", t, 1000 * t, 2000 * t,
                  1000 * (1.0 + 3 * t - 4.905 * t * t));
    csv += row;
  }
  const std::vector<RecordedTrack> tracks =
      ReadRecording(WriteScratchFile("recorded", "gap.csv", csv));
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_NEAR(tracks[0].position_m[1].y(), 2.0 / 300, 1e-6);  // read as mm
  FlightSplitOptions split;
  split.min_duration_s = 0.1;
  EXPECT_EQ(SplitFlights(tracks[0], split).size(), 2u);
}

TEST(RecordedFlights, AQtmTsvJoinsTheBallAcrossUnlabelledSlots) {
  std::string tsv =
      "NO_OF_FRAMES\t200\nNO_OF_CAMERAS\t4\nNO_OF_MARKERS\t3\nFREQUENCY\t300\n"
      "MARKER_NAMES\tbase_1\t\t\nFrame\tTime\tbase_1 X\tbase_1 Y\tbase_1 Z\t X\t Y\t Z\t X\t Y\t Z\t\n";
  const std::vector<Vec3> mm = RestThrowCatchMm(300);
  for (size_t k = 0; k < mm.size(); ++k) {
    // The ball in the first unlabelled slot, then in the second from frame 100 on.
    const bool second = k >= 100;
    char row[256];
    std::snprintf(row, sizeof row, "%zu\t%.5f\t458.4\t-659.0\t26.6\t%.3f\t%.3f\t%.3f\t%.3f\t%.3f\t%.3f\t\n",
                  k + 1, static_cast<double>(k) / 300.0, second ? 0.0 : mm[k].x(), second ? 0.0 : mm[k].y(),
                  second ? 0.0 : mm[k].z(), second ? mm[k].x() : 0.0, second ? mm[k].y() : 0.0,
                  second ? mm[k].z() : 0.0);
    tsv += row;
  }
  const std::vector<RecordedTrack> tracks =
      ReadRecording(WriteScratchFile("recorded", "slots.tsv", tsv));
  ASSERT_EQ(tracks.size(), 1u);  // one ball, the robot's base marker left out
  EXPECT_EQ(tracks[0].t_s.size(), mm.size());
  EXPECT_EQ(SplitFlights(tracks[0]).size(), 1u);
}

TEST(RecordedFlights, BadRecordingsAreRefusedWhereTheyGoWrong) {
  struct Case {
    const char* name;
    std::string text;
    const char* says;
  };
  const Case cases[] = {
      {"none.json", "{\"Markers\":[]}", "no 'Timebase'"},
      {"range.json", "{\"Timebase\":{\"Frequency\":300},\"Markers\":[{\"Name\":\"b\",\"Parts\":"
                     "[{\"Range\":{\"Start\":1,\"End\":5},\"Values\":[[1,2,3]]}]}]}",
       "Markers[0].Parts[0]: Range.Start..End must number its Values"},
      {"broken.json", "{\"Timebase\":", "not JSON"},
      {"short.tsv", "FREQUENCY\t300\nFrame\tTime\t X\t Y\t Z\n1\t0.0\t1.0\t2.0\n", "short.tsv:3:1"},
      {"nofreq.tsv", "Frame\tTime\t X\t Y\t Z\n1\t0.0\t1.0\t2.0\t3.0\n", "no FREQUENCY"},
      {"back.csv", "t_s,x_m,y_m,z_m\n0.1,0,0,0\n0.05,0,0,0\n", "back.csv:3:1"},
      {"units.csv", "t_s,x,y,z\n0.1,0,0,0\n", "needs t_s and x_m,y_m,z_m"},
      {"far.csv", "t_s,x_m,y_m,z_m\n0.1,0,0,0\n0.2,20000,0,0\n", "over 10 km"},
      {"odd.txt", "t_s,x_m,y_m,z_m\n", "this is '.txt'"},
  };
  for (const Case& c : cases) {
    try {
      ReadRecording(WriteScratchFile("recorded", c.name, c.text));
      ADD_FAILURE() << c.name << " read without error";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(c.says), std::string::npos) << c.name << ": " << m;
      EXPECT_NE(m.find(c.name), std::string::npos) << m;
    }
  }
}

TEST(RecordedFlights, TheBallButlerCapturesHoldTwentyThrowsEach) {
  const fs::path data = fs::path(THROWCAM_SOURCE_DIR) / "data/real/jugglebot/ballbutler";
  for (const char* session : {"session4.json", "session7.json"}) {
    SCOPED_TRACE(session);
    const std::vector<RecordedTrack> tracks = ReadRecording(data / session);
    int launches = 0;
    for (const RecordedTrack& t : tracks) {
      for (const RecordedFlight& f : SplitFlights(t)) {
        if (f.after_impact || !f.seen_from_start || f.t_s.back() - f.t_s.front() < 0.5) continue;
        ++launches;
        // A launcher throw: 0.5-1 s of free flight, rising 10 cm at least.
        EXPECT_LT(f.t_s.back() - f.t_s.front(), 1.05);
        double top = -1e9;
        for (const Vec3& p : f.position_m) top = std::max(top, p.z() - f.position_m[0].z());
        EXPECT_GT(top, 0.1);
      }
    }
    EXPECT_GE(launches, 14);
    EXPECT_LE(launches, 20);
  }
}

}  // namespace
}  // namespace recorded_flights
}  // namespace throwcam

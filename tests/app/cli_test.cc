// Runs the throwcam executable as a user would.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <zlib.h>

#include "tests/app/cli_support.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

TEST_F(Cli, SimulateWritesTheTrajectoryTableSummaryAndResolvedStudy) {
  const fs::path out = work_ / "sim";
  const RunResult r = RunThrowcam("simulate " + PaperScene() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = ReadFile(out / "trajectory.csv");
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header, "throw,frame,t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s");
  int rows = 0;
  for (std::string line; std::getline(lines, line);) ++rows;
  EXPECT_EQ(rows, 50 * 17);
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "catch.csv"));
  EXPECT_NE(ReadFile(out / "study.resolved.yaml").find("name: paper-scene"), std::string::npos);
  // Nothing but the output folder itself is left behind.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(work_)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST_F(Cli, SameSeedGivesByteIdenticalOutput) {
  ASSERT_EQ(RunThrowcam("simulate " + PaperScene() + " --quiet --out " + (work_ / "a").string())
                .exit_code,
            0);
  ASSERT_EQ(RunThrowcam("simulate " + PaperScene() + " --quiet --out " + (work_ / "b").string())
                .exit_code,
            0);
  EXPECT_EQ(ReadFile(work_ / "a" / "trajectory.csv"), ReadFile(work_ / "b" / "trajectory.csv"));
  EXPECT_EQ(ReadFile(work_ / "a" / "study.resolved.yaml"),
            ReadFile(work_ / "b" / "study.resolved.yaml"));
}

TEST_F(Cli, BadStudyEndsInOneLineExitTwoAndNoOutput) {
  std::string text = PaperSceneText();
  text.replace(text.find("radius_m: 0.0322"), 16, "radius_m: -1");
  const fs::path bad = work_ / "bad.yaml";
  std::ofstream(bad) << text;
  const fs::path out = work_ / "out";
  const RunResult r = RunThrowcam("simulate " + bad.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, bad.string() + ":8:13: 'object.radius_m' must be > 0, found -1\n");
  EXPECT_FALSE(fs::exists(out));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(work_)) ++entries;
  EXPECT_EQ(entries, 1);  // only bad.yaml: no temporary folder left
}

// Values each in range that make the flight too stiff for CVODE (a ball of a picogram in air
// a hundred times denser): one line blaming the study, exit 2, nothing written.
TEST_F(Cli, AFlightCvodeCannotFollowIsTheStudysFault) {
  std::string text = PaperSceneText();
  text.replace(text.find("mass_kg: 0.056"), 14, "mass_kg: 1.0e-12");
  text.replace(text.find("drag_coefficient: 0.35"), 22, "drag_coefficient: 50");
  text.replace(text.find("air_density_kg_m3: 1.204"), 24, "air_density_kg_m3: 100");
  const fs::path stiff = work_ / "stiff.yaml";
  std::ofstream(stiff) << text;
  const fs::path out = work_ / "out";
  const RunResult r = RunThrowcam("simulate " + stiff.string() + " --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the study's throws cannot be flown"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, MissingStudyAndBadArgumentsExitTwo) {
  EXPECT_EQ(RunThrowcam("simulate " + (work_ / "none.yaml").string()).exit_code, 2);
  EXPECT_EQ(RunThrowcam("simulate").exit_code, 2);
  EXPECT_EQ(RunThrowcam("frobnicate x").exit_code, 2);
  const RunResult help = RunThrowcam("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("simulate"), std::string::npos);
}

// A first word that names no command is named, with its nearest command, and exits 2 (CLI11
// alone says "A subcommand is required", and gives `typo --help` the general help and 0).
TEST_F(Cli, AnUnknownCommandIsNamedWithItsNearest) {
  RunResult r = RunThrowcam("calibrat-noise " + PaperScene());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "throwcam: no command 'calibrat-noise'; did you mean 'calibrate-noise'?\n"
            "(run 'throwcam --help' for the commands)\n");
  r = RunThrowcam("calibrate-nose --help");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no command 'calibrate-nose'; did you mean 'calibrate-noise'?"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty()) << "no help for a command that does not exist";
  r = RunThrowcam("xyzzy");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << "nothing is near: " << r.err;
  r = RunThrowcam("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("throwcam ", 0), 0u) << r.out;
}

// The shared libraries a run loads, as the dynamic loader reports them (LD_DEBUG=files).
std::string LoadedLibraries(const std::string& arguments) {
  return RunThrowcamWith("LD_DEBUG=files", arguments).err;
}

// Every command but the prediction commands runs without LibTorch, and only those that read or
// write an image load the image codecs (app/prediction_commands.h, studies/image_codecs.h); the
// prediction commands run in throwcam-predict, through the same command line.
TEST_F(Cli, OnlyThePredictionCommandsLoadLibTorchAndOnlyImagesTheCodecs) {
  for (const std::string& args : {std::string("--version"), std::string("--help"),
                                 "simulate " + PaperScene() + " --quiet --out " +
                                     (work_ / "sim").string()}) {
    const std::string loaded = LoadedLibraries(args);
    EXPECT_NE(loaded.find("libopencv_core"), std::string::npos) << "LD_DEBUG works: " << args;
    EXPECT_EQ(loaded.find("libtorch"), std::string::npos) << args;
    EXPECT_EQ(loaded.find("libc10"), std::string::npos) << args;
    EXPECT_EQ(loaded.find("imgcodecs"), std::string::npos) << args;
  }
  const std::string study = SmallScene(work_, 1);
  const std::string rendered =
      LoadedLibraries("render " + study + " --camera C1 --quiet --out " + (work_ / "r").string());
  EXPECT_NE(rendered.find("libthrowcam_image_codecs.so"), std::string::npos);
  EXPECT_NE(rendered.find("libopencv_imgcodecs"), std::string::npos);
  EXPECT_EQ(rendered.find("libtorch"), std::string::npos);
  EXPECT_TRUE(fs::exists(work_ / "r" / "C1" / "0.png"));

  const RunResult help = RunThrowcam("predict --help");
  EXPECT_EQ(help.exit_code, 0) << help.err;
  EXPECT_NE(help.out.find("--observed"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("Usage: throwcam predict"), std::string::npos) << help.out;
  const std::string predicting = LoadedLibraries("predict --help");
  EXPECT_NE(predicting.find("libtorch_cpu"), std::string::npos);
  // Its errors are the command line's, as every command's.
  const RunResult bad = RunThrowcam("evaluate " + (work_ / "none.yaml").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("none.yaml"), std::string::npos) << bad.err;
}

TEST_F(Cli, ObserveIsTheSameOnOneAndTwoThreads) {
  const std::string study = SmallScene(work_, 3);
  for (const char* pipeline : {"analytic", "image"}) {
    const std::string common = "observe " + study + " --quiet --sensor " + pipeline;
    ASSERT_EQ(RunThrowcam(common + " --threads 1 --out " + (work_ / "one").string()).exit_code, 0);
    ASSERT_EQ(RunThrowcam(common + " --threads 2 --out " + (work_ / "two").string()).exit_code, 0);
    EXPECT_EQ(ReadFile(work_ / "one" / "errors.csv"), ReadFile(work_ / "two" / "errors.csv"));
    EXPECT_EQ(ReadFile(work_ / "one" / "measurements.csv"),
              ReadFile(work_ / "two" / "measurements.csv"));
  }
  EXPECT_EQ(ReadCsv(work_ / "two" / "errors.csv")[0].size(), 9u);
}

TEST_F(Cli, ObserveRejectsUnknownCamerasAndPipelines) {
  const std::string study = SmallScene(work_, 1);
  RunResult r =
      RunThrowcam("observe " + study + " --cameras C1,C9 --out " + (work_ / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no camera named 'C9'"), std::string::npos) << r.err;
  r = RunThrowcam("observe " + study + " --sensor magic --out " + (work_ / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(work_ / "o"));
}

TEST_F(Cli, RenderThenTrackRecoversTheFlight) {
  const std::string study = SmallScene(work_, 1);
  const fs::path images = work_ / "rec";
  ASSERT_EQ(RunThrowcam("render " + study + " --camera C1,C3,C4 --quiet --out " + images.string())
                .exit_code,
            0);
  ASSERT_TRUE(fs::exists(images / "C3" / "16.png"));
  // One camera without its empty scene: track estimates it from the sequence.
  fs::remove(images / "C4" / "background.png");
  const fs::path out = work_ / "track";
  const RunResult r = RunThrowcam("track " + study + " --images " + images.string() +
                                  " --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto truth = ReadCsv(images / "positions.csv");
  const auto track = ReadCsv(out / "track.csv");
  ASSERT_EQ(truth.size(), track.size());
  ASSERT_EQ(track[0][0], "frame");
  int close = 0;
  for (size_t k = 1; k < track.size(); ++k) {
    ASSERT_FALSE(track[k][2].empty()) << "frame " << k - 1 << " not reconstructed";
    double e2 = 0;
    for (int c = 0; c < 3; ++c)
      e2 += std::pow(std::stod(track[k][2 + c]) - std::stod(truth[k][2 + c]), 2);
    close += std::sqrt(e2) < 0.005 ? 1 : 0;
    // Each position's sigma from the fused covariance: what predict --observed weights it by.
    ASSERT_EQ(track[0][6], "sigma_m");
    ASSERT_FALSE(track[k][6].empty()) << "frame " << k - 1;
    EXPECT_GT(std::stod(track[k][6]), 1e-7);
    EXPECT_LT(std::stod(track[k][6]), 1e-3);
  }
  EXPECT_GE(close, 15);  // of 17 frames within 5 mm
}

// The real-time path: frames in order, each detector in the estimator's window. Its detections
// are the whole-frame ones (track.csv the same bytes), the window finds the ball in every frame
// once the estimator has two, and the estimate follows the truth.
TEST_F(Cli, TrackOnlineDetectsInTheEstimatorsWindowAndGivesTheCatchPointEveryFrame) {
  const std::string study = SmallScene(work_, 1);
  const fs::path images = work_ / "rec";
  ASSERT_EQ(RunThrowcam("render " + study + " --camera C1,C3,C4 --quiet --out " + images.string())
                .exit_code,
            0);
  const std::string track = "track " + study + " --images " + images.string() + " --quiet";
  ASSERT_EQ(RunThrowcam(track + " --out " + (work_ / "offline").string()).exit_code, 0);
  const RunResult r = RunThrowcam(track + " --online --out " + (work_ / "online").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(work_ / "online" / "track.csv"), ReadFile(work_ / "offline" / "track.csv"));
  EXPECT_EQ(ReadFile(work_ / "online" / "detections.csv"),
            ReadFile(work_ / "offline" / "detections.csv"));
  const auto online = ReadCsv(work_ / "online" / "online.csv");
  const auto truth = ReadCsv(images / "positions.csv");
  ASSERT_EQ(online.size(), truth.size());
  ASSERT_EQ(online[0][2], "window_hits");
  // Cameras that find the ball in each frame (late frames leave C1's view).
  std::vector<int> found(online.size(), 0);
  for (const auto& row : ReadCsv(work_ / "offline" / "detections.csv")) {
    if (row[0] != "frame" && row[2] != "not_found") ++found[std::stoul(row[0]) + 1];
  }
  for (size_t k = 1; k < online.size(); ++k) {
    if (k <= 2) {
      EXPECT_EQ(online[k][3], "3") << "frame " << k - 1 << ": no estimate yet, whole frames";
      continue;
    }
    ASSERT_GE(found[k], 1);
    EXPECT_EQ(online[k][2], std::to_string(found[k])) << "frame " << k - 1;
    EXPECT_EQ(online[k][3], std::to_string(3 - found[k])) << "frame " << k - 1;
    EXPECT_EQ(online[k][4], "1") << "frame " << k - 1;
    ASSERT_FALSE(online[k][11].empty()) << "frame " << k - 1 << ": no catch point";
    double e2 = 0;
    for (int c = 0; c < 3; ++c) {
      e2 += std::pow(std::stod(online[k][5 + c]) - std::stod(truth[k][2 + c]), 2);
    }
    EXPECT_LT(std::sqrt(e2), 0.003) << "frame " << k - 1;
    EXPECT_GT(std::stod(online[k][15]), 0.0);
  }
  // The catch point settles: the last frames' estimates agree to a millimetre.
  const size_t last = online.size() - 1;
  EXPECT_NEAR(std::stod(online[last][11]), std::stod(online[last - 1][11]), 1e-3);
  EXPECT_NEAR(std::stod(online[last][13]), std::stod(online[last - 1][13]), 1e-3);
  // The same estimator on the recording's raw detections afterwards (predict --detections):
  // the same state and catch point after every frame (detections.csv rounds the pixels to
  // 1e-4: a few micrometres).
  const fs::path detections = work_ / "offline" / "detections.csv";
  const RunResult p = RunThrowcam("predict " + study + " --detections " + detections.string() +
                                  " --out " + (work_ / "predict").string());
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.out.find("catch point after the last frame"), std::string::npos) << p.out;
  const auto replay = ReadCsv(work_ / "predict" / "online.csv");
  ASSERT_EQ(replay.size(), online.size());
  for (size_t k = 1; k < online.size(); ++k) {
    for (size_t c : {0, 1, 4}) EXPECT_EQ(replay[k][c], online[k][c]) << "frame " << k - 1;
    for (size_t c : {5, 6, 7, 11, 13, 14, 15, 16}) {
      ASSERT_EQ(replay[k][c].empty(), online[k][c].empty()) << "frame " << k - 1;
      if (online[k][c].empty()) continue;
      const double a = std::stod(online[k][c]), b = std::stod(replay[k][c]);
      EXPECT_NEAR(b, a, 2e-5 + 1e-2 * std::abs(a)) << "frame " << k - 1 << " " << online[0][c];
    }
  }
  // Bad input: one line naming the file, line and field.
  std::string text = ReadFile(detections);
  text.replace(text.find(",C3,"), 4, ",C9,");
  std::ofstream(work_ / "bad.csv") << text;
  const RunResult bad = RunThrowcam("predict " + study + " --detections " +
                                    (work_ / "bad.csv").string() + " --out " +
                                    (work_ / "bad").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bad.csv:3:"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("no camera named 'C9'"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(work_ / "bad"));
  EXPECT_EQ(RunThrowcam("predict " + study + " --out " + (work_ / "none").string()).exit_code, 2);
}

TEST_F(Cli, TrackRejectsMissingFramesAndBadImages) {
  const std::string study = SmallScene(work_, 1);
  const fs::path images = work_ / "rec";
  ASSERT_EQ(
      RunThrowcam("render " + study + " --camera C1 --quiet --out " + images.string()).exit_code,
      0);
  const std::string track =
      "track " + study + " --images " + images.string() + " --out " + (work_ / "t").string();
  fs::remove(images / "C1" / "5.png");
  RunResult r = RunThrowcam(track);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("5.png: frame 5 is missing"), std::string::npos) << r.err;
  std::ofstream(images / "C1" / "5.png") << "not an image";
  r = RunThrowcam(track);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("5.png: not a PNG, JPEG, BMP or PNM image"), std::string::npos) << r.err;
  fs::copy_file(images / "C1" / "background.png", images / "C1" / "5.png",
                fs::copy_options::overwrite_existing);
  r = RunThrowcam(track + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;  // a frame without the ball is an outcome, not an error
  fs::remove_all(work_ / "t");
  EXPECT_EQ(RunThrowcam("track " + study + " --images " + (work_ / "none").string()).exit_code, 2);
  EXPECT_FALSE(fs::exists(work_ / "t"));
}

void BigEndian32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xFF);
}

void PngChunk(std::string& out, const char* type, const std::string& data) {
  BigEndian32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  BigEndian32(out, static_cast<std::uint32_t>(
                       crc32(0, reinterpret_cast<const Bytef*>(body.data()),
                             static_cast<uInt>(body.size()))));
}

// A decompression bomb: a PNG whose header declares width x height px of RGB and whose image
// data, zeros deflated, come to about 1/1000 of that (cut after `rows`).
std::string PngBomb(std::uint32_t width, std::uint32_t height, std::uint32_t rows) {
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  BigEndian32(ihdr, width);
  BigEndian32(ihdr, height);
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB
  PngChunk(png, "IHDR", ihdr);
  z_stream z{};
  deflateInit(&z, 9);
  const std::string row(1 + 3 * static_cast<size_t>(width), '\0');
  std::string idat;
  std::string buffer(1 << 16, '\0');
  for (std::uint32_t k = 0; k <= rows; ++k) {
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(row.data()));
    z.avail_in = k < rows ? static_cast<uInt>(row.size()) : 0;
    do {
      z.next_out = reinterpret_cast<Bytef*>(buffer.data());
      z.avail_out = static_cast<uInt>(buffer.size());
      deflate(&z, k < rows ? Z_NO_FLUSH : Z_FINISH);
      idat.append(buffer.data(), buffer.size() - z.avail_out);
    } while (z.avail_out == 0);
  }
  deflateEnd(&z);
  PngChunk(png, "IDAT", idat);
  PngChunk(png, "IEND", "");
  return png;
}

// The start of a baseline JPEG whose frame header declares width x height px.
std::string JpegBomb(std::uint16_t width, std::uint16_t height) {
  std::string j = "\xFF\xD8";
  j += std::string("\xFF\xE0\x00\x10JFIF\x00\x01\x01\x00\x00\x01\x00\x01\x00\x00", 18);
  j += std::string("\xFF\xC0\x00\x11\x08", 5);
  j += static_cast<char>(height >> 8);
  j += static_cast<char>(height & 0xFF);
  j += static_cast<char>(width >> 8);
  j += static_cast<char>(width & 0xFF);
  j += std::string("\x03\x01\x22\x00\x02\x11\x01\x03\x11\x01", 10);
  j += std::string(4096, '\0');
  return j;
}

// A frame that declares 30000 x 30000 px (a 2.7 GB decode) in a file of a few megabytes, or a
// JPEG of 20000 x 20000, is refused from its header: one line naming it, exit 2, nothing
// written, and no more memory than a run that refuses a text file.
TEST_F(Cli, TrackRefusesDecompressionBombsFromTheirHeaders) {
  const std::string study = SmallScene(work_, 1);
  const fs::path images = work_ / "rec";
  ASSERT_EQ(
      RunThrowcam("render " + study + " --camera C1 --quiet --out " + images.string()).exit_code,
      0);
  const fs::path out = work_ / "t";
  const std::string track =
      "track " + study + " --images " + images.string() + " --out " + out.string();
  std::ofstream(images / "C1" / "3.png", std::ios::binary) << "not an image";
  long baseline_kb = 0;
  ASSERT_EQ(RunThrowcamMeasured(track, &baseline_kb).exit_code, 2);
  std::ofstream(images / "C1" / "3.png", std::ios::binary) << PngBomb(30000, 30000, 2000);
  ASSERT_GT(fs::file_size(images / "C1" / "3.png"), 100000u) << "a real bomb, not a header";
  long png_kb = 0;
  RunResult r = RunThrowcamMeasured(track, &png_kb);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("3.png: PNG image of 30000x30000 px, the camera's sensor is 752x480 "
                       "(not decoded)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
  std::ofstream(images / "C1" / "3.png", std::ios::binary) << JpegBomb(20000, 20000);
  long jpeg_kb = 0;
  r = RunThrowcamMeasured(track, &jpeg_kb);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("3.png: JPEG image of 20000x20000 px"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // The bombs cost what refusing a text file costs (the executable and its libraries), and
  // far less than the 300 MB bound; decoding them would take 2.7 GB and 1.2 GB.
  EXPECT_LT(png_kb, baseline_kb + 20 * 1024) << png_kb << " KiB against " << baseline_kb;
  EXPECT_LT(jpeg_kb, baseline_kb + 20 * 1024) << jpeg_kb << " KiB against " << baseline_kb;
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  EXPECT_LT(png_kb, 300 * 1024) << "(under a sanitizer the baseline is the sanitizer's)";
#endif
}

// A study that asks for more camera frames than --max-work is refused before any work: one
// line, exit 2, no output folder.
TEST_F(Cli, AStudyAskingForTooMuchWorkIsRefusedUntilTheFlagLiftsIt) {
  const std::string study = SmallScene(work_, 10000000);
  const fs::path out = work_ / "o";
  RunResult r = RunThrowcam("observe " + study + " --sensor analytic --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'launch.throws': 10000000 throws x 17 frames x 4 cameras = 6.8e+08 camera "
                       "frames, more than the limit of 1e+08 (--max-work 680000000 lifts it)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // Lifted, the same study loads and is refused only by what else is wrong with the command.
  r = RunThrowcam("observe " + study + " --max-work 7e8 --cameras C9 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no camera named 'C9'"), std::string::npos) << r.err;
  // A dense grid counts its points: at 10 mm the paper's search box is millions of them.
  r = RunThrowcam("grid " + PaperScene() + " --spacing-mm 10 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--spacing-mm: a dense grid at 10 mm over the search box: "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("camera frames, more than the limit of 1e+08 (a larger --spacing-mm, or "
                       "--max-work "),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// simulate and observe stream their rows: their peak memory at 10^5 throws is that at 10^3
// (each run measured alone in a child process; a ratio, not a timing). Under the sanitizers
// memory is the sanitizers' (ASan's quarantine grows with what is freed), so Release only.
TEST_F(Cli, PeakMemoryDoesNotGrowWithTheThrows) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "peak memory under a sanitizer is the sanitizer's";
#endif
  auto peak = [&](int throws, const std::string& command) {
    const std::string study = SmallScene(work_, throws);
    const fs::path out = work_ / "o";
    long kb = 0;
    const RunResult r =
        RunThrowcamMeasured(command + " " + study + " --quiet --out " + out.string(), &kb);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "summary.json"));
    fs::remove_all(out);
    return static_cast<double>(kb);
  };
  for (const std::string command : {"simulate", "observe --sensor analytic --cameras C1"}) {
    const double small = peak(1000, command);
    const double large = peak(100000, command);
    EXPECT_LT(large, 1.1 * small) << command << ": " << large << " KiB at 10^5 throws, " << small
                                  << " KiB at 10^3";
  }
}

TEST_F(Cli, GridReportsFourPositionsAndRefusesAnInfeasibleProblem) {
  const std::string study = SmallScene(work_, 2);
  const RunResult ok = RunThrowcam("grid " + study + " --quiet --out " + (work_ / "g").string());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ReadCsv(work_ / "g" / "best.csv").size(), 5u);  // header + 4 sub-trajectories
  EXPECT_NE(ReadFile(work_ / "g" / "summary.json").find("\"evaluations\""), std::string::npos);
  // For the catch: one best placement (every row), in micrometres; a decision frame the throw
  // does not have is refused.
  const RunResult c = RunThrowcam("grid " + study + " --objective catch --decision-frame 6 --out " +
                                  (work_ / "c").string());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(c.out.find("best for the catch after frame 6"), std::string::npos) << c.out;
  const auto best = ReadCsv(work_ / "c" / "best.csv");
  ASSERT_EQ(best.size(), 5u);
  for (size_t i = 2; i < 5; ++i) EXPECT_EQ(best[i][2], best[1][2]);
  EXPECT_LT(std::stod(best[1][6]), 0.1);  // mm: the catch point is known to micrometres
  EXPECT_NE(ReadFile(work_ / "c" / "summary.json").find("\"objective\": \"catch\""),
            std::string::npos);
  const RunResult late =
      RunThrowcam("grid " + study + " --objective catch --decision-frame 40 --out " +
                  (work_ / "late").string());
  EXPECT_EQ(late.exit_code, 2);
  EXPECT_NE(late.err.find("--decision-frame 40 is beyond the throw's last frame"),
            std::string::npos)
      << late.err;
  EXPECT_FALSE(fs::exists(work_ / "late"));
  // A keep-out over the whole search box (the study's own cameras, which would be inside it,
  // left out).
  std::string text = ReadFile(study);
  text = text.substr(0, text.find("cameras:"));
  text +=
      "\nplanner:\n  keep_out:\n    - name: everything\n      min_m: [-9, -9, -9]\n"
      "      max_m: [9, 9, 9]\n";
  std::ofstream(work_ / "blocked.yaml") << text;
  const RunResult blocked =
      RunThrowcam("grid " + (work_ / "blocked.yaml").string() + " --out " + (work_ / "b").string());
  EXPECT_EQ(blocked.exit_code, 2);
  EXPECT_NE(blocked.err.find("no grid position is feasible"), std::string::npos) << blocked.err;
  EXPECT_FALSE(fs::exists(work_ / "b"));
}

TEST_F(Cli, ShardedGridMergesIntoExactlyTheResultOfOneRun) {
  const std::string study = SmallScene(work_, 2);
  const std::string grid = "grid " + study + " --quiet --spacing-mm 500";
  ASSERT_EQ(RunThrowcam(grid + " --out " + (work_ / "one").string()).exit_code, 0);
  std::string shards;
  for (int i = 0; i < 3; ++i) {
    const fs::path dir = work_ / ("s" + std::to_string(i));
    ASSERT_EQ(
        RunThrowcam(grid + " --shard " + std::to_string(i) + "/3 --out " + dir.string()).exit_code,
        0);
    shards = dir.string() + " " + shards;  // any order
  }
  ASSERT_EQ(
      RunThrowcam("merge " + shards + "--quiet --out " + (work_ / "merged").string()).exit_code, 0);
  for (const char* file : {"grid.csv", "best.csv", "study.resolved.yaml"}) {
    EXPECT_EQ(ReadFile(work_ / "one" / file), ReadFile(work_ / "merged" / file)) << file;
  }
  const RunResult missing =
      RunThrowcam("merge " + (work_ / "s0").string() + " " + (work_ / "s1").string() + " --out " +
                  (work_ / "m2").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("shard 2 of 3 is missing"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(work_ / "m2"));
  EXPECT_EQ(RunThrowcam(grid + " --shard 3/3").exit_code, 2);
  // A damaged shard table: one line naming the file, line and field.
  fs::copy(work_ / "s2", work_ / "s2bad", fs::copy_options::recursive);
  std::string table = ReadFile(work_ / "s2bad" / "shard.csv");
  const size_t second_row = table.find('\n', table.find('\n') + 1) + 1;
  const size_t field = table.find(',', second_row) + 1;  // the feasibility of the second row
  table.replace(field, table.find(',', field) - field, "maybe");
  std::ofstream(work_ / "s2bad" / "shard.csv", std::ios::binary) << table;
  const RunResult damaged =
      RunThrowcam("merge " + (work_ / "s0").string() + " " + (work_ / "s1").string() + " " +
                  (work_ / "s2bad").string() + " --out " + (work_ / "m3").string());
  EXPECT_EQ(damaged.exit_code, 2);
  EXPECT_NE(damaged.err.find("shard.csv:3:"), std::string::npos) << damaged.err;
  EXPECT_NE(damaged.err.find("unknown feasibility 'maybe'"), std::string::npos) << damaged.err;
  EXPECT_FALSE(fs::exists(work_ / "m3"));
}

// The files of `one` and `merged` are the same, byte for byte, and no more; summary.json's
// wall time aside.
void ExpectSameFolder(const fs::path& one, const fs::path& merged) {
  const auto without_wall_time = [](const std::string& text) {
    std::string out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      if (line.find("\"wall_s\"") == std::string::npos) out += line + "\n";
    return out;
  };
  std::vector<std::string> names, merged_names;
  for (const auto& e : fs::directory_iterator(one)) names.push_back(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(merged))
    merged_names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::sort(merged_names.begin(), merged_names.end());
  EXPECT_EQ(names, merged_names);
  for (const std::string& name : names) {
    const std::string a = ReadFile(one / name), b = ReadFile(merged / name);
    if (name == "summary.json") {
      EXPECT_EQ(without_wall_time(a), without_wall_time(b)) << name;
    } else {
      EXPECT_FALSE(a.empty()) << name;
      EXPECT_EQ(a, b) << name;
    }
  }
}

// Every long job splits with --shard i/N and merges into exactly the files of one run, whatever
// the order of the folders and each shard's thread count (one test per job, so that they run
// side by side).
// SmallScene with a small prediction dataset.
std::string ShardedJobStudy(const fs::path& work, int throws = 12) {
  const std::string study = SmallScene(work, throws);
  std::ofstream(study, std::ios::app) << "prediction:\n  throws: 20\n  test_sets: [10]\n";
  return study;
}

// `job` (a command and its flags) in one run, and in 3 shards merged: the same folder.
void ExpectShardsMergeIntoOneRun(const fs::path& work, const std::string& job) {
  const fs::path dir = work / "job";
  ASSERT_EQ(RunThrowcam(job + " --quiet --threads 2 --out " + (dir / "one").string()).exit_code, 0);
  std::string shards;
  for (int i = 0; i < 3; ++i) {
    const fs::path shard = dir / ("s" + std::to_string(i));
    const RunResult r = RunThrowcam(job + " --shard " + std::to_string(i) + "/3 --threads " +
                                    (i == 1 ? "1" : "2") + " --out " + shard.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("shard " + std::to_string(i) + "/3 of "), std::string::npos) << r.out;
    shards = shard.string() + " " + shards;  // any order
  }
  const RunResult merged = RunThrowcam("merge " + shards + "--out " + (dir / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  ExpectSameFolder(dir / "one", dir / "merged");
}

TEST_F(Cli, AShardedDatasetMergesIntoExactlyTheFilesOfOneRun) {
  ExpectShardsMergeIntoOneRun(work_, "dataset " + ShardedJobStudy(work_) +
                                         " --checkpoint-every 4 --sensor analytic");
}
TEST_F(Cli, AShardedImageObserveMergesIntoExactlyTheFilesOfOneRun) {
  // 6 throws: 2 per shard, through the image pipeline.
  ExpectShardsMergeIntoOneRun(work_, "observe " + ShardedJobStudy(work_, 6) + " --cameras C1,C3");
}
TEST_F(Cli, AShardedAnalyticObserveMergesIntoExactlyTheFilesOfOneRun) {
  ExpectShardsMergeIntoOneRun(work_, "observe " + ShardedJobStudy(work_) + " --sensor analytic");
}
TEST_F(Cli, AShardedModelCheckMergesIntoExactlyTheFilesOfOneRun) {
  ExpectShardsMergeIntoOneRun(work_, "check-model " + ShardedJobStudy(work_) +
                                         " --poses 5 --throws 1");
}
TEST_F(Cli, AShardedNoiseCalibrationMergesIntoExactlyTheFilesOfOneRun) {
  ExpectShardsMergeIntoOneRun(work_, "calibrate-noise " + ShardedJobStudy(work_) +
                                         " --samples 150");
}

// Shards that are not one whole split of one job are refused by name, and nothing is written.
TEST_F(Cli, ShardsOfAnotherSplitOrStudyAreRefused) {
  // The refusals do not depend on the sensor: the analytic one keeps this test quick under the
  // sanitizers (the image pipeline's shards are merged in the tests above).
  const std::string study = SmallScene(work_, 12);
  const fs::path observe = work_ / "job1";
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(RunThrowcam("observe " + study + " --quiet --sensor analytic --cameras C1,C3 --shard " +
                          std::to_string(i) + "/3 --out " + (observe / ("s" + std::to_string(i))).string())
                  .exit_code,
              0);
  }
  ASSERT_EQ(RunThrowcam("observe " + study + " --quiet --sensor analytic --cameras C1,C3 --out " + (observe / "one").string())
                .exit_code,
            0);
  ASSERT_EQ(RunThrowcam("observe " + study + " --quiet --sensor analytic --shard 2/3 --out " +
                        (work_ / "other").string())
                .exit_code,
            0);
  const RunResult other = RunThrowcam("merge " + (observe / "s0").string() + " " +
                                      (observe / "s1").string() + " " + (work_ / "other").string() +
                                      " --out " + (work_ / "m").string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find((work_ / "other").string() +
                           ": this shard is of another split or other options"),
            std::string::npos)
      << other.err;
  fs::create_directories(work_ / "another-study");
  const std::string another = SmallScene(work_ / "another-study", 13);
  ASSERT_EQ(RunThrowcam("observe " + another + " --quiet --sensor analytic --cameras C1,C3 --shard 2/3 --out " +
                        (work_ / "another").string())
                .exit_code,
            0);
  const RunResult mixed = RunThrowcam("merge " + (observe / "s0").string() + " " +
                                      (observe / "s1").string() + " " +
                                      (work_ / "another").string() + " --out " +
                                      (work_ / "m").string());
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.err.find("this shard ran another study"), std::string::npos) << mixed.err;
  EXPECT_FALSE(fs::exists(work_ / "m"));
  // More shards than items, and a shard that is not one.
  const RunResult many = RunThrowcam("check-model " + study + " --poses 5 --shard 0/6");
  EXPECT_EQ(many.exit_code, 2);
  EXPECT_NE(many.err.find("--shard: 6 shards of 5 poses: give at most 5"), std::string::npos)
      << many.err;
  const RunResult none = RunThrowcam("merge " + (observe / "one").string());
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("no shard.yaml here"), std::string::npos) << none.err;
}

// A damaged shard table is named at its line and field.
TEST_F(Cli, ADamagedShardOfObserveIsNamedAtItsLine) {
  const std::string study = SmallScene(work_, 4);
  const std::string observe = "observe " + study + " --quiet --sensor analytic";
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(RunThrowcam(observe + " --shard " + std::to_string(i) + "/2 --out " +
                          (work_ / ("s" + std::to_string(i))).string())
                  .exit_code,
              0);
  }
  std::string table = ReadFile(work_ / "s1" / "shard.csv");
  const size_t first_row = table.find('\n') + 1;
  table.replace(first_row, table.find(',', first_row) - first_row, "7");  // a throw out of order
  std::ofstream(work_ / "s1" / "shard.csv", std::ios::binary) << table;
  const RunResult damaged = RunThrowcam("merge " + (work_ / "s0").string() + " " +
                                        (work_ / "s1").string() + " --out " + (work_ / "m").string());
  EXPECT_EQ(damaged.exit_code, 2);
  EXPECT_NE(damaged.err.find((work_ / "s1" / "shard.csv").string() + ":2:1: throw 2 expected here"),
            std::string::npos)
      << damaged.err;
  EXPECT_FALSE(fs::exists(work_ / "m"));
}

TEST_F(Cli, PlanIsTheSameOnOneAndTwoThreadsAndValidatesOnFreshThrows) {
  const std::string study = SmallScene(work_, 14);
  const std::string plan = "plan " + study + " --quiet --validate-throws 4";
  ASSERT_EQ(RunThrowcam(plan + " --threads 1 --out " + (work_ / "one").string()).exit_code, 0);
  ASSERT_EQ(RunThrowcam(plan + " --threads 2 --out " + (work_ / "two").string()).exit_code, 0);
  EXPECT_EQ(ReadFile(work_ / "one" / "plan.csv"), ReadFile(work_ / "two" / "plan.csv"));
  EXPECT_EQ(ReadFile(work_ / "one" / "convergence.csv"),
            ReadFile(work_ / "two" / "convergence.csv"));
  const std::string summary = ReadFile(work_ / "two" / "summary.json");
  EXPECT_NE(summary.find("\"first_throw\": 10"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"measured_total_error_mm\""), std::string::npos);
  // The plan reads back as a study's cameras.
  EXPECT_NE(ReadFile(work_ / "one" / "plan.yaml").find("yaw_deg"), std::string::npos);
}

// identify on a real capture writes a fragment that loads as a study's launch and object; a
// recording of no known format is refused by name with exit 2, and nothing is written.
TEST_F(Cli, IdentifyFitsARecordingAndRefusesAnUnknownOne) {
  const std::string study = SmallScene(work_, 2);
  const std::string capture =
      std::string(THROWCAM_SOURCE_DIR) + "/data/real/jugglebot/ballbutler/session4.json";
  const RunResult r = RunThrowcam("identify " + study + " --align --flights " + capture +
                                  " --out " + (work_ / "id").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("fit residual: median"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gravity the flights imply"), std::string::npos) << r.out;
  const std::string fragment = ReadFile(work_ / "id" / "identified.yaml");
  EXPECT_NE(fragment.find("launch:\n  position_m:"), std::string::npos) << fragment;
  EXPECT_GE(ReadCsv(work_ / "id" / "flights.csv").size(), 16u);
  const fs::path odd = work_ / "capture.c3d";
  std::ofstream(odd) << "binary";
  const RunResult refused = RunThrowcam("identify " + study + " --flights " + odd.string() +
                                        " --out " + (work_ / "no").string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find(odd.string() + ": a recording is .json or .tsv"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(work_ / "no"));
}

TEST_F(Cli, ParamsListsEveryStudyParameter) {
  const RunResult r = RunThrowcam("params");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("| `object.radius_m` | number | required | > 0 |"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("`cameras[].look_at_m`"), std::string::npos);
  // Every parameter of the resolved study has its row (the docs site's parameter page is this
  // output, generated by scripts/docs.sh).
  for (const char* row : {"`rig.time.trigger`", "`planner.pose_tolerance", "`prediction.observed_frames`"}) {
    EXPECT_NE(r.out.find(row), std::string::npos) << row;
  }
}

}  // namespace

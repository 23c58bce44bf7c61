#include "studies/image_header.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace throwcam {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("throwcam_header_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// The size each header declares is the size OpenCV wrote, for every format read.
TEST(ImageHeader, ReadsTheSizeOpenCvWrites) {
  const cv::Mat image(37, 53, CV_8UC3, cv::Scalar(10, 200, 30));
  for (const char* ext : {".png", ".jpg", ".bmp", ".ppm", ".pgm"}) {
    const fs::path path = Scratch(std::string("a") + ext);
    cv::Mat written = image;
    if (std::string(ext) == ".pgm") cv::extractChannel(image, written, 0);
    ASSERT_TRUE(cv::imwrite(path.string(), written)) << ext;
    const std::optional<ImageHeader> h = ReadImageHeader(path.string());
    ASSERT_TRUE(h.has_value()) << ext;
    EXPECT_EQ(h->width_px, 53) << ext;
    EXPECT_EQ(h->height_px, 37) << ext;
  }
}

// A JPEG whose frame header comes after long application segments (EXIF, ICC) is still read
// from its header alone.
TEST(ImageHeader, JpegSegmentsBeforeTheFrameAreSkipped) {
  const fs::path plain = Scratch("b.jpg");
  ASSERT_TRUE(cv::imwrite(plain.string(), cv::Mat(21, 17, CV_8UC3, cv::Scalar(1, 2, 3))));
  std::ifstream in(plain, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string app(4 + 60000, 'x');
  app[0] = '\xFF';
  app[1] = '\xE1';
  app[2] = static_cast<char>((60002 >> 8) & 0xFF);
  app[3] = static_cast<char>(60002 & 0xFF);
  const fs::path padded = Scratch("c.jpg");
  std::ofstream(padded, std::ios::binary) << bytes.substr(0, 2) << app << app << bytes.substr(2);
  const std::optional<ImageHeader> h = ReadImageHeader(padded.string());
  ASSERT_TRUE(h.has_value());
  EXPECT_EQ(h->format, "JPEG");
  EXPECT_EQ(h->width_px, 17);
  EXPECT_EQ(h->height_px, 21);
  EXPECT_EQ(cv::imread(padded.string()).cols, 17) << "the padded file is a valid JPEG";
}

TEST(ImageHeader, OtherFilesAndCutHeadersAreNone) {
  const fs::path text = Scratch("d.png");
  std::ofstream(text) << "not an image";
  EXPECT_FALSE(ReadImageHeader(text.string()).has_value());
  EXPECT_FALSE(ReadImageHeader(Scratch("missing.png").string()).has_value());
  const fs::path cut = Scratch("e.png");
  std::ofstream(cut, std::ios::binary) << std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIH", 14);
  EXPECT_FALSE(ReadImageHeader(cut.string()).has_value());
  const fs::path pnm = Scratch("f.ppm");
  std::ofstream(pnm) << "P6\n# a comment\n123456789012345 4\n255\n";
  EXPECT_FALSE(ReadImageHeader(pnm.string()).has_value()) << "a size of 15 digits";
}

}  // namespace
}  // namespace throwcam

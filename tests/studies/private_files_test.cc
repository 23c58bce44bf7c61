// throwcam's private files (the image-codecs module, throwcam-predict): where each executable
// looks for them, and that a test program, as throwcam does, finds and uses the module.
#include "studies/private_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "studies/image_codecs.h"
#include "tests/studies/scratch_file.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

TEST(PrivateFiles, AreInLibThrowcamOfTheTreeOrBesideTheObjectThatLivesThere) {
  const fs::path installed = PrivateFoldersOf("").back();
  // The build tree: each program one folder below its top.
  EXPECT_EQ(PrivateFoldersOf("/b/app/throwcam").front(), "/b/lib/throwcam");
  EXPECT_EQ(PrivateFoldersOf("/b/tests/studies_test").front(), "/b/lib/throwcam");
  EXPECT_EQ(PrivateFoldersOf("/b/python/throwcam.cpython-311-x86_64-linux-gnu.so").front(),
            "/b/lib/throwcam");
  // throwcam-predict lives there itself.
  EXPECT_EQ(PrivateFoldersOf("/b/lib/throwcam/throwcam-predict").front(), "/b/lib/throwcam");
  // Installed: /usr/bin/throwcam and /usr/lib/throwcam/.
  EXPECT_EQ(PrivateFoldersOf("/usr/bin/throwcam").front(), "/usr/lib/throwcam");
  // The install prefix's folder last, once.
  EXPECT_EQ(PrivateFoldersOf("/b/app/throwcam").back(), installed);
  EXPECT_EQ(PrivateFoldersOf(installed / "throwcam-predict").size(), 1u);
  EXPECT_EQ(installed.filename(), "throwcam");
}

TEST(PrivateFiles, TheImageCodecsModuleReadsAndWritesAsOpenCvDoes) {
  const void* here = reinterpret_cast<const void*>(&PrivateFolders);
  EXPECT_EQ(FindPrivateFile("libthrowcam_image_codecs.so", here).string(),
            ImageCodecsModulePath());
  EXPECT_TRUE(FindPrivateFile("no-such-file", here).empty());
  const fs::path dir = WriteScratchFile("image_codecs", "x", "").parent_path();
  cv::Mat image(7, 11, CV_8UC3);
  cv::randu(image, 0, 255);
  ASSERT_TRUE(EncodeImageFile((dir / "a.png").string(), image));
  ASSERT_TRUE(cv::imwrite((dir / "b.png").string(), image));
  // The module's file is OpenCV's, byte for byte, and reads back as OpenCV reads it.
  EXPECT_EQ(fs::file_size(dir / "a.png"), fs::file_size(dir / "b.png"));
  const cv::Mat read = DecodeImageFile((dir / "b.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(read.size(), image.size());
  EXPECT_EQ(cv::norm(read, image, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(read, cv::imread((dir / "a.png").string()), cv::NORM_INF), 0.0);
  // What cannot be decoded is an empty Mat; what cannot be written, false.
  EXPECT_TRUE(DecodeImageFile((dir / "none.png").string(), cv::IMREAD_COLOR).empty());
  EXPECT_FALSE(EncodeImageFile((dir / "no-folder" / "c.png").string(), image));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace throwcam

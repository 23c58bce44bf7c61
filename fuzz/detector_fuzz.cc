// libFuzzer target: the ball detector (paper's and refined) on arbitrary images. The first
// bytes choose the size (up to 160 x 120) and the method; the rest are the frame's pixels over
// a fixed textured background. Every outcome must be a status, never a crash.
#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>

#include "imaging/detector.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const int width = 8 + data[0] % 153, height = 8 + data[1] % 113;
  const bool paper = (data[2] & 1) != 0, moments = (data[2] & 2) != 0;
  cv::Mat background(height, width, CV_8UC3), frame(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      background.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(40 + (x * 7 + y * 3) % 60),
                                                 static_cast<uchar>(50 + (x * 5) % 40),
                                                 static_cast<uchar>(60 + (y * 11) % 50));
    }
  }
  const std::size_t pixels = static_cast<std::size_t>(width) * height * 3;
  for (std::size_t i = 0; i < pixels; ++i) {
    frame.data[i] = size > 3 ? data[3 + i % (size - 3)] : background.data[i];
  }
  throwcam::DetectorOptions options;
  options.method = paper ? throwcam::DetectorMethod::kPaper : throwcam::DetectorMethod::kRefined;
  options.refinement = moments ? throwcam::Refinement::kMoments : throwcam::Refinement::kEdgeEllipse;
  const throwcam::BallDetector detector(background, options);
  (void)detector.Detect(frame);
  (void)detector.Detect(background);
  return 0;
}

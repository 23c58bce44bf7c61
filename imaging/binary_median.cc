#include "imaging/binary_median.h"

#include <opencv2/imgproc.hpp>

#include "core/check.h"

namespace throwcam {

cv::Mat BinaryMedian(const cv::Mat& mask, int kernel) {
  THROWCAM_CHECK(mask.type() == CV_8U && kernel >= 1 && kernel % 2 == 1,
                 "a binary median needs an 8-bit mask and an odd kernel, got kernel", kernel);
  const int r = kernel / 2;
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, r, r, r, r, cv::BORDER_REPLICATE | cv::BORDER_ISOLATED);
  cv::Mat sums;
  cv::integral(padded, sums, CV_32S);
  // The median of kernel^2 values of 0 and 255 is 255 where more than half are.
  const int majority = (kernel * kernel / 2 + 1) * 255;
  cv::Mat out(mask.size(), CV_8U);
  for (int y = 0; y < mask.rows; ++y) {
    const int* top = sums.ptr<int>(y);
    const int* bottom = sums.ptr<int>(y + kernel);
    auto* o = out.ptr<uchar>(y);
    for (int x = 0; x < mask.cols; ++x) {
      const int count = bottom[x + kernel] - bottom[x] - top[x + kernel] + top[x];
      o[x] = count >= majority ? 255 : 0;
    }
  }
  return out;
}

}  // namespace throwcam

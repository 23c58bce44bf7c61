#include "imaging/foreground.h"

#include <algorithm>
#include <cstdlib>

#include "core/check.h"

namespace throwcam {

cv::Mat ChangedPixels(const cv::Mat& whole, const cv::Mat& background, const cv::Rect& region,
                      int threshold_dn, cv::Rect* changed) {
  THROWCAM_CHECK(whole.type() == CV_8UC3 && background.type() == CV_8UC3 &&
                     whole.size() == background.size(),
                 "a frame and its background must be 8-bit BGR of one size");
  THROWCAM_CHECK((region & cv::Rect(0, 0, whole.cols, whole.rows)) == region,
                 "the region must lie inside the frame");
  const cv::Mat frame = whole(region);
  cv::Mat mask(frame.size(), CV_8U);
  const int t = threshold_dn;
  int x0 = frame.cols;
  int x1 = -1;
  int y0 = frame.rows;
  int y1 = -1;
  for (int y = 0; y < frame.rows; ++y) {
    const auto* a = frame.ptr<uchar>(y);
    const auto* b = background.ptr<uchar>(y + region.y) + 3 * region.x;
    auto* m = mask.ptr<uchar>(y);
    int any = 0;
    for (int x = 0; x < frame.cols; ++x) {
      const int d0 = std::abs(a[3 * x] - b[3 * x]);
      const int d1 = std::abs(a[3 * x + 1] - b[3 * x + 1]);
      const int d2 = std::abs(a[3 * x + 2] - b[3 * x + 2]);
      m[x] = std::max(d0, std::max(d1, d2)) > t ? 255 : 0;
      any |= m[x];
    }
    if (any == 0) continue;
    y0 = std::min(y0, y);
    y1 = y;
    int first = 0;
    while (m[first] == 0) ++first;
    int last = frame.cols - 1;
    while (m[last] == 0) --last;
    x0 = std::min(x0, first);
    x1 = std::max(x1, last);
  }
  *changed = y1 < 0 ? cv::Rect() : cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
  return mask;
}

}  // namespace throwcam

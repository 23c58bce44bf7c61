// The first stage of finding anything in a frame, shared by the ball's detector and a part's
// silhouette: the pixels that differ from the empty scene. The second, the blobs they form, is
// imaging/blobs.h.
#pragma once

#include <opencv2/core.hpp>

namespace throwcam {

// The pixels of `region` of `frame` where any channel differs from `background` by more than
// `threshold_dn` (255 there, 0 elsewhere; the region's size), and in `changed` the smallest
// rectangle holding them, in the region's coordinates (empty when none do). Both images 8-bit
// BGR of one size; `region` inside them.
cv::Mat ChangedPixels(const cv::Mat& frame, const cv::Mat& background, const cv::Rect& region,
                      int threshold_dn, cv::Rect* changed);

}  // namespace throwcam

// The median filter of a binary mask (0 or 255): the majority of each k x k neighbourhood,
// counted from an integral image, with the image's edge replicated as cv::medianBlur does.
// The same mask as cv::medianBlur's, at a fraction of its cost on small masks.
#pragma once

#include <opencv2/core.hpp>

namespace throwcam {

// Precondition: `mask` is CV_8U holding only 0 and 255; `kernel` odd and >= 1.
cv::Mat BinaryMedian(const cv::Mat& mask, int kernel);

}  // namespace throwcam

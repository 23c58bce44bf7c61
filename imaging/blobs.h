// The 8-connected blobs of a binary mask (non-zero pixels), with their areas, boxes and
// centroids: what cv::connectedComponentsWithStats gives, without its per-call cost (it hands
// even a 40 x 40 mask to the thread pool: 17 us against 2 us here), for the small masks the
// detector labels around a ball.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/types.h"

namespace throwcam {

struct Blob {
  int label = 0;  // its value in the labels image (1, 2, ... in the order the scan meets them)
  int area = 0;   // pixels
  cv::Rect box;   // the smallest rectangle holding them
  Vec2 centroid = Vec2::Zero();  // the mean of their pixel coordinates
};

// Precondition: `mask` is CV_8U. `labels`, when given, receives a CV_32S image of the mask's
// size: 0 on the background, the blob's label on each of its pixels.
std::vector<Blob> ConnectedBlobs(const cv::Mat& mask, cv::Mat* labels = nullptr);

}  // namespace throwcam

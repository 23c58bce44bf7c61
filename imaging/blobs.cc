#include "imaging/blobs.h"

#include <algorithm>

#include "core/check.h"

namespace throwcam {

namespace {

int Root(std::vector<int>& parent, int a) {
  while (parent[static_cast<size_t>(a)] != a) {
    int& up = parent[static_cast<size_t>(a)];
    up = parent[static_cast<size_t>(up)];  // path halving
    a = up;
  }
  return a;
}

void Join(std::vector<int>& parent, int a, int b) {
  a = Root(parent, a);
  b = Root(parent, b);
  if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
}

}  // namespace

std::vector<Blob> ConnectedBlobs(const cv::Mat& mask, cv::Mat* labels_out) {
  THROWCAM_CHECK(mask.type() == CV_8U, "blobs need an 8-bit mask");
  cv::Mat labels(mask.size(), CV_32S, cv::Scalar(0));
  // First pass: provisional labels from the neighbours already scanned (W, NW, N, NE), their
  // equivalences in a union-find forest whose roots are the smallest label of each set.
  std::vector<int> parent = {0};
  for (int y = 0; y < mask.rows; ++y) {
    const uchar* m = mask.ptr<uchar>(y);
    int* l = labels.ptr<int>(y);
    const int* up = y > 0 ? labels.ptr<int>(y - 1) : nullptr;
    for (int x = 0; x < mask.cols; ++x) {
      if (m[x] == 0) continue;
      int label = 0;
      auto meet = [&](int neighbour) {
        if (neighbour == 0) return;
        if (label == 0) {
          label = neighbour;
        } else if (neighbour != label) {
          Join(parent, label, neighbour);
        }
      };
      if (x > 0) meet(l[x - 1]);
      if (up != nullptr) {
        if (x > 0) meet(up[x - 1]);
        meet(up[x]);
        if (x + 1 < mask.cols) meet(up[x + 1]);
      }
      if (label == 0) {
        label = static_cast<int>(parent.size());
        parent.push_back(label);
      }
      l[x] = label;
    }
  }
  // Second pass: each set's final label, in the order the scan meets the sets, and the stats.
  std::vector<int> final_label(parent.size(), 0);
  std::vector<Blob> blobs;
  struct Sums {
    int x0, y0, x1, y1;
    double sx, sy;
  };
  std::vector<Sums> sums;
  for (int y = 0; y < mask.rows; ++y) {
    int* l = labels.ptr<int>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (l[x] == 0) continue;
      const auto root = static_cast<size_t>(Root(parent, l[x]));
      if (final_label[root] == 0) {
        blobs.push_back(Blob{static_cast<int>(blobs.size()) + 1, 0, {}, Vec2::Zero()});
        sums.push_back({x, y, x, y, 0.0, 0.0});
        final_label[root] = static_cast<int>(blobs.size());
      }
      const int label = final_label[root];
      l[x] = label;
      Blob& b = blobs[static_cast<size_t>(label - 1)];
      Sums& s = sums[static_cast<size_t>(label - 1)];
      ++b.area;
      s.x0 = std::min(s.x0, x);
      s.x1 = std::max(s.x1, x);
      s.y1 = y;  // rows are scanned in order
      s.sx += x;
      s.sy += y;
    }
  }
  for (size_t i = 0; i < blobs.size(); ++i) {
    const Sums& s = sums[i];
    blobs[i].box = cv::Rect(s.x0, s.y0, s.x1 - s.x0 + 1, s.y1 - s.y0 + 1);
    blobs[i].centroid = Vec2(s.sx / blobs[i].area, s.sy / blobs[i].area);
  }
  if (labels_out != nullptr) *labels_out = labels;
  return blobs;
}

}  // namespace throwcam

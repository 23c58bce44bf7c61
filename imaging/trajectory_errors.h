// The paper's error measures of a reconstructed trajectory: per-frame Euclidean error
// (Eq. 3.1), their sum over the frames (Eq. 3.2) and over the four sub-trajectories of
// Algorithm 2 (Eq. 3.3-3.6): with n frames and n_t = floor(n / 4), frames 1..n_t+1, then n_t
// frames each (for 17 frames: 1-5, 6-9, 10-13, 14-17).
#pragma once

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace throwcam {

// [begin, end) frame indices (0-based) of the four sub-trajectories of n frames.
std::array<std::pair<int, int>, 4> SubTrajectoryRanges(int frames);

struct TrajectoryErrors {
  double total_mm = 0.0;                        // Eq. 3.2 over the reconstructed frames
  std::array<double, 4> sub_mm = {0, 0, 0, 0};  // Eq. 3.3-3.6
  int lost_frames = 0;                          // frames no camera set could reconstruct
};

// `error_mm[k]` empty: frame k was lost (not reconstructed); it adds nothing to the sums and
// is counted in lost_frames.
TrajectoryErrors SumTrajectoryErrors(const std::vector<std::optional<double>>& error_mm);

}  // namespace throwcam

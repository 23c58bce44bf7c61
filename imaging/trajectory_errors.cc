#include "imaging/trajectory_errors.h"

namespace throwcam {

std::array<std::pair<int, int>, 4> SubTrajectoryRanges(int frames) {
  const int nt = frames / 4;
  // Algorithm 2: last frames of the sub-trajectories are n_t + 1, 2 n_t + 1, 3 n_t + 1, n.
  return {{{0, nt + 1}, {nt + 1, 2 * nt + 1}, {2 * nt + 1, 3 * nt + 1}, {3 * nt + 1, frames}}};
}

TrajectoryErrors SumTrajectoryErrors(const std::vector<std::optional<double>>& error_mm) {
  TrajectoryErrors out;
  const int n = static_cast<int>(error_mm.size());
  const auto ranges = SubTrajectoryRanges(n);
  for (int k = 0; k < n; ++k) {
    const auto& e = error_mm[static_cast<size_t>(k)];
    if (!e) {
      ++out.lost_frames;
      continue;
    }
    out.total_mm += *e;
    for (size_t s = 0; s < 4; ++s) {
      if (k >= ranges[s].first && k < ranges[s].second) out.sub_mm[s] += *e;
    }
  }
  return out;
}

}  // namespace throwcam

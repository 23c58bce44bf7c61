#include "planner/grid_search.h"

#include <cmath>
#include <set>
#include <tuple>

#include "core/check.h"
#include "core/parallel.h"

namespace throwcam {

double GridPointCount(const Vec3& lo_m, const Vec3& hi_m, int spacing_mm) {
  THROWCAM_CHECK(spacing_mm > 0, "spacing_mm =", spacing_mm);
  double count = 1.0;
  for (int c = 0; c < 3; ++c) {
    const long lo = std::lround(lo_m[c] * 1000.0), hi = std::lround(hi_m[c] * 1000.0);
    count *= hi < lo ? 0.0 : static_cast<double>((hi - lo) / spacing_mm + 1);
  }
  return count;
}

std::vector<Vec3> GridPoints(const Vec3& lo_m, const Vec3& hi_m, int spacing_mm) {
  THROWCAM_CHECK(spacing_mm > 0, "spacing_mm =", spacing_mm);
  std::array<long, 3> lo{};
  std::array<long, 3> hi{};
  for (int c = 0; c < 3; ++c) {
    lo[static_cast<size_t>(c)] = std::lround(lo_m[c] * 1000.0);
    hi[static_cast<size_t>(c)] = std::lround(hi_m[c] * 1000.0);
  }
  std::vector<Vec3> points;
  // The paper's loop order: x outermost, then y, then z.
  for (long x = lo[0]; x <= hi[0]; x += spacing_mm) {
    for (long y = lo[1]; y <= hi[1]; y += spacing_mm) {
      for (long z = lo[2]; z <= hi[2]; z += spacing_mm) {
        points.emplace_back(static_cast<double>(x) / 1000.0, static_cast<double>(y) / 1000.0,
                            static_cast<double>(z) / 1000.0);
      }
    }
  }
  return points;
}

std::array<int, 4> BestPerSubTrajectory(const std::vector<GridRecord>& records) {
  std::array<int, 4> best = {-1, -1, -1, -1};
  for (size_t s = 0; s < 4; ++s) {
    for (size_t i = 0; i < records.size(); ++i) {
      if (records[i].feasibility != Feasibility::kOk) continue;
      const int b = best[s];
      if (b < 0 || records[i].value.sub_mm[s] < records[static_cast<size_t>(b)].value.sub_mm[s]) {
        best[s] = static_cast<int>(i);
      }
    }
  }
  return best;
}

std::vector<GridRecord> CaptureTrajectories(const std::vector<Vec3>& points, int stage,
                                            const PlacementScore& score, int threads) {
  std::vector<GridRecord> records(points.size());
  ParallelFor(static_cast<int>(points.size()), threads, [&](int i, int) {
    GridRecord r = score(points[static_cast<size_t>(i)]);
    r.stage = stage;
    records[static_cast<size_t>(i)] = r;
  });
  return records;
}

namespace {

int CountFeasible(const std::vector<GridRecord>& records) {
  int n = 0;
  for (const GridRecord& r : records) n += r.feasibility == Feasibility::kOk ? 1 : 0;
  return n;
}

// Points of a grid of `spacing_mm` within +/- spacing around each centre, each point once.
std::vector<Vec3> Neighbourhoods(const std::vector<Vec3>& centres, int spacing_mm) {
  std::vector<Vec3> points;
  std::set<std::tuple<long, long, long>> seen;
  const double d = spacing_mm / 1000.0;
  for (const Vec3& c : centres) {
    for (const Vec3& p : GridPoints(c - Vec3(d, d, d), c + Vec3(d, d, d), spacing_mm)) {
      const auto key = std::make_tuple(std::lround(p.x() * 1000), std::lround(p.y() * 1000),
                                       std::lround(p.z() * 1000));
      if (seen.insert(key).second) points.push_back(p);
    }
  }
  return points;
}

}  // namespace

GridSearchResult PaperGridSearch(const PlannerOptions& options, const PlacementScore& score,
                                 int threads) {
  GridSearchResult out;
  const int spacings[3] = {500, 250, 100};
  std::vector<Vec3> points = GridPoints(options.box_min_m, options.box_max_m, spacings[0]);
  for (int stage = 0; stage < 3; ++stage) {
    const std::vector<GridRecord> stage_records =
        CaptureTrajectories(points, stage, score, threads);
    out.evaluations += CountFeasible(stage_records);
    const size_t first = out.records.size();
    out.records.insert(out.records.end(), stage_records.begin(), stage_records.end());
    const std::array<int, 4> best = BestPerSubTrajectory(stage_records);
    for (size_t s = 0; s < 4; ++s) {
      out.best[s] = best[s] < 0 ? -1 : static_cast<int>(first) + best[s];
    }
    if (stage == 2) break;
    // Algorithm 1, steps 5 and 8: the next grid around each of the four best positions. The
    // paper repeats a position that is best for several sub-trajectories; it is scored once.
    std::vector<Vec3> centres;
    for (int b : best) {
      if (b >= 0) centres.push_back(stage_records[static_cast<size_t>(b)].position_m);
    }
    if (centres.empty()) break;
    points = Neighbourhoods(centres, spacings[stage + 1]);
  }
  return out;
}

GridSearchResult DenseGridSearch(const PlannerOptions& options, int spacing_mm,
                                 const PlacementScore& score, int threads) {
  GridSearchResult out;
  out.records = CaptureTrajectories(GridPoints(options.box_min_m, options.box_max_m, spacing_mm), 0,
                                    score, threads);
  out.evaluations = CountFeasible(out.records);
  out.best = BestPerSubTrajectory(out.records);
  return out;
}

}  // namespace throwcam

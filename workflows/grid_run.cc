#include "workflows/grid_run.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>

#include "studies/csv_table.h"
#include "workflows/catch_error.h"
#include "studies/text_file.h"
#include "studies/yaml_archive.h"
#include "workflows/checkpoint.h"
#include "workflows/observe.h"
#include "workflows/planning.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

// A shard's records at full precision, so that merging reproduces one run exactly.
constexpr const char* kShardHeader =
    "point,feasibility,total_error_mm,sub1_error_mm,sub2_error_mm,sub3_error_mm,sub4_error_mm,"
    "lost_frames";

// ",total,sub1,...,sub4,lost" at full precision for a scored point, empty fields otherwise:
// the value columns of the checkpoint and of a shard table.
std::string ValueFields(const GridRecord& r) {
  if (r.feasibility != Feasibility::kOk) return ",,,,,,";
  std::string fields = "," + ExactNumber(r.value.total_mm);
  for (double e : r.value.sub_mm) fields += "," + ExactNumber(e);
  return fields + "," + ExactNumber(r.value.lost_frames);
}

std::optional<Feasibility> ParseFeasibility(const std::string& text) {
  for (Feasibility f : {Feasibility::kOk, Feasibility::kOutsideBox, Feasibility::kInKeepOut,
                        Feasibility::kTooCloseToFlight, Feasibility::kTooCloseToCatch,
                        Feasibility::kSeesTooLittle, Feasibility::kTooCloseToPlant}) {
    if (text == ToString(f)) return f;
  }
  return std::nullopt;
}

// Every scored point of a grid run, appended to CHECKPOINT/points.csv as it is scored (full
// precision), so that a resumed run scores each point once however often it is killed. Its
// lines are split by hand, not read as a CsvTable: a line a kill cut short is skipped.
class PointCache {
 public:
  PointCache(const CheckpointDir& dir) {
    if (!dir.enabled()) return;
    path_ = dir.path() / "points.csv";
    if (dir.resumed()) Load();
    out_.open(path_, std::ios::app);
  }
  std::optional<GridRecord> Find(const Vec3& p) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = cached_.find(KeyOf(p));
    if (it == cached_.end()) return std::nullopt;
    GridRecord r = it->second;
    r.position_m = p;
    return r;
  }
  void Add(const GridRecord& r) {
    if (path_.empty()) return;
    const Key k = KeyOf(r.position_m);
    const std::string line = std::to_string(k[0]) + "," + std::to_string(k[1]) + "," +
                             std::to_string(k[2]) + "," + ToString(r.feasibility) + ValueFields(r) +
                             ",end";  // "end" marks a whole line
    const std::lock_guard<std::mutex> lock(mutex_);
    out_ << line << "\n" << std::flush;
  }

 private:
  using Key = std::array<long long, 3>;  // micrometres
  static Key KeyOf(const Vec3& p) {
    return {std::llround(p.x() * 1e6), std::llround(p.y() * 1e6), std::llround(p.z() * 1e6)};
  }
  void Load() {
    std::ifstream in(path_);
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> f;
      std::stringstream fields(line);
      for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
      if (f.size() != 11 || f[10] != "end") continue;  // a line cut by the kill
      const std::optional<Feasibility> feasibility = ParseFeasibility(f[3]);
      if (!feasibility) continue;
      try {
        GridRecord r;
        const Key k = {std::stoll(f[0]), std::stoll(f[1]), std::stoll(f[2])};
        r.feasibility = *feasibility;
        if (r.feasibility == Feasibility::kOk) {
          r.value.total_mm = std::stod(f[4]);
          for (size_t s = 0; s < 4; ++s) r.value.sub_mm[s] = std::stod(f[5 + s]);
          r.value.lost_frames = std::stod(f[9]);
        }
        cached_[k] = r;
      } catch (const std::exception&) {
      }
    }
  }
  fs::path path_;
  std::map<Key, GridRecord> cached_;
  mutable std::mutex mutex_;
  std::ofstream out_;
};

// Scores grid points: the placement constraints, then the objective of the camera aimed at the
// launch point, through the checkpoint cache.
class PointScorer {
 public:
  PointScorer(const Study& study, const GridRunOptions& options, long expected_points)
      : study_(study),
        options_(options),
        objective_(MakeObjective(study)),
        constraints_(MakeConstraints(study)),
        checkpoint_(options.checkpoint,
                    ResolvedStudyYaml(study) + "# sensor: " +
                        std::string(ToString(options.sensor)) + "\n",
                    options.resume),
        cache_(checkpoint_),
        progress_(options.progress, "grid", expected_points) {}

  GridRecord operator()(const Vec3& p) {
    progress_.Tick();
    if (std::optional<GridRecord> known = cache_.Find(p)) return *known;
    const GridRecord r = Score(p);
    cache_.Add(r);
    return r;
  }

 private:
  GridRecord Score(const Vec3& p) const {
    GridRecord r;
    r.position_m = p;
    // Position first: the launch point, where no aim is possible, is on the grid.
    r.feasibility = constraints_.CheckPosition(p);
    if (r.feasibility != Feasibility::kOk) return r;
    Camera camera;
    camera.name = "grid";
    camera.intrinsics = Intrinsics::Ideal(study_.sensor);
    camera.pose = CameraPose::LookAt(p, study_.launch.nominal.position_m);
    r.feasibility = constraints_.Check(camera);
    if (r.feasibility != Feasibility::kOk) return r;
    r.value = options_.sensor == SensorKind::kAnalytic ? objective_->Evaluate({camera})
                                                       : ImagePipelineValue(study_, camera);
    return r;
  }

  const Study& study_;
  const GridRunOptions& options_;
  std::unique_ptr<Objective> objective_;
  PlanningConstraints constraints_;
  CheckpointDir checkpoint_;
  PointCache cache_;
  ProgressCounter progress_;
};

int BestTotal(const GridSearchResult& result, const Study& study) {
  int best = -1;
  for (size_t i = 0; i < result.records.size(); ++i) {
    const GridRecord& r = result.records[i];
    if (r.feasibility != Feasibility::kOk) continue;
    if (best < 0 || r.value.total_mm < result.records[static_cast<size_t>(best)].value.total_mm) {
      best = static_cast<int>(i);
    }
  }
  if (best < 0) {
    throw InputError(study.Where("planner"),
                     "no grid position is feasible: widen the search box or relax the "
                     "keep-outs and clearances");
  }
  return best;
}

GridRun Finish(const Study& study, GridSearchResult result, int spacing_mm) {
  GridRun run;
  run.result = std::move(result);
  run.spacing_mm = spacing_mm;
  run.objective_throws = ObjectiveThrowCount(study);
  run.aim_m = study.launch.nominal.position_m;
  run.best_total = BestTotal(run.result, study);
  return run;
}

std::vector<Vec3> DensePoints(const Study& study, int spacing_mm) {
  return GridPoints(study.planner.box_min_m, study.planner.box_max_m, spacing_mm);
}

// A shard's records into their places among the whole grid's.
void ReadShardTable(const fs::path& file, std::vector<std::optional<GridRecord>>& records) {
  const CsvTable shard = CsvTable::Read(file);
  const size_t c_point = shard.Column("point");
  const size_t c_feasibility = shard.Column("feasibility");
  const size_t c_total = shard.Column("total_error_mm");
  const size_t c_lost = shard.Column("lost_frames");
  std::array<size_t, 4> c_sub{};
  for (size_t s = 0; s < 4; ++s) c_sub[s] = shard.Column("sub" + std::to_string(s + 1) + "_error_mm");
  for (size_t row = 0; row < shard.rows(); ++row) {
    GridRecord r;
    const long long point = shard.Integer(row, c_point);
    const std::optional<Feasibility> f = ParseFeasibility(shard.Text(row, c_feasibility));
    if (!f) {
      throw InputError(shard.At(row, c_feasibility),
                       "unknown feasibility '" + shard.Text(row, c_feasibility) + "'");
    }
    r.feasibility = *f;
    if (r.feasibility == Feasibility::kOk) {
      r.value.total_mm = shard.Number(row, c_total);
      for (size_t s = 0; s < 4; ++s) r.value.sub_mm[s] = shard.Number(row, c_sub[s]);
      r.value.lost_frames = shard.Number(row, c_lost);
    }
    if (point < 0 || static_cast<size_t>(point) >= records.size() ||
        records[static_cast<size_t>(point)]) {
      throw InputError(shard.At(row, c_point),
                       "grid point " + shard.Text(row, c_point) + " out of range or repeated");
    }
    records[static_cast<size_t>(point)] = r;
  }
}

}  // namespace

std::string GridRun::SearchLabel() const {
  return spacing_mm == 0 ? "paper (500, 250, 100 mm)"
                         : "dense " + std::to_string(spacing_mm) + " mm";
}

ObjectiveValue ImagePipelineValue(const Study& study, const Camera& camera) {
  ObserveOptions options;
  options.sensor = SensorKind::kImage;
  options.throws = ObjectiveThrowCount(study);
  const std::vector<ObservedCamera> cameras = {CandidateCamera(study, camera, 0)};
  return ObservedStudyObjective(study, CamerasOf(cameras), ObserveAll(study, cameras, options));
}

void CheckDenseGridWork(const Study& study, int spacing_mm, double max_work,
                        const std::string& spacing_flag, const std::string& work_flag) {
  const double points =
      GridPointCount(study.planner.box_min_m, study.planner.box_max_m, spacing_mm);
  const int throws = ObjectiveThrowCount(study);
  const double work = points * throws * study.capture.frames;
  if (work <= max_work) return;
  char text[400];
  std::snprintf(text, sizeof(text),
                "a dense grid at %d mm over the search box: %.0f points x %d throws x %d frames "
                "= %.3g camera frames, more than the limit of %.3g (a larger %s, or %s%.0f, "
                "lifts it)",
                spacing_mm, points, throws, study.capture.frames, work, max_work,
                spacing_flag.c_str(), work_flag.c_str(), std::ceil(work));
  throw InputError({spacing_flag, 0, 0}, text);
}

GridRun RunGrid(const Study& study, const GridRunOptions& options) {
  THROWCAM_CHECK(!options.shard.split(), "RunGrid runs the whole grid; use RunGridShard");
  THROWCAM_CHECK(options.spacing_mm == 0 || options.spacing_mm >= 10, "spacing_mm =",
                 options.spacing_mm);
  const long expected =
      options.spacing_mm == 0 ? 600 : static_cast<long>(DensePoints(study, options.spacing_mm).size());
  PointScorer scorer(study, options, expected);
  const PlacementScore score = [&](const Vec3& p) { return scorer(p); };
  GridSearchResult result =
      options.spacing_mm == 0
          ? PaperGridSearch(study.planner, score, options.threads)
          : DenseGridSearch(study.planner, options.spacing_mm, score, options.threads);
  return Finish(study, std::move(result), options.spacing_mm);
}

GridShard RunGridShard(const Study& study, const GridRunOptions& options) {
  THROWCAM_CHECK(options.spacing_mm >= 10, "only a dense grid can be split, spacing_mm =",
                 options.spacing_mm);
  THROWCAM_CHECK(options.shard.index >= 0 && options.shard.index < options.shard.count,
                 "shard", options.shard.index, "of", options.shard.count);
  const std::vector<Vec3> all = DensePoints(study, options.spacing_mm);
  GridShard shard;
  shard.spacing_mm = options.spacing_mm;
  shard.shard = options.shard;
  shard.grid_points = all.size();
  // Points i, i + N, i + 2N, ... of the grid: shards balance, and merge restores the order.
  std::vector<Vec3> mine;
  for (size_t i = static_cast<size_t>(options.shard.index); i < all.size();
       i += static_cast<size_t>(options.shard.count)) {
    mine.push_back(all[i]);
    shard.points.push_back(i);
  }
  PointScorer scorer(study, options, static_cast<long>(mine.size()));
  shard.records = CaptureTrajectories(
      mine, 0, [&](const Vec3& p) { return scorer(p); }, options.threads);
  return shard;
}

std::string GridShardTable(const GridShard& shard) {
  std::string text = std::string(kShardHeader) + "\n";
  for (size_t k = 0; k < shard.records.size(); ++k) {
    const GridRecord& r = shard.records[k];
    text += std::to_string(shard.points[k]) + "," + ToString(r.feasibility) + ValueFields(r) + "\n";
  }
  return text;
}

ShardInfo GridShardInfo(const GridShard& shard, int threads) {
  ShardInfo info;
  info.command = "grid";
  info.shard_index = shard.shard.index;
  info.shard_count = shard.shard.count;
  info.items = static_cast<std::int64_t>(shard.grid_points);
  info.options = "spacing_mm=" + std::to_string(shard.spacing_mm);
  info.threads = threads;
  return info;
}

GridMerge MergeGridShards(const ShardSet& set) {
  THROWCAM_CHECK(set.info.command == "grid", "not grid shards:", set.info.command);
  const fs::path& first = set.folders.front();
  const long long spacing = set.IntegerOption("spacing_mm");
  if (spacing < 10 || spacing > 100000) {
    throw InputError(set.Where(), "spacing_mm must be 10 to 100000");
  }
  const auto spacing_mm = static_cast<int>(spacing);
  GridMerge merge{set.study, {}};
  const Study& study = merge.study.study;
  const std::vector<Vec3> points = DensePoints(study, spacing_mm);
  if (static_cast<std::int64_t>(points.size()) != set.info.items) {
    throw InputError({first.string(), 0, 0},
                     "the shards' grid does not fit their study's search box");
  }
  std::vector<std::optional<GridRecord>> records(points.size());
  for (const fs::path& d : set.folders) ReadShardTable(d / "shard.csv", records);
  GridSearchResult result;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!records[i]) {
      throw InputError({first.string(), 0, 0},
                       "grid point " + std::to_string(i) + " is in no shard");
    }
    GridRecord r = *records[i];
    r.position_m = points[i];
    result.records.push_back(r);
    result.evaluations += r.feasibility == Feasibility::kOk ? 1 : 0;
  }
  result.best = BestPerSubTrajectory(result.records);
  merge.run = Finish(study, std::move(result), spacing_mm);
  return merge;
}

}  // namespace throwcam

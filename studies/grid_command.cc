// throwcam grid: the paper's single-camera grid search (Algorithms 1, 2, 4) on the analytic
// error model, or a dense grid at any spacing: the four best positions, one per
// sub-trajectory, with their errors and the number of objective evaluations.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>

#include "dynamics/cvode_integrator.h"
#include "imaging/trajectory_errors.h"
#include "planner/grid_search.h"
#include "studies/command_support.h"
#include "studies/csv.h"
#include "studies/csv_reader.h"
#include "studies/observation.h"
#include "studies/progress.h"
#include "studies/study_loader.h"

namespace throwcam {

namespace {

std::string SearchLabel(int spacing_mm) {
  return spacing_mm == 0 ? "paper (500, 250, 100 mm)"
                         : "dense " + std::to_string(spacing_mm) + " mm";
}

// grid.csv, best.csv, summary.json and study.resolved.yaml of a finished grid: the one writer
// behind `grid` and `merge`, so that a merged grid gives the same files as one run.
void WriteGridResult(const CommonArgs& args, const LoadedStudy& loaded, OutputDir& out,
                     const GridSearchResult& result, int spacing_mm, double wall_s) {
  const Study& study = loaded.study;
  const Vec3 aim = study.launch.nominal.position_m;
  CsvWriter records(
      "stage,x_mm,y_mm,z_mm,feasibility,total_error_mm,sub1_error_mm,sub2_error_mm,"
      "sub3_error_mm,sub4_error_mm,lost_frames");
  int best_total = -1;
  for (size_t i = 0; i < result.records.size(); ++i) {
    const GridRecord& r = result.records[i];
    records.Int(r.stage);
    for (int c = 0; c < 3; ++c) records.Int(std::lround(r.position_m[c] * 1000));
    records.Text(ToString(r.feasibility));
    if (r.feasibility == Feasibility::kOk) {
      records.Fixed(r.value.total_mm, 3);
      for (double e : r.value.sub_mm) records.Fixed(e, 3);
      records.Fixed(r.value.lost_frames, 2);
      if (best_total < 0 ||
          r.value.total_mm < result.records[static_cast<size_t>(best_total)].value.total_mm) {
        best_total = static_cast<int>(i);
      }
    } else {
      for (int k = 0; k < 6; ++k) records.Text("");
    }
    records.EndRow();
  }
  if (best_total < 0) {
    throw InputError(loaded.source.At("planner"),
                     "no grid position is feasible: widen the search box or relax the "
                     "keep-outs and clearances");
  }
  const auto ranges = SubTrajectoryRanges(study.capture.frames);
  CsvWriter best("sub_trajectory,frames,x_mm,y_mm,z_mm,sub_error_mm,total_error_mm");
  nlohmann::json best_json = nlohmann::json::array();
  for (size_t s = 0; s < 4; ++s) {
    const GridRecord& r = result.records[static_cast<size_t>(result.best[s])];
    const std::string frames =
        std::to_string(ranges[s].first + 1) + "-" + std::to_string(ranges[s].second);
    best.Int(static_cast<long long>(s + 1)).Text(frames);
    for (int c = 0; c < 3; ++c) best.Int(std::lround(r.position_m[c] * 1000));
    best.Fixed(r.value.sub_mm[s], 3).Fixed(r.value.total_mm, 3).EndRow();
    best_json.push_back(
        {{"sub_trajectory", s + 1},
         {"frames", frames},
         {"position_mm",
          {std::lround(r.position_m.x() * 1000), std::lround(r.position_m.y() * 1000),
           std::lround(r.position_m.z() * 1000)}},
         {"sub_error_mm", r.value.sub_mm[s]},
         {"total_error_mm", r.value.total_mm}});
  }
  out.WriteText("grid.csv", records.str());
  out.WriteText("best.csv", best.str());
  const GridRecord& top = result.records[static_cast<size_t>(best_total)];
  nlohmann::json summary;
  summary["command"] = "grid";
  summary["study"] = study.name;
  summary["search"] = SearchLabel(spacing_mm);
  summary["evaluations"] = result.evaluations;
  summary["points"] = result.records.size();
  summary["wall_s"] = wall_s;
  summary["objective_throws"] = std::min(study.planner.objective_throws, study.launch.throws);
  summary["total_error_mm"] = top.value.total_mm;
  summary["poses"] = {{{"position_m", {top.position_m.x(), top.position_m.y(), top.position_m.z()}},
                       {"look_at_m", {aim.x(), aim.y(), aim.z()}}}};
  summary["best_per_sub_trajectory"] = best_json;
  WriteStandardFiles(out, study, summary);
  out.Commit();
  if (!args.quiet) {
    std::cout << SearchLabel(spacing_mm) << " grid: " << result.evaluations << " evaluations in "
              << wall_s << " s\n";
    for (const auto& b : best_json) {
      char line[200];
      std::snprintf(line, sizeof(line),
                    "best for frames %-5s: (%5ld, %5ld, %5ld) mm, sub-trajectory error %.2f mm, "
                    "total %.2f mm\n",
                    b["frames"].get<std::string>().c_str(), b["position_mm"][0].get<long>(),
                    b["position_mm"][1].get<long>(), b["position_mm"][2].get<long>(),
                    b["sub_error_mm"].get<double>(), b["total_error_mm"].get<double>());
      std::cout << line;
    }
    char line[160];
    std::snprintf(line, sizeof(line), "best total: (%ld, %ld, %ld) mm, %.2f mm\n",
                  std::lround(top.position_m.x() * 1000), std::lround(top.position_m.y() * 1000),
                  std::lround(top.position_m.z() * 1000), top.value.total_mm);
    std::cout << line << "wrote " << out.final_path().string()
              << "/{grid.csv, best.csv, summary.json, study.resolved.yaml}\n";
  }
}

// A shard's records at full precision, so that merging reproduces one run exactly.
constexpr const char* kShardHeader =
    "point,feasibility,total_error_mm,sub1_error_mm,sub2_error_mm,sub3_error_mm,sub4_error_mm,"
    "lost_frames";

std::string Exact(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

// ",total,sub1,...,sub4,lost" at full precision for a scored point, empty fields otherwise:
// the value columns of the checkpoint and of a shard table.
std::string ValueFields(const GridRecord& r) {
  if (r.feasibility != Feasibility::kOk) return ",,,,,,";
  std::string fields = "," + Exact(r.value.total_mm);
  for (double e : r.value.sub_mm) fields += "," + Exact(e);
  return fields + "," + Exact(r.value.lost_frames);
}

Feasibility ParseFeasibility(const std::string& text, const SourceLocation& where) {
  for (Feasibility f : {Feasibility::kOk, Feasibility::kOutsideBox, Feasibility::kInKeepOut,
                        Feasibility::kTooCloseToFlight, Feasibility::kTooCloseToCatch,
                        Feasibility::kSeesTooLittle}) {
    if (text == ToString(f)) return f;
  }
  throw InputError(where, "unknown feasibility '" + text + "'");
}

// Every scored point of a grid run, appended to OUT.checkpoint/points.csv as it is scored
// (full precision), so that --resume scores each point once however often the run is killed.
class PointCache {
 public:
  PointCache(const std::filesystem::path& dir, bool resume) : path_(dir / "points.csv") {
    if (resume) {
      std::ifstream in(path_);
      for (std::string line; std::getline(in, line);) {
        std::vector<std::string> f;
        std::stringstream fields(line);
        for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
        if (f.size() != 11 || f[10] != "end") continue;  // a line cut by the kill
        try {
          GridRecord r;
          const Key k = {std::stoll(f[0]), std::stoll(f[1]), std::stoll(f[2])};
          r.feasibility = ParseFeasibility(f[3], {path_.string(), 0, 0});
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
    out_.open(path_, std::ios::app);
  }
  size_t size() const { return cached_.size(); }
  std::optional<GridRecord> Find(const Vec3& p) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = cached_.find(KeyOf(p));
    if (it == cached_.end()) return std::nullopt;
    GridRecord r = it->second;
    r.position_m = p;
    return r;
  }
  void Add(const GridRecord& r) {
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
  std::filesystem::path path_;
  std::map<Key, GridRecord> cached_;
  mutable std::mutex mutex_;
  std::ofstream out_;
};

}  // namespace

// The objective measured through the image pipeline: the camera renders and detects the
// objective's throws, and its reconstructions' errors are summed as the analytic ones are.
ObjectiveValue ImagePipelineValue(const Study& study, const Camera& camera, const Vec3& position,
                                  const Vec3& aim) {
  Study one = study;
  CameraSpec spec;
  spec.name = camera.name;
  spec.position_m = position;
  spec.look_at_m = aim;
  one.cameras = {spec};
  one.calibrated.clear();
  ObserveOptions options;
  options.pipeline = "image";
  options.throws = std::min(study.planner.objective_throws, study.launch.throws);
  return ObservedObjective(ObserveThrows(one, {camera}, {0}, options),
                           study.planner.lost_frame_penalty_mm);
}

int RunGrid(const CommonArgs& args, const GridArgs& grid) {
  const auto start = std::chrono::steady_clock::now();
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  if (grid.sensor != "analytic" && grid.sensor != "image") {
    throw InputError({"--sensor", 0, 0}, "must be 'analytic' or 'image'");
  }
  if (grid.spacing_mm != 0 && grid.spacing_mm < 10) {
    throw InputError({"--spacing-mm", 0, 0}, "must be 0 (the paper's stages) or at least 10");
  }
  const bool sharded = grid.shard_count > 1;
  if (sharded && grid.spacing_mm == 0) {
    throw InputError({"--shard", 0, 0},
                     "only a dense grid (--spacing-mm) can be split; the paper's stages depend "
                     "on each other");
  }
  OutputDir out(OutputPathFor(args, study,
                              sharded ? "grid-shard-" + std::to_string(grid.shard_index) + "-of-" +
                                            std::to_string(grid.shard_count)
                                      : "grid"));
  const TrajectoryObjective objective = MakeObjective(study);
  const PlanningConstraints constraints(study.planner, NominalFlight(study, 10),
                                        study.object.radius_m);
  const Vec3 aim = study.launch.nominal.position_m;
  const std::filesystem::path checkpoint = PrepareCheckpoint(
      out, ResolvedStudyYaml(study) + "# sensor: " + grid.sensor + "\n", grid.resume);
  PointCache cache(checkpoint, grid.resume);
  const long expected = grid.spacing_mm == 0
                            ? 600
                            : static_cast<long>(GridPoints(study.planner.box_min_m,
                                                           study.planner.box_max_m, grid.spacing_mm)
                                                    .size() /
                                                static_cast<size_t>(grid.shard_count));
  Progress progress("grid", expected, args.quiet);
  const auto score_point = [&](const Vec3& p) {
    GridRecord r;
    r.position_m = p;
    // Position first: the launch point, where no aim is possible, is on the grid.
    r.feasibility = constraints.CheckPosition(p);
    if (r.feasibility != Feasibility::kOk) return r;
    Camera camera;
    camera.name = "grid";
    camera.intrinsics = Intrinsics::Ideal(study.sensor);
    camera.pose = CameraPose::LookAt(p, aim);
    r.feasibility = constraints.Check(camera);
    if (r.feasibility != Feasibility::kOk) return r;
    if (grid.sensor == "analytic") {
      r.value = objective.Evaluate({camera});
    } else {
      r.value = ImagePipelineValue(study, camera, p, aim);
    }
    return r;
  };
  const PlacementScore score = [&](const Vec3& p) {
    progress.Tick();
    if (std::optional<GridRecord> known = cache.Find(p)) return *known;
    const GridRecord r = score_point(p);
    cache.Add(r);
    return r;
  };
  if (sharded) {
    // Points i, i + N, i + 2N, ... of the grid: shards balance, and merge restores the order.
    const std::vector<Vec3> all =
        GridPoints(study.planner.box_min_m, study.planner.box_max_m, grid.spacing_mm);
    std::vector<Vec3> mine;
    std::vector<size_t> index;
    for (size_t i = static_cast<size_t>(grid.shard_index); i < all.size();
         i += static_cast<size_t>(grid.shard_count)) {
      mine.push_back(all[i]);
      index.push_back(i);
    }
    const std::vector<GridRecord> records = CaptureTrajectories(mine, 0, score, grid.threads);
    std::string text = std::string(kShardHeader) + "\n";
    for (size_t k = 0; k < records.size(); ++k) {
      const GridRecord& r = records[k];
      text += std::to_string(index[k]) + "," + ToString(r.feasibility) + ValueFields(r) + "\n";
    }
    out.WriteText("shard.csv", text);
    nlohmann::json summary;
    summary["command"] = "grid";
    summary["study"] = study.name;
    summary["search"] = SearchLabel(grid.spacing_mm);
    summary["spacing_mm"] = grid.spacing_mm;
    summary["shard"] = {{"index", grid.shard_index}, {"count", grid.shard_count}};
    summary["points"] = records.size();
    summary["grid_points"] = all.size();
    summary["wall_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    WriteStandardFiles(out, study, summary);
    out.Commit();
    std::filesystem::remove_all(checkpoint);
    if (!args.quiet) {
      std::cout << "shard " << grid.shard_index << "/" << grid.shard_count << ": " << records.size()
                << " of " << all.size() << " grid points\nwrote " << out.final_path().string()
                << "/{shard.csv, summary.json, study.resolved.yaml}; join the shards with "
                   "'throwcam merge'\n";
    }
    return 0;
  }
  const GridSearchResult result =
      grid.spacing_mm == 0 ? PaperGridSearch(study.planner, score, grid.threads)
                           : DenseGridSearch(study.planner, grid.spacing_mm, score, grid.threads);
  WriteGridResult(args, loaded, out, result, grid.spacing_mm,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  std::filesystem::remove_all(checkpoint);
  return 0;
}

int RunMerge(const MergeArgs& merge) {
  const auto start = std::chrono::steady_clock::now();
  if (merge.shards.empty()) throw InputError({"merge", 0, 0}, "give the shard folders to join");
  std::string resolved;
  int spacing = 0;
  int count = 0;
  size_t grid_points = 0;
  std::vector<bool> have_shard;
  std::vector<std::optional<GridRecord>> records;
  for (const std::string& dir : merge.shards) {
    const std::filesystem::path d(dir);
    auto read = [&](const std::string& name) {
      std::ifstream in(d / name, std::ios::binary);
      if (!in) throw InputError({(d / name).string(), 0, 0}, "cannot read (not a grid shard?)");
      std::ostringstream text;
      text << in.rdbuf();
      return text.str();
    };
    const std::string summary_text = read("summary.json");
    nlohmann::json summary;
    try {
      summary = nlohmann::json::parse(summary_text);
    } catch (const nlohmann::json::exception&) {
      throw InputError({(d / "summary.json").string(), 0, 0}, "not valid JSON");
    }
    if (!summary.contains("shard")) {
      throw InputError({(d / "summary.json").string(), 0, 0}, "not a grid shard (no 'shard')");
    }
    const std::string this_resolved = read("study.resolved.yaml");
    const int index = summary["shard"]["index"].get<int>();
    if (resolved.empty()) {
      resolved = this_resolved;
      spacing = summary["spacing_mm"].get<int>();
      count = summary["shard"]["count"].get<int>();
      grid_points = summary["grid_points"].get<size_t>();
      have_shard.assign(static_cast<size_t>(count), false);
      records.assign(grid_points, std::nullopt);
    } else if (this_resolved != resolved || summary["spacing_mm"].get<int>() != spacing ||
               summary["shard"]["count"].get<int>() != count) {
      throw InputError({dir, 0, 0}, "this shard is of another study, grid or split");
    }
    if (index < 0 || index >= count || have_shard[static_cast<size_t>(index)]) {
      throw InputError({dir, 0, 0},
                       "shard " + std::to_string(index) + " given twice or out of range");
    }
    have_shard[static_cast<size_t>(index)] = true;
    const CsvTable shard = CsvTable::Read(d / "shard.csv");
    const size_t c_point = shard.Column("point");
    const size_t c_feasibility = shard.Column("feasibility");
    const size_t c_total = shard.Column("total_error_mm");
    const size_t c_lost = shard.Column("lost_frames");
    std::array<size_t, 4> c_sub{};
    for (size_t s = 0; s < 4; ++s)
      c_sub[s] = shard.Column("sub" + std::to_string(s + 1) + "_error_mm");
    for (size_t row = 0; row < shard.rows(); ++row) {
      GridRecord r;
      const long long point = shard.Integer(row, c_point);
      r.feasibility =
          ParseFeasibility(shard.Text(row, c_feasibility), shard.At(row, c_feasibility));
      if (r.feasibility == Feasibility::kOk) {
        r.value.total_mm = shard.Number(row, c_total);
        for (size_t s = 0; s < 4; ++s) r.value.sub_mm[s] = shard.Number(row, c_sub[s]);
        r.value.lost_frames = shard.Number(row, c_lost);
      }
      if (point < 0 || static_cast<size_t>(point) >= grid_points ||
          records[static_cast<size_t>(point)]) {
        throw InputError(shard.At(row, c_point),
                         "grid point " + shard.Text(row, c_point) + " out of range or repeated");
      }
      records[static_cast<size_t>(point)] = r;
    }
  }
  for (int i = 0; i < count; ++i) {
    if (!have_shard[static_cast<size_t>(i)]) {
      throw InputError({"merge", 0, 0}, "shard " + std::to_string(i) + " of " +
                                            std::to_string(count) + " is missing");
    }
  }
  // The study the shards ran, from their resolved copy.
  const LoadedStudy loaded =
      LoadStudyFromString(resolved, merge.shards.front() + "/study.resolved.yaml");
  const std::vector<Vec3> points =
      GridPoints(loaded.study.planner.box_min_m, loaded.study.planner.box_max_m, spacing);
  if (points.size() != grid_points) throw InputError({"merge", 0, 0}, "grid size mismatch");
  GridSearchResult result;
  for (size_t i = 0; i < grid_points; ++i) {
    if (!records[i])
      throw InputError({"merge", 0, 0}, "grid point " + std::to_string(i) + " missing");
    GridRecord r = *records[i];
    r.position_m = points[i];
    result.records.push_back(r);
    result.evaluations += r.feasibility == Feasibility::kOk ? 1 : 0;
  }
  result.best = BestPerSubTrajectory(result.records);
  CommonArgs args;
  args.out_dir = merge.out_dir;
  args.quiet = merge.quiet;
  OutputDir out(OutputPathFor(args, loaded.study, "grid"));
  WriteGridResult(args, loaded, out, result, spacing,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}

}  // namespace throwcam

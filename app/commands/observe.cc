// throwcam observe: watch the study's throws with its cameras through the image pipeline or
// the analytic sensor, reconstruct every frame, and report the paper's errors (Eq. 3.1-3.6).
#include <chrono>
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "studies/csv_writer.h"

namespace throwcam {
namespace {

using Clock = std::chrono::steady_clock;

nlohmann::json ObserveSummaryJson(const Study& study, SensorKind sensor,
                                  const std::vector<std::string>& cameras,
                                  const ObserveSummary& s, int threads, double wall_s) {
  nlohmann::json summary;
  summary["command"] = "observe";
  summary["study"] = study.name;
  summary["sensor"] = ToString(sensor);
  summary["reconstruction"] = ToString(study.imaging.reconstruction);
  summary["detector"] = ToString(study.imaging.detector.method);
  summary["cameras"] = cameras;
  summary["throws"] = s.throws;
  nlohmann::json per_frame = nlohmann::json::array();
  for (const std::optional<double>& e : s.mean_error_mm_per_frame) {
    per_frame.push_back(e ? nlohmann::json(*e) : nlohmann::json(nullptr));
  }
  summary["mean_error_mm_per_frame"] = per_frame;      // Eq. 3.1, averaged over throws
  summary["total_error_mm"] = s.mean.total_mm;         // Eq. 3.2, averaged over throws
  summary["sub_trajectory_error_mm"] = s.mean.sub_mm;  // Eq. 3.3-3.6
  summary["lost_frames"] = s.mean.lost_frames;
  if (s.predicted_total_error_mm) summary["predicted_total_error_mm"] = *s.predicted_total_error_mm;
  summary["threads"] = threads;
  summary["wall_s"] = wall_s;
  return summary;
}

void PrintObserve(const Study& study, const std::vector<std::string>& cameras, SensorKind sensor,
                  const ObserveSummary& s) {
  const bool all = cameras.size() == study.cameras.size();
  std::string names;
  for (const std::string& c : cameras) names += (names.empty() ? "" : ",") + c;
  const TrajectoryErrors& m = s.mean;
  std::cout << Format(
      "observed %d throws with %s (%s pipeline, %s reconstruction)\n"
      "total trajectory error (Eq. 3.2): %.1f mm; sub-trajectories (Eq. 3.3-3.6): "
      "%.1f, %.1f, %.1f, %.1f mm; lost frames: %d\n",
      s.throws, all ? "all cameras" : names.c_str(), std::string(ToString(sensor)).c_str(),
      std::string(ToString(study.imaging.reconstruction)).c_str(), m.total_mm, m.sub_mm[0],
      m.sub_mm[1], m.sub_mm[2], m.sub_mm[3], m.lost_frames);
  if (s.predicted_total_error_mm) {
    std::cout << Format("analytic model's predicted total error: %.1f mm\n",
                        *s.predicted_total_error_mm);
  }
}

// The options every shard of an observe run shares.
// `rigs`: --rigs as given ("study": the study's rig.draws).
std::string ObserveShardOptions(SensorKind sensor, const std::vector<std::string>& cameras,
                                const std::string& rigs) {
  std::string names;
  for (const std::string& c : cameras) names += (names.empty() ? "" : ",") + c;
  return "sensor=" + std::string(ToString(sensor)) + "; cameras=" + names + "; rigs=" + rigs;
}

std::string RigsText(int rigs) { return rigs > 0 ? std::to_string(rigs) : "study"; }

}  // namespace

ObserveSummary WriteObserve(OutputDir& out, const Study& study,
                            const std::vector<std::string>& cameras, const ObserveOptions& options,
                            bool rows, bool shard) {
  const auto start = Clock::now();
  const bool analytic = ObservePredicts(study, options.sensor);
  std::optional<CsvFile> measurements, errors, shard_rows;
  if (rows) {
    measurements.emplace(out.Path("measurements.csv"),
                         "throw,frame,camera,visible,u_px,v_px,radius_px");
    errors.emplace(out.Path("errors.csv"),
                   std::string("throw,frame,x_m,y_m,z_m,est_x_m,est_y_m,est_z_m,error_mm") +
                       (analytic ? ",predicted_error_mm" : ""));
  }
  if (shard) shard_rows.emplace(out.Path("shard.csv"), ObserveShardHeader());
  const ObserveSummary s = ObserveThrows(
      study,
      SelectCameras(study, cameras, [](size_t) { return SourceLocation{"--cameras", 0, 0}; }),
      options, [&](const ThrowObservation& t) {
        if (shard_rows) ObserveShardRows(t, shard_rows->row());
        if (!rows) return;
        for (size_t k = 0; k < t.frames.size(); ++k) {
          const FrameObservation& f = t.frames[k];
          for (const Measurement& m : f.measurements) {
            CsvWriter& row = measurements->row();
            row.Int(t.throw_index).Int(static_cast<long long>(k));
            row.Text(cameras[static_cast<size_t>(m.camera)]).Int(m.visible ? 1 : 0);
            if (m.visible) {
              row.Fixed(m.center_px.x(), 4).Fixed(m.center_px.y(), 4).Fixed(m.radius_px, 4);
            } else {
              row.Text("").Text("").Text("");
            }
            row.EndRow();
          }
          CsvWriter& row = errors->row();
          row.Int(t.throw_index).Int(static_cast<long long>(k));
          for (int c = 0; c < 3; ++c) row.Fixed(t.truth.position_m[k][c], 6);
          if (f.error_mm) {
            for (int c = 0; c < 3; ++c) row.Fixed(f.reconstruction.position_m[c], 6);
            row.Fixed(*f.error_mm, 3);
          } else {
            row.Text("").Text("").Text("").Text("");
          }
          if (analytic) {
            if (f.predicted_error_mm) {
              row.Fixed(*f.predicted_error_mm, 3);
            } else {
              row.Text("");
            }
          }
          row.EndRow();
        }
      });
  if (rows) {
    measurements->Close();
    errors->Close();
  }
  if (shard_rows) shard_rows->Close();
  nlohmann::json summary =
      ObserveSummaryJson(study, options.sensor, cameras, s, options.threads,
                         std::chrono::duration<double>(Clock::now() - start).count());
  if (shard) summary["first_throw"] = options.first_throw;
  WriteStandardFiles(out, study, summary);
  return s;
}

void MergeObserve(const ShardSet& set, OutputDir& out, bool quiet) {
  const auto start = Clock::now();
  const Study& study = set.study.study;
  const std::optional<SensorKind> sensor = ParseEnum<SensorKind>(set.Option("sensor"));
  if (!sensor) throw InputError(set.Where(), "unknown sensor '" + set.Option("sensor") + "'");
  const std::vector<std::string> cameras = SplitList(set.Option("cameras"));
  set.RequireOptions(ObserveShardOptions(*sensor, cameras, set.Option("rigs")));
  for (const char* name : {"measurements.csv", "errors.csv"}) {
    std::ofstream joined(out.Path(name), std::ios::binary);
    JoinShardCsv(set, name, joined);
  }
  const ObserveSummary s = MergeObserveShards(set, ObservePredicts(study, *sensor));
  WriteStandardFiles(out, study,
                     ObserveSummaryJson(study, *sensor, cameras, s, set.info.threads,
                                        std::chrono::duration<double>(Clock::now() - start).count()));
  if (!quiet) PrintObserve(study, cameras, *sensor, s);
}

namespace {

struct ObserveArgs {
  StudyArgs study;
  std::string cameras;
  std::string shard;
  ObserveOptions options;
};

}  // namespace

Command ObserveCommand() {
  return {"observe",
          "watch the throws with the cameras (image pipeline or analytic sensor), reconstruct, "
          "and report the paper's errors",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<ObserveArgs>();
            a->options.threads = 2;
            AddStudyArgs(cmd, a->study);
            AddSensor(cmd, a->options.sensor);
            cmd.add_option("--cameras", a->cameras, "cameras to use, e.g. C1,C3,C4 (default: all)");
            AddThreads(cmd, a->options.threads);
            AddRigs(cmd, a->options.rigs);
            AddShard(cmd, a->shard, "throws");
            return [a] {
              const ShardSpec shard = ParseShard(a->shard);
              CommandRun run(a->study, shard.split() ? shard.FolderName("observe") : "observe");
              const Study& study = run.study();
              const std::vector<std::string> cameras = CameraNames(study, a->cameras);
              ObserveOptions options = a->options;
              options.progress = run.progress();
              if (!shard.split()) {
                const ObserveSummary s = WriteObserve(run.out(), study, cameras, options, true);
                run.Commit();
                if (!run.quiet()) PrintObserve(study, cameras, options.sensor, s);
                run.SayWrote();
                return 0;
              }
              CheckShardItems(shard, study.launch.throws, "throws");
              const auto [first, last] = shard.Block(study.launch.throws);
              options.first_throw = static_cast<int>(first);
              options.throws = static_cast<int>(last - first);
              // The true rigs of the whole run, whichever block of its throws this shard takes.
              options.rig_first = 0;
              options.rig_throws = study.launch.throws;
              WriteObserve(run.out(), study, cameras, options, true, /*shard=*/true);
              ShardInfo info{"observe", shard.index, shard.count, study.launch.throws,
                             ObserveShardOptions(options.sensor, cameras, RigsText(options.rigs)),
                             options.threads};
              WriteShardInfo(run.out(), info, run.quiet(),
                             Format("throws %lld-%lld of %d", static_cast<long long>(first),
                                    static_cast<long long>(last) - 1, study.launch.throws));
              run.Commit();
              run.SayWrote();
              return 0;
            };
          }};
}

}  // namespace throwcam

// Observing a study's throws with cameras: fly each throw, measure every frame with the image
// pipeline or the analytic sensor, reconstruct, compare with the truth; and the paper's errors
// of what was observed (Eq. 3.1-3.6). The core of `observe`, and of the planner's validation,
// the model check, the image-pipeline grid and the prediction dataset.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "dynamics/lane_frame.h"
#include "dynamics/trajectory.h"
#include "imaging/error_budget.h"
#include "imaging/measurement.h"
#include "imaging/reconstruction.h"
#include "imaging/renderer.h"
#include "imaging/sensor_kind.h"
#include "imaging/trajectory_errors.h"
#include "planner/objective.h"
#include "studies/csv_writer.h"
#include "studies/study.h"
#include "workflows/observed_camera.h"
#include "workflows/progress.h"
#include "workflows/shard.h"

namespace throwcam {

struct FrameObservation {
  std::vector<Measurement> measurements;  // one per camera, in the cameras' order
  Reconstruction reconstruction;
  std::optional<double> error_mm;            // Eq. 3.1; empty when not reconstructed
  std::optional<double> predicted_error_mm;  // the analytic model's E|e| (ObservePredicts)
  double predicted_lost_probability = 0.0;   // and its chance that the frame is lost
  // Under a real rig's budget, the E|e| of each source's part alone (ErrorSource order).
  std::optional<std::array<double, kErrorSources>> predicted_by_source_mm;
};

struct ThrowObservation {
  int throw_index = 0;  // in the study
  Trajectory truth;
  std::vector<FrameObservation> frames;
};

struct ObserveOptions {
  SensorKind sensor = SensorKind::kImage;
  int threads = 1;
  int first_throw = 0;  // throws first_throw .. first_throw + throws - 1
  int throws = -1;      // -1: the study's launch.throws
  // Where the study's rig is not ideal, the throws are observed with true rigs drawn within
  // its tolerances (rig.h): throws rig_first .. rig_first + rig_throws - 1 split into `rigs`
  // blocks, each with its own draw (-1: the study's rig.draws; rig_throws -1: the throws this
  // run observes, so that a run's shards, which give the whole run's, draw as one run does).
  int rigs = -1;
  int rig_first = -1;
  int rig_throws = -1;
  // The lane of a plant the throws are thrown in: each is flown in the lane's frame and
  // observed in the plant's, where the cameras and the plant's solids are (lane_frame.h).
  LaneFrame frame;
  ProgressFn progress;
};

// Running means over the observed throws, in the paper's measures.
struct ObserveSummary {
  int throws = 0;
  // Eq. 3.1 per frame, averaged over the throws that reconstructed it (empty: none did).
  std::vector<std::optional<double>> mean_error_mm_per_frame;
  // Eq. 3.2-3.6 averaged over the throws; lost_frames summed over them.
  TrajectoryErrors mean;
  // The analytic model's predicted Eq. 3.2, averaged over the throws (ObservePredicts).
  std::optional<double> predicted_total_error_mm;
};

// The summary's running sums, added to in throw order: the same bytes on any thread count, and
// when merge replays the throws of a split run.
class ObserveAccumulator {
 public:
  ObserveAccumulator(int throws, int frames, bool predicted);
  // Uses each frame's error_mm and predicted_error_mm only.
  void Add(const ThrowObservation& t);
  ObserveSummary Finish();

 private:
  int throws_;
  std::vector<double> frame_sum_;
  std::vector<int> frame_count_;
  ObserveSummary summary_;
};

// shard.csv of a split observe run: one row per frame of each throw, with what the summary
// needs at full precision (ObserveShardHeader, then ObserveShardRows per throw).
std::string ObserveShardHeader();
void ObserveShardRows(const ThrowObservation& t, CsvWriter& rows);
// The summary of the whole run from the shard folders' shard.csv, replayed in throw order;
// InputError at the row when a table is damaged or a throw is missing.
// Whether observe puts the analytic model's forecast beside its errors: with the analytic
// sensor, and with either sensor under a real rig (the model's budget beside the measured).
bool ObservePredicts(const Study& study, SensorKind sensor);

ObserveSummary MergeObserveShards(const ShardSet& set, bool predicted);

// Ball positions over the exposure of frame k, centred on the frame time (straight motion:
// an exposure lasts a few milliseconds); one position without motion blur. `late_s`: the
// camera's exposure that much after the frame time (its clock), at `acceleration`.
std::vector<Vec3> ExposurePositions(const Trajectory& t, int k, const RenderOptions& render,
                                    double late_s = 0.0, const Vec3& acceleration = Vec3::Zero());

// Observes the throws, handing each to `on_throw` in throw order as it is done (streaming:
// memory does not grow with the number of throws), and returns their summary. Deterministic
// in the study seed, whatever `threads`.
ObserveSummary ObserveThrows(const Study& study, std::vector<ObservedCamera> cameras,
                             const ObserveOptions& options,
                             const std::function<void(const ThrowObservation&)>& on_throw);
// The same, every throw kept (for a few throws).
std::vector<ThrowObservation> ObserveAll(const Study& study, std::vector<ObservedCamera> cameras,
                                         const ObserveOptions& options);

// The planner's objective of observed throws: their measured errors, or with `predicted` the
// analytic model's, lost frames at `penalty_mm` (PenalisedObjective).
ObjectiveValue ObservedObjective(const std::vector<ThrowObservation>& throws, double penalty_mm,
                                 bool predicted = false);

}  // namespace throwcam

// The model check: is the analytic error model a faithful stand-in for the image pipeline?
// Single cameras at random positions in the study's search box, each aimed at the launch point
// as in the paper's grid, observe the same throws with both sensors; the analytic model's
// predicted mean error is compared with the image pipeline's measured one (rank correlation
// over the poses, ratio per pose). And the paper's on-axis size formula against the exact
// sphere-cone geometry.
#pragma once

#include <string>
#include <vector>

#include "studies/study.h"
#include "workflows/progress.h"
#include "workflows/shard.h"

namespace throwcam {

struct CheckModelOptions {
  int poses = 30;
  int throws = 10;  // per pose, at most the study's
  int threads = 2;
  int rigs = -1;    // true rigs each pose's throws are split among (-1: the study's rig.draws)
  ProgressFn progress;
};

struct PoseCheck {
  std::string name;
  Vec3 position_m = Vec3::Zero();
  int frames_compared = 0;  // frames both sensors reconstructed
  double predicted_mean_error_mm = 0.0;
  double measured_mean_error_mm = 0.0;
  double predicted_lost_frames = 0.0;  // per throw: the model's expected count
  double measured_lost_frames = 0.0;   // per throw: frames the image pipeline lost
  double Ratio() const { return measured_mean_error_mm / predicted_mean_error_mm; }
};

struct OnAxisBias {
  double off_axis_deg = 0.0;
  double distance_m = 0.0;
  double on_axis_error_mm = 0.0;  // d = f R / (r pitch), back-projected along the centre
  double exact_error_mm = 0.0;    // the fused reconstruction of the exact outline
};

struct ModelCheck {
  Study checked;  // the study as checked: the poses as its cameras, the throws it used
  std::vector<PoseCheck> poses;
  // Poses where no frame was reconstructed by both sensors (all hidden or out of view): only
  // their lost frames are compared.
  std::vector<PoseCheck> unseen;
  double spearman = 0.0;
  double ratio_overall = 0.0;  // sum measured / sum predicted
  double ratio_median = 0.0;
  double ratio_min = 0.0;
  double ratio_max = 0.0;
  int poses_within = 0;  // with a ratio in 0.67-1.5
  double worst_lost_difference = 0.0;  // |predicted - measured| lost frames per throw, worst pose
                                       // (unseen poses included)
  std::vector<OnAxisBias> on_axis;
};

// Error when fewer than 3 poses could be compared.
ModelCheck CheckModel(const Study& study, const CheckModelOptions& options);

// The parts of CheckModel, for a check split over machines (shard i of N compares a block of
// the poses; merge summarises them all).
// The study as checked: its throws cut to options.throws, the drawn poses as its cameras.
Study CheckedStudy(const Study& study, const CheckModelOptions& options);
// Poses [first, last) of the checked study compared, in order (frames_compared 0: unseen).
std::vector<PoseCheck> CheckPoses(const Study& checked, int first, int last,
                                  const CheckModelOptions& options);
// The statistics over every pose of `checked`, in order, and the on-axis table of `study`.
ModelCheck SummarizeModelCheck(const Study& study, Study checked, std::vector<PoseCheck> poses);

// shard.csv of a split check: the poses' figures at full precision.
std::string PoseShardTable(int first, const std::vector<PoseCheck>& poses);
// Every pose of a split check from the shard folders, named and placed by `checked`.
std::vector<PoseCheck> MergePoseShards(const ShardSet& set, const Study& checked);
// The on-axis formula's error for noise-free outlines of the study's ball off the optical axis
// of an ideal study sensor.
std::vector<OnAxisBias> OnAxisBiasTable(const Study& study);

}  // namespace throwcam

#include "workflows/check_model.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "imaging/error_model.h"
#include "imaging/reconstruction.h"
#include "imaging/sphere_projection.h"
#include "planner/planner_options.h"
#include "studies/csv_writer.h"
#include "workflows/observe.h"
#include "workflows/rank_statistics.h"

namespace throwcam {
namespace {

constexpr std::uint64_t kCheckTag = 0x636865636bULL;  // "check"

// Poses uniform in the search box (or over the study's mounts, one mount as likely as another), aimed at the launch point, kept when they see at least a
// quarter of the nominal flight and are clear of it.
std::vector<CameraSpec> DrawPoses(const Study& study, int poses) {
  const Vec3 aim = study.launch.nominal.position_m;
  const Trajectory flight = NominalFlight(study, 1);
  const Vec3& lo = study.planner.box_min_m;
  const Vec3& hi = study.planner.box_max_m;
  Rng rng(static_cast<std::uint64_t>(study.seed) ^ kCheckTag, 0);
  std::vector<CameraSpec> out;
  int attempts = 0;
  while (static_cast<int>(out.size()) < poses && attempts++ < 100000) {
    CameraSpec spec;
    spec.name = "P" + std::to_string(out.size());
    const std::vector<Mount>& mounts = study.planner.mounts;
    if (mounts.empty()) {
      const double x = rng.Uniform(lo.x(), hi.x());
      const double y = rng.Uniform(lo.y(), hi.y());
      const double z = rng.Uniform(lo.z(), hi.z());
      spec.position_m = Vec3(x, y, z);
    } else {
      const double m = rng.Uniform(0.0, static_cast<double>(mounts.size()) - 1e-9);
      const double s = rng.Uniform(0.0, 1.0);
      const double t = rng.Uniform(0.0, 1.0);
      spec.position_m = PositionFromParameters(mounts, lo, hi, Vec3(m, s, t));
    }
    spec.look_at_m = aim;
    if ((spec.position_m - aim).norm() < 0.2) continue;
    const Camera camera = MakeCamera(spec, study.sensor);
    int seen = 0;
    double nearest = INFINITY;
    for (const Vec3& p : flight.position_m) {
      seen += ProjectSphere(camera, p, study.object.radius_m).visibility == Visibility::kInImage;
      nearest = std::min(nearest, (p - spec.position_m).norm());
    }
    if (4 * seen < flight.frames() || nearest < 0.15) continue;
    out.push_back(spec);
  }
  return out;
}

}  // namespace

std::vector<OnAxisBias> OnAxisBiasTable(const Study& study) {
  Camera axis;
  axis.intrinsics = Intrinsics::Ideal(study.sensor);
  axis.pose = CameraPose::LookAt(Vec3::Zero(), Vec3(0, 1, 0));
  std::vector<OnAxisBias> out;
  for (double angle : {0.0, 5.0, 10.0, 15.0, 20.0}) {
    for (double distance : {0.5, 1.0, 2.0, 3.0}) {
      const double a = DegToRad(angle);
      const Vec3 x(distance * std::sin(a), distance * std::cos(a), 0.0);
      const auto m = AnalyticMeasurement(axis, 0, x, study.object.radius_m, NoiseModel{});
      if (!m) continue;
      const auto on_axis = OnAxisSizeEstimate(axis, *m, study.object.radius_m);
      const Reconstruction exact = ReconstructFused({axis}, {*m}, study.object.radius_m);
      out.push_back({angle, distance, 1000 * (*on_axis - x).norm(),
                     exact.ok() ? 1000 * (exact.position_m - x).norm() : NAN});
    }
  }
  return out;
}

Study CheckedStudy(const Study& study, const CheckModelOptions& options) {
  Study checked = study;
  checked.launch.throws = std::min(study.launch.throws, options.throws);
  checked.cameras = DrawPoses(study, options.poses);
  return checked;
}

std::vector<PoseCheck> CheckPoses(const Study& checked, int first, int last,
                                  const CheckModelOptions& options) {
  const std::vector<ObservedCamera> cameras = StudyCameras(checked);
  THROWCAM_CHECK(first >= 0 && first <= last && last <= static_cast<int>(cameras.size()),
                 "poses", first, "to", last, "of", cameras.size());
  std::vector<PoseCheck> out;
  ProgressCounter progress(options.progress, "check-model", last - first);
  for (int i = first; i < last; ++i) {
    const ObservedCamera& camera = cameras[static_cast<size_t>(i)];
    // The image pipeline's errors, a few bytes per frame; then the analytic sensor's throws
    // compared with them as they come (memory: not the throws' observations).
    ObserveOptions observe;
    observe.threads = options.threads;
    observe.rigs = options.rigs;
    observe.sensor = SensorKind::kImage;
    std::vector<std::vector<std::optional<double>>> measured;
    ObserveThrows(checked, {camera}, observe, [&](const ThrowObservation& t) {
      std::vector<std::optional<double>>& e = measured.emplace_back();
      for (const FrameObservation& f : t.frames) e.push_back(f.error_mm);
    });
    PoseCheck pose;
    pose.name = camera.camera.name;
    pose.position_m = checked.cameras[static_cast<size_t>(camera.study_index)].position_m;
    double sum_measured = 0, sum_predicted = 0;
    size_t t = 0;
    observe.sensor = SensorKind::kAnalytic;
    ObserveThrows(checked, {camera}, observe, [&](const ThrowObservation& analytic) {
      const std::vector<std::optional<double>>& image = measured[t++];
      for (size_t k = 0; k < image.size(); ++k) {
        const auto& e = image[k];
        const auto& q = analytic.frames[k].predicted_error_mm;
        pose.measured_lost_frames += e ? 0.0 : 1.0;
        pose.predicted_lost_frames += q ? analytic.frames[k].predicted_lost_probability : 1.0;
        if (!e || !q) continue;
        sum_measured += *e;
        sum_predicted += *q;
        ++pose.frames_compared;
      }
    });
    progress.Tick();
    pose.measured_lost_frames /= static_cast<double>(measured.size());
    pose.predicted_lost_frames /= static_cast<double>(measured.size());
    if (pose.frames_compared > 0) {
      pose.predicted_mean_error_mm = sum_predicted / pose.frames_compared;
      pose.measured_mean_error_mm = sum_measured / pose.frames_compared;
    }
    out.push_back(pose);
  }
  return out;
}

ModelCheck SummarizeModelCheck(const Study& study, Study checked, std::vector<PoseCheck> poses) {
  ModelCheck out;
  out.checked = std::move(checked);
  std::vector<double> predicted;
  std::vector<double> measured;
  for (PoseCheck& pose : poses) {
    if (pose.frames_compared == 0) {
      out.unseen.push_back(std::move(pose));
      continue;
    }
    predicted.push_back(pose.predicted_mean_error_mm);
    measured.push_back(pose.measured_mean_error_mm);
    out.poses.push_back(std::move(pose));
  }
  if (out.poses.size() < 3) throw Error("fewer than 3 usable poses; check more poses");
  out.spearman = Spearman(predicted, measured);
  std::vector<double> ratios;
  for (const PoseCheck& p : out.poses) ratios.push_back(p.Ratio());
  for (double r : ratios) out.poses_within += (r >= 0.67 && r <= 1.5) ? 1 : 0;
  std::vector<PoseCheck> all = out.poses;
  all.insert(all.end(), out.unseen.begin(), out.unseen.end());
  for (const PoseCheck& p : all) {
    out.worst_lost_difference = std::max(
        out.worst_lost_difference, std::abs(p.predicted_lost_frames - p.measured_lost_frames));
  }
  std::sort(ratios.begin(), ratios.end());
  out.ratio_overall = std::accumulate(measured.begin(), measured.end(), 0.0) /
                      std::accumulate(predicted.begin(), predicted.end(), 0.0);
  out.ratio_median = ratios[ratios.size() / 2];
  out.ratio_min = ratios.front();
  out.ratio_max = ratios.back();
  out.on_axis = OnAxisBiasTable(study);
  return out;
}

ModelCheck CheckModel(const Study& study, const CheckModelOptions& options) {
  Study checked = CheckedStudy(study, options);
  const int poses = static_cast<int>(checked.cameras.size());
  std::vector<PoseCheck> compared = CheckPoses(checked, 0, poses, options);
  return SummarizeModelCheck(study, std::move(checked), std::move(compared));
}

namespace {

constexpr const char* kPoseShardHeader =
    "pose,frames_compared,predicted_mean_error_mm,measured_mean_error_mm,predicted_lost_frames,"
    "measured_lost_frames";

}  // namespace

std::string PoseShardTable(int first, const std::vector<PoseCheck>& poses) {
  CsvWriter csv(kPoseShardHeader);
  for (size_t i = 0; i < poses.size(); ++i) {
    const PoseCheck& p = poses[i];
    csv.Int(first + static_cast<long long>(i)).Int(p.frames_compared);
    csv.Text(ExactNumber(p.predicted_mean_error_mm)).Text(ExactNumber(p.measured_mean_error_mm));
    csv.Text(ExactNumber(p.predicted_lost_frames)).Text(ExactNumber(p.measured_lost_frames));
    csv.EndRow();
  }
  return csv.str();
}

std::vector<PoseCheck> MergePoseShards(const ShardSet& set, const Study& checked) {
  const auto total = static_cast<std::int64_t>(checked.cameras.size());
  set.RequireItems(total, "the " + std::to_string(total) + " poses the check draws");
  std::vector<PoseCheck> out;
  set.ForEachRow({"pose", "frames_compared", "predicted_mean_error_mm", "measured_mean_error_mm",
                  "predicted_lost_frames", "measured_lost_frames"},
                 [&](const CsvReader& csv, const std::vector<size_t>& c) {
                   const auto next = static_cast<std::int64_t>(out.size());
                   if (next >= total || csv.Integer(c[0]) != next) {
                     throw InputError(csv.At(c[0]),
                                      "pose " + std::to_string(next) +
                                          " expected here (poses in order, each once)");
                   }
                   PoseCheck& p = out.emplace_back();
                   const CameraSpec& spec = checked.cameras[static_cast<size_t>(next)];
                   p.name = spec.name;
                   p.position_m = spec.position_m;
                   p.frames_compared = static_cast<int>(csv.Integer(c[1]));
                   p.predicted_mean_error_mm = csv.Number(c[2]);
                   p.measured_mean_error_mm = csv.Number(c[3]);
                   p.predicted_lost_frames = csv.Number(c[4]);
                   p.measured_lost_frames = csv.Number(c[5]);
                 });
  set.RequireAll(static_cast<std::int64_t>(out.size()), total, "poses");
  return out;
}

}  // namespace throwcam

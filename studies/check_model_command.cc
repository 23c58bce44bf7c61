// throwcam check-model: is the analytic error model a faithful stand-in for the image
// pipeline? Places single cameras at random positions in the search box, each aimed at the
// launch point as in the paper's grid, observes the same throws with both pipelines, and
// compares the analytic model's predicted mean error with the image pipeline's measured one:
// rank correlation over the poses and the ratio per pose.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numeric>

#include "imaging/error_model.h"
#include "imaging/reconstruction.h"
#include "imaging/sphere_projection.h"
#include "studies/command_support.h"
#include "studies/csv.h"
#include "studies/observation.h"

namespace throwcam {
namespace {

constexpr std::uint64_t kCheckTag = 0x636865636bULL;  // "check"

std::vector<double> Ranks(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
  std::vector<double> rank(v.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (size_t k = i; k <= j; ++k) rank[order[k]] = 0.5 * static_cast<double>(i + j);
    i = j + 1;
  }
  return rank;
}

double Pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

}  // namespace

int RunCheckModel(const CommonArgs& args, const CheckModelArgs& check) {
  const LoadedStudy loaded = LoadForCommand(args);
  Study study = loaded.study;
  study.launch.throws = std::min(study.launch.throws, check.throws);
  OutputDir out(OutputPathFor(args, study, "check-model"));

  // Candidate poses: uniform in the paper's search box, aimed at the launch point, kept when
  // they see at least a quarter of the nominal flight and are clear of it.
  const Launch& l = study.launch.nominal;
  const Trajectory flight = NominalFlight(study, 1);
  Rng rng(static_cast<std::uint64_t>(study.seed) ^ kCheckTag, 0);
  study.cameras.clear();
  study.calibrated.clear();
  int attempts = 0;
  while (static_cast<int>(study.cameras.size()) < check.poses && attempts++ < 100000) {
    CameraSpec spec;
    spec.name = "P" + std::to_string(study.cameras.size());
    spec.position_m = Vec3(rng.Uniform(-1.5, 1.5), rng.Uniform(-0.5, 3.5), rng.Uniform(-0.5, 1.5));
    spec.look_at_m = l.position_m;
    if ((spec.position_m - l.position_m).norm() < 0.2) continue;
    const Camera camera = MakeCamera(spec, study.sensor);
    int seen = 0;
    double nearest = INFINITY;
    for (const Vec3& p : flight.position_m) {
      seen += ProjectSphere(camera, p, study.object.radius_m).visibility == Visibility::kInImage;
      nearest = std::min(nearest, (p - spec.position_m).norm());
    }
    if (4 * seen < flight.frames() || nearest < 0.15) continue;
    study.cameras.push_back(spec);
  }
  const std::vector<Camera> cameras = study.MakeCameras();

  CsvWriter table(
      "pose,x_m,y_m,z_m,frames_compared,predicted_mean_error_mm,measured_mean_error_mm,ratio");
  std::vector<double> predicted;
  std::vector<double> measured;
  for (size_t p = 0; p < cameras.size(); ++p) {
    ObserveOptions options;
    options.threads = check.threads;
    options.pipeline = "image";
    const auto image = ObserveThrows(study, {cameras[p]}, {static_cast<int>(p)}, options);
    options.pipeline = "analytic";
    const auto analytic = ObserveThrows(study, {cameras[p]}, {static_cast<int>(p)}, options);
    double sum_measured = 0, sum_predicted = 0;
    int n = 0;
    for (size_t t = 0; t < image.size(); ++t) {
      for (size_t k = 0; k < image[t].frames.size(); ++k) {
        const auto& e = image[t].frames[k].error_mm;
        const auto& q = analytic[t].frames[k].predicted_error_mm;
        if (!e || !q) continue;
        sum_measured += *e;
        sum_predicted += *q;
        ++n;
      }
    }
    if (n == 0) continue;
    predicted.push_back(sum_predicted / n);
    measured.push_back(sum_measured / n);
    const Vec3& c = study.cameras[p].position_m;
    table.Text(study.cameras[p].name).Fixed(c.x(), 3).Fixed(c.y(), 3).Fixed(c.z(), 3).Int(n);
    table.Fixed(predicted.back(), 3)
        .Fixed(measured.back(), 3)
        .Fixed(measured.back() / predicted.back(), 3);
    table.EndRow();
  }
  if (predicted.size() < 3) throw Error("fewer than 3 usable poses; raise --poses");
  const double spearman = Pearson(Ranks(predicted), Ranks(measured));
  std::vector<double> ratios;
  for (size_t i = 0; i < predicted.size(); ++i) ratios.push_back(measured[i] / predicted[i]);
  std::vector<double> sorted = ratios;
  std::sort(sorted.begin(), sorted.end());
  const double mean_ratio = std::accumulate(measured.begin(), measured.end(), 0.0) /
                            std::accumulate(predicted.begin(), predicted.end(), 0.0);
  int within = 0;
  for (double r : ratios) within += (r >= 0.67 && r <= 1.5) ? 1 : 0;
  out.WriteText("model_check.csv", table.str());

  // The paper's on-axis size formula against the exact sphere-cone geometry: noise-free
  // outlines of the study's ball off the optical axis of an ideal study sensor.
  CsvWriter bias("off_axis_deg,distance_m,on_axis_error_mm,exact_error_mm");
  {
    Camera axis;
    axis.intrinsics = Intrinsics::Ideal(study.sensor);
    axis.pose = CameraPose::LookAt(Vec3::Zero(), Vec3(0, 1, 0));
    for (double angle : {0.0, 5.0, 10.0, 15.0, 20.0}) {
      for (double distance : {0.5, 1.0, 2.0, 3.0}) {
        const double a = DegToRad(angle);
        const Vec3 x(distance * std::sin(a), distance * std::cos(a), 0.0);
        const auto m = AnalyticMeasurement(axis, 0, x, study.object.radius_m, NoiseModel{});
        if (!m) continue;
        const auto on_axis = OnAxisSizeEstimate(axis, *m, study.object.radius_m);
        const Reconstruction exact = ReconstructFused({axis}, {*m}, study.object.radius_m);
        bias.Fixed(angle, 1).Fixed(distance, 2).Fixed(1000 * (*on_axis - x).norm(), 3);
        bias.Fixed(exact.ok() ? 1000 * (exact.position_m - x).norm() : NAN, 6).EndRow();
      }
    }
  }
  out.WriteText("on_axis_bias.csv", bias.str());
  nlohmann::json summary;
  summary["command"] = "check-model";
  summary["study"] = study.name;
  summary["poses"] = predicted.size();
  summary["throws"] = study.launch.throws;
  summary["spearman_rank_correlation"] = spearman;
  summary["ratio_measured_over_predicted"] = {{"overall", mean_ratio},
                                              {"median", sorted[sorted.size() / 2]},
                                              {"min", sorted.front()},
                                              {"max", sorted.back()},
                                              {"poses_within_0.67_1.5", within}};
  WriteStandardFiles(out, study, summary);
  out.Commit();
  if (!args.quiet) {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "%zu poses, %d throws each: Spearman rank correlation %.3f; measured / "
                  "predicted mean error: overall %.2f, median %.2f (%.2f-%.2f), %d of %zu "
                  "poses within 0.67-1.5\n",
                  predicted.size(), study.launch.throws, spearman, mean_ratio,
                  sorted[sorted.size() / 2], sorted.front(), sorted.back(), within,
                  predicted.size());
    std::cout << line << "wrote " << out.final_path().string()
              << "/{model_check.csv, on_axis_bias.csv, summary.json, study.resolved.yaml}\n";
  }
  return 0;
}

}  // namespace throwcam

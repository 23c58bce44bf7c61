// throwcam calibrate-noise: the image pipeline's measurement noise by apparent radius, written
// as a ready `imaging.noise_model` section.
#include <iostream>
#include <sstream>

#include "app/commands.h"
#include "studies/csv_writer.h"
#include "studies/yaml_archive.h"
#include "workflows/calibrate_noise.h"

namespace throwcam {
namespace {

struct CalibrateArgs {
  StudyArgs study;
  CalibrateNoiseOptions options;
  std::string shard;
};

// The fitted table as a section to paste under `imaging:`.
std::string NoiseModelYaml(NoiseModel fitted) {
  std::string text =
      "# imaging.noise_model measured by throwcam calibrate-noise; paste under 'imaging:'.\n"
      "noise_model:\n";
  std::istringstream body(YamlWriter::Write(fitted));
  for (std::string line; std::getline(body, line);) {
    if (!line.empty()) text += "  " + line + "\n";
  }
  return text;
}

void WriteNoiseCalibration(OutputDir& out, const Study& study, const CalibrateNoiseOptions& options,
                           const NoiseCalibration& c, bool quiet) {
  CsvWriter raw(
      "sample,true_radius_px,off_axis_deg,contrast_dn,distinct_share,noise_dn,detected,du_px,dv_px,"
      "dr_px");
  for (size_t i = 0; i < c.samples.size(); ++i) {
    const NoiseSample& s = c.samples[i];
    raw.Int(static_cast<long long>(i)).Fixed(s.true_radius_px, 4).Fixed(s.off_axis_deg, 2);
    raw.Fixed(s.contrast_dn, 2);
    raw.Fixed(s.distinct_share, 3).Fixed(s.noise_dn, 2).Int(s.found ? 1 : 0);
    if (s.found) {
      raw.Fixed(s.center_error_px.x(), 4).Fixed(s.center_error_px.y(), 4);
      raw.Fixed(s.radius_error_px, 4);
    } else {
      raw.Text("").Text("").Text("");
    }
    raw.EndRow();
  }
  out.WriteText("samples.csv", raw.str());
  CsvWriter table(
      "radius_px,sigma_center_px,sigma_radius_px,rms_center_px,rms_radius_px,bias_radius_px,"
      "detected,samples");
  nlohmann::json rows = nlohmann::json::array();
  for (const NoiseBin& b : c.bins) {
    table.Fixed(b.radius_px, 3).Fixed(b.sigma_center_px, 4).Fixed(b.sigma_radius_px, 4);
    table.Fixed(b.rms_center_px, 4).Fixed(b.rms_radius_px, 4).Fixed(b.bias_radius_px, 4);
    table.Int(b.detected).Int(b.samples).EndRow();
    rows.push_back({{"radius_px", b.radius_px},
                    {"sigma_center_px", b.sigma_center_px},
                    {"sigma_radius_px", b.sigma_radius_px},
                    {"detected", b.detected},
                    {"samples", b.samples}});
  }
  out.WriteText("noise_model.csv", table.str());
  CsvWriter contrast("contrast_dn,measured_over_model,detected,samples");
  for (const ContrastBin& b : c.contrast) {
    contrast.Fixed(b.contrast_dn, 2).Fixed(b.measured_over_model, 3).Fixed(b.detected, 3);
    contrast.Int(b.samples).EndRow();
  }
  out.WriteText("contrast.csv", contrast.str());
  CsvWriter detection("distinct_share,detected,samples");
  for (const DetectionBin& b : c.detection) {
    detection.Fixed(b.distinct_share, 3).Fixed(b.detected, 3).Int(b.samples).EndRow();
  }
  out.WriteText("detection.csv", detection.str());
  CsvWriter off_axis(
      "off_axis_deg,upper_deg,center_factor,radius_factor,detection,detected,samples");
  nlohmann::json off_axis_rows = nlohmann::json::array();
  for (const OffAxisBin& b : c.off_axis) {
    off_axis.Fixed(b.off_axis_deg, 1).Fixed(b.upper_deg, 1).Fixed(b.center_factor, 3);
    off_axis.Fixed(b.radius_factor, 3).Fixed(b.detection, 3).Int(b.detected).Int(b.samples);
    off_axis.EndRow();
    off_axis_rows.push_back({{"off_axis_deg", b.off_axis_deg},
                             {"upper_deg", b.upper_deg},
                             {"center_factor", b.center_factor},
                             {"radius_factor", b.radius_factor},
                             {"detection", b.detection},
                             {"detected", b.detected},
                             {"samples", b.samples}});
  }
  out.WriteText("off_axis.csv", off_axis.str());
  out.WriteText("noise_model.yaml", NoiseModelYaml(c.fitted));
  nlohmann::json summary;
  summary["command"] = "calibrate-noise";
  summary["study"] = study.name;
  summary["samples"] = options.samples;
  summary["detector"] = std::string(ToString(study.imaging.detector.method)) + "/" +
                        std::string(ToString(study.imaging.detector.refinement));
  summary["rows"] = rows;
  summary["reference_contrast_dn"] = c.fitted.reference_contrast_dn;
  summary["reference_noise_dn"] = c.fitted.reference_noise_dn;
  summary["off_axis"] = off_axis_rows;
  summary["max_off_axis_deg"] = c.fitted.max_off_axis_deg;
  summary["brightness_samples"] = c.brightness_samples;
  summary["brightness_sigma_px"] = {{"center", c.fitted.brightness_sigma_center_px},
                                    {"radius", c.fitted.brightness_sigma_radius_px}};
  if (!quiet) {
    std::cout << "radius_px  sigma_center_px  sigma_radius_px  detected/samples\n";
    for (const NoiseBin& b : c.bins) {
      std::cout << Format("%9.2f  %15.4f  %15.4f  %d/%d\n", b.radius_px, b.sigma_center_px,
                          b.sigma_radius_px, b.detected, b.samples);
    }
    std::cout << Format("at %.1f DN of contrast over the plant and %.1f DN of sensor noise; by "
                        "contrast, measured / model:",
                        c.fitted.reference_contrast_dn, c.fitted.reference_noise_dn);
    for (const ContrastBin& b : c.contrast) {
      std::cout << Format(" %.0f DN %.2f", b.contrast_dn, b.measured_over_model);
    }
    if (!c.off_axis.empty()) {
      std::cout << "\noff the axis, measured / table (centre, radius):";
      for (const OffAxisBin& b : c.off_axis) {
        std::cout << Format(" %.0f-%.0f deg %.2f, %.2f", b.off_axis_deg, b.upper_deg,
                            b.center_factor, b.radius_factor);
      }
      std::cout << Format("; measured out to %.0f deg", c.fitted.max_off_axis_deg);
    }
    if (c.fitted.min_radius_px != study.imaging.noise_model.min_radius_px) {
      std::cout << Format("\nballs smaller than %.2f px are not detected reliably",
                          c.fitted.min_radius_px);
    }
    std::cout << Format("\n%d samples seen mostly by brightness: sigma %.4f px (centre), %.4f px "
                        "(radius) added\n",
                        c.brightness_samples, c.fitted.brightness_sigma_center_px,
                        c.fitted.brightness_sigma_radius_px);
  }
  WriteStandardFiles(out, study, summary);
}

std::string NoiseShardOptions(const CalibrateNoiseOptions& o) {
  return "samples=" + std::to_string(o.samples) + "; min_distance_m=" +
         ExactNumber(o.min_distance_m) + "; max_distance_m=" + ExactNumber(o.max_distance_m);
}

int Run(const CalibrateArgs& a) {
  const ShardSpec shard = ParseShard(a.shard);
  CommandRun run(a.study, shard.split() ? shard.FolderName("calibrate-noise") : "calibrate-noise");
  const Study& study = run.study();
  CalibrateNoiseOptions options = a.options;
  options.progress = run.progress();
  if (!shard.split()) {
    WriteNoiseCalibration(run.out(), study, options, CalibrateNoise(study, options), run.quiet());
    run.Commit();
    run.SayWrote();
    return 0;
  }
  CheckShardItems(shard, options.samples, "samples");
  const auto [first, last] = shard.Block(options.samples);
  const std::vector<NoiseSample> samples =
      DrawNoiseSamples(study, options, static_cast<int>(first), static_cast<int>(last));
  run.out().WriteText("shard.csv", NoiseShardTable(static_cast<int>(first), samples));
  WriteShardInfo(run.out(),
                 {"calibrate-noise", shard.index, shard.count, options.samples,
                  NoiseShardOptions(options), options.threads},
                 run.quiet(),
                 Format("samples %lld-%lld of %d", static_cast<long long>(first),
                        static_cast<long long>(last) - 1, options.samples));
  nlohmann::json summary;
  summary["command"] = "calibrate-noise";
  summary["study"] = study.name;
  summary["shard"] = {{"index", shard.index}, {"count", shard.count}};
  summary["samples"] = samples.size();
  run.Finish(summary);
  return 0;
}

}  // namespace

void MergeCalibrateNoise(const ShardSet& set, OutputDir& out, bool quiet) {
  const long long samples = set.IntegerOption("samples");
  if (samples < 100 || samples > 10000000) throw InputError(set.Where(), "samples must be 100 to 10^7");
  CalibrateNoiseOptions options;
  options.samples = static_cast<int>(samples);
  options.min_distance_m = set.NumberOption("min_distance_m");
  options.max_distance_m = set.NumberOption("max_distance_m");
  set.RequireOptions(NoiseShardOptions(options));
  const Study& study = set.study.study;
  WriteNoiseCalibration(out, study, options,
                        FitNoiseCalibration(study, MergeNoiseShards(set, options.samples)), quiet);
}

Command CalibrateNoiseCommand() {
  return {"calibrate-noise",
          "measure the image pipeline's noise by ball size, for the analytic error model",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<CalibrateArgs>();
            AddStudyArgs(cmd, a->study);
            cmd.add_option("--samples", a->options.samples, "rendered frames")
                ->check(CLI::Range(100, 10000000))
                ->capture_default_str();
            cmd.add_option("--min-distance", a->options.min_distance_m, "nearest ball (m)")
                ->check(CLI::Range(0.05, 100.0))
                ->capture_default_str();
            cmd.add_option("--max-distance", a->options.max_distance_m, "farthest ball (m)")
                ->check(CLI::Range(0.05, 100.0))
                ->capture_default_str();
            AddThreads(cmd, a->options.threads);
            AddShard(cmd, a->shard, "samples");
            return [a] { return Run(*a); };
          }};
}

}  // namespace throwcam

// throwcam calibrate-rig: the rig refined from recorded throws (their frames or detections),
// the ball's flight as the calibration target; or, with --check-rigs, the refinement checked
// against drawn true rigs whose throws throwcam renders itself.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "app/commands.h"
#include "studies/csv_writer.h"
#include "workflows/calibrate_rig.h"

namespace throwcam {
namespace {

struct CalibrateRigArgs {
  std::vector<std::string> baselines;  // A:B=DIST,SIGMA (m); DIST 'true' with --check-rigs
  StudyArgs study;
  std::vector<std::string> images;
  std::vector<std::string> detections;
  std::string cameras;
  CalibrateRigOptions options;
  int check_rigs = 0;
  int check_throws = 5;
  bool analytic = false;
};

std::string CamerasCsv(const RigCalibration& cal) {
  CsvWriter csv("camera,value,believed_offset,estimate,sigma,prior_sigma,determined");
  for (const CalibratedCamera& c : cal.cameras) {
    for (int i = 0; i < kCalParams; ++i) {
      if (!c.estimated[static_cast<size_t>(i)]) continue;
      csv.Text(c.name).Text(CameraParamName(i)).Int(0);
      csv.Sci(c.delta[i], 6).Sci(c.sigma[i], 4).Sci(c.prior_sigma[i], 4);
      csv.Int(c.determined[static_cast<size_t>(i)] ? 1 : 0).EndRow();
    }
  }
  return csv.str();
}

std::string ResidualsCsv(const RigCalibration& cal) {
  CsvWriter csv("throw,frame,camera,radius_px,du_before_px,dv_before_px,dr_before_px,du_px,dv_px,"
                "dr_px,weight");
  for (const DetectionResidual& r : cal.residuals) {
    csv.Int(r.throw_index).Int(r.frame).Text(cal.cameras[static_cast<size_t>(r.camera)].name);
    csv.Fixed(r.radius_px, 4);
    for (const Vec3* v : {&r.before, &r.after}) {
      for (int i = 0; i < 3; ++i) {
        if (std::isfinite((*v)[i])) {
          csv.Fixed((*v)[i], 5);
        } else {
          csv.Text("");
        }
      }
    }
    csv.Fixed(r.weight, 4).EndRow();
  }
  return csv.str();
}

nlohmann::json CalibrationJson(const RigCalibration& cal) {
  nlohmann::json j;
  j["anchor"] = cal.cameras[static_cast<size_t>(cal.anchor)].name;
  j["throws"] = cal.throws.size();
  j["iterations"] = cal.iterations;
  j["seconds"] = cal.seconds;
  j["ceres"] = cal.termination;
  j["variance_factor"] = cal.variance_factor;
  j["radius_m"] = {{"study", cal.believed_radius_m}, {"estimate", cal.radius_m},
                   {"sigma", cal.radius_sigma_m}, {"determined", cal.radius_determined}};
  nlohmann::json cams = nlohmann::json::array();
  for (const CalibratedCamera& c : cal.cameras) {
    cams.push_back({{"camera", c.name},
                    {"detections", c.detections},
                    {"rms_before_px", c.rms_before_px},
                    {"rms_after_px", c.rms_after_px},
                    {"radius_rms_before_px", c.radius_rms_before_px},
                    {"radius_rms_after_px", c.radius_rms_after_px},
                    {"moved_mm", 1000 * c.delta.segment<3>(kCalPosition).norm()},
                    {"turned_deg", c.delta.segment<3>(kCalAngle).norm() * 180 / kPi},
                    {"clock_us", 1e6 * c.delta[kCalClock]},
                    {"clock_sigma_us", 1e6 * c.sigma[kCalClock]},
                    {"outside_tolerance", c.outside_tolerance}});
    nlohmann::json values = nlohmann::json::object();
    for (int i = 0; i < kCalParams; ++i) {
      if (!c.estimated[static_cast<size_t>(i)]) continue;
      values[CameraParamName(i)] = {{"estimate", c.delta[i]},
                                    {"sigma", c.sigma[i]},
                                    {"prior_sigma", c.prior_sigma[i]},
                                    {"determined", c.determined[static_cast<size_t>(i)]}};
    }
    cams.back()["values"] = values;
  }
  j["cameras"] = cams;
  nlohmann::json ts = nlohmann::json::array();
  for (const CalibratedThrow& t : cal.throws) {
    ts.push_back({{"source", t.source},
                  {"detections", t.detections},
                  {"frames_left_out", t.frames_left_out},
                  {"rms_before_px", t.rms_before_px},
                  {"rms_after_px", t.rms_after_px},
                  {"drag_coefficient", t.drag_coefficient},
                  {"flight_rms_before_mm", t.flight_rms_before_mm},
                  {"flight_rms_after_mm", t.flight_rms_after_mm}});
  }
  j["flights"] = ts;
  j["warnings"] = cal.warnings;
  return j;
}

void PrintCalibration(const RigCalibration& cal) {
  std::cout << Format("refined %zu cameras from %zu throws in %.1f s (%d iterations), anchor %s\n",
                      cal.cameras.size(), cal.throws.size(), cal.seconds, cal.iterations,
                      cal.cameras[static_cast<size_t>(cal.anchor)].name.c_str())
            << "  camera  centre RMS px before -> after   moved mm  turned deg  clock us (sigma)\n";
  for (const CalibratedCamera& c : cal.cameras) {
    std::cout << Format("  %-6s  %10.3f -> %-10.3f %10.3f %11.4f  %8.1f (%.1f)%s\n",
                        c.name.c_str(), c.rms_before_px, c.rms_after_px,
                        1000 * c.delta.segment<3>(kCalPosition).norm(),
                        c.delta.segment<3>(kCalAngle).norm() * 180 / kPi, 1e6 * c.delta[kCalClock],
                        1e6 * c.sigma[kCalClock], c.outside_tolerance ? "  beyond tolerance" : "");
  }
  std::cout << Format("  ball radius %.4f mm (sigma %.4f mm; the study's %.4f mm)\n",
                      1000 * cal.radius_m, 1000 * cal.radius_sigma_m, 1000 * cal.believed_radius_m);
  for (const std::string& w : cal.warnings) std::cout << "  warning: " << w << "\n";
}

// --baseline A:B=DIST,SIGMA; with `check`, DIST may be 'true' (each drawn rig's own distance,
// measured to SIGMA). InputError at the flag otherwise.
void ParseBaselines(const std::vector<std::string>& texts, bool check,
                    std::vector<CameraBaseline>& given, std::vector<CameraBaseline>& measured) {
  for (const std::string& t : texts) {
    const SourceLocation where{"--baseline " + t, 0, 0};
    const size_t colon = t.find(':'), eq = t.find('='), comma = t.find(',');
    if (colon == std::string::npos || eq == std::string::npos || comma == std::string::npos ||
        !(colon < eq && eq < comma)) {
      throw InputError(where, "write it A:B=DIST,SIGMA (metres), e.g. C1:C3=3.4123,0.0002");
    }
    CameraBaseline b;
    b.first = t.substr(0, colon);
    b.second = t.substr(colon + 1, eq - colon - 1);
    const std::string distance = t.substr(eq + 1, comma - eq - 1);
    char* end = nullptr;
    const std::string sigma = t.substr(comma + 1);
    b.sigma_m = std::strtod(sigma.c_str(), &end);
    if (end == sigma.c_str() || *end != '\0' || !(b.sigma_m > 0 && b.sigma_m < 1)) {
      throw InputError(where, "its sigma must be a number of metres in (0, 1)");
    }
    if (distance == "true") {
      if (!check) throw InputError(where, "'true' is for --check-rigs, which draws the rig");
      measured.push_back(b);
      continue;
    }
    b.distance_m = std::strtod(distance.c_str(), &end);
    if (end == distance.c_str() || *end != '\0' || !(b.distance_m > 0 && b.distance_m < 1e3)) {
      throw InputError(where, "its distance must be a number of metres above 0");
    }
    given.push_back(b);
  }
}

int RunCheck(const CalibrateRigArgs& a, CommandRun& run) {
  const Study& study = run.study();
  SelfCalibrationCheckOptions o;
  o.rigs = a.check_rigs;
  o.throws = a.check_throws;
  o.analytic = a.analytic;
  o.calibrate = a.options;
  ParseBaselines(a.baselines, true, o.calibrate.baselines, o.measured_baselines);
  o.threads = a.options.threads;
  o.progress = run.progress();
  const std::vector<ObservedCamera> cameras = SelectCameras(
      study, CameraNames(study, a.cameras), [](size_t) { return SourceLocation{"--cameras", 0, 0}; });
  const std::vector<SelfCalibrationTrial> trials = CheckSelfCalibration(study, cameras, o);
  run.out().WriteText("check.csv", SelfCalibrationCheckCsv(trials));
  run.out().WriteText("check_values.csv", SelfCalibrationValuesCsv(trials));
  const SelfCalibrationSummary sum = SummariseSelfCalibration(trials);
  const auto spread = [](const CheckSpread& c) {
    return nlohmann::json{{"median", c.median}, {"min", c.min}, {"max", c.max}};
  };
  nlohmann::json summary;
  summary["command"] = "calibrate-rig";
  summary["study"] = study.name;
  summary["check"] = {{"rigs", o.rigs}, {"throws_per_rig", o.throws},
                      {"sensor", o.analytic ? "analytic" : "image"},
                      {"intrinsics", o.calibrate.intrinsics}};
  summary["clock_error_us"] = spread(sum.clock_us);
  summary["clock_error_before_us"] = spread(sum.clock_before_us);
  summary["radius_error_mm"] = spread(sum.radius_mm);
  summary["radius_error_before_mm"] = spread(sum.radius_before_mm);
  summary["centre_error_mm"] = spread(sum.centre_mm);
  summary["centre_error_before_mm"] = spread(sum.centre_before_mm);
  summary["centre_sigma_mm"] = spread(sum.centre_sigma_mm);
  summary["frame_error_ideal_mm"] = spread(sum.frame_ideal_mm);
  summary["frame_error_before_mm"] = spread(sum.frame_before_mm);
  summary["frame_error_after_mm"] = spread(sum.frame_after_mm);
  summary["after_over_ideal"] = spread(sum.after_over_ideal);
  summary["before_over_ideal"] = spread(sum.before_over_ideal);
  summary["seconds"] = spread(sum.seconds);
  summary["nees_in_band"] = sum.nees_in_band;
  run.Finish(summary);
  if (!run.quiet()) {
    const auto line = [&](const char* what, const char* key, const char* before, double scale) {
      const nlohmann::json& s = summary[key];
      std::cout << Format("  %-22s median %9.4f (%.4f-%.4f)", what, scale * s["median"].get<double>(),
                          scale * s["min"].get<double>(), scale * s["max"].get<double>());
      if (before != nullptr) {
        std::cout << Format("   before: median %.4f", scale * summary[before]["median"].get<double>());
      }
      std::cout << "\n";
    };
    std::cout << Format("calibrate-rig checked on %d drawn true rigs, %d %s throws each\n", o.rigs,
                        o.throws, o.analytic ? "analytic" : "rendered");
    line("clock error, us", "clock_error_us", "clock_error_before_us", 1);
    line("radius error, mm", "radius_error_mm", "radius_error_before_mm", 1);
    line("centre error, mm", "centre_error_mm", "centre_error_before_mm", 1);
    line("centre sigma, mm", "centre_sigma_mm", nullptr, 1);
    line("frame error, mm", "frame_error_after_mm", "frame_error_before_mm", 1);
    line("ideal rig's, mm", "frame_error_ideal_mm", nullptr, 1);
    line("after / ideal", "after_over_ideal", "before_over_ideal", 1);
    line("seconds per rig", "seconds", nullptr, 1);
    std::cout << Format("  NEES within the chi-square 95 %% band on %d of %zu rigs\n",
                        sum.nees_in_band, trials.size());
    run.SayWrote();
  }
  return 0;
}

int Run(const CalibrateRigArgs& a) {
  CommandRun run(a.study, "calibrate-rig");
  const Study& study = run.study();
  if (a.check_rigs > 0) return RunCheck(a, run);
  if (a.images.empty() && a.detections.empty()) {
    throw InputError(SourceLocation{"calibrate-rig", 0, 0},
                     "give the throws: --images DIR... (track's layout) or --detections FILE..., "
                     "or --check-rigs N to check the refinement on drawn rigs");
  }
  std::vector<ObservedCamera> cameras;
  const std::vector<CalibrationThrow> throws = LoadCalibrationThrows(
      study, a.images, a.detections, a.options.threads, run.progress(), cameras);
  CalibrateRigOptions options = a.options;
  std::vector<CameraBaseline> unused;
  ParseBaselines(a.baselines, false, options.baselines, unused);
  options.progress = run.progress();
  const RigCalibration cal = CalibrateRig(study, cameras, throws, options);
  run.out().WriteText("rig.yaml", CalibrationFragment(study, cal));
  run.out().WriteText("cameras.csv", CamerasCsv(cal));
  run.out().WriteText("residuals.csv", ResidualsCsv(cal));
  CsvWriter noise("radius_px,detections,model_sigma_center_px,sigma_center_px,"
                  "model_sigma_radius_px,sigma_radius_px");
  for (const NoiseClass& n : cal.noise) {
    noise.Fixed(n.radius_px, 3).Int(n.detections).Sci(n.model_sigma_center_px, 4);
    noise.Sci(n.sigma_center_px, 4).Sci(n.model_sigma_radius_px, 4).Sci(n.sigma_radius_px, 4);
    noise.EndRow();
  }
  run.out().WriteText("noise.csv", noise.str());
  CsvWriter curve("throws,position_sigma_mm,angle_sigma_deg,clock_sigma_us,radius_sigma_mm");
  for (const ThrowCurvePoint& p : cal.curve) {
    curve.Int(p.throws).Fixed(p.median_position_sigma_mm, 5).Fixed(p.median_angle_sigma_deg, 6);
    curve.Fixed(p.median_clock_sigma_us, 3).Fixed(p.radius_sigma_mm, 5).EndRow();
  }
  run.out().WriteText("throws_curve.csv", curve.str());
  nlohmann::json summary = CalibrationJson(cal);
  summary["command"] = "calibrate-rig";
  summary["study"] = study.name;
  summary["images"] = a.images;
  summary["detections"] = a.detections;
  run.Finish(summary);
  if (!run.quiet()) {
    PrintCalibration(cal);
    run.SayWrote();
  }
  return 0;
}

}  // namespace

Command CalibrateRigCommand() {
  return {"calibrate-rig",
          "refine the rig from recorded throws (the ball's flight as the target): each camera's "
          "clock offset and pose, optionally its intrinsics, and the ball's radius, with sigmas",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<CalibrateRigArgs>();
            AddStudyArgs(cmd, a->study);
            cmd.add_option("--images", a->images,
                           "recorded throws, one folder each in track's layout "
                           "(DIR/<camera>/<frame>.png, optional timestamps.csv)")
                ->check(CLI::ExistingDirectory);
            cmd.add_option("--detections", a->detections,
                           "recorded throws as track's detections.csv, one file each (centre-only "
                           "rows allowed)")
                ->check(CLI::ExistingFile);
            cmd.add_option("--cameras", a->cameras,
                           "with --check-rigs: the cameras to check, e.g. C1,C2,C3 (default all)");
            cmd.add_flag("--intrinsics", a->options.intrinsics,
                         "also refine focal length, principal point and k1, p1, p2");
            cmd.add_flag("!--fixed-drag", a->options.fit_drag,
                         "take the study's drag coefficient (or its jitter) instead of fitting "
                         "each throw's with a broad prior");
            cmd.add_flag("--lift", a->options.fit_lift,
                         "fit each throw's Magnus lift where the study's ball has none (balls "
                         "that spin in the recording)");
            cmd.add_option("--clock-drift-ppm", a->options.clock_drift_ppm,
                           "prior sigma of each camera's clock rate, fitted where the throws' "
                           "stamps span more than 10 s (0: no rate)")
                ->check(CLI::Range(0.0, 10000.0))
                ->capture_default_str();
            cmd.add_option("--baseline", a->baselines,
                           "a measured distance between two cameras' centres, A:B=DIST,SIGMA in "
                           "metres (it fixes the scale); with --check-rigs DIST 'true' takes each "
                           "drawn rig's own, measured to SIGMA");
            cmd.add_option("--anchor", a->options.anchor,
                           "the camera that fixes the world: its centre, its heading and its "
                           "clock stay the study's (default: the first)");
            cmd.add_option("--huber", a->options.huber_sigma,
                           "the robust loss turns linear beyond this many sigma")
                ->check(CLI::Range(0.5, 100.0))
                ->capture_default_str();
            cmd.add_option("--detector-bias", a->options.detector_bias_px,
                           "sigma (px) of each camera's constant detector offset, estimated "
                           "beside the rig (0: none)")
                ->check(CLI::Range(0.0, 10.0))
                ->capture_default_str();
            cmd.add_option("--check-rigs", a->check_rigs,
                           "check instead: draw N true rigs within the study's tolerances, render "
                           "--throws throws of each, refine, compare with the truth")
                ->check(CLI::Range(1, 10000));
            cmd.add_option("--throws", a->check_throws, "with --check-rigs: throws per rig")
                ->check(CLI::Range(1, 1000))
                ->capture_default_str();
            cmd.add_flag("--analytic", a->analytic,
                         "with --check-rigs: the analytic sensor instead of rendered frames");
            AddThreads(cmd, a->options.threads);
            return [a] { return Run(*a); };
          }};
}

}  // namespace throwcam

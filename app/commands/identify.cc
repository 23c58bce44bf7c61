// throwcam identify: the flight model fitted to recorded flights (Qualisys QTM JSON or TSV,
// or a CSV of t_s, x, y, z), and the study fragment of the launch and the object they imply.
#include <cmath>
#include <iostream>

#include "app/commands.h"
#include "workflows/cross_validate.h"
#include "studies/recorded_flights.h"
#include "workflows/identify.h"

namespace throwcam {

namespace {

struct IdentifyArgs {
  StudyArgs study;
  std::vector<std::string> flights;
  bool align = false, no_lift = false, fixed_gravity = false, bounces = false;
  bool cross_validate = false;
  double min_duration_s = IdentifyRecordingsOptions{}.min_duration_s;
};

nlohmann::json SpreadJson(const Spread& s) {
  return {{"mean", s.mean}, {"sd", s.sd}, {"median", s.median}, {"min", s.min}, {"max", s.max}};
}

int RunIdentify(const IdentifyArgs& a) {
  CommandRun run(a.study, "identify");
  const Study& study = run.study();
  IdentifyRecordingsOptions options;
  options.identify.align = a.align;
  options.identify.lift = !a.no_lift;
  options.identify.gravity = !a.fixed_gravity;
  options.min_duration_s = a.min_duration_s;
  options.keep_bounces = a.bounces;
  options.cross_validate = a.cross_validate;
  const IdentifiedRecordings identified = IdentifyRecordings(study, a.flights, options);
  const Identification& id = identified.id;
  const std::optional<CrossValidation>& cv = identified.cross_validation;
  const int tracks = identified.loaded.tracks, bounces = identified.loaded.bounces_left_out;

  run.out().WriteText("flights.csv", FlightFitsCsv(id));
  run.out().WriteText("identified.yaml", IdentifiedStudyYaml(study, id, a.flights));
  if (!id.model_error.empty()) run.out().WriteText("model_error.csv", ModelErrorCsv(id.model_error));
  if (cv) {
    run.out().WriteText("cross_validation.csv", CrossValidationCsv(*cv));
    run.out().WriteText("held_out.csv", HeldOutCsv(*cv));
  }
  nlohmann::json summary;
  summary["command"] = "identify";
  summary["study"] = study.name;
  summary["recordings"] = a.flights;
  summary["tracks"] = tracks;
  summary["flights"] = id.flights.size();
  summary["launches"] = id.launches;
  summary["bounces_left_out"] = bounces;
  summary["model"] = {{"lift", options.identify.lift},
                      {"gravity_fitted", options.identify.gravity}};
  summary["aligned"] = {{"origin_m", JsonVec(id.origin_m)}, {"yaw_deg", id.yaw_deg}};
  summary["rms_mm"] = SpreadJson(id.rms_mm);
  summary["parabola_rms_mm"] = SpreadJson(id.parabola_rms_mm);
  summary["speed_m_s"] = SpreadJson(id.speed_m_s);
  summary["azimuth_deg"] = SpreadJson(id.azimuth_deg);
  summary["inclination_deg"] = SpreadJson(id.inclination_deg);
  summary["drag_coefficient"] = SpreadJson(id.drag_coefficient);
  summary["lift_coefficient"] = SpreadJson(id.lift_coefficient);
  summary["gravity_m_s2"] = SpreadJson(id.gravity_m_s2);
  summary["gravity_scale"] = id.gravity_m_s2.median / study.environment.gravity_m_s2;
  if (!id.model_error.empty()) {
    summary["model_error"] = {{"points", id.model_error.at_m.size()},
                              {"bandwidth_m", id.model_error.bandwidth_m},
                              {"residual_rms_mm", id.residual_rms_mm},
                              {"corrected_rms_mm", id.corrected_rms_mm}};
  }
  if (cv) {
    nlohmann::json rows = nlohmann::json::array();
    for (const CrossValidationRow& r : cv->rows) {
      rows.push_back({{"predictor", r.predictor}, {"horizon_s", r.horizon_s},
                      {"predictions", r.predictions}, {"rmse_mm", r.rmse_mm},
                      {"median_mm", r.median_mm}, {"p90_mm", r.p90_mm}, {"max_mm", r.max_mm}});
    }
    summary["cross_validation"] = {{"launches", cv->launches}, {"rows", rows}};
  }
  run.Finish(summary);
  if (!run.quiet()) {
    std::cout << Format("identified %zu flights of %d tracks in %zu recording(s), %d of them "
                        "launches%s\n",
                        id.flights.size(), tracks, a.flights.size(), id.launches,
                        bounces ? Format(" (%d bounces left out)", bounces).c_str() : "")
              << Format("fit residual: median %.2f mm RMS (%.2f-%.2f); a free parabola per axis: "
                        "median %.2f mm\n",
                        id.rms_mm.median, id.rms_mm.min, id.rms_mm.max, id.parabola_rms_mm.median)
              << Format("launches: %.3f +- %.3f m/s, azimuth %.2f +- %.2f deg, inclination %.2f +- "
                        "%.2f deg (mean +- sd)\n",
                        id.speed_m_s.mean, id.speed_m_s.sd, id.azimuth_deg.mean,
                        id.azimuth_deg.sd, id.inclination_deg.mean, id.inclination_deg.sd)
              << Format("object: C_d %.3f +- %.3f, C_L %.3f +- %.3f (with the study's radius %.4f m "
                        "and mass %.4f kg)\n",
                        id.drag_coefficient.mean, id.drag_coefficient.sd, id.lift_coefficient.mean,
                        id.lift_coefficient.sd, study.object.radius_m, study.object.mass_kg)
              << Format("gravity the flights imply: %.3f m/s^2 (median; %.3f-%.3f), %.4f of the "
                        "study's %.2f: the capture's length or clock scale\n",
                        id.gravity_m_s2.median, id.gravity_m_s2.min, id.gravity_m_s2.max,
                        id.gravity_m_s2.median / study.environment.gravity_m_s2,
                        study.environment.gravity_m_s2);
    if (!id.model_error.empty()) {
      std::cout << Format("model error field (model_error.csv): each half of the flights "
                          "corrected by the other's, residual %.2f -> %.2f mm RMS\n",
                          id.residual_rms_mm, id.corrected_rms_mm);
    }
    if (cv) {
      std::cout << Format("cross-validated on %d launches (identified on one half, predicted the "
                          "other, swapped): error at a plane 0.2-0.3 s ahead, mm\n",
                          cv->launches)
                << "  predictor            observed   RMSE  median   90th\n";
      for (const CrossValidationRow& r : cv->rows) {
        std::cout << Format("  %-19s %6.2f s %7.1f %7.1f %6.1f\n", r.predictor.c_str(),
                            r.horizon_s, r.rmse_mm, r.median_mm, r.p90_mm);
      }
    }
    run.SayWrote();
  }
  return 0;
}

}  // namespace

Command IdentifyCommand() {
  return {"identify",
          "fit the flight model to recorded flights (Qualisys QTM JSON/TSV, CSV of t_s,x,y,z): "
          "each flight's drag, lift and gravity, and the study's launch and object as a fragment",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<IdentifyArgs>();
            AddStudyArgs(cmd, a->study);
            cmd.add_option("--flights", a->flights,
                           "recordings: .json or .tsv (Qualisys QTM exports) or .csv (t_s, x_m, "
                           "y_m, z_m or x_mm..., optional flight id and sigma_m)")
                ->required()
                ->check(CLI::ExistingFile);
            cmd.add_flag("--align", a->align,
                         "move the flights to throwcam's frame: the origin at their mean start, "
                         "their mean heading along +Y (the recording's Z must be up)");
            cmd.add_flag("--no-lift", a->no_lift, "fit drag only, no Magnus lift");
            cmd.add_flag("--fixed-gravity", a->fixed_gravity,
                         "take the study's gravity instead of fitting it");
            cmd.add_flag("--bounces", a->bounces, "keep the flights that follow an impact");
            cmd.add_flag("--cross-validate", a->cross_validate,
                         "identify on half of the launches, predict the other half from their "
                         "first 0.05-0.2 s and swap: the predictors against four baselines "
                         "(cross_validation.csv, held_out.csv)");
            cmd.add_option("--min-duration", a->min_duration_s,
                           "the shortest free flight taken, in seconds")
                ->check(CLI::Range(0.05, 100.0))
                ->capture_default_str();
            return [a] { return RunIdentify(*a); };
          }};
}

}  // namespace throwcam

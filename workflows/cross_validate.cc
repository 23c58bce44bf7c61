#include "workflows/cross_validate.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "dynamics/flight_model.h"
#include "prediction/catch_filter.h"
#include "studies/csv_writer.h"

namespace throwcam {

namespace {

// The free quadratic per axis (no gravity, no drag): least squares on the observed points.
class FreeQuadraticPredictor : public Predictor {
 public:
  std::string name() const override { return "quadratic"; }
  PredictedTrack Predict(const ObservedTrack& o, const std::vector<double>& future_t_s) const override {
    std::vector<double> t;
    for (double s : o.t_s) t.push_back(s - o.t_s[0]);
    const Quadratic q = FitQuadratic(t, o.position_m);
    PredictedTrack out;
    for (double s : future_t_s) {
      const double u = s - o.t_s[0];
      out.future_m.push_back(q.p0 + q.v0 * u + 0.5 * q.a * u * u);
    }
    return out;
  }
};

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(at));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

bool IsLaunch(const RecordedFlight& f) { return f.seen_from_start && !f.after_impact; }

// Where the predicted positions (in time order) first reach y = plane going up, linearly
// between them; the last one when they never do.
Vec3 Crossing(const std::vector<Vec3>& p, double plane) {
  for (size_t i = 1; i < p.size(); ++i) {
    if (p[i - 1].y() < plane && p[i].y() >= plane) {
      const double f = (plane - p[i - 1].y()) / (p[i].y() - p[i - 1].y());
      return p[i - 1] + f * (p[i] - p[i - 1]);
    }
  }
  return p.back();
}

}  // namespace

FlightPrior IdentifiedFlightPrior(const Study& study, const Identification& id, double fps,
                                  bool gravity) {
  FlightPrior p;
  p.object = study.object;
  p.object.drag_coefficient = id.drag_coefficient.mean;
  p.object.lift_coefficient = id.lift_coefficient.mean;
  p.environment = study.environment;
  if (gravity) p.environment.gravity_m_s2 = id.gravity_m_s2.median;
  p.capture = study.capture;
  p.capture.fps = fps;
  p.capture.catch_plane_y_m = -1e3;  // none: the predictions are to times
  p.model_error = id.model_error;
  p.drag_jitter = std::sqrt(3.0) * id.drag_coefficient.sd;
  if (id.lift_coefficient.mean > 0) {
    // (C_d, s) per flight, s = L / k_L with k_L the mean lift's.
    std::vector<Vec4> x;
    for (const FlightFit& f : id.flights) {
      if (f.kind != "launch" && id.launches < static_cast<int>(id.flights.size())) continue;
      Vec4 v;
      v << f.drag_coefficient, f.spin_axis * (f.lift_coefficient / id.lift_coefficient.mean);
      x.push_back(v);
    }
    FlightPrior::Learned learned;
    for (const Vec4& v : x) learned.mean += v / static_cast<double>(x.size());
    // A floor on the spin's: along the flight s is barely seen, and the fits put none there.
    learned.covariance.setZero();
    learned.covariance.bottomRightCorner<3, 3>() = 1e-2 * Mat3::Identity();
    for (const Vec4& v : x) {
      learned.covariance += (v - learned.mean) * (v - learned.mean).transpose() /
                            static_cast<double>(std::max<size_t>(1, x.size() - 1));
    }
    learned.covariance(0, 0) += 1e-6;
    p.learned = learned;
    p.spin_rad_s = learned.mean.tail<3>();
  }
  return p;
}

CrossValidation CrossValidateFlights(const Study& study, const std::vector<RecordedFlight>& flights,
                                     const CrossValidationOptions& options,
                                     const SourceLocation& where) {
  const double longest_horizon = *std::max_element(options.horizons_s.begin(), options.horizons_s.end());
  const double longest_ahead = *std::max_element(options.ahead_s.begin(), options.ahead_s.end());
  std::vector<RecordedFlight> launches;
  for (const RecordedFlight& f : flights) {
    if (IsLaunch(f) && f.t_s.size() >= 10 &&
        f.t_s.back() - f.t_s.front() >= longest_horizon + longest_ahead) {
      launches.push_back(f);
    }
  }
  if (launches.size() < 4) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "cross-validation needs 4 launches lasting %.2f s, the recordings have %zu",
                  longest_horizon + longest_ahead, launches.size());
    throw InputError(where, text);
  }
  // The recording's frame rate, from its median sample interval.
  std::vector<double> dts;
  for (const RecordedFlight& f : launches)
    for (size_t i = 1; i < f.t_s.size(); ++i) dts.push_back(f.t_s[i] - f.t_s[i - 1]);
  const double fps = 1.0 / Percentile(dts, 0.5);

  CrossValidation cv;
  cv.launches = static_cast<int>(launches.size());
  cv.predictors = {"physics", "ekf", "quadratic", "ballistic", "drag-spin-ls", "drag-spin-map",
                   "physics-uncorrected"};
  IdentifyOptions fixed_g = options.identify;
  fixed_g.align = false;
  fixed_g.gravity = false;
  IdentifyOptions free_g = fixed_g;
  free_g.gravity = options.identify.gravity;
  for (int half = 0; half < 2; ++half) {
    std::vector<RecordedFlight> train;
    std::vector<int> test;
    for (size_t i = 0; i < launches.size(); ++i) {
      if (static_cast<int>(i % 2) == half) {
        test.push_back(static_cast<int>(i));
      } else {
        train.push_back(launches[i]);
      }
    }
    const Identification id = IdentifyFlights(study, train, free_g, where);
    const Identification id_fixed = IdentifyFlights(study, train, fixed_g, where);
    const FlightPrior identified = IdentifiedFlightPrior(study, id, fps, true);
    // The baselines are the drag-and-spin family as it is: no learned model error.
    FlightPrior map_prior = IdentifiedFlightPrior(study, id_fixed, fps, false);
    map_prior.model_error = {};
    FlightPrior uncorrected = identified;
    uncorrected.model_error = {};
    FlightPrior flat = map_prior;
    flat.drag_jitter = 1e3;
    if (flat.learned) flat.learned->covariance = 1e8 * Eigen::Matrix4d::Identity();
    PhysicsOptions physics_options;
    physics_options.max_iterations = 50;
    std::vector<std::unique_ptr<Predictor>> predictors;
    predictors.push_back(std::make_unique<PhysicsPredictor>(identified, physics_options));
    predictors.push_back(std::make_unique<EkfPredictor>(identified));
    predictors.push_back(std::make_unique<FreeQuadraticPredictor>());
    predictors.push_back(std::make_unique<ParabolaPredictor>(map_prior));
    predictors.push_back(std::make_unique<PhysicsPredictor>(flat, physics_options));
    predictors.push_back(std::make_unique<PhysicsPredictor>(map_prior, physics_options));
    predictors.push_back(std::make_unique<PhysicsPredictor>(uncorrected, physics_options));

    for (int index : test) {
      const RecordedFlight& f = launches[static_cast<size_t>(index)];
      for (double horizon : options.horizons_s) {
        ObservedTrack o;
        size_t last = 0;
        for (size_t i = 0; i < f.t_s.size() && f.t_s[i] - f.t_s[0] <= horizon + 1e-9; ++i) {
          o.t_s.push_back(f.t_s[i]);
          o.position_m.push_back(f.position_m[i]);
          last = i;
        }
        // The predicted track every recorded sample after the last observed one, to the
        // longest look ahead and a little past it.
        std::vector<double> times;
        for (size_t i = last + 1; i < f.t_s.size(); ++i) {
          times.push_back(f.t_s[i]);
          if (f.t_s[i] > f.t_s[last] + longest_ahead + 0.1) break;
        }
        for (size_t m = 0; m < predictors.size(); ++m) {
          std::vector<Vec3> predicted;
          try {
            predicted = predictors[m]->Predict(o, times).future_m;
          } catch (const FlightError&) {
            predicted.assign(times.size(), o.position_m.back());  // a fit that diverged
          }
          for (double ahead : options.ahead_s) {
            // The recorded sample nearest `ahead` after the last observed one: the plane
            // through it, and where the ball really crossed it.
            size_t j = last + 1;
            while (j + 1 < f.t_s.size() &&
                   std::abs(f.t_s[j + 1] - f.t_s[last] - ahead) < std::abs(f.t_s[j] - f.t_s[last] - ahead)) {
              ++j;
            }
            const Vec3& truth = f.position_m[j];
            const Vec3 at = Crossing(predicted, truth.y());
            HeldOutPrediction h;
            h.flight = index;
            h.half = half;
            h.horizon_s = horizon;
            h.ahead_s = ahead;
            h.predictor = cv.predictors[m];
            h.error_m = at - truth;
            h.error_mm = 1000.0 * h.error_m.norm();
            cv.predictions.push_back(h);
          }
        }
      }
    }
  }
  for (const std::string& name : cv.predictors) {
    for (double horizon : options.horizons_s) {
      std::vector<double> e;
      for (const HeldOutPrediction& h : cv.predictions) {
        if (h.predictor == name && h.horizon_s == horizon) e.push_back(h.error_mm);
      }
      CrossValidationRow row;
      row.predictor = name;
      row.horizon_s = horizon;
      row.predictions = static_cast<int>(e.size());
      double sq = 0.0;
      for (double x : e) sq += x * x;
      row.rmse_mm = e.empty() ? 0.0 : std::sqrt(sq / static_cast<double>(e.size()));
      row.median_mm = Percentile(e, 0.5);
      row.p90_mm = Percentile(e, 0.9);
      row.max_mm = Percentile(e, 1.0);
      cv.rows.push_back(row);
    }
  }
  return cv;
}

IdentifiedRecordings IdentifyRecordings(const Study& study, const std::vector<std::string>& files,
                                        const IdentifyRecordingsOptions& options) {
  const SourceLocation where{files.front(), 0, 0};
  FlightSplitOptions split;
  split.gravity_m_s2 = study.environment.gravity_m_s2;
  split.min_duration_s = options.min_duration_s;
  IdentifiedRecordings out;
  out.loaded = LoadFlights(files, split, options.keep_bounces);
  out.id = IdentifyFlights(study, out.loaded.flights, options.identify, where);
  if (options.cross_validate) {
    std::vector<RecordedFlight> flights = out.loaded.flights;
    if (options.identify.align) {
      Vec3 origin;
      double yaw;
      AlignFlights(flights, &origin, &yaw);
    }
    CrossValidationOptions cvo;
    cvo.identify = options.identify;
    out.cross_validation = CrossValidateFlights(study, flights, cvo, where);
  }
  return out;
}

std::string CrossValidationCsv(const CrossValidation& cv) {
  CsvWriter rows("predictor,horizon_s,predictions,rmse_mm,median_mm,p90_mm,max_mm");
  for (const CrossValidationRow& r : cv.rows) {
    rows.Text(r.predictor).Fixed(r.horizon_s, 3).Int(r.predictions).Fixed(r.rmse_mm, 2);
    rows.Fixed(r.median_mm, 2).Fixed(r.p90_mm, 2).Fixed(r.max_mm, 2).EndRow();
  }
  return rows.str();
}

std::string HeldOutCsv(const CrossValidation& cv) {
  CsvWriter each("launch,half,horizon_s,ahead_s,predictor,error_mm,dx_mm,dy_mm,dz_mm");
  for (const HeldOutPrediction& h : cv.predictions) {
    each.Int(h.flight).Int(h.half).Fixed(h.horizon_s, 3).Fixed(h.ahead_s, 3).Text(h.predictor);
    each.Fixed(h.error_mm, 3);
    for (int c = 0; c < 3; ++c) each.Fixed(1000.0 * h.error_m[c], 3);
    each.EndRow();
  }
  return each.str();
}

}  // namespace throwcam

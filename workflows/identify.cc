#include "workflows/identify.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "dynamics/flight_sensitivity.h"
#include "studies/csv_writer.h"

namespace throwcam {

Quadratic FitQuadratic(const std::vector<double>& t, const std::vector<Vec3>& p) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(t.size()), 3);
  Eigen::MatrixXd y(static_cast<Eigen::Index>(t.size()), 3);
  for (size_t i = 0; i < t.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    a(r, 0) = 1.0;
    a(r, 1) = t[i];
    a(r, 2) = 0.5 * t[i] * t[i];
    y.row(r) = p[i].transpose();
  }
  const Eigen::MatrixXd x = a.colPivHouseholderQr().solve(y);
  Quadratic q;
  q.p0 = x.row(0).transpose();
  q.v0 = x.row(1).transpose();
  q.a = x.row(2).transpose();
  q.rms_m = std::sqrt((a * x - y).squaredNorm() / static_cast<double>(t.size()));
  return q;
}

namespace {

Spread SpreadOf(std::vector<double> v) {
  Spread s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  const size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  for (double x : v) s.mean += x / static_cast<double>(n);
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = n > 1 ? std::sqrt(s.sd / static_cast<double>(n - 1)) : 0.0;
  return s;
}

// Two unit vectors across `along`.
void Across(const Vec3& along, Vec3* e1, Vec3* e2) {
  const Vec3 u = along.normalized();
  const Vec3 ref = std::abs(u.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  *e1 = u.cross(ref).normalized();
  *e2 = u.cross(*e1).normalized();
}

FlightFit FitFlight(const Study& study, const RecordedFlight& f, const IdentifyOptions& options,
                    SensitivityIntegrator& integrator) {
  const ObjectProperties& object = study.object;
  // k per unit C_d: rho A / 2m.
  const double per_cd = study.environment.air_density_kg_m3 * object.CrossSectionM2() /
                        (2.0 * object.mass_kg);
  std::vector<double> t;
  for (double s : f.t_s) t.push_back(s - f.t_s.front());
  const Quadratic q = FitQuadratic(t, f.position_m);
  Vec3 e1, e2;
  Across(q.v0, &e1, &e2);
  // theta: p0 (3), v0 (3), k, [g], [lift along e1, e2].
  const int at_k = 6, at_g = 7, at_l = options.gravity ? 8 : 7;
  const int n_params = at_l + (options.lift ? 2 : 0);
  const auto n = static_cast<Eigen::Index>(t.size());
  Eigen::VectorXd theta(n_params);
  theta.head<3>() = q.p0;
  theta.segment<3>(3) = q.v0;
  theta[at_k] = per_cd * object.drag_coefficient;
  if (options.gravity) theta[at_g] = study.environment.gravity_m_s2;
  if (options.lift) theta.segment<2>(at_l).setZero();
  auto model_of = [&](const Eigen::VectorXd& x, double dg) {
    LiftingFlight m;
    m.gravity_m_s2 =
        Vec3(0, 0, -(options.gravity ? x[at_g] : study.environment.gravity_m_s2) - dg);
    m.drag_per_m = std::max(x[at_k], 0.0);
    if (options.lift) {
      m.lift_per_m = 1.0;
      m.spin_state = x[at_l] * e1 + x[at_l + 1] * e2;
    }
    return m;
  };
  // The lift's size is weakly held (1/m: a lift of 10 m/s^2 at 5 m/s is 0.4) against positions
  // good to a millimetre: the data decide.
  constexpr double kLiftPrior = 1.0, kPositionScaleM = 1e-3;
  const Eigen::Index rows = 3 * n + (options.lift ? 2 : 0);
  auto evaluate = [&](const Eigen::VectorXd& x, Eigen::MatrixXd* jac) {
    const LiftingFlight m = model_of(x, 0.0);
    const SensitiveTrajectory fl = integrator.Fly(m, x.head<3>(), x.segment<3>(3), t, jac != nullptr);
    Eigen::VectorXd r(rows);
    for (Eigen::Index i = 0; i < n; ++i) {
      r.segment<3>(3 * i) = fl.position_m[static_cast<size_t>(i)] - f.position_m[static_cast<size_t>(i)];
    }
    if (options.lift) r.tail<2>() = kPositionScaleM * x.segment<2>(at_l) / kLiftPrior;
    if (!jac) return r;
    jac->setZero(rows, n_params);
    std::vector<Vec3> shifted;
    double dg = 0.0;
    if (options.gravity) {
      dg = 1e-4 * std::max(1.0, std::abs(x[at_g]));
      shifted = integrator.Fly(model_of(x, dg), x.head<3>(), x.segment<3>(3), t, false).position_m;
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      const PositionSensitivity& d = fl.d_position[static_cast<size_t>(i)];
      jac->block<3, 3>(3 * i, 0) = Mat3::Identity();
      jac->block<3, 3>(3 * i, 3) = d.leftCols<3>();
      jac->block<3, 1>(3 * i, at_k) = d.col(3);
      if (options.gravity) {
        // The gravity's magnitude: g up pulls down.
        jac->block<3, 1>(3 * i, at_g) =
            (shifted[static_cast<size_t>(i)] - fl.position_m[static_cast<size_t>(i)]) / dg;
      }
      if (options.lift) {
        jac->block<3, 1>(3 * i, at_l) = d.rightCols<3>() * e1;
        jac->block<3, 1>(3 * i, at_l + 1) = d.rightCols<3>() * e2;
      }
    }
    if (options.lift) jac->block<2, 2>(3 * n, at_l) = kPositionScaleM * Mat2::Identity() / kLiftPrior;
    return r;
  };
  FlightFit fit;
  fit.name = f.name;
  fit.kind = f.after_impact ? "bounce" : f.seen_from_start ? "launch" : "partial";
  fit.samples = static_cast<int>(t.size());
  fit.duration_s = t.back();
  Eigen::MatrixXd jac;
  Eigen::VectorXd r;
  try {
    r = evaluate(theta, &jac);
    double cost = r.squaredNorm(), lambda = 1e-3;
    for (int it = 0; it < options.max_iterations; ++it) {
      fit.iterations = it + 1;
      const Eigen::MatrixXd normal = jac.transpose() * jac;
      const Eigen::VectorXd gradient = jac.transpose() * r;
      bool accepted = false;
      while (lambda < 1e10) {
        Eigen::MatrixXd damped = normal;
        damped.diagonal() += lambda * normal.diagonal();
        const Eigen::VectorXd step = damped.ldlt().solve(-gradient);
        if (!step.allFinite()) break;
        Eigen::VectorXd trial = theta + step;
        trial[at_k] = std::max(trial[at_k], 0.0);
        Eigen::MatrixXd trial_jac;
        const Eigen::VectorXd trial_r = evaluate(trial, &trial_jac);
        if (trial_r.squaredNorm() <= cost) {
          const double gain = cost - trial_r.squaredNorm();
          theta = trial;
          r = trial_r;
          jac = trial_jac;
          cost = trial_r.squaredNorm();
          lambda = std::max(lambda * 0.2, 1e-9);
          accepted = true;
          if (gain < 1e-10 * std::max(cost, 1e-12)) it = options.max_iterations;
          break;
        }
        lambda *= 10.0;
      }
      if (!accepted) break;
    }
  } catch (const FlightError& e) {
    throw InputError({f.name, 0, 0}, std::string("the flight model cannot follow this flight (") +
                                         e.what() + ")");
  }
  double sum = 0.0, worst = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double e = r.segment<3>(3 * i).norm();
    sum += e * e;
    worst = std::max(worst, e);
  }
  fit.at_m = f.position_m;
  for (Eigen::Index i = 0; i < n; ++i) fit.residual_m.push_back(r.segment<3>(3 * i));
  fit.rms_mm = 1000.0 * std::sqrt(sum / static_cast<double>(n));
  fit.max_mm = 1000.0 * worst;
  fit.parabola_rms_mm = 1000.0 * q.rms_m * std::sqrt(3.0);  // per axis -> 3-D
  fit.position_m = theta.head<3>();
  fit.velocity_m_s = theta.segment<3>(3);
  const Vec3& v = fit.velocity_m_s;
  fit.speed_m_s = v.norm();
  fit.azimuth_deg = RadToDeg(std::atan2(v.x(), v.y()));
  fit.inclination_deg = RadToDeg(std::atan2(v.z(), v.head<2>().norm()));
  fit.drag_coefficient = theta[at_k] / per_cd;
  fit.gravity_m_s2 = options.gravity ? theta[at_g] : study.environment.gravity_m_s2;
  if (options.lift) {
    const Vec3 lift = theta[at_l] * e1 + theta[at_l + 1] * e2;
    fit.lift_coefficient = lift.norm() / per_cd;
    if (lift.norm() > 0) fit.spin_axis = lift.normalized();
  }
  return fit;
}

// A field of the fits' residuals, from flights i with i % 2 == half (all: half < 0), every
// stride-th sample.
FlightModelError FieldOf(const std::vector<FlightFit>& fits, int half, size_t stride) {
  FlightModelError e;
  for (size_t f = 0; f < fits.size(); ++f) {
    if (half >= 0 && static_cast<int>(f % 2) != half) continue;
    const FlightFit& fit = fits[f];
    for (size_t i = 0; i < fit.residual_m.size(); i += stride) {
      e.at_m.push_back(fit.at_m[i]);
      e.residual_m.push_back(fit.residual_m[i]);
    }
  }
  return e;
}

void ModelErrorOf(Identification& id) {
  constexpr size_t kModelErrorPoints = 6000;
  size_t samples = 0;
  for (const FlightFit& f : id.flights) samples += f.residual_m.size();
  if (id.flights.size() < 4 || samples == 0) return;
  const size_t stride = (samples + kModelErrorPoints - 1) / kModelErrorPoints;
  id.model_error = FieldOf(id.flights, -1, stride);
  // Two-fold: each half's residuals against the other half's field.
  double before = 0.0, after = 0.0;
  for (int half = 0; half < 2; ++half) {
    const FlightModelError other = FieldOf(id.flights, 1 - half, stride);
    for (size_t f = static_cast<size_t>(half); f < id.flights.size(); f += 2) {
      const FlightFit& fit = id.flights[f];
      for (size_t i = 0; i < fit.residual_m.size(); ++i) {
        before += fit.residual_m[i].squaredNorm();
        after += (fit.residual_m[i] - other.At(fit.at_m[i])).squaredNorm();
      }
    }
  }
  id.residual_rms_mm = 1000.0 * std::sqrt(before / static_cast<double>(samples));
  id.corrected_rms_mm = 1000.0 * std::sqrt(after / static_cast<double>(samples));
}

}  // namespace

LoadedFlights LoadFlights(const std::vector<std::string>& files, const FlightSplitOptions& split,
                          bool keep_bounces) {
  LoadedFlights out;
  for (const std::string& file : files) {
    for (const RecordedTrack& t : ReadRecording(file)) {
      ++out.tracks;
      for (RecordedFlight& f : SplitFlights(t, split)) {
        if (f.after_impact && !keep_bounces) {
          ++out.bounces_left_out;
          continue;
        }
        out.flights.push_back(std::move(f));
      }
    }
  }
  return out;
}

std::string FlightFitsCsv(const Identification& id) {
  CsvWriter csv("flight,name,kind,samples,duration_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,speed_m_s,"
                "azimuth_deg,inclination_deg,drag_coefficient,lift_coefficient,spin_axis_x,"
                "spin_axis_y,spin_axis_z,gravity_m_s2,rms_mm,max_mm,parabola_rms_mm");
  for (size_t i = 0; i < id.flights.size(); ++i) {
    const FlightFit& f = id.flights[i];
    csv.Int(static_cast<long long>(i)).Text(f.name).Text(f.kind).Int(f.samples).Fixed(f.duration_s, 4);
    for (int c = 0; c < 3; ++c) csv.Fixed(f.position_m[c], 5);
    for (int c = 0; c < 3; ++c) csv.Fixed(f.velocity_m_s[c], 5);
    csv.Fixed(f.speed_m_s, 5).Fixed(f.azimuth_deg, 4).Fixed(f.inclination_deg, 4);
    csv.Fixed(f.drag_coefficient, 5).Fixed(f.lift_coefficient, 5);
    for (int c = 0; c < 3; ++c) csv.Fixed(f.spin_axis[c], 4);
    csv.Fixed(f.gravity_m_s2, 4).Fixed(f.rms_mm, 3).Fixed(f.max_mm, 3).Fixed(f.parabola_rms_mm, 3);
    csv.EndRow();
  }
  return csv.str();
}

void AlignFlights(std::vector<RecordedFlight>& flights, Vec3* origin_m, double* yaw_deg) {
  Vec3 origin = Vec3::Zero(), heading = Vec3::Zero();
  for (const RecordedFlight& f : flights) {
    origin += f.position_m.front() / static_cast<double>(flights.size());
    const size_t k = std::min<size_t>(5, f.t_s.size() - 1);
    Vec3 v = (f.position_m[k] - f.position_m[0]) / (f.t_s[k] - f.t_s[0]);
    v.z() = 0;
    if (v.norm() > 0) heading += v.normalized();
  }
  // Heading from +Y toward +X; the flights turned by it about Z land on +Y.
  const double yaw = std::atan2(heading.x(), heading.y());
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (RecordedFlight& f : flights) {
    for (Vec3& p : f.position_m) {
      const Vec3 d = p - origin;
      p = Vec3(c * d.x() - s * d.y(), s * d.x() + c * d.y(), d.z());
    }
  }
  *origin_m = origin;
  *yaw_deg = RadToDeg(yaw);
}

Identification IdentifyFlights(const Study& study, std::vector<RecordedFlight> flights,
                               const IdentifyOptions& options, const SourceLocation& where) {
  flights.erase(std::remove_if(flights.begin(), flights.end(),
                               [](const RecordedFlight& f) { return f.t_s.size() < 10; }),
                flights.end());
  if (flights.empty()) {
    throw InputError(where, "no free flight of 10 samples or more in the recordings");
  }
  Identification id;
  if (options.align) AlignFlights(flights, &id.origin_m, &id.yaw_deg);
  CvodeOptions cvode;
  cvode.relative_tolerance = 1e-8;
  cvode.absolute_tolerance = 1e-9;
  SensitivityIntegrator integrator(cvode);
  std::vector<double> speed, azimuth, inclination, cd, cl, g, rms, parabola;
  Vec3 axis = Vec3::Zero();
  for (const RecordedFlight& f : flights) {
    id.flights.push_back(FitFlight(study, f, options, integrator));
    const FlightFit& fit = id.flights.back();
    g.push_back(fit.gravity_m_s2);
    rms.push_back(fit.rms_mm);
    parabola.push_back(fit.parabola_rms_mm);
  }
  // The launch distribution from the launches (from every flight when none is one).
  const bool any_launch = std::any_of(id.flights.begin(), id.flights.end(),
                                      [](const FlightFit& f) { return f.kind == "launch"; });
  for (const FlightFit& fit : id.flights) {
    if (any_launch && fit.kind != "launch") continue;
    ++id.launches;
    speed.push_back(fit.speed_m_s);
    azimuth.push_back(fit.azimuth_deg);
    inclination.push_back(fit.inclination_deg);
    cd.push_back(fit.drag_coefficient);
    cl.push_back(fit.lift_coefficient);
    id.position_m += fit.position_m;
    axis += fit.spin_axis * fit.lift_coefficient;
  }
  id.position_m /= static_cast<double>(id.launches);
  id.speed_m_s = SpreadOf(speed);
  id.azimuth_deg = SpreadOf(azimuth);
  id.inclination_deg = SpreadOf(inclination);
  id.drag_coefficient = SpreadOf(cd);
  id.lift_coefficient = SpreadOf(cl);
  id.gravity_m_s2 = SpreadOf(g);
  id.rms_mm = SpreadOf(rms);
  id.parabola_rms_mm = SpreadOf(parabola);
  if (axis.norm() > 0) id.spin_axis = axis.normalized();
  ModelErrorOf(id);
  return id;
}

std::string IdentifiedStudyYaml(const Study& study, const Identification& id,
                                const std::vector<std::string>& sources) {
  // throwcam's jitter is uniform within +-w: w = sqrt(3) sd gives the same spread.
  const double k = std::sqrt(3.0);
  auto num = [](double v, int digits = 4) {
    char s[64];
    std::snprintf(s, sizeof s, "%.*f", digits, v);
    return std::string(s);
  };
  std::ostringstream y;
  y << "# Identified by throwcam identify from " << id.launches << " launches of "
    << id.flights.size() << " recorded flights (";
  for (size_t i = 0; i < sources.size(); ++i) y << (i ? ", " : "") << sources[i];
  y << ").\n# Fit residual: median " << num(id.rms_mm.median, 2) << " mm RMS, worst "
    << num(id.rms_mm.max, 2) << " mm. Gravity the flights imply: " << num(id.gravity_m_s2.median, 3)
    << " m/s^2 (median; the study's " << num(study.environment.gravity_m_s2, 2)
    << ": a ratio of " << num(id.gravity_m_s2.median / study.environment.gravity_m_s2, 4)
    << ", the capture's length or clock scale).\n";
  if (id.yaw_deg != 0.0 || !id.origin_m.isZero()) {
    y << "# The flights were aligned (--align): recording = R_z(" << num(-id.yaw_deg, 2)
      << " deg) * study + [" << num(id.origin_m.x()) << ", " << num(id.origin_m.y()) << ", "
      << num(id.origin_m.z()) << "] m.\n";
  }
  y << "# Jitters are uniform half-widths, sqrt(3) x the standard deviation across flights.\n";
  y << "launch:\n";
  y << "  position_m: [" << num(id.position_m.x()) << ", " << num(id.position_m.y()) << ", "
    << num(id.position_m.z()) << "]\n";
  y << "  speed_m_s: " << num(id.speed_m_s.mean) << "\n";
  y << "  azimuth_deg: " << num(id.azimuth_deg.mean, 3) << "\n";
  y << "  inclination_deg: " << num(id.inclination_deg.mean, 3) << "\n";
  const Vec3 spin = id.lift_coefficient.mean > 0 ? Vec3(10.0 * id.spin_axis) : Vec3::Zero();
  y << "  spin_rad_s: [" << num(spin.x(), 3) << ", " << num(spin.y(), 3) << ", " << num(spin.z(), 3)
    << "]   # the lift's axis (the lift's size is object.lift_coefficient)\n";
  y << "  jitter:\n";
  y << "    speed_m_s: " << num(k * id.speed_m_s.sd) << "\n";
  y << "    azimuth_deg: " << num(k * id.azimuth_deg.sd, 3) << "\n";
  y << "    inclination_deg: " << num(k * id.inclination_deg.sd, 3) << "\n";
  y << "    drag_coefficient: " << num(k * id.drag_coefficient.sd) << "\n";
  y << "object:\n";
  y << "  radius_m: " << num(study.object.radius_m, 5) << "   # the study's: C_d and C_L are per its area and mass\n";
  y << "  mass_kg: " << num(study.object.mass_kg, 5) << "\n";
  y << "  drag_coefficient: " << num(id.drag_coefficient.mean) << "\n";
  y << "  lift_coefficient: " << num(id.lift_coefficient.mean) << "\n";
  if (!id.model_error.empty()) {
    y << "prediction:\n";
    y << "  # The flight model's error field where these flights went (written beside this fragment;\n"
      << "  # the path is relative to the study it goes into). Each half of the flights corrected by\n"
      << "  # the other half's field: fit residual " << num(id.residual_rms_mm, 2) << " -> "
      << num(id.corrected_rms_mm, 2) << " mm RMS.\n";
    y << "  model_error: model_error.csv\n";
  }
  return y.str();
}

}  // namespace throwcam

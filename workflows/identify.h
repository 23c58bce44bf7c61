// The identify workflow: the flight model fitted to recorded flights, and from the fits the
// study's launch distribution and object, as a study fragment a user plans with.
//
// Each flight is fitted by Levenberg-Marquardt through CVODES flights with their
// sensitivities: its start (position, velocity), the drag k = rho C_d A / 2m, the Magnus lift
// (a vector across the launch's direction: its size is k_L = rho C_L A / 2m, its direction the
// spin axis) and the gravity the data implies. A length scale s of the capture makes the
// flight's gravity s g and its drag k / s, so a g of 9.6 m/s^2 where 9.81 is known says the
// capture reads 2 % short (or its clock 1 % slow).
#pragma once

#include <string>
#include <vector>

#include "dynamics/model_error.h"
#include "studies/recorded_flights.h"
#include "studies/study.h"

namespace throwcam {

struct IdentifyOptions {
  bool lift = true;            // fit the Magnus lift; false: drag only
  bool gravity = true;         // fit the gravity; false: the study's
  bool align = false;          // move the flights to throwcam's frame (see AlignFlights)
  int max_iterations = 40;
};

struct FlightFit {
  std::string name;
  // launch: the track shows the ball before it (at rest, in a hand) and it is no bounce;
  // partial: the recording starts in flight; bounce: just after an impact. Only launches make
  // the launch distribution.
  std::string kind = "launch";
  int samples = 0;
  double duration_s = 0.0;
  Vec3 position_m = Vec3::Zero();  // at the flight's first sample, in the study's frame
  Vec3 velocity_m_s = Vec3::Zero();
  double speed_m_s = 0.0, azimuth_deg = 0.0, inclination_deg = 0.0;
  double drag_coefficient = 0.0;   // from k with the study's object (radius, mass, air)
  double lift_coefficient = 0.0;   // from the lift's size, the same way
  Vec3 spin_axis = Vec3::Zero();   // the lift's direction across the flight (unit; 0: none)
  double gravity_m_s2 = 0.0;       // what the flight implies
  double rms_mm = 0.0;             // the fit's residual, RMS over samples and axes (3-D)
  double max_mm = 0.0;
  double parabola_rms_mm = 0.0;    // a free quadratic per axis, for comparison
  int iterations = 0;
  // Each sample: where it was recorded, and the fit's residual there (its flight minus the
  // recorded position).
  std::vector<Vec3> at_m, residual_m;
};

struct Spread {
  double mean = 0.0, sd = 0.0, min = 0.0, max = 0.0, median = 0.0;
};

struct Identification {
  std::vector<FlightFit> flights;
  // The frame the flights were moved to (align): study = R_z(yaw) (recording - origin), R_z
  // counterclockwise seen from above.
  Vec3 origin_m = Vec3::Zero();
  double yaw_deg = 0.0;
  int launches = 0;  // the flights the launch distribution is made of
  Spread speed_m_s, azimuth_deg, inclination_deg, drag_coefficient, lift_coefficient, gravity_m_s2,
      rms_mm, parabola_rms_mm;  // the launches', but the last three: every flight's
  Vec3 position_m = Vec3::Zero();  // the mean start
  Vec3 spin_axis = Vec3::Zero();   // the mean lift direction (unit; 0: no lift fitted)
  // The model's error field from every flight's residuals (every k-th sample, at most
  // kModelErrorPoints of them), and the fit residual's RMS over the flights before and after
  // taking it off, each half of the flights corrected by the other half's field (so it is
  // no flight's own residual that is taken off).
  FlightModelError model_error;
  double residual_rms_mm = 0.0, corrected_rms_mm = 0.0;
};

// A quadratic per axis, p0 + v0 t + a t^2 / 2, fitted by least squares; its RMS residual
// per axis.
struct Quadratic {
  Vec3 p0, v0, a;
  double rms_m = 0.0;
};
Quadratic FitQuadratic(const std::vector<double>& t, const std::vector<Vec3>& p);

// The free flights of recordings (ReadRecording, SplitFlights), in file order; the flights
// that follow an impact only with `keep_bounces`.
struct LoadedFlights {
  std::vector<RecordedFlight> flights;
  int tracks = 0;
  int bounces_left_out = 0;
};
LoadedFlights LoadFlights(const std::vector<std::string>& files, const FlightSplitOptions& split,
                          bool keep_bounces);

// The recording's frame to throwcam's: the origin at the flights' mean start, the mean
// horizontal launch direction along +Y (a rotation about Z; the recording's Z must be up).
void AlignFlights(std::vector<RecordedFlight>& flights, Vec3* origin_m, double* yaw_deg);

// InputError (at `where`) with fewer than one flight of 10 samples; a flight the model cannot
// follow is refused by name.
Identification IdentifyFlights(const Study& study, std::vector<RecordedFlight> flights,
                               const IdentifyOptions& options, const SourceLocation& where);

// Each flight's fit as CSV (flights.csv): its start, launch, drag, lift, gravity, residuals.
std::string FlightFitsCsv(const Identification& id);

// The study fragment (launch: and object:) of the identification, as YAML with comments.
std::string IdentifiedStudyYaml(const Study& study, const Identification& id,
                                const std::vector<std::string>& sources);

}  // namespace throwcam

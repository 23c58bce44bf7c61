#include "dynamics/cvode_integrator.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include "core/check.h"
#include "dynamics/adams_cvode.h"

namespace throwcam {

struct CvodeIntegrator::Impl {
  explicit Impl(const CvodeOptions& o)
      : ode(6, &Rhs, &Root, this, o.relative_tolerance, o.absolute_tolerance, o.max_steps,
            o.max_order) {}
  // Per-throw data the callbacks read.
  const FlightModel* model = nullptr;
  double catch_plane_y_m = 0.0;
  AdamsCvode ode;

  static int Rhs(realtype /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
    const auto* self = static_cast<const Impl*>(user_data);
    const realtype* s = N_VGetArrayPointer(y);
    realtype* d = N_VGetArrayPointer(ydot);
    const Vec3 velocity(s[3], s[4], s[5]);
    const Vec3 a = self->model->Acceleration(velocity);
    d[0] = s[3];
    d[1] = s[4];
    d[2] = s[5];
    d[3] = a.x();
    d[4] = a.y();
    d[5] = a.z();
    return 0;
  }

  // g(t) = y(t) - y_catch: zero where the ball crosses the catch plane.
  static int Root(realtype /*t*/, N_Vector y, realtype* g, void* user_data) {
    const auto* self = static_cast<const Impl*>(user_data);
    g[0] = N_VGetArrayPointer(y)[1] - self->catch_plane_y_m;
    return 0;
  }
};

CvodeIntegrator::CvodeIntegrator(CvodeOptions options)
    : impl_(std::make_unique<Impl>(options)), options_(options) {}

CvodeIntegrator::~CvodeIntegrator() = default;

Trajectory CvodeIntegrator::Fly(const Throw& t, const Environment& environment,
                                const CaptureOptions& capture) {
  const FlightModel model = FlightModel::Make(t.object, environment, t.launch.spin_rad_s);
  return Fly(model, t.launch.position_m, t.launch.VelocityMS(), capture);
}

Trajectory CvodeIntegrator::Fly(const FlightModel& model, const Vec3& position_m,
                                const Vec3& velocity_m_s, const CaptureOptions& capture,
                                bool follow_to_plane) {
  THROWCAM_CHECK(capture.fps > 0 && capture.frames >= 1, "fps =", capture.fps,
                 "frames =", capture.frames);
  THROWCAM_CHECK(position_m.y() < capture.catch_plane_y_m, "launch y_m =", position_m.y(),
                 "is not before the catch plane y_m =", capture.catch_plane_y_m);
  THROWCAM_CHECK(position_m.allFinite() && velocity_m_s.allFinite(), "launch state not finite");
  Impl& m = *impl_;
  m.model = &model;
  m.catch_plane_y_m = capture.catch_plane_y_m;
  m.ode.errors.last.clear();

  realtype* s = m.ode.State();
  for (int i = 0; i < 3; ++i) {
    s[i] = position_m[i];
    s[3 + i] = velocity_m_s[i];
  }
  m.ode.errors.Check(CVodeReInit(m.ode.cvode, 0.0, m.ode.state), "CVodeReInit");

  Trajectory out;
  out.t_s.reserve(static_cast<size_t>(capture.frames));
  out.position_m.reserve(static_cast<size_t>(capture.frames));
  out.velocity_m_s.reserve(static_cast<size_t>(capture.frames));
  auto record = [&](double t) {
    out.t_s.push_back(t);
    out.position_m.emplace_back(s[0], s[1], s[2]);
    out.velocity_m_s.emplace_back(s[3], s[4], s[5]);
  };
  auto record_catch = [&](double t) {
    out.catch_event = CatchEvent{t, Vec3(s[0], s[1], s[2]), Vec3(s[3], s[4], s[5])};
  };

  record(0.0);
  for (int k = 1; k < capture.frames; ++k) {
    realtype t_reached = 0.0;
    const int flag = CVode(m.ode.cvode, capture.FrameTimeS(k), m.ode.state, &t_reached, CV_NORMAL);
    m.ode.errors.CheckStep(flag, "CVode");
    if (flag == CV_ROOT_RETURN) {
      record_catch(t_reached);
      break;
    }
    record(t_reached);
  }
  if (!out.catch_event && follow_to_plane) {
    // All frames were before the plane: fly on until it is crossed, or give up.
    realtype t_reached = 0.0;
    const int flag = CVode(m.ode.cvode, options_.max_flight_s, m.ode.state, &t_reached, CV_NORMAL);
    if (flag == CV_ROOT_RETURN) {
      record_catch(t_reached);
    } else if (flag < 0 && flag != CV_TOO_MUCH_WORK) {
      m.ode.errors.CheckStep(flag, "CVode");
    }
  }
  long value = 0;
  CVodeGetNumSteps(m.ode.cvode, &value);
  summary_.steps = value;
  CVodeGetNumRhsEvals(m.ode.cvode, &value);
  summary_.rhs_evaluations = value;
  CVodeGetNumGEvals(m.ode.cvode, &value);
  summary_.root_evaluations = value;
  m.model = nullptr;
  return out;
}

}  // namespace throwcam

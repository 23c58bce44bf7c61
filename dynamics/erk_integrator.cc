#include "dynamics/erk_integrator.h"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cstdlib>
#include <string>

#include "dynamics/sundials_errors.h"

namespace throwcam {

struct ErkIntegrator::Impl {
  SUNContext context = nullptr;
  N_Vector state = nullptr;
  void* arkode = nullptr;
  const FlightModel* model = nullptr;
  double catch_plane_y_m = 0.0;
  SundialsErrors<&ERKStepGetReturnFlagName> errors;

  static int Rhs(realtype /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
    const auto* self = static_cast<const Impl*>(user_data);
    const realtype* s = N_VGetArrayPointer(y);
    realtype* d = N_VGetArrayPointer(ydot);
    const Vec3 a = self->model->Acceleration(Vec3(s[3], s[4], s[5]));
    for (int i = 0; i < 3; ++i) {
      d[i] = s[3 + i];
      d[3 + i] = a[i];
    }
    return 0;
  }
  static int Root(realtype /*t*/, N_Vector y, realtype* g, void* user_data) {
    g[0] = N_VGetArrayPointer(y)[1] - static_cast<const Impl*>(user_data)->catch_plane_y_m;
    return 0;
  }
  void Check(int flag, const char* call) const { errors.Check(flag, call); }
};

namespace {

ARKODE_ERKTableID Table(ErkMethod method) {
  switch (method) {
    case ErkMethod::kDormandPrince45:
      return ARKODE_DORMAND_PRINCE_7_4_5;
    case ErkMethod::kVerner56:
      return ARKODE_VERNER_8_5_6;
    case ErkMethod::kFehlberg78:
      return ARKODE_FEHLBERG_13_7_8;
  }
  return ARKODE_VERNER_8_5_6;
}

}  // namespace

ErkIntegrator::ErkIntegrator(ErkOptions options)
    : impl_(std::make_unique<Impl>()), options_(options) {
  THROWCAM_CHECK(options.relative_tolerance > 0 && options.absolute_tolerance > 0,
                 "rtol =", options.relative_tolerance, "atol =", options.absolute_tolerance);
  Impl& m = *impl_;
  THROWCAM_CHECK(SUNContext_Create(nullptr, &m.context) == 0, "SUNContext_Create failed");
  m.state = N_VNew_Serial(6, m.context);
  THROWCAM_CHECK(m.state != nullptr, "N_VNew_Serial failed");
  N_VConst(0.0, m.state);
  m.arkode = ERKStepCreate(&Impl::Rhs, 0.0, m.state, m.context);
  THROWCAM_CHECK(m.arkode != nullptr, "ERKStepCreate failed");
  m.Check(ERKStepSetErrHandlerFn(m.arkode, &decltype(m.errors)::Handler, &m.errors),
          "ERKStepSetErrHandlerFn");
  m.Check(ERKStepSStolerances(m.arkode, options.relative_tolerance, options.absolute_tolerance),
          "ERKStepSStolerances");
  m.Check(ERKStepSetTableNum(m.arkode, Table(options.method)), "ERKStepSetTableNum");
  m.Check(ERKStepSetUserData(m.arkode, &m), "ERKStepSetUserData");
  m.Check(ERKStepSetMaxNumSteps(m.arkode, options.max_steps), "ERKStepSetMaxNumSteps");
  m.Check(ERKStepRootInit(m.arkode, 1, &Impl::Root), "ERKStepRootInit");
  int upward = 1;
  m.Check(ERKStepSetRootDirection(m.arkode, &upward), "ERKStepSetRootDirection");
}

ErkIntegrator::~ErkIntegrator() {
  Impl& m = *impl_;
  ERKStepFree(&m.arkode);
  N_VDestroy(m.state);
  SUNContext_Free(&m.context);
}

Trajectory ErkIntegrator::Fly(const Throw& t, const Environment& environment,
                              const CaptureOptions& capture) {
  const FlightModel model = FlightModel::Make(t.object, environment, t.launch.spin_rad_s);
  return Fly(model, t.launch.position_m, t.launch.VelocityMS(), capture);
}

Trajectory ErkIntegrator::Fly(const FlightModel& model, const Vec3& position_m,
                              const Vec3& velocity_m_s, const CaptureOptions& capture,
                              bool follow_to_plane) {
  THROWCAM_CHECK(capture.fps > 0 && capture.frames >= 1, "fps =", capture.fps,
                 "frames =", capture.frames);
  THROWCAM_CHECK(position_m.y() < capture.catch_plane_y_m, "launch y_m =", position_m.y(),
                 "is not before the catch plane y_m =", capture.catch_plane_y_m);
  Impl& m = *impl_;
  m.model = &model;
  m.catch_plane_y_m = capture.catch_plane_y_m;
  m.errors.last.clear();
  realtype* s = N_VGetArrayPointer(m.state);
  for (int i = 0; i < 3; ++i) {
    s[i] = position_m[i];
    s[3 + i] = velocity_m_s[i];
  }
  m.Check(ERKStepReInit(m.arkode, &Impl::Rhs, 0.0, m.state), "ERKStepReInit");
  Trajectory out;
  auto record = [&](double t) {
    out.t_s.push_back(t);
    out.position_m.emplace_back(s[0], s[1], s[2]);
    out.velocity_m_s.emplace_back(s[3], s[4], s[5]);
  };
  auto step = [&](double tout, double* reached) {
    realtype t = 0.0;
    const int flag = ERKStepEvolve(m.arkode, tout, m.state, &t, ARK_NORMAL);
    *reached = t;
    return flag;
  };
  record(0.0);
  for (int k = 1; k < capture.frames; ++k) {
    double t = 0.0;
    const int flag = step(capture.FrameTimeS(k), &t);
    if (flag < 0) m.errors.CheckStep(flag, "ERKStepEvolve");
    if (flag == ARK_ROOT_RETURN) {
      out.catch_event = CatchEvent{t, Vec3(s[0], s[1], s[2]), Vec3(s[3], s[4], s[5])};
      break;
    }
    record(t);
  }
  if (!out.catch_event && follow_to_plane) {
    double t = 0.0;
    const int flag = step(options_.max_flight_s, &t);
    if (flag == ARK_ROOT_RETURN) {
      out.catch_event = CatchEvent{t, Vec3(s[0], s[1], s[2]), Vec3(s[3], s[4], s[5])};
    } else if (flag < 0 && flag != ARK_TOO_MUCH_WORK) {
      m.errors.CheckStep(flag, "ERKStepEvolve");
    }
  }
  long value = 0;
  ERKStepGetNumSteps(m.arkode, &value);
  summary_.steps = value;
  ERKStepGetNumRhsEvals(m.arkode, &value);
  summary_.rhs_evaluations = value;
  ERKStepGetNumGEvals(m.arkode, &value);
  summary_.root_evaluations = value;
  m.model = nullptr;
  return out;
}

}  // namespace throwcam

#include "dynamics/flight_sensitivity.h"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "core/check.h"
#include "dynamics/sundials_errors.h"

namespace throwcam {
namespace {

Mat3 CrossMatrix(const Vec3& a) {
  Mat3 m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

// Sensitivity parameters: the launch velocity (3, initial values), k, s (3).
constexpr int kWithoutLift = 4;
constexpr int kWithLift = 7;

}  // namespace

struct SensitivityIntegrator::Impl {
  // One CVODES solver for each count of sensitivities (4 without lift, 7 with), created when
  // first needed; a flight without sensitivities uses either with them toggled off.
  struct Solver {
    int sensitivities = 0;
    void* cvode = nullptr;
    N_Vector y = nullptr;
    N_Vector* yS = nullptr;
    SUNNonlinearSolver nls = nullptr;
    SUNNonlinearSolver nls_sens = nullptr;
  };
  SUNContext context = nullptr;
  std::array<Solver, 2> solvers;
  // Per-flight data the callbacks read.
  const LiftingFlight* model = nullptr;
  double catch_plane_y_m = 0.0;
  SundialsErrors<&CVodeGetReturnFlagName> errors;

  static Vec3 Acceleration(const LiftingFlight& m, const Vec3& v) {
    const double speed = v.norm();
    return m.gravity_m_s2 - m.drag_per_m * speed * v + m.lift_per_m * speed * m.spin_state.cross(v);
  }

  static int Rhs(realtype /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
    const auto* self = static_cast<const Impl*>(user_data);
    const realtype* s = N_VGetArrayPointer(y);
    realtype* d = N_VGetArrayPointer(ydot);
    const Vec3 a = Acceleration(*self->model, Vec3(s[3], s[4], s[5]));
    for (int i = 0; i < 3; ++i) {
      d[i] = s[3 + i];
      d[3 + i] = a[i];
    }
    return 0;
  }

  // d/dt (d y / d q_i) = J (d y / d q_i) + d f / d q_i, J = [0 I; 0 A], A = d v' / d v.
  static int SensRhs(int ns, realtype /*t*/, N_Vector y, N_Vector /*ydot*/, N_Vector* yS,
                     N_Vector* ySdot, void* user_data, N_Vector /*tmp1*/, N_Vector /*tmp2*/) {
    const auto* self = static_cast<const Impl*>(user_data);
    const LiftingFlight& m = *self->model;
    const realtype* s = N_VGetArrayPointer(y);
    const Vec3 v(s[3], s[4], s[5]);
    const double speed = v.norm();
    Mat3 a = Mat3::Zero();
    if (speed > 0) {
      const Vec3 sv = m.spin_state.cross(v);
      a = -m.drag_per_m * (speed * Mat3::Identity() + v * v.transpose() / speed) +
          m.lift_per_m * (sv * v.transpose() / speed + speed * CrossMatrix(m.spin_state));
    }
    for (int i = 0; i < ns; ++i) {
      const realtype* q = N_VGetArrayPointer(yS[i]);
      realtype* d = N_VGetArrayPointer(ySdot[i]);
      Vec3 dv = a * Vec3(q[3], q[4], q[5]);
      if (i == 3) dv += -speed * v;                                         // d / d k
      if (i >= 4) dv += m.lift_per_m * speed * Vec3::Unit(i - 4).cross(v);  // d / d s
      for (int j = 0; j < 3; ++j) {
        d[j] = q[3 + j];
        d[3 + j] = dv[j];
      }
    }
    return 0;
  }

  static int Root(realtype /*t*/, N_Vector y, realtype* g, void* user_data) {
    const auto* self = static_cast<const Impl*>(user_data);
    g[0] = N_VGetArrayPointer(y)[1] - self->catch_plane_y_m;
    return 0;
  }

  void Check(int flag, const char* call) const { errors.Check(flag, call); }
  void CheckStep(int flag) const { errors.CheckStep(flag, "CVode"); }

  Solver& SolverFor(int ns, const CvodeOptions& options) {
    Solver& solver = solvers[ns == kWithoutLift ? 0 : 1];
    if (solver.cvode != nullptr) return solver;
    solver.sensitivities = ns;
    solver.y = N_VNew_Serial(6, context);
    THROWCAM_CHECK(solver.y != nullptr, "N_VNew_Serial failed");
    N_VConst(0.0, solver.y);
    // Fused vector operations: the corrector's sums over the state and its sensitivities as
    // one loop each (the vectors are short, the calls' overhead is what costs).
    THROWCAM_CHECK(N_VEnableFusedOps_Serial(solver.y, SUNTRUE) == 0, "N_VEnableFusedOps_Serial");
    solver.yS = N_VCloneVectorArray(ns, solver.y);
    THROWCAM_CHECK(solver.yS != nullptr, "N_VCloneVectorArray failed");
    for (int i = 0; i < ns; ++i) N_VConst(0.0, solver.yS[i]);
    solver.cvode = CVodeCreate(CV_ADAMS, context);
    THROWCAM_CHECK(solver.cvode != nullptr, "CVodeCreate failed");
    void* c = solver.cvode;
    Check(CVodeSetErrHandlerFn(c, &decltype(errors)::Handler, &errors), "CVodeSetErrHandlerFn");
    Check(CVodeInit(c, &Impl::Rhs, 0.0, solver.y), "CVodeInit");
    Check(CVodeSStolerances(c, options.relative_tolerance, options.absolute_tolerance),
          "CVodeSStolerances");
    Check(CVodeSetUserData(c, this), "CVodeSetUserData");
    Check(CVodeSetMaxNumSteps(c, options.max_steps), "CVodeSetMaxNumSteps");
    Check(CVodeSetMaxOrd(c, options.max_order), "CVodeSetMaxOrd");
    solver.nls = SUNNonlinSol_FixedPoint(solver.y, 0, context);
    THROWCAM_CHECK(solver.nls != nullptr, "SUNNonlinSol_FixedPoint failed");
    Check(CVodeSetNonlinearSolver(c, solver.nls), "CVodeSetNonlinearSolver");
    Check(CVodeRootInit(c, 1, &Impl::Root), "CVodeRootInit");
    int upward = 1;
    Check(CVodeSetRootDirection(c, &upward), "CVodeSetRootDirection");
    // The sensitivities corrected with the state, on the state's steps: their own error
    // estimates stay out of the step control (in it, the physics predictor took 20 % longer;
    // the tests find them within 1e-7 of a fine RK4's variational equations without).
    Check(CVodeSensInit(c, ns, CV_SIMULTANEOUS, &Impl::SensRhs, solver.yS), "CVodeSensInit");
    Check(CVodeSensEEtolerances(c), "CVodeSensEEtolerances");
    Check(CVodeSetSensErrCon(c, SUNFALSE), "CVodeSetSensErrCon");
    solver.nls_sens = SUNNonlinSol_FixedPointSens(ns + 1, solver.y, 0, context);
    THROWCAM_CHECK(solver.nls_sens != nullptr, "SUNNonlinSol_FixedPointSens failed");
    Check(CVodeSetNonlinearSolverSensSim(c, solver.nls_sens), "CVodeSetNonlinearSolverSensSim");
    return solver;
  }
};

SensitivityIntegrator::SensitivityIntegrator(CvodeOptions options)
    : impl_(std::make_unique<Impl>()), options_(options) {
  THROWCAM_CHECK(options.relative_tolerance > 0 && options.absolute_tolerance > 0,
                 "rtol =", options.relative_tolerance, "atol =", options.absolute_tolerance);
  THROWCAM_CHECK(SUNContext_Create(nullptr, &impl_->context) == 0, "SUNContext_Create failed");
}

SensitivityIntegrator::~SensitivityIntegrator() {
  for (Impl::Solver& s : impl_->solvers) {
    if (s.cvode == nullptr) continue;
    CVodeFree(&s.cvode);
    SUNNonlinSolFree(s.nls);
    SUNNonlinSolFree(s.nls_sens);
    N_VDestroyVectorArray(s.yS, s.sensitivities);
    N_VDestroy(s.y);
  }
  SUNContext_Free(&impl_->context);
}

SensitiveTrajectory SensitivityIntegrator::Fly(const LiftingFlight& model, const Vec3& p0,
                                               const Vec3& v0, const std::vector<double>& times_s,
                                               bool sensitivities,
                                               std::optional<double> catch_plane_y_m) {
  THROWCAM_CHECK(p0.allFinite() && v0.allFinite(), "launch state not finite");
  for (size_t i = 0; i < times_s.size(); ++i) {
    THROWCAM_CHECK(times_s[i] >= 0 && (i == 0 || times_s[i] > times_s[i - 1]),
                   "flight times must increase from 0, got", times_s[i]);
  }
  Impl& m = *impl_;
  const int ns = model.lift_per_m != 0.0 ? kWithLift : kWithoutLift;
  Impl::Solver& solver = m.SolverFor(ns, options_);
  m.model = &model;
  m.catch_plane_y_m = catch_plane_y_m.value_or(std::numeric_limits<double>::infinity());
  m.errors.last.clear();
  realtype* y = N_VGetArrayPointer(solver.y);
  for (int i = 0; i < 3; ++i) {
    y[i] = p0[i];
    y[3 + i] = v0[i];
  }
  m.Check(CVodeReInit(solver.cvode, 0.0, solver.y), "CVodeReInit");
  if (sensitivities) {
    for (int i = 0; i < ns; ++i) {
      N_VConst(0.0, solver.yS[i]);
      if (i < 3) N_VGetArrayPointer(solver.yS[i])[3 + i] = 1.0;  // d v0 / d v0
    }
    m.Check(CVodeSensReInit(solver.cvode, CV_SIMULTANEOUS, solver.yS), "CVodeSensReInit");
  } else {
    m.Check(CVodeSensToggleOff(solver.cvode), "CVodeSensToggleOff");
  }

  SensitiveTrajectory out;
  out.position_m.reserve(times_s.size());
  out.velocity_m_s.reserve(times_s.size());
  auto record = [&]() {
    out.position_m.emplace_back(y[0], y[1], y[2]);
    out.velocity_m_s.emplace_back(y[3], y[4], y[5]);
    if (!sensitivities) return;
    PositionSensitivity d = PositionSensitivity::Zero();
    for (int i = 0; i < ns; ++i) {
      const realtype* q = N_VGetArrayPointer(solver.yS[i]);
      d.col(i) = Vec3(q[0], q[1], q[2]);
    }
    out.d_position.push_back(d);
  };
  double t = 0.0;
  for (double tout : times_s) {
    if (tout > t) {
      realtype reached = 0.0;
      const int flag = CVode(solver.cvode, tout, solver.y, &reached, CV_NORMAL);
      m.CheckStep(flag);
      if (flag == CV_ROOT_RETURN) {
        // The plane comes before this time: the positions beyond it are still wanted (the
        // frames a predictor is asked for), so the flight goes on after the event.
        out.catch_event = CatchEvent{reached, Vec3(y[0], y[1], y[2]), Vec3(y[3], y[4], y[5])};
        const int again = CVode(solver.cvode, tout, solver.y, &reached, CV_NORMAL);
        m.CheckStep(again);
      }
      t = reached;
      if (sensitivities) m.Check(CVodeGetSens(solver.cvode, &reached, solver.yS), "CVodeGetSens");
    }
    record();
  }
  if (catch_plane_y_m && !out.catch_event && p0.y() < *catch_plane_y_m) {
    realtype reached = 0.0;
    const int flag = CVode(solver.cvode, options_.max_flight_s, solver.y, &reached, CV_NORMAL);
    if (flag == CV_ROOT_RETURN) {
      out.catch_event = CatchEvent{reached, Vec3(y[0], y[1], y[2]), Vec3(y[3], y[4], y[5])};
    } else if (flag < 0 && flag != CV_TOO_MUCH_WORK) {
      m.CheckStep(flag);
    }
  }
  m.model = nullptr;
  return out;
}

}  // namespace throwcam

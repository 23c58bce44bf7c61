#include "dynamics/adams_cvode.h"

#include "core/check.h"

namespace throwcam {

AdamsCvode::AdamsCvode(int states, CVRhsFn rhs, CVRootFn root, void* user_data,
                       double relative_tolerance, double absolute_tolerance, long max_steps,
                       int max_order) {
  THROWCAM_CHECK(relative_tolerance > 0 && absolute_tolerance > 0, "rtol =", relative_tolerance,
                 "atol =", absolute_tolerance);
  THROWCAM_CHECK(SUNContext_Create(nullptr, &context) == 0, "SUNContext_Create failed");
  state = N_VNew_Serial(states, context);
  THROWCAM_CHECK(state != nullptr, "N_VNew_Serial failed");
  N_VConst(0.0, state);
  cvode = CVodeCreate(CV_ADAMS, context);
  THROWCAM_CHECK(cvode != nullptr, "CVodeCreate failed");
  errors.Check(CVodeSetErrHandlerFn(cvode, &decltype(errors)::Handler, &errors),
               "CVodeSetErrHandlerFn");
  errors.Check(CVodeInit(cvode, rhs, 0.0, state), "CVodeInit");
  errors.Check(CVodeSStolerances(cvode, relative_tolerance, absolute_tolerance),
               "CVodeSStolerances");
  errors.Check(CVodeSetUserData(cvode, user_data), "CVodeSetUserData");
  errors.Check(CVodeSetMaxNumSteps(cvode, max_steps), "CVodeSetMaxNumSteps");
  errors.Check(CVodeSetMaxOrd(cvode, max_order), "CVodeSetMaxOrd");
  solver = SUNNonlinSol_FixedPoint(state, 0, context);
  THROWCAM_CHECK(solver != nullptr, "SUNNonlinSol_FixedPoint failed");
  errors.Check(CVodeSetNonlinearSolver(cvode, solver), "CVodeSetNonlinearSolver");
  errors.Check(CVodeRootInit(cvode, 1, root), "CVodeRootInit");
  int upward = 1;  // only crossings toward +Y end the flight
  errors.Check(CVodeSetRootDirection(cvode, &upward), "CVodeSetRootDirection");
}

AdamsCvode::~AdamsCvode() {
  CVodeFree(&cvode);
  SUNNonlinSolFree(solver);
  N_VDestroy(state);
  SUNContext_Free(&context);
}

}  // namespace throwcam

// The CVODE set-up the flight integrators share (the sphere's and the rigid body's): Adams-
// Moulton with fixed-point iterations (a flight is not stiff) over `states` values, the
// tolerances and step and order limits, and one root function whose upward crossings end the
// flight (the catch plane). Owns the solver; its callbacks get `user_data`.
#pragma once

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "dynamics/sundials_errors.h"

namespace throwcam {

struct AdamsCvode {
  SUNContext context = nullptr;
  N_Vector state = nullptr;
  SUNNonlinearSolver solver = nullptr;
  void* cvode = nullptr;
  SundialsErrors<&CVodeGetReturnFlagName> errors;

  AdamsCvode(int states, CVRhsFn rhs, CVRootFn root, void* user_data, double relative_tolerance,
             double absolute_tolerance, long max_steps, int max_order);
  ~AdamsCvode();
  AdamsCvode(const AdamsCvode&) = delete;
  AdamsCvode& operator=(const AdamsCvode&) = delete;

  realtype* State() const { return N_VGetArrayPointer(state); }
};

}  // namespace throwcam

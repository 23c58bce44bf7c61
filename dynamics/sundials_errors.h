// What the SUNDIALS integrators share: the solver's last error message, kept by the error
// handler it calls, and the checks that turn a failing call into an exception naming it.
#pragma once

#include <cstdlib>
#include <string>

#include "core/check.h"
#include "dynamics/cvode_integrator.h"

namespace throwcam {

// `FlagName`: the solver's ...GetReturnFlagName (its text is the caller's to free).
template <char* (*FlagName)(long int)>
struct SundialsErrors {
  std::string last;

  // The solver's error handler; its user data is this.
  static void Handler(int /*code*/, const char* module, const char* function, char* message,
                      void* user_data) {
    static_cast<SundialsErrors*>(user_data)->last =
        std::string(module) + "/" + function + ": " + message;
  }
  std::string Failure(int flag, const char* call) const {
    char* name = FlagName(flag);
    std::string text = std::string(call) + " failed with " + name;
    std::free(name);
    if (!last.empty()) text += " (" + last + ")";
    return text;
  }
  // Setting the solver up: a failure is the program's.
  void Check(int flag, const char* call) const {
    if (flag < 0) throw Error(Failure(flag, call));
  }
  // A step of the flight: a failure is the flight's (the study's values).
  void CheckStep(int flag, const char* call) const {
    if (flag < 0) throw FlightError(Failure(flag, call));
  }
};

}  // namespace throwcam

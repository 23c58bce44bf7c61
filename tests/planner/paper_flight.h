// The paper's nominal throw for planner tests: finely sampled (constraints) and at the
// frame rate (objective).
#pragma once

#include <vector>

#include "dynamics/cvode_integrator.h"

namespace throwcam {

struct PaperFlight {
  Trajectory nominal;
  std::vector<Trajectory> throws;

  PaperFlight() {
    CvodeIntegrator integrator;
    CaptureOptions dense;
    dense.fps = 600;
    dense.frames = 161;
    nominal = integrator.Fly(Throw{}, Environment{}, dense);
    throws.push_back(integrator.Fly(Throw{}, Environment{}, CaptureOptions{}));
  }
};

}  // namespace throwcam

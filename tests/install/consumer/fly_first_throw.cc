// fly_first_throw STUDY: the study's first throw, flown by throwcam's CVODE integrator, and
// where it crosses the catch plane.
#include <cstdio>

#include "dynamics/cvode_integrator.h"
#include "studies/study_loader.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fly_first_throw STUDY\n");
    return 2;
  }
  try {
    const throwcam::LoadedStudy loaded = throwcam::LoadStudy(argv[1]);
    const throwcam::Study& s = loaded.study;
    const throwcam::Throw t = throwcam::DrawThrow(s.launch, s.object,
                                                  static_cast<std::uint64_t>(s.seed), 0);
    throwcam::CvodeIntegrator integrator;
    const throwcam::Trajectory flight = integrator.Fly(t, s.environment, s.capture);
    if (!flight.catch_event) {
      std::fprintf(stderr, "the throw does not reach the catch plane\n");
      return 1;
    }
    const throwcam::Vec3& p = flight.catch_event->position_m;
    std::printf("%s: throw 0 crosses the catch plane at (%.4f, %.4f, %.4f) m after %.4f s\n",
                s.name.c_str(), p.x(), p.y(), p.z(), flight.catch_event->t_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}

#include "dynamics/flight_model.h"

namespace throwcam {

FlightModel FlightModel::Make(const ObjectProperties& object, const Environment& environment,
                              const Vec3& spin_rad_s) {
  object.Validate();
  environment.Validate();
  FlightModel model;
  model.gravity_m_s2 = Vec3(0, 0, -environment.gravity_m_s2);
  const double rho_a_over_2m =
      environment.air_density_kg_m3 * object.CrossSectionM2() / (2.0 * object.mass_kg);
  model.drag_per_m = rho_a_over_2m * object.drag_coefficient;
  model.lift_per_m = rho_a_over_2m * object.lift_coefficient;
  model.spin_rad_s = spin_rad_s;
  return model;
}

}  // namespace throwcam

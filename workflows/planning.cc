#include "workflows/planning.h"

#include <algorithm>

#include "dynamics/cvode_integrator.h"
#include "workflows/dataset.h"
#include "workflows/observed_camera.h"

namespace throwcam {

int ObjectiveThrowCount(const Study& study) {
  return std::min(study.planner.objective_throws, study.launch.throws);
}

std::vector<Trajectory> ObjectiveThrows(const Study& study) {
  CvodeIntegrator integrator;
  std::vector<Trajectory> out;
  for (int i = 0; i < ObjectiveThrowCount(study); ++i) {
    out.push_back(integrator.Fly(
        DrawThrow(study.launch, study.object, static_cast<std::uint64_t>(study.seed), i),
        study.environment, study.capture));
  }
  return out;
}

std::vector<Trajectory> LaunchSpread(const Study& study) {
  // Below this the spread moves the ball by a fraction of a pixel wherever a camera may be.
  constexpr double kNegligibleSpreadM = 0.001;
  CvodeIntegrator integrator;
  Throw nominal;
  nominal.launch = study.launch.nominal;
  nominal.object = study.object;
  const Trajectory path = integrator.Fly(nominal, study.environment, study.capture);
  std::vector<Trajectory> out;
  double widest = 0.0;
  for (const Throw& t : SpreadThrows(study.launch, study.object)) {
    out.push_back(integrator.Fly(t, study.environment, study.capture));
    const Trajectory& edge = out.back();
    for (size_t k = 0; k < std::min(edge.position_m.size(), path.position_m.size()); ++k) {
      widest = std::max(widest, (edge.position_m[k] - path.position_m[k]).norm());
    }
  }
  if (widest < kNegligibleSpreadM) out.clear();
  return out;
}

namespace {

constexpr double kKeepUnderMaxRadius = 0.9;

}  // namespace

NoiseModel PlanningNoise(const Study& study) {
  NoiseModel noise = study.imaging.noise_model;
  noise.border_margin_px = std::max(noise.border_margin_px, study.planner.view_margin_px);
  // And only a ball kKeepUnderMaxRadius of the detector's largest radius counts: at the limit,
  // a radius measured a little large is dropped.
  noise.max_radius_px *= kKeepUnderMaxRadius;
  noise.mount_position_m = study.planner.pose_tolerance.position_m;
  noise.mount_angle_rad = DegToRad(study.planner.pose_tolerance.angle_deg);
  return noise;
}

TrajectoryObjective MakeTrajectoryObjective(const Study& study) {
  TrajectoryObjective objective(ObjectiveThrows(study), study.object.radius_m,
                                PlanningNoise(study), study.planner.lost_frame_penalty_mm,
                                StudyScene(study));
  if (study.planner.plan_for_spread) objective.SetSpread(LaunchSpread(study));
  objective.SetBudget(BudgetFor(study, study.MakeCameras()));
  return objective;
}

CatchObjective MakeCatchObjective(const Study& study, std::vector<Trajectory> throws,
                                  bool planning) {
  CatchObjective objective(std::move(throws), FlightPriorOf(study), study.object.radius_m,
                           planning ? PlanningNoise(study) : study.imaging.noise_model,
                           study.planner.decision_frame, study.planner.lost_frame_penalty_mm,
                           StudyScene(study));
  objective.SetBudget(BudgetFor(study, study.MakeCameras()));
  return objective;
}

std::unique_ptr<Objective> MakeObjective(const Study& study) {
  if (study.planner.objective == PlanObjective::kCatch) {
    return std::make_unique<CatchObjective>(MakeCatchObjective(study, ObjectiveThrows(study)));
  }
  return std::make_unique<TrajectoryObjective>(MakeTrajectoryObjective(study));
}

Study AtNominalMounting(const Study& study) {
  Study out = study;
  out.planner.pose_tolerance.position_m = 0.0;
  out.planner.pose_tolerance.angle_deg = 0.0;
  return out;
}

PlanningConstraints MakeConstraints(const Study& study) {
  return PlanningConstraints(study.planner, NominalFlight(study, 10), study.object.radius_m,
                             study.world);
}

}  // namespace throwcam

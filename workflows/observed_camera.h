// A camera as a workflow observes with it: the camera, its place in the study (which seeds
// its sensor noise, so that a camera gives the same frames whatever other cameras take part),
// its sensor noise and the plant as it sees it.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "imaging/camera.h"
#include "imaging/error_model.h"
#include "imaging/plant_view.h"
#include "imaging/rig.h"
#include "studies/study.h"

namespace throwcam {

struct ObservedCamera {
  Camera camera;
  int study_index = 0;
  double noise_sigma_dn = 0.0;
  PlantView view;  // empty until an image sensor needs it (AttachViews)
};

// Every camera of the study, in order.
std::vector<ObservedCamera> StudyCameras(const Study& study);
// The study's cameras of these names, in the order given. `where(i)` is where name i was
// given (a study field, or a flag of the caller's), for the InputError of an unknown name.
std::vector<ObservedCamera> SelectCameras(const Study& study, const std::vector<std::string>& names,
                                          const std::function<SourceLocation(size_t)>& where);
// A camera that is not in the study (a planned or candidate pose) with the study's shared
// sensor, observed as if it were the study's camera number `study_index`.
ObservedCamera CandidateCamera(const Study& study, Camera camera, int study_index);

// Gives every camera without one its view: the study's 3-D plant rendered for its pose, or
// its background image file (InputError at the study's field when that is unreadable).
void AttachViews(const Study& study, std::vector<ObservedCamera>& cameras);

std::vector<Camera> CamerasOf(const std::vector<ObservedCamera>& cameras);
// What the analytic model knows of the study's scene (its plant, light, ball, the shared
// sensor's noise), and the same with these cameras' own noise.
SceneModel StudyScene(const Study& study);
SceneModel SceneFor(const Study& study, const std::vector<ObservedCamera>& cameras);
std::vector<std::string> NamesOf(const std::vector<ObservedCamera>& cameras);

// The rig's budget (study.rig) for these cameras, by their place in the list: a study camera's
// by its name (its calibration file's own figures and its overrides applied), any other
// camera's (a planned one) the rig's own, as is the budget's fallback.
RigBudget BudgetFor(const Study& study, const std::vector<ObservedCamera>& cameras);
RigBudget BudgetFor(const Study& study, const std::vector<Camera>& cameras);

}  // namespace throwcam

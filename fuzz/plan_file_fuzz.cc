// libFuzzer target: the plan-file reader (plan.yaml of throwcam plan, read by view and export)
// on arbitrary text. Bad files must end in an InputError; cameras it accepts must have a pose.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "studies/plan_file.h"
#include "studies/study_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const throwcam::Study study;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    for (const throwcam::CameraSpec& c : throwcam::ParsePlanCameras(text, "plan.yaml", study)) {
      if (!c.look_at_m && !(c.yaw_deg && c.pitch_deg)) std::abort();  // a camera with no aim
    }
  } catch (const throwcam::InputError&) {
  }
  return 0;
}

// libFuzzer target: the calibration-file readers (OpenCV, ROS camera_info, Kalibr camchain)
// on arbitrary text. Bad files must end
// in an InputError; intrinsics it accepts must be usable (finite, positive focal lengths).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "studies/calibration_file.h"
#include "studies/study_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // The chain's second camera when there is one: both paths through the Kalibr reader.
    const std::string camera = text.find("cam1") != std::string::npos ? "cam1" : "";
    const throwcam::Intrinsics k =
        throwcam::ParseCalibration(text, "fuzz-calibration.yaml", camera).intrinsics;
    if (!(k.fx_px > 0 && k.fy_px > 0 && std::isfinite(k.cx_px) && std::isfinite(k.cy_px) &&
          k.width_px > 0 && k.height_px > 0)) {
      std::abort();  // accepted intrinsics nothing downstream can use
    }
  } catch (const throwcam::InputError&) {
  }
  return 0;
}

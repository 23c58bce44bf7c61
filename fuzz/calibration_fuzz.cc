// libFuzzer target: the OpenCV calibration-file reader on arbitrary text. Bad files must end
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
    const throwcam::Intrinsics k = throwcam::ParseOpenCvCalibration(text, "fuzz-calibration.yaml");
    if (!(k.fx_px > 0 && k.fy_px > 0 && std::isfinite(k.cx_px) && std::isfinite(k.cy_px) &&
          k.width_px > 0 && k.height_px > 0)) {
      std::abort();  // accepted intrinsics nothing downstream can use
    }
  } catch (const throwcam::InputError&) {
  }
  return 0;
}

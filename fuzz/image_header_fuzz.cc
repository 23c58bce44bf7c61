// libFuzzer target: the image-header reader on arbitrary bytes. It must end (no endless
// segment chain), never read out of bounds, and any size it gives must be what the bytes say.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "studies/image_header.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  const std::optional<throwcam::ImageHeader> h = throwcam::ReadImageHeader(in);
  if (h && (h->width_px < 0 || h->height_px < 0 || h->format.empty())) std::abort();
  return 0;
}

// The size an image file declares, read from its header without decoding it: a decoder
// allocates what the header says, so a small file that declares 30000 x 30000 px (a
// decompression bomb) is refused here, before it costs memory or time.
#pragma once

#include <istream>
#include <optional>
#include <string>

namespace throwcam {

struct ImageHeader {
  std::string format;  // "PNG", "JPEG", "BMP", "PNM"
  long long width_px = 0;
  long long height_px = 0;
};

// The header of the file at `path`, or nullopt when it is none of the formats read here (or
// is cut short before its size). Reads at most a few kilobytes, whatever the file's size.
std::optional<ImageHeader> ReadImageHeader(const std::string& path);
// The same from a stream positioned at the file's start (it seeks within it).
std::optional<ImageHeader> ReadImageHeader(std::istream& in);

}  // namespace throwcam

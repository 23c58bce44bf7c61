#include "studies/image_header.h"

#include <array>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <fstream>

namespace throwcam {
namespace {

std::uint32_t BigEndian(const unsigned char* p, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

std::uint32_t LittleEndian(const unsigned char* p, int bytes) {
  std::uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

// PNG: the signature, then the IHDR chunk (length, "IHDR", width, height; big-endian).
std::optional<ImageHeader> Png(const unsigned char* h, std::streamsize n) {
  if (n < 24 || BigEndian(h + 12, 4) != 0x49484452u) return std::nullopt;  // "IHDR"
  return ImageHeader{"PNG", BigEndian(h + 16, 4), BigEndian(h + 20, 4)};
}

// BMP: the file header, then the DIB header whose first field is its own size.
std::optional<ImageHeader> Bmp(const unsigned char* h, std::streamsize n) {
  if (n < 26) return std::nullopt;
  if (LittleEndian(h + 14, 4) == 12) {  // BITMAPCOREHEADER: 16-bit sizes
    return ImageHeader{"BMP", LittleEndian(h + 18, 2), LittleEndian(h + 20, 2)};
  }
  const auto width = static_cast<std::int32_t>(LittleEndian(h + 18, 4));
  const auto height = static_cast<std::int32_t>(LittleEndian(h + 22, 4));  // < 0: top-down
  return ImageHeader{"BMP", std::llabs(width), std::llabs(height)};
}

// PNM (P1-P6): the magic, then width and height as decimal text, with # comments between.
std::optional<ImageHeader> Pnm(const unsigned char* h, std::streamsize n) {
  std::streamsize i = 2;
  std::array<long long, 2> size{};
  for (long long& v : size) {
    while (i < n && (std::isspace(h[i]) || h[i] == '#')) {
      if (h[i] == '#') {
        while (i < n && h[i] != '\n') ++i;
      } else {
        ++i;
      }
    }
    if (i >= n || !std::isdigit(h[i])) return std::nullopt;
    int digits = 0;
    while (i < n && std::isdigit(h[i]) && digits < 12) {
      v = 10 * v + (h[i] - '0');
      ++i;
      ++digits;
    }
    if (i < n && std::isdigit(h[i])) return std::nullopt;  // more digits than any real size
  }
  return ImageHeader{"PNM", size[0], size[1]};
}

// JPEG: segments from the start of image, each a marker and a big-endian length, up to the
// start of frame (SOF0-SOF15 but DHT, JPG and DAC), which holds the height, then the width.
std::optional<ImageHeader> Jpeg(std::istream& in) {
  std::streamoff at = 2;
  for (int segment = 0; segment < 512; ++segment) {
    unsigned char m[4];
    in.seekg(at);
    if (!in.read(reinterpret_cast<char*>(m), 4)) return std::nullopt;
    if (m[0] != 0xFF) return std::nullopt;
    if (m[1] == 0xFF) {  // fill byte
      at += 1;
      continue;
    }
    const int marker = m[1];
    if (marker == 0xD9 || marker == 0xDA) return std::nullopt;  // end, or scan data: no SOF
    const std::uint32_t length = BigEndian(m + 2, 2);
    if (length < 2) return std::nullopt;
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 &&
                     marker != 0xCC;
    if (sof) {
      unsigned char f[5];
      if (!in.read(reinterpret_cast<char*>(f), 5)) return std::nullopt;
      return ImageHeader{"JPEG", BigEndian(f + 3, 2), BigEndian(f + 1, 2)};
    }
    at += 2 + static_cast<std::streamoff>(length);
  }
  return std::nullopt;
}

}  // namespace

std::optional<ImageHeader> ReadImageHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return ReadImageHeader(in);
}

std::optional<ImageHeader> ReadImageHeader(std::istream& in) {
  std::array<unsigned char, 4096> h{};
  in.read(reinterpret_cast<char*>(h.data()), static_cast<std::streamsize>(h.size()));
  const std::streamsize n = in.gcount();
  in.clear();
  if (n >= 8 && BigEndian(h.data(), 4) == 0x89504E47u && BigEndian(h.data() + 4, 4) == 0x0D0A1A0Au) {
    return Png(h.data(), n);
  }
  if (n >= 3 && h[0] == 0xFF && h[1] == 0xD8 && h[2] == 0xFF) return Jpeg(in);
  if (n >= 2 && h[0] == 'B' && h[1] == 'M') return Bmp(h.data(), n);
  if (n >= 2 && h[0] == 'P' && h[1] >= '1' && h[1] <= '6') return Pnm(h.data(), n);
  return std::nullopt;
}

}  // namespace throwcam

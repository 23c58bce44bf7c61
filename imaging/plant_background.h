// A generated picture of a plant as a camera would see behind the flight: a concrete wall and
// floor, racking with boxes, safety markings, and a few objects of nearly the ball's hue, with
// texture. Deterministic in (size, seed). Used when a study gives no background image.
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>

namespace throwcam {

// BGR, 8 bits per channel.
cv::Mat GeneratePlantBackground(int width_px, int height_px, std::uint64_t seed,
                                const std::array<int, 3>& ball_rgb);

}  // namespace throwcam

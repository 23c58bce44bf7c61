// Which sensor measures the ball: the image pipeline (render, detect: slow, the ground truth)
// or the analytic sensor (the true outline plus the calibrated noise: fast).
#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "core/enum_names.h"

namespace throwcam {

enum class SensorKind { kImage, kAnalytic };
template <>
struct EnumNames<SensorKind> {
  static constexpr std::array<std::pair<SensorKind, std::string_view>, 2> kNames = {
      {{SensorKind::kImage, "image"}, {SensorKind::kAnalytic, "analytic"}}};
};

}  // namespace throwcam

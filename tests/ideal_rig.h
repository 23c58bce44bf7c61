// Study texts for tests of what does not depend on the rig: the study's own `rig` section (if
// any) replaced by `rig: ideal`, the exact rig of throwcam's figures before the real rig.
#pragma once

#include <string>

namespace throwcam {

inline std::string WithIdealRig(std::string text) {
  // The section: a line "rig:" at the top level, and the indented or commented lines after it.
  size_t at = text.rfind("\nrig:", std::string::npos);
  if (text.rfind("rig:", 0) == 0) at = 0;
  if (at != std::string::npos) {
    const size_t start = at == 0 ? 0 : at + 1;
    size_t end = text.find('\n', start);
    while (end != std::string::npos && end + 1 < text.size() &&
           (text[end + 1] == ' ' || text[end + 1] == '#')) {
      end = text.find('\n', end + 1);
    }
    text.erase(start, end == std::string::npos ? std::string::npos : end + 1 - start);
  }
  if (!text.empty() && text.back() != '\n') text += '\n';
  return text + "rig: ideal\n";
}

}  // namespace throwcam

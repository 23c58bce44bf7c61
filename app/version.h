// throwcam's version: `git describe` at configure time (v0.1.0-12-gabc1234 -> 0.1.0-12-gabc1234),
// the project's version with the commit when no tag is reachable, or alone outside a git
// checkout. Defined in the generated version.cc (app/version.cc.in).
#pragma once

#include <string_view>

namespace throwcam {

std::string_view Version();

}  // namespace throwcam

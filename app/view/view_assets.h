// The 3-D page's parts, built into the executable (view_assets.cc.in): its HTML template,
// style and script (app/view/), and three.js with its orbit controls from Debian's libjs-three.
#pragma once

#include <string_view>

namespace throwcam::ViewAsset {

extern const std::string_view kHtml;
extern const std::string_view kCss;
extern const std::string_view kScript;
extern const std::string_view kThree;
extern const std::string_view kOrbitControls;
extern const std::string_view kThreeLicense;

}  // namespace throwcam::ViewAsset

// The study's `imaging` section: how frames are rendered, how the ball is found and how its
// position is reconstructed, and the measurement noise the analytic model assumes.
#pragma once

#include "core/params.h"
#include "imaging/detector.h"
#include "imaging/error_model.h"
#include "imaging/reconstruction.h"
#include "imaging/renderer.h"

namespace throwcam {

struct ImagingOptions {
  RenderOptions render;
  DetectorOptions detector;
  ReconstructionMethod reconstruction = ReconstructionMethod::kFused;
  NoiseModel noise_model;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("render", render, Spec(), "frame rendering");
    a.Field("detector", detector, Spec(), "ball detection");
    a.Field("reconstruction", reconstruction, Spec(),
            "'fused' (centres and sizes of all cameras, exact sphere model) or 'paper' "
            "(on-axis size formula for one camera, triangulated centres for several)");
    a.Field("noise_model", noise_model, Spec(),
            "measurement noise by apparent radius (throwcam calibrate-noise)");
  }
};

}  // namespace throwcam

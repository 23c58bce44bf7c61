// A part's pose from its images in one or more cameras, and how well the images determine it.
//
// The fit is the images' maximum-likelihood pose: it draws the part (imaging/part_image.h) at a
// pose and moves the pose until the drawn pixels match the recorded ones, every channel of every
// pixel about the part weighted by the sensor's noise (Gauss-Newton with Levenberg's damping, the
// drawn image's derivatives by central differences). The model is the same image's Fisher
// information: J^T J / sigma^2 over those pixels, J the drawn pixels' derivatives with respect to
// the pose, summed over cameras; its inverse is the covariance an efficient fit reaches.
//
// The pose's parameters are the centre's position and a small turn about world axes. A shape's
// symmetry hides some turns from every image: a cylinder's roll about its own axis is not
// estimated, and is reported as unobservable (never invented). Discrete symmetries (a cylinder
// whose caps look alike can be turned end over end, a box whose faces look alike by half turns)
// leave the fit's orientation one of several equal ones; OrientationError measures against the
// nearest.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <opencv2/core.hpp>
#include <vector>

#include "core/types.h"
#include "imaging/camera.h"
#include "imaging/part_image.h"

namespace throwcam {

// A frame's exposure of a moving part: the part moves and turns while the shutter is open, and
// the frame is the average of it drawn at `samples` instants spread evenly over the exposure,
// about the frame's (mid-exposure) pose: the centre moved by its velocity, the orientation
// turned by its angular velocity (world axes). No exposure, or one sample: a still frame.
struct PartExposure {
  double exposure_s = 0.0;
  int samples = 1;
  Vec3 velocity_m_s = Vec3::Zero();
  Vec3 angular_velocity_rad_s = Vec3::Zero();  // world axes
  bool Blurs() const { return exposure_s > 0 && samples > 1; }
  // The instants' poses about `mid` (just `mid` for a still frame).
  std::vector<PartPose> Poses(const PartPose& mid) const;
};

// One camera's view of the part: its calibration, its image of the empty scene (8-bit BGR),
// for a fit the frame it recorded, its sensor's noise (DN per channel; 8-bit rounding adds
// 1/12 DN^2), and the part's motion over the exposure (for a fit: as the track predicts it;
// for the model: as it was). The pose fitted and scored is the mid-exposure one.
struct PartView {
  const Camera* camera = nullptr;
  const cv::Mat* background = nullptr;
  const cv::Mat* frame = nullptr;
  double noise_sigma_dn = 2.0;
  PartExposure exposure;
};

// The world axes a turn of the part at `orientation` can be seen about: a box's three, a
// cylinder's two across its own axis.
std::vector<Vec3> ObservableRotationAxes(const PartGeometry& part, const Quat& orientation);
// The axis no image sees a turn about (a cylinder's own axis, world), or none.
std::optional<Vec3> UnobservableRotationAxis(const PartGeometry& part, const Quat& orientation);

// The rotations of the body (body axes) that leave the part and its look unchanged: the
// identity, and for a cylinder an end-over-end half turn when its caps look alike; for a box the
// turns of the cube's group that map its edges onto equal edges and each face onto a face of
// the same colour.
std::vector<Mat3> PartSymmetries(const PartGeometry& part, const PartLook& look);

// The turn from `truth` to `estimate` (a world rotation vector, radians), of the nearest of the
// estimate's symmetric equals, and without its part about the unobservable axis.
Vec3 OrientationError(const PartGeometry& part, const PartLook& look, const Quat& truth,
                      const Quat& estimate);

// Of `estimate`'s symmetric equals (estimate S for each S of PartSymmetries), the one nearest
// `reference`: a track's fits and its estimator's measurements kept on one of them.
Quat NearestSymmetric(const PartGeometry& part, const PartLook& look, const Quat& reference,
                      const Quat& estimate);

struct PartPoseUncertainty {
  // The parameters: position (3), then a turn about each of `axes` (2 or 3).
  std::vector<Vec3> axes;
  Eigen::MatrixXd information;  // Fisher information of the parameters
  Eigen::MatrixXd covariance;   // its inverse (empty when singular: the part not seen enough)
  int pixels = 0;               // the pixels that carry information
  Mat3 PositionCovariance() const;
  // The orientation's covariance in world rotation-vector axes; nothing about the unobservable
  // axis (it is not part of the estimate).
  Mat3 RotationCovariance() const;
};

// The images' information about the pose: the noise-free part drawn at `pose` over each view's
// background, with its sensor's noise.
PartPoseUncertainty PartPoseInformation(const std::vector<PartView>& views,
                                        const PartGeometry& part, const PartLook& look,
                                        const PartPose& pose);

struct PartPoseFitOptions {
  int max_iterations = 40;
  double position_step_m = 1e-5;   // central differences of the drawn image
  double rotation_step_rad = 1e-5;
  int margin_px = 4;               // pixels about the drawn outline that take part
};

struct PartPoseFit {
  PartPose pose;
  PartPoseUncertainty uncertainty;  // at the fitted pose
  bool converged = false;
  int iterations = 0;
  double rms = 0.0;  // the residual per channel and pixel, over its noise (1: as the noise)
};

// Fits the pose to the views' frames from `initial` (a tracker's prediction, or InitialPartPose).
PartPoseFit FitPartPose(const std::vector<PartView>& views, const PartGeometry& part,
                        const PartLook& look, const PartPose& initial,
                        const PartPoseFitOptions& options = {});

// A pose to start the fit from, with no prediction (a track's first frame, or a lost track):
// each view's silhouette (the pixels that differ from its background by more than the noise
// allows, the largest connected region), the centre from their centroids' rays (two views at
// least), the orientation from a cylinder's silhouette axes and from a spread of candidate
// turns, the best few by how well their drawn outline covers the silhouettes, each fitted; the
// best fit. Empty when fewer than two views see the part.
std::optional<PartPoseFit> InitialPartPose(const std::vector<PartView>& views,
                                           const PartGeometry& part, const PartLook& look);

}  // namespace throwcam

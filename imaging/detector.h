// Finds the ball in a frame, given the empty scene. Two variants:
//   paper:   the paper's Algorithm 3: HSV, background subtraction (XOR in the paper; here a
//            per-channel HSV difference with a tolerance, since a literal XOR marks every pixel
//            that sensor noise touched), median filter, circular Hough transform. The Hough
//            circle is the answer, quantised to its accumulator grid.
//   refined: the same search on an RGB difference mask (no Hough: the blob's centroid and
//            the radius of its area are the first guess), then a sub-pixel refinement on the
//            soft coverage c = ((I - B) . (F - B)) / |F - B|^2 of each pixel (B: background,
//            F: the ball's colour): an ellipse fitted to the c = 1/2 crossings along rays from
//            the centre ("edge_ellipse": the ellipse whose shape the camera fixes, so three
//            parameters, fitted robustly), or the zeroth and first moments of c ("moments").
//            The ellipse is then polished by fitting every edge pixel's predicted area
//            coverage (pixel_coverage.h) to c, weighted by its colour contrast: free of the
//            edge crossings' dependence on where the outline falls on the pixel grid. An
//            outline with ball, or unmeasurable pixels, just outside it is a fragment of the
//            ball and is reported as low contrast.
// Either way the result is the outline's centre and sqrt(a b), which the sphere model predicts.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string_view>
#include <utility>

#include "core/enum_names.h"
#include "core/params.h"
#include "core/types.h"
#include "imaging/sensor.h"

namespace throwcam {

enum class DetectorMethod { kRefined, kPaper };
enum class Refinement { kEdgeEllipse, kMoments };
template <>
struct EnumNames<DetectorMethod> {
  static constexpr std::array<std::pair<DetectorMethod, std::string_view>, 2> kNames = {
      {{DetectorMethod::kRefined, "refined"}, {DetectorMethod::kPaper, "paper"}}};
};
template <>
struct EnumNames<Refinement> {
  static constexpr std::array<std::pair<Refinement, std::string_view>, 2> kNames = {
      {{Refinement::kEdgeEllipse, "edge_ellipse"}, {Refinement::kMoments, "moments"}}};
};

struct DetectorOptions {
  DetectorMethod method = DetectorMethod::kRefined;
  Refinement refinement = Refinement::kEdgeEllipse;
  double change_threshold_dn = 30.0;  // a pixel differs from the background by more
  int median_kernel_px = 5;
  double min_radius_px = 1.5;
  double max_radius_px = 200.0;
  int min_area_px = 5;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("method", method, Spec(), "'refined' (default) or 'paper' (Algorithm 3 as published)");
    a.Field("refinement", refinement, Spec(), "'edge_ellipse' or 'moments'");
    a.Field("change_threshold_dn", change_threshold_dn, Spec().InRange(1, 255),
            "difference from the background that marks a pixel as changed");
    a.Field("median_kernel_px", median_kernel_px, Spec().InRange(1, 15),
            "median filter size (odd)");
    a.Field("min_radius_px", min_radius_px, Spec().Positive(), "smallest ball radius searched");
    a.Field("max_radius_px", max_radius_px, Spec().Positive(), "largest ball radius searched");
    a.Field("min_area_px", min_area_px, Spec().InRange(1, 1e6), "smallest blob taken as a ball");
  }
};

enum class DetectionStatus {
  kFound,
  kTouchesBorder,  // found, but cut by the image border: centre and size are less reliable
  kAmbiguous,      // two or more ball-like blobs; the largest is reported
  kLowContrast,    // a blob, but too little of its outline stands out from the background
  kOccluded,       // part of the ball is missing inside its outline: something hides it
  kNotFound,
};
const char* ToString(DetectionStatus s);

struct Detection {
  DetectionStatus status = DetectionStatus::kNotFound;
  Vec2 center_px = Vec2::Zero();
  double radius_px = 0.0;
  // A detector that gives the centre alone (detections.csv without a radius): no size, and
  // the centre's sigma where it is known (0: the default of a centre-only detection, 1 px).
  bool has_radius = true;
  double sigma_center_px = 0.0;
  // The first guess: the paper's circular Hough answer; for the refined detector the blob's
  // centroid and the radius of its area (the refinement needs no more to start from).
  Vec2 hough_center_px = Vec2::Zero();
  double hough_radius_px = 0.0;
  int blobs = 0;
};

class BallDetector {
 public:
  // `background` and every frame: BGR 8-bit of the same size. `intrinsics`, when known, give
  // the outline's exact shape (an ellipse set by the ball's place in the image) and undo lens
  // distortion; without them the outline is fitted as a circle. Throws on an invalid option.
  BallDetector(cv::Mat background, DetectorOptions options,
               std::optional<Intrinsics> intrinsics = std::nullopt);
  // Precondition: frame has the background's size and type.
  Detection Detect(const cv::Mat& frame) const;
  // The same within `region` of the frame only (a tracker's window around where it expects
  // the ball): the same answer as the whole frame's for a ball wholly inside it, at the cost of
  // the region's pixels. A ball cut by the region's edge (not the image's) is not found: the
  // tracker looks again in the whole frame.
  Detection Detect(const cv::Mat& frame, const cv::Rect& region) const;

  const DetectorOptions& options() const { return options_; }

 private:
  // The pixels of `region` that differ from the background (255), and the smallest
  // rectangle holding them, in the region's coordinates (empty when none do).
  cv::Mat ChangeMask(const cv::Mat& frame, const cv::Rect& region, cv::Rect* changed) const;
  void Refine(const cv::Mat& frame, Detection& d) const;

  cv::Mat background_;
  cv::Mat background_hsv_;
  DetectorOptions options_;
  std::optional<Intrinsics> intrinsics_;
};

}  // namespace throwcam

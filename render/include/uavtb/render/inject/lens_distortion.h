// Lens distortion: the image a lens with OpenCV's radial-tangential
// (Brown-Conrady) distortion, k3 = 0, would give of the rendered scene (the
// model is in camera_model.h). Each output pixel is a distorted image point;
// its undistorted normalised point is found by inverting the model
// (CameraModel::Undistort, Newton's method) and the input image is sampled
// there with cv::remap, bilinear. Output pixels whose point lies outside the
// input image's field (beyond its outer pixel edges) are 0: with barrel
// distortion (k1 < 0) the lens sees more than the rendered pinhole field, so
// a black margin appears along the border, widest at the corners (the
// default on a 60 degree, 640 x 480 camera: 19 px at the left and right edge
// midpoints, 8 px at top and bottom). Between the outer pixel centres and
// edges the edge pixel is repeated.
//
// The injector sets Frame::camera_model's distortion to its coefficients, so
// perception undistorts with exactly the model that was applied. The input is
// taken as seen through the frame's camera model (a pinhole when rendered;
// an earlier lens_distortion's model otherwise, which this one replaces). A
// frame whose camera model does not describe its image (unset, width 0, or
// another size) is taken as a 60 degree vertical field of view centred on the
// image, and gets that model. The warp maps are cached per image size,
// intrinsics and coefficients.
//
// Ground truth (GroundTruth depth, object ids, label boxes) stays in the
// rendered pinhole geometry; DistortGroundTruth takes it through the same
// lens, for labels that must match the distorted image (datagen).
#pragma once

#include <memory>

#include "uavtb/core/status.h"
#include "uavtb/render/camera_model.h"
#include "uavtb/render/inject/injector.h"

namespace uavtb::render {

// Distortion coefficients in OpenCV's order and signs. The default, a mild
// barrel k1 = -0.1, moves what the corner of a 60 degree, 4:3 pinhole image
// shows about 9 % towards the centre (37 of 400 px at 640 x 480). Records "k1", "k2", "p1"
// and "p2".
struct LensDistortionOptions {
  double k1 = -0.1, k2 = 0;  // radial
  double p1 = 0, p2 = 0;     // tangential
  Distortion distortion() const { return {k1, k2, p1, p2}; }
  // The coefficients are finite.
  Status Validate() const;
  // Validate(), and the radial map r -> r (1 + k1 r^2 + k2 r^4) keeps
  // increasing out to the corners of `camera`'s image (no fold-over, where one
  // image point would see two directions). Apply() makes the same check on
  // each frame's model and, when it fails, leaves the frame alone and sets
  // InjectContext::status to this error.
  Status ValidateFor(const CameraModel& camera) const;
};
std::unique_ptr<Injector> CreateLensDistortion(const LensDistortionOptions& options);

// The ground truth of a frame rendered through `pinhole` as the lens of
// `lensed` (the same intrinsics, with distortion) shows it: the injector's
// mapping, sampled by nearest neighbour for the object ids and the depth
// (0 where the lens sees beyond the render); each label's box, visible_px
// and in_view recomputed from the resampled ids, unoccluded_px scaled by
// the same area ratio (visible_fraction kept: the warp is smooth at the
// scale of an object). Other fields (pose, range, bearing) describe the
// scene, not the image, and are kept. Truth without ids or depth keeps its
// labels.
GroundTruth DistortGroundTruth(const GroundTruth& truth, const CameraModel& pinhole,
                               const CameraModel& lensed);

}  // namespace uavtb::render

// The leader_moments pipeline on the DM642 fixed-point kernels
// (docs/dm642.md, "In the loop"): the LeaderKernels and PoseTable
// interfaces implemented with perception/dm642's C kernels. Host code
// (library uavtb_dm642_host): it adapts OpenCV images to the kernels' rows
// and converts their fixed-point results to the pipeline's units at the
// interface; every per-pixel operation is a kernel's.
//
// What stays float: the stabiliser (corners, pyramidal LK, RANSAC) and the
// warp of the background model by its homography (ego-motion
// compensation), the colour-to-grey conversion of the capture, and what
// turns the kernels' outputs into a measurement: the bearing of the
// centroid, the range from the scale, the Kalman filter.
#pragma once

#include <memory>

#include "uavtb/core/status.h"
#include "uavtb/perception/bgsub/background_subtractor.h"
#include "uavtb/perception/pipeline/leader_moments_pipeline.h"
#include "uavtb/perception/pose/pose_table.h"
#include "uavtb/perception/track/mean_shift_tracker.h"

namespace uavtb::perception {

// The kernels: approximated median and frame differencing (no mixture of
// Gaussians: Subtractor gives nullptr for it), blobs by dm642_abs_difference,
// dm642_frame_difference, packed closing, dm642_component_boxes and
// dm642_blob_coverage, components by the packed mask and
// dm642_component_boxes, mean shift by dm642_mean_shift_*_masked on the
// float tracker's features (hue of colour frames, grey levels).
std::shared_ptr<const LeaderKernels> Dm642LeaderKernels();

// The subtractors on dm642_approx_median_step / dm642_frame_difference: the
// float ones' interface and masks (identical frame by frame, the model
// warped by the same float ego warp); open_kernel_px by packed 3 x 3
// erosions and dilations.
std::unique_ptr<BackgroundSubtractor> CreateDm642ApproxMedian(const ApproxMedianOptions& options);
std::unique_ptr<BackgroundSubtractor> CreateDm642FrameDifference(
    const FrameDifferenceOptions& options);

// MeanShiftTracker on dm642_mean_shift_init_masked / _track_masked: the
// float tracker's features (the hue of usable pixels of a colour frame,
// scaled to 0..255, or grey levels) and its search region. bins: a power
// of two, 2..256. Boxes of more than 65536 pixels fail Init.
StatusOr<std::unique_ptr<MeanShiftTracker>> CreateDm642MeanShiftTracker(
    const MeanShiftTrackerOptions& options);

// A look-up table whose queries run on the kernels: |Z_nl| of the mask in
// Q15 by dm642_zernike_magnitudes_q15 (the first table-signature-size
// moments), the nearest entry by the squared distance of Q15 integers (ties
// to the first), the tilt by dm642_tilt_q30 and the scale by
// dm642_scale_ratio_uq16 against the entry's m00 rounded to a pixel. The
// entries are `table`'s, rounded to Q15 once (on the board a constant
// image); adding entries to it is an error. A silhouette's box beyond the
// order-3 moments' 256 x 256 keeps its full resolution for the magnitudes
// (the Zernike kernel's wide path, up to 1024 px) and is decimated into
// 256 x 256 for the tilt (dm642_decimate_mask); the scale uses the
// full-resolution area. Errors: a table that is not Zernike magnitudes of order <=
// 12 with radius_scale 2.5 and grid_size 64 (the kernel's layout).
StatusOr<std::shared_ptr<const PoseTable>> CreateDm642PoseTable(
    std::shared_ptr<const PoseTable> table);

// An empty table of the same kind whose entries Add measures with the
// kernels themselves (Q15 magnitudes, the kernel's tilt, the mask's area):
// a table built on the board, so that entries and queries share every
// rounding and the decimation of large silhouettes. AddEntry is an error.
// Errors: options as above, or that fail Validate().
StatusOr<std::unique_ptr<PoseTable>> CreateEmptyDm642PoseTable(const PoseTableOptions& options);

}  // namespace uavtb::perception

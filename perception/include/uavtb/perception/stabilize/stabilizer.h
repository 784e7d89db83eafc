// Ego-motion stabiliser: the frame-to-frame homography of a moving camera.
//
// Shi-Tomasi corners (cv::goodFeaturesToTrack; Shi & Tomasi 1994, "Good
// features to track") in the previous frame, tracked into the current frame by
// pyramidal Lucas-Kanade (cv::calcOpticalFlowPyrLK; Bouguet 2000, "Pyramidal
// implementation of the Lucas Kanade feature tracker"), and a RANSAC homography
// over the tracks (cv::findHomography; Fischler & Bolles 1981), refined on the
// inliers by OpenCV's Levenberg-Marquardt step. Used by the background
// subtractors (bgsub/) to warp their models into the current frame, and by
// the landing and UAV-to-UAV pipelines.
//
// Options select the variants the landing pipeline needs (Eendebak, van
// Eekeren and den Hollander, "Landing spot selection for UAV emergency
// landing", SPIE 8741): Harris corners (Harris & Stephens 1988) instead of
// Shi-Tomasi's; KLT tracks kept from frame to frame and re-detected when
// too few survive or they grow old, instead of fresh corners in every
// frame; and the RANSAC inliers refitted by the hand-written normalised DLT,
// optionally refined by Levenberg-Marquardt (stabilize/homography.h).
//
// Pixel convention: the camera's (CameraModel's) pixel coordinates at full
// resolution, (0, 0) the centre of the top-left pixel. H_curr_prev maps a
// point x_prev of the previous frame, in homogeneous coordinates, to the same
// scene point in the current frame: x_curr ~ H_curr_prev * x_prev, normalised
// so that H(2, 2) = 1. This is the matrix cv::warpPerspective(prev, out, H,
// size) takes to bring the previous frame (or a model registered to it) into
// the current frame. A scene that translates by (+dx, +dy) pixels in the image
// between the frames gives H = [1 0 dx; 0 1 dy; 0 0 1].
//
// A homography is exact for a planar scene or a purely rotating camera; for a
// follower high above flat ground it is the usual approximation. Moving
// objects (the leader) are outliers that RANSAC rejects as long as they cover
// a minority of the tracked corners.
//
// Failures are values: a textureless frame, too few tracks or inliers, a
// degenerate or implausible fit give EgoMotion{valid = false, failure = ...}
// and the identity; nothing throws.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "uavtb/core/status.h"

namespace uavtb::perception {

// Defaults are for 640 x 480 aerial frames at 10-30 Hz: a few hundred corners
// on a half-resolution image keep the whole estimate under a millisecond on
// one core while leaving ~50x more inliers than a homography needs.
// Corner response: Shi-Tomasi's smaller eigenvalue, or Harris and Stephens'
// det(M) - k tr(M)^2 (goodFeaturesToTrack's useHarrisDetector).
enum class CornerResponse { kShiTomasi, kHarris };
const char* CornerResponseName(CornerResponse response);  // "shi_tomasi", "harris"

// The homography over the RANSAC inliers: OpenCV's own (findHomography's
// Levenberg-Marquardt refinement), the normalised DLT on the inliers, or the
// DLT refined by Levenberg-Marquardt on the transfer error.
enum class HomographyFit { kOpenCv, kDlt, kDltLm };
const char* HomographyFitName(HomographyFit fit);  // "opencv", "dlt", "dlt_lm"

struct StabilizerOptions {
  // Corners are found and tracked on the frame shrunk by this integer factor
  // (cv::resize INTER_AREA); the homography is still expressed in full-
  // resolution pixels. 2 on 640 x 480: tracking on 320 x 240 is ~4x cheaper
  // and, fitted over ~200 inliers, H still maps every pixel of the frame to
  // within 0.2 px (0.05 px at full resolution) in the tests. 1 disables.
  int downscale = 2;
  // Shi-Tomasi: at most max_corners corners whose min-eigenvalue response is
  // at least quality_level times the strongest one, min_distance_px apart
  // (full-resolution pixels). quality_level 0.01 is OpenCV's documented
  // example value; 20 px keeps 200 corners from bunching on one patch of
  // texture (their exclusion discs cover a quarter of a 640 x 480 frame).
  int max_corners = 200;
  double quality_level = 0.01;
  double min_distance_px = 20.0;
  int corner_block_size = 3;  // Shi & Tomasi's / OpenCV's default
  // Corners are detected on this level of the tracking pyramid (0: the
  // tracking resolution) and tracked from the tracking resolution. 1 (160 x
  // 120 for 640 x 480) costs a quarter of level 0; LK needs texture in its
  // window, not a corner at the pixel, and the fits were as accurate.
  int corner_level = 1;
  // Pyramidal Lucas-Kanade on the (downscaled) image: window side in pixels
  // and pyramid levels above the base (cv::calcOpticalFlowPyrLK winSize and
  // maxLevel). 9 px at half resolution is an 18 px window at full
  // resolution, a third of the cost of OpenCV's default 21; 3 levels follow
  // frame-to-frame motions of tens of pixels.
  int lk_window_px = 9;
  int pyramid_levels = 3;
  // LK stopping rule per level (OpenCV's default criteria: 30 iterations or a
  // step below 0.01 px).
  int lk_max_iterations = 30;
  double lk_epsilon_px = 0.01;
  // RANSAC: a track is an inlier when H maps it within this many full-
  // resolution pixels (OpenCV's findHomography default, 3).
  double ransac_reproj_threshold_px = 3.0;
  // Fewer inliers than this make the estimate invalid. 4 determine a
  // homography; 20 guard against a fit to a handful of lucky tracks.
  int min_inliers = 20;
  // A fit whose linear part scales area by less than 1 / max_area_change or
  // more than max_area_change (|det| of H's upper 2 x 2) is implausible for
  // consecutive frames and is rejected.
  double max_area_change = 2.0;

  CornerResponse corner_response = CornerResponse::kShiTomasi;
  double harris_k = 0.04;  // Harris' k (OpenCV's default, the landing paper's)
  // false: the previous frame's own corners are tracked into every frame.
  // true: the tracks (LK-followed RANSAC inliers) are carried on from frame
  // to frame and the corners re-detected in the current frame when fewer
  // than redetect_below_tracks survive or redetect_every_frames frames
  // after the last detection (the landing paper: 100 and 20).
  bool keep_tracks = false;
  int redetect_below_tracks = 100;
  int redetect_every_frames = 20;
  HomographyFit fit = HomographyFit::kOpenCv;
  // > 0: track a fixed grid of points this many full-resolution pixels apart
  // instead of corners (gradient-based motion for thermal frames, whose
  // corners are few and whose fixed-pattern noise makes false ones; the
  // landing paper's IR path). 0: corners.
  double grid_step_px = 0;

  Status Validate() const;
};

enum class EgoMotionFailure {
  kNone,
  kNoPreviousFrame,  // first frame after creation, Reset() or a size change
  kBadInput,         // empty, not CV_8UC1, sizes differ, or too small to track
  kTooFewCorners,    // textureless previous frame
  kTooFewTracks,     // Lucas-Kanade lost (almost) all corners
  kNoHomography,     // findHomography found no model (degenerate geometry)
  kTooFewInliers,    // fewer than min_inliers tracks agree
  kImplausible,      // not finite, or an area change beyond max_area_change
};
const char* EgoMotionFailureName(EgoMotionFailure failure);

struct EgoMotion {
  bool valid = false;
  EgoMotionFailure failure = EgoMotionFailure::kNoPreviousFrame;
  // Previous-frame pixels to current-frame pixels (see the pixel convention
  // above); the identity when invalid.
  cv::Matx33d H_curr_prev = cv::Matx33d::eye();
  int corners = 0;    // Shi-Tomasi corners in the previous frame
  int tracks = 0;     // corners Lucas-Kanade followed into the current frame
  int inliers = 0;    // tracks within ransac_reproj_threshold_px of H
  double rms_px = 0;  // inliers' RMS transfer error under H, full-res pixels
  // Tracks that survived into this frame: the inliers (all tracks when no
  // homography was found). With keep_tracks they go on to the next frame
  // unless a re-detection replaces them.
  int good_tracks = 0;
  // The next frame is tracked from corners detected in this one (always
  // true with keep_tracks false; with it, at a re-detection).
  bool redetected = false;
};

class Stabilizer {
 public:
  virtual ~Stabilizer() = default;
  // Stateful, for the loop: the motion from the previous call's frame to this
  // one. The corners and pyramid of `grey` (CV_8UC1) are kept for the next
  // call, so each frame is decimated and searched for corners once. A bad
  // frame gives kBadInput and is skipped: the next one is tracked against the
  // last good one. A frame of a new size gives kNoPreviousFrame and starts a
  // new sequence.
  virtual EgoMotion Update(const cv::Mat& grey) = 0;
  // Stateless: the motion from grey_prev to grey_curr (both CV_8UC1, same
  // size). Leaves Update's state alone.
  virtual EgoMotion Estimate(const cv::Mat& grey_prev, const cv::Mat& grey_curr) = 0;
  // Forgets the previous frame: the next Update returns kNoPreviousFrame.
  virtual void Reset() = 0;
  // The points the next Update tracks from, in the last frame Update took,
  // full-resolution pixels: the corners detected in it or the tracks carried
  // on (for drawing the tracks, counting corners on an object). Empty before
  // the first frame and after Reset().
  virtual std::vector<cv::Point2f> Points() const = 0;
};

// The options must have passed Validate().
std::unique_ptr<Stabilizer> CreateStabilizer(const StabilizerOptions& options);

}  // namespace uavtb::perception

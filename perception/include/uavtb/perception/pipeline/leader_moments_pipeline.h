// "leader_moments": the leader pipeline of Mandava, Regentova and Selvaraj,
// "Real-time on-board object tracking for cooperative flight control", in
// the closed loop. Per frame:
//
//   grey -> stabiliser (frame-to-frame homography H, stabilize/)
//        -> background subtraction on the compensated frame (bgsub/)
//        -> binarise |I - B| in the leader's window -> blob (connected
//           components, closing)
//        -> identification (moment-vector nearest neighbour, optional)
//        -> mean shift tracking (optional; re-detection below its
//           similarity threshold)
//        -> pose look-up (optional: pitch, yaw, roll and m00 of the nearest
//           table entry)
//        -> bearing from the blob centroid, range from the blob's area
//           against the entry's (or from the known span without a table)
//        -> the constant-velocity Kalman filter of track/leader_tracker.h.
//
// What segments the leader. A follower in formation sees its leader nearly
// still in the image, and, in the direction of travel, the background is
// far away and nearly still too (the focus of expansion): motion alone
// separates them only when the leader moves against the stabilised
// background (turns, when the line of sight swings; range or height
// changes). A background model would absorb a leader that stays put (the
// approximate median within contrast / 1 frames). So the pipeline keeps the
// leader out of the model: while the leader is tracked, the pixels of its
// window are replaced, in the frame the subtractor learns from, by the
// model's own background warped into this frame (selective update), and the
// leader's silhouette is |I - B| > T inside the window, whether it moves or
// not. The model was never shown the leader because acquisition starts it
// afresh (Reset) from a frame whose leader window is filled with a median
// of its neighbourhood (a median over about the leader's span removes the
// leader and keeps straight edges such as the horizon). Candidates for
// acquisition are the figure-ground blobs against that median around where
// the topology expects the leader (PipelineInput::expected_target_world) and the subtractor's
// own foreground (whatever moves against the stabilised background);
// identification, when enabled, decides which is the leader.
//
// Options follow the stage headers' conventions: each stage keeps its own
// Options struct and defaults; Validate() names the stage and the field.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/perception/bgsub/background_subtractor.h"
#include "uavtb/perception/pipeline/pipeline.h"
#include "uavtb/perception/pose/pose_table.h"
#include "uavtb/perception/segment/noise.h"
#include "uavtb/perception/stabilize/stabilizer.h"
#include "uavtb/perception/track/leader_tracker.h"
#include "uavtb/perception/track/mean_shift_tracker.h"

namespace uavtb::perception {

enum class BgsubMethod { kFrameDifference, kApproxMedian, kMixtureOfGaussians };
const char* BgsubMethodName(BgsubMethod method);

struct LeaderMomentsOptions {
  // The stabiliser's options with weaker and closer corners admitted
  // (quality 0.002, 12 px apart, 12 inliers): a follower looking at its
  // leader against the sky has sky in half its frame, and with the
  // stabiliser's own defaults only ~20 corners were left on the far fields
  // (the estimate failed on 40 % of the frames of leader_moments).
  StabilizerOptions stabilizer = [] {
    StabilizerOptions o;
    o.quality_level = 0.002;
    o.min_distance_px = 12;
    o.min_inliers = 12;
    return o;
  }();
  // The noise-aware front end (docs/leader_loop.md, under camera defects):
  // the grey frame's noise sigma (segment/noise.h, followed over frames);
  // above adapt.noise_floor the frame every stage reads is smoothed
  // (LeaderKernels::Prefilter) and the silhouette's threshold is at least
  // adapt.threshold_k deviations of the noise left. enabled false: the
  // paper's fixed threshold on the raw frame.
  NoiseAdaptOptions adapt;
  BgsubMethod bgsub = BgsubMethod::kApproxMedian;
  FrameDifferenceOptions frame_difference;
  ApproxMedianOptions approx_median;
  MixtureOfGaussiansOptions mixture;
  // T of the window's silhouette, |I - B| > T in grey levels (25: the
  // subtractors' own default).
  int threshold = 25;
  // Closing of the window's mask (square, odd; 0 off): rejoins a wing and a
  // fuselage split by a pixel of low contrast.
  int close_kernel_px = 3;
  // Smaller blobs are no leader (a 2 m airframe at 40 m is ~70 px).
  int min_area_px = 6;
  // Components within this many pixels of the largest join it (a silhouette
  // can break up at low contrast, as the colour detector's rotors do).
  int merge_gap_px = 4;
  // Window around the predicted blob: its box grown by this fraction on
  // every side plus window_pad_px.
  double window_growth = 1.0;
  int window_pad_px = 6;
  // Divide each frame by its global gain against the background model (the
  // median ratio over well-exposed pixels) before the model sees it: global
  // light changes then leave the background where it was. Host kernels only.
  bool compensate_gain = true;
  // Acquisition window around the expected leader: its projected span plus
  // this many metres on every side (formation errors, gimbal lag).
  double search_margin_m = 4.0;
  // Identification: a blob is the leader when its nearest entry in the
  // identification table is of object leader_object and no farther than
  // max_identify_distance (Euclidean, in signature units); checked at
  // acquisition and then every identify_every_n_frames-th tracked frame.
  // The range comes from the pose match's area only when that match is
  // within max_pose_distance, else from the blob's width and the known span
  // (a pose outside the table's grid matches no entry well, and its m00
  // would be another pose's). On the rendered leader_moments scenario (a
  // 2 m hexarotor at 15 to 40 m, Zernike order 10) silhouettes of poses in
  // the grid match within 0.03 to 0.08, a leader pitched beyond the grid
  // (accelerating at 6 m/s^2) at 0.10 to 0.16, and blobs of background
  // structure or merged with it at 0.18 and beyond.
  double max_identify_distance = 0.17;
  double max_pose_distance = 0.09;
  // Without a pose match within max_pose_distance: true, the range from the
  // blob's width and tracker.leader_span_m; false, the blob gives its
  // bearing alone (the filter keeps its range). A silhouette no entry
  // matches is one the table does not know, and its width can be as wrong
  // as its area: a leader seen nearly edge-on from 3 m below, whose rotors
  // are a few thin lines (on six_vehicle_topology the width gave 22 m for
  // 20.5 m), or one merged with a vehicle behind it in the view (a range
  // 30 % short while the merge lasts).
  bool range_from_width = true;
  int identify_every_n_frames = 5;
  int leader_object = 0;
  // Mean shift tracking between frames (off: the window follows the last
  // blob through H). Below mean_shift.lost_similarity the leader is
  // re-detected.
  bool use_mean_shift = true;
  MeanShiftTrackerOptions mean_shift;
  // Tracked frames without a blob (or with a blob that fails
  // identification) before the pipeline searches again.
  int max_missed_frames = 8;
  // Focal length (pixels) of the pose table's renders; 0: this camera's.
  double table_fx_px = 0;
  // Kalman filter; its leader_span_m gives the range when no pose table is
  // set (range from the blob's width, as color_blob).
  LeaderTrackerOptions tracker;
  Status Validate() const;
};

// A blob of the pipeline: the leader's silhouette or another object's.
struct LeaderSilhouette {
  cv::Rect box;
  cv::Mat mask;  // CV_8UC1 over box, 255 on the leader
  double area_px = 0;
  Vec2 centroid_px = Vec2::Zero();
};

// How |I - B| > T becomes blobs (LeaderMomentsOptions' fields of the same
// names).
struct LeaderBlobOptions {
  int threshold = 25;
  int close_kernel_px = 3;
  int min_area_px = 12;
  int merge_gap_px = 4;
};

// The arithmetic of the pipeline's image kernels: background subtraction,
// blob extraction (threshold, closing, components, coverage), the motion
// mask's components and mean shift. FloatLeaderKernels() are perception/'s
// and OpenCV's; perception/dm642/leader_kernels.h gives the DM642
// fixed-point ones (docs/dm642.md). The tables carry their own arithmetic
// (PoseTable::Lookup). Kernels hold no state: one object serves every
// pipeline.
class LeaderKernels {
 public:
  virtual ~LeaderKernels() = default;
  virtual const char* name() const = 0;  // "float", "dm642"
  // The subtractor of options.bgsub (options passed Validate(); nullptr for
  // a method these kernels do not have).
  virtual std::unique_ptr<BackgroundSubtractor> Subtractor(
      const LeaderMomentsOptions& options) const = 0;
  // Blobs of |window_grey - window_background| > threshold: closing,
  // 8-connected components, each with the others within merge_gap_px of its
  // box merged into it, largest first, none below min_area_px, none reaching
  // the window's edge; the coverage-weighted area and centroid
  // (leader_moments_pipeline_segment.cc says how). `origin`: the window's
  // top-left pixel in the frame.
  virtual std::vector<LeaderSilhouette> Blobs(const cv::Mat& window_grey,
                                              const cv::Mat& window_background, cv::Point origin,
                                              const LeaderBlobOptions& options) const = 0;
  // Area and box of each 8-connected component of a CV_8UC1 mask (nonzero
  // set), in the raster order of their first pixels.
  virtual std::vector<std::pair<int, cv::Rect>> Components(const cv::Mat& mask) const = 0;
  // The grey frame smoothed against noise of `sigma` grey levels as
  // `adapt` says (float: a Gaussian of adapt.SmoothingPx(sigma); DM642:
  // IMGLIB's 3 x 3 median), and the fraction of the noise's deviation left
  // in it. Called only when adapt.SmoothingPx(sigma) > 0.
  virtual cv::Mat Prefilter(const cv::Mat& grey, double sigma, const NoiseAdaptOptions& adapt,
                            double* residual_ratio) const = 0;
  // The hue (colour frames) or grey (CV_8UC1) tracker of mean_shift_tracker.h.
  // Errors: options that fail Validate() or that the kernels cannot run.
  virtual StatusOr<std::unique_ptr<MeanShiftTracker>> MeanShift(
      const MeanShiftTrackerOptions& options) const = 0;
};
std::shared_ptr<const LeaderKernels> FloatLeaderKernels();

// What the pipeline uses besides its options. Tables are shared, read-only.
struct LeaderMomentsResources {
  // Nearest-neighbour identification database; null: no identification.
  std::shared_ptr<const PoseTable> identify_table;
  // Pose look-up table (its reference_range_m must be > 0); null: no pose.
  std::shared_ptr<const PoseTable> pose_table;
  // The image kernels; null: FloatLeaderKernels().
  std::shared_ptr<const LeaderKernels> kernels;
};

// The relative pose of the last frame with a blob (pose table set).
struct LeaderRelativePose {
  bool valid = false;
  PoseAngles angles;        // of the nearest entry, degrees
  double in_plane_rad = 0;  // phi - theta(entry)
  double range_m = 0;       // from the weighted area against the entry's m00
  double distance = 0;      // signature distance to the entry
};

// Per-stage wall time of the last Process call (bench and timing only;
// nothing depends on it).
enum class LeaderStage { kGrey, kNoise, kStabilize, kBgsub, kBlob, kIdentify, kTrack, kPose, kFilter };
inline constexpr int kLeaderStageCount = 9;
const char* LeaderStageName(LeaderStage stage);

// What the last Process call worked on (the DM642 timing model's inputs,
// scenarios' latency: dm642_model).
struct LeaderWork {
  cv::Size frame;
  bool blob = false;
  cv::Rect blob_box;
  int blob_pixels = 0;      // set pixels of the blob's mask
  int blob_runs = 0;        // horizontal runs of set pixels in it
  cv::Rect mean_shift_box;  // empty: no mean shift step this frame
  int mean_shift_iterations = 0;
};

class LeaderMomentsPipeline : public LeaderPipeline {
 public:
  virtual const LeaderWork& last_work() const = 0;
  virtual const LeaderRelativePose& last_pose() const = 0;
  virtual const std::array<double, kLeaderStageCount>& last_stage_ms() const = 0;
  // True while a leader window is held (tracking), false while searching.
  virtual bool tracking() const = 0;
};

// The leader's silhouette as the pipeline cuts it from a grey frame with a
// known background: |grey - background| > threshold, closed, components
// within merge_gap_px merged, the largest kept; `mask` is its coverage >= 1/2
// over `box` and area_px its coverage-weighted area (nullopt: nothing of
// min_area_px). Tables built from renders (render the background once, then
// each pose) use it, so that their entries and the pipeline's observations
// share the renderer's anti-aliasing and the threshold's losses: a thin wing
// seen edge-on is lost alike in both, and range from area stays unbiased.
// `kernels` null: FloatLeaderKernels().
std::optional<LeaderSilhouette> CutLeaderSilhouette(const cv::Mat& grey, const cv::Mat& background,
                                                    const LeaderMomentsOptions& options,
                                                    const LeaderKernels* kernels = nullptr);

// Errors: options that fail Validate(), a pose table without a reference
// range, or an identification table without entries of leader_object.
StatusOr<std::unique_ptr<LeaderMomentsPipeline>> CreateLeaderMomentsPipeline(
    const LeaderMomentsOptions& options, const LeaderMomentsResources& resources);

}  // namespace uavtb::perception

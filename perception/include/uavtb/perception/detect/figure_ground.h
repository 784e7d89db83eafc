// A small target against its local background, in a window around where it
// is expected: the colour-blob pipeline's detector for frames whose colour
// thresholds fail (docs/pipelines.md, color_blob under camera defects).
// Noise scatters background pixels into any colour box and breaks the
// target's own pixels out of it; blur and JPEG wash the target's colour
// out. Its silhouette survives both: the leader's dark hull and bright
// rotors stand out of the sky or the fields by 50 to 150 grey levels.
//
// In the window (window_widths_x x window_widths_y expected widths, at
// least window_min_px): the colour frame smoothed as NoiseAdaptOptions
// says (segment/noise.h) when its noise sigma exceeds the floor, turned
// to grey; its background the running median along each row over
// background_widths expected widths (which removes a target narrower than
// half of it and keeps the horizon); the blobs of |grey - background| >
// max(threshold_min, the adapt options' threshold_k x the smoothed grey's noise), closed,
// 8-connected, between min_area_fraction and max_area_fraction of the
// expected area (the expected width times a third of it) and clear of the
// window's edge; each must be more orange than the window: the mean of
// o = min(R - G, 2 (G - B)) over its pixels above the window's median o by
// colour_margin and by colour_k deviations of that mean's noise (the
// orange of the livery: o of 50 to 80; sky, fields, roads and walls below
// 15). The width is the blob's extent at edge_level of its peak contrast,
// not the threshold's. Detections come nearest the expected point first.
#pragma once

#include "uavtb/core/status.h"
#include "uavtb/core/types.h"
#include "uavtb/perception/messages.h"
#include "uavtb/perception/segment/noise.h"
#include "uavtb/render/frame.h"

namespace uavtb::perception {

struct FigureGroundOptions {
  double threshold_min = 20;  // grey levels
  double window_widths_x = 6.0, window_widths_y = 4.0;
  int window_min_px = 48;
  double background_widths = 3.0;
  double min_area_fraction = 0.15, max_area_fraction = 6.0;
  double colour_margin = 12;
  double colour_k = 4.0;
  // The width: the blob's extent at this fraction of its peak contrast
  // above its floor (figure_ground.cc, LevelExtent, says why 0.15).
  double edge_level = 0.15;
  Status Validate() const;
};

// Where the target is expected in the image and how wide it is there.
struct DetectionPrior {
  Vec2 uv = Vec2::Zero();
  double width_px = 10;
};

class FigureGroundDetector {
 public:
  FigureGroundDetector(const FigureGroundOptions& options, const NoiseAdaptOptions& adapt)
      : opt_(options), adapt_(adapt) {}
  // `noise_sigma`: the frame's noise in grey levels (segment/noise.h).
  Detections Detect(const render::Frame& frame, const DetectionPrior& prior, double noise_sigma);
  // The window of the last call (frame pixels).
  const cv::Rect& window() const { return window_; }

 private:
  FigureGroundOptions opt_;
  NoiseAdaptOptions adapt_;
  cv::Rect window_;
};

}  // namespace uavtb::perception

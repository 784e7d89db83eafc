// Detector interface (ARCHITECTURE.md): Detect(const Frame&) -> Detections.
#pragma once

#include <memory>

#include "uavtb/core/status.h"
#include "uavtb/perception/messages.h"
#include "uavtb/render/frame.h"

namespace uavtb::perception {

class Detector {
 public:
  virtual ~Detector() = default;
  virtual Detections Detect(const render::Frame& frame) = 0;
};

// Colour-blob detector: pixels whose colour lies in a target signature (HSV
// box), cleaned by a morphological closing, grouped into 8-connected
// components; components whose boxes lie within merge_gap_px of each other are
// merged (transitively), and merged blobs below min_area_px are discarded.
// Score = box fill ratio, discounted near the minimum area. Detections come
// sorted by area, largest first. An invalid or all-black frame yields none.
struct ColorBlobOptions {
  // HSV bounds in OpenCV units (H 0..179, S and V 0..255). Defaults match the
  // testbed's orange leader livery.
  int h_min = 5, h_max = 22;
  int s_min = 180, s_max = 255;  // 180: rejects browns (S <= ~0.7)
  int v_min = 90, v_max = 255;
  int min_area_px = 4;
  int morph_kernel_px = 3;  // closing kernel; 0 disables
  // Blobs within this many pixels of each other are merged (one vehicle's
  // rotors appear as separate blobs at long range).
  int merge_gap_px = 6;
  // Sub-pixel-honest box: after thresholding, the box grows to the pixels
  // that linear unmixing against the local background finds at least half
  // covered (the threshold alone keeps edge pixels only above ~0.6-0.7
  // coverage, which shortens a 6 px wide leader by ~10 %).
  bool unmix_edges = true;
  Status Validate() const;
};
std::unique_ptr<Detector> CreateColorBlobDetector(const ColorBlobOptions& options);

}  // namespace uavtb::perception

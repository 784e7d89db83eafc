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
  // testbed's orange livery (rgb 1, 0.35, 0: H 10) as MuJoCo renders it on the
  // leader seen from behind in cruise: mostly the undersides of the rotor
  // discs, H 8..15, V down to ~80, S down to ~125 where the disc blends with
  // the dark hull. s_min stays above the world's browns (S < 0.45 = 115,
  // worlds/open_field.xml); v_min rejects the dark orange-ish fringe where a
  // red wall meets the grass (S ~155, V ~65).
  int h_min = 5, h_max = 22;
  int s_min = 120, s_max = 255;
  int v_min = 80, v_max = 255;
  // 3: the leader at 30 m is ~8 x 1-2 px with only a few pixels above the
  // thresholds.
  int min_area_px = 3;
  int morph_kernel_px = 3;  // closing kernel; 0 disables
  // Blobs within this many pixels of each other are merged (one vehicle's
  // rotors appear as separate blobs at long range).
  int merge_gap_px = 6;
  // Sub-pixel horizontal edges from the anti-aliased rim (linear unmixing
  // against the local background, column profile cut at edge_level of its
  // peak near each edge; see src/detect/subpixel_extent.h). Without it the box
  // is the thresholded pixels' bounds, 9-25 % short on the rendered leader at
  // 20-30 m (within 3 % with it).
  bool subpixel_edges = true;
  double edge_level = 0.21;  // from the bias tables in tests/perception and the report
  Status Validate() const;
};
std::unique_ptr<Detector> CreateColorBlobDetector(const ColorBlobOptions& options);

}  // namespace uavtb::perception

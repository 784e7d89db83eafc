// Pose from the visible part of a silhouette: the look-up table's views kept
// as masks and matched by overlap, with the part an occluder (or the image
// border) cut away left out of the comparison.
//
// Moment look-up (pose_table.h) describes the whole silhouette, so a leader
// that lost a wing to an occluder, or half its hull to the frame edge, looks
// like another attitude: the paper's Zernike table keeps about 52-54 % under
// occlusion, ours 0.7-3 % (docs/leader.md). What stays true under such an
// occlusion is the visible part: it is the view's silhouette with everything
// beyond one straight line removed, the line parallel to the side the occluder
// came in from. So each view is compared with the observed mask as
//   - placed at the expected magnification (the range prior: the tracker's
//     range, or the table's reference range), on a grid of cell_px table
//     pixels;
//   - for each side s in {none, left, right, top, bottom}: aligned by the
//     edge the occluder cannot have reached (entering from the left, it
//     leaves the rightmost column) and, along it, by the median offset of
//     the outline facing across (the top outline of what remains, robust to
//     the few columns by the cut), the view cut at the observed mask's edge
//     on side s; parts thinner than a cell are opened away first, the same
//     way in views and masks;
//   - scored by the intersection over union of the observed cells and the
//     view's cells left after the cut,
// the best (view, side) over a coarse pass at the aligned offset and a
// refinement of the best `refine` of them within +-shift cells. A view seen
// whole scores side none (or a cut beyond its edge) with IoU near 1.
#pragma once

#include <cstddef>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/perception/pose/pose_table.h"

namespace uavtb::perception {

enum class CutSide { kNone = 0, kLeft, kRight, kTop, kBottom };
const char* CutSideName(CutSide side);

struct SilhouetteMatchOptions {
  double cell_px = 2;  // table pixels per comparison cell
  int refine = 12;     // (view, side) pairs refined after the coarse pass
  int shift = 1;       // refinement offsets, +- cells in x and y
  Status Validate() const;
};

struct SilhouetteMatch {
  bool found = false;  // false: no view of the object, or an empty mask
  size_t entry = 0;    // in Add order
  int object_index = -1;
  PoseAngles angles;
  CutSide side = CutSide::kNone;
  double iou = 0;
  double visible = 0;  // the view's cells left after the cut over all of its cells
};

class SilhouetteMatcher {
 public:
  static StatusOr<std::unique_ptr<SilhouetteMatcher>> Create(const SilhouetteMatchOptions& o);
  // Adds a view (mask at the table's reference range, CV_8UC1, nonzero =
  // foreground). Errors: a negative index, or an empty / wrong-typed mask.
  Status Add(int object_index, const PoseAngles& angles, const cv::Mat& mask);
  // The best view of `object_index` (kAnyObject: of any) for `mask`, seen at
  // `magnification` times the table's size (1: at the reference range).
  SilhouetteMatch Match(const cv::Mat& mask, int object_index, double magnification) const;
  // One view's score for `mask`, side kNone, at its best offset within
  // +-shift cells: how well a whole-silhouette answer (e.g. the moment
  // look-up's entry, at its own scale estimate) explains the mask.
  double ScoreWhole(size_t entry, const cv::Mat& mask, double magnification) const;
  size_t size() const;
  const SilhouetteMatchOptions& options() const { return options_; }

  struct View;  // the cells and their prefix sums (silhouette_match.cc)
  ~SilhouetteMatcher();

 private:
  explicit SilhouetteMatcher(const SilhouetteMatchOptions& o);
  SilhouetteMatchOptions options_;
  std::vector<View> views_;
};

}  // namespace uavtb::perception

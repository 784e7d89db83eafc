#include "uavtb/perception/pose/silhouette_match.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace uavtb::perception {

struct SilhouetteMatcher::View {
  int object_index = 0;
  PoseAngles angles;
  cv::Mat cells;                      // CV_8UC1, 0 / 1, cropped to the silhouette's box
  std::vector<int> col_sum, row_sum;  // prefix sums of cells per column / row (size + 1)
  std::vector<int> col_top, row_left;  // first set row of each column / column of each row
  int total = 0;
};

namespace {

constexpr int kSides = 5;

// The mask's box, resampled to cells of `cell` mask pixels (area average,
// then half coverage); empty when the mask has no foreground.
cv::Mat ToCells(const cv::Mat& mask, double cell) {
  if (mask.empty() || mask.type() != CV_8UC1) return {};
  std::vector<cv::Point> points;
  cv::findNonZero(mask, points);
  if (points.empty()) return {};
  // Parts thinner than a cell (an antenna, a wire) would survive the
  // resampling or not by where the cell grid happens to fall, and move the
  // box edges the alignment uses: an opening by a cell-sized square removes
  // them the same way wherever the silhouette lies.
  cv::Mat set = mask(cv::boundingRect(points)) != 0;
  const int k = static_cast<int>(std::lround(cell));
  if (k >= 2) {
    cv::Mat padded;
    cv::copyMakeBorder(set, padded, k, k, k, k, cv::BORDER_CONSTANT, 0);
    cv::morphologyEx(padded, padded, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
    points.clear();
    cv::findNonZero(padded, points);
    if (points.empty()) return {};
    set = padded(cv::boundingRect(points));
  }
  const cv::Rect box(0, 0, set.cols, set.rows);
  const int w = std::max(1, static_cast<int>(std::lround(box.width / cell)));
  const int h = std::max(1, static_cast<int>(std::lround(box.height / cell)));
  cv::Mat unit;
  set.convertTo(unit, CV_32F, 1.0 / 255.0);
  cv::Mat resized;
  cv::resize(unit, resized, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  cv::Mat cells = resized >= 0.5f;
  // Crop to the cells left, so the box edges the alignment uses are theirs.
  std::vector<cv::Point> kept;
  cv::findNonZero(cells, kept);
  if (kept.empty()) return {};
  cv::Mat out = cells(cv::boundingRect(kept)) / 255;
  return out;
}

int CountAnd(const cv::Mat& q, const cv::Mat& v, int ox, int oy) {
  // q's cell (r, c) lies on v's (r + oy, c + ox).
  const int r0 = std::max(0, -oy), r1 = std::min(q.rows, v.rows - oy);
  const int c0 = std::max(0, -ox), c1 = std::min(q.cols, v.cols - ox);
  int n = 0;
  for (int r = r0; r < r1; ++r) {
    const uchar* a = q.ptr<uchar>(r);
    const uchar* b = v.ptr<uchar>(r + oy);
    int row = 0;
    for (int c = c0; c < c1; ++c) row += a[c] & b[c + ox];
    n += row;
  }
  return n;
}

}  // namespace

const char* CutSideName(CutSide side) {
  switch (side) {
    case CutSide::kNone:
      return "none";
    case CutSide::kLeft:
      return "left";
    case CutSide::kRight:
      return "right";
    case CutSide::kTop:
      return "top";
    case CutSide::kBottom:
      return "bottom";
  }
  return "none";
}

Status SilhouetteMatchOptions::Validate() const {
  if (!(cell_px >= 0.25 && cell_px <= 64)) {
    return Status::Error("silhouette match: cell_px must be in [0.25, 64]");
  }
  if (refine < 1) return Status::Error("silhouette match: refine must be >= 1");
  if (shift < 0 || shift > 8) return Status::Error("silhouette match: shift must be in [0, 8]");
  return Status::Ok();
}

SilhouetteMatcher::SilhouetteMatcher(const SilhouetteMatchOptions& o) : options_(o) {}
SilhouetteMatcher::~SilhouetteMatcher() = default;
size_t SilhouetteMatcher::size() const { return views_.size(); }

StatusOr<std::unique_ptr<SilhouetteMatcher>> SilhouetteMatcher::Create(
    const SilhouetteMatchOptions& o) {
  if (Status st = o.Validate(); !st.ok()) return st;
  return std::unique_ptr<SilhouetteMatcher>(new SilhouetteMatcher(o));
}

namespace {

// The cells with their prefix sums and profiles.
bool BuildView(cv::Mat cells, SilhouetteMatcher::View* v) {
  if (cells.empty()) return false;
  v->cells = std::move(cells);
  const int h = v->cells.rows, w = v->cells.cols;
  v->col_sum.assign(w + 1, 0);
  v->row_sum.assign(h + 1, 0);
  v->col_top.assign(w, h);
  v->row_left.assign(h, w);
  for (int r = 0; r < h; ++r) {
    const uchar* p = v->cells.ptr<uchar>(r);
    for (int c = 0; c < w; ++c) {
      if (!p[c]) continue;
      ++v->col_sum[c + 1];
      ++v->row_sum[r + 1];
      v->col_top[c] = std::min(v->col_top[c], r);
      v->row_left[r] = std::min(v->row_left[r], c);
    }
  }
  for (int c = 0; c < w; ++c) v->col_sum[c + 1] += v->col_sum[c];
  for (int r = 0; r < h; ++r) v->row_sum[r + 1] += v->row_sum[r];
  v->total = v->col_sum[w];
  return true;
}

}  // namespace

Status SilhouetteMatcher::Add(int object_index, const PoseAngles& angles, const cv::Mat& mask) {
  if (object_index < 0) {
    return Status::Error("silhouette match: object_index must be >= 0, got " +
                         std::to_string(object_index));
  }
  View v;
  v.object_index = object_index;
  v.angles = angles;
  if (!BuildView(ToCells(mask, options_.cell_px), &v)) {
    return Status::Error("silhouette match: the mask of object " + std::to_string(object_index) +
                         " is empty or not CV_8UC1");
  }
  views_.push_back(std::move(v));
  return Status::Ok();
}

namespace {

struct Placement {
  int ox = 0, oy = 0;
  double iou = 0, visible = 0;
};

// The view's cells left after a cut on `side` at the query placed at (ox, oy).
int VisibleCells(const SilhouetteMatcher::View& v, CutSide side, int ox, int oy, int qw, int qh) {
  const int w = v.cells.cols, h = v.cells.rows;
  auto cols = [&](int a, int b) {
    a = std::clamp(a, 0, w);
    b = std::clamp(b, 0, w);
    return b > a ? v.col_sum[b] - v.col_sum[a] : 0;
  };
  auto rows = [&](int a, int b) {
    a = std::clamp(a, 0, h);
    b = std::clamp(b, 0, h);
    return b > a ? v.row_sum[b] - v.row_sum[a] : 0;
  };
  switch (side) {
    case CutSide::kLeft:
      return cols(ox, w);
    case CutSide::kRight:
      return cols(0, ox + qw);
    case CutSide::kTop:
      return rows(oy, h);
    case CutSide::kBottom:
      return rows(0, oy + qh);
    case CutSide::kNone:
      break;
  }
  return v.total;
}

using View = SilhouetteMatcher::View;

Placement Score(const View& v, const View& q, CutSide side, int ox, int oy) {
  Placement p{ox, oy, 0, 0};
  const int visible = VisibleCells(v, side, ox, oy, q.cells.cols, q.cells.rows);
  const int inter = CountAnd(q.cells, v.cells, ox, oy);
  const int uni = q.total + visible - inter;
  p.iou = uni > 0 ? static_cast<double>(inter) / uni : 0;
  p.visible = v.total > 0 ? static_cast<double>(visible) / v.total : 0;
  return p;
}

// The median of view[k + shift] - query[k] over the query's lines k whose
// profile both have (-1 when none): the offset that lines up the outline
// along the edge the cut cannot have moved, robust to the few lines by the
// cut that lost their part.
int MedianOffset(const std::vector<int>& view, int view_empty, const std::vector<int>& query,
                 int query_empty, int shift, int fallback) {
  std::vector<int> d;
  for (size_t k = 0; k < query.size(); ++k) {
    const int j = static_cast<int>(k) + shift;
    if (query[k] == query_empty || j < 0 || j >= static_cast<int>(view.size()) ||
        view[j] == view_empty) {
      continue;
    }
    d.push_back(view[j] - query[k]);
  }
  if (d.empty()) return fallback;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

// The offset at which a query cut on `side` lines up with the view: the
// edge opposite the cut (which it cannot have reached), and along it the
// median offset of the outline facing across (top for a cut from the left
// or right, left for one from the top or bottom).
void Aligned(const View& v, const View& q, CutSide side, int* ox, int* oy) {
  const int w = v.cells.cols, h = v.cells.rows, qw = q.cells.cols, qh = q.cells.rows;
  switch (side) {
    case CutSide::kNone:
      *ox = static_cast<int>(std::floor((w - qw) / 2.0 + 0.5));
      *oy = static_cast<int>(std::floor((h - qh) / 2.0 + 0.5));
      return;
    case CutSide::kLeft:
    case CutSide::kRight:
      *ox = side == CutSide::kLeft ? w - qw : 0;
      *oy = MedianOffset(v.col_top, h, q.col_top, qh, *ox, 0);
      return;
    case CutSide::kTop:
    case CutSide::kBottom:
      *oy = side == CutSide::kTop ? h - qh : 0;
      *ox = MedianOffset(v.row_left, w, q.row_left, qw, *oy, 0);
      return;
  }
}

Placement Refine(const View& v, const View& q, CutSide side, int shift) {
  int ox = 0, oy = 0;
  Aligned(v, q, side, &ox, &oy);
  Placement best = Score(v, q, side, ox, oy);
  for (int dy = -shift; dy <= shift; ++dy) {
    for (int dx = -shift; dx <= shift; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const Placement p = Score(v, q, side, ox + dx, oy + dy);
      if (p.iou > best.iou) best = p;
    }
  }
  return best;
}

}  // namespace

SilhouetteMatch SilhouetteMatcher::Match(const cv::Mat& mask, int object_index,
                                         double magnification) const {
  SilhouetteMatch best;
  if (!(magnification > 0)) return best;
  View q;
  if (!BuildView(ToCells(mask, options_.cell_px * magnification), &q)) return best;
  struct Candidate {
    size_t entry;
    CutSide side;
    double iou;
  };
  std::vector<Candidate> coarse;
  for (size_t i = 0; i < views_.size(); ++i) {
    const View& v = views_[i];
    if (object_index != kAnyObject && v.object_index != object_index) continue;
    for (int s = 0; s < kSides; ++s) {
      const CutSide side = static_cast<CutSide>(s);
      int ox = 0, oy = 0;
      Aligned(v, q, side, &ox, &oy);
      coarse.push_back({i, side, Score(v, q, side, ox, oy).iou});
    }
  }
  if (coarse.empty()) return best;
  const size_t keep = std::min(coarse.size(), static_cast<size_t>(options_.refine));
  std::partial_sort(coarse.begin(), coarse.begin() + static_cast<std::ptrdiff_t>(keep),
                    coarse.end(), [](const Candidate& a, const Candidate& b) {
                      if (a.iou != b.iou) return a.iou > b.iou;
                      if (a.entry != b.entry) return a.entry < b.entry;
                      return a.side < b.side;
                    });
  for (size_t k = 0; k < keep; ++k) {
    const View& v = views_[coarse[k].entry];
    const Placement p = Refine(v, q, coarse[k].side, options_.shift);
    if (!best.found || p.iou > best.iou) {
      best.found = true;
      best.entry = coarse[k].entry;
      best.object_index = v.object_index;
      best.angles = v.angles;
      best.side = coarse[k].side;
      best.iou = p.iou;
      best.visible = p.visible;
    }
  }
  return best;
}

double SilhouetteMatcher::ScoreWhole(size_t entry, const cv::Mat& mask,
                                     double magnification) const {
  if (entry >= views_.size() || !(magnification > 0)) return 0;
  View q;
  if (!BuildView(ToCells(mask, options_.cell_px * magnification), &q)) return 0;
  return Refine(views_[entry], q, CutSide::kNone, options_.shift).iou;
}

}  // namespace uavtb::perception

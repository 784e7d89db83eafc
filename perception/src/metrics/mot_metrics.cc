#include "uavtb/perception/metrics/mot_metrics.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

#include "uavtb/perception/metrics/assignment.h"

namespace uavtb::perception {
namespace {

using detail::CostMatrix;
using detail::SolveAssignment;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------- per frame

// Row indices of each frame, in input order.
using FrameRows = std::map<int, std::vector<int>>;

StatusOr<FrameRows> GroupByFrame(const std::vector<MotRow>& rows, const char* what) {
  FrameRows frames;
  for (int k = 0; k < static_cast<int>(rows.size()); ++k) frames[rows[k].frame].push_back(k);
  for (const auto& [frame, members] : frames) {
    std::set<int> ids;
    for (int k : members) {
      if (!ids.insert(rows[k].id).second) {
        return Status::Error(std::string(what) + ": frame " + std::to_string(frame) + " has id " +
                             std::to_string(rows[k].id) + " more than once");
      }
    }
  }
  return frames;
}

std::vector<int> FrameUnion(const FrameRows& a, const FrameRows& b) {
  std::vector<int> frames;
  for (const auto& [f, rows] : a) frames.push_back(f);
  for (const auto& [f, rows] : b) frames.push_back(f);
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

const std::vector<int>& RowsOf(const FrameRows& frames, int frame) {
  static const std::vector<int> kNone;
  const auto it = frames.find(frame);
  return it == frames.end() ? kNone : it->second;
}

// num / den with IEEE semantics spelt out, as numpy's division in
// py-motmetrics' quiet_divide: 0 / 0 is NaN, x / 0 is +-inf.
double Ratio(double num, double den) {
  if (den != 0) return num / den;
  return num == 0 ? kNaN : std::copysign(std::numeric_limits<double>::infinity(), num);
}

// ---------------------------------------------------------------- CLEAR-MOT

// The MOTAccumulator state and tallies over the frames visited so far.
struct ClearMotState {
  std::map<int, int> last_hyp;      // object -> hypothesis at its last match
  std::map<int, int> prev_matches;  // object -> hypothesis in the previous visited frame
  // Object -> matched or not, in each frame it is present.
  std::map<int, std::vector<char>> tracked;
  // Frames each id is present in, and each (object, hypothesis) pair within reach.
  std::map<int, int> obj_frames, hyp_frames;
  std::map<std::pair<int, int>, int> pair_frames;
  int matched = 0, switches = 0, false_positives = 0, misses = 0;
  double distance_sum = 0;
};

void UpdateFrame(const std::vector<MotRow>& gt, const std::vector<int>& objs,
                 const std::vector<MotRow>& hyp, const std::vector<int>& hyps, double max_distance,
                 ClearMotState* s) {
  const int no = static_cast<int>(objs.size()), nh = static_cast<int>(hyps.size());
  CostMatrix dist(no, nh);
  for (int i = 0; i < no; ++i) {
    ++s->obj_frames[gt[objs[i]].id];
    for (int j = 0; j < nh; ++j) {
      const double d = 1.0 - BoxIou(gt[objs[i]], hyp[hyps[j]]);
      if (d > max_distance) continue;  // distances.iou_matrix: dist > max_iou -> nan
      dist(i, j) = d;
      ++s->pair_frames[{gt[objs[i]].id, hyp[hyps[j]].id}];
    }
  }
  for (int j = 0; j < nh; ++j) ++s->hyp_frames[hyp[hyps[j]].id];

  std::vector<char> obj_done(no, 0), hyp_done(nh, 0);
  std::map<int, int> matches;
  auto match = [&](int i, int j) {
    const int o = gt[objs[i]].id, h = hyp[hyps[j]].id;
    obj_done[i] = hyp_done[j] = 1;
    s->distance_sum += dist(i, j);
    ++s->matched;
    s->last_hyp[o] = h;
    matches[o] = h;
  };
  // (1) Carry forward the previous frame's correspondences still in reach.
  for (int i = 0; i < no; ++i) {
    const auto prev = s->prev_matches.find(gt[objs[i]].id);
    if (prev == s->prev_matches.end()) continue;
    for (int j = 0; j < nh; ++j) {
      if (hyp_done[j] || hyp[hyps[j]].id != prev->second) continue;
      if (std::isfinite(dist(i, j))) match(i, j);
      break;
    }
  }
  // (2) Optimal assignment of the rest; a changed hypothesis is a switch.
  std::vector<int> free_objs, free_hyps;
  for (int i = 0; i < no; ++i) {
    if (!obj_done[i]) free_objs.push_back(i);
  }
  for (int j = 0; j < nh; ++j) {
    if (!hyp_done[j]) free_hyps.push_back(j);
  }
  CostMatrix rest(static_cast<int>(free_objs.size()), static_cast<int>(free_hyps.size()));
  for (int a = 0; a < rest.rows(); ++a) {
    for (int b = 0; b < rest.cols(); ++b) rest(a, b) = dist(free_objs[a], free_hyps[b]);
  }
  const detail::Assignment assigned = SolveAssignment(rest);
  for (int a = 0; a < rest.rows(); ++a) {
    if (assigned.col_of_row[a] < 0) continue;
    const int i = free_objs[a], j = free_hyps[assigned.col_of_row[a]];
    const auto last = s->last_hyp.find(gt[objs[i]].id);
    if (last != s->last_hyp.end() && last->second != hyp[hyps[j]].id) ++s->switches;
    match(i, j);
  }
  // (3) Misses and false positives.
  for (int i = 0; i < no; ++i) {
    s->tracked[gt[objs[i]].id].push_back(obj_done[i]);
    if (!obj_done[i]) ++s->misses;
  }
  for (int j = 0; j < nh; ++j) {
    if (!hyp_done[j]) ++s->false_positives;
  }
  s->prev_matches = std::move(matches);
}

// MT / PT / ML and fragmentations from each object's matched-per-frame flags.
void TrackStatistics(const ClearMotState& s, MotSummary* out) {
  for (const auto& [id, flags] : s.tracked) {
    const double ratio =
        static_cast<double>(std::count(flags.begin(), flags.end(), 1)) / flags.size();
    if (ratio >= 0.8) {
      ++out->mostly_tracked;
    } else if (ratio >= 0.2) {
      ++out->partially_tracked;
    } else {
      ++out->mostly_lost;
    }
    // metrics.num_fragmentations: tracked -> missed transitions between the
    // first and the last frame the object is tracked.
    const auto first = std::find(flags.begin(), flags.end(), 1);
    if (first == flags.end()) continue;
    const auto last = std::find(flags.rbegin(), flags.rend(), 1).base();
    for (auto it = first + 1; it < last; ++it) {
      if (!*it && *(it - 1)) ++out->fragmentations;
    }
  }
}

// The id pairing that maximises IDTP. py-motmetrics solves the square
// (objects + hypotheses) problem whose cost is IDFN + IDFP, with a dummy
// partner for each id; as a paired object and hypothesis cost
// frames(o) + frames(h) - 2 IDTP(o, h) and an unpaired id its frames, the
// total is gt_boxes + hyp_boxes - 2 sum IDTP(o, h), least where the sum is
// largest: the rectangular assignment of least -IDTP(o, h), every pair
// allowed (cost 0 for a pair never within reach).
int IdTruePositives(const ClearMotState& s) {
  std::map<int, int> obj_index, hyp_index;
  for (const auto& [id, n] : s.obj_frames) {
    obj_index.emplace(id, static_cast<int>(obj_index.size()));
  }
  for (const auto& [id, n] : s.hyp_frames) {
    hyp_index.emplace(id, static_cast<int>(hyp_index.size()));
  }
  CostMatrix cost(static_cast<int>(obj_index.size()), static_cast<int>(hyp_index.size()));
  for (int r = 0; r < cost.rows(); ++r) {
    for (int c = 0; c < cost.cols(); ++c) cost(r, c) = 0;
  }
  for (const auto& [ids, n] : s.pair_frames) {
    cost(obj_index[ids.first], hyp_index[ids.second]) = -n;
  }
  return static_cast<int>(std::lround(-SolveAssignment(cost).cost));
}

}  // namespace

double BoxIou(const MotRow& a, const MotRow& b) {
  const double ax1 = a.x + a.w, ay1 = a.y + a.h, bx1 = b.x + b.w, by1 = b.y + b.h;
  const double iw = std::max(std::min(ax1, bx1) - std::max(a.x, b.x), 0.0);
  const double ih = std::max(std::min(ay1, by1) - std::max(a.y, b.y), 0.0);
  const double inter = iw * ih;
  if (inter == 0) return 0;
  // Sizes from the corners, not w and h: x + w - x can differ from w in the
  // last bit, and py-motmetrics takes them this way.
  const double area_a = std::max(ax1 - a.x, 0.0) * std::max(ay1 - a.y, 0.0);
  const double area_b = std::max(bx1 - b.x, 0.0) * std::max(by1 - b.y, 0.0);
  return inter / (area_a + area_b - inter);
}

Status MotOptions::Validate() const {
  if (!(max_distance >= 0 && max_distance <= 1)) {
    return Status::Error("max_distance must lie in [0, 1], got " + FormatNumber(max_distance));
  }
  if (!(detection_min_iou > 0 && detection_min_iou <= 1)) {
    return Status::Error("detection_min_iou must lie in (0, 1], got " +
                         FormatNumber(detection_min_iou));
  }
  return Status::Ok();
}

StatusOr<DetectionScore> EvaluateDetections(const std::vector<MotRow>& ground_truth,
                                            const std::vector<MotRow>& detections,
                                            const MotOptions& options) {
  if (Status st = options.Validate(); !st.ok()) return st;
  FrameRows gt, det;
  for (int k = 0; k < static_cast<int>(ground_truth.size()); ++k) {
    gt[ground_truth[k].frame].push_back(k);
  }
  for (int k = 0; k < static_cast<int>(detections.size()); ++k) {
    det[detections[k].frame].push_back(k);
  }
  DetectionScore score;
  for (int frame : FrameUnion(gt, det)) {
    const std::vector<int>& g = RowsOf(gt, frame);
    const std::vector<int>& d = RowsOf(det, frame);
    CostMatrix cost(static_cast<int>(g.size()), static_cast<int>(d.size()));
    for (int i = 0; i < cost.rows(); ++i) {
      for (int j = 0; j < cost.cols(); ++j) {
        const double iou = BoxIou(ground_truth[g[i]], detections[d[j]]);
        if (iou >= options.detection_min_iou) cost(i, j) = 1.0 - iou;
      }
    }
    const int tp = SolveAssignment(cost).size;
    score.true_positives += tp;
    score.false_positives += cost.cols() - tp;
    score.false_negatives += cost.rows() - tp;
  }
  const double tp = score.true_positives, fp = score.false_positives, fn = score.false_negatives;
  score.precision = Ratio(tp, tp + fp);
  score.recall = Ratio(tp, tp + fn);
  score.f_score = Ratio(2 * tp, 2 * tp + fp + fn);
  return score;
}

StatusOr<MotSummary> EvaluateMot(const std::vector<MotRow>& ground_truth,
                                 const std::vector<MotRow>& hypotheses, const MotOptions& options) {
  if (Status st = options.Validate(); !st.ok()) return st;
  StatusOr<FrameRows> gt = GroupByFrame(ground_truth, "ground truth");
  if (!gt.ok()) return gt.status();
  StatusOr<FrameRows> hyp = GroupByFrame(hypotheses, "hypotheses");
  if (!hyp.ok()) return hyp.status();

  ClearMotState s;
  MotSummary out;
  for (int frame : FrameUnion(*gt, *hyp)) {
    UpdateFrame(ground_truth, RowsOf(*gt, frame), hypotheses, RowsOf(*hyp, frame),
                options.max_distance, &s);
    ++out.frames;
  }
  out.gt_boxes = static_cast<int>(ground_truth.size());
  out.hyp_boxes = static_cast<int>(hypotheses.size());
  out.gt_ids = static_cast<int>(s.tracked.size());
  out.matched = s.matched;
  out.false_positives = s.false_positives;
  out.misses = s.misses;
  out.id_switches = s.switches;
  TrackStatistics(s, &out);
  const double n_gt = out.gt_boxes;
  out.mota = 1.0 - Ratio(out.misses + out.false_positives + out.id_switches, n_gt);
  out.motp = Ratio(s.distance_sum, out.matched);
  out.recall = Ratio(out.matched, n_gt);
  out.precision = Ratio(out.matched, out.matched + out.false_positives);

  out.idtp = IdTruePositives(s);
  out.idfn = out.gt_boxes - out.idtp;
  out.idfp = out.hyp_boxes - out.idtp;
  out.idp = Ratio(out.idtp, out.idtp + out.idfp);
  out.idr = Ratio(out.idtp, out.idtp + out.idfn);
  out.idf1 = Ratio(2.0 * out.idtp, n_gt + out.hyp_boxes);

  StatusOr<DetectionScore> detection = EvaluateDetections(ground_truth, hypotheses, options);
  if (!detection.ok()) return detection.status();
  out.detection = *detection;
  return out;
}

std::string MotSummaryTable(const MotSummary& s) {
  auto ratio = [](double v) {
    if (std::isnan(v)) return std::string("-");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6f", v);
    return std::string(buf);
  };
  const std::vector<std::pair<const char*, std::string>> cells = {
      {"IDF1", ratio(s.idf1)},
      {"IDP", ratio(s.idp)},
      {"IDR", ratio(s.idr)},
      {"Rcll", ratio(s.recall)},
      {"Prcn", ratio(s.precision)},
      {"GT", std::to_string(s.gt_ids)},
      {"MT", std::to_string(s.mostly_tracked)},
      {"PT", std::to_string(s.partially_tracked)},
      {"ML", std::to_string(s.mostly_lost)},
      {"FP", std::to_string(s.false_positives)},
      {"FN", std::to_string(s.misses)},
      {"IDs", std::to_string(s.id_switches)},
      {"FM", std::to_string(s.fragmentations)},
      {"MOTA", ratio(s.mota)},
      {"MOTP", ratio(s.motp)},
      {"DetPr", ratio(s.detection.precision)},
      {"DetRc", ratio(s.detection.recall)},
      {"DetF1", ratio(s.detection.f_score)},
  };
  std::string header = "|", rule = "|", values = "|";
  for (const auto& [name, value] : cells) {
    const size_t width = std::max(std::string_view(name).size(), value.size());
    const std::string title(name);
    header += ' ' + title + std::string(width - title.size(), ' ') + " |";
    rule += std::string(width + 1, '-') + ":|";
    values += ' ' + std::string(width - value.size(), ' ') + value + " |";
  }
  return header + '\n' + rule + '\n' + values + '\n';
}

}  // namespace uavtb::perception

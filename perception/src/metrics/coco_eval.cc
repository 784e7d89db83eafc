#include "uavtb/perception/metrics/coco_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>

namespace uavtb::perception {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Ratio(double a, double b) { return b > 0 ? a / b : kNaN; }

double Iou(const CocoBox& a, const CocoBox& b) {
  const double iw = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x);
  const double ih = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
  if (iw <= 0 || ih <= 0) return 0;
  const double inter = iw * ih;
  return inter / (a.w * a.h + b.w * b.h - inter);
}

class Reader {
 public:
  explicit Reader(fs::path file) : file_(std::move(file)) {}
  Status status() const { return status_; }
  bool failed() const { return !status_.ok(); }
  void Fail(const std::string& path, const std::string& what) {
    if (!failed()) status_ = Status::Error(file_.string() + ": " + path + ": " + what);
  }
  std::optional<Json> Load() {
    std::ifstream in(file_, std::ios::binary);
    if (!in) {
      status_ = Status::Error(file_.string() + ": cannot read");
      return std::nullopt;
    }
    try {
      return Json::parse(in);
    } catch (const Json::exception& e) {
      status_ = Status::Error(file_.string() + ": not valid JSON (" + e.what() + ")");
      return std::nullopt;
    }
  }
  double Number(const Json& j, const std::string& path) {
    if (!j.is_number() || !std::isfinite(j.get<double>())) {
      Fail(path, "expected a finite number, got " + j.dump());
      return 0;
    }
    return j.get<double>();
  }
  // One annotation or detection.
  CocoBox Box(const Json& a, const std::string& path, bool detection) {
    CocoBox b;
    if (!a.is_object()) {
      Fail(path, "expected an object");
      return b;
    }
    for (const char* key : {"image_id", "category_id", "bbox"}) {
      if (!a.contains(key)) Fail(path, "key '" + std::string(key) + "' missing");
    }
    if (failed()) return b;
    b.image_id = static_cast<long>(Number(a["image_id"], path + ".image_id"));
    b.category_id = static_cast<int>(Number(a["category_id"], path + ".category_id"));
    const Json& bbox = a["bbox"];
    if (!bbox.is_array() || bbox.size() != 4) {
      Fail(path + ".bbox", "expected [x, y, w, h]");
      return b;
    }
    b.x = Number(bbox[0], path + ".bbox[0]");
    b.y = Number(bbox[1], path + ".bbox[1]");
    b.w = Number(bbox[2], path + ".bbox[2]");
    b.h = Number(bbox[3], path + ".bbox[3]");
    if (!failed() && (b.w < 0 || b.h < 0)) Fail(path + ".bbox", "negative width or height");
    if (detection && a.contains("score")) b.score = Number(a["score"], path + ".score");
    if (!detection) {
      b.ignore = a.value("iscrowd", 0) != 0 || a.value("difficult", 0) != 0;
    }
    return b;
  }

 private:
  fs::path file_;
  Status status_;
};

}  // namespace

CocoEvalResult EvaluateCocoBoxes(const std::vector<CocoBox>& gt, const std::vector<CocoBox>& pred,
                                 const std::vector<std::pair<int, std::string>>& categories,
                                 int images, double iou) {
  CocoEvalResult r;
  r.iou = iou;
  r.images = images;
  std::map<std::pair<long, int>, std::vector<int>> gt_of;  // (image, category) -> gt indices
  for (size_t i = 0; i < gt.size(); ++i)
    gt_of[{gt[i].image_id, gt[i].category_id}].push_back(static_cast<int>(i));
  std::vector<int> order(pred.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return pred[a].score > pred[b].score; });
  std::vector<bool> taken(gt.size(), false);
  // Per category, the ranked outcomes (1 TP, 0 FP; ignored matches dropped).
  std::map<int, std::vector<int>> ranked;
  for (int d : order) {
    const CocoBox& p = pred[d];
    // Boxes that are not ignored first; among them the highest IoU >= iou.
    int best = -1;
    for (const bool ignored_pass : {false, true}) {
      double best_iou = iou;
      for (int g : gt_of[{p.image_id, p.category_id}]) {
        if (taken[g] || gt[g].ignore != ignored_pass) continue;
        const double v = Iou(p, gt[g]);
        if (v >= best_iou) {
          best = g;
          best_iou = v;
        }
      }
      if (best >= 0) break;
    }
    if (best >= 0) taken[best] = true;
    if (best >= 0 && gt[best].ignore) continue;
    ranked[p.category_id].push_back(best >= 0 ? 1 : 0);
  }
  for (const auto& [id, name] : categories) {
    CocoCategoryScore c;
    c.category_id = id;
    c.name = name;
    for (const CocoBox& g : gt) {
      if (g.category_id == id && !g.ignore) ++c.gt_boxes;
    }
    const std::vector<int>& hits = ranked[id];
    c.detections = static_cast<int>(hits.size());
    // All-point interpolated AP: precision made non-increasing from the right.
    std::vector<double> precision, recall;
    int tp = 0;
    for (size_t k = 0; k < hits.size(); ++k) {
      tp += hits[k];
      precision.push_back(static_cast<double>(tp) / (k + 1));
      recall.push_back(c.gt_boxes > 0 ? static_cast<double>(tp) / c.gt_boxes : 0);
    }
    for (size_t k = precision.size(); k-- > 1;)
      precision[k - 1] = std::max(precision[k - 1], precision[k]);
    double ap = 0, last_recall = 0;
    for (size_t k = 0; k < hits.size(); ++k) {
      if (hits[k]) {
        ap += (recall[k] - last_recall) * precision[k];
        last_recall = recall[k];
      }
    }
    c.true_positives = tp;
    c.false_positives = c.detections - tp;
    c.false_negatives = c.gt_boxes - tp;
    c.ap = c.gt_boxes > 0 ? ap : kNaN;
    r.gt_boxes += c.gt_boxes;
    r.detections += c.detections;
    r.true_positives += c.true_positives;
    r.false_positives += c.false_positives;
    r.false_negatives += c.false_negatives;
    r.categories.push_back(c);
  }
  for (const CocoBox& g : gt) r.ignored_gt += g.ignore ? 1 : 0;
  r.precision = Ratio(r.true_positives, r.true_positives + r.false_positives);
  r.recall = Ratio(r.true_positives, r.true_positives + r.false_negatives);
  r.f_score =
      Ratio(2.0 * r.true_positives, 2.0 * r.true_positives + r.false_positives + r.false_negatives);
  double sum = 0;
  int n = 0;
  for (const auto& c : r.categories) {
    if (c.gt_boxes > 0) {
      sum += c.ap;
      ++n;
    }
  }
  r.map = n > 0 ? sum / n : kNaN;
  return r;
}

StatusOr<CocoEvalResult> EvaluateCoco(const fs::path& gt_path, const fs::path& pred_path,
                                      double iou) {
  Reader gr(gt_path);
  const std::optional<Json> g = gr.Load();
  if (!g) return gr.status();
  for (const char* key : {"images", "annotations", "categories"}) {
    if (!g->contains(key) || !(*g)[key].is_array()) gr.Fail(key, "expected a list");
  }
  if (gr.failed()) return gr.status();
  std::set<long> image_ids;
  for (size_t i = 0; i < (*g)["images"].size(); ++i) {
    const Json& im = (*g)["images"][i];
    if (!im.is_object() || !im.contains("id"))
      gr.Fail("images[" + std::to_string(i) + "]", "key 'id' missing");
    if (gr.failed()) return gr.status();
    image_ids.insert(
        static_cast<long>(gr.Number(im["id"], "images[" + std::to_string(i) + "].id")));
  }
  std::vector<std::pair<int, std::string>> categories;
  std::set<int> category_ids;
  for (size_t i = 0; i < (*g)["categories"].size(); ++i) {
    const Json& c = (*g)["categories"][i];
    const std::string path = "categories[" + std::to_string(i) + "]";
    if (!c.is_object() || !c.contains("id")) gr.Fail(path, "key 'id' missing");
    if (gr.failed()) return gr.status();
    const int id = static_cast<int>(gr.Number(c["id"], path + ".id"));
    categories.push_back({id, c.value("name", std::to_string(id))});
    category_ids.insert(id);
  }
  std::vector<CocoBox> gt, pred;
  for (size_t i = 0; i < (*g)["annotations"].size() && !gr.failed(); ++i) {
    const std::string path = "annotations[" + std::to_string(i) + "]";
    gt.push_back(gr.Box((*g)["annotations"][i], path, false));
    if (!gr.failed() && !image_ids.count(gt.back().image_id))
      gr.Fail(path + ".image_id", "no such image");
    if (!gr.failed() && !category_ids.count(gt.back().category_id)) {
      gr.Fail(path + ".category_id", "no such category");
    }
  }
  if (gr.failed()) return gr.status();

  Reader pr(pred_path);
  const std::optional<Json> p = pr.Load();
  if (!p) return pr.status();
  const Json* list = &*p;
  std::string prefix;
  if (p->is_object()) {
    if (!p->contains("annotations") || !(*p)["annotations"].is_array()) {
      pr.Fail("annotations", "expected a results list or a COCO file with annotations");
      return pr.status();
    }
    list = &(*p)["annotations"];
    prefix = "annotations";
  } else if (!p->is_array()) {
    pr.Fail("(top)", "expected a results list or a COCO file with annotations");
    return pr.status();
  }
  for (size_t i = 0; i < list->size() && !pr.failed(); ++i) {
    const std::string path = prefix + "[" + std::to_string(i) + "]";
    pred.push_back(pr.Box((*list)[i], path, true));
    if (!pr.failed() && !image_ids.count(pred.back().image_id)) {
      pr.Fail(path + ".image_id",
              "no image " + std::to_string(pred.back().image_id) + " in " + gt_path.string());
    }
    if (!pr.failed() && !category_ids.count(pred.back().category_id)) {
      pr.Fail(path + ".category_id",
              "no category " + std::to_string(pred.back().category_id) + " in " + gt_path.string());
    }
  }
  if (pr.failed()) return pr.status();
  return EvaluateCocoBoxes(gt, pred, categories, static_cast<int>(image_ids.size()), iou);
}

std::string CocoEvalTable(const CocoEvalResult& r) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "images %d, ground truth %d (+%d ignored), detections %d, IoU >= %.2f\n"
                "%-16s %6s %6s %6s %6s %9s %9s %9s %9s\n",
                r.images, r.gt_boxes, r.ignored_gt, r.detections, r.iou, "category", "GT", "TP",
                "FP", "FN", "Precision", "Recall", "F-score", "AP");
  out += buf;
  auto row = [&](const std::string& name, int gt, int tp, int fp, int fn, double ap) {
    std::snprintf(buf, sizeof buf, "%-16s %6d %6d %6d %6d %9.4f %9.4f %9.4f %9.4f\n", name.c_str(),
                  gt, tp, fp, fn, Ratio(tp, tp + fp), Ratio(tp, tp + fn),
                  Ratio(2.0 * tp, 2.0 * tp + fp + fn), ap);
    out += buf;
  };
  for (const auto& c : r.categories) {
    row(c.name, c.gt_boxes, c.true_positives, c.false_positives, c.false_negatives, c.ap);
  }
  row("all", r.gt_boxes, r.true_positives, r.false_positives, r.false_negatives, r.map);
  return out;
}

}  // namespace uavtb::perception

// Detection metrics of COCO files (`uavtb eval --format coco`, docs/eval.md):
// precision, recall and F-score at one IoU threshold (the UAV-to-UAV
// detection paper's metric, IoU >= 0.5) and average precision at that
// threshold.
//
// Matching follows the COCO evaluation (pycocotools COCOeval.evaluateImg):
// per image and category, detections in decreasing score (file order breaks
// ties) each take the still unmatched ground-truth box of highest IoU >= the
// threshold, preferring boxes that are not ignored; a ground-truth box is
// ignored when it is `iscrowd` or flagged `difficult` (uavtb datagen's flag).
// A detection matched to an ignored box counts neither way; an unmatched
// detection is a false positive, an unmatched box that is not ignored a false
// negative. IoU is that of continuous boxes [x, y, w, h] (area w h).
// AP is the area under the precision-recall curve of the ranked detections
// with precision made monotone (PASCAL VOC 2010 all-point interpolation),
// per category; mAP is its mean over the categories with ground truth.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "uavtb/core/status.h"

namespace uavtb::perception {

struct CocoBox {
  long image_id = 0;
  int category_id = 0;
  double x = 0, y = 0, w = 0, h = 0;
  double score = 1;     // detections; 1 for ground truth
  bool ignore = false;  // ground truth: iscrowd or difficult
};

struct CocoCategoryScore {
  int category_id = 0;
  std::string name;
  int gt_boxes = 0;  // not ignored
  int detections = 0;
  int true_positives = 0, false_positives = 0, false_negatives = 0;
  double ap = 0;  // NaN without ground truth
};

struct CocoEvalResult {
  double iou = 0.5;
  int images = 0;
  int gt_boxes = 0, ignored_gt = 0, detections = 0;
  int true_positives = 0, false_positives = 0, false_negatives = 0;
  // TP / (TP + FP), TP / (TP + FN), 2 TP / (2 TP + FP + FN); NaN when the
  // denominator is 0.
  double precision = 0, recall = 0, f_score = 0;
  double map = 0;  // mean AP over the categories with ground truth
  std::vector<CocoCategoryScore> categories;
};

// `gt` holds images, annotations and categories; `pred` is a COCO results
// array ([{image_id, category_id, bbox, score}, ...]) or a COCO file whose
// annotations are the detections (score 1 unless given). A detection of an
// image or category the ground truth does not have is an error; so is a
// malformed file (the message names the file and the JSON path).
StatusOr<CocoEvalResult> EvaluateCoco(const std::filesystem::path& gt,
                                      const std::filesystem::path& pred, double iou = 0.5);
// The same on boxes already read; `names` labels the categories.
CocoEvalResult EvaluateCocoBoxes(const std::vector<CocoBox>& gt, const std::vector<CocoBox>& pred,
                                 const std::vector<std::pair<int, std::string>>& categories,
                                 int images, double iou);

// A plain-text table of the result.
std::string CocoEvalTable(const CocoEvalResult& r);

}  // namespace uavtb::perception

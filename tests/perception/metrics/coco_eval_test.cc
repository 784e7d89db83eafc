// COCO detection metrics: a hand-worked example (matching order, ignored
// boxes, all-point AP), file reading and its errors.
#include "uavtb/perception/metrics/coco_eval.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace uavtb::perception {
namespace {

namespace fs = std::filesystem;

CocoBox Box(long image, double x, double y, double w, double h, double score = 1,
            bool ignore = false) {
  return {image, 1, x, y, w, h, score, ignore};
}

// Image 1: A (0,0) and B (20,0); image 2: C (0,0) difficult, D (50,50).
// Detections by score: d4 on C (ignored), d1 on A (TP), d2 shifted onto A
// once A is taken (FP), d3 on B (TP), d5 on nothing (FP); D is missed.
TEST(CocoEval, HandWorkedExample) {
  const std::vector<CocoBox> gt = {Box(1, 0, 0, 10, 10), Box(1, 20, 0, 10, 10),
                                   Box(2, 0, 0, 10, 10, 1, true), Box(2, 50, 50, 10, 10)};
  const std::vector<CocoBox> pred = {Box(1, 0, 0, 10, 10, 0.9), Box(1, 1, 0, 10, 10, 0.8),
                                     Box(1, 20, 0, 10, 10, 0.7), Box(2, 0, 0, 10, 10, 0.95),
                                     Box(2, 100, 100, 5, 5, 0.6)};
  const CocoEvalResult r = EvaluateCocoBoxes(gt, pred, {{1, "uav"}}, 2, 0.5);
  EXPECT_EQ(r.gt_boxes, 3);
  EXPECT_EQ(r.ignored_gt, 1);
  EXPECT_EQ(r.detections, 4);  // the one on the ignored box counts neither way
  EXPECT_EQ(r.true_positives, 2);
  EXPECT_EQ(r.false_positives, 2);
  EXPECT_EQ(r.false_negatives, 1);
  EXPECT_DOUBLE_EQ(r.precision, 0.5);
  EXPECT_DOUBLE_EQ(r.recall, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(r.f_score, 4.0 / 7.0);
  // Ranked TP FP TP FP over 3 boxes: precision 1, 1/2, 2/3, 1/2 made
  // monotone 1, 2/3, 2/3, 1/2; AP = 1/3 * 1 + 1/3 * 2/3 = 5/9.
  EXPECT_NEAR(r.map, 5.0 / 9.0, 1e-12);
  ASSERT_EQ(r.categories.size(), 1u);
  EXPECT_NEAR(r.categories[0].ap, 5.0 / 9.0, 1e-12);
}

TEST(CocoEval, ABoxThatIsNotIgnoredWinsAndTheThresholdHolds) {
  // The detection covers an ignored box exactly and a real one at IoU 0.6.
  const std::vector<CocoBox> gt = {Box(1, 0, 0, 10, 10, 1, true), Box(1, 0, 0, 10, 6)};
  const CocoEvalResult r = EvaluateCocoBoxes(gt, {Box(1, 0, 0, 10, 10, 0.5)}, {{1, "uav"}}, 1, 0.5);
  EXPECT_EQ(r.true_positives, 1);
  EXPECT_EQ(r.false_negatives, 0);
  // At IoU 0.7 the real box is out of reach: the ignored one takes it.
  const CocoEvalResult strict =
      EvaluateCocoBoxes(gt, {Box(1, 0, 0, 10, 10, 0.5)}, {{1, "uav"}}, 1, 0.7);
  EXPECT_EQ(strict.true_positives, 0);
  EXPECT_EQ(strict.false_positives, 0);
  EXPECT_EQ(strict.false_negatives, 1);
  EXPECT_DOUBLE_EQ(strict.map, 0.0);
  // No detections at all: precision undefined, recall 0.
  const CocoEvalResult none = EvaluateCocoBoxes(gt, {}, {{1, "uav"}}, 1, 0.5);
  EXPECT_TRUE(std::isnan(none.precision));
  EXPECT_DOUBLE_EQ(none.recall, 0.0);
}

class CocoFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("uavtb_coco_eval_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    Write("gt.json", R"({"images": [{"id": 1}, {"id": 2}], "categories": [{"id": 1, "name": "uav"}],
      "annotations": [{"id": 1, "image_id": 1, "category_id": 1, "bbox": [0, 0, 10, 10]},
                      {"id": 2, "image_id": 2, "category_id": 1, "bbox": [5, 5, 4, 4], "difficult": 1}]})");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(CocoFileTest, ResultsListAndCocoFileBothRead) {
  auto list = EvaluateCoco(
      dir_ / "gt.json",
      Write("r.json",
            R"([{"image_id": 1, "category_id": 1, "bbox": [0, 0, 10, 9], "score": 0.4}])"));
  ASSERT_TRUE(list.ok()) << list.status().message();
  EXPECT_EQ(list->true_positives, 1);
  EXPECT_EQ(list->ignored_gt, 1);
  EXPECT_DOUBLE_EQ(list->map, 1.0);
  auto self = EvaluateCoco(dir_ / "gt.json", dir_ / "gt.json");
  ASSERT_TRUE(self.ok()) << self.status().message();
  EXPECT_DOUBLE_EQ(self->precision, 1.0);
  EXPECT_DOUBLE_EQ(self->recall, 1.0);
  EXPECT_NE(CocoEvalTable(self.value()).find("uav"), std::string::npos);
}

TEST_F(CocoFileTest, ErrorsNameTheFileAndThePath) {
  auto missing =
      EvaluateCoco(dir_ / "gt.json", Write("a.json", R"([{"image_id": 1, "category_id": 1}])"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("a.json: [0]: key 'bbox' missing"), std::string::npos)
      << missing.status().message();
  auto image =
      EvaluateCoco(dir_ / "gt.json",
                   Write("b.json", R"([{"image_id": 7, "category_id": 1, "bbox": [0, 0, 1, 1]}])"));
  ASSERT_FALSE(image.ok());
  EXPECT_NE(image.status().message().find("b.json: [0].image_id: no image 7"), std::string::npos)
      << image.status().message();
  auto bad = EvaluateCoco(dir_ / "gt.json", Write("c.json", "{not json"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("c.json: not valid JSON"), std::string::npos);
  auto box = EvaluateCoco(
      dir_ / "gt.json",
      Write("d.json", R"([{"image_id": 1, "category_id": 1, "bbox": [0, 0, -1, 1]}])"));
  ASSERT_FALSE(box.ok());
  EXPECT_NE(box.status().message().find("d.json: [0].bbox: negative width"), std::string::npos);
}

}  // namespace
}  // namespace uavtb::perception

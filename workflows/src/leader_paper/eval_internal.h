// Shared by leader_eval*.cc: the tests and their levels, the queries, the
// context one query is evaluated in, and the tables written from the results.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "leader_paper_internal.h"
#include "uavtb/perception/identify/feature_identifier.h"
#include "uavtb/perception/identify/fused_identification.h"
#include "uavtb/perception/identify/moment_identifier.h"
#include "uavtb/perception/pose/silhouette_match.h"
#include "uavtb/workflows/leader_paper.h"

namespace uavtb::workflows::leader_eval {

// The paper's tests, in the tables' column order (LeaderTestNames()).
enum Test { kScale, kGaussian, kPoisson, kSpeckle, kBlur, kOcclusion, kTestCount };

// One setting of a test: scale factor; noise variance; (LEN, THETA) of the
// blur; occluded fraction. Poisson noise has one, empty, setting.
struct Level {
  double a = 0, b = 0;
};
// Test 1 scale 0.1, 0.2, ..., 1.5; Test 2 variance 0.01, 0.02, ..., 0.20
// (Gaussian, speckle), Poisson; Test 3 LEN 1, 3, ..., 21 x THETA 1, 6, ...,
// 21; Test 4 occlusion 5, 10, ..., 50 %.
std::vector<Level> Levels(int test);
std::string LevelText(int test, const Level& level);

enum Set { kIdentification = 0, kPose = 1 };

// One distorted image to classify: a database view, a test and its level.
struct Query {
  int set = kIdentification;
  int test = kScale;
  int index = 0;  // within (set, test)
  int view = 0;   // into the set's DbLabels::views
  Level level;
};

// The record one query yields, kRecordWidth numbers:
//   identification  HM, CRM, ZM, SIFT, ASIFT correct (1 / 0; NaN: not run),
//                   then the classes found by ZM and SIFT (-1: none), the
//                   fused method (ZM + SIFT, fused_identification.h) correct
//                   and its class, and the confidences its rule read: ZM's
//                   margin, SIFT's margin and SIFT's kept matches;
//   pose            HM, CRM, ZM, ZM on the DM642 kernels exact (all three
//                   angles the true grid values; NaN: not run), the same
//                   four within one grid step in every angle, ZM's scale
//                   estimate m00(table) / m00(image), the fused pose (ZM or
//                   the visible-part match, silhouette_match.h) exact and
//                   within one step, the visible-part match's IoU and cut
//                   side (CutSide), and the IoU of ZM's entry seen whole.
inline constexpr int kRecordWidth = 14;
inline constexpr int kPoseMethods = 4;  // HM, CRM, ZM, ZM (DM642)
inline constexpr int kPoseStep = 4;     // first "within one step" field
inline constexpr int kPoseScale = 8;    // ZM's scale estimate
inline constexpr int kPoseFused = 9, kPoseFusedStep = 10, kPoseFusedIou = 11, kPoseFusedSide = 12,
                     kPoseMomentIou = 13;
inline constexpr const char* kDm642Method = "ZM (DM642)";
inline constexpr const char* kFusedPoseMethod = "ZM + visible part";
inline constexpr int kIdentMethods = 5;
inline constexpr const char* kIdentMethodNames[kIdentMethods] = {"HM", "CRM", "ZM", "SIFT",
                                                                 "ASIFT"};
inline constexpr int kIdentZmClass = 5, kIdentSiftClass = 6, kIdentFused = 7,
                     kIdentFusedClass = 8, kIdentMomentMargin = 9, kIdentFeatureMargin = 10,
                     kIdentFeatureMatches = 11;
inline constexpr int kIdentFields = 12;
inline constexpr const char* kFusedIdentMethod = "ZM + SIFT";

// The databases and identifiers a query is evaluated against, built once
// before any child process starts.
class EvalContext {
 public:
  static StatusOr<std::unique_ptr<EvalContext>> Load(const LeaderEvalOptions& options);
  bool dm642() const { return dm642_table_ != nullptr; }
  // The record of one query; errors (an unreadable image) are internal.
  StatusOr<std::vector<double>> Evaluate(const Query& q) const;

  const leader_internal::DbLabels& labels(int set) const {
    return set == kPose ? pose_labels_ : ident_labels_;
  }
  bool identification() const { return identification_; }
  bool features() const { return features_; }
  int feature_count(int kind) const { return feature_counts_[kind]; }  // over the database
  int asift_images() const { return asift_images_; }
  const perception::FusedIdentificationOptions& fusion() const { return fusion_; }

 private:
  EvalContext() = default;
  Status LoadIdentification(const LeaderEvalOptions& o);
  Status LoadPose(const LeaderEvalOptions& o);
  Status LoadViewMasks(bool dm642);
  cv::Mat Distort(const Query& q, const cv::Mat& image, const cv::Mat& segmentation) const;
  std::vector<double> Identify(const Query& q, const cv::Mat& image) const;
  std::vector<double> Pose(const Query& q, const cv::Mat& image) const;

  std::uint64_t seed_ = 1;
  double range_prior_ = 1.0;
  bool identification_ = false, features_ = false;
  int asift_images_ = 0;
  std::filesystem::path ident_dir_, pose_dir_;
  leader_internal::DbLabels ident_labels_, pose_labels_;
  std::vector<std::unique_ptr<perception::MomentIdentifier>> moment_ids_;
  std::vector<std::unique_ptr<perception::FeatureIdentifier>> feature_ids_;
  int feature_counts_[2] = {0, 0};
  std::vector<std::unique_ptr<perception::PoseTable>> tables_;
  // The Zernike table on the DM642 kernels (LeaderEvalOptions::dm642; null
  // otherwise): rebuilt from the database's images on the kernel's 64 x 64
  // layout, looked up in fixed point (dm642/leader_kernels.h).
  std::shared_ptr<const perception::PoseTable> dm642_table_;
  // The pose database's views as masks, in the tables' order, for the fused
  // pose's visible-part match.
  std::unique_ptr<perception::SilhouetteMatcher> silhouettes_;
  perception::FusedIdentificationOptions fusion_;
};

// Writes the tables, charts, per-level and per-query files and eval.json;
// fills result->identification, ->pose and ->files.
Status WriteEvalOutputs(const LeaderEvalOptions& options, const EvalContext& context,
                        const std::vector<Query>& queries,
                        const std::vector<std::vector<double>>& records, LeaderEvalResult* result);

// A grouped bar chart of a table: ours as bars, the paper's values as marks.
struct ChartBar {
  std::string method;
  std::vector<double> ours;                      // per column, percent
  std::vector<std::pair<double, double>> paper;  // per column: [lo, hi] percent, NaN: none
};
Status WriteBarChart(const std::string& title, const std::vector<std::string>& columns,
                     const std::vector<ChartBar>& bars, const std::filesystem::path& path);

}  // namespace uavtb::workflows::leader_eval

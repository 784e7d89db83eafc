// One query of eval-leader: a database image, distorted by one test's
// injector, binarised, then identified (Database-3) or looked up in the pose
// table (Database-1 / -2).
#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "eval_internal.h"
#include "uavtb/core/rng.h"
#include "uavtb/perception/dm642/leader_kernels.h"
#include "uavtb/perception/dm642/zernike.h"
#include "uavtb/render/inject/motion_blur.h"
#include "uavtb/render/inject/noise.h"
#include "uavtb/render/inject/occlusion.h"

namespace uavtb::workflows::leader_eval {
namespace {

namespace fs = std::filesystem;
using namespace leader_internal;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kObjectLabel = 1;

bool SameAngle(double a, double b, double tolerance) { return std::abs(a - b) <= tolerance; }

bool SamePose(const perception::PoseAngles& a, const perception::PoseAngles& b, double tolerance) {
  return SameAngle(a.pitch_deg, b.pitch_deg, tolerance) &&
         SameAngle(a.yaw_deg, b.yaw_deg, tolerance) && SameAngle(a.roll_deg, b.roll_deg, tolerance);
}

std::unique_ptr<render::Injector> TestInjector(const Query& q) {
  switch (q.test) {
    case kGaussian:
      return render::CreateGaussianNoise({0.0, q.level.a});
    case kPoisson:
      return render::CreatePoissonNoise({});
    case kSpeckle:
      return render::CreateSpeckleNoise({q.level.a});
    case kBlur:
      return render::CreateMotionBlur({static_cast<int>(q.level.a), q.level.b});
    default:
      return render::CreateOcclusion({q.level.a, q.level.a, "object", 0});
  }
}

// What the occlusion injector reads: the object's pixels (label 1) and its
// label, from the segmentation mask leader-db wrote.
render::GroundTruth TruthFromMask(const cv::Mat& segmentation) {
  render::GroundTruth truth;
  segmentation.convertTo(truth.object_id, CV_16U, 1.0 / 255.0);
  render::ObjectLabel label;
  label.label_id = kObjectLabel;
  label.name = "object";
  label.visible_px = cv::countNonZero(segmentation);
  label.in_view = label.visible_px > 0;
  label.box = cv::boundingRect(segmentation);
  truth.labels = {label};
  return truth;
}

}  // namespace

StatusOr<std::unique_ptr<EvalContext>> EvalContext::Load(const LeaderEvalOptions& o) {
  std::unique_ptr<EvalContext> c(new EvalContext);
  c->seed_ = o.seed;
  c->range_prior_ = o.range_prior;
  c->identification_ = o.identification;
  c->features_ = o.identification && o.features;
  c->asift_images_ = o.asift_images < 0 ? o.images : o.asift_images;
  if (Status st = c->LoadPose(o); !st.ok()) return st;
  if (c->identification_) {
    if (Status st = c->LoadIdentification(o); !st.ok()) return st;
  }
  return c;
}

Status EvalContext::LoadPose(const LeaderEvalOptions& o) {
  pose_dir_ = DbFolder(o.data_dir, o.db);
  auto read = ReadLabels(pose_dir_ / kLabelsFile);
  if (!read.ok()) return read.status();
  pose_labels_ = std::move(read).value();
  if (pose_labels_.database != o.db || pose_labels_.grid.count < 1) {
    return Status::Error((pose_dir_ / kLabelsFile).string() + " is not Database-" +
                         std::to_string(o.db) + "'s");
  }
  for (const KindInfo& k : kKinds) {
    auto table = perception::LoadPoseTable(pose_dir_ / k.file);
    if (!table.ok()) return table.status();
    const auto& entries = table.value()->entries();
    bool match = entries.size() == pose_labels_.views.size();
    for (size_t i = 0; match && i < entries.size(); ++i) {
      match = entries[i].object_index == pose_labels_.views[i].object &&
              SamePose(entries[i].angles, pose_labels_.views[i].angles, 0.0);
    }
    if (!match) {
      return Status::Error((pose_dir_ / k.file).string() + " does not match " + kLabelsFile +
                           " beside it: render the database again with uavtb leader-db");
    }
    tables_.push_back(std::move(table).value());
  }
  return LoadViewMasks(o.dm642);
}

// One pass over the views' images, each binarised as the tables' were: the
// masks of the fused pose's visible-part match and, with `dm642`, the ZM
// table again, measured by the DM642 kernels themselves (as a table built
// on the board).
Status EvalContext::LoadViewMasks(bool dm642) {
  auto matcher = perception::SilhouetteMatcher::Create({});
  if (!matcher.ok()) return Status::Internal(matcher.status().message());
  silhouettes_ = std::move(matcher).value();
  std::unique_ptr<perception::PoseTable> fixed;
  if (dm642) {
    perception::PoseTableOptions options = tables_.back()->options();
    options.signature.vector.zernike.grid_size = DM642_ZERNIKE_GRID;
    auto table = perception::CreateEmptyDm642PoseTable(options);
    if (!table.ok()) return Status::Internal(table.status().message());
    fixed = std::move(table).value();
  }
  for (const ViewLabel& v : pose_labels_.views) {
    const fs::path file = pose_dir_ / v.image;
    const cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);
    if (image.empty()) return Status::Error(file.string() + ": cannot read");
    const cv::Mat fg = ForegroundMask(image);
    Status st = silhouettes_->Add(v.object, v.angles, fg);
    if (st.ok() && fixed) st = fixed->Add(v.object, v.angles, fg);
    if (!st.ok()) return Status::Error(file.string() + ": " + st.message());
  }
  if (fixed) dm642_table_ = std::move(fixed);
  return Status::Ok();
}

Status EvalContext::LoadIdentification(const LeaderEvalOptions& o) {
  ident_dir_ = DbFolder(o.data_dir, 3);
  auto read = ReadLabels(ident_dir_ / kLabelsFile);
  if (!read.ok()) return read.status();
  ident_labels_ = std::move(read).value();
  if (ident_labels_.database != 3 || ident_labels_.classes.size() < 2) {
    return Status::Error((ident_dir_ / kLabelsFile).string() +
                         " is not a Database-3 of two or more classes");
  }
  for (const KindInfo& k : kKinds) {
    perception::MomentIdentifierOptions mo;
    mo.signature.kind = k.kind;
    auto id = perception::CreateMomentIdentifier(mo);
    if (!id.ok()) return Status::Internal(id.status().message());
    moment_ids_.push_back(std::move(id).value());
  }
  if (features_) {
    for (auto kind : {perception::FeatureKind::kSift, perception::FeatureKind::kAsift}) {
      if (kind == perception::FeatureKind::kAsift && asift_images_ == 0) break;
      perception::FeatureIdentifierOptions fo;
      fo.kind = kind;
      auto id = perception::CreateFeatureIdentifier(fo);
      if (!id.ok()) return Status::Internal(id.status().message());
      feature_ids_.push_back(std::move(id).value());
    }
  }
  for (const ViewLabel& v : ident_labels_.views) {
    const cv::Mat image = cv::imread((ident_dir_ / v.image).string(), cv::IMREAD_COLOR);
    if (image.empty()) return Status::Error((ident_dir_ / v.image).string() + ": cannot read");
    const cv::Mat fg = ForegroundMask(image);
    for (auto& id : moment_ids_) {
      if (Status st = id->Add(v.object, v.view, fg); !st.ok()) {
        return Status::Error((ident_dir_ / v.image).string() + ": " + st.message());
      }
    }
    const cv::Mat view = FeatureView(image, fg);
    for (size_t k = 0; k < feature_ids_.size(); ++k) {
      if (Status st = feature_ids_[k]->Add(v.object, view); !st.ok()) {
        return Status::Error((ident_dir_ / v.image).string() + ": " + st.message());
      }
      feature_counts_[k] += feature_ids_[k]->FeatureCount(feature_ids_[k]->size() - 1);
    }
  }
  return Status::Ok();
}

cv::Mat EvalContext::Distort(const Query& q, const cv::Mat& image,
                             const cv::Mat& segmentation) const {
  if (q.test == kScale) {
    // MATLAB's imresize, which the paper's tests used, smooths when it
    // shrinks: area averaging below 1, bicubic above.
    cv::Mat out;
    cv::resize(image, out, cv::Size(), q.level.a, q.level.a,
               q.level.a < 1 ? cv::INTER_AREA : cv::INTER_CUBIC);
    return out;
  }
  const std::unique_ptr<render::Injector> injector = TestInjector(q);
  render::Frame frame;
  frame.camera = "world/db";
  frame.image = image.clone();
  render::GroundTruth truth;
  if (q.test == kOcclusion) truth = TruthFromMask(segmentation);
  // Each query has its own stream, so a result does not depend on which
  // process evaluates it or in what order.
  Rng rng(seed_, "inject." + injector->name(),
          "db" + std::to_string(labels(q.set).database) + "/" + LeaderTestNames()[q.test] + "/" +
              std::to_string(q.index));
  render::InjectContext ctx{rng, &truth};
  injector->Apply(frame, ctx);
  return frame.image;
}

std::vector<double> EvalContext::Identify(const Query& q, const cv::Mat& image) const {
  const int truth = ident_labels_.views[q.view].object;
  const cv::Mat fg = ForegroundMask(image);
  std::vector<double> r(kRecordWidth, kNaN);
  int zm_class = -1, sift_class = -1;
  std::vector<perception::MomentMatch> zm_ranked;
  for (size_t k = 0; k < moment_ids_.size(); ++k) {
    const perception::MomentMatch m = moment_ids_[k]->Identify(fg);
    r[k] = m.object_index == truth ? 1 : 0;
    if (k == 2) {
      zm_class = m.object_index;
      zm_ranked = moment_ids_[k]->Rank(fg);
    }
  }
  r[kIdentZmClass] = zm_class;
  if (!feature_ids_.empty()) {
    const cv::Mat view = FeatureView(image, fg);
    perception::FeatureMatch sift;
    for (size_t k = 0; k < feature_ids_.size(); ++k) {
      if (k == 1 && q.index >= asift_images_) continue;
      const perception::FeatureMatch m = feature_ids_[k]->Identify(view);
      r[3 + k] = m.object_index == truth ? 1 : 0;
      if (k == 0) sift = m;
    }
    sift_class = sift.object_index;
    const perception::FusedIdentification f =
        perception::FuseIdentification(zm_ranked, sift, fusion_);
    r[kIdentFused] = f.object_index == truth ? 1 : 0;
    r[kIdentFusedClass] = f.object_index;
    r[kIdentMomentMargin] = f.moment_margin;
    r[kIdentFeatureMargin] = f.feature_margin;
    r[kIdentFeatureMatches] = f.feature_matches;
  }
  r[kIdentSiftClass] = sift_class;
  return r;
}

std::vector<double> EvalContext::Pose(const Query& q, const cv::Mat& image) const {
  const ViewLabel& v = pose_labels_.views[q.view];
  const cv::Mat fg = ForegroundMask(image);
  const double step = pose_labels_.grid.step_deg;
  std::vector<double> r(kRecordWidth, kNaN);
  const auto score = [&](const perception::PoseTable& table, int field) {
    const perception::PoseEstimate e = table.Lookup(fg, v.object);
    r[field] = e.found && SamePose(e.angles, v.angles, 1e-6) ? 1 : 0;
    r[kPoseStep + field] = e.found && SamePose(e.angles, v.angles, step + 1e-6) ? 1 : 0;
    return e;
  };
  perception::PoseEstimate zm;
  for (size_t k = 0; k < tables_.size(); ++k) {
    const perception::PoseEstimate e = score(*tables_[k], static_cast<int>(k));
    if (k == 2) {
      r[kPoseScale] = e.found ? e.scale : kNaN;
      zm = e;
    }
  }
  if (dm642_table_) score(*dm642_table_, kPoseMethods - 1);
  // The fused pose: ZM's entry, seen whole at ZM's own scale estimate, or
  // the best visible-part match at the range prior, whichever explains the
  // mask better. The prior is the tables' reference range for every query
  // (what a tracker that held the range through an occlusion supplies): the
  // queries' true range except in Test 1, where it is wrong by the factor.
  const perception::SilhouetteMatch part = silhouettes_->Match(fg, v.object, 1.0 / range_prior_);
  const double whole =
      zm.found ? silhouettes_->ScoreWhole(zm.entry, fg, 1.0 / std::sqrt(zm.scale)) : 0;
  r[kPoseFusedIou] = part.found ? part.iou : kNaN;
  r[kPoseFusedSide] = part.found ? static_cast<double>(part.side) : kNaN;
  r[kPoseMomentIou] = zm.found ? whole : kNaN;
  const bool use_part = part.found && (!zm.found || part.iou > whole);
  const bool found = use_part || zm.found;
  const perception::PoseAngles angles = use_part ? part.angles : zm.angles;
  r[kPoseFused] = found && SamePose(angles, v.angles, 1e-6) ? 1 : 0;
  r[kPoseFusedStep] = found && SamePose(angles, v.angles, step + 1e-6) ? 1 : 0;
  return r;
}

StatusOr<std::vector<double>> EvalContext::Evaluate(const Query& q) const {
  const DbLabels& l = labels(q.set);
  const fs::path& dir = q.set == kPose ? pose_dir_ : ident_dir_;
  const ViewLabel& v = l.views.at(q.view);
  const cv::Mat image = cv::imread((dir / v.image).string(), cv::IMREAD_COLOR);
  if (image.empty()) return Status::Internal((dir / v.image).string() + ": cannot read");
  cv::Mat segmentation;
  if (q.test == kOcclusion) {
    segmentation = cv::imread((dir / v.mask).string(), cv::IMREAD_GRAYSCALE);
    if (segmentation.size() != image.size()) {
      return Status::Internal((dir / v.mask).string() + ": cannot read, or not the image's size");
    }
  }
  const cv::Mat distorted = Distort(q, image, segmentation);
  return q.set == kPose ? Pose(q, distorted) : Identify(q, distorted);
}

}  // namespace uavtb::workflows::leader_eval

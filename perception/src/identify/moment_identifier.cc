// Linear nearest-neighbour search: the paper's databases hold at most a few
// thousand entries of 7..36 values, which a scan covers in microseconds.
#include "uavtb/perception/identify/moment_identifier.h"

#include <algorithm>
#include <string>
#include <utility>

namespace uavtb::perception {
namespace {

class LinearMomentIdentifier final : public MomentIdentifier {
 public:
  explicit LinearMomentIdentifier(MomentSignature signature) : signature_(std::move(signature)) {}

  Status Add(int object_index, int view, const cv::Mat& mask) override {
    if (object_index < 0) {
      return Status::Error("moment_identifier: object_index must be >= 0, got " +
                           std::to_string(object_index));
    }
    if (!MaskHasExtent(ComputeMoments(mask))) {
      return Status::Error("moment_identifier: the mask of object " + std::to_string(object_index) +
                           " view " + std::to_string(view) +
                           " has no foreground extent (empty, one pixel, or not CV_8UC1)");
    }
    entries_.push_back({object_index, view, signature_.Compute(mask)});
    return Status::Ok();
  }

  MomentMatch Identify(const cv::Mat& mask) const override {
    MomentMatch best;
    if (entries_.empty() || !MaskHasExtent(ComputeMoments(mask))) return best;
    const std::vector<double> query = signature_.Compute(mask);
    for (size_t i = 0; i < entries_.size(); ++i) {
      const double d = SignatureDistance(query, entries_[i].signature);
      if (d < best.distance) {
        best = {entries_[i].object_index, entries_[i].view, i, d};
      }
    }
    return best;
  }

  std::vector<MomentMatch> Rank(const cv::Mat& mask) const override {
    std::vector<MomentMatch> best;  // per object, in the order objects first appear
    if (entries_.empty() || !MaskHasExtent(ComputeMoments(mask))) return best;
    const std::vector<double> query = signature_.Compute(mask);
    for (size_t i = 0; i < entries_.size(); ++i) {
      const double d = SignatureDistance(query, entries_[i].signature);
      const int object = entries_[i].object_index;
      auto it = std::find_if(best.begin(), best.end(),
                             [&](const MomentMatch& m) { return m.object_index == object; });
      if (it == best.end()) {
        best.push_back({object, entries_[i].view, i, d});
      } else if (d < it->distance) {
        *it = {object, entries_[i].view, i, d};
      }
    }
    std::stable_sort(best.begin(), best.end(), [](const MomentMatch& a, const MomentMatch& b) {
      return a.distance < b.distance || (a.distance == b.distance && a.entry < b.entry);
    });
    return best;
  }

  const std::vector<MomentEntry>& entries() const override { return entries_; }
  const MomentSignature& signature() const override { return signature_; }

 private:
  MomentSignature signature_;
  std::vector<MomentEntry> entries_;
};

}  // namespace

StatusOr<std::unique_ptr<MomentIdentifier>> CreateMomentIdentifier(
    const MomentIdentifierOptions& options) {
  StatusOr<MomentSignature> signature = MomentSignature::Create(options.signature);
  if (!signature.ok()) return signature.status();
  return std::unique_ptr<MomentIdentifier>(
      std::make_unique<LinearMomentIdentifier>(std::move(signature).value()));
}

}  // namespace uavtb::perception

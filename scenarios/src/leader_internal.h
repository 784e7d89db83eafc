// Shared by leader_db*.cc and leader_eval*.cc: the folder layout, the labels
// file, the moment kinds of the tables, a progress bar.
#pragma once

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/perception/moments/zernike.h"
#include "uavtb/perception/pose/pose_table.h"
#include "uavtb/scenarios/leader_db.h"

namespace uavtb::scenarios::leader_internal {

// <out>/db<k>/ holds images/<stem>.png, masks/<stem>.png (segmentation, 0 /
// 255), labels.json and <kind>.plt per moment kind; <out>/leader_db.json
// lists the databases written.
inline constexpr char kLabelsFile[] = "labels.json";
inline constexpr char kIndexFile[] = "leader_db.json";
std::filesystem::path DbFolder(const std::filesystem::path& root, int db);

// The three moment vectors of the tables, with the paper's abbreviations.
struct KindInfo {
  perception::MomentKind kind;
  const char* method;  // HM, CRM, ZM
  const char* file;    // hu.plt, crm.plt, zernike.plt
};
inline constexpr KindInfo kKinds[] = {
    {perception::MomentKind::kHu, "HM", "hu.plt"},
    {perception::MomentKind::kComplexRadial, "CRM", "crm.plt"},
    {perception::MomentKind::kZernike, "ZM", "zernike.plt"},
};
perception::PoseTableOptions TableOptions(perception::MomentKind kind, double range_m);

struct ViewLabel {
  std::string image, mask;  // relative to the database folder
  std::string class_name;
  int object = 0;  // index into DbLabels::classes
  int view = 0;    // index of the view within its class
  perception::PoseAngles angles;
  cv::Rect box;         // segmentation box
  int object_px = 0;    // segmentation pixels
  double m00 = 0;       // area of the binarised mask (the table entry's m00)
  double mask_iou = 0;  // binarised mask vs segmentation
};

struct DbLabels {
  int database = 0;
  std::vector<std::string> classes;
  perception::PoseGrid grid;  // count 0 for Database-3
  LeaderSceneOptions scene;
  std::vector<ViewLabel> views;
};

Status WriteLabels(const std::filesystem::path& path, const DbLabels& labels);
StatusOr<DbLabels> ReadLabels(const std::filesystem::path& path);
// <root>/leader_db.json: every database folder under root that has its labels.
Status WriteIndex(const std::filesystem::path& root);

// PNG bytes written with WriteFileAtomic.
Status WritePng(const std::filesystem::path& path, const cv::Mat& image);

// A progress bar on stderr, redrawn at most four times a second.
class Progress {
 public:
  Progress(bool enabled, long total, const char* what)
      : enabled_(enabled), total_(total), what_(what) {}
  void Add(long n = 1) {
    done_ += n;
    const double wall = Seconds();
    if (!enabled_ || (wall - last_ < 0.25 && done_ < total_)) return;
    last_ = wall;
    const double frac = total_ > 0 ? static_cast<double>(done_) / total_ : 1.0;
    const int filled = static_cast<int>(frac * 30);
    const double eta = frac > 0 ? wall * (1 - frac) / frac : 0;
    std::fprintf(stderr, "\r[%.*s%*s] %3.0f%%  %ld/%ld %s  ETA %.0f s ", filled,
                 "##############################", 30 - filled, "", frac * 100, done_, total_,
                 what_, eta);
    std::fflush(stderr);
  }
  void Done() const {
    if (enabled_) std::fprintf(stderr, "\r%*s\r", 90, "");
  }
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool enabled_;
  long total_, done_ = 0;
  const char* what_;
  double last_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace uavtb::scenarios::leader_internal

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
#include "uavtb/scenarios/output/png.h"
#include "uavtb/scenarios/output/progress_bar.h"
#include "uavtb/workflows/leader_paper.h"

namespace uavtb::workflows::leader_internal {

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

using scenarios::WritePng;

using perception::FeatureView;
using perception::ForegroundMask;
using scenarios::ProgressBar;

}  // namespace uavtb::workflows::leader_internal

// `uavtb gallery`: one rendered frame through every image injector at three
// strengths, as a contact sheet.
#include <algorithm>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "uavtb/core/atomic_file.h"
#include "uavtb/scenarios/config/injector_registry.h"
#include "uavtb/scenarios/loader.h"
#include "uavtb/scenarios/output/png.h"
#include "uavtb/scenarios/probe.h"
#include "uavtb/workflows/tools.h"

namespace uavtb::workflows {
namespace {

namespace fs = std::filesystem;
using scenarios::BuildChain;
using scenarios::LoadChainText;

// The vehicle the camera's perception looks for ("" without perception):
// `{target}` in the rows' settings.
std::string TargetOf(const Scenario& s, const std::string& camera) {
  for (const auto& c : s.cameras) {
    if (c.vehicle + "/" + c.name == camera && c.perception) return c.perception->target;
  }
  return "";
}

// One row: an injector and three settings of increasing strength, as chain
// entries. Timing effects (frame_drop, frame_freeze, latency_jitter) change
// when frames arrive, not what they show, and have no row.
struct Row {
  const char* type;
  const char* settings[3];
};
constexpr Row kRows[] = {
    {"gaussian_noise",
     {"{type: gaussian_noise, variance: 0.002}", "{type: gaussian_noise, variance: 0.01}",
      "{type: gaussian_noise, variance: 0.05}"}},
    {"speckle_noise",
     {"{type: speckle_noise, variance: 0.01}", "{type: speckle_noise, variance: 0.05}",
      "{type: speckle_noise, variance: 0.2}"}},
    {"poisson_noise", {"{type: poisson_noise}", nullptr, nullptr}},
    {"motion_blur",
     {"{type: motion_blur, length: 5, angle_deg: 16}",
      "{type: motion_blur, length: 11, angle_deg: 16}",
      "{type: motion_blur, length: 21, angle_deg: 16}"}},
    {"exposure_blur",
     {"{type: exposure_blur, exposure_ms: 16, subframes: 5}",
      "{type: exposure_blur, exposure_ms: 40, subframes: 11}",
      "{type: exposure_blur, exposure_ms: 100, subframes: 26}"}},
    {"rolling_shutter",
     {"{type: rolling_shutter, readout_ms: 20, bands: 16}",
      "{type: rolling_shutter, readout_ms: 60, bands: 16}",
      "{type: rolling_shutter, readout_ms: 150, bands: 16}"}},
    {"defocus",
     {"{type: defocus, radius: 1}", "{type: defocus, radius: 2.5}", "{type: defocus, radius: 5}"}},
    {"lens_distortion",
     {"{type: lens_distortion, k1: -0.05}", "{type: lens_distortion, k1: -0.12}",
      "{type: lens_distortion, k1: 0.15}"}},
    {"vignetting",
     {"{type: vignetting, strength: 0.2}", "{type: vignetting, strength: 0.5}",
      "{type: vignetting, strength: 0.8}"}},
    {"gamma_exposure",
     {"{type: gamma_exposure, gain: 0.5}", "{type: gamma_exposure, gamma: 2.2}",
      "{type: gamma_exposure, gain: 1.8}"}},
    {"illumination_change",
     {"{type: illumination_change, initial_gain: 0.5}",
      "{type: illumination_change, initial_gain: 1.6}",
      "{type: illumination_change, initial_gain: 2.5}"}},
    {"jpeg",
     {"{type: jpeg, quality: 30}", "{type: jpeg, quality: 10}", "{type: jpeg, quality: 3}"}},
    {"occlusion",
     {"{type: occlusion, fraction_min: 0.2, fraction_max: 0.2, target: $target}",
      "{type: occlusion, fraction_min: 0.35, fraction_max: 0.35, target: $target}",
      "{type: occlusion, fraction_min: 0.5, fraction_max: 0.5, target: $target}"}},
    {"dead_pixels",
     {"{type: dead_pixels, fraction: 0.002, hot_fraction: 0.001}",
      "{type: dead_pixels, fraction: 0.01, hot_fraction: 0.005}",
      "{type: dead_pixels, fraction: 0.05, hot_fraction: 0.02}"}},
    {"fixed_pattern_noise",
     {"{type: fixed_pattern_noise}",
      "{type: fixed_pattern_noise, gain_sigma: 0.04, offset_sigma: 0.02, column_sigma: 0.01}",
      "{type: fixed_pattern_noise, gain_sigma: 0.08, offset_sigma: 0.04, column_sigma: 0.03}"}},
};

// The setting with `$target` replaced by the camera's target, or the target
// key dropped (frame-level occlusion) when the camera has none.
std::string Expand(std::string setting, const std::string& target) {
  const std::string key = ", target: $target";
  const auto pos = setting.find(key);
  if (pos != std::string::npos) {
    setting.replace(pos, key.size(), target.empty() ? "" : ", target: " + target);
  }
  return setting;
}

constexpr int kTileW = 320, kTileH = 240, kCaptionH = 22, kLabelW = 190, kGap = 4;

constexpr double kCaptionScale = 0.42;

// The record's parameters, as many as fit on the tile's caption bar.
std::string Caption(const render::InjectionRecord& r) {
  std::string text;
  for (const auto& p : r.params) {
    if (p.name == "applied") continue;
    const std::string next =
        (text.empty() ? "" : text + "  ") + p.name + " " + FormatNumber(p.value);
    int baseline = 0;
    if (cv::getTextSize(next, cv::FONT_HERSHEY_SIMPLEX, kCaptionScale, 1, &baseline).width >
        kTileW - 12) {
      break;
    }
    text = next;
  }
  return text.empty() ? r.injector : text;
}

cv::Mat ToBgr(const cv::Mat& image, cv::Size size) {
  cv::Mat bgr;
  if (image.empty()) {
    bgr = cv::Mat::zeros(size, CV_8UC3);
  } else if (image.channels() == 1) {
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  } else {
    bgr = image.clone();
  }
  return bgr;
}

// A full-resolution crop (no resampling, so noise and blur show as they are).
cv::Mat Tile(const cv::Mat& image, cv::Point centre, cv::Size size, const std::string& caption) {
  const cv::Mat bgr = ToBgr(image, size);
  cv::Rect crop(centre.x - kTileW / 2, centre.y - kTileH / 2, kTileW, kTileH);
  crop.x = std::clamp(crop.x, 0, std::max(0, bgr.cols - kTileW));
  crop.y = std::clamp(crop.y, 0, std::max(0, bgr.rows - kTileH));
  crop &= cv::Rect(0, 0, bgr.cols, bgr.rows);
  cv::Mat tile(kTileH + kCaptionH, kTileW, CV_8UC3, cv::Scalar(32, 32, 32));
  bgr(crop).copyTo(tile(cv::Rect(0, kCaptionH, crop.width, crop.height)));
  cv::putText(tile, caption, cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, kCaptionScale,
              cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
  return tile;
}

}  // namespace

StatusOr<GalleryResult> WriteGallery(const Scenario& s, const GalleryOptions& options) {
  const std::uint64_t seed = options.seed.value_or(s.seed);
  auto probe = scenarios::FrameProbe::Fly(s, seed, options.camera, options.at_s);
  if (!probe.ok()) return probe.status();
  const render::Frame* clean = &probe.value()->frame();
  const render::GroundTruth& truth = probe.value()->truth();
  const std::string& camera = probe.value()->camera();
  const cv::Size size = clean->image.size();
  // Tiles centre on the camera's target, else on the object most in view.
  cv::Point centre(size.width / 2, size.height / 2);
  const render::ObjectLabel* focus = nullptr;
  for (const auto& l : truth.labels) {
    if (!l.in_view) continue;
    if (l.label_id == probe.value()->target_label_id()) {
      focus = &l;
      break;
    }
    if (focus == nullptr || l.visible_px > focus->visible_px) focus = &l;
  }
  if (focus != nullptr) centre = (focus->box.tl() + focus->box.br()) / 2;
  const std::string target = TargetOf(s, camera);

  const int rows = static_cast<int>(std::size(kRows)) + 1;
  const int width = kLabelW + 3 * (kTileW + kGap);
  const int height = rows * (kTileH + kCaptionH + kGap) + 30;
  cv::Mat sheet(height, width, CV_8UC3, cv::Scalar(20, 20, 20));
  auto place = [&](int row, int col, const cv::Mat& tile) {
    tile.copyTo(sheet(cv::Rect(kLabelW + col * (kTileW + kGap), row * (kTileH + kCaptionH + kGap),
                               tile.cols, tile.rows)));
  };
  auto label = [&](int row, const std::string& text) {
    cv::putText(sheet, text, cv::Point(8, row * (kTileH + kCaptionH + kGap) + kCaptionH + 110),
                cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
  };
  label(0, "clean");
  place(0, 0,
        Tile(clean->image, centre, size,
             camera + "  t " + FormatNumber(options.at_s) + " s  seed " + std::to_string(seed)));

  GalleryResult result;
  nlohmann::ordered_json tiles = nlohmann::ordered_json::array();
  for (size_t r = 0; r < std::size(kRows); ++r) {
    label(static_cast<int>(r) + 1, kRows[r].type);
    for (int k = 0; k < 3; ++k) {
      if (kRows[r].settings[k] == nullptr) continue;
      const std::string setting = Expand(kRows[r].settings[k], target);
      StatusOr<ChainFile> chain = LoadChainText("injectors: [" + setting + "]", "<gallery>");
      if (!chain.ok()) return Status::Internal(chain.status().message());
      auto injectors = BuildChain(chain->injectors, seed, camera);
      render::Frame frame = *clean;
      frame.image = clean->image.clone();
      std::vector<render::InjectionRecord> records;
      if (Status st = injectors->Apply(frame, &truth, &records, probe.value()->subframes());
          !st.ok()) {
        return Status::Internal(st.message());
      }
      place(static_cast<int>(r) + 1, k, Tile(frame.image, centre, size, Caption(records.at(0))));
      tiles.push_back(
          {{"injector", kRows[r].type}, {"setting", setting}, {"row", r + 1}, {"column", k}});
      ++result.tiles;
    }
  }
  cv::putText(sheet,
              "not shown: frame_drop, frame_freeze, latency_jitter (they change when frames "
              "arrive, not what they show)",
              cv::Point(8, height - 10), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(180, 180, 180),
              1, cv::LINE_AA);

  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) return Status::Error("cannot create output folder " + options.out_dir.string());
  result.sheet = options.out_dir / "gallery.png";
  if (Status st = scenarios::WritePng(result.sheet, sheet); !st.ok()) return st;
  nlohmann::ordered_json index;
  index["scenario"] = s.name;
  index["camera"] = camera;
  index["seed"] = seed;
  index["at_s"] = options.at_s;
  index["tile_size"] = {kTileW, kTileH};
  index["tiles"] = tiles;
  if (Status st = WriteFileAtomic(options.out_dir / "gallery.json", index.dump(2) + "\n");
      !st.ok()) {
    return st;
  }
  return result;
}

}  // namespace uavtb::workflows

// The grouped bar chart of an eval-leader table: one group per test, one bar
// per method (ours), the paper's value as a black mark over its bar (an
// I-shaped mark for a quoted range).
#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "eval_internal.h"
#include "uavtb/core/atomic_file.h"

namespace uavtb::workflows::leader_eval {
namespace {

constexpr int kWidth = 1100, kHeight = 560;
constexpr int kLeft = 70, kRight = 20, kTop = 70, kBottom = 50;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225);
const cv::Scalar kColours[] = {
    {200, 120, 40}, {60, 160, 60}, {30, 110, 230}, {160, 70, 150}, {120, 120, 120},
    {150, 150, 20}};  // BGR

void Text(cv::Mat& img, const std::string& s, cv::Point p, double scale, bool centre = false) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, 1, &base);
  if (centre) p.x -= sz.width / 2;
  cv::putText(img, s, p, kFont, scale, kInk, 1, cv::LINE_AA);
}

}  // namespace

Status WriteBarChart(const std::string& title, const std::vector<std::string>& columns,
                     const std::vector<ChartBar>& bars, const std::filesystem::path& path) {
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  const int plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  auto y_of = [&](double percent) {
    return kTop +
           static_cast<int>(std::lround(plot_h * (1 - std::clamp(percent, 0.0, 100.0) / 100)));
  };
  for (int v = 0; v <= 100; v += 20) {
    cv::line(img, {kLeft, y_of(v)}, {kLeft + plot_w, y_of(v)}, kGrid, 1);
    Text(img, std::to_string(v), {kLeft - 36, y_of(v) + 5}, 0.45);
  }
  cv::line(img, {kLeft, kTop}, {kLeft, kTop + plot_h}, kInk, 1);
  cv::line(img, {kLeft, kTop + plot_h}, {kLeft + plot_w, kTop + plot_h}, kInk, 1);
  Text(img, title, {kLeft, 28}, 0.65);
  Text(img, "%", {14, kTop + plot_h / 2}, 0.5);

  const int groups = static_cast<int>(columns.size());
  const double group_w = static_cast<double>(plot_w) / std::max(groups, 1);
  const int n = static_cast<int>(bars.size());
  const double bar_w = 0.8 * group_w / std::max(n, 1);
  for (int g = 0; g < groups; ++g) {
    const double x0 = kLeft + g * group_w + 0.1 * group_w;
    Text(img, columns[g], {static_cast<int>(kLeft + (g + 0.5) * group_w), kTop + plot_h + 24}, 0.45,
         true);
    for (int b = 0; b < n; ++b) {
      const int xa = static_cast<int>(x0 + b * bar_w),
                xb = static_cast<int>(x0 + (b + 1) * bar_w) - 2;
      const double ours = bars[b].ours[g];
      if (std::isfinite(ours)) {
        cv::rectangle(img, {xa, y_of(ours)}, {xb, y_of(0)}, kColours[b % std::size(kColours)], cv::FILLED);
      }
      const auto [lo, hi] = bars[b].paper[g];
      if (std::isfinite(lo) && std::isfinite(hi)) {
        const int xm = (xa + xb) / 2;
        cv::line(img, {xa, y_of(hi)}, {xb, y_of(hi)}, kInk, 2);
        if (hi != lo) {
          cv::line(img, {xa, y_of(lo)}, {xb, y_of(lo)}, kInk, 2);
          cv::line(img, {xm, y_of(lo)}, {xm, y_of(hi)}, kInk, 1);
        }
      }
    }
  }
  Text(img, "ours:", {kLeft, 54}, 0.45);
  int lx = kLeft + 50;
  for (int b = 0; b < n; ++b) {
    cv::rectangle(img, {lx, 42}, {lx + 14, 54}, kColours[b % std::size(kColours)], cv::FILLED);
    Text(img, bars[b].method, {lx + 20, 54}, 0.45);
    int baseline = 0;
    const int width = cv::getTextSize(bars[b].method, kFont, 0.45, 1, &baseline).width;
    lx += std::max(90, 20 + width + 16);
  }
  cv::line(img, {lx, 48}, {lx + 14, 48}, kInk, 2);
  Text(img, "paper (I: a quoted range)", {lx + 20, 54}, 0.45);

  return scenarios::WritePng(path, img);
}

}  // namespace uavtb::workflows::leader_eval

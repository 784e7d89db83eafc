// Small line-plot renderer on OpenCV (PNG output for reports): axes with
// "nice" ticks, grid, title, axis labels, legend, horizontal reference lines
// shaded x-intervals and bands. Enough for trajectories and error-over-time plots.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "uavtb/core/status.h"

namespace uavtb::scenarios {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  cv::Scalar color = cv::Scalar(200, 80, 30);  // BGR
  int thickness = 2;
  bool dashed = false;
  bool mark_start = false;  // a dot at the first point
  bool points = false;      // a dot per point and no line (scatter plots)
};

// A filled band between two curves over the same x (the spread of several
// seeds around their median), drawn under the series, half transparent.
struct PlotBand {
  std::vector<double> x, lo, hi;
  cv::Scalar color = cv::Scalar(200, 80, 30);  // BGR
};

// A shaded x-interval (an event, an excluded settling time) with a label.
struct PlotShade {
  double x0 = 0, x1 = 0;
  cv::Scalar color = cv::Scalar(215, 215, 245);  // BGR, light red
  std::string label;
};

struct PlotSpec {
  std::string title, x_label, y_label;
  int width = 900, height = 600;
  bool equal_aspect = false;  // same metres per pixel on both axes (top-down maps)
  bool log_y = false;         // a logarithmic y axis (values <= 0 are left out)
  std::vector<PlotSeries> series;
  std::vector<PlotBand> bands;
  std::vector<std::pair<double, std::string>> hlines;  // y value, label
  // Dashed vertical lines in a colour of their own: x value, label, colour.
  struct VLine {
    double x = 0;
    std::string label;
    cv::Scalar color = cv::Scalar(90, 90, 90);
  };
  std::vector<VLine> vlines;
  std::vector<PlotShade> shaded;
};

cv::Mat RenderPlot(const PlotSpec& spec);
Status WritePlotPng(const PlotSpec& spec, const std::filesystem::path& path);

// Tick positions covering [lo, hi] with about `target` steps of 1, 2 or 5 x 10^k.
std::vector<double> NiceTicks(double lo, double hi, int target = 6);
// Tick values of a logarithmic axis whose log10 spans [lo, hi].
std::vector<double> LogTicks(double lo, double hi);

}  // namespace uavtb::scenarios

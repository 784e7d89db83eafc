#include "uavtb/scenarios/output/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "uavtb/scenarios/output/png.h"

namespace uavtb::scenarios {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225);

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void Fix() {
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
  }
};

std::string TickLabel(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buf;
}

void PutText(cv::Mat& img, const std::string& s, cv::Point p, double scale, int align_x = 0,
             int align_y = 0, int thick = 1) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, thick, &base);
  p.x -= align_x == 0 ? 0 : (align_x == 1 ? sz.width / 2 : sz.width);
  p.y += align_y == 0 ? 0 : (align_y == 1 ? sz.height / 2 : sz.height);
  cv::putText(img, s, p, kFont, scale, kInk, thick, cv::LINE_AA);
}

}  // namespace

// Ticks of a logarithmic axis spanning log10 values [lo, hi]: 1, 2, 5 x 10^k
// over up to three decades, the powers of ten alone beyond.
std::vector<double> LogTicks(double lo, double hi) {
  std::vector<double> ticks;
  const bool dense = hi - lo <= 3;
  for (int k = static_cast<int>(std::floor(lo)); k <= static_cast<int>(std::ceil(hi)); ++k) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (m != 1.0 && !dense) continue;
      const double v = m * std::pow(10.0, k);
      if (std::log10(v) >= lo - 1e-9 && std::log10(v) <= hi + 1e-9) ticks.push_back(v);
    }
  }
  return ticks;
}

std::vector<double> NiceTicks(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  // Multiples of the step (not a running sum, which drifts), from the first
  // at or above lo (lo / step within rounding of an integer counts as it).
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first; k * step <= hi + step * 1e-9; k += 1) ticks.push_back(k * step);
  return ticks;
}

cv::Mat RenderPlot(const PlotSpec& spec) {
  cv::Mat img(spec.height, spec.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 80, right = 20, top = 50, bottom = 60;
  const cv::Rect area(left, top, spec.width - left - right, spec.height - top - bottom);

  // y as drawn: log10 on a logarithmic axis (values <= 0 are not drawn).
  const auto fy = [&](double y) {
    if (!spec.log_y) return y;
    return y > 0 ? std::log10(y) : std::numeric_limits<double>::quiet_NaN();
  };
  Range rx, ry;
  for (const auto& s : spec.series) {
    for (double v : s.x) rx.Add(v);
    for (double v : s.y) ry.Add(fy(v));
  }
  for (const auto& h : spec.hlines) ry.Add(fy(h.first));
  for (const auto& v : spec.vlines) rx.Add(v.x);
  for (const auto& b : spec.bands) {
    for (double v : b.x) rx.Add(v);
    for (double v : b.lo) ry.Add(fy(v));
    for (double v : b.hi) ry.Add(fy(v));
  }
  rx.Fix();
  ry.Fix();
  // Margins so lines do not touch the frame.
  const double mx = 0.03 * (rx.hi - rx.lo), my = 0.06 * (ry.hi - ry.lo);
  rx.lo -= mx, rx.hi += mx, ry.lo -= my, ry.hi += my;
  if (spec.equal_aspect) {
    const double sx = (rx.hi - rx.lo) / area.width, sy = (ry.hi - ry.lo) / area.height;
    const double s = std::max(sx, sy);
    const double cx = 0.5 * (rx.lo + rx.hi), cy = 0.5 * (ry.lo + ry.hi);
    rx.lo = cx - 0.5 * s * area.width, rx.hi = cx + 0.5 * s * area.width;
    ry.lo = cy - 0.5 * s * area.height, ry.hi = cy + 0.5 * s * area.height;
  }
  // y already as drawn (fy): the area's own coordinates.
  auto to_px_drawn = [&](double x, double y) {
    return cv::Point2d(area.x + (x - rx.lo) / (rx.hi - rx.lo) * area.width,
                       area.y + area.height - (y - ry.lo) / (ry.hi - ry.lo) * area.height);
  };
  auto to_px = [&](double x, double y) { return to_px_drawn(x, fy(y)); };

  for (const auto& shade : spec.shaded) {
    const cv::Point2d a = to_px_drawn(std::max(shade.x0, rx.lo), ry.hi);
    const cv::Point2d b = to_px_drawn(std::min(shade.x1, rx.hi), ry.lo);
    cv::rectangle(img, cv::Point(a), cv::Point(b), shade.color, cv::FILLED);
    if (!shade.label.empty()) PutText(img, shade.label, cv::Point(a) + cv::Point(4, 16), 0.4);
  }
  const auto xt = NiceTicks(rx.lo, rx.hi);
  const auto yt = spec.log_y ? LogTicks(ry.lo, ry.hi) : NiceTicks(ry.lo, ry.hi);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double t : xt) {
    const cv::Point p(to_px_drawn(t, ry.lo));
    cv::line(img, cv::Point(p.x, area.y), cv::Point(p.x, area.y + area.height), kGrid, 1);
    PutText(img, TickLabel(t, xstep), cv::Point(p.x, area.y + area.height + 8), 0.45, 1, 2);
  }
  for (double t : yt) {
    const cv::Point p(to_px(rx.lo, t));
    cv::line(img, cv::Point(area.x, p.y), cv::Point(area.x + area.width, p.y), kGrid, 1);
    // A logarithmic tick's label has the decimals its own decade needs.
    PutText(img, TickLabel(t, spec.log_y ? t : ystep), cv::Point(area.x - 6, p.y), 0.45, 2, 1);
  }
  for (const auto& [y, label] : spec.hlines) {
    const cv::Point a(to_px(rx.lo, y)), b(to_px(rx.hi, y));
    for (int x = a.x; x < b.x; x += 12) {
      cv::line(img, cv::Point(x, a.y), cv::Point(std::min(x + 6, b.x), a.y),
               cv::Scalar(40, 40, 200), 2);
    }
    PutText(img, label, cv::Point(b.x - 4, a.y - 6), 0.45, 2, 0);
  }

  for (size_t k = 0; k < spec.vlines.size(); ++k) {
    const auto& v = spec.vlines[k];
    const cv::Point a(to_px_drawn(v.x, ry.hi)), b(to_px_drawn(v.x, ry.lo));
    for (int y = a.y; y < b.y; y += 12) {
      cv::line(img, cv::Point(a.x, y), cv::Point(a.x, std::min(y + 6, b.y)), v.color, 2);
    }
    // The label inside the area, on the side of the line with more room.
    const bool right_half = a.x > area.x + area.width / 2;
    PutText(img, v.label,
            cv::Point(a.x + (right_half ? -6 : 6), b.y - 34 - 16 * static_cast<int>(k)), 0.45,
            right_half ? 2 : 0, 0);
  }
  cv::Mat plot = img(area);
  for (const auto& band : spec.bands) {
    std::vector<cv::Point> poly;
    const size_t n = std::min({band.x.size(), band.lo.size(), band.hi.size()});
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(band.x[i]) || !std::isfinite(band.hi[i])) continue;
      poly.emplace_back(cv::Point(to_px(band.x[i], band.hi[i])) - area.tl());
    }
    for (size_t i = n; i-- > 0;) {
      if (!std::isfinite(band.x[i]) || !std::isfinite(band.lo[i])) continue;
      poly.emplace_back(cv::Point(to_px(band.x[i], band.lo[i])) - area.tl());
    }
    if (poly.size() < 3) continue;
    cv::Mat layer = plot.clone();
    cv::fillPoly(layer, std::vector<std::vector<cv::Point>>{poly}, band.color, cv::LINE_AA);
    cv::addWeighted(layer, 0.25, plot, 0.75, 0, plot);
  }
  for (const auto& s : spec.series) {
    std::vector<cv::Point> pts;
    const size_t n = std::min(s.x.size(), s.y.size());
    pts.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const cv::Point2d p = to_px(s.x[i], s.y[i]);
      pts.emplace_back(cv::Point(static_cast<int>(std::lround(p.x)) - area.x,
                                 static_cast<int>(std::lround(p.y)) - area.y));
    }
    if (s.points) {
      for (const cv::Point& q : pts) cv::circle(plot, q, 5, s.color, cv::FILLED, cv::LINE_AA);
    } else if (s.dashed) {
      for (size_t i = 1; i < pts.size(); ++i) {
        if ((i / 4) % 2 == 0) cv::line(plot, pts[i - 1], pts[i], s.color, s.thickness, cv::LINE_AA);
      }
    } else if (pts.size() > 1) {
      cv::polylines(plot, pts, false, s.color, s.thickness, cv::LINE_AA);
    }
    if (s.mark_start && !pts.empty())
      cv::circle(plot, pts.front(), 5, s.color, cv::FILLED, cv::LINE_AA);
  }
  cv::rectangle(img, area, kInk, 1);

  PutText(img, spec.title, cv::Point(spec.width / 2, 30), 0.7, 1, 0, 2);
  PutText(img, spec.x_label, cv::Point(area.x + area.width / 2, spec.height - 14), 0.55, 1, 0);
  // Vertical y label: draw horizontally then rotate.
  if (!spec.y_label.empty()) {
    int base = 0;
    const cv::Size sz = cv::getTextSize(spec.y_label, kFont, 0.55, 1, &base);
    cv::Mat label(sz.height + base + 4, sz.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(label, spec.y_label, cv::Point(2, sz.height + 2), kFont, 0.55, kInk, 1,
                cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(label, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int y0 = std::max(0, area.y + area.height / 2 - rotated.rows / 2);
    if (y0 + rotated.rows <= img.rows)
      rotated.copyTo(img(cv::Rect(4, y0, rotated.cols, rotated.rows)));
  }
  // Legend, top right inside the area.
  int ly = area.y + 18;
  for (const auto& s : spec.series) {
    if (s.label.empty()) continue;
    int base = 0;
    const cv::Size sz = cv::getTextSize(s.label, kFont, 0.45, 1, &base);
    const int x1 = area.x + area.width - 10, x0 = x1 - sz.width - 36;
    cv::rectangle(img, cv::Point(x0 - 4, ly - 12), cv::Point(x1 + 4, ly + 6),
                  cv::Scalar(255, 255, 255), cv::FILLED);
    cv::line(img, cv::Point(x0, ly - 3), cv::Point(x0 + 26, ly - 3), s.color, 2, cv::LINE_AA);
    cv::putText(img, s.label, cv::Point(x0 + 32, ly + 2), kFont, 0.45, kInk, 1, cv::LINE_AA);
    ly += 20;
  }
  return img;
}

Status WritePlotPng(const PlotSpec& spec, const std::filesystem::path& path) {
  return WritePng(path, RenderPlot(spec));
}

}  // namespace uavtb::scenarios

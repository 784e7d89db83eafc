#include "uavtb/scenarios/output/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace uavtb::scenarios {
namespace {

// Counts print as integers when they are (frames), else with one decimal (seconds).
std::string Count(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, x == std::floor(x) ? "%.0f" : "%.1f", x);
  return buf;
}

}  // namespace

ProgressBar::ProgressBar(bool enabled, double total, std::string unit)
    : enabled_(enabled), total_(total), unit_(std::move(unit)) {}

double ProgressBar::Seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressBar::Set(double done) {
  done_ = done;
  if (!enabled_) return;
  const double wall = Seconds();
  if (wall - last_ < 0.25 && done_ < total_) return;
  last_ = wall;
  const double frac = total_ > 0 ? std::clamp(done_ / total_, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(frac * 30);
  const double eta = frac > 0 ? wall * (1 - frac) / frac : 0;
  std::fprintf(stderr, "\r[%.*s%*s] %3.0f%%  %s/%s %s  %.1f/s  ETA %.0f s ", filled,
               "##############################", 30 - filled, "", frac * 100, Count(done_).c_str(),
               Count(total_).c_str(), unit_.c_str(), wall > 0 ? done_ / wall : 0.0, eta);
  std::fflush(stderr);
}

void ProgressBar::Done() const {
  if (enabled_) std::fprintf(stderr, "\r%*s\r", 90, "");
}

}  // namespace uavtb::scenarios

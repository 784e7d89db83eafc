// A progress bar with ETA on stderr for long commands (datagen, leader-db,
// eval-leader): "[#####     ]  50%  100/200 frames  12.3 fps  ETA 8 s".
// Redrawn at most every 0.25 s, and always at the end.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace uavtb::scenarios {

class ProgressBar {
 public:
  // `unit` names what is counted ("frames", "images").
  ProgressBar(bool enabled, long total, std::string unit)
      : enabled_(enabled), total_(total), unit_(std::move(unit)) {}
  void Add(long n) {
    done_ += n;
    const double wall = Seconds();
    if (!enabled_ || (wall - last_ < 0.25 && done_ < total_)) return;
    last_ = wall;
    const double frac = total_ > 0 ? std::min(1.0, static_cast<double>(done_) / total_) : 1.0;
    const int filled = static_cast<int>(frac * 30);
    const double eta = frac > 0 ? wall * (1 - frac) / frac : 0;
    std::fprintf(stderr, "\r[%.*s%*s] %3.0f%%  %ld/%ld %s  %.1f/s  ETA %.0f s ", filled,
                 "##############################", 30 - filled, "", frac * 100, done_, total_,
                 unit_.c_str(), wall > 0 ? done_ / wall : 0.0, eta);
    std::fflush(stderr);
  }
  // Clears the line.
  void Done() {
    if (enabled_) std::fprintf(stderr, "\r%*s\r", 90, "");
  }
  long done() const { return done_; }
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool enabled_;
  long total_;
  std::string unit_;
  long done_ = 0;
  double last_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace uavtb::scenarios

// The progress bar of every long command (run, regress, datagen, tune,
// leader-db, eval-leader, sweep), on stderr:
//   "[#####          ]  33%  20/60 s simulated  2.2/s  ETA 18 s"
//   "[###############] 100%  200/200 frames  12.3/s  ETA 0 s"
// Redrawn at most every 0.25 s (and when the count reaches the total);
// Done() clears the line. Disabled, it only counts.
#pragma once

#include <chrono>
#include <string>

namespace uavtb::scenarios {

class ProgressBar {
 public:
  // `unit` names what is counted ("frames", "images", "s simulated").
  ProgressBar(bool enabled, double total, std::string unit);
  void Add(double n = 1) { Set(done_ + n); }
  void Set(double done);
  void Done() const;
  double done() const { return done_; }
  double Seconds() const;

 private:
  bool enabled_;
  double total_;
  std::string unit_;
  double done_ = 0;
  double last_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace uavtb::scenarios

// Infrared mode (private to render/): apparent temperatures from the model,
// the temperature encoding the IR colour pass draws with, and the sensor
// response (temperature -> 14-bit counts -> AGC -> 8 bit).
//
// The encoding. The colour buffer holds 8 bits per channel and multisampling
// averages each channel on its own, so only an encoding that is linear (affine)
// in temperature per channel survives anti-aliasing: an edge pixel then holds
// the coverage-weighted mean of its geoms' temperatures, never a mix of
// unrelated bytes (as a coarse/fine split across channels would give). Each
// channel holds
//
//   c_k = round(x + (k - 1) / 3),  k = 0, 1, 2,   x = 255 (T - T_0) / (T_1 - T_0)
//
// clamped to [0, 255]: the same grey, offset by a third of a level per
// channel, so that (c_0 + c_1 + c_2) / 3 is x rounded to the nearest third of
// a level (a fixed dither across channels). T_0 is the sky temperature: the
// buffer is cleared to black where nothing is drawn, so the background and
// the anti-aliased edges against it decode to the sky without a depth test.
// T_1 is the hottest temperature the frame can show (the hottest geom of the
// table, at most the sensor's saturation temperature). Resolution:
// (T_1 - T_0) / 765 kelvin per step; for the shipped worlds (sky 230 K, motors
// 335 K) 0.14 K. Geoms colder than the sky render at the sky's temperature.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/render/renderer.h"

namespace uavtb::render::internal {

// Largest 14-bit count.
inline constexpr int kMaxCounts = (1 << 14) - 1;

// Apparent temperatures of a model's geoms and sky (the <custom><numeric>
// convention of IrOptions), resolved once per model.
class ThermalTable {
 public:
  // Fails for an "ir:" numeric that is not one finite temperature > 0 K or
  // that names no material or geom of m.
  static StatusOr<ThermalTable> FromModel(const mjModel* m);

  // Temperature of model geom `geom_id` (-1 or out of range: a geom that is
  // not a model geom), default_temperature_k where the model gives none.
  double GeomK(int geom_id, const IrOptions& options) const;
  // ir:sky, or sky_temperature_k where the model gives none.
  double SkyK(const IrOptions& options) const;
  // Hottest temperature any geom can have (defaults included).
  double HottestK(const IrOptions& options) const;

 private:
  std::vector<double> geom_k_;  // per model geom; NaN where the model gives none
  double sky_k_ = 0;            // NaN where the model gives none
  double hottest_k_ = 0;        // over geom_k_'s numbers; NaN when none
};

// The linear temperature encoding of the IR colour pass (file comment).
class ThermalEncoding {
 public:
  ThermalEncoding(double zero_k, double full_k);
  // T_0 = the sky, T_1 = the hottest geom, at most the sensor's saturation.
  static ThermalEncoding For(const ThermalTable& table, const IrOptions& options);

  // Channel values in [0, 1] for a geom at t_k (exact multiples of 1/255).
  std::array<float, 3> Rgb(double t_k) const;
  // Temperature of a pixel whose three channels sum to rgb_sum (0 .. 765).
  double Kelvin(int rgb_sum) const { return zero_k_ + rgb_sum * kelvin_per_step_; }
  double kelvin_per_step() const { return kelvin_per_step_; }  // resolution

 private:
  double zero_k_;
  double full_k_;
  double kelvin_per_step_;  // (full - zero) / 765
};

// Sensor response: counts = 16383 gain (T - range_min_k) / (range_max_k -
// range_min_k), rounded and saturated to [0, 16383].
std::uint16_t Counts(double t_k, const IrOptions& options);
// Temperature above which the response saturates.
double SaturationK(const IrOptions& options);

// IR colour read-back (RGB, rows bottom-up) to counts: CV_16UC1, top-down.
void ReadbackToCounts(const unsigned char* rgb, int width, int height,
                      const ThermalEncoding& encoding, const IrOptions& options, cv::Mat* counts);

// Automatic gain control, counts (CV_16UC1) to an 8-bit image (CV_8UC1):
// agc fixed maps 0 .. 16383 linearly to 0 .. 255; agc linear maps the
// frame's agc_low_percent and agc_high_percent histogram points to 0 and 255
// (saturating outside; a frame where both points coincide shows 0 below
// them, 128 at them and 255 above).
void Agc(const cv::Mat& counts, const IrOptions& options, cv::Mat* image);

}  // namespace uavtb::render::internal

#include "uavtb/render/thermal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

namespace uavtb::render {
namespace {

Status CheckTemperature(const char* key, double value_k) {
  if (!std::isfinite(value_k) || value_k <= 0) {
    return Status::Error(std::string("ir: ") + key + " must be a temperature > 0 K, got " +
                         FormatNumber(value_k));
  }
  return Status::Ok();
}

Status CheckPercent(const char* key, double percent) {
  if (!(percent >= 0 && percent <= 100)) {
    return Status::Error(std::string("ir: ") + key + " must be in [0, 100], got " +
                         FormatNumber(percent));
  }
  return Status::Ok();
}

}  // namespace

Status IrOptions::Validate() const {
  for (const auto& [key, value] :
       {std::pair{"default_temperature_k", default_temperature_k},
        std::pair{"sky_temperature_k", sky_temperature_k}, std::pair{"range_min_k", range_min_k},
        std::pair{"range_max_k", range_max_k}}) {
    if (Status s = CheckTemperature(key, value); !s.ok()) return s;
  }
  if (!(range_max_k > range_min_k)) {
    return Status::Error("ir: range_max_k must be > range_min_k (" + FormatNumber(range_min_k) +
                         "), got " + FormatNumber(range_max_k));
  }
  if (!std::isfinite(gain) || gain <= 0) {
    return Status::Error("ir: gain must be finite and > 0, got " + FormatNumber(gain));
  }
  if (agc != Agc::kLinear && agc != Agc::kFixed) {
    return Status::Error("ir: agc must be linear or fixed, got " +
                         std::to_string(static_cast<int>(agc)));
  }
  if (Status s = CheckPercent("agc_low_percent", agc_low_percent); !s.ok()) return s;
  if (Status s = CheckPercent("agc_high_percent", agc_high_percent); !s.ok()) return s;
  if (!(agc_high_percent > agc_low_percent)) {
    return Status::Error("ir: agc_high_percent must be > agc_low_percent (" +
                         FormatNumber(agc_low_percent) + "), got " +
                         FormatNumber(agc_high_percent));
  }
  return Status::Ok();
}

namespace internal {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
constexpr std::string_view kPrefix = "ir:";
constexpr std::string_view kGeomPrefix = "geom:";
constexpr std::string_view kSky = "sky";
constexpr int kMaxRgbSum = 3 * 255;
constexpr int kRgbSums = kMaxRgbSum + 1;  // 0 .. 765

}  // namespace

StatusOr<ThermalTable> ThermalTable::FromModel(const mjModel* m) {
  std::vector<double> material_k(m->nmat, kNone);
  std::vector<double> override_k(m->ngeom, kNone);
  ThermalTable table;
  table.sky_k_ = kNone;
  for (int n = 0; n < m->nnumeric; ++n) {
    const char* name_c = mj_id2name(m, mjOBJ_NUMERIC, n);
    const std::string_view name = name_c != nullptr ? name_c : "";
    if (name.substr(0, kPrefix.size()) != kPrefix) continue;
    const std::string where = "render: numeric '" + std::string(name) + "'";
    if (m->numeric_size[n] != 1) {
      return Status::Error(where + ": must hold one temperature > 0 K, got " +
                           std::to_string(m->numeric_size[n]) + " values");
    }
    const double value_k = m->numeric_data[m->numeric_adr[n]];
    if (!std::isfinite(value_k) || value_k <= 0) {
      return Status::Error(where + ": must hold one temperature > 0 K, got " +
                           FormatNumber(value_k));
    }
    const std::string_view key = name.substr(kPrefix.size());
    if (key == kSky) {
      table.sky_k_ = value_k;
    } else if (key.substr(0, kGeomPrefix.size()) == kGeomPrefix) {
      const std::string geom(key.substr(kGeomPrefix.size()));
      const int id = mj_name2id(m, mjOBJ_GEOM, geom.c_str());
      if (id < 0) return Status::Error(where + ": the model has no geom '" + geom + "'");
      override_k[id] = value_k;
    } else {
      const std::string material(key);
      const int id = mj_name2id(m, mjOBJ_MATERIAL, material.c_str());
      if (id < 0) {
        return Status::Error(where + ": the model has no material '" + material +
                             "' (ir:<material>, ir:geom:<geom> or ir:sky)");
      }
      material_k[id] = value_k;
    }
  }
  table.geom_k_.assign(m->ngeom, kNone);
  table.hottest_k_ = kNone;
  for (int g = 0; g < m->ngeom; ++g) {
    const int material = m->geom_matid[g];
    double& t_k = table.geom_k_[g];
    t_k = !std::isnan(override_k[g]) ? override_k[g] : material >= 0 ? material_k[material] : kNone;
    if (!std::isnan(t_k)) table.hottest_k_ = std::fmax(table.hottest_k_, t_k);
  }
  return table;
}

double ThermalTable::GeomK(int geom_id, const IrOptions& options) const {
  const bool known =
      geom_id >= 0 && geom_id < static_cast<int>(geom_k_.size()) && !std::isnan(geom_k_[geom_id]);
  return known ? geom_k_[geom_id] : options.default_temperature_k;
}

double ThermalTable::SkyK(const IrOptions& options) const {
  return std::isnan(sky_k_) ? options.sky_temperature_k : sky_k_;
}

double ThermalTable::HottestK(const IrOptions& options) const {
  // fmax ignores NaN: a table without numbers gives the default.
  return std::fmax(hottest_k_, options.default_temperature_k);
}

ThermalEncoding::ThermalEncoding(double zero_k, double full_k)
    : zero_k_(zero_k), full_k_(full_k), kelvin_per_step_((full_k - zero_k) / kMaxRgbSum) {}

ThermalEncoding ThermalEncoding::For(const ThermalTable& table, const IrOptions& options) {
  const double zero_k = table.SkyK(options);
  // Above saturation every temperature gives the same counts: no level is
  // spent there. At least 1 K of span, so the encoding stays invertible.
  const double full_k =
      std::max(zero_k + 1.0, std::min(table.HottestK(options), SaturationK(options)));
  return ThermalEncoding(zero_k, full_k);
}

std::array<float, 3> ThermalEncoding::Rgb(double t_k) const {
  const double x = 255.0 * (t_k - zero_k_) / (full_k_ - zero_k_);
  std::array<float, 3> rgb{};
  for (int k = 0; k < 3; ++k) {
    const double level = std::clamp(std::floor(x + (k - 1) / 3.0 + 0.5), 0.0, 255.0);
    rgb[k] = static_cast<float>(level / 255.0);
  }
  return rgb;
}

double SaturationK(const IrOptions& options) {
  return options.range_min_k + (options.range_max_k - options.range_min_k) / options.gain;
}

std::uint16_t Counts(double t_k, const IrOptions& options) {
  const double unit =
      options.gain * (t_k - options.range_min_k) / (options.range_max_k - options.range_min_k);
  return static_cast<std::uint16_t>(
      std::clamp(std::floor(unit * kMaxCounts + 0.5), 0.0, static_cast<double>(kMaxCounts)));
}

void ReadbackToCounts(const unsigned char* rgb, int width, int height,
                      const ThermalEncoding& encoding, const IrOptions& options, cv::Mat* counts) {
  // Counts of every possible channel sum: one table look-up per pixel.
  std::array<std::uint16_t, kRgbSums> counts_of_sum{};
  for (int sum = 0; sum < kRgbSums; ++sum)
    counts_of_sum[sum] = Counts(encoding.Kelvin(sum), options);
  counts->create(height, width, CV_16UC1);
  for (int v = 0; v < height; ++v) {
    const unsigned char* src = rgb + static_cast<size_t>(height - 1 - v) * width * 3;
    std::uint16_t* dst = counts->ptr<std::uint16_t>(v);
    for (int u = 0; u < width; ++u, src += 3) dst[u] = counts_of_sum[src[0] + src[1] + src[2]];
  }
}

namespace {

// Output level of every count, applied to the frame in one pass.
using CountsLut = std::vector<std::uint8_t>;

CountsLut FixedLut() {
  CountsLut lut(kMaxCounts + 1);
  for (int c = 0; c <= kMaxCounts; ++c) {
    lut[c] = static_cast<std::uint8_t>(std::floor(255.0 * c / kMaxCounts + 0.5));
  }
  return lut;
}

CountsLut LinearLut(const cv::Mat& counts, const IrOptions& options) {
  std::vector<int> histogram(kMaxCounts + 1, 0);
  for (int v = 0; v < counts.rows; ++v) {
    const std::uint16_t* row = counts.ptr<std::uint16_t>(v);
    for (int u = 0; u < counts.cols; ++u) ++histogram[std::min<int>(row[u], kMaxCounts)];
  }
  const double total = static_cast<double>(counts.total());
  const double low_share = options.agc_low_percent / 100.0 * total;
  const double high_share = options.agc_high_percent / 100.0 * total;
  int low = -1, high = -1;
  double below = 0;  // pixels at or below count c
  for (int c = 0; c <= kMaxCounts && high < 0; ++c) {
    below += histogram[c];
    if (low < 0 && below > low_share) low = c;
    if (below >= high_share && below > 0) high = c;
  }
  low = std::max(low, 0);
  high = std::max(high, low);
  CountsLut lut(kMaxCounts + 1);
  for (int c = 0; c <= kMaxCounts; ++c) {
    if (high == low) {
      lut[c] = c < low ? 0 : c > high ? 255 : 128;
    } else {
      const double unit = static_cast<double>(c - low) / (high - low);
      lut[c] = static_cast<std::uint8_t>(std::clamp(std::floor(255.0 * unit + 0.5), 0.0, 255.0));
    }
  }
  return lut;
}

}  // namespace

void Agc(const cv::Mat& counts, const IrOptions& options, cv::Mat* image) {
  CV_Assert(counts.type() == CV_16UC1);
  static const CountsLut kFixed = FixedLut();
  const bool fixed = options.agc == IrOptions::Agc::kFixed;
  const CountsLut linear = fixed ? CountsLut() : LinearLut(counts, options);
  const CountsLut& lut = fixed ? kFixed : linear;
  image->create(counts.rows, counts.cols, CV_8UC1);
  for (int v = 0; v < counts.rows; ++v) {
    const std::uint16_t* src = counts.ptr<std::uint16_t>(v);
    std::uint8_t* dst = image->ptr<std::uint8_t>(v);
    for (int u = 0; u < counts.cols; ++u) dst[u] = lut[std::min<int>(src[u], kMaxCounts)];
  }
}

}  // namespace internal
}  // namespace uavtb::render

#include "uavtb/render/inject/noise.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace uavtb::render {
namespace {

Status CheckVariance(const char* injector, double variance) {
  if (!std::isfinite(variance)) {
    return Status::Error(std::string(injector) + ": variance must be finite, got " +
                         FormatNumber(variance));
  }
  if (variance < 0) {
    return Status::Error(std::string(injector) + ": variance must be >= 0, got " +
                         FormatNumber(variance));
  }
  return Status::Ok();
}

// im2uint8 of a [0, 1]-scale value: saturate, then round half away from zero
// (MATLAB round; cvRound would round half to even).
uchar ToU8(double unit) {
  return static_cast<uchar>(std::floor(std::clamp(unit, 0.0, 1.0) * 255 + 0.5));
}

// Calls f(value) -> new value for every channel of every pixel, row-major.
template <class F>
void ForEachValue(cv::Mat& image, F f) {
  CV_Assert(image.depth() == CV_8U);
  const int values_per_row = image.cols * image.channels();
  for (int r = 0; r < image.rows; ++r) {
    uchar* p = image.ptr<uchar>(r);
    for (int i = 0; i < values_per_row; ++i) p[i] = f(p[i]);
  }
}

void Append(InjectContext& ctx, InjectionRecord rec) {
  if (ctx.record != nullptr) ctx.record->push_back(std::move(rec));
}

class GaussianNoise final : public Injector {
 public:
  explicit GaussianNoise(const GaussianNoiseOptions& o)
      : options_(o), stddev_(std::sqrt(o.variance)) {}
  const std::string& name() const override { return name_; }
  void Apply(Frame& frame, InjectContext& ctx) override {
    if (frame.image.empty()) return;
    ForEachValue(frame.image,
                 [&](uchar v) { return ToU8(v / 255.0 + ctx.rng.Normal(options_.mean, stddev_)); });
    Append(ctx, {name_, {{"mean", options_.mean}, {"variance", options_.variance}}});
  }

 private:
  const std::string name_ = "gaussian_noise";
  GaussianNoiseOptions options_;
  double stddev_;
};

class SpeckleNoise final : public Injector {
 public:
  explicit SpeckleNoise(const SpeckleNoiseOptions& o)
      : options_(o), half_width_(std::sqrt(3 * o.variance)) {}
  const std::string& name() const override { return name_; }
  void Apply(Frame& frame, InjectContext& ctx) override {
    if (frame.image.empty()) return;
    ForEachValue(frame.image, [&](uchar v) {
      const double unit = v / 255.0;
      return ToU8(unit + unit * ctx.rng.Uniform(-half_width_, half_width_));
    });
    Append(ctx, {name_, {{"variance", options_.variance}}});
  }

 private:
  const std::string name_ = "speckle_noise";
  SpeckleNoiseOptions options_;
  double half_width_;  // sqrt(3 v): a uniform on [-w, w] has variance w^2 / 3
};

class PoissonNoise final : public Injector {
 public:
  const std::string& name() const override { return name_; }
  void Apply(Frame& frame, InjectContext& ctx) override {
    if (frame.image.empty()) return;
    ForEachValue(frame.image, [&](uchar v) {
      return static_cast<uchar>(std::min<std::int64_t>(ctx.rng.Poisson(v), 255));
    });
    Append(ctx, {name_, {}});
  }

 private:
  const std::string name_ = "poisson_noise";
};

}  // namespace

Status GaussianNoiseOptions::Validate() const {
  if (!std::isfinite(mean))
    return Status::Error("gaussian_noise: mean must be finite, got " + FormatNumber(mean));
  return CheckVariance("gaussian_noise", variance);
}

Status SpeckleNoiseOptions::Validate() const { return CheckVariance("speckle_noise", variance); }

Status PoissonNoiseOptions::Validate() const { return Status::Ok(); }

std::unique_ptr<Injector> CreateGaussianNoise(const GaussianNoiseOptions& options) {
  return std::make_unique<GaussianNoise>(options);
}

std::unique_ptr<Injector> CreateSpeckleNoise(const SpeckleNoiseOptions& options) {
  return std::make_unique<SpeckleNoise>(options);
}

std::unique_ptr<Injector> CreatePoissonNoise(const PoissonNoiseOptions&) {
  return std::make_unique<PoissonNoise>();
}

}  // namespace uavtb::render

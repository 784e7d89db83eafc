#include "uavtb/scenarios/config/injector_registry.h"

#include <algorithm>
#include <span>
#include <string>
#include <tuple>
#include <type_traits>

#include "uavtb/scenarios/config/option_fields.h"

namespace uavtb::scenarios {
namespace {

using yaml_reader::Field;
using yaml_reader::Keys;
using yaml_reader::Map;
using yaml_reader::Value;

template <class Options>
struct Kind {
  std::string_view type;
  std::span<const Field<Options>> fields;
  std::unique_ptr<render::Injector> (*create)(const Options&);
};

// One entry per alternative of InjectorOptions, in documentation order.
const auto& Kinds() {
  using namespace option_fields;  // NOLINT: the tables read as a schema
  static const auto kinds = std::make_tuple(
      Kind<render::GaussianNoiseOptions>{"gaussian_noise", kGaussianNoiseFields,
                                         &render::CreateGaussianNoise},
      Kind<render::SpeckleNoiseOptions>{"speckle_noise", kSpeckleNoiseFields,
                                        &render::CreateSpeckleNoise},
      Kind<render::PoissonNoiseOptions>{"poisson_noise", {}, &render::CreatePoissonNoise},
      Kind<render::MotionBlurOptions>{"motion_blur", kMotionBlurFields, &render::CreateMotionBlur},
      Kind<render::ExposureBlurOptions>{"exposure_blur", kExposureBlurFields,
                                        &render::CreateExposureBlur},
      Kind<render::RollingShutterOptions>{"rolling_shutter", kRollingShutterFields,
                                          &render::CreateRollingShutter},
      Kind<render::DefocusOptions>{"defocus", kDefocusFields, &render::CreateDefocus},
      Kind<render::LensDistortionOptions>{"lens_distortion", kLensDistortionFields,
                                          &render::CreateLensDistortion},
      Kind<render::VignettingOptions>{"vignetting", kVignettingFields, &render::CreateVignetting},
      Kind<render::GammaExposureOptions>{"gamma_exposure", kGammaExposureFields,
                                         &render::CreateGammaExposure},
      Kind<render::IlluminationChangeOptions>{"illumination_change", kIlluminationChangeFields,
                                              &render::CreateIlluminationChange},
      Kind<render::JpegOptions>{"jpeg", kJpegFields, &render::CreateJpeg},
      Kind<render::OcclusionOptions>{"occlusion", kOcclusionFields, &render::CreateOcclusion},
      Kind<render::DeadPixelsOptions>{"dead_pixels", kDeadPixelsFields, &render::CreateDeadPixels},
      Kind<render::FixedPatternNoiseOptions>{"fixed_pattern_noise", kFixedPatternNoiseFields,
                                             &render::CreateFixedPatternNoise},
      Kind<render::FrameDropOptions>{"frame_drop", kFrameDropFields, &render::CreateFrameDrop},
      Kind<render::FrameFreezeOptions>{"frame_freeze", kFrameFreezeFields,
                                       &render::CreateFrameFreeze},
      Kind<render::LatencyJitterOptions>{"latency_jitter", kLatencyJitterFields,
                                         &render::CreateLatencyJitter});
  static_assert(
      std::tuple_size_v<std::decay_t<decltype(kinds)>> == std::variant_size_v<InjectorOptions>,
      "every InjectorOptions alternative needs a Kind");
  return kinds;
}

bool IsSubframeType(const std::string& type) {
  return type == "exposure_blur" || type == "rolling_shutter";
}

template <class Options>
bool TryParse(const Kind<Options>& kind, const Value& item, InjectorConfig& out) {
  if (kind.type != out.type) return false;
  Options options;
  yaml_reader::ReadFieldsInline(item, {"type"}, kind.fields, options);
  if (!item.failed()) {
    if (const Status valid = options.Validate(); !valid.ok()) item.Fail(valid.message());
  }
  out.options = options;
  return true;
}

}  // namespace

const Keys& InjectorTypes() {
  static const Keys types =
      std::apply([](const auto&... kind) { return Keys{kind.type...}; }, Kinds());
  return types;
}

void ParseInjector(const Value& item, InjectorConfig& out) {
  // Open with every key any injector accepts, so the type is checked first
  // and a misspelt option is reported against its own type's keys below.
  static const Keys all_keys = [] {
    Keys keys = {"type"};
    std::apply(
        [&](const auto&... kind) {
          (
              [&] {
                for (const auto& f : kind.fields) {
                  if (std::find(keys.begin(), keys.end(), f.key) == keys.end()) {
                    keys.push_back(f.key);
                  }
                }
              }(),
              ...);
        },
        Kinds());
    return keys;
  }();
  out.line = item.line();
  const std::optional<Map> any = Map::Open(item, all_keys, {"type"});
  if (!any) return;
  any->ReadChoice("type", out.type, InjectorTypes(), "injector");
  if (item.failed()) return;
  std::apply([&](const auto&... kind) { (TryParse(kind, item, out) || ...); }, Kinds());
}

void CheckChainOrder(const std::vector<Value>& items, const std::vector<InjectorConfig>& chain) {
  for (size_t i = 0; i < chain.size() && i < items.size(); ++i) {
    if (!IsSubframeType(chain[i].type) || items[i].failed()) continue;
    if (i > 0) {
      items[i].Fail(chain[i].type +
                    " must be the first injector of a chain: it re-renders the scene, which "
                    "would discard the effects of '" +
                    chain[0].type + "' before it");
      return;
    }
  }
}

std::unique_ptr<render::Injector> MakeInjector(const InjectorConfig& config) {
  return std::visit(
      [](const auto& options) {
        using Options = std::decay_t<decltype(options)>;
        return std::get<Kind<Options>>(Kinds()).create(options);
      },
      config.options);
}

std::unique_ptr<render::InjectorChain> BuildChain(const std::vector<InjectorConfig>& injectors,
                                                  std::uint64_t seed, const std::string& camera) {
  std::vector<std::unique_ptr<render::Injector>> members;
  for (const auto& c : injectors) members.push_back(MakeInjector(c));
  return std::make_unique<render::InjectorChain>(std::move(members), seed, camera);
}

}  // namespace uavtb::scenarios

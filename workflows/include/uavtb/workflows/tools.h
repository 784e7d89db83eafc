// Library side of the `uavtb inject` and `uavtb gallery` commands
// (docs/injectors.md, Tools). Chain files: scenarios/config/chain_file.h.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/scenarios/config/chain_file.h"
#include "uavtb/workflows/engine.h"

namespace uavtb::workflows {

using scenarios::ChainFile;

struct InjectImageOptions {
  std::filesystem::path in, out;      // any format OpenCV reads / writes (by extension)
  std::optional<std::uint64_t> seed;  // overrides the chain file's
  int frames = 1;       // > 1: the chain runs over that many copies of the image, written
                        // as <stem>_0000<ext> ... (stateful effects such as frame_freeze)
  double rate_hz = 30;  // frame spacing for stateful effects (illumination_change)
};
// Applies the chain to an image read from disk (colour stays colour, a grey
// image stays grey) and writes the result and, beside it, <out>.json with
// every injector's record. Injectors that need a simulation (exposure_blur,
// rolling_shutter) or ground truth (occlusion with a target) are rejected.
Status InjectImage(const ChainFile& chain, const InjectImageOptions& options);

struct GalleryOptions {
  std::filesystem::path out_dir;  // gallery.png and gallery.json go here
  std::string camera;             // "<vehicle>/<camera>"; default the first with perception
  double at_s = 4.0;              // simulated time of the frame (open loop: paths only)
  std::optional<std::uint64_t> seed;
};
struct GalleryResult {
  std::filesystem::path sheet;  // the contact sheet PNG
  int tiles = 0;
};
// Renders one frame of the scenario's camera and passes it through every
// image injector at three strengths; writes a contact sheet (one row per
// injector, the clean frame first) and the parameters of every tile.
StatusOr<GalleryResult> WriteGallery(const Scenario& scenario, const GalleryOptions& options);

}  // namespace uavtb::workflows

// `uavtb inject`: a chain file's injectors applied to images from disk.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "uavtb/core/atomic_file.h"
#include "uavtb/core/tick.h"
#include "uavtb/scenarios/config/injector_registry.h"
#include "uavtb/scenarios/loader.h"
#include "uavtb/scenarios/output/injection_records.h"
#include "uavtb/workflows/tools.h"

namespace uavtb::workflows {

namespace fs = std::filesystem;
using scenarios::BuildChain;
using scenarios::InjectionRecordsJson;
using scenarios::MakeInjector;

namespace {

fs::path NumberedPath(const fs::path& out, int i) {
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "_%04d", i);
  return out.parent_path() / (out.stem().string() + suffix + out.extension().string());
}

}  // namespace

Status InjectImage(const ChainFile& chain, const InjectImageOptions& options) {
  const std::string chain_name = chain.source.string();
  for (const auto& c : chain.injectors) {
    const render::InjectorNeeds needs = MakeInjector(c)->needs();
    if (needs.subframes) {
      return Status::Error(InputErrorMessage(
          chain_name, c.line, "type",
          c.type + " re-renders the scene and needs a simulation; it cannot be applied to an "
                   "image (use it in a scenario)"));
    }
    if (needs.segmentation) {
      return Status::Error(InputErrorMessage(
          chain_name, c.line, "target",
          c.type + " with a target needs ground-truth segmentation, which an image from disk "
                   "does not have; leave out `target` to occlude a fraction of the frame"));
    }
  }
  const cv::Mat image = cv::imread(options.in.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    return Status::Error(options.in.string() + ": cannot read the image (missing or not an image)");
  }
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    return Status::Error(options.in.string() + ": only 8-bit grey or colour images are supported");
  }
  if (options.frames < 1) return Status::Error("--frames must be >= 1");
  if (!(options.rate_hz > 0)) return Status::Error("--rate must be > 0");
  // Check the output format before anything is written.
  std::vector<uchar> probe;
  try {
    if (!cv::imencode(options.out.extension().string(), cv::Mat::zeros(2, 2, CV_8U), probe)) {
      throw cv::Exception();
    }
  } catch (const cv::Exception&) {
    return Status::Error(options.out.string() + ": cannot write this image format (extension '" +
                         options.out.extension().string() + "')");
  }

  if (const fs::path dir = options.out.parent_path(); !dir.empty()) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return Status::Error("cannot create output folder " + dir.string());
  }
  auto built = BuildChain(chain.injectors, options.seed.value_or(chain.seed), chain.camera);
  nlohmann::ordered_json frames = nlohmann::ordered_json::array();
  std::vector<std::pair<fs::path, std::vector<uchar>>> outputs;
  for (int i = 0; i < options.frames; ++i) {
    render::Frame frame;
    frame.camera = chain.camera;
    frame.stamp = static_cast<Tick>(std::llround(i * 1e6 / options.rate_hz));
    frame.image = image.clone();
    std::vector<render::InjectionRecord> records;
    if (Status st = built->Apply(frame, nullptr, &records); !st.ok()) return st;
    const fs::path path = options.frames == 1 ? options.out : NumberedPath(options.out, i);
    std::vector<uchar> bytes;
    // A dropped frame is written black, so every index has a file.
    const cv::Mat pixels =
        frame.image.empty() ? cv::Mat::zeros(image.size(), image.type()) : frame.image;
    if (!cv::imencode(options.out.extension().string(), pixels, bytes)) {
      return Status::Internal("cannot encode " + path.string());
    }
    outputs.emplace_back(path, std::move(bytes));
    frames.push_back({{"file", path.filename().string()},
                      {"t_us", frame.stamp},
                      {"valid", frame.valid},
                      {"delay_us", frame.delay},
                      {"injectors", InjectionRecordsJson(records)}});
  }
  for (const auto& [path, bytes] : outputs) {
    if (Status st = WriteFileAtomic(path, std::string(bytes.begin(), bytes.end())); !st.ok()) {
      return st;
    }
  }
  nlohmann::ordered_json record;
  record["input"] = options.in.string();
  record["chain"] = chain_name;
  record["seed"] = options.seed.value_or(chain.seed);
  record["camera"] = chain.camera;
  record["frames"] = frames;
  return WriteFileAtomic(fs::path(options.out.string() + ".json"), record.dump(2) + "\n");
}

}  // namespace uavtb::workflows

// Camera-effect injectors (ARCHITECTURE.md, Interfaces and Determinism).
//
// An Injector degrades a rendered Frame in place: noise, blur, and later
// dropouts or exposure changes. It draws only from the Rng handed to it in the
// InjectContext, so a frame's degradation is a pure function of (image, stream
// state), and it appends to ctx.record what it drew or applied, so labels can
// say exactly how each frame was degraded.
//
// Pixel conventions follow MATLAB's imnoise/fspecial, which the leader-tracking
// paper used: the 8-bit image is scaled to [0, 1], the effect is applied to
// every channel of every pixel independently, and the result goes back to 8
// bit with saturation and rounding. Injectors accept any CV_8U image
// (Frame::image is CV_8UC3) and leave an empty image (a dropped frame) alone.
//
// Injectors are built through Create...(const Options&) factories (noise.h,
// motion_blur.h); the options must have passed Validate().
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "uavtb/core/rng.h"
#include "uavtb/render/frame.h"

namespace uavtb::render {

struct InjectedParam {
  std::string name;
  double value = 0;
  bool operator==(const InjectedParam&) const = default;
};

// What one injector drew or applied to one frame.
struct InjectionRecord {
  std::string injector;
  std::vector<InjectedParam> params;
  bool operator==(const InjectionRecord&) const = default;
};

struct InjectContext {
  Rng& rng;                                        // this injector's own stream
  const GroundTruth* truth = nullptr;              // for effects that need depth/objects
  std::vector<InjectionRecord>* record = nullptr;  // appended to when not null
};

class Injector {
 public:
  virtual ~Injector() = default;
  // Also the stream name: the chain draws for it from "inject.<name>".
  virtual const std::string& name() const = 0;
  virtual void Apply(Frame& frame, InjectContext& ctx) = 0;
};

// Applies its members in order. Member i draws from its own stream
// Rng(seed, "inject.<name>", camera), created at construction, so adding,
// removing or reordering one member leaves the others' draws unchanged. A
// second member with the same name as an earlier one draws from
// "inject.<name>#<k>" (k = 1, 2, ...) so that two identical injectors do not
// add identical (perfectly correlated) noise.
class InjectorChain {
 public:
  InjectorChain(std::vector<std::unique_ptr<Injector>> members, std::uint64_t seed,
                const std::string& camera);

  // Appends one record per member to *record when record is not null.
  void Apply(Frame& frame, const GroundTruth* truth, std::vector<InjectionRecord>* record);
  size_t size() const { return members_.size(); }

 private:
  std::vector<std::unique_ptr<Injector>> members_;
  std::vector<Rng> streams_;  // streams_[i] belongs to members_[i]
};

}  // namespace uavtb::render

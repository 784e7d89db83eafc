#include "uavtb/render/inject/injector.h"

#include <map>
#include <utility>

namespace uavtb::render {

InjectorChain::InjectorChain(std::vector<std::unique_ptr<Injector>> members, std::uint64_t seed,
                             const std::string& camera)
    : members_(std::move(members)) {
  std::map<std::string, int> seen;
  streams_.reserve(members_.size());
  for (const auto& member : members_) {
    const int repeat = seen[member->name()]++;
    std::string stage = "inject." + member->name();
    if (repeat > 0) {
      stage += '#';  // appended separately: "#" + to_string trips GCC 12's -Wrestrict
      stage += std::to_string(repeat);
    }
    streams_.emplace_back(seed, stage, camera);
  }
}

void InjectorChain::Apply(Frame& frame, const GroundTruth* truth,
                          std::vector<InjectionRecord>* record) {
  for (size_t i = 0; i < members_.size(); ++i) {
    InjectContext ctx{streams_[i], truth, record};
    members_[i]->Apply(frame, ctx);
  }
}

}  // namespace uavtb::render

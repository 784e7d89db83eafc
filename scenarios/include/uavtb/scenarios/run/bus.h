// The message bus of a run (docs/design.md, Stages and messages): named
// channels of typed, timestamped messages between stages. A stage declares
// what it reads and writes when it is connected (Wiring); the builder checks
// that every read has a writer of the same type before the first tick.
//
// A channel holds the messages published on it in order of `available` (the
// tick from which a consumer may see one: the stamp plus the producer's
// latency); a reader gets the newest one visible at `now` (zero-order hold).
// Observers (recorder, metrics, video) may also look at the newest message
// published, visible or not: what the producer just output.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <typeindex>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/core/tick.h"

namespace uavtb::scenarios {

// Values become visible at their `available` tick, in order; Latest(now)
// returns the newest value visible at `now` (zero-order hold) or nullopt.
template <class T>
class DelayLine {
 public:
  void Push(Tick available, T value) { pending_.push_back({available, std::move(value)}); }
  const T* Latest(Tick now) {
    while (!pending_.empty() && pending_.front().available <= now) {
      current_ = std::move(pending_.front().value);
      pending_.pop_front();
    }
    return current_ ? &*current_ : nullptr;
  }

 private:
  struct Item {
    Tick available;
    T value;
  };
  std::deque<Item> pending_;
  std::optional<T> current_;
};

class ChannelBase {
 public:
  virtual ~ChannelBase() = default;
};

template <class T>
class Channel final : public ChannelBase {
 public:
  // Published at `now`, visible from `available` (>= now; not before an
  // earlier message's: producers keep their outputs in order). What became
  // visible by `now` is folded first, so a channel nobody reads holds at
  // most the messages still on their way.
  void Publish(Tick now, Tick available, T value) {
    line_.Latest(now);
    newest_ = value;
    ++published_;
    line_.Push(available, std::move(value));
  }
  // Published and visible at `now`.
  void Publish(Tick now, T value) { Publish(now, now, std::move(value)); }
  // The newest message visible at `now`, or null before the first.
  const T* Latest(Tick now) { return line_.Latest(now); }
  // The newest message published (visible or not), or null.
  const T* Newest() const { return published_ > 0 ? &newest_ : nullptr; }
  std::uint64_t published() const { return published_; }

 private:
  DelayLine<T> line_;
  T newest_{};
  std::uint64_t published_ = 0;
};

class Bus {
 public:
  // The channel `name` of type T, made on first use; null when `name`
  // already carries another type.
  template <class T>
  Channel<T>* Get(const std::string& name) {
    auto it = channels_.find(name);
    if (it == channels_.end()) {
      it =
          channels_.emplace(name, Entry{std::type_index(typeid(T)), std::make_unique<Channel<T>>()})
              .first;
    }
    if (it->second.type != std::type_index(typeid(T))) return nullptr;
    return static_cast<Channel<T>*>(it->second.channel.get());
  }

 private:
  struct Entry {
    std::type_index type;
    std::unique_ptr<ChannelBase> channel;
  };
  std::map<std::string, Entry> channels_;
};

// What stages declare while they are connected; Check() reports the first
// wiring error: a required input nobody writes, two writers of one channel,
// a channel read and written as different types.
class Wiring {
 public:
  explicit Wiring(Bus& bus) : bus_(bus) {}

  // `stage` names the declaring stage in error messages.
  void Begin(const std::string& stage) { stage_ = stage; }

  template <class T>
  Channel<T>* Reads(const std::string& channel) {
    return Declare<T>(channel, Use::kRead);
  }
  // An input that may have no writer (the channel then stays empty).
  template <class T>
  Channel<T>* ReadsOptional(const std::string& channel) {
    return Declare<T>(channel, Use::kOptionalRead);
  }
  template <class T>
  Channel<T>* Writes(const std::string& channel) {
    return Declare<T>(channel, Use::kWrite);
  }

  Status Check() const;

  // Every declaration, for docs and tests: "stage reads|writes channel".
  std::vector<std::string> Describe() const;

 private:
  enum class Use { kRead, kOptionalRead, kWrite };
  struct Declaration {
    std::string stage, channel;
    Use use;
  };
  template <class T>
  Channel<T>* Declare(const std::string& channel, Use use) {
    declarations_.push_back({stage_, channel, use});
    Channel<T>* c = bus_.Get<T>(channel);
    if (c == nullptr && type_error_.empty()) {
      type_error_ = "stage '" + stage_ + "' uses channel '" + channel +
                    "' with another message type than an earlier stage";
    }
    return c;
  }

  Bus& bus_;
  std::string stage_;
  std::vector<Declaration> declarations_;
  std::string type_error_;
};

}  // namespace uavtb::scenarios

#include "uavtb/scenarios/run/scheduler.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "uavtb/scenarios/run/bus.h"
#include "uavtb/scenarios/run/stage.h"

namespace uavtb::scenarios {
namespace {

TEST(SchedulerTest, RoundsPeriodsToPhysicsStep) {
  const RoundedPeriod cam = RoundPeriod(15.0, 2000);
  EXPECT_EQ(cam.period, 66000);  // 66.67 ms -> 33 steps of 2 ms
  EXPECT_NEAR(cam.actual_hz, 15.1515, 1e-3);
  EXPECT_EQ(RoundPeriod(50.0, 2000).period, 20000);
  EXPECT_EQ(RoundPeriod(5000.0, 2000).period, 2000);  // never below one step
  EXPECT_EQ(RoundLatency(30.0, 2000), 30000);
  EXPECT_EQ(RoundLatency(67.3, 2000), 68000);
  EXPECT_EQ(RoundLatency(0.0, 2000), 0);
}

// A stage that logs "<name>@<tick>" when it fires and copies what it reads
// to what it writes.
class LogStage final : public Stage {
 public:
  LogStage(std::string name, Tick period, Phase phase, std::vector<std::string>& log,
           std::string reads = "", std::string writes = "", bool optional = false)
      : Stage(std::move(name), "", period, phase),
        log_(log),
        reads_(std::move(reads)),
        writes_(std::move(writes)),
        optional_(optional) {}
  void Connect(Wiring& wiring) override {
    if (!reads_.empty())
      in_ = optional_ ? wiring.ReadsOptional<int>(reads_) : wiring.Reads<int>(reads_);
    if (!writes_.empty()) out_ = wiring.Writes<int>(writes_);
  }
  Status Step(Tick now, StageTimer&) override {
    std::string entry = name() + "@" + std::to_string(now);
    if (in_) {
      const int* v = in_->Latest(now);
      entry += v ? "=" + std::to_string(*v) : "=none";
    }
    if (out_) out_->Publish(now, static_cast<int>(now));
    log_.push_back(entry);
    return Status::Ok();
  }

 private:
  std::vector<std::string>& log_;
  std::string reads_, writes_;
  bool optional_;
  Channel<int>* in_ = nullptr;
  Channel<int>* out_ = nullptr;
};

using Phase = Stage::Phase;

TEST(SchedulerTest, StagesFireAtTheirRatesInListOrderAndTheLastTickDoesNotAdvance) {
  std::vector<std::string> log;
  std::vector<std::unique_ptr<Stage>> stages;
  stages.push_back(std::make_unique<LogStage>("camera", 6, Phase::kLoop, log, "", "frame"));
  stages.push_back(std::make_unique<LogStage>("control", 4, Phase::kLoop, log, "frame"));
  stages.push_back(std::make_unique<LogStage>("physics", 2, Phase::kAdvance, log));
  Bus bus;
  Wiring wiring(bus);
  for (const auto& st : stages) {
    wiring.Begin(st->name());
    st->Connect(wiring);
  }
  ASSERT_TRUE(wiring.Check().ok());
  StageTimer timer;
  bool stop = false;
  std::vector<Tick> ticks;
  ASSERT_TRUE(RunStages(stages, 2, 12, stop, timer, [&](Tick t) { ticks.push_back(t); }).ok());
  EXPECT_EQ(log, (std::vector<std::string>{"camera@0", "control@0=0", "physics@0", "physics@2",
                                           "control@4=0", "physics@4", "camera@6", "physics@6",
                                           "control@8=6", "physics@8", "physics@10", "camera@12",
                                           "control@12=12"}));
  EXPECT_EQ(ticks, (std::vector<Tick>{0, 2, 4, 6, 8, 10}));
  // The camera's period of a 15 Hz camera on a 2 ms step: 66 ms.
  EXPECT_EQ(RoundPeriod(15.0, 2000).period, 66000);
}

TEST(SchedulerTest, AStopEndsTheRunAfterTheCurrentTick) {
  std::vector<std::string> log;
  std::vector<std::unique_ptr<Stage>> stages;
  stages.push_back(std::make_unique<LogStage>("camera", 2, Phase::kLoop, log));
  stages.push_back(std::make_unique<LogStage>("physics", 2, Phase::kAdvance, log));
  bool stop = false;
  StageTimer timer;
  int calls = 0;
  ASSERT_TRUE(RunStages(stages, 2, 100, stop, timer, [&](Tick t) {
                if (++calls == 2) stop = t == 2;
              }).ok());
  EXPECT_EQ(log, (std::vector<std::string>{"camera@0", "physics@0", "camera@2", "physics@2",
                                           "camera@4"}));
}

TEST(WiringTest, AReadNobodyWritesTwoWritersAndTwoTypesAreErrors) {
  {
    Bus bus;
    Wiring w(bus);
    w.Begin("controller v2");
    w.Reads<int>("v2/nose/estimate");
    const Status st = w.Check();
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.message(),
              "stage 'controller v2' reads channel 'v2/nose/estimate', which no stage writes");
  }
  {
    Bus bus;
    Wiring w(bus);
    w.Begin("a");
    w.ReadsOptional<int>("x");  // an optional input may stay unwritten
    EXPECT_TRUE(w.Check().ok());
    w.Writes<int>("x");
    w.Begin("b");
    w.Writes<int>("x");
    EXPECT_EQ(w.Check().message(), "channel 'x' has two writers: 'a' and 'b'");
  }
  {
    Bus bus;
    Wiring w(bus);
    w.Begin("a");
    w.Writes<int>("x");
    w.Begin("b");
    EXPECT_EQ(w.Reads<double>("x"), nullptr);
    EXPECT_EQ(w.Check().message(),
              "stage 'b' uses channel 'x' with another message type than an earlier stage");
  }
}

TEST(ChannelTest, MessagesBecomeVisibleAtTheirAvailableTickAndObserversSeeTheNewest) {
  Channel<int> c;
  EXPECT_EQ(c.Latest(0), nullptr);
  EXPECT_EQ(c.Newest(), nullptr);
  c.Publish(0, 30, 1);  // published at 0, visible from 30
  EXPECT_EQ(c.Latest(10), nullptr);
  EXPECT_EQ(*c.Newest(), 1);
  c.Publish(20, 50, 2);
  EXPECT_EQ(*c.Latest(30), 1);
  EXPECT_EQ(*c.Latest(49), 1);
  EXPECT_EQ(*c.Latest(50), 2);
  EXPECT_EQ(c.published(), 2u);
}

TEST(DelayLineTest, ValueVisibleExactlyAfterLatencyAndHeld) {
  DelayLine<int> line;
  const Tick latency = 30000;
  const Tick camera_period = 66000;
  std::vector<std::pair<Tick, int>> seen;  // (first tick a value was visible, value)
  int frame = 0;
  for (Tick t = 0; t <= 300000; t += 2000) {
    if (t % camera_period == 0) line.Push(t + latency, frame++);
    const int* v = line.Latest(t);
    if (v && (seen.empty() || seen.back().second != *v)) seen.emplace_back(t, *v);
    if (t < latency) {
      EXPECT_EQ(v, nullptr);
    }
  }
  ASSERT_EQ(seen.size(), 5u);
  for (size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].first, static_cast<Tick>(i) * 66000 + latency);
    EXPECT_EQ(seen[i].second, static_cast<int>(i));
  }
}

TEST(DelayLineTest, LatencyLongerThanPeriodKeepsOrder) {
  DelayLine<int> line;
  line.Push(100, 1);
  line.Push(150, 2);
  EXPECT_EQ(line.Latest(99), nullptr);
  EXPECT_EQ(*line.Latest(120), 1);
  EXPECT_EQ(*line.Latest(150), 2);
  EXPECT_EQ(*line.Latest(1000), 2);  // zero-order hold
}

}  // namespace
}  // namespace uavtb::scenarios

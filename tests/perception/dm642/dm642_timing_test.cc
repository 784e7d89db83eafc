// The DM642 timing model's arithmetic on hand-worked cases: the resource
// bound over the unit classes, the whole-cycle II, loop and memory terms,
// the leader frame as the sum of its kernels, scaling with frame size, and
// the options' validation naming the bad field. The expected numbers are
// worked out in the comments from the defaults in timing_model.h.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "uavtb/perception/dm642/timing_model.h"

namespace uavtb::perception::dm642 {
namespace {

// EMIF 8 B x 133 MHz x 0.5 / 600 MHz = 0.886667 B a CPU cycle.
constexpr double kBytesPerCycle = 8 * 133e6 * 0.5 / 600e6;

TEST(Dm642Timing, ResourceBoundIsTheBusiestUnitClass) {
  // Four loads/stores on two .D units: 2 cycles; nothing else binds.
  EXPECT_DOUBLE_EQ(ResourceBound({.l = 1, .m = 1, .d = 4}), 2.0);
  // Three multiplies on two .M units: 1.5 cycles, rounded up to II 2.
  const LoopSpec m_bound{1, {.m = 3, .d = 1}, 0};
  EXPECT_DOUBLE_EQ(ResourceBound(m_bound.ops), 1.5);
  EXPECT_EQ(InitiationInterval(m_bound), 2);
  // Six .L/.S-capable ops on four units, nothing else: 1.5.
  EXPECT_DOUBLE_EQ(ResourceBound({.l = 1, .s = 1, .ls = 4}), 1.5);
  // Twelve ALU ops on .L/.S/.D (six units): 2, though each class alone is 1.
  EXPECT_DOUBLE_EQ(ResourceBound({.l = 2, .s = 2, .d = 2, .lsd = 6}), 2.0);
  // 14 ops for the six .L/.S/.D units: 7/3, above .M's 1.5 and above
  // 17 ops / 8 units (the issue width, implied by the class bounds).
  EXPECT_DOUBLE_EQ(ResourceBound({.l = 3, .s = 3, .m = 3, .d = 3, .lsd = 5}), 14.0 / 6.0);
  EXPECT_EQ(InitiationInterval({4, {.l = 3, .s = 3, .m = 3, .d = 3, .lsd = 5}, 0}), 3);
  // A recurrence longer than the resource bound sets the II.
  EXPECT_EQ(InitiationInterval({1, {.d = 1}, 7}), 7);
  // An empty loop still takes a cycle.
  EXPECT_EQ(InitiationInterval({1, {}, 0}), 1);
}

TEST(Dm642Timing, DUnitBoundLoopCyclesForAKnownSize) {
  const Options o;
  // Two LDNW + one STNW per 4 px = 3 .D ops: 1.5 -> II 2 (the other classes
  // are lower). 1000 px in 10 rows: 10 x (ceil(100 / 4) x 2 + 12) = 620.
  const LoopSpec d_bound{4, {.l = 1, .s = 2, .m = 1, .d = 3}, 0};
  EXPECT_EQ(InitiationInterval(d_bound), 2);
  EXPECT_DOUBLE_EQ(LoopCycles(d_bound, 100, 10, o), 620.0);
  // 102 px a row: 26 iterations (the partial one counts): 10 x (52 + 12).
  EXPECT_DOUBLE_EQ(LoopCycles(d_bound, 102, 10, o), 640.0);
  EXPECT_DOUBLE_EQ(LoopCycles(d_bound, 0, 10, o), 0.0);
  // Frame differencing over 640 x 480 is that loop once: 76,800 x 2 + 12 +
  // the call's 20.
  EXPECT_DOUBLE_EQ(FrameDifferenceTime(640, 480, o).compute_cycles, 153632.0);
}

TEST(Dm642Timing, SdramTermOnlyBeyondL2) {
  const Options o;
  const double l2 = 256.0 * 1024;
  // Fits L2 (exactly at the limit too): nothing from SDRAM.
  EXPECT_DOUBLE_EQ(
      SdramCycles({.read_bytes = 1e5, .written_bytes = 1e5, .footprint_bytes = 2e5}, o), 0.0);
  EXPECT_DOUBLE_EQ(SdramCycles({.read_bytes = l2, .footprint_bytes = l2}, o), 0.0);
  // One byte over: everything read and written crosses the EMIF.
  EXPECT_NEAR(SdramCycles({.read_bytes = 2e5, .written_bytes = 1e5, .footprint_bytes = l2 + 1}, o),
              3e5 / kBytesPerCycle, 1e-6);
  // Data that starts in SDRAM is read from it even when it fits.
  EXPECT_NEAR(
      SdramCycles({.read_bytes = 9600, .footprint_bytes = 9600, .cold_read_bytes = 9600}, o),
      9600 / kBytesPerCycle, 1e-9);
}

TEST(Dm642Timing, L1dMissesOnlyBeyondL1d) {
  const Options o;
  EXPECT_DOUBLE_EQ(L1dMissCycles({.read_bytes = 16384, .footprint_bytes = 16384}, o), 0.0);
  // 38,400 B read (two 160 x 120 planes) = 600 lines x 6 cycles; writes
  // do not allocate.
  EXPECT_DOUBLE_EQ(
      L1dMissCycles({.read_bytes = 38400, .written_bytes = 1e6, .footprint_bytes = 57600}, o),
      3600.0);
}

TEST(Dm642Timing, FrameDifferenceMemoryTermKicksInWithFrameSize) {
  const Options o;
  // 64 x 32: 6 KB in all, within L1D: no memory term.
  EXPECT_DOUBLE_EQ(FrameDifferenceTime(64, 32, o).memory_cycles, 0.0);
  // 160 x 120: 57.6 KB, within L2: L1D misses only (3600, above).
  EXPECT_DOUBLE_EQ(FrameDifferenceTime(160, 120, o).memory_cycles, 3600.0);
  // 640 x 480: 921,600 B > L2: read 614,400 + written 307,200 from SDRAM,
  // plus 9600 L1D line misses x 6.
  EXPECT_NEAR(FrameDifferenceTime(640, 480, o).memory_cycles, 921600 / kBytesPerCycle + 57600,
              1e-6);
  // ms at 600 MHz.
  const KernelTime t = FrameDifferenceTime(640, 480, o);
  EXPECT_NEAR(t.ms(o), (153632.0 + 921600 / kBytesPerCycle + 57600) / 600e3, 1e-12);
}

TEST(Dm642Timing, PoseLookUpAndZernikeTablesAgainstL2) {
  const Options o;
  // 343 entries x 49 components, II 1 (two LDH on two .D units): per entry
  // 49 + 12 (loop entry) + 5 (select), plus the call's 20 = 22,658. The
  // table, 33,614 B, misses L1D: 526 lines x 6 = 3156; it fits L2.
  const KernelTime pose = PoseLookupTime(343, 49, o);
  EXPECT_DOUBLE_EQ(pose.compute_cycles, 22658.0);
  EXPECT_DOUBLE_EQ(pose.memory_cycles, 3156.0);
  // The Zernike tables (176 KB with grid and sums) fit the 256 KB L2 but
  // not an L2 cut to 64 KB of cache (the rest mapped as SRAM): then they
  // are streamed from SDRAM every call.
  Options small_l2 = o;
  small_l2.l2_bytes = 64 * 1024;
  const KernelTime full = ZernikeTime(101, 61, 90, 2600, o);
  const KernelTime cut = ZernikeTime(101, 61, 90, 2600, small_l2);
  EXPECT_DOUBLE_EQ(cut.compute_cycles, full.compute_cycles);
  const double streamed = 101 * 61 + 158172 + 1614 + 16384 + 12912 + 16384 + 12912;
  EXPECT_NEAR(cut.memory_cycles - full.memory_cycles, streamed / kBytesPerCycle, 1e-6);
}

TEST(Dm642Timing, LeaderFrameIsTheSumOfItsKernels) {
  const Options o;
  const LeaderFrame f;
  const auto t = PredictLeaderFrame(f, o);
  ASSERT_TRUE(t.ok()) << t.status().message();
  ASSERT_EQ(t->kernels.size(), 10u);
  double sum = 0;
  for (const KernelTime& k : t->kernels) {
    EXPECT_GT(k.cycles(), 0) << k.name;
    sum += k.cycles();
  }
  EXPECT_DOUBLE_EQ(t->total_cycles, sum);
  EXPECT_DOUBLE_EQ(t->total_ms, sum / 600e3);
  // The parts are the per-kernel functions on the frame's sizes.
  EXPECT_DOUBLE_EQ(t->kernels[0].cycles(), ApproxMedianTime(640, 480, o).cycles());
  EXPECT_DOUBLE_EQ(t->kernels[2].cycles(), Morphology3x3Time(640, 480, o).cycles());
  EXPECT_DOUBLE_EQ(t->kernels[8].cycles(), PoseLookupTime(343, 49, o).cycles());
  EXPECT_DOUBLE_EQ(t->kernels[9].cycles(), MeanShiftTime(120, 80, 4, 16, o).cycles());
}

TEST(Dm642Timing, ScalesWithFrameSize) {
  const Options o;
  // One loop over the frame: 4x the pixels is 4x the iterations (II 3 per
  // 4 px); only the 32 cycles of entry and call do not scale.
  const double small = ApproxMedianTime(640, 480, o).compute_cycles;
  const double large = ApproxMedianTime(1280, 960, o).compute_cycles;
  EXPECT_DOUBLE_EQ(small, 76800.0 * 3 + 12 + 20);
  EXPECT_DOUBLE_EQ(large - 32, 4 * (small - 32));
  // The leader frame: full-frame kernels grow, box kernels (moments,
  // Zernike, pose, mean shift) do not.
  LeaderFrame big;
  big.width = 1280;
  big.height = 960;
  const auto a = PredictLeaderFrame(LeaderFrame{}, o);
  const auto b = PredictLeaderFrame(big, o);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_GT(b->total_cycles,
            3 * a->total_cycles - 4 * (a->kernels[6].cycles() + a->kernels[7].cycles()));
  EXPECT_NEAR(b->kernels[0].cycles(), 4 * a->kernels[0].cycles(), 0.001 * a->kernels[0].cycles());
  for (int i = 6; i < 10; ++i) EXPECT_DOUBLE_EQ(b->kernels[i].cycles(), a->kernels[i].cycles());
  // A faster clock shortens compute but not the SDRAM term's bytes.
  Options fast = o;
  fast.cpu_clock_hz = 720e6;
  const KernelTime at600 = ApproxMedianTime(640, 480, o), at720 = ApproxMedianTime(640, 480, fast);
  EXPECT_DOUBLE_EQ(at720.compute_cycles, at600.compute_cycles);
  EXPECT_GT(at720.memory_cycles, at600.memory_cycles);
}

TEST(Dm642Timing, BadOptionsAreNamed) {
  auto expect_named = [](Options o, const std::string& name) {
    const Status s = o.Validate();
    EXPECT_FALSE(s.ok()) << name;
    EXPECT_NE(s.message().find(name), std::string::npos) << s.message();
    const auto t = PredictLeaderFrame(LeaderFrame{}, o);
    EXPECT_FALSE(t.ok()) << name;
  };
  EXPECT_TRUE(Options{}.Validate().ok());
  Options o;
  o.cpu_clock_hz = 0;
  expect_named(o, "cpu_clock_hz");
  o = {};
  o.divide32_cycles = -40;
  expect_named(o, "divide32_cycles");
  o = {};
  o.emif_efficiency = 1.5;
  expect_named(o, "emif_efficiency");
  o = {};
  o.l2_bytes = 8192;  // below L1D
  expect_named(o, "l2_bytes");
  o = {};
  o.loop_entry_cycles = -1;
  expect_named(o, "loop_entry_cycles");
  o = {};
  o.l1d_line_bytes = std::numeric_limits<double>::quiet_NaN();
  expect_named(o, "l1d_line_bytes");

  LeaderFrame f;
  f.box_width = 700;
  const auto t = PredictLeaderFrame(f, Options{});
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("fit the frame"), std::string::npos);
  f = {};
  f.mean_shift_iterations = 0;
  EXPECT_NE(f.Validate().message().find("mean_shift_iterations"), std::string::npos);
}

}  // namespace
}  // namespace uavtb::perception::dm642

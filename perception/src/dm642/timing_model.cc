// The DM642 timing model (dm642/timing_model.h). Each kernel's loops are
// described by the operations their C (perception/src/dm642/*.c) issues per
// iteration as written, counted from the intrinsics and the loads/stores;
// the loop counter and branch are one BDEC on .S per iteration.
#include "uavtb/perception/dm642/timing_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace uavtb::perception::dm642 {
namespace {

constexpr int kUnitsPerClass = 2;  // .L1/.L2, .S1/.S2, .M1/.M2, .D1/.D2

double Ceil(double v) { return std::ceil(v - 1e-9); }
int64_t MaskWords(int64_t width) { return (width + 31) / 32; }

KernelTime Make(std::string name, double compute, const Traffic& traffic, const Options& o) {
  return {std::move(name), compute, SdramCycles(traffic, o) + L1dMissCycles(traffic, o)};
}

// Frame differencing, 4 px: LDNW x 2, STNW; SUBABS4 (.L), CMPGTU4 (.S),
// XPND4 (.M); BDEC.
const LoopSpec kFrameDifference{4, {.l = 1, .s = 2, .m = 1, .d = 3}, 0};
// Approximated median, 4 px: LDNW x 2, STNW x 2; CMPGTU4 x 3 (.S), XPND4 x 3
// (.M), SUBABS4, ADD4, SUB4 (.L), AND x 2; BDEC.
const LoopSpec kApproxMedian{4, {.l = 3, .s = 4, .m = 3, .d = 4, .lsd = 2}, 0};
// Packing, 4 px of a word: LDNW; CMPGTU4, SHL, BDEC (.S); OR, ADD. The OR
// into w is a 1-cycle recurrence.
const LoopSpec kPack{4, {.s = 3, .d = 1, .lsd = 2}, 1};
// Unpacking, 4 px: LDW bits[x / 32], STNW; SHRU (x / 32), SHRU (the word),
// BDEC (.S); XPND4 (.M); AND (x % 32), ADD.
const LoopSpec kUnpack{4, {.s = 3, .m = 1, .d = 2, .lsd = 2}, 0};
// 3 x 3 erosion / dilation, one output word (32 px): three Horizontal()
// calls of three Word() loads each (nothing hoisted: d = 9, + 1 store);
// per Horizontal four shifts (.S) and four AND/OR, per Word the range test,
// ValidBits (SUB, SHL, SUB) and the select (AND, ANDN, OR): about 4 .S and
// 36 .L/.S/.D ops for the nine Words; the vertical AND/OR and the final
// ValidBits mask. Counted from morphology.c, rounded.
const LoopSpec kMorphology{32, {.s = 13 + 9, .d = 10, .ls = 9, .lsd = 12 + 36 + 3}, 0};
// Components: NextBit's word scan, LDW, XOR, AND, compare + branch; the exit
// depends on the loaded word (speculative load, assumed 2 cycles).
const LoopSpec kComponentScan{32, {.s = 2, .d = 1, .lsd = 2}, 2};
// Scan for a nonzero word (SkipZeros): LDNW, CMPEQ, branch.
const LoopSpec kSkipZeros{4, {.s = 2, .d = 1, .ls = 1}, 1};
// A run's pixels one by one (while (row[x] != 0) ++x): LDBU, compare,
// branch on the loaded byte (speculative, assumed 1 cycle).
const LoopSpec kRunPixels{1, {.s = 2, .d = 1, .lsd = 1}, 1};
// Zernike grid clear: STW per word as written.
const LoopSpec kGridClear{1, {.s = 1, .d = 1}, 0};
// Splat's scan of the box row: LDBU, test, branch.
const LoopSpec kSplatScan{1, {.s = 2, .d = 1, .lsd = 1}, 0};
// Fold, one quadrant cell: LDH x 2 (row, col), LDW x 4 (mirrors), STW x 4;
// index shifts + branch (.S), mirror indices, the eight sums and the ToQf
// rounding (ADD + SHR, 4 each).
const LoopSpec kFold{1, {.s = 7, .d = 10, .lsd = 18}, 0};
// Magnitude, one cell: LDH x 2 (tables), LDW x 2 (folded sums); two
// 16 x 32 products, 2 MPY each (.M), the partials combined (SHL .S, ADD),
// two 40-bit accumulates (ADD .L); BDEC.
const LoopSpec kZernikeMac{1, {.l = 2, .s = 3, .m = 4, .d = 4, .lsd = 2}, 0};
// Pose distance, one component: LDH x 2, SUB, MPY, 40-bit ADD; BDEC.
const LoopSpec kPoseDistance{1, {.l = 1, .s = 1, .m = 1, .d = 2, .lsd = 1}, 0};
// Mean-shift window moments, one pixel: LDBU pixel, LDBU weight[pixel];
// s0 += p; (long) p * x as a 32 x 32 product (3 MPY, SHL, 2 ADD), the
// 40-bit accumulate; BDEC.
const LoopSpec kWindowMoments{1, {.l = 1, .s = 2, .m = 3, .d = 2, .lsd = 3}, 0};
// Histogram, one pixel: LDBU, SHRU, then ++counts[bin]: the next pixel's
// load may alias this store, so load-add-store is the recurrence.
LoopSpec HistogramLoop(const Options& o) {
  return {1, {.s = 2, .d = 3, .lsd = 1}, o.load_add_store_cycles};
}
// Sobel, 4 px: LDNW x 8, STNW; MPYU4 x 8 (.M); per pixel pair 13 ADD2/SUB2
// and 2 MAX2 (.L); SPACKU4 (.S); BDEC.
const LoopSpec kSobel{4, {.l = 4, .s = 2, .m = 8, .d = 9, .lsd = 26}, 0};
// Median, 4 px: LDNW x 9, STNW; three Sort3 (6 MINU4/MAXU4 each), max of
// lows and min of highs (2 + 2), two Median3 (4 each): 30 .L ops; BDEC.
const LoopSpec kMedian{4, {.l = 30, .s = 1, .d = 10}, 0};

// Central moments from raw, centroid and tilt (moments.c): about 70 40-bit
// divisions or remainders (9 MulDivQ4 and 4 TripleQ4 q/r splits, the
// rounded divisions, 7 MinusQ4 floors; each q/r split counts two routine
// calls), ~30 scalar 40-bit products, 30 CORDIC steps of ~4 dependent
// cycles. Counted from the code, rounded.
double CentralAndTiltCycles(const Options& o) {
  return 70 * o.divide40_cycles + 30 * o.multiply40_cycles + 30 * 4 + o.call_cycles;
}

// Binary raw moments over a box with `runs` runs (moments.c, SumRowBinary):
// a word scan per row, a pixel loop per run, per run four Faulhaber sums
// (two / 6 and / 2 by the 32-bit routine as written, counted as two calls,
// plus ~20 scalar cycles), per row with pixels seven 40-bit products and
// the accumulations.
double RawMomentsCycles(int64_t w, int64_t h, int64_t runs, int64_t set_pixels, const Options& o) {
  const double scan = LoopCycles(kSkipZeros, w, h, o);
  const double pixels = LoopCycles(
      kRunPixels, std::max<int64_t>(1, set_pixels / std::max<int64_t>(1, runs)), runs, o);
  const double per_run = 2 * o.divide32_cycles + 20;
  const double per_row = 7 * o.multiply40_cycles + 12;
  return scan + pixels + runs * per_run + h * per_row + o.call_cycles;
}

std::string Positive(const char* name, double v) {
  if (std::isfinite(v) && v > 0) return {};
  std::ostringstream s;
  s << "dm642 timing model: " << name << " must be positive and finite (got " << v << ")";
  return s.str();
}

}  // namespace

Status Options::Validate() const {
  const std::pair<const char*, double> fields[] = {{"cpu_clock_hz", cpu_clock_hz},
                                                   {"divide32_cycles", divide32_cycles},
                                                   {"divide40_cycles", divide40_cycles},
                                                   {"reciprocal_divide_cycles", reciprocal_divide_cycles},
                                                   {"isqrt40_cycles", isqrt40_cycles},
                                                   {"multiply40_cycles", multiply40_cycles},
                                                   {"load_add_store_cycles", load_add_store_cycles},
                                                   {"component_run_cycles", component_run_cycles},
                                                   {"l2_bytes", l2_bytes},
                                                   {"l1d_bytes", l1d_bytes},
                                                   {"l1d_line_bytes", l1d_line_bytes},
                                                   {"emif_bus_bytes", emif_bus_bytes},
                                                   {"emif_clock_hz", emif_clock_hz},
                                                   {"emif_efficiency", emif_efficiency}};
  for (const auto& [name, v] : fields) {
    if (auto m = Positive(name, v); !m.empty()) return Status::Error(m);
  }
  const std::pair<const char*, double> non_negative[] = {{"loop_entry_cycles", loop_entry_cycles},
                                                         {"call_cycles", call_cycles},
                                                         {"l1d_miss_cycles", l1d_miss_cycles}};
  for (const auto& [name, v] : non_negative) {
    if (!std::isfinite(v) || v < 0)
      return Status::Error(std::string("dm642 timing model: ") + name + " must be >= 0");
  }
  if (emif_efficiency > 1) return Status::Error("dm642 timing model: emif_efficiency must be <= 1");
  if (l1d_bytes > l2_bytes)
    return Status::Error("dm642 timing model: l1d_bytes must not exceed l2_bytes");
  return Status::Ok();
}

double Options::SdramBytesPerCycle() const {
  return emif_bus_bytes * emif_clock_hz * emif_efficiency / cpu_clock_hz;
}

double KernelTime::ms(const Options& options) const {
  return cycles() / options.cpu_clock_hz * 1e3;
}

double ResourceBound(const UnitOps& o) {
  const double u = kUnitsPerClass;
  return std::max({o.l / u, o.s / u, o.m / u, o.d / u, (o.l + o.s + o.ls) / (2 * u),
                   (o.l + o.s + o.ls + o.d + o.lsd) / (3 * u)});
}

int64_t InitiationInterval(const LoopSpec& loop) {
  return std::max<int64_t>(
      1, static_cast<int64_t>(Ceil(std::max(ResourceBound(loop.ops), loop.recurrence_cycles))));
}

double LoopCycles(const LoopSpec& loop, int64_t items_per_entry, int64_t entries,
                  const Options& options) {
  if (items_per_entry <= 0 || entries <= 0) return 0;
  const double iterations = Ceil(static_cast<double>(items_per_entry) / loop.items_per_iteration);
  return static_cast<double>(entries) *
         (iterations * static_cast<double>(InitiationInterval(loop)) + options.loop_entry_cycles);
}

double SdramCycles(const Traffic& t, const Options& o) {
  const double bytes =
      t.footprint_bytes > o.l2_bytes ? t.read_bytes + t.written_bytes : t.cold_read_bytes;
  return bytes / o.SdramBytesPerCycle();
}

double L1dMissCycles(const Traffic& t, const Options& o) {
  if (t.footprint_bytes <= o.l1d_bytes) return 0;
  return Ceil(t.read_bytes / o.l1d_line_bytes) * o.l1d_miss_cycles;
}

KernelTime FrameDifferenceTime(int64_t width, int64_t height, const Options& o) {
  const double n = static_cast<double>(width * height);
  return Make("frame differencing",
              LoopCycles(kFrameDifference, width * height, 1, o) + o.call_cycles,
              {.read_bytes = 2 * n, .written_bytes = n, .footprint_bytes = 3 * n}, o);
}

KernelTime ApproxMedianTime(int64_t width, int64_t height, const Options& o) {
  const double n = static_cast<double>(width * height);
  return Make("approximated median",
              LoopCycles(kApproxMedian, width * height, 1, o) + o.call_cycles,
              {.read_bytes = 2 * n, .written_bytes = 2 * n, .footprint_bytes = 3 * n}, o);
}

KernelTime PackMaskTime(int64_t width, int64_t height, const Options& o) {
  const double n = static_cast<double>(width * height);
  const double bits = 4.0 * static_cast<double>(MaskWords(width) * height);
  const double compute =
      LoopCycles(kPack, 32, MaskWords(width) * height, o) + height * o.call_cycles;
  return Make("pack mask", compute,
              {.read_bytes = n, .written_bytes = bits, .footprint_bytes = n + bits}, o);
}

KernelTime UnpackMaskTime(int64_t width, int64_t height, const Options& o) {
  const double n = static_cast<double>(width * height);
  const double bits = 4.0 * static_cast<double>(MaskWords(width) * height);
  return Make("unpack mask", LoopCycles(kUnpack, width, height, o) + height * o.call_cycles,
              {.read_bytes = bits, .written_bytes = n, .footprint_bytes = n + bits}, o);
}

KernelTime Morphology3x3Time(int64_t width, int64_t height, const Options& o) {
  const double bits = 4.0 * static_cast<double>(MaskWords(width) * height);
  const double compute = LoopCycles(kMorphology, MaskWords(width) * 32, height, o) + o.call_cycles;
  return Make("erode/dilate 3x3", compute,
              {.read_bytes = bits, .written_bytes = bits, .footprint_bytes = 2 * bits}, o);
}

KernelTime ComponentsTime(int64_t width, int64_t height, int64_t runs, const Options& o) {
  const double bits = 4.0 * static_cast<double>(MaskWords(width) * height);
  const double compute = LoopCycles(kComponentScan, MaskWords(width) * 32, height, o) +
                         static_cast<double>(runs) * o.component_run_cycles + o.call_cycles;
  // Runs are 20-byte records (dm642_run), written then read by the union pass.
  const double run_bytes = 20.0 * static_cast<double>(runs);
  return Make("components", compute,
              {.read_bytes = bits + run_bytes,
               .written_bytes = run_bytes,
               .footprint_bytes = bits + run_bytes},
              o);
}

KernelTime MomentsTime(int64_t box_width, int64_t box_height, int64_t runs, int64_t set_pixels,
                       const Options& o) {
  const double n = static_cast<double>(box_width * box_height);
  const double compute =
      RawMomentsCycles(box_width, box_height, runs, set_pixels, o) + CentralAndTiltCycles(o);
  return Make("moments + tilt", compute, {.read_bytes = n, .footprint_bytes = n}, o);
}

KernelTime ZernikeTime(int64_t box_width, int64_t box_height, int64_t runs, int64_t set_pixels,
                       const Options& o) {
  constexpr int64_t kGrid = 64, kCells = 807, kMoments = 49;
  const double box = static_cast<double>(box_width * box_height);
  double c = RawMomentsCycles(box_width, box_height, runs, set_pixels, o) + CentralAndTiltCycles(o);
  // MakeDisk: q/r split and rounded divisions (6), isqrt, 32 / R.
  c += 6 * o.divide40_cycles + o.isqrt40_cycles;
  c += LoopCycles(kGridClear, kGrid * kGrid, 1, o);
  // Splat: per box row the dy test and GridPos (two 40-bit products); per set
  // pixel dx^2 and GridPos (two 40-bit products), four MPY weights and four
  // grid read-modify-writes that may alias (the recurrence), ~10 scalar.
  c += LoopCycles(kSplatScan, box_width, box_height, o) +
       static_cast<double>(box_height) * (2 * o.multiply40_cycles + 10) +
       static_cast<double>(set_pixels) *
           (2 * o.multiply40_cycles + 4 * o.load_add_store_cycles + 10);
  c += LoopCycles(kFold, kCells, 1, o);
  // Magnitudes: two table sums per moment, then two ScaleQ15 (q/r split and a
  // rounded division: 4 routine calls each), re^2 + im^2, isqrt.
  c += LoopCycles(kZernikeMac, kCells, kMoments, o) +
       kMoments * (8 * o.divide40_cycles + 2 * o.multiply40_cycles + o.isqrt40_cycles);
  c += o.call_cycles;
  // Tables (dm642/zernike.h): 158,172 B of Q15, the cell list, the grid.
  const double tables = 158172 + 1614, grid = 4.0 * kGrid * kGrid, fold = 4.0 * 4 * kCells;
  return Make("Zernike n<=12", c,
              {.read_bytes = box + tables + grid + fold,
               .written_bytes = grid + fold,
               .footprint_bytes = box + tables + grid + fold},
              o);
}

KernelTime PoseLookupTime(int64_t entries, int64_t length, const Options& o) {
  // Per entry: the distance loop, then compare and select (~5 cycles).
  const double compute = LoopCycles(kPoseDistance, length, entries, o) +
                         5.0 * static_cast<double>(entries) + o.call_cycles;
  const double table = 2.0 * static_cast<double>(entries * length);
  return Make("pose look-up", compute, {.read_bytes = table, .footprint_bytes = table}, o);
}

KernelTime MeanShiftTime(int64_t window_width, int64_t window_height, int64_t iterations,
                         int64_t bins, const Options& o) {
  const double window = static_cast<double>(window_width * window_height);
  // Per iteration: the weight moments (per row one 40-bit product s0 * y),
  // two Shift() rounded divisions by reciprocal, clamps.
  double c =
      static_cast<double>(iterations) *
      (LoopCycles(kWindowMoments, window_width, window_height, o) +
       static_cast<double>(window_height) * (o.multiply40_cycles + 4) +
       2 * o.reciprocal_divide_cycles + 20);
  // Candidate histogram: clear 256 counts, the recurrence-bound pixel loop.
  c += LoopCycles(kGridClear, 256, 1, o) +
       LoopCycles(HistogramLoop(o), window_width, window_height, o);
  // Bhattacharyya: per bin a product and an isqrt; the total's isqrt; one
  // rounded division by reciprocal.
  c += static_cast<double>(bins) * (2 * o.multiply40_cycles + o.isqrt40_cycles) + o.isqrt40_cycles +
       o.reciprocal_divide_cycles + o.call_cycles;
  // The window starts in SDRAM (the captured frame); after the first pass it
  // is in L2. The weights (256 B) and counts (1 KB) stay in L1D.
  return Make("mean shift", c,
              {.read_bytes = window * static_cast<double>(iterations + 1),
               .footprint_bytes = window + 256 + 1024,
               .cold_read_bytes = window},
              o);
}

KernelTime Sobel3x3Time(int64_t width, int64_t height, const Options& o) {
  const double n = static_cast<double>(width * height);
  const int64_t lines = std::max<int64_t>(0, height - 2);
  const double compute = LoopCycles(kSobel, width - 2, lines, o) + lines * o.call_cycles;
  // Each line is fetched once from SDRAM; its three uses hit the caches.
  return Make("Sobel 3x3", compute, {.read_bytes = n, .written_bytes = n, .footprint_bytes = 2 * n},
              o);
}

KernelTime Median3x3Time(int64_t width, int64_t height, const Options& o) {
  const double n = static_cast<double>(width * height);
  const int64_t lines = std::max<int64_t>(0, height - 2);
  const double compute = LoopCycles(kMedian, width - 2, lines, o) + lines * o.call_cycles;
  return Make("median 3x3", compute,
              {.read_bytes = n, .written_bytes = n, .footprint_bytes = 2 * n}, o);
}

Status LeaderFrame::Validate() const {
  const std::pair<const char*, int64_t> fields[] = {
      {"width", width},
      {"height", height},
      {"box_width", box_width},
      {"box_height", box_height},
      {"pose_entries", pose_entries},
      {"pose_vector_length", pose_vector_length},
      {"window_width", window_width},
      {"window_height", window_height},
      {"mean_shift_iterations", mean_shift_iterations},
      {"histogram_bins", histogram_bins}};
  for (const auto& [name, v] : fields) {
    if (v <= 0)
      return Status::Error(std::string("dm642 leader frame: ") + name + " must be positive");
  }
  if (mask_runs < 0 || box_runs < 0 || object_pixels < 0)
    return Status::Error("dm642 leader frame: mask_runs, box_runs, object_pixels must be >= 0");
  if (box_width > width || box_height > height || window_width > width || window_height > height)
    return Status::Error("dm642 leader frame: box and window must fit the frame");
  if (object_pixels > box_width * box_height)
    return Status::Error("dm642 leader frame: object_pixels exceeds the box");
  if (box_runs > mask_runs) return Status::Error("dm642 leader frame: box_runs exceeds mask_runs");
  return Status::Ok();
}

StatusOr<FrameTime> PredictLeaderFrame(const LeaderFrame& f, const Options& o) {
  if (Status s = o.Validate(); !s.ok()) return s;
  if (Status s = f.Validate(); !s.ok()) return s;
  FrameTime t;
  t.kernels = {
      ApproxMedianTime(f.width, f.height, o),
      PackMaskTime(f.width, f.height, o),
      Morphology3x3Time(f.width, f.height, o),
      Morphology3x3Time(f.width, f.height, o),
      ComponentsTime(f.width, f.height, f.mask_runs, o),
      UnpackMaskTime(f.width, f.box_height, o),
      MomentsTime(f.box_width, f.box_height, f.box_runs, f.object_pixels, o),
      ZernikeTime(f.box_width, f.box_height, f.box_runs, f.object_pixels, o),
      PoseLookupTime(f.pose_entries, f.pose_vector_length, o),
      MeanShiftTime(f.window_width, f.window_height, f.mean_shift_iterations, f.histogram_bins, o)};
  t.kernels[2].name = "erode 3x3";
  t.kernels[3].name = "dilate 3x3";
  for (const KernelTime& k : t.kernels) t.total_cycles += k.cycles();
  t.total_ms = t.total_cycles / o.cpu_clock_hz * 1e3;
  return t;
}

}  // namespace uavtb::perception::dm642

// A static timing model of the DM642 kernels (perception/dm642) on the C64x
// core at 600 MHz: what each kernel call and the leader pipeline's frame
// would take on the board, predicted from the code as it is written.
//
// Compute: each inner loop is a software-pipelined loop whose initiation
// interval (II, cycles per iteration) is the larger of its resource bound
// and its loop-carried recurrence, rounded up to a whole cycle as the
// modulo scheduler does (SPRU198 sec. 5.2, "resource bound"). The resource
// bound counts the operations one iteration issues on the eight functional
// units (SPRU732 sec. 2): two each of .L, .S, .M, .D; operations that can go
// to several unit kinds (AND, ADD2, MV ...) are counted in the classes that
// may take them, so the bound is the max of
//   m / 2, d / 2, l / 2, s / 2, (l + s + ls) / 4, (l + s + ls + d + lsd) / 6
// (the eight-wide issue limit, all ops / 8, never exceeds the larger of the
// .M and the .L/.S/.D bounds, so it is implied).
// A loop also pays a prologue/epilogue per entry; calls and scalar glue pay
// fixed costs; divisions and 40-bit square roots are run-time routines.
// Memory: bytes a call moves from SDRAM when its working set exceeds L2,
// at an effective EMIF bandwidth, plus L1D line misses for data read from
// beyond L1D. The terms add (no overlap of stalls with compute is assumed).
// Cross-path limits, register pressure and bank conflicts are not modelled.
//
// Host code, floating point allowed (library uavtb_dm642_host).
#ifndef UAVTB_PERCEPTION_DM642_TIMING_MODEL_H_
#define UAVTB_PERCEPTION_DM642_TIMING_MODEL_H_

#include <cstdint>
#include <string>
#include <vector>

#include "uavtb/core/status.h"

namespace uavtb::perception::dm642 {

// Every figure the model uses. "SPRU..." cites the TI document the figure
// comes from; "assumed" marks an estimate that no document fixes.
struct Options {
  // C64x core clock of the DM642-600 (SPRS200, DM642 data sheet).
  double cpu_clock_hz = 600e6;
  // Software-pipelined loop: prologue + epilogue + the branch around it per
  // entry, roughly (stages - 1) x II for the short loops here. Assumed.
  double loop_entry_cycles = 12;
  // Function call and return, argument set-up, the scalar code around a
  // kernel's loops. Assumed (a B3 return has 5 delay slots, SPRU732).
  double call_cycles = 20;
  // 32-bit division (__divi/__divu/__remi): no divide instruction, a
  // conditional-subtract loop in the run-time library. Assumed ~40 cycles.
  double divide32_cycles = 40;
  // 40-bit long division or remainder (__divli/__remli). Assumed, 2.5 x the
  // 32-bit routine for the wider operand.
  double divide40_cycles = 100;
  // Assumed: dm642_divide_by_reciprocal (mean shift): table load (LDH, 4
  // delay slots), normalise (LMBD), the Newton step's two products, the
  // quotient's product and one or two multiply-and-compare corrections.
  double reciprocal_divide_cycles = 30;
  // dm642_isqrt40: up to 20 dependent digit steps of ~4 cycles. Assumed.
  double isqrt40_cycles = 90;
  // A 40-bit product of two ints (no 32 x 32 multiply on the C64x; built
  // from 16 x 16 MPY/MPYHL/MPYLH plus shifts and adds), as a scalar
  // sequence. Assumed.
  double multiply40_cycles = 8;
  // A read-modify-write (LDW, ADD, STW) whose next load may alias the
  // store (histogram bins, grid splats): LDW's 4 delay slots + ADD + the
  // store before the next load. The loop-carried recurrence. Assumed.
  double load_add_store_cycles = 7;
  // Connected components, per run (components.c): two NextBit set-ups
  // (_lmbd, w & -w), the run record, one Union with path halving, the
  // box pass. Assumed from the code's scalar path.
  double component_run_cycles = 60;
  // Unified L2 SRAM/cache (SPRS200): a working set above this is streamed
  // from SDRAM.
  double l2_bytes = 256.0 * 1024;
  // L1D: 16 KB, 64-byte lines, read-allocate (SPRU610).
  double l1d_bytes = 16.0 * 1024;
  double l1d_line_bytes = 64;
  // Stall per L1D read miss served by L2 (SPRU610 quotes about 6 cycles for
  // an isolated miss; consecutive misses pipeline to fewer). Per line.
  double l1d_miss_cycles = 6;
  // EMIFA: 64-bit SDRAM interface at 133 MHz (SPRS200) = 1064 MB/s peak.
  double emif_bus_bytes = 8;
  double emif_clock_hz = 133e6;
  // Share of peak the SDRAM delivers to L2 line fills and write-backs (row
  // activations, refresh, read/write turnaround, the video ports' EDMA
  // traffic on the same bus). Assumed.
  double emif_efficiency = 0.5;

  Status Validate() const;
  // Effective SDRAM bandwidth in bytes per CPU cycle.
  double SdramBytesPerCycle() const;
};

// Operations one loop iteration issues, by the units that can execute them
// (SPRU732 table 3-2 / sec. 5 per instruction): l only on .L (SUBABS4,
// MINU4, MAXU4, ADD4, SUB4, MAX2, LMBD, 40-bit ADD); s only on .S (CMPGTU4,
// SPACKU4, SHL, SHRU, branches); m on .M (MPY*, MPYU4, XPND4, DOTP*);
// d on .D (LDB/LDH/LDW/LDNW/LDDW, ST*); ls on .L or .S; lsd on .L, .S or
// .D (ADD, SUB, AND, OR, ADD2, SUB2, MV).
struct UnitOps {
  double l = 0, s = 0, m = 0, d = 0, ls = 0, lsd = 0;
};

// One software-pipelined inner loop as written: items (pixels, cells,
// words) per iteration, the operations per iteration and the loop-carried
// recurrence in cycles per iteration (0 if none binds).
struct LoopSpec {
  double items_per_iteration = 1;
  UnitOps ops;
  double recurrence_cycles = 0;
};

// The resource bound of one iteration (fractional cycles).
double ResourceBound(const UnitOps& ops);
// II: max(resource bound, recurrence) rounded up to a whole cycle.
int64_t InitiationInterval(const LoopSpec& loop);
// Cycles of `entries` executions of a loop over `items_per_entry` items
// each: entries x (ceil(items / items_per_iteration) x II + loop_entry).
double LoopCycles(const LoopSpec& loop, int64_t items_per_entry, int64_t entries,
                  const Options& options);

// Data one call touches.
struct Traffic {
  double read_bytes = 0;       // bytes read once each
  double written_bytes = 0;    // bytes written once each
  double footprint_bytes = 0;  // distinct bytes the call touches
  double cold_read_bytes = 0;  // bytes read from SDRAM even when the footprint fits L2
};
// SDRAM cycles: (read + written) / bandwidth when the footprint exceeds
// L2, else cold_read / bandwidth (data that starts in SDRAM: a captured
// frame).
double SdramCycles(const Traffic& traffic, const Options& options);
// L1D cycles: read lines x miss stall when the footprint exceeds L1D,
// else 0 (written data does not allocate in L1D).
double L1dMissCycles(const Traffic& traffic, const Options& options);

// Predicted time of one kernel (or a group of calls of it).
struct KernelTime {
  std::string name;
  double compute_cycles = 0;
  double memory_cycles = 0;  // SDRAM + L1D stalls
  double cycles() const { return compute_cycles + memory_cycles; }
  double ms(const Options& options) const;
};

// Per kernel (perception/dm642/*.h), for the sizes given. Frame kernels
// take width x height; the byte mask/grey planes are 1 byte a pixel, packed
// masks dm642_mask_words(width) words a row.
KernelTime FrameDifferenceTime(int64_t width, int64_t height, const Options& options);
KernelTime ApproxMedianTime(int64_t width, int64_t height, const Options& options);
KernelTime PackMaskTime(int64_t width, int64_t height, const Options& options);
KernelTime UnpackMaskTime(int64_t width, int64_t height, const Options& options);
KernelTime Morphology3x3Time(int64_t width, int64_t height, const Options& options);
// `runs`: horizontal runs of set pixels in the mask (components.h).
KernelTime ComponentsTime(int64_t width, int64_t height, int64_t runs, const Options& options);
// Raw (binary, run-based) + central moments + tilt over a box with `runs`
// runs of `set_pixels` set pixels in all.
KernelTime MomentsTime(int64_t box_width, int64_t box_height, int64_t runs, int64_t set_pixels,
                       const Options& options);
// Zernike magnitudes n <= 12 over a box with `set_pixels` inside the disk.
KernelTime ZernikeTime(int64_t box_width, int64_t box_height, int64_t runs, int64_t set_pixels,
                       const Options& options);
// Nearest entry of a pose table of `entries` Q15 vectors of `length`
// (sum of squared differences, 40-bit): no dm642 kernel yet; written as it
// would be (LDH, LDH, SUB, MPY, ADD per component). Assumed.
KernelTime PoseLookupTime(int64_t entries, int64_t length, const Options& options);
// Mean shift: `iterations` window-moment passes over w x h, then the
// candidate histogram and the Bhattacharyya coefficient over `bins`.
KernelTime MeanShiftTime(int64_t window_width, int64_t window_height, int64_t iterations,
                         int64_t bins, const Options& options);
KernelTime Sobel3x3Time(int64_t width, int64_t height, const Options& options);
KernelTime Median3x3Time(int64_t width, int64_t height, const Options& options);

// What one frame of the leader pipeline holds. Defaults: the testbed's
// leader camera (640 x 480, scenarios/leader_follower.yaml; the paper does
// not say which size ran on the board: assumed) and the bench_dm642 scene
// (leader box 101 x 61, window 120 x 80).
struct LeaderFrame {
  int64_t width = 640, height = 480;
  int64_t mask_runs = 400;  // leader ~60 rows x 1-3 runs + ~300 specks: assumed
  int64_t box_width = 101, box_height = 61;
  int64_t box_runs = 90;            // runs inside the leader's box: assumed
  int64_t object_pixels = 2600;     // set pixels of the leader (bench mask)
  int64_t pose_entries = 343;       // Database-2 (docs/leader.md)
  int64_t pose_vector_length = 49;  // Zernike magnitudes n <= 12
  int64_t window_width = 120, window_height = 80;
  int64_t mean_shift_iterations = 4;  // assumed mean; cv::meanShift stops earlier on convergence
  int64_t histogram_bins = 16;        // bin_shift 4 (dm642/mean_shift.h)
  Status Validate() const;
};

// The paper's figure for the whole pipeline on the board.
inline constexpr double kPaperLeaderFrameMs = 67.3;

struct FrameTime {
  std::vector<KernelTime> kernels;  // in pipeline order
  double total_cycles = 0;
  double total_ms = 0;
};

// Approximated median, pack, opening (erode + dilate), components, unpack of
// the box, moments + tilt, Zernike, pose look-up, mean shift. The
// stabiliser (float, on the host in the testbed) is not modelled.
StatusOr<FrameTime> PredictLeaderFrame(const LeaderFrame& frame, const Options& options);

}  // namespace uavtb::perception::dm642

#endif  // UAVTB_PERCEPTION_DM642_TIMING_MODEL_H_

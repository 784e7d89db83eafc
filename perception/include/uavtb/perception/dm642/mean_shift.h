/* Mean shift tracking step on the DM642 for grey frames: the fixed-point
 * twin of track/mean_shift_tracker.h on CV_8UC1 frames (histogram of grey
 * levels, back-projection scaled so the largest bin is 255, cv::meanShift's
 * iteration, the Bhattacharyya coefficient).
 *
 * Model: counts of the box's grey levels in 256 >> bin_shift bins (bin =
 * v >> bin_shift), and the back-projection weight of each grey level,
 * round(255 count / largest count) (U8).
 *
 * Step, as cv::meanShift: the window's moments of the weights (m00, m10, m01
 * in 40 bits, relative to the window), the shift round(m10 / m00 - w / 2)
 * (and for y) rounded to nearest with ties toward +inf (cvRound rounds them
 * to even: the two can differ by 1 px on exact ties), the window clamped to
 * the frame; stop when it does not move, when m00 = 0, or after
 * max_iterations. No division routine: every quotient (the shifts, the
 * weights, rho) is dm642_divide_by_reciprocal's.
 *
 * Similarity: rho = sum_u sqrt(c_u q_u) / sqrt(C Q) over candidate counts c
 * and model counts q (C, Q their sums), each root an integer square root of
 * the product scaled by 2^6 (Q3), the ratio rounded into Q15 (32768 = 1).
 * Within 1e-3 of the float coefficient for boxes of 100 pixels or more.
 */
#ifndef UAVTB_PERCEPTION_DM642_MEAN_SHIFT_H_
#define UAVTB_PERCEPTION_DM642_MEAN_SHIFT_H_

#include "uavtb/perception/dm642/c64x.h"
#include "uavtb/perception/dm642/fixed_point.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct dm642_rect {
  int32_t x, y, width, height;
} dm642_rect;

typedef struct dm642_mean_shift_model {
  int32_t bin_shift; /* 0..7: 256 >> bin_shift bins */
  uint32_t counts[256];
  uint32_t total;
  dm642_u8 weight[256]; /* per grey level */
} dm642_mean_shift_model;

/* floor(n / d) for 0 < d < 2^30 and |n| < 2^38 without the run-time divide
 * routine (the C64x has no divide instruction): a 256-entry table of Q16
 * reciprocals of the divisor's leading nine bits, one Newton step, the
 * quotient from n's 22 leading bits, then exact multiply-and-compare
 * corrections (at most |q| 2^-14 + 2). Equal to C's floor division. */
dm642_l40 dm642_divide_by_reciprocal(dm642_l40 n, dm642_l40 d);

/* Builds the model from `box` (inside the frame, at most 65536 pixels) of a
 * width x height frame. 0; DM642_ERR_DOMAIN for a box outside the frame, too
 * large, or a bin_shift outside 0..7. */
int32_t dm642_mean_shift_init(const dm642_u8* DM642_RESTRICT frame, int32_t stride, int32_t width,
                              int32_t height, dm642_rect box, int32_t bin_shift,
                              dm642_mean_shift_model* DM642_RESTRICT model);

/* Moves `window` (inside the frame, its size kept) by mean shift; returns the
 * iterations done and writes rho in Q15 for the final window. */
int32_t dm642_mean_shift_track(const dm642_u8* DM642_RESTRICT frame, int32_t stride, int32_t width,
                               int32_t height, const dm642_mean_shift_model* DM642_RESTRICT model,
                               int32_t max_iterations, dm642_rect* DM642_RESTRICT window,
                               int32_t* DM642_RESTRICT rho_q15);

/* The same with a plane of usable pixels (`usable`, 0x00 or 0xFF, rows
 * `stride` bytes apart as the frame's): the others are left out of every
 * histogram and weigh 0 in the window's moments, as the float tracker's
 * hue pixels of too low a saturation or value (its mask). A feature plane of
 * hue scaled to 0..255 (h 256 / 180) with 256 >> bin_shift bins gives the
 * float tracker's bins over hue 0..180. Init: DM642_ERR_EMPTY when no pixel
 * of the box is usable. A null `usable` is the unmasked version. */
int32_t dm642_mean_shift_init_masked(const dm642_u8* DM642_RESTRICT frame,
                                     const dm642_u8* DM642_RESTRICT usable, int32_t stride,
                                     int32_t width, int32_t height, dm642_rect box,
                                     int32_t bin_shift, dm642_mean_shift_model* DM642_RESTRICT model);
int32_t dm642_mean_shift_track_masked(const dm642_u8* DM642_RESTRICT frame,
                                      const dm642_u8* DM642_RESTRICT usable, int32_t stride,
                                      int32_t width, int32_t height,
                                      const dm642_mean_shift_model* DM642_RESTRICT model,
                                      int32_t max_iterations, dm642_rect* DM642_RESTRICT window,
                                      int32_t* DM642_RESTRICT rho_q15);

#ifdef __cplusplus
}
#endif

#endif /* UAVTB_PERCEPTION_DM642_MEAN_SHIFT_H_ */

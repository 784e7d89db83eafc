/* Background subtraction on the DM642: frame differencing and the
 * approximated median filter (McFarlane and Schofield 1995) over U8 rows,
 * four pixels per 32-bit word (b0 = the leftmost pixel). The fixed-point
 * twins of bgsub/frame_difference.cc and bgsub/approx_median.cc for a static
 * camera (no ego warp): for the same frames their masks and background are
 * identical, bit for bit.
 *
 * Each function processes n pixels, any n >= 0 (the last n % 4 one by one);
 * pointers need no alignment. mask[i] = 255 (foreground) or 0.
 */
#ifndef UAVTB_PERCEPTION_DM642_BGSUB_H_
#define UAVTB_PERCEPTION_DM642_BGSUB_H_

#include "uavtb/perception/dm642/fixed_point.h"

#ifdef __cplusplus
extern "C" {
#endif

/* mask = |grey - prev| > threshold ? 255 : 0 (_subabs4, _cmpgtu4, _xpnd4). */
void dm642_frame_difference(const dm642_u8* DM642_RESTRICT grey,
                            const dm642_u8* DM642_RESTRICT prev, dm642_u8* DM642_RESTRICT mask,
                            int32_t n, dm642_u8 threshold);

/* One approximated-median step: mask = |grey - B| > threshold ? 255 : 0,
 * then B += 1 where grey > B and B -= 1 where grey < B (B in place). */
void dm642_approx_median_step(const dm642_u8* DM642_RESTRICT grey,
                              dm642_u8* DM642_RESTRICT background, dm642_u8* DM642_RESTRICT mask,
                              int32_t n, dm642_u8 threshold);

/* diff = |grey - prev| per pixel (_subabs4): the difference image the
 * leader pipeline's silhouette is weighted by (dm642/coverage.h). */
void dm642_abs_difference(const dm642_u8* DM642_RESTRICT grey, const dm642_u8* DM642_RESTRICT prev,
                          dm642_u8* DM642_RESTRICT diff, int32_t n);

#ifdef __cplusplus
}
#endif

#endif /* UAVTB_PERCEPTION_DM642_BGSUB_H_ */

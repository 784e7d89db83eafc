/* 3 x 3 Sobel magnitude and 3 x 3 median on the DM642, one output line per
 * call, as TI IMGLIB's IMG_sobel_3x3_8 and IMG_median_3x3_8 compute them
 * (our own code): U8 in, U8 out, four pixels per iteration.
 *
 * A call reads three input lines of `width` pixels (above, row, below: the
 * lines y - 1, y, y + 1) and writes out[x] for 1 <= x <= width - 2, the
 * pixels whose 3 x 3 neighbourhood lies inside the lines. out[0] and
 * out[width - 1] are not written (IMGLIB leaves edge pixels undefined); the
 * caller does not call it for the first and last image rows. width >= 3.
 *
 * Sobel: H = (below[x-1] + 2 below[x] + below[x+1]) - (above[x-1] + 2
 * above[x] + above[x+1]), V = the same across columns x + 1 and x - 1;
 * out = min(|H| + |V|, 255). Equal to saturate(|dx| + |dy|) of cv::Sobel
 * (ksize 3) on interior pixels.
 *
 * Median: the median of the nine pixels, equal to cv::medianBlur (ksize 3)
 * on interior pixels.
 */
#ifndef UAVTB_PERCEPTION_DM642_FILTERS_H_
#define UAVTB_PERCEPTION_DM642_FILTERS_H_

#include "uavtb/perception/dm642/fixed_point.h"

#ifdef __cplusplus
extern "C" {
#endif

void dm642_sobel_3x3_line(const dm642_u8* DM642_RESTRICT above, const dm642_u8* DM642_RESTRICT row,
                          const dm642_u8* DM642_RESTRICT below, dm642_u8* DM642_RESTRICT out,
                          int32_t width);

void dm642_median_3x3_line(const dm642_u8* DM642_RESTRICT above, const dm642_u8* DM642_RESTRICT row,
                           const dm642_u8* DM642_RESTRICT below, dm642_u8* DM642_RESTRICT out,
                           int32_t width);

#ifdef __cplusplus
}
#endif

#endif /* UAVTB_PERCEPTION_DM642_FILTERS_H_ */

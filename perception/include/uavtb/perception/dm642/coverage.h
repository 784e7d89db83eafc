/* The coverage-weighted silhouette of a blob on the DM642: the fixed-point
 * twin of the float leader pipeline's blob measure
 * (perception/src/leader_moments_pipeline_segment.cc, MakeBlob).
 *
 * Over a region (the blob's box grown by 3 px), with `member` the blob's
 * pixels (nonzero) and `diff` = |I - B|:
 *   grown    = member dilated by a 3 x 3 square (outside the region clear),
 *   interior = member eroded by a 3 x 3 square (outside the region clear),
 *   contrast = the largest diff of member pixels within the 5 x 5 square
 *              around a pixel (outside the region left out),
 *   weight   = 1 on interior pixels; elsewhere on grown pixels
 *              min(1, diff / contrast), 0 where contrast = 0; 0 off grown.
 * A pixel half covered differs by half the local contrast, so the area and
 * the centroid are not biased by where a threshold cut the anti-aliased
 * rim. Weights are in Q8 (256 = 1): diff x round(2^16 / contrast) from a
 * reciprocal table, + 2^7, >> 8, clamped to 256 (no division per pixel).
 * The half mask (weight >= 1/2) is decided exactly, 2 diff >= contrast, so
 * it equals the float version's.
 */
#ifndef UAVTB_PERCEPTION_DM642_COVERAGE_H_
#define UAVTB_PERCEPTION_DM642_COVERAGE_H_

#include "uavtb/perception/dm642/fixed_point.h"
#include "uavtb/perception/dm642/moments.h" /* DM642_ERR_DOMAIN */

#ifdef __cplusplus
extern "C" {
#endif

/* table[c] = round(2^16 / c) (ties up) for c = 1..255 in UQ16.16, table[0] =
 * 0: 255 run-time divisions, once (on the board a constant table). */
void dm642_reciprocal_table_q16(uint32_t table[256]);

typedef struct dm642_coverage {
  int32_t area_q8;     /* sum of the weights, Q8 pixels */
  int32_t cx_q8;       /* centroid relative to the region's top-left pixel, */
  int32_t cy_q8;       /* Q8, rounded to nearest (0 when area_q8 = 0) */
  int32_t x0, y0;      /* tight box of the half mask, region pixels; */
  int32_t x1, y1;      /* x1 < x0 when it is empty */
} dm642_coverage;

/* width x height region, rows `stride` bytes apart for all three planes
 * (half included, written 255 / 0 everywhere in the region); width, height
 * in 1..1024 (the area in Q8 then stays below 2^28 and its first moments
 * below 2^38); `reciprocal` from dm642_reciprocal_table_q16; `scratch`
 * holds 3 width height bytes. 0, or DM642_ERR_DOMAIN for a size outside
 * 1..1024. */
int32_t dm642_blob_coverage(const dm642_u8* DM642_RESTRICT diff,
                            const dm642_u8* DM642_RESTRICT member, int32_t stride, int32_t width,
                            int32_t height, const uint32_t* DM642_RESTRICT reciprocal,
                            dm642_u8* DM642_RESTRICT half, dm642_u8* DM642_RESTRICT scratch,
                            dm642_coverage* DM642_RESTRICT out);

#ifdef __cplusplus
}
#endif

#endif /* UAVTB_PERCEPTION_DM642_COVERAGE_H_ */

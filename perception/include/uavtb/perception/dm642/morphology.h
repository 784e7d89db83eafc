/* Binary masks on the DM642: packed one bit per pixel, 3 x 3 erosion and
 * dilation, and the packing itself.
 *
 * Packed layout. A row of `width` pixels takes dm642_mask_words(width)
 * 32-bit words; pixel x is bit (x % 32) of word x / 32 (bit 0 the least
 * significant: the leftmost pixel of a word). Rows follow each other with no
 * gap. Bits at x >= width are written 0 and ignored on input.
 *
 * The 3 x 3 operations are cv::erode / cv::dilate with a 3 x 3 rectangle and
 * OpenCV's default border (BORDER_CONSTANT with the morphology default
 * value): outside the image counts as set for erosion and as clear for
 * dilation, so the results are identical to OpenCV's on the unpacked mask.
 */
#ifndef UAVTB_PERCEPTION_DM642_MORPHOLOGY_H_
#define UAVTB_PERCEPTION_DM642_MORPHOLOGY_H_

#include "uavtb/perception/dm642/fixed_point.h"

#ifdef __cplusplus
extern "C" {
#endif

static inline int32_t dm642_mask_words(int32_t width) { return (width + 31) / 32; }

/* One row: bit x = (row[x] != 0). */
void dm642_pack_mask_row(const dm642_u8* DM642_RESTRICT row, int32_t width,
                         uint32_t* DM642_RESTRICT bits);
/* One row: row[x] = bit x ? 255 : 0. */
void dm642_unpack_mask_row(const uint32_t* DM642_RESTRICT bits, int32_t width,
                           dm642_u8* DM642_RESTRICT row);

/* dst = src eroded / dilated by a 3 x 3 square; whole packed images of
 * width x height (width, height >= 1). */
void dm642_erode_3x3(const uint32_t* DM642_RESTRICT src, uint32_t* DM642_RESTRICT dst,
                     int32_t width, int32_t height);
void dm642_dilate_3x3(const uint32_t* DM642_RESTRICT src, uint32_t* DM642_RESTRICT dst,
                      int32_t width, int32_t height);

/* dst (width / factor x height / factor, the remainders dropped) = 255
 * where at least half the factor x factor block of src is set, else 0: a
 * silhouette brought within a kernel's domain (the moments' 256 x 256) at
 * the cost of its finest detail. factor 1..16; 0, or -1 for bad sizes. */
int32_t dm642_decimate_mask(const dm642_u8* DM642_RESTRICT src, int32_t stride, int32_t width,
                            int32_t height, int32_t factor, dm642_u8* DM642_RESTRICT dst,
                            int32_t dst_stride);

#ifdef __cplusplus
}
#endif

#endif /* UAVTB_PERCEPTION_DM642_MORPHOLOGY_H_ */

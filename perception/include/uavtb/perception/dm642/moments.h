/* Image moments up to order 3 on the DM642, the fixed-point twin of
 * moments/moments.h: raw moments in 32- and 40-bit accumulators, central
 * moments, the principal-axis tilt through a CORDIC atan2 and the m00 scale
 * ratio.
 *
 * Coordinates as in moments.h: pixel (column c, row r) of the region is the
 * point (c, r), relative to the region's top-left pixel. A kernel sees one
 * region (the object's bounding box), not the frame: the central moments and
 * the tilt do not depend on where it lies.
 *
 * Domain. The totals are exact while they stay below 2^39, the 40-bit long's
 * range. With v the largest pixel weight, m_pq <= v S_p(W) S_q(H), S_k(n) =
 * sum_{i<n} i^k, the worst being m30 ~ v H W^4 / 4 (and m03):
 *   binary (v = 1): W, H <= 256 (m30 <= 2.73e11 < 2^39 = 5.50e11);
 *   grey (v = 255): W, H <= 96  (m30 <= 5.09e11).
 * m00, m10, m01 then fit 32 bits (at most 2.4e6, 1.1e8, 1.1e8) and are
 * accumulated in int32; the orders 2 and 3 in dm642_l40.
 */
#ifndef UAVTB_PERCEPTION_DM642_MOMENTS_H_
#define UAVTB_PERCEPTION_DM642_MOMENTS_H_

#include "uavtb/perception/dm642/c64x.h"
#include "uavtb/perception/dm642/fixed_point.h"

#ifdef __cplusplus
extern "C" {
#endif

/* f(x, y) = 1 where the pixel is nonzero, or its grey level 0..255. */
typedef enum dm642_pixel_weight {
  DM642_WEIGHT_BINARY = 0,
  DM642_WEIGHT_GREY = 1
} dm642_pixel_weight;

#define DM642_MAX_SIDE_BINARY 256
#define DM642_MAX_SIDE_GREY 96
#define DM642_ERR_DOMAIN (-3)
#define DM642_ERR_EMPTY (-4)

/* m_pq = sum x^p y^q f(x, y), exact integers. */
typedef struct dm642_raw_moments {
  int32_t m00, m10, m01;
  dm642_l40 m20, m11, m02, m30, m21, m12, m03;
} dm642_raw_moments;

/* Central moments mu_pq, 2 <= p + q <= 3, as L40 integers rounded to
 * nearest: each within 1 (0.625 by construction) of the exact value. The
 * centroid (m10 / m00, m01 / m00) in Q16, rounded to nearest. */
typedef struct dm642_central_moments {
  int32_t xc_q16, yc_q16;
  dm642_l40 mu20, mu11, mu02, mu30, mu21, mu12, mu03;
} dm642_central_moments;

/* Raw moments of a width x height U8 region whose rows are `stride` bytes
 * apart. 0, or DM642_ERR_DOMAIN when width or height is negative or beyond
 * the weight's domain (out is then zeroed). */
int32_t dm642_raw_moments_u8(const dm642_u8* DM642_RESTRICT image, int32_t stride, int32_t width,
                             int32_t height, dm642_pixel_weight weight,
                             dm642_raw_moments* DM642_RESTRICT out);

/* Central moments from raw ones. 0; DM642_ERR_EMPTY when m00 = 0;
 * DM642_ERR_DOMAIN when m00 > 65536 (the central step keeps m00^2 / 4 in 32
 * bits: every binary region, grey ones of small total weight). */
int32_t dm642_central_moments_from_raw(const dm642_raw_moments* DM642_RESTRICT raw,
                                       dm642_central_moments* DM642_RESTRICT out);

/* atan2(y, x) in Q29 radians, (-pi, pi] (pi = 1686629713), by 30 CORDIC
 * vectoring iterations after normalising (x, y) to 29 significant bits with
 * _lnorm. Exact on the axes (0, pi/2 = 843314856, pi, -pi/2; atan2(0, 0) =
 * 0); elsewhere the truncating shifts leave an error below 16 LSB (3e-8
 * rad), measured 1.4e-8 rad (dm642_moments_test.cc). */
dm642_q29 dm642_atan2_q29(dm642_l40 y, dm642_l40 x);

/* The tilt of the major principal axis in Q30 radians, (-pi/2, pi/2]:
 * 1/2 atan2(-2 mu11, mu20 - mu02), y up, with PrincipalAxisAngleRad's
 * quadrant rules (0 for an isotropic region): dm642_atan2_q29's value read
 * as Q30. The central moments' rounding (<= 0.625 each) moves it by at most
 * 0.9 / hypot(mu20 - mu02, 2 mu11) rad: 2e-3 rad for a 12 px silhouette,
 * 1e-6 rad for a 250 px one. */
dm642_q30 dm642_tilt_q30(const dm642_central_moments* m);

/* The scale m00(reference) / m00(observed) in UQ16.16, rounded to nearest,
 * saturated at 0xFFFFFFFF; 0 when observed is 0. Both below 2^22 (every m00
 * of the domain above); DM642_ERR_DOMAIN otherwise. */
int32_t dm642_scale_ratio_uq16(int32_t m00_reference, int32_t m00_observed,
                               dm642_uq16_16* DM642_RESTRICT ratio);

#ifdef __cplusplus
}
#endif

#endif /* UAVTB_PERCEPTION_DM642_MOMENTS_H_ */

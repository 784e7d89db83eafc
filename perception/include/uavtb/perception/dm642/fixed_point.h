/* Fixed-point formats of the DM642 kernels (perception/dm642).
 *
 * A format is named by its type: U8 an unsigned 8-bit grey level; Qn a
 * signed value with n fractional bits (Q15 in int16, Q29/Q30/Q31 in int32);
 * UQm.n an unsigned value with m integer and n fractional bits; L40 the
 * C64x's 40-bit `long` (see c64x.h), an integer unless a kernel says
 * otherwise. Rounding is floor (arithmetic shift) unless a function documents
 * round-to-nearest, which is always "+2^(n-1) then >> n" (ties toward +inf),
 * as TI's libraries do; a rounded division p / d is floor((2p + d) / 2d),
 * the same tie rule.
 *
 * C and C++ compatible; no floating point.
 */
#ifndef UAVTB_PERCEPTION_DM642_FIXED_POINT_H_
#define UAVTB_PERCEPTION_DM642_FIXED_POINT_H_

#include <stdint.h>

typedef uint8_t dm642_u8;
typedef int16_t dm642_q15;      /* value / 2^15, [-1, 1 - 2^-15] */
typedef int32_t dm642_q29;      /* value / 2^29, [-4, 4) */
typedef int32_t dm642_q30;      /* value / 2^30, [-2, 2) */
typedef int32_t dm642_q31;      /* value / 2^31, [-1, 1 - 2^-31] */
typedef uint32_t dm642_uq16_16; /* value / 2^16, [0, 65536) */

/* `restrict` for the kernel interfaces, which C++ (the tests) spells
 * __restrict. */
#ifdef __cplusplus
#define DM642_RESTRICT __restrict
#else
#define DM642_RESTRICT restrict
#endif

#endif /* UAVTB_PERCEPTION_DM642_FIXED_POINT_H_ */

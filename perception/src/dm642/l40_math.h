/* Division and square root on the 40-bit long, shared by the DM642 kernels
 * (private). Division is a run-time routine on the C64x (no divide
 * instruction); C's / truncates toward zero, as TI's does. */
#ifndef UAVTB_PERCEPTION_SRC_DM642_L40_MATH_H_
#define UAVTB_PERCEPTION_SRC_DM642_L40_MATH_H_

#include "uavtb/perception/dm642/c64x.h"

/* floor(p / d) for d > 0. */
static inline dm642_l40 dm642_floor_div(dm642_l40 p, dm642_l40 d) {
  const dm642_l40 q = p / d;
  return (p % d != 0 && p < 0) ? q - 1 : q;
}

/* p / d rounded to nearest, ties toward +inf, d > 0; 2 p + d must fit. */
static inline dm642_l40 dm642_round_div(dm642_l40 p, dm642_l40 d) {
  return dm642_floor_div(2 * p + d, 2 * d);
}

/* (v + 2^(k-1)) >> k for k >= 1, arithmetic: round to nearest, ties up. */
static inline dm642_l40 dm642_round_shr(dm642_l40 v, int32_t k) {
  return (v + ((dm642_l40)1 << (k - 1))) >> k;
}

/* floor(sqrt(v)) for 0 <= v < 2^39, digit by digit. */
static inline int32_t dm642_isqrt40(dm642_l40 v) {
  dm642_l40 result = 0, bit = (dm642_l40)1 << 38;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= result + bit) {
      v -= result + bit;
      result = (result >> 1) + bit;
    } else {
      result >>= 1;
    }
    bit >>= 2;
  }
  return (int32_t)result;
}

/* The number of significant bits of v >= 0 (0 for 0). */
static inline int32_t dm642_bit_length40(dm642_l40 v) { return 39 - (int32_t)_lnorm(v); }

#endif /* UAVTB_PERCEPTION_SRC_DM642_L40_MATH_H_ */

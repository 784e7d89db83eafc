/* C64x intrinsics for the DM642 kernels: the one header through which they
 * use them.
 *
 * Built by TI's compiler (_TMS320C6X defined) it includes <c6x.h> and the
 * intrinsics are the compiler's. Anywhere else it defines a portable
 * emulation of the same names in plain C (static inline, fixed-width types),
 * written from the instruction descriptions in TI's TMS320C64x/C64x+ DSP CPU
 * and Instruction Set Reference (SPRU732) and the C6000 Programmer's Guide
 * (SPRU198). Only C64x instructions are emulated; none of the C64x+ additions
 * (_ssub2, _mpy32, _cmpy, _dmv, _addsub, _ddotp4, _rpack2, the *ll forms).
 * The names are TI's, leading underscore included, so kernel source is the
 * same on both; they are reserved identifiers in standard C, which is why
 * this header is the only place that defines them.
 *
 * Conventions. Bytes are numbered b0 = bits 7..0 (least significant) to
 * b3 = bits 31..24, halves lo = bits 15..0 and hi = bits 31..16. "Signed" and
 * "unsigned" say how a byte or half is read. Control-register side effects
 * (the SAT bit of CSR) are not modelled.
 *
 * The 40-bit `long`. On the DM642's compiler `long` is 40 bits and a long
 * add wraps at bit 39. Here dm642_l40 is int64_t holding a sign-extended
 * 40-bit value; dm642_l40_wrap() reduces a 64-bit result modulo 2^40 into
 * that range and dm642_l40_add()/dm642_l40_mul() are the wrapping long
 * arithmetic (plain + and * on TI's compiler). Every dm642_l40 passed to an
 * intrinsic must already be in range.
 *
 * 64-bit results. _mpyu4 and _mpy2 write a register pair, a `double` in TI's
 * C; here a dm642_pair whose lo is the even (low) register and hi the odd
 * one, read with _lo() and _hi() as on TI.
 *
 * Loads: dm642_ld4/dm642_st4 move four bytes at any alignment, little-endian
 * (b0 = p[0]), as _mem4 does on the little-endian DM642.
 */
#ifndef UAVTB_PERCEPTION_DM642_C64X_H_
#define UAVTB_PERCEPTION_DM642_C64X_H_

#include <stdint.h>

#if defined(_TMS320C6X)

#include <c6x.h>

typedef long dm642_l40;
typedef double dm642_pair;
#define dm642_l40_wrap(v) ((dm642_l40)(v))
#define dm642_l40_add(a, b) ((dm642_l40)((a) + (b)))
#define dm642_l40_mul(a, b) ((dm642_l40)((a) * (b)))
#define dm642_ld4(p) ((uint32_t)_mem4((void*)(p)))
#define dm642_st4(p, v) (_mem4((void*)(p)) = (v))

#else /* portable emulation */

#include <string.h>

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "the C64x emulation loads words little-endian, as the DM642 does"
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef int64_t dm642_l40;
typedef struct dm642_pair {
  uint32_t lo; /* even register */
  uint32_t hi; /* odd register */
} dm642_pair;

#define DM642_L40_MAX ((int64_t)0x7FFFFFFFFF)
#define DM642_L40_MIN (-DM642_L40_MAX - 1)

/* v modulo 2^40, sign-extended from bit 39. */
static inline dm642_l40 dm642_l40_wrap(int64_t v) {
  const uint64_t low = (uint64_t)v & 0xFFFFFFFFFFull;
  return (low & 0x8000000000ull) ? (int64_t)(low | 0xFFFFFF0000000000ull) : (int64_t)low;
}
static inline dm642_l40 dm642_l40_add(dm642_l40 a, dm642_l40 b) { return dm642_l40_wrap(a + b); }
/* Wrapping product; |a * b| must stay below 2^63 (one factor a 32-bit int). */
static inline dm642_l40 dm642_l40_mul(dm642_l40 a, int64_t b) { return dm642_l40_wrap(a * b); }

static inline uint32_t dm642_ld4(const void* p) {
  uint32_t v;
  memcpy(&v, p, sizeof v);
  return v;
}
static inline void dm642_st4(void* p, uint32_t v) { memcpy(p, &v, sizeof v); }

/* Field access. */
static inline uint32_t dm642__ub(uint32_t a, int i) { return (a >> (8 * i)) & 0xFFu; }
static inline int32_t dm642__sb(uint32_t a, int i) {
  return (int32_t)(int8_t)(uint8_t)(a >> (8 * i));
}
static inline int32_t dm642__sl(uint32_t a) { return (int32_t)(int16_t)(uint16_t)a; }
static inline int32_t dm642__sh(uint32_t a) { return (int32_t)(int16_t)(uint16_t)(a >> 16); }
static inline uint32_t dm642__ul(uint32_t a) { return a & 0xFFFFu; }
static inline uint32_t dm642__uh(uint32_t a) { return a >> 16; }
static inline uint32_t dm642__halves(int32_t hi, int32_t lo) {
  return ((uint32_t)hi << 16) | ((uint32_t)lo & 0xFFFFu);
}
static inline int32_t dm642__clamp(int64_t v, int64_t lo, int64_t hi) {
  return (int32_t)(v < lo ? lo : v > hi ? hi : v);
}

/* ---- Packed bytes (four unsigned b0..b3 unless said) ---------------------- */

/* ADD4/SUB4: per byte, modulo 256. Branch-free per word: the low 7 bits of
 * each byte are added (subtracted from the byte with bit 7 forced on) without
 * reaching the next byte, and bit 7 is then set from the operands' top bits. */
static inline uint32_t _add4(uint32_t a, uint32_t b) {
  return ((a & 0x7F7F7F7Fu) + (b & 0x7F7F7F7Fu)) ^ ((a ^ b) & 0x80808080u);
}
static inline uint32_t _sub4(uint32_t a, uint32_t b) {
  return ((a | 0x80808080u) - (b & 0x7F7F7F7Fu)) ^ ((a ^ ~b) & 0x80808080u);
}
/* SADDU4: per unsigned byte, saturated at 255. */
static inline uint32_t _saddu4(uint32_t a, uint32_t b) {
  uint32_t r = 0;
  for (int i = 0; i < 4; ++i) {
    const uint32_t s = dm642__ub(a, i) + dm642__ub(b, i);
    r |= (s > 255u ? 255u : s) << (8 * i);
  }
  return r;
}
/* AVGU4: (a + b + 1) >> 1 per unsigned byte (computed in 9 bits). */
static inline uint32_t _avgu4(uint32_t a, uint32_t b) {
  uint32_t r = 0;
  for (int i = 0; i < 4; ++i) r |= ((dm642__ub(a, i) + dm642__ub(b, i) + 1u) >> 1) << (8 * i);
  return r;
}
/* Bit 7 of byte i set where b_i(a) > b_i(b): the borrow out of byte i of
 * b - a, bit 7 of (~b & a) | (~(b ^ a) & (b - a)) with b - a per byte. */
static inline uint32_t dm642__gtu_bits(uint32_t a, uint32_t b) {
  return ((~b & a) | (~(b ^ a) & _sub4(b, a))) & 0x80808080u;
}
/* CMPGTU4: bit i (of bits 3..0) = b_i(a) > b_i(b); bits 31..4 zero. The
 * four borrows (bits 7, 15, 23, 31) are gathered into bits 21..24 by one
 * multiply whose shifted copies never overlap. */
static inline uint32_t _cmpgtu4(uint32_t a, uint32_t b) {
  return (((dm642__gtu_bits(a, b) >> 7) * 0x00204081u) >> 21) & 0xFu;
}
/* XPND4: byte i = 0xFF where bit i of a is set, else 0; bits 31..4 ignored.
 * The multiply copies bit i to bit 8 i (no overlaps), x 0xFF fills the byte. */
static inline uint32_t _xpnd4(uint32_t a) {
  return (((a & 0xFu) * 0x00204081u) & 0x01010101u) * 0xFFu;
}
/* MINU4/MAXU4/SUBABS4: per unsigned byte, selected by the a > b mask.
 * |a - b| is a - b or b - a, whichever does not borrow. */
static inline uint32_t _minu4(uint32_t a, uint32_t b) {
  const uint32_t a_greater = (dm642__gtu_bits(a, b) >> 7) * 0xFFu;
  return (b & a_greater) | (a & ~a_greater);
}
static inline uint32_t _maxu4(uint32_t a, uint32_t b) {
  const uint32_t a_greater = (dm642__gtu_bits(a, b) >> 7) * 0xFFu;
  return (a & a_greater) | (b & ~a_greater);
}
static inline uint32_t _subabs4(uint32_t a, uint32_t b) {
  const uint32_t a_greater = (dm642__gtu_bits(a, b) >> 7) * 0xFFu;
  return (_sub4(a, b) & a_greater) | (_sub4(b, a) & ~a_greater);
}
/* BITC4: the number of set bits of each byte. */
static inline uint32_t _bitc4(uint32_t a) {
  uint32_t r = 0;
  for (int i = 0; i < 4; ++i) {
    uint32_t v = dm642__ub(a, i), n = 0;
    for (; v != 0; v &= v - 1) ++n;
    r |= n << (8 * i);
  }
  return r;
}
/* PACKL4: b3 = b2(a), b2 = b0(a), b1 = b2(b), b0 = b0(b). */
static inline uint32_t _packl4(uint32_t a, uint32_t b) {
  return (dm642__ub(a, 2) << 24) | (dm642__ub(a, 0) << 16) | (dm642__ub(b, 2) << 8) |
         dm642__ub(b, 0);
}
/* PACKH4: b3 = b3(a), b2 = b1(a), b1 = b3(b), b0 = b1(b). */
static inline uint32_t _packh4(uint32_t a, uint32_t b) {
  return (dm642__ub(a, 3) << 24) | (dm642__ub(a, 1) << 16) | (dm642__ub(b, 3) << 8) |
         dm642__ub(b, 1);
}
/* SPACKU4: the four signed halves hi(a), lo(a), hi(b), lo(b) clamped to
 * [0, 255] into b3, b2, b1, b0. */
static inline uint32_t _spacku4(uint32_t a, uint32_t b) {
  return ((uint32_t)dm642__clamp(dm642__sh(a), 0, 255) << 24) |
         ((uint32_t)dm642__clamp(dm642__sl(a), 0, 255) << 16) |
         ((uint32_t)dm642__clamp(dm642__sh(b), 0, 255) << 8) |
         (uint32_t)dm642__clamp(dm642__sl(b), 0, 255);
}

/* ---- Packed halves (signed unless said) ----------------------------------- */

/* ADD2/SUB2: per half, modulo 2^16. */
static inline uint32_t _add2(uint32_t a, uint32_t b) {
  return dm642__halves((int32_t)(dm642__uh(a) + dm642__uh(b)),
                       (int32_t)(dm642__ul(a) + dm642__ul(b)));
}
static inline uint32_t _sub2(uint32_t a, uint32_t b) {
  return dm642__halves((int32_t)(dm642__uh(a) - dm642__uh(b)),
                       (int32_t)(dm642__ul(a) - dm642__ul(b)));
}
/* SADD2: per signed half, clamped to [-32768, 32767]. */
static inline uint32_t _sadd2(uint32_t a, uint32_t b) {
  return dm642__halves(dm642__clamp(dm642__sh(a) + dm642__sh(b), -32768, 32767),
                       dm642__clamp(dm642__sl(a) + dm642__sl(b), -32768, 32767));
}
/* AVG2: (a + b + 1) >> 1 per signed half, in 17 bits: ties toward +inf. */
static inline uint32_t _avg2(uint32_t a, uint32_t b) {
  return dm642__halves((dm642__sh(a) + dm642__sh(b) + 1) >> 1,
                       (dm642__sl(a) + dm642__sl(b) + 1) >> 1);
}
static inline uint32_t _min2(uint32_t a, uint32_t b) {
  const int32_t ah = dm642__sh(a), bh = dm642__sh(b), al = dm642__sl(a), bl = dm642__sl(b);
  return dm642__halves(ah < bh ? ah : bh, al < bl ? al : bl);
}
static inline uint32_t _max2(uint32_t a, uint32_t b) {
  const int32_t ah = dm642__sh(a), bh = dm642__sh(b), al = dm642__sl(a), bl = dm642__sl(b);
  return dm642__halves(ah > bh ? ah : bh, al > bl ? al : bl);
}
/* SHR2: each signed half shifted right arithmetically by the 5 LSBs of s;
 * 16..31 act as 15 (every bit a copy of the sign). */
static inline uint32_t _shr2(uint32_t a, uint32_t s) {
  uint32_t n = s & 31u;
  if (n > 15u) n = 15u;
  return dm642__halves(dm642__sh(a) >> n, dm642__sl(a) >> n);
}
/* SHRU2: each unsigned half shifted right logically by the 5 LSBs of s;
 * 16..31 give 0. */
static inline uint32_t _shru2(uint32_t a, uint32_t s) {
  const uint32_t n = s & 31u;
  if (n > 15u) return 0;
  return dm642__halves((int32_t)(dm642__uh(a) >> n), (int32_t)(dm642__ul(a) >> n));
}

/* ---- 32-bit words ---------------------------------------------------------- */

/* SADD/SSUB: int32 arithmetic saturated to [INT32_MIN, INT32_MAX]. */
static inline int32_t _sadd(int32_t a, int32_t b) {
  return dm642__clamp((int64_t)a + b, INT32_MIN, INT32_MAX);
}
static inline int32_t _ssub(int32_t a, int32_t b) {
  return dm642__clamp((int64_t)a - b, INT32_MIN, INT32_MAX);
}
/* ABS: |a|, saturated: _abs(INT32_MIN) = INT32_MAX. */
static inline int32_t _abs(int32_t a) { return a == INT32_MIN ? INT32_MAX : a < 0 ? -a : a; }
/* SSHL: a << (5 LSBs of s), saturated to the int32 range when bits other
 * than copies of the sign would be shifted out. */
static inline int32_t _sshl(int32_t a, uint32_t s) {
  return dm642__clamp((int64_t)a * ((int64_t)1 << (s & 31u)), INT32_MIN, INT32_MAX);
}
/* NORM: redundant sign bits, the left shift that normalises a:
 * 0 for 0x7FFFFFFF and INT32_MIN, 31 for 0 and -1. */
static inline uint32_t _norm(int32_t a) {
  const uint32_t u = a < 0 ? ~(uint32_t)a : (uint32_t)a;
  uint32_t n = 0;
  for (uint32_t bit = 0x40000000u; bit != 0 && (u & bit) == 0; bit >>= 1) ++n;
  return n;
}
/* LMBD: the number of bits, from bit 31 down, of b that differ from the
 * LSB of a before the first equal one: with a = 1 the leading zeros of b,
 * with a = 0 its leading ones; 32 when there is none. */
static inline uint32_t _lmbd(uint32_t a, uint32_t b) {
  const uint32_t v = (a & 1u) ? b : ~b;
  uint32_t n = 0;
  for (uint32_t bit = 0x80000000u; bit != 0 && (v & bit) == 0; bit >>= 1) ++n;
  return n;
}

/* ---- Multiplies ------------------------------------------------------------ */

/* MPY, MPYH, MPYHL, MPYLH: signed 16 x 16 -> 32, from lo x lo, hi x hi,
 * hi(a) x lo(b), lo(a) x hi(b). */
static inline int32_t _mpy(uint32_t a, uint32_t b) { return dm642__sl(a) * dm642__sl(b); }
static inline int32_t _mpyh(uint32_t a, uint32_t b) { return dm642__sh(a) * dm642__sh(b); }
static inline int32_t _mpyhl(uint32_t a, uint32_t b) { return dm642__sh(a) * dm642__sl(b); }
static inline int32_t _mpylh(uint32_t a, uint32_t b) { return dm642__sl(a) * dm642__sh(b); }
/* SMPY: (lo(a) x lo(b)) << 1; the one overflow, 0x8000 x 0x8000 = 0x80000000,
 * saturates to 0x7FFFFFFF. */
static inline int32_t _smpy(uint32_t a, uint32_t b) {
  const int32_t p = dm642__sl(a) * dm642__sl(b);
  return p == 0x40000000 ? INT32_MAX : p * 2;
}
/* MPYU4: four unsigned 8 x 8 -> 16 products; lo = (b1 x b1) << 16 | b0 x b0,
 * hi = (b3 x b3) << 16 | b2 x b2. */
static inline dm642_pair _mpyu4(uint32_t a, uint32_t b) {
  dm642_pair r;
  r.lo = ((dm642__ub(a, 1) * dm642__ub(b, 1)) << 16) | (dm642__ub(a, 0) * dm642__ub(b, 0));
  r.hi = ((dm642__ub(a, 3) * dm642__ub(b, 3)) << 16) | (dm642__ub(a, 2) * dm642__ub(b, 2));
  return r;
}
/* MPY2: two signed 16 x 16 -> 32 products; lo = lo(a) x lo(b), hi = hi(a) x hi(b). */
static inline dm642_pair _mpy2(uint32_t a, uint32_t b) {
  dm642_pair r;
  r.lo = (uint32_t)(dm642__sl(a) * dm642__sl(b));
  r.hi = (uint32_t)(dm642__sh(a) * dm642__sh(b));
  return r;
}
static inline uint32_t _lo(dm642_pair p) { return p.lo; }
static inline uint32_t _hi(dm642_pair p) { return p.hi; }
/* DOTP2: lo x lo + hi x hi, signed halves, modulo 2^32 (the only overflow,
 * both products 0x8000 x 0x8000, gives 0x80000000). */
static inline int32_t _dotp2(uint32_t a, uint32_t b) {
  const int64_t s = (int64_t)(dm642__sl(a) * dm642__sl(b)) + dm642__sh(a) * dm642__sh(b);
  return (int32_t)(uint32_t)s;
}
/* DOTPU4: sum of four unsigned byte products (at most 260100). */
static inline uint32_t _dotpu4(uint32_t a, uint32_t b) {
  uint32_t s = 0;
  for (int i = 0; i < 4; ++i) s += dm642__ub(a, i) * dm642__ub(b, i);
  return s;
}
/* DOTPSU4: sum of four signed bytes of a times unsigned bytes of b. */
static inline int32_t _dotpsu4(uint32_t a, uint32_t b) {
  int32_t s = 0;
  for (int i = 0; i < 4; ++i) s += dm642__sb(a, i) * (int32_t)dm642__ub(b, i);
  return s;
}
/* DOTPRSU2: signed halves of a times unsigned halves of b, summed in 33
 * bits, + 2^15, >> 16 (arithmetic): a rounded Q16 dot product. */
static inline int32_t _dotprsu2(uint32_t a, uint32_t b) {
  const int64_t s = (int64_t)dm642__sl(a) * dm642__ul(b) + (int64_t)dm642__sh(a) * dm642__uh(b);
  return (int32_t)((s + 0x8000) >> 16);
}

/* ---- 40-bit long ----------------------------------------------------------- */

/* LSADD: (sign-extended a) + b, saturated to the 40-bit range. */
static inline dm642_l40 _lsadd(int32_t a, dm642_l40 b) {
  const int64_t s = (int64_t)a + b;
  return s > DM642_L40_MAX ? DM642_L40_MAX : s < DM642_L40_MIN ? DM642_L40_MIN : s;
}
/* ABS on a long: |a|, saturated: -2^39 gives 2^39 - 1. */
static inline dm642_l40 _labs(dm642_l40 a) {
  return a == DM642_L40_MIN ? DM642_L40_MAX : a < 0 ? -a : a;
}
/* NORM on a long: redundant sign bits of the 40-bit value, 39 for 0 and -1. */
static inline uint32_t _lnorm(dm642_l40 a) {
  const uint64_t u = (uint64_t)(a < 0 ? ~a : a);
  uint32_t n = 0;
  for (uint64_t bit = (uint64_t)1 << 38; bit != 0 && (u & bit) == 0; bit >>= 1) ++n;
  return n;
}
/* SAT: a 40-bit long clamped to [INT32_MIN, INT32_MAX]. */
static inline int32_t _sat(dm642_l40 a) { return dm642__clamp(a, INT32_MIN, INT32_MAX); }

#ifdef __cplusplus
}
#endif

#endif /* _TMS320C6X */

#endif /* UAVTB_PERCEPTION_DM642_C64X_H_ */

/* Raw moments per row (power sums combined with the row's y powers, the
 * order of moments/moments.cc), central moments through an integer
 * centroid, CORDIC atan2. */
#include "uavtb/perception/dm642/moments.h"

#include "dm642/l40_math.h"

/* Power sums over one row: s_k = sum_x x^k f(x). s0..s2 fit 32 bits over
 * the domain (at most 7.4e7); s3 reaches 5.3e9 for grey rows. */
typedef struct RowSums {
  int32_t s0, s1, s2;
  dm642_l40 s3;
} RowSums;

/* sum_{i < n} i^k for n <= 256 (Faulhaber), exact in 32 bits. */
static int32_t S1(int32_t n) { return n * (n - 1) / 2; }
static int32_t S2(int32_t n) { return (n - 1) * n * (2 * n - 1) / 6; }
static int32_t S3(int32_t n) { return S1(n) * S1(n); }

/* The first x >= from with a nonzero byte (or width), four at a time. */
static int32_t SkipZeros(const dm642_u8* row, int32_t x, int32_t width) {
  while (x + 4 <= width && dm642_ld4(row + x) == 0) x += 4;
  while (x < width && row[x] == 0) ++x;
  return x;
}

/* Binary row: each run [a, b) adds S_k(b) - S_k(a). */
static RowSums SumRowBinary(const dm642_u8* row, int32_t width) {
  RowSums r = {0, 0, 0, 0};
  for (int32_t x = SkipZeros(row, 0, width); x < width; x = SkipZeros(row, x, width)) {
    const int32_t a = x;
    while (x < width && row[x] != 0) ++x;
    r.s0 += x - a;
    r.s1 += S1(x) - S1(a);
    r.s2 += S2(x) - S2(a);
    r.s3 = dm642_l40_add(r.s3, (dm642_l40)(uint32_t)(S3(x) - S3(a)));
  }
  return r;
}

/* Grey row: v x^k per pixel; v x^3 <= 255 * 95^3 fits 32 bits. */
static RowSums SumRowGrey(const dm642_u8* row, int32_t width) {
  RowSums r = {0, 0, 0, 0};
  for (int32_t x = 0; x < width; ++x) {
    const int32_t v = row[x], x2 = x * x;
    r.s0 += v;
    r.s1 += v * x;
    r.s2 += v * x2;
    r.s3 = dm642_l40_add(r.s3, (dm642_l40)(v * x2 * x));
  }
  return r;
}

int32_t dm642_raw_moments_u8(const dm642_u8* DM642_RESTRICT image, int32_t stride, int32_t width,
                             int32_t height, dm642_pixel_weight weight,
                             dm642_raw_moments* DM642_RESTRICT out) {
  static const dm642_raw_moments kZero = {0};
  *out = kZero;
  const int32_t max_side =
      weight == DM642_WEIGHT_BINARY ? DM642_MAX_SIDE_BINARY : DM642_MAX_SIDE_GREY;
  if (width < 0 || height < 0 || width > max_side || height > max_side) return DM642_ERR_DOMAIN;
  for (int32_t y = 0; y < height; ++y) {
    const dm642_u8* row = image + y * stride;
    const RowSums r =
        weight == DM642_WEIGHT_BINARY ? SumRowBinary(row, width) : SumRowGrey(row, width);
    if (r.s0 == 0) continue;
    /* Every term is >= 0 and at most its total, so none leaves the domain. */
    const dm642_l40 y1 = y, y2 = y1 * y1, y3 = y2 * y1;
    out->m00 += r.s0;
    out->m10 += r.s1;
    out->m01 += y * r.s0;
    out->m20 = dm642_l40_add(out->m20, r.s2);
    out->m11 = dm642_l40_add(out->m11, dm642_l40_mul(y1, r.s1));
    out->m02 = dm642_l40_add(out->m02, dm642_l40_mul(y2, r.s0));
    out->m30 = dm642_l40_add(out->m30, r.s3);
    out->m21 = dm642_l40_add(out->m21, dm642_l40_mul(y1, r.s2));
    out->m12 = dm642_l40_add(out->m12, dm642_l40_mul(y2, r.s1));
    out->m03 = dm642_l40_add(out->m03, dm642_l40_mul(y3, r.s0));
  }
  return 0;
}

static dm642_l40 FloorDiv(dm642_l40 p, dm642_l40 d) { return dm642_floor_div(p, d); }
static dm642_l40 RoundDiv(dm642_l40 p, dm642_l40 n) { return dm642_round_div(p, n); }

/* round(16 c x / n), i.e. c x / n in Q4, for n <= 2^16, |c| <= 3 n / 2 and
 * |c x / n| < 2^34: split x = q n + r (|r| < n) so that no product leaves
 * 40 bits: 16 c q is the term's integer part, 16 c r / n < 2^37 before the
 * division. Error at most 1/32. */
static dm642_l40 MulDivQ4(dm642_l40 x, int32_t c, int32_t n) {
  const dm642_l40 q = x / n, r = x % n;
  return 16 * c * q + RoundDiv(16 * c * r, n);
}

/* 2 u v w / n^2 in Q4 for |u|, |v|, |w| <= n / 2: (u v) / n, then / n.
 * Error at most 1/16. */
static dm642_l40 TripleQ4(int32_t u, int32_t v, int32_t w, int32_t n) {
  return RoundDiv(MulDivQ4((dm642_l40)u * v, 2 * w, n), n);
}

/* mu = m' - T with T in Q4, rounded once: (T + 8) >> 4. */
static dm642_l40 MinusQ4(dm642_l40 m, dm642_l40 t_q4) { return m - FloorDiv(t_q4 + 8, 16); }

/* Moments about the integer point (cx, cy), by the binomial expansion in
 * wrapping 40-bit arithmetic: the intermediate products may wrap, the
 * results do not (|x - cx| <= W - 1 keeps them within the raw domain), so
 * they are exact. */
typedef struct Shifted {
  dm642_l40 m20, m11, m02, m30, m21, m12, m03;
} Shifted;

static Shifted ShiftOrigin(const dm642_raw_moments* m, int32_t cx, int32_t cy) {
  const dm642_l40 n = m->m00, mx = m->m10, my = m->m01;
  const dm642_l40 x2 = (dm642_l40)cx * cx, y2 = (dm642_l40)cy * cy, xy = (dm642_l40)cx * cy;
  Shifted s;
  s.m20 = dm642_l40_wrap(m->m20 - dm642_l40_mul(mx, 2 * cx) + dm642_l40_mul(n, x2));
  s.m02 = dm642_l40_wrap(m->m02 - dm642_l40_mul(my, 2 * cy) + dm642_l40_mul(n, y2));
  s.m11 =
      dm642_l40_wrap(m->m11 - dm642_l40_mul(my, cx) - dm642_l40_mul(mx, cy) + dm642_l40_mul(n, xy));
  s.m30 = dm642_l40_wrap(m->m30 - dm642_l40_mul(m->m20, 3 * cx) + dm642_l40_mul(mx, 3 * x2) -
                         dm642_l40_mul(n, x2 * cx));
  s.m03 = dm642_l40_wrap(m->m03 - dm642_l40_mul(m->m02, 3 * cy) + dm642_l40_mul(my, 3 * y2) -
                         dm642_l40_mul(n, y2 * cy));
  s.m21 =
      dm642_l40_wrap(m->m21 - dm642_l40_mul(m->m20, cy) - dm642_l40_mul(m->m11, 2 * cx) +
                     dm642_l40_mul(mx, 2 * xy) + dm642_l40_mul(my, x2) - dm642_l40_mul(n, x2 * cy));
  s.m12 =
      dm642_l40_wrap(m->m12 - dm642_l40_mul(m->m02, cx) - dm642_l40_mul(m->m11, 2 * cy) +
                     dm642_l40_mul(my, 2 * xy) + dm642_l40_mul(mx, y2) - dm642_l40_mul(n, y2 * cx));
  return s;
}

int32_t dm642_central_moments_from_raw(const dm642_raw_moments* DM642_RESTRICT raw,
                                       dm642_central_moments* DM642_RESTRICT out) {
  static const dm642_central_moments kZero = {0};
  *out = kZero;
  const int32_t n = raw->m00;
  if (n <= 0) return DM642_ERR_EMPTY;
  if (n > 65536) return DM642_ERR_DOMAIN;
  /* Integer centroid (rounded) and the remainders a = m10 - cx n,
   * b = m01 - cy n, |a|, |b| <= n / 2: the true centroid is cx + a / n. */
  const int32_t cx = (int32_t)RoundDiv(raw->m10, n), cy = (int32_t)RoundDiv(raw->m01, n);
  const int32_t a = raw->m10 - cx * n, b = raw->m01 - cy * n;
  out->xc_q16 = cx * 65536 + (int32_t)RoundDiv((dm642_l40)a * 65536, n);
  out->yc_q16 = cy * 65536 + (int32_t)RoundDiv((dm642_l40)b * 65536, n);
  const Shifted s = ShiftOrigin(raw, cx, cy);
  /* mu20 = m'20 - a^2/n, mu30 = m'30 - 3 a m'20/n + 2 a^3/n^2, ... (the
   * expansion about cx + a/n, cy + b/n). */
  out->mu20 = MinusQ4(s.m20, MulDivQ4(a, a, n));
  out->mu02 = MinusQ4(s.m02, MulDivQ4(b, b, n));
  out->mu11 = MinusQ4(s.m11, MulDivQ4(a, b, n));
  out->mu30 = MinusQ4(s.m30, MulDivQ4(s.m20, 3 * a, n) - TripleQ4(a, a, a, n));
  out->mu03 = MinusQ4(s.m03, MulDivQ4(s.m02, 3 * b, n) - TripleQ4(b, b, b, n));
  out->mu21 =
      MinusQ4(s.m21, MulDivQ4(s.m20, b, n) + MulDivQ4(s.m11, 2 * a, n) - TripleQ4(a, a, b, n));
  out->mu12 =
      MinusQ4(s.m12, MulDivQ4(s.m02, a, n) + MulDivQ4(s.m11, 2 * b, n) - TripleQ4(a, b, b, n));
  return 0;
}

/* atan(2^-i) in Q29 radians. */
static const int32_t kAtanQ29[30] = {421657428, 248918915, 131521918, 66762579, 33510843, 16771758,
                                     8387925,   4194219,   2097141,   1048575,  524288,   262144,
                                     131072,    65536,     32768,     16384,    8192,     4096,
                                     2048,      1024,      512,       256,      128,      64,
                                     32,        16,        8,         4,        2,        1};
#define DM642_PI_Q29 1686629713

dm642_q29 dm642_atan2_q29(dm642_l40 y, dm642_l40 x) {
  /* The axes exactly (CORDIC would land a few LSB off). */
  if (y == 0) return x < 0 ? DM642_PI_Q29 : 0;
  if (x == 0) return y > 0 ? DM642_PI_Q29 / 2 : -(DM642_PI_Q29 / 2);
  /* Normalise so that the larger magnitude has 29 significant bits: CORDIC's
   * gain (1.647) then keeps |x|, |y| below 2^31. */
  const uint32_t norm = _lnorm(x) < _lnorm(y) ? _lnorm(x) : _lnorm(y);
  const int32_t shift = 39 - (int32_t)norm - 29; /* > 0: too wide, < 0: too narrow */
  int32_t xi = (int32_t)(shift > 0 ? x >> shift : x * ((dm642_l40)1 << -shift));
  int32_t yi = (int32_t)(shift > 0 ? y >> shift : y * ((dm642_l40)1 << -shift));
  int32_t angle = 0;
  if (xi < 0) { /* rotate by pi into the right half-plane */
    angle = yi >= 0 ? DM642_PI_Q29 : -DM642_PI_Q29;
    xi = -xi;
    yi = -yi;
  }
  for (int32_t i = 0; i < 30; ++i) {
    const int32_t dx = yi >> i, dy = xi >> i;
    if (yi > 0) {
      xi += dx;
      yi -= dy;
      angle += kAtanQ29[i];
    } else {
      xi -= dx;
      yi += dy;
      angle -= kAtanQ29[i];
    }
  }
  return angle;
}

dm642_q30 dm642_tilt_q30(const dm642_central_moments* m) {
  const dm642_l40 d = m->mu20 - m->mu02;
  const dm642_l40 b2 = -2 * m->mu11; /* y up */
  return dm642_atan2_q29(b2, d);
}

int32_t dm642_scale_ratio_uq16(int32_t m00_reference, int32_t m00_observed,
                               dm642_uq16_16* DM642_RESTRICT ratio) {
  *ratio = 0;
  const int32_t limit = 1 << 22; /* 2 m00 2^16 + m00 stays within 40 bits */
  if (m00_reference < 0 || m00_observed < 0 || m00_reference >= limit || m00_observed >= limit) {
    return DM642_ERR_DOMAIN;
  }
  if (m00_observed == 0) return 0;
  const dm642_l40 q = RoundDiv((dm642_l40)m00_reference * 65536, m00_observed);
  *ratio = q > 0xFFFFFFFF ? 0xFFFFFFFFu : (uint32_t)q;
  return 0;
}

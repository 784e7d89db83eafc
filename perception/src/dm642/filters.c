/* Sobel and median, four output pixels from words loaded at x - 1, x and
 * x + 1 of each line. */
#include "uavtb/perception/dm642/filters.h"

#include "uavtb/perception/dm642/c64x.h"

/* Bytes to halves: _mpyu4 by 1 zero-extends b0, b1 into lo and b2, b3 into hi. */
static dm642_pair Unpack(uint32_t w) { return _mpyu4(w, 0x01010101u); }

/* |v| per half for |v| < 2^15. */
static uint32_t Abs2(uint32_t v) { return _max2(v, _sub2(0, v)); }

/* |H| + |V| for two pixels, from their (halved) neighbours: l = column x-1,
 * c = x, r = x+1 of the lines above (a), at (m) and below (b). */
static uint32_t SobelPair(uint32_t al, uint32_t ac, uint32_t ar, uint32_t ml, uint32_t mr,
                          uint32_t bl, uint32_t bc, uint32_t br) {
  const uint32_t top = _add2(_add2(al, ar), _add2(ac, ac));
  const uint32_t bottom = _add2(_add2(bl, br), _add2(bc, bc));
  const uint32_t left = _add2(_add2(al, bl), _add2(ml, ml));
  const uint32_t right = _add2(_add2(ar, br), _add2(mr, mr));
  return _add2(Abs2(_sub2(bottom, top)), Abs2(_sub2(right, left)));
}

static uint32_t SobelWord(const dm642_u8* a, const dm642_u8* m, const dm642_u8* b, int32_t x) {
  const dm642_pair al = Unpack(dm642_ld4(a + x - 1)), ac = Unpack(dm642_ld4(a + x)),
                   ar = Unpack(dm642_ld4(a + x + 1));
  const dm642_pair ml = Unpack(dm642_ld4(m + x - 1)), mr = Unpack(dm642_ld4(m + x + 1));
  const dm642_pair bl = Unpack(dm642_ld4(b + x - 1)), bc = Unpack(dm642_ld4(b + x)),
                   br = Unpack(dm642_ld4(b + x + 1));
  const uint32_t lo =
      SobelPair(_lo(al), _lo(ac), _lo(ar), _lo(ml), _lo(mr), _lo(bl), _lo(bc), _lo(br));
  const uint32_t hi =
      SobelPair(_hi(al), _hi(ac), _hi(ar), _hi(ml), _hi(mr), _hi(bl), _hi(bc), _hi(br));
  return _spacku4(hi, lo); /* clamps each sum to 255 */
}

/* The last pixels (fewer than four left): one at a time, same arithmetic. */
static dm642_u8 SobelPixel(const dm642_u8* a, const dm642_u8* m, const dm642_u8* b, int32_t x) {
  const int32_t h = (b[x - 1] + 2 * b[x] + b[x + 1]) - (a[x - 1] + 2 * a[x] + a[x + 1]);
  const int32_t v = (a[x + 1] + 2 * m[x + 1] + b[x + 1]) - (a[x - 1] + 2 * m[x - 1] + b[x - 1]);
  const int32_t s = _abs(h) + _abs(v);
  return (dm642_u8)(s > 255 ? 255 : s);
}

void dm642_sobel_3x3_line(const dm642_u8* DM642_RESTRICT above, const dm642_u8* DM642_RESTRICT row,
                          const dm642_u8* DM642_RESTRICT below, dm642_u8* DM642_RESTRICT out,
                          int32_t width) {
  int32_t x = 1;
  for (; x + 4 <= width - 1; x += 4) dm642_st4(out + x, SobelWord(above, row, below, x));
  for (; x <= width - 2; ++x) out[x] = SobelPixel(above, row, below, x);
}

/* Sorting three bytes per lane: lo <= mid <= hi. */
static void Sort3(uint32_t p, uint32_t q, uint32_t r, uint32_t* lo, uint32_t* mid, uint32_t* hi) {
  const uint32_t t0 = _minu4(p, q), t1 = _maxu4(p, q);
  const uint32_t u = _maxu4(t0, r);
  *lo = _minu4(t0, r);
  *mid = _minu4(t1, u);
  *hi = _maxu4(t1, u);
}

static uint32_t Median3(uint32_t p, uint32_t q, uint32_t r) {
  return _maxu4(_minu4(p, q), _minu4(_maxu4(p, q), r));
}

/* The median of nine from three sorted columns: the median of (the largest
 * low, the median of the middles, the smallest high). */
static uint32_t MedianWord(const dm642_u8* a, const dm642_u8* m, const dm642_u8* b, int32_t x) {
  uint32_t lo[3], mid[3], hi[3];
  for (int32_t c = 0; c < 3; ++c) {
    Sort3(dm642_ld4(a + x - 1 + c), dm642_ld4(m + x - 1 + c), dm642_ld4(b + x - 1 + c), &lo[c],
          &mid[c], &hi[c]);
  }
  const uint32_t max_lo = _maxu4(_maxu4(lo[0], lo[1]), lo[2]);
  const uint32_t min_hi = _minu4(_minu4(hi[0], hi[1]), hi[2]);
  return Median3(max_lo, Median3(mid[0], mid[1], mid[2]), min_hi);
}

/* The last pixels: the same network on one lane (bytes of a word built from
 * single pixels). */
static dm642_u8 MedianPixel(const dm642_u8* a, const dm642_u8* m, const dm642_u8* b, int32_t x) {
  uint32_t lo[3], mid[3], hi[3];
  for (int32_t c = 0; c < 3; ++c)
    Sort3(a[x - 1 + c], m[x - 1 + c], b[x - 1 + c], &lo[c], &mid[c], &hi[c]);
  const uint32_t max_lo = _maxu4(_maxu4(lo[0], lo[1]), lo[2]);
  const uint32_t min_hi = _minu4(_minu4(hi[0], hi[1]), hi[2]);
  return (dm642_u8)Median3(max_lo, Median3(mid[0], mid[1], mid[2]), min_hi);
}

void dm642_median_3x3_line(const dm642_u8* DM642_RESTRICT above, const dm642_u8* DM642_RESTRICT row,
                           const dm642_u8* DM642_RESTRICT below, dm642_u8* DM642_RESTRICT out,
                           int32_t width) {
  int32_t x = 1;
  for (; x + 4 <= width - 1; x += 4) dm642_st4(out + x, MedianWord(above, row, below, x));
  for (; x <= width - 2; ++x) out[x] = MedianPixel(above, row, below, x);
}

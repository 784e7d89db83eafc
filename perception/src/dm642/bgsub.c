/* Frame differencing and the approximated median step, four pixels a word. */
#include "uavtb/perception/dm642/bgsub.h"

#include "uavtb/perception/dm642/c64x.h"

/* The threshold in every byte. */
static uint32_t Replicate4(dm642_u8 v) { return 0x01010101u * v; }

void dm642_frame_difference(const dm642_u8* DM642_RESTRICT grey,
                            const dm642_u8* DM642_RESTRICT prev, dm642_u8* DM642_RESTRICT mask,
                            int32_t n, dm642_u8 threshold) {
  const uint32_t t4 = Replicate4(threshold);
  int32_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const uint32_t diff = _subabs4(dm642_ld4(grey + i), dm642_ld4(prev + i));
    dm642_st4(mask + i, _xpnd4(_cmpgtu4(diff, t4)));
  }
  for (; i < n; ++i) {
    const uint32_t diff = _subabs4(grey[i], prev[i]);
    mask[i] = (dm642_u8)(diff > threshold ? 255 : 0);
  }
}

/* B + (I > B) - (I < B) per byte; mask from |I - B| against T. The +-1 can
 * not wrap: B < 255 where I > B and B > 0 where I < B. */
static uint32_t StepWord(uint32_t g, uint32_t b, uint32_t t4, uint32_t* mask4) {
  const uint32_t up = _xpnd4(_cmpgtu4(g, b)) & 0x01010101u;
  const uint32_t down = _xpnd4(_cmpgtu4(b, g)) & 0x01010101u;
  *mask4 = _xpnd4(_cmpgtu4(_subabs4(g, b), t4));
  return _sub4(_add4(b, up), down);
}

void dm642_approx_median_step(const dm642_u8* DM642_RESTRICT grey,
                              dm642_u8* DM642_RESTRICT background, dm642_u8* DM642_RESTRICT mask,
                              int32_t n, dm642_u8 threshold) {
  const uint32_t t4 = Replicate4(threshold);
  uint32_t mask4;
  int32_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const uint32_t b = StepWord(dm642_ld4(grey + i), dm642_ld4(background + i), t4, &mask4);
    dm642_st4(background + i, b);
    dm642_st4(mask + i, mask4);
  }
  for (; i < n; ++i) {
    background[i] = (dm642_u8)StepWord(grey[i], background[i], t4, &mask4);
    mask[i] = (dm642_u8)mask4;
  }
}

void dm642_abs_difference(const dm642_u8* DM642_RESTRICT grey, const dm642_u8* DM642_RESTRICT prev,
                          dm642_u8* DM642_RESTRICT diff, int32_t n) {
  int32_t i = 0;
  for (; i + 4 <= n; i += 4) dm642_st4(diff + i, _subabs4(dm642_ld4(grey + i), dm642_ld4(prev + i)));
  for (; i < n; ++i) diff[i] = (dm642_u8)_subabs4(grey[i], prev[i]);
}

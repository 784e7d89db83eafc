/* Mean shift on grey frames in fixed point (semantics in dm642/mean_shift.h). */
#include "uavtb/perception/dm642/mean_shift.h"

#include "dm642/l40_math.h"
#include "uavtb/perception/dm642/moments.h"

/* round(2^24 / (256.5 + i)), i = 0..255: the reciprocal of a divisor's
 * leading nine bits (256 + i, the midpoint of its interval), Q16 of 2^8 /
 * (those bits). Generated offline; a constant image on the board. */
static const uint16_t kReciprocal9[256] = {
    65408, 65154, 64902, 64652, 64404, 64158, 63913, 63671, 63430, 63191, 62954, 62719,
    62485, 62253, 62023, 61795, 61568, 61343, 61119, 60897, 60677, 60458, 60241, 60026,
    59812, 59599, 59388, 59179, 58971, 58764, 58559, 58356, 58153, 57952, 57753, 57555,
    57358, 57163, 56968, 56776, 56584, 56394, 56205, 56017, 55831, 55646, 55462, 55279,
    55098, 54917, 54738, 54560, 54383, 54207, 54033, 53859, 53687, 53516, 53346, 53177,
    53009, 52842, 52676, 52511, 52347, 52184, 52022, 51862, 51702, 51543, 51385, 51228,
    51072, 50917, 50763, 50610, 50458, 50306, 50156, 50007, 49858, 49710, 49563, 49417,
    49272, 49128, 48985, 48842, 48700, 48559, 48419, 48280, 48141, 48003, 47867, 47730,
    47595, 47460, 47326, 47193, 47061, 46929, 46798, 46668, 46539, 46410, 46282, 46155,
    46028, 45902, 45777, 45652, 45528, 45405, 45283, 45161, 45040, 44919, 44799, 44680,
    44561, 44443, 44326, 44209, 44093, 43977, 43862, 43748, 43634, 43521, 43408, 43296,
    43185, 43074, 42963, 42854, 42744, 42636, 42528, 42420, 42313, 42207, 42101, 41996,
    41891, 41786, 41683, 41579, 41476, 41374, 41272, 41171, 41070, 40970, 40870, 40771,
    40672, 40574, 40476, 40378, 40281, 40185, 40089, 39993, 39898, 39804, 39709, 39616,
    39522, 39429, 39337, 39245, 39153, 39062, 38971, 38881, 38791, 38702, 38613, 38524,
    38436, 38348, 38260, 38173, 38087, 38000, 37915, 37829, 37744, 37659, 37575, 37491,
    37407, 37324, 37241, 37159, 37077, 36995, 36914, 36833, 36752, 36672, 36592, 36512,
    36433, 36354, 36275, 36197, 36119, 36041, 35964, 35887, 35810, 35734, 35658, 35583,
    35507, 35432, 35358, 35283, 35209, 35136, 35062, 34989, 34916, 34844, 34771, 34700,
    34628, 34557, 34486, 34415, 34344, 34274, 34204, 34135, 34065, 33996, 33928, 33859,
    33791, 33723, 33655, 33588, 33521, 33454, 33387, 33321, 33255, 33189, 33124, 33059,
    32994, 32929, 32864, 32800,
};

/* (mean_shift.h) The divisor normalised to 17 bits D (d = D 2^(b - 17), b
 * its bit length), R0 = kReciprocal9 of its top nine bits (2^32 / D to
 * 2^-9), one Newton step R1 = R0 + R0 (2^32 - D R0) / 2^32 (to about
 * 2^-15), the quotient estimate from the 22 leading bits of n times R1, then
 * exact corrections by multiply and compare (|n - q d| < 3 d, so the
 * wrapping 40-bit products give it exactly): at most |q| 2^-14 + 2 steps.
 * Bit for bit C's floor division, for these operands. */
dm642_l40 dm642_divide_by_reciprocal(dm642_l40 n, dm642_l40 d) {
  const int32_t b = dm642_bit_length40(d);
  const dm642_l40 D = b >= 17 ? d >> (b - 17) : d << (17 - b);
  const dm642_l40 r0 = kReciprocal9[(D >> 8) - 256];
  const dm642_l40 e = ((dm642_l40)1 << 32) - D * r0;
  const dm642_l40 r1 = r0 + ((r0 * e) >> 32);
  const dm642_l40 magnitude = n < 0 ? -n : n;
  const int32_t nb = dm642_bit_length40(magnitude);
  const int32_t s = nb > 22 ? nb - 22 : 0;
  const dm642_l40 p = (n >> s) * r1;
  const int32_t shift = 15 + b - s;
  dm642_l40 q = shift >= 0 ? p >> shift : p << -shift;
  dm642_l40 r = dm642_l40_add(n, -dm642_l40_mul(d, q));
  while (r < 0) {
    --q;
    r += d;
  }
  while (r >= d) {
    ++q;
    r -= d;
  }
  return q;
}

/* n / d rounded to nearest, ties toward +inf: floor((2 n + d) / 2 d). */
static dm642_l40 RoundByReciprocal(dm642_l40 n, dm642_l40 d) {
  return dm642_divide_by_reciprocal(2 * n + d, 2 * d);
}

static int32_t Inside(dm642_rect r, int32_t width, int32_t height) {
  return r.x >= 0 && r.y >= 0 && r.width > 0 && r.height > 0 && r.x + r.width <= width &&
         r.y + r.height <= height && r.width * r.height <= 65536;
}

/* Counts of the box's bins (usable pixels only when `usable` is set). */
static uint32_t Histogram(const dm642_u8* frame, const dm642_u8* usable, int32_t stride,
                          dm642_rect box, int32_t shift, uint32_t counts[256]) {
  uint32_t total = 0;
  for (int32_t u = 0; u < 256; ++u) counts[u] = 0;
  for (int32_t y = box.y; y < box.y + box.height; ++y) {
    const dm642_u8* row = frame + y * stride;
    if (usable == 0) {
      for (int32_t x = box.x; x < box.x + box.width; ++x) ++counts[row[x] >> shift];
      total += (uint32_t)box.width;
      continue;
    }
    const dm642_u8* ok = usable + y * stride;
    for (int32_t x = box.x; x < box.x + box.width; ++x) {
      const uint32_t on = ok[x] != 0;
      counts[row[x] >> shift] += on;
      total += on;
    }
  }
  return total;
}

int32_t dm642_mean_shift_init(const dm642_u8* DM642_RESTRICT frame, int32_t stride, int32_t width,
                              int32_t height, dm642_rect box, int32_t bin_shift,
                              dm642_mean_shift_model* DM642_RESTRICT model) {
  return dm642_mean_shift_init_masked(frame, 0, stride, width, height, box, bin_shift, model);
}

int32_t dm642_mean_shift_init_masked(const dm642_u8* DM642_RESTRICT frame,
                                     const dm642_u8* DM642_RESTRICT usable, int32_t stride,
                                     int32_t width, int32_t height, dm642_rect box,
                                     int32_t bin_shift, dm642_mean_shift_model* DM642_RESTRICT model) {
  if (!Inside(box, width, height) || bin_shift < 0 || bin_shift > 7) return DM642_ERR_DOMAIN;
  model->bin_shift = bin_shift;
  model->total = Histogram(frame, usable, stride, box, bin_shift, model->counts);
  if (model->total == 0) return DM642_ERR_EMPTY;
  uint32_t largest = 0;
  for (int32_t u = 0; u < 256; ++u)
    largest = model->counts[u] > largest ? model->counts[u] : largest;
  for (int32_t v = 0; v < 256; ++v) {
    const dm642_l40 c = model->counts[v >> bin_shift];
    model->weight[v] = (dm642_u8)RoundByReciprocal(255 * c, largest);
  }
  return 0;
}

/* m00, m10, m01 of the weights under the window, relative to it. */
static void WindowMoments(const dm642_u8* frame, const dm642_u8* usable, int32_t stride,
                          const dm642_u8* weight, dm642_rect w, dm642_l40* m00, dm642_l40* m10,
                          dm642_l40* m01) {
  *m00 = *m10 = *m01 = 0;
  for (int32_t y = 0; y < w.height; ++y) {
    const dm642_u8* row = frame + (w.y + y) * stride + w.x;
    const dm642_u8* ok = usable ? usable + (w.y + y) * stride + w.x : 0;
    int32_t s0 = 0; /* at most 255 x 65536 */
    dm642_l40 s1 = 0;
    for (int32_t x = 0; x < w.width; ++x) {
      /* an unusable pixel weighs 0 (its byte 0x00 ANDed with the weight) */
      const int32_t p = ok ? (weight[row[x]] & ok[x]) : weight[row[x]];
      s0 += p;
      s1 += (dm642_l40)p * x;
    }
    *m00 += s0;
    *m10 += s1;
    *m01 += (dm642_l40)s0 * y;
  }
}

/* round(m / m00 - size / 2) = round((2 m - size m00) / (2 m00)). */
static int32_t Shift(dm642_l40 m, dm642_l40 m00, int32_t size) {
  return (int32_t)RoundByReciprocal(2 * m - size * m00, 2 * m00);
}

static int32_t Clamp(int32_t v, int32_t lo, int32_t hi) { return v < lo ? lo : v > hi ? hi : v; }

/* rho in Q15 from candidate and model counts. */
static int32_t Bhattacharyya(const uint32_t* candidate, uint32_t c_total,
                             const dm642_mean_shift_model* model) {
  if (c_total == 0 || model->total == 0) return 0;
  dm642_l40 sum_q3 = 0;
  for (int32_t u = 0; u < (256 >> model->bin_shift); ++u) {
    sum_q3 += dm642_isqrt40((dm642_l40)candidate[u] * model->counts[u] * 64);
  }
  const dm642_l40 den_q3 = dm642_isqrt40((dm642_l40)c_total * model->total * 64);
  const dm642_l40 rho = RoundByReciprocal(sum_q3 * 32768, den_q3);
  return (int32_t)(rho > 32768 ? 32768 : rho);
}

int32_t dm642_mean_shift_track(const dm642_u8* DM642_RESTRICT frame, int32_t stride, int32_t width,
                               int32_t height, const dm642_mean_shift_model* DM642_RESTRICT model,
                               int32_t max_iterations, dm642_rect* DM642_RESTRICT window,
                               int32_t* DM642_RESTRICT rho_q15) {
  return dm642_mean_shift_track_masked(frame, 0, stride, width, height, model, max_iterations,
                                       window, rho_q15);
}

int32_t dm642_mean_shift_track_masked(const dm642_u8* DM642_RESTRICT frame,
                                      const dm642_u8* DM642_RESTRICT usable, int32_t stride,
                                      int32_t width, int32_t height,
                                      const dm642_mean_shift_model* DM642_RESTRICT model,
                                      int32_t max_iterations, dm642_rect* DM642_RESTRICT window,
                                      int32_t* DM642_RESTRICT rho_q15) {
  *rho_q15 = 0;
  if (!Inside(*window, width, height)) return 0;
  int32_t i = 0;
  for (; i < max_iterations; ++i) {
    dm642_l40 m00, m10, m01;
    WindowMoments(frame, usable, stride, model->weight, *window, &m00, &m10, &m01);
    if (m00 == 0) break;
    const int32_t nx = Clamp(window->x + Shift(m10, m00, window->width), 0, width - window->width);
    const int32_t ny =
        Clamp(window->y + Shift(m01, m00, window->height), 0, height - window->height);
    const int32_t moved = nx != window->x || ny != window->y;
    window->x = nx;
    window->y = ny;
    if (!moved) break;
  }
  uint32_t candidate[256];
  const uint32_t c_total = Histogram(frame, usable, stride, *window, model->bin_shift, candidate);
  *rho_q15 = Bhattacharyya(candidate, c_total, model);
  return i;
}

/* Mean shift on grey frames in fixed point (semantics in dm642/mean_shift.h). */
#include "uavtb/perception/dm642/mean_shift.h"

#include "dm642/l40_math.h"
#include "uavtb/perception/dm642/moments.h"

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
    model->weight[v] = (dm642_u8)dm642_round_div(255 * c, largest);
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
  return (int32_t)dm642_round_div(2 * m - size * m00, 2 * m00);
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
  const dm642_l40 rho = dm642_round_div(sum_q3 * 32768, den_q3);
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

/* The coverage-weighted blob measure (dm642/coverage.h). */
#include "uavtb/perception/dm642/coverage.h"

#include "l40_math.h"

void dm642_reciprocal_table_q16(uint32_t table[256]) {
  int32_t c;
  table[0] = 0;
  for (c = 1; c < 256; ++c) table[c] = (uint32_t)((65536 + c / 2) / c);
}

/* dst = 3 x 3 max (dilate) or min (erode) of the binary src (0 / 1), the
 * outside of the region clear for both. */
static void Binary3x3(const dm642_u8* DM642_RESTRICT src, int32_t stride, int32_t width,
                      int32_t height, int32_t erode, dm642_u8* DM642_RESTRICT dst) {
  int32_t x, y, dx, dy;
  for (y = 0; y < height; ++y) {
    for (x = 0; x < width; ++x) {
      int32_t any = 0, all = 1;
      for (dy = -1; dy <= 1; ++dy) {
        for (dx = -1; dx <= 1; ++dx) {
          const int32_t u = x + dx, v = y + dy;
          const int32_t on = u >= 0 && v >= 0 && u < width && v < height &&
                             src[v * stride + u] != 0;
          any |= on;
          all &= on;
        }
      }
      dst[y * width + x] = (dm642_u8)(erode ? all : any);
    }
  }
}

/* round(256 s / area) by a quotient and remainder split (256 s may pass
 * 2^39: s < 2^38): two run-time divisions. */
static int32_t CentroidQ8(dm642_l40 s, int32_t area) {
  const dm642_l40 q = s / area, r = s - q * area;
  return (int32_t)(q * 256 + dm642_round_div(r * 256, area));
}

int32_t dm642_blob_coverage(const dm642_u8* DM642_RESTRICT diff,
                            const dm642_u8* DM642_RESTRICT member, int32_t stride, int32_t width,
                            int32_t height, const uint32_t* DM642_RESTRICT reciprocal,
                            dm642_u8* DM642_RESTRICT half, dm642_u8* DM642_RESTRICT scratch,
                            dm642_coverage* DM642_RESTRICT out) {
  const int32_t n = width * height;
  dm642_u8* grown = scratch;
  dm642_u8* interior = scratch + n;
  dm642_u8* contrast = scratch + 2 * n;
  int32_t x, y, dx, dy;
  int32_t area = 0;
  dm642_l40 sx = 0, sy = 0;
  out->area_q8 = out->cx_q8 = out->cy_q8 = 0;
  out->x0 = out->y0 = 0;
  out->x1 = out->y1 = -1;
  if (width < 1 || height < 1 || width > 1024 || height > 1024) return DM642_ERR_DOMAIN;
  Binary3x3(member, stride, width, height, 0, grown);
  Binary3x3(member, stride, width, height, 1, interior);
  /* contrast: 5 x 5 max of diff over member pixels, as a row pass then a
   * column pass (a square's max separates) */
  for (y = 0; y < height; ++y) {
    for (x = 0; x < width; ++x) {
      dm642_u8 m = 0;
      for (dx = -2; dx <= 2; ++dx) {
        const int32_t u = x + dx;
        if (u >= 0 && u < width && member[y * stride + u] != 0 && diff[y * stride + u] > m) {
          m = diff[y * stride + u];
        }
      }
      half[y * stride + x] = m; /* the row pass, in `half` until the end */
    }
  }
  for (y = 0; y < height; ++y) {
    for (x = 0; x < width; ++x) {
      dm642_u8 m = 0;
      for (dy = -2; dy <= 2; ++dy) {
        const int32_t v = y + dy;
        if (v >= 0 && v < height && half[v * stride + x] > m) m = half[v * stride + x];
      }
      contrast[y * width + x] = m;
    }
  }
  for (y = 0; y < height; ++y) {
    for (x = 0; x < width; ++x) {
      const int32_t i = y * width + x;
      int32_t w = 0, on = 0;
      if (interior[i]) {
        w = 256;
        on = 1;
      } else if (grown[i]) {
        const int32_t c = contrast[i], d = diff[y * stride + x];
        if (c > 0) {
          w = (int32_t)(((uint32_t)d * reciprocal[c] + 128u) >> 8);
          if (w > 256) w = 256;
          on = 2 * d >= c;
        }
      }
      half[y * stride + x] = (dm642_u8)(on ? 255 : 0);
      if (on) {
        if (out->x1 < out->x0) {
          out->x0 = out->x1 = x;
          out->y0 = out->y1 = y;
        }
        if (x < out->x0) out->x0 = x;
        if (x > out->x1) out->x1 = x;
        out->y1 = y;
      }
      area += w;
      sx += (dm642_l40)w * x;
      sy += (dm642_l40)w * y;
    }
  }
  out->area_q8 = area;
  if (area > 0) {
    out->cx_q8 = CentroidQ8(sx, area);
    out->cy_q8 = CentroidQ8(sy, area);
  }
  return 0;
}

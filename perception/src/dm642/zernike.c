/* Zernike magnitudes on a 64 x 64 grid with quadrant-folded Q15 tables
 * (formats and error budget in dm642/zernike.h). */
#include "uavtb/perception/dm642/zernike.h"

#include "dm642/l40_math.h"
#include "uavtb/perception/dm642/moments.h"

enum { kGrid = DM642_ZERNIKE_GRID, kCells = DM642_ZERNIKE_QUADRANT_CELLS };

/* The disk in the region's pixel coordinates. */
typedef struct Disk {
  int32_t xc_q8, yc_q8, xc_q11, yc_q11;
  dm642_l40 r2_q16;  /* R^2 for the inside test against Q8 offsets */
  dm642_l40 r2_q20;  /* R^2 */
  int32_t scale_q22; /* (grid / 2) / R: grid cells per pixel */
} Disk;

static int32_t MakeDisk(const dm642_central_moments* c, int32_t m00, Disk* disk) {
  const dm642_l40 spread = c->mu20 + c->mu02;
  if (spread <= 0) return DM642_ERR_NO_EXTENT;
  /* r_g^2 = spread / m00 in Q16 (q/r split: no product beyond 40 bits);
   * R^2 = 6.25 r_g^2 in Q20 = r_g^2_Q16 * 100, at most 2.1e11. */
  const dm642_l40 rg2_q16 = (spread / m00) * 65536 + dm642_round_div((spread % m00) * 65536, m00);
  disk->r2_q20 = rg2_q16 * 100;
  disk->r2_q16 = dm642_round_shr(disk->r2_q20, 4);
  const int32_t r_q10 = dm642_isqrt40(disk->r2_q20); /* >= 1280: two pixels give R >= 1.25 */
  disk->scale_q22 = (int32_t)dm642_round_div((dm642_l40)1 << 37, r_q10); /* 32 * 2^22 * 2^10 / R */
  disk->xc_q8 = (c->xc_q16 + 128) >> 8;
  disk->yc_q8 = (c->yc_q16 + 128) >> 8;
  disk->xc_q11 = (c->xc_q16 + 16) >> 5;
  disk->yc_q11 = (c->yc_q16 + 16) >> 5;
  return 0;
}

/* The disk of a region beyond the order-3 moments' 256 x 256 domain: only
 * m00, the centroid and mu20 + mu02 are needed. Pass 1 sums m00, m10, m01
 * (int32: below 2^19 x 1023); the centroid in Q16 by q/r splits. Pass 2
 * sums (x - cx)^2 and (y - cy)^2 about the rounded centroid separately
 * (each below H W^3 / 3 <= 3.7e11 < 2^39 for W, H <= 1024); mu20 + mu02 =
 * those minus m00 |centroid - (cx, cy)|^2 (parallel axes), the fractional
 * part's product taken as (m00 d >> 16) d >> 16. DM642_ERR_DOMAIN when m00
 * exceeds 2^19 or R^2 in Q20 would reach 2^39 (R >= 724 px). */
static int32_t WideDisk(const dm642_u8* image, int32_t stride, int32_t width, int32_t height,
                        dm642_central_moments* c, int32_t* m00_out) {
  int32_t m00 = 0, m10 = 0, m01 = 0;
  for (int32_t y = 0; y < height; ++y) {
    const dm642_u8* row = image + y * stride;
    int32_t count = 0, sx = 0;
    for (int32_t x = 0; x < width; ++x) {
      const int32_t on = row[x] != 0;
      count += on;
      sx += on * x;
    }
    m00 += count;
    m10 += sx;
    m01 += count * y;
    if (m00 > (1 << 19)) return DM642_ERR_DOMAIN;
  }
  if (m00 == 0) return DM642_ERR_EMPTY;
  c->xc_q16 = (m10 / m00) * 65536 + (int32_t)dm642_round_div((dm642_l40)(m10 % m00) * 65536, m00);
  c->yc_q16 = (m01 / m00) * 65536 + (int32_t)dm642_round_div((dm642_l40)(m01 % m00) * 65536, m00);
  const int32_t cx = (c->xc_q16 + 32768) >> 16, cy = (c->yc_q16 + 32768) >> 16;
  dm642_l40 sxx = 0, syy = 0;
  for (int32_t y = 0; y < height; ++y) {
    const dm642_u8* row = image + y * stride;
    const dm642_l40 dy2 = (dm642_l40)(y - cy) * (y - cy);
    dm642_l40 row_xx = 0;
    int32_t count = 0;
    for (int32_t x = 0; x < width; ++x) {
      if (row[x] == 0) continue;
      row_xx += (dm642_l40)(x - cx) * (x - cx);
      ++count;
    }
    sxx += row_xx;
    syy += dy2 * count;
  }
  const dm642_l40 dx = c->xc_q16 - (dm642_l40)cx * 65536, dy = c->yc_q16 - (dm642_l40)cy * 65536;
  const dm642_l40 shift = ((((dm642_l40)m00 * dx) >> 16) * dx >> 16) +
                          ((((dm642_l40)m00 * dy) >> 16) * dy >> 16);
  /* mu20 + mu02 as one sum; MakeDisk reads only the sum (and the centroid). */
  c->mu20 = sxx - shift;
  c->mu02 = syy;
  c->mu11 = c->mu30 = c->mu21 = c->mu12 = c->mu03 = 0;
  /* R^2 in Q20 = 100 (floor(spread / m00) + 1) 2^16 at most (MakeDisk) must
   * stay below 2^39: floor(spread / m00) below 83885 (spread itself is below
   * m00 2^19 <= 2^38: every pixel within 724 px of the centroid). */
  if ((c->mu20 + c->mu02) / m00 >= 83884) return DM642_ERR_DOMAIN;
  *m00_out = m00;
  return 0;
}

/* Grid position 32 d / R + 31.5 in Q16 from a Q11 offset d (|d| <= R):
 * the Q33 product stays below 2^38. */
static int32_t GridPos(const Disk* disk, int32_t d_q11) {
  const dm642_l40 p = (dm642_l40)d_q11 * disk->scale_q22;
  return (int32_t)(p >> 17) + 63 * 32768;
}

static void AddMass(uint32_t* grid, int32_t row, int32_t col, int32_t w_q16) {
  if (row >= 0 && row < kGrid && col >= 0 && col < kGrid)
    grid[row * kGrid + col] += (uint32_t)w_q16;
}

/* Bilinear splat of the set pixels inside the disk: weights (1 - f) and f
 * in Q15, their products rounded to Q16. */
static void Splat(const dm642_u8* image, int32_t stride, int32_t width, int32_t height,
                  const Disk* disk, uint32_t* grid) {
  for (int32_t i = 0; i < kGrid * kGrid; ++i) grid[i] = 0;
  for (int32_t y = 0; y < height; ++y) {
    const dm642_l40 dy_q8 = ((dm642_l40)y << 8) - disk->yc_q8;
    if (dy_q8 * dy_q8 > disk->r2_q16) continue;
    const int32_t gy = GridPos(disk, (y << 11) - disk->yc_q11);
    const int32_t r0 = gy >> 16, fy = (gy & 0xFFFF) >> 1, gy1 = 32768 - fy;
    const dm642_u8* row = image + y * stride;
    for (int32_t x = 0; x < width; ++x) {
      if (row[x] == 0) continue;
      const dm642_l40 dx_q8 = ((dm642_l40)x << 8) - disk->xc_q8;
      if (dx_q8 * dx_q8 + dy_q8 * dy_q8 > disk->r2_q16) continue;
      const int32_t gx = GridPos(disk, (x << 11) - disk->xc_q11);
      const int32_t c0 = gx >> 16, fx = (gx & 0xFFFF) >> 1, gx1 = 32768 - fx;
      AddMass(grid, r0, c0, (gx1 * gy1 + 8192) >> 14);
      AddMass(grid, r0, c0 + 1, (fx * gy1 + 8192) >> 14);
      AddMass(grid, r0 + 1, c0, (gx1 * fy + 8192) >> 14);
      AddMass(grid, r0 + 1, c0 + 1, (fx * fy + 8192) >> 14);
    }
  }
}

/* Q16 mass to Q(f), rounded (f <= 16) or exact (f > 16). */
static int32_t ToQf(int32_t v_q16, int32_t f) {
  if (f < 16) return (int32_t)dm642_round_shr(v_q16, 16 - f);
  return v_q16 * (1 << (f - 16));
}

/* pi R^2 2^f as a mantissa below 2^30 and the right shift k it took:
 * pi R^2 2^f = d 2^k. pi in Q13 (25736, 1.6e-6 relative); R^2 first taken
 * to 23 significant bits so that the product stays within 40 bits. */
static dm642_l40 PiR2(dm642_l40 r2_q20, int32_t f, int32_t* k) {
  const int32_t e = dm642_bit_length40(r2_q20) > 23 ? dm642_bit_length40(r2_q20) - 23 : 0;
  const dm642_l40 r2 = e > 0 ? dm642_round_shr(r2_q20, e) : r2_q20;
  const dm642_l40 p = r2 * 25736; /* pi R^2 2^(33 - e) */
  const int32_t t = f - 33 + e;   /* pi R^2 2^f = p 2^t */
  const int32_t excess = dm642_bit_length40(p) + t - 30;
  *k = excess > 0 ? excess : 0;
  const int32_t shift = t - *k; /* p 2^shift is the mantissa */
  return shift >= 0 ? p * ((dm642_l40)1 << shift) : dm642_round_shr(p, -shift);
}

/* round(s (n + 1) / d) with s taken down by 2^k first; r (n + 1) < 2^34. */
static int32_t ScaleQ15(dm642_l40 s, int32_t k, int32_t n_plus_1, dm642_l40 d) {
  if (k > 0) s = dm642_round_shr(s, k);
  const dm642_l40 q = s / d, r = s % d;
  return (int32_t)(q * n_plus_1 + dm642_round_div(r * n_plus_1, d));
}

/* Folds each quadrant cell's four mirrors (g1 = (u, v), g2 = (-u, v),
 * g3 = (u, -v), g4 = (-u, -v)) into the sums the tables multiply:
 * Re = a (g1 + s g2 + g3 + s g4), Im = b (g1 - s g2 - g3 + s g4), s = (-1)^l.
 * fold = even re, even im, odd re, odd im, in Q(f). */
static void Fold(const uint32_t* grid, const dm642_zernike_tables* tables, int32_t f,
                 int32_t fold[4][kCells]) {
  for (int32_t q = 0; q < kCells; ++q) {
    const int32_t r = tables->cell_row[q], c = tables->cell_col[q];
    const int32_t mr = kGrid - 1 - r, mc = kGrid - 1 - c;
    const int32_t g1 = (int32_t)grid[r * kGrid + c], g2 = (int32_t)grid[r * kGrid + mc];
    const int32_t g3 = (int32_t)grid[mr * kGrid + c], g4 = (int32_t)grid[mr * kGrid + mc];
    fold[0][q] = ToQf(g1 + g2 + g3 + g4, f);
    fold[1][q] = ToQf(g1 - g2 - g3 + g4, f);
    fold[2][q] = ToQf(g1 - g2 + g3 - g4, f);
    fold[3][q] = ToQf(g1 + g2 - g3 - g4, f);
  }
}

/* |Z_nl| of moment j in Q15 from the folded sums of its parity: the table
 * sums (Q(f + 15), below 2^38) scaled by (n + 1) / (pi R^2 2^f) =
 * (n + 1) / (d 2^k). */
static int32_t Magnitude(const dm642_zernike_tables* tables, int32_t j, const int32_t* fold_re,
                         const int32_t* fold_im, dm642_l40 d, int32_t k) {
  const dm642_q15* t_re = tables->re[j];
  const dm642_q15* t_im = tables->im[j];
  dm642_l40 s_re = 0, s_im = 0;
  for (int32_t q = 0; q < kCells; ++q) {
    s_re = dm642_l40_add(s_re, (dm642_l40)t_re[q] * fold_re[q]);
    s_im = dm642_l40_add(s_im, (dm642_l40)t_im[q] * fold_im[q]);
  }
  const dm642_l40 re = ScaleQ15(s_re, k, tables->n[j] + 1, d);
  const dm642_l40 im = ScaleQ15(s_im, k, tables->n[j] + 1, d);
  return dm642_isqrt40(re * re + im * im);
}

int32_t dm642_zernike_magnitudes_q15(const dm642_u8* DM642_RESTRICT image, int32_t stride,
                                     int32_t width, int32_t height,
                                     const dm642_zernike_tables* DM642_RESTRICT tables,
                                     uint32_t* DM642_RESTRICT grid,
                                     int32_t magnitudes_q15[DM642_ZERNIKE_MOMENTS]) {
  for (int32_t j = 0; j < DM642_ZERNIKE_MOMENTS; ++j) magnitudes_q15[j] = 0;
  dm642_raw_moments raw;
  dm642_central_moments central;
  Disk disk;
  int32_t m00 = 0, status;
  if (width < 0 || height < 0 || width > DM642_ZERNIKE_MAX_SIDE ||
      height > DM642_ZERNIKE_MAX_SIDE) {
    return DM642_ERR_DOMAIN;
  }
  if (width <= DM642_MAX_SIDE_BINARY && height <= DM642_MAX_SIDE_BINARY) {
    status = dm642_raw_moments_u8(image, stride, width, height, DM642_WEIGHT_BINARY, &raw);
    if (status == 0) status = dm642_central_moments_from_raw(&raw, &central);
    m00 = raw.m00;
  } else {
    status = WideDisk(image, stride, width, height, &central, &m00);
  }
  if (status == 0) status = MakeDisk(&central, m00, &disk);
  if (status != 0) return status;
  Splat(image, stride, width, height, &disk, grid);
  /* m00 < 2^bitlen(m00), so the whole mass in Q(f) stays below 2^23. */
  const int32_t f = 23 - dm642_bit_length40(m00);
  int32_t fold[4][kCells];
  Fold(grid, tables, f, fold);
  int32_t k;
  const dm642_l40 d = PiR2(disk.r2_q20, f, &k);
  for (int32_t j = 0; j < DM642_ZERNIKE_MOMENTS; ++j) {
    const int32_t parity = tables->l[j] & 1;
    magnitudes_q15[j] = Magnitude(tables, j, fold[2 * parity], fold[2 * parity + 1], d, k);
  }
  return 0;
}

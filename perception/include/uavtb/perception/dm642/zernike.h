/* Zernike moment magnitudes |Z_nl|, n <= 12, in Q15 on the DM642: the
 * fixed-point twin of moments/zernike.h with grid_size = 64 and
 * radius_scale = 2.5 (its defaults otherwise), for binary silhouettes.
 *
 * Steps, as ZernikeBasis::Magnitudes with a grid:
 *  1. dm642 raw and central moments of the region; the disk radius
 *     R = 2.5 r_g, r_g^2 = (mu20 + mu02) / m00, kept as R^2 in Q22 and R in
 *     Q10 (integer square root).
 *  2. Each set pixel inside the disk ((x - xc)^2 + (y - yc)^2 <= R^2, Q8
 *     offsets) is splat bilinearly onto the 64 x 64 cell centres of the
 *     disk's bounding square: grid position 32 (x - xc) / R + 31.5 from Q11
 *     offsets and 32 / R in Q22, weights in Q16 (products of Q15 fractions,
 *     rounded). The grid holds UQ16.16 pixel mass.
 *  3. The tables hold V*_nl = R_nl(rho) e^(-i l theta) at the centres of the
 *     cells of one quadrant (u > 0, v > 0) in Q15, rounded, clamped to
 *     32767; the other quadrants follow by symmetry (u -> -u: (-1)^l conj,
 *     v -> -v: conj), so each quadrant cell folds the masses of its four
 *     mirror cells into four sums first. Those sums are taken to Q(f),
 *     f = 23 - bitlen(m00) (the whole mass then stays below 2^23), and
 *     multiplied by the table entries into 40-bit sums (below 2^38).
 *  4. Z_nl = (n + 1) / (pi R^2) sum, divided once per moment (q/r split,
 *     rounded to nearest) into Q15; |Z_nl| = floor(sqrt(re^2 + im^2)).
 * The result is within 2e-3 of the float version on leader silhouettes (the
 * test measures the largest difference); the error sources are the Q15
 * tables (< 2^-16 each), the splat weights and the offsets' rounding.
 *
 * Tables: 49 moments x 807 quadrant cells x (re, im) x 2 bytes = 158,172
 * bytes, plus the cell list (1,614 bytes) and the grid workspace (64 x 64 x 4
 * = 16,384 bytes): 176,170 bytes, 67 % of the DM642's 256 KB L2; with the
 * folded sums on the stack (4 x 807 x 4 = 12,912 bytes) 189,082 bytes, 72 %.
 * Without the fold (3,228 cells) the tables alone would be 633 KB.
 *
 * Domain: binary regions up to 256 x 256 through dm642_raw_moments_u8 and
 * dm642_central_moments_from_raw (the path the golden vectors pin); larger
 * ones, up to DM642_ZERNIKE_MAX_SIDE (1024) a side, at most 2^19 set pixels
 * and R below 724 px, through a second-order pass of their own (zernike.c,
 * WideDisk: only m00, the centroid and mu20 + mu02 are needed), so a
 * silhouette of an 800 x 600 image needs no decimation.
 */
#ifndef UAVTB_PERCEPTION_DM642_ZERNIKE_H_
#define UAVTB_PERCEPTION_DM642_ZERNIKE_H_

#include "uavtb/perception/dm642/fixed_point.h"

#ifdef __cplusplus
extern "C" {
#endif

#define DM642_ZERNIKE_MAX_ORDER 12
#define DM642_ZERNIKE_MOMENTS 49 /* (n, l), n <= 12, l = n % 2 .. n step 2 */
#define DM642_ZERNIKE_GRID 64
#define DM642_ZERNIKE_QUADRANT_CELLS 807 /* cells of one quadrant inside the disk */
#define DM642_ERR_NO_EXTENT (-5)
#define DM642_ZERNIKE_MAX_SIDE 1024

/* Moment j is (n, l) in the order of ZernikeIndices(12): by n, then l. */
typedef struct dm642_zernike_tables {
  int32_t cells;                                  /* DM642_ZERNIKE_QUADRANT_CELLS */
  uint8_t cell_row[DM642_ZERNIKE_QUADRANT_CELLS]; /* 0..31 (v > 0) */
  uint8_t cell_col[DM642_ZERNIKE_QUADRANT_CELLS]; /* 32..63 (u > 0) */
  int16_t n[DM642_ZERNIKE_MOMENTS], l[DM642_ZERNIKE_MOMENTS];
  dm642_q15 re[DM642_ZERNIKE_MOMENTS][DM642_ZERNIKE_QUADRANT_CELLS]; /* Re V*_nl */
  dm642_q15 im[DM642_ZERNIKE_MOMENTS][DM642_ZERNIKE_QUADRANT_CELLS]; /* Im V*_nl */
} dm642_zernike_tables;

/* Builds the tables (host side, in floating point: on the board they are a
 * precomputed constant image). 0 on success. Not part of the kernel
 * library's float-free objects. */
int32_t dm642_zernike_build_tables(dm642_zernike_tables* tables);

/* |Z_nl| of the binary width x height region (rows `stride` bytes apart) in
 * Q15, in the tables' moment order. `grid` is a 64 x 64 workspace. 0;
 * DM642_ERR_DOMAIN beyond the moments' domain; DM642_ERR_EMPTY for no set
 * pixel; DM642_ERR_NO_EXTENT when mu20 + mu02 = 0 (one pixel). On error the
 * magnitudes are 0, as the float version returns. */
int32_t dm642_zernike_magnitudes_q15(const dm642_u8* DM642_RESTRICT image, int32_t stride,
                                     int32_t width, int32_t height,
                                     const dm642_zernike_tables* DM642_RESTRICT tables,
                                     uint32_t* DM642_RESTRICT grid,
                                     int32_t magnitudes_q15[DM642_ZERNIKE_MOMENTS]);

#ifdef __cplusplus
}
#endif

#endif /* UAVTB_PERCEPTION_DM642_ZERNIKE_H_ */

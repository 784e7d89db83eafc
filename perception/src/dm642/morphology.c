/* Packed binary masks: packing with _cmpgtu4/_xpnd4, 3 x 3 erosion and
 * dilation as AND / OR of shifted words (32 pixels an operation). */
#include "uavtb/perception/dm642/morphology.h"

#include "uavtb/perception/dm642/c64x.h"

void dm642_pack_mask_row(const dm642_u8* DM642_RESTRICT row, int32_t width,
                         uint32_t* DM642_RESTRICT bits) {
  const int32_t words = dm642_mask_words(width);
  for (int32_t k = 0; k < words; ++k) {
    uint32_t w = 0;
    const int32_t x0 = 32 * k;
    int32_t x = x0;
    for (; x + 4 <= width && x < x0 + 32; x += 4) {
      w |= _cmpgtu4(dm642_ld4(row + x), 0) << (x - x0);
    }
    for (; x < width && x < x0 + 32; ++x) w |= (uint32_t)(row[x] != 0) << (x - x0);
    bits[k] = w;
  }
}

void dm642_unpack_mask_row(const uint32_t* DM642_RESTRICT bits, int32_t width,
                           dm642_u8* DM642_RESTRICT row) {
  int32_t x = 0;
  for (; x + 4 <= width; x += 4) dm642_st4(row + x, _xpnd4(bits[x / 32] >> (x % 32)));
  for (; x < width; ++x) row[x] = (dm642_u8)((bits[x / 32] >> (x % 32)) & 1u ? 255 : 0);
}

/* Bits of the last word of a row that are inside the image. */
static uint32_t ValidBits(int32_t width, int32_t k) {
  const int32_t left = width - 32 * k;
  return left >= 32 ? 0xFFFFFFFFu : (1u << left) - 1u;
}

/* Word k of a row with the pixels outside the image (x < 0, x >= width)
 * set to `outside` (all ones or zero). */
static uint32_t Word(const uint32_t* row, int32_t words, int32_t width, int32_t k,
                     uint32_t outside) {
  if (k < 0 || k >= words) return outside;
  const uint32_t valid = ValidBits(width, k);
  return (row[k] & valid) | (outside & ~valid);
}

/* The horizontal 3-pixel AND (erode) or OR (dilate) of word k of a row:
 * each pixel with its left (bit - 1, carried from word k - 1) and right
 * neighbour (bit + 1, carried from word k + 1). */
static uint32_t Horizontal(const uint32_t* row, int32_t words, int32_t width, int32_t k,
                           int erode) {
  const uint32_t outside = erode ? 0xFFFFFFFFu : 0u;
  const uint32_t w = Word(row, words, width, k, outside);
  const uint32_t left = (w << 1) | (Word(row, words, width, k - 1, outside) >> 31);
  const uint32_t right = (w >> 1) | (Word(row, words, width, k + 1, outside) << 31);
  return erode ? (w & left & right) : (w | left | right);
}

static void Morph3x3(const uint32_t* DM642_RESTRICT src, uint32_t* DM642_RESTRICT dst,
                     int32_t width, int32_t height, int erode) {
  const int32_t words = dm642_mask_words(width);
  const uint32_t outside_row = erode ? 0xFFFFFFFFu : 0u;
  for (int32_t y = 0; y < height; ++y) {
    const uint32_t* row = src + y * words;
    for (int32_t k = 0; k < words; ++k) {
      const uint32_t above = y > 0 ? Horizontal(row - words, words, width, k, erode) : outside_row;
      const uint32_t here = Horizontal(row, words, width, k, erode);
      const uint32_t below =
          y + 1 < height ? Horizontal(row + words, words, width, k, erode) : outside_row;
      const uint32_t v = erode ? (above & here & below) : (above | here | below);
      dst[y * words + k] = v & ValidBits(width, k);
    }
  }
}

void dm642_erode_3x3(const uint32_t* DM642_RESTRICT src, uint32_t* DM642_RESTRICT dst,
                     int32_t width, int32_t height) {
  Morph3x3(src, dst, width, height, 1);
}

void dm642_dilate_3x3(const uint32_t* DM642_RESTRICT src, uint32_t* DM642_RESTRICT dst,
                      int32_t width, int32_t height) {
  Morph3x3(src, dst, width, height, 0);
}

int32_t dm642_decimate_mask(const dm642_u8* DM642_RESTRICT src, int32_t stride, int32_t width,
                            int32_t height, int32_t factor, dm642_u8* DM642_RESTRICT dst,
                            int32_t dst_stride) {
  int32_t x, y, u, v;
  const int32_t half = factor * factor; /* 2 x count >= factor^2: at least half set */
  if (factor < 1 || factor > 16 || width < 1 || height < 1) return -1;
  for (y = 0; y < height / factor; ++y) {
    for (x = 0; x < width / factor; ++x) {
      int32_t count = 0;
      for (v = 0; v < factor; ++v) {
        const dm642_u8* row = src + (y * factor + v) * stride + x * factor;
        for (u = 0; u < factor; ++u) count += row[u] != 0;
      }
      dst[y * dst_stride + x] = (dm642_u8)(2 * count >= half ? 255 : 0);
    }
  }
  return 0;
}

/* Run-based 8-connected components: runs of each row, unions with the
 * overlapping runs of the row above, then one pass for the boxes. */
#include "uavtb/perception/dm642/components.h"

#include "uavtb/perception/dm642/c64x.h"
#include "uavtb/perception/dm642/morphology.h"

/* The first x >= from whose bit equals `want` (0 or 1), or width. The
 * lowest set bit of w is isolated as w & -w; _lmbd(1, .) counts the zeros
 * above it. */
static int32_t NextBit(const uint32_t* row, int32_t words, int32_t width, int32_t from,
                       uint32_t want) {
  if (from >= width) return width;
  const uint32_t flip = want ? 0u : 0xFFFFFFFFu;
  int32_t k = from / 32;
  uint32_t w = (row[k] ^ flip) & (0xFFFFFFFFu << (from % 32));
  while (w == 0) {
    if (++k >= words) return width;
    w = row[k] ^ flip;
  }
  const int32_t x = 32 * k + 31 - (int32_t)_lmbd(1, w & (0u - w));
  return x < width ? x : width;
}

static int32_t Find(dm642_run* runs, int32_t i) {
  while (runs[i].parent != i) {
    runs[i].parent = runs[runs[i].parent].parent; /* path halving */
    i = runs[i].parent;
  }
  return i;
}

/* Links the later root to the earlier, so a root is its component's first run. */
static void Union(dm642_run* runs, int32_t a, int32_t b) {
  a = Find(runs, a);
  b = Find(runs, b);
  if (a < b) runs[b].parent = a;
  if (b < a) runs[a].parent = b;
}

/* Runs of row y appended at runs[n...]; returns the new count or -1. */
static int32_t RowRuns(const uint32_t* row, int32_t words, int32_t width, int32_t y,
                       dm642_run* runs, int32_t n, int32_t max_runs) {
  for (int32_t x = NextBit(row, words, width, 0, 1); x < width;
       x = NextBit(row, words, width, x, 1)) {
    if (n >= max_runs) return -1;
    const int32_t end = NextBit(row, words, width, x, 0);
    runs[n].y = y;
    runs[n].x0 = x;
    runs[n].x1 = end - 1;
    runs[n].parent = n;
    ++n;
    x = end;
  }
  return n;
}

/* 8-connectivity: runs of adjacent rows touch when their column ranges
 * overlap or meet diagonally. Both lists are sorted by x0. */
static void MergeRows(dm642_run* runs, int32_t above_begin, int32_t above_end, int32_t begin,
                      int32_t end) {
  int32_t a = above_begin;
  for (int32_t i = begin; i < end; ++i) {
    while (a < above_end && runs[a].x1 < runs[i].x0 - 1) ++a;
    for (int32_t j = a; j < above_end && runs[j].x0 <= runs[i].x1 + 1; ++j) Union(runs, i, j);
  }
}

int32_t dm642_component_boxes(const uint32_t* DM642_RESTRICT bits, int32_t width, int32_t height,
                              dm642_run* DM642_RESTRICT runs, int32_t max_runs,
                              dm642_box* DM642_RESTRICT boxes, int32_t max_boxes) {
  const int32_t words = dm642_mask_words(width);
  int32_t n = 0, above_begin = 0;
  for (int32_t y = 0; y < height; ++y) {
    const int32_t begin = n;
    n = RowRuns(bits + y * words, words, width, y, runs, n, max_runs);
    if (n < 0) return DM642_ERR_TOO_MANY_RUNS;
    MergeRows(runs, above_begin, begin, begin, n);
    above_begin = begin;
  }
  int32_t count = 0;
  for (int32_t i = 0; i < n; ++i) {
    const int32_t root = Find(runs, i);
    const dm642_run* r = &runs[i];
    if (root == i) {
      if (count >= max_boxes) return DM642_ERR_TOO_MANY_BOXES;
      runs[i].label = count;
      boxes[count].x = r->x0;
      boxes[count].y = r->y;
      boxes[count].width = r->x1 - r->x0 + 1;
      boxes[count].height = 1;
      boxes[count].area = 0;
      ++count;
    } else {
      runs[i].label = runs[root].label;
    }
    dm642_box* b = &boxes[runs[i].label];
    const int32_t right = b->x + b->width - 1 > r->x1 ? b->x + b->width - 1 : r->x1;
    const int32_t left = b->x < r->x0 ? b->x : r->x0;
    b->x = left;
    b->width = right - left + 1;
    b->height = r->y - b->y + 1;
    b->area += r->x1 - r->x0 + 1;
  }
  return count;
}

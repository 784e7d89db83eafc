/* Connected components of a packed binary mask (morphology.h's layout) on
 * the DM642: 8-connected, found from runs of set pixels merged across rows
 * with a union-find over the runs, without a label image. The boxes and
 * areas are those cv::connectedComponentsWithStats (connectivity 8) gives
 * for the same mask, background excluded.
 *
 * Order: components are numbered in the raster order of their first pixel
 * (the top row's leftmost). Memory is the caller's: `runs` holds up to
 * max_runs runs, `boxes` up to max_boxes components.
 */
#ifndef UAVTB_PERCEPTION_DM642_COMPONENTS_H_
#define UAVTB_PERCEPTION_DM642_COMPONENTS_H_

#include "uavtb/perception/dm642/fixed_point.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A horizontal run of set pixels [x0, x1] in row y (workspace). */
typedef struct dm642_run {
  int32_t y, x0, x1;
  int32_t parent; /* union-find link to an earlier run, itself for a root */
  int32_t label;  /* component index, filled once the runs are merged */
} dm642_run;

/* A component's bounding box (pixels x .. x + width - 1, y .. y + height - 1)
 * and its area in pixels. */
typedef struct dm642_box {
  int32_t x, y, width, height, area;
} dm642_box;

#define DM642_ERR_TOO_MANY_RUNS (-1)
#define DM642_ERR_TOO_MANY_BOXES (-2)

/* The components of a width x height packed mask (width, height >= 1):
 * returns their number (>= 0) with the boxes written, or
 * DM642_ERR_TOO_MANY_RUNS / DM642_ERR_TOO_MANY_BOXES when the workspace is
 * too small (boxes then undefined). */
int32_t dm642_component_boxes(const uint32_t* DM642_RESTRICT bits, int32_t width, int32_t height,
                              dm642_run* DM642_RESTRICT runs, int32_t max_runs,
                              dm642_box* DM642_RESTRICT boxes, int32_t max_boxes);

#ifdef __cplusplus
}
#endif

#endif /* UAVTB_PERCEPTION_DM642_COMPONENTS_H_ */

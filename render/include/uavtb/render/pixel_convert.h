// Pixel conversions from OpenGL read-back buffers to image convention
// (private to render/). OpenGL returns rows bottom-up; images have row 0 at
// the top, so every conversion also flips vertically. Pure functions of their
// inputs: tested without a GL context.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace uavtb::render::internal {

// rgb: width*height*3 bytes, RGB, bottom-up. bgr: CV_8UC3, BGR, top-down.
void RgbBottomUpToBgr(const unsigned char* rgb, int width, int height, cv::Mat* bgr);

// depth: width*height window depths in [0, 1], bottom-up, standard (not
// reversed) mapping of the perspective frustum [znear, zfar]. depth_m: CV_32FC1
// metres along the optical axis, top-down; empty pixels read zfar.
void DepthBottomUpToMetres(const float* depth, int width, int height, double znear_m, double zfar_m,
                           cv::Mat* depth_m);

// Pixel count and tight bounds of one label in a segmentation image.
struct PixelStats {
  int count = 0;
  int u_min = 0, v_min = 0, u_max = -1, v_max = -1;
  void Add(int u, int v);
};

// Decodes MuJoCo's mjRND_IDCOLOR colours: colour = segid + 1 = r + 256 g +
// 65536 b, 0 for background. label_of_color[segid + 1] gives the label id
// (0 for geoms that belong to no object); colours beyond its size read as
// background. rgb is the read-back (rows bottom-up) of the image rectangle
// `rect`. object_id, when given: CV_16UC1 of rect's size, top-down.
// stats[label] accumulates every non-zero label in image coordinates (stats
// must be sized to the largest label + 1).
void DecodeSegmentation(const unsigned char* rgb, const cv::Rect& rect,
                        const std::vector<std::uint16_t>& label_of_color, cv::Mat* object_id,
                        std::vector<PixelStats>* stats);

// Number of non-background pixels of a segmentation read-back.
int CountCoveredPixels(const unsigned char* rgb, int width, int height);

}  // namespace uavtb::render::internal

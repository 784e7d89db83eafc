#include "uavtb/render/pixel_convert.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace uavtb::render::internal {

void RgbBottomUpToBgr(const unsigned char* rgb, int width, int height, cv::Mat* bgr) {
  // Two vectorised OpenCV passes (swap channels, then flip rows in place)
  // beat one scalar loop doing both: the 3-byte stride defeats autovectorising.
  const cv::Mat rgb_view(height, width, CV_8UC3, const_cast<unsigned char*>(rgb));
  cv::cvtColor(rgb_view, *bgr, cv::COLOR_RGB2BGR);
  cv::flip(*bgr, *bgr, 0);
}

void DepthBottomUpToMetres(const float* depth, int width, int height, double znear_m, double zfar_m,
                           cv::Mat* depth_m) {
  depth_m->create(height, width, CV_32FC1);
  // Inverse of the perspective depth mapping d = (1/zn - 1/z) / (1/zn - 1/zf):
  // z = zn zf / (zf - d (zf - zn)).
  const float numerator = static_cast<float>(znear_m * zfar_m);
  const float far = static_cast<float>(zfar_m);
  const float span = static_cast<float>(zfar_m - znear_m);
  for (int v = 0; v < height; ++v) {
    const float* src = depth + static_cast<size_t>(height - 1 - v) * width;
    float* dst = depth_m->ptr<float>(v);
    for (int u = 0; u < width; ++u) dst[u] = numerator / (far - src[u] * span);
  }
}

void PixelStats::Add(int u, int v) {
  if (count == 0) {
    u_min = u_max = u;
    v_min = v_max = v;
  } else {
    u_min = std::min(u_min, u);
    u_max = std::max(u_max, u);
    v_min = std::min(v_min, v);
    v_max = std::max(v_max, v);
  }
  ++count;
}

void DecodeSegmentation(const unsigned char* rgb, const cv::Rect& rect,
                        const std::vector<std::uint16_t>& label_of_color, cv::Mat* object_id,
                        std::vector<PixelStats>* stats) {
  if (object_id != nullptr) object_id->create(rect.height, rect.width, CV_16UC1);
  const std::uint32_t num_colors = static_cast<std::uint32_t>(label_of_color.size());
  for (int row = 0; row < rect.height; ++row) {
    const unsigned char* src = rgb + static_cast<size_t>(rect.height - 1 - row) * rect.width * 3;
    std::uint16_t* dst = object_id != nullptr ? object_id->ptr<std::uint16_t>(row) : nullptr;
    const int v = rect.y + row;
    for (int col = 0; col < rect.width; ++col, src += 3) {
      const std::uint32_t color = src[0] | (src[1] << 8) | (src[2] << 16);
      const std::uint16_t label = color < num_colors ? label_of_color[color] : 0;
      if (dst != nullptr) dst[col] = label;
      if (label != 0) (*stats)[label].Add(rect.x + col, v);
    }
  }
}

int CountCoveredPixels(const unsigned char* rgb, int width, int height) {
  const size_t n = static_cast<size_t>(width) * height * 3;
  int covered = 0;
  for (size_t i = 0; i < n; i += 3) covered += (rgb[i] | rgb[i + 1] | rgb[i + 2]) != 0;
  return covered;
}

}  // namespace uavtb::render::internal

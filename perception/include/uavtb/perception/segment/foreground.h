// Foreground silhouettes of studio images (a target on a dark, even
// background, as the leader paper's databases are): the binary mask the
// moment tables hold, and the view SIFT and ASIFT are given. Used by the
// paper's databases and tables (workflows/leader_paper).
#pragma once

#include <opencv2/core.hpp>

namespace uavtb::perception {

// The foreground of a studio image (black background), the binarisation
// every moment table and query goes through:
//   1. grey = BGR to grey;
//   2. sigma = the noise level, median |g(x+1, y) - g(x, y)| / (0.6745 sqrt 2)
//      over the image (Donoho's estimator; 0 on a clean render, whose
//      background and shading are flat);
//   3. sigma > noise_floor: Gaussian blur of sigma / noise_blur_ratio
//      pixels (at most max_blur_px), which brings white noise down to a few
//      grey levels;
//   4. threshold T0 = b + max(min_threshold, noise_k * s), b the median of
//      the (blurred) grey image and s its spread (1.4826 x its median
//      absolute deviation): the background covers most of the image, so b
//      and s are the background's level and noise;
//   5. after step 3's blur, or when the edges are blurred (the fringe of
//      pixels in (b + 2, T0] counts more than blurred_edge_px per boundary
//      pixel of the T0 mask: about 0.1 on a sharp multisampled render, also
//      under speckle or Poisson noise, 0.4 or more under motion blur of
//      LEN >= 3): T = max(T0, b + edge_fraction (m - b)), m the median of the
//      pixels above T0. A blurred step edge crosses its original position at
//      half its height; the lower fraction keeps the darkest shaded faces.
//      Sharp images keep T0, whose low level is robust to speckle noise
//      (which darkens pixels by up to 77 % at variance 0.2);
//   6. connected components (8-connected) smaller than min_component_fraction
//      of the largest are dropped (noise that survived the blur).
// Speckle and Poisson noise leave a black background black (both scale with
// the pixel value), so only Gaussian noise gets the blur. A clean render's
// mask matches the segmentation to an IoU of about 0.98 (labels.json's
// mask_iou). noise_blur_ratio, edge_fraction and blurred_edge_px were
// chosen by the agreement (IoU) of the masks of distorted and clean
// Database-2 images (10 views): 0.99 / 0.97 / 0.95 at Gaussian variance
// 0.01 / 0.05 / 0.20, 0.98 / 0.96 / 0.92 at motion blur LEN 5 / 11 / 21
// (0.88 at LEN 21 with T0 alone).
struct ForegroundOptions {
  int min_threshold = 24;  // grey levels above the background
  double noise_floor = 2.0;
  double noise_blur_ratio = 16.0;
  double max_blur_px = 10.0;
  double noise_k = 5.0;
  double edge_fraction = 0.3;
  double blurred_edge_px = 0.3;
  double min_component_fraction = 0.05;
};
cv::Mat ForegroundMask(const cv::Mat& image, const ForegroundOptions& options = {});

// What SIFT and ASIFT see: the grey image with the background outside
// `mask` set to black, cropped to the mask's bounding box plus `margin_px`
// (the blob the identification stage is handed); blurred as in
// ForegroundMask's step 3, but with the noise level measured inside the mask
// (speckle and Poisson noise, which leave the background black, count
// there). Empty when the mask is empty.
cv::Mat FeatureView(const cv::Mat& image, const cv::Mat& mask, int margin_px = 8,
                    const ForegroundOptions& options = {});

}  // namespace uavtb::perception

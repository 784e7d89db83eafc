// ForegroundMask and FeatureView (segment/foreground.h): how a studio image becomes
// the binary silhouette the moment tables hold, and the view SIFT and ASIFT
// are given.
#include "uavtb/perception/segment/foreground.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace uavtb::perception {
namespace {

cv::Mat Grey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

// The value below which half of the histogram's counts lie.
int HistogramMedian(const std::array<long, 256>& h, long total) {
  long seen = 0;
  for (int v = 0; v < 256; ++v) {
    seen += h[v];
    if (2 * seen >= total) return v;
  }
  return 255;
}

// Donoho's estimator on horizontal neighbour differences: for white noise of
// deviation sigma, |g(x+1) - g(x)| has median 0.6745 sqrt(2) sigma.
// Within `mask` (pairs of neighbours both in it) when one is given.
double NoiseSigma(const cv::Mat& grey, const cv::Mat& mask = cv::Mat()) {
  std::array<long, 256> h{};
  long n = 0;
  for (int r = 0; r < grey.rows; ++r) {
    const uchar* p = grey.ptr<uchar>(r);
    const uchar* m = mask.empty() ? nullptr : mask.ptr<uchar>(r);
    for (int c = 0; c + 1 < grey.cols; ++c) {
      if (m != nullptr && (m[c] == 0 || m[c + 1] == 0)) continue;
      ++h[std::abs(p[c + 1] - p[c])];
      ++n;
    }
  }
  return n > 0 ? HistogramMedian(h, n) / (0.6745 * std::sqrt(2.0)) : 0.0;
}

// The background's level (the image median) and its spread (1.4826 x the
// median absolute deviation).
void BackgroundLevel(const cv::Mat& grey, int* level, double* spread) {
  std::array<long, 256> h{};
  for (int r = 0; r < grey.rows; ++r) {
    const uchar* p = grey.ptr<uchar>(r);
    for (int c = 0; c < grey.cols; ++c) ++h[p[c]];
  }
  const long n = static_cast<long>(grey.total());
  *level = HistogramMedian(h, n);
  std::array<long, 256> d{};
  for (int v = 0; v < 256; ++v) d[std::abs(v - *level)] += h[v];
  *spread = 1.4826 * HistogramMedian(d, n);
}

// Drops the 8-connected components smaller than `fraction` of the largest.
cv::Mat KeepLargeComponents(const cv::Mat& mask, double fraction) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int largest = 0;
  for (int i = 1; i < n; ++i) largest = std::max(largest, stats.at<int>(i, cv::CC_STAT_AREA));
  std::vector<uchar> keep(static_cast<size_t>(std::max(n, 1)), 0);
  for (int i = 1; i < n; ++i) {
    keep[i] = stats.at<int>(i, cv::CC_STAT_AREA) >= fraction * largest ? 255 : 0;
  }
  cv::Mat out(mask.size(), CV_8UC1);
  for (int r = 0; r < mask.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    uchar* o = out.ptr<uchar>(r);
    for (int c = 0; c < mask.cols; ++c) o[c] = keep[l[c]];
  }
  return out;
}

// Step 3 of ForegroundMask: a Gaussian blur when the image is noisy; true
// when it blurred.
bool Denoise(cv::Mat& grey, const ForegroundOptions& o) {
  const double sigma = NoiseSigma(grey);
  if (sigma <= o.noise_floor) return false;
  cv::Mat blurred;
  cv::GaussianBlur(grey, blurred, cv::Size(0, 0),
                   std::clamp(sigma / o.noise_blur_ratio, 0.5, o.max_blur_px));
  grey = blurred;
  return true;
}

// Edge width: the pixels above the background's level but not above the
// threshold (the fringe) per boundary pixel of the mask. About 0.1 on a
// sharp, multisampled render, with speckle or Poisson noise too; 0.4 and
// more under motion blur of LEN >= 3.
double FringeWidth(const cv::Mat& grey, const cv::Mat& mask, int level, double threshold) {
  cv::Mat eroded;
  cv::erode(mask, eroded, cv::Mat());
  const int boundary = cv::countNonZero(mask & ~eroded);
  const int fringe = cv::countNonZero((grey > level + 2) & (grey <= threshold));
  return boundary > 0 ? static_cast<double>(fringe) / boundary : 0.0;
}

}  // namespace

cv::Mat ForegroundMask(const cv::Mat& image, const ForegroundOptions& o) {
  if (image.empty()) return cv::Mat();
  cv::Mat grey = Grey(image);
  const bool denoised = Denoise(grey, o);
  int level = 0;
  double spread = 0;
  BackgroundLevel(grey, &level, &spread);
  double threshold = level + std::max<double>(o.min_threshold, o.noise_k * spread);
  cv::Mat mask;
  cv::threshold(grey, mask, std::min(threshold, 254.0), 255, cv::THRESH_BINARY);
  if (!denoised && FringeWidth(grey, mask, level, threshold) <= o.blurred_edge_px) {
    return KeepLargeComponents(mask, o.min_component_fraction);
  }
  // Blur (the camera's or the denoising's) spreads every edge over a few
  // pixels, and a step edge keeps its place where it crosses half its
  // height: the threshold moves part of the way up to the object's median.
  std::array<long, 256> h{};
  long n = 0;
  for (int r = 0; r < grey.rows; ++r) {
    const uchar* g = grey.ptr<uchar>(r);
    const uchar* m = mask.ptr<uchar>(r);
    for (int c = 0; c < grey.cols; ++c) {
      if (m[c] != 0) ++h[g[c]], ++n;
    }
  }
  if (n > 0) {
    threshold = std::max(threshold, level + o.edge_fraction * (HistogramMedian(h, n) - level));
    cv::threshold(grey, mask, std::min(threshold, 254.0), 255, cv::THRESH_BINARY);
  }
  return KeepLargeComponents(mask, o.min_component_fraction);
}

cv::Mat FeatureView(const cv::Mat& image, const cv::Mat& mask, int margin_px,
                    const ForegroundOptions& o) {
  const cv::Rect box = cv::boundingRect(mask);
  if (box.empty()) return cv::Mat();
  cv::Mat grey = Grey(image).clone();
  // The noise inside the object: speckle and Poisson noise leave the
  // background black, so the whole image's estimate would miss them.
  const double sigma = NoiseSigma(grey, mask);
  if (sigma > o.noise_floor) {
    cv::Mat blurred;
    cv::GaussianBlur(grey, blurred, cv::Size(0, 0),
                     std::clamp(sigma / o.noise_blur_ratio, 0.5, o.max_blur_px));
    grey = blurred;
  }
  const cv::Rect crop = cv::Rect(box.x - margin_px, box.y - margin_px, box.width + 2 * margin_px,
                                 box.height + 2 * margin_px) &
                        cv::Rect(0, 0, grey.cols, grey.rows);
  cv::Mat view = cv::Mat::zeros(crop.size(), CV_8UC1);
  grey(crop).copyTo(view, mask(crop));
  return view;
}

}  // namespace uavtb::perception

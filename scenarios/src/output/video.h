// Camera video with overlays (detection box, track state, estimated range),
// Motion-JPEG in AVI through OpenCV's built-in encoder (no codec packages).
// Written under a temporary name and renamed by Finish().
#pragma once

#include <filesystem>
#include <memory>
#include <opencv2/videoio.hpp>

#include "uavtb/core/status.h"
#include "uavtb/perception/messages.h"
#include "uavtb/render/frame.h"

namespace uavtb::scenarios {

class VideoRecorder {
 public:
  VideoRecorder(std::filesystem::path path, double fps) : path_(std::move(path)), fps_(fps) {}
  ~VideoRecorder();

  // Draws the overlays on a copy of the frame and appends it.
  Status Add(const render::Frame& frame, const perception::Detections& detections,
             const perception::LeaderEstimate* estimate, const render::ObjectLabel* truth);
  // The landing pipeline's overlay instead: the spot and its clear disc
  // (green when accepted, orange when not) and the clearance; `spot` null
  // when the pipeline skipped the frame.
  Status AddLanding(const render::Frame& frame, const perception::LandingSpotEstimate* spot);
  // Closes the file and renames it to its final name.
  Status Finish();

 private:
  // The frame as BGR in canvas_, the writer open; false when it cannot be.
  Status Begin(const render::Frame& frame, cv::Mat& bgr);
  void DrawZoomInset(const cv::Mat& image, const perception::Detections& detections,
                     const render::ObjectLabel* truth);

  std::filesystem::path path_, tmp_;
  double fps_;
  std::unique_ptr<cv::VideoWriter> writer_;
  cv::Mat canvas_;
};

}  // namespace uavtb::scenarios

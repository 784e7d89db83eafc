#include "video.h"

#include <unistd.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "uavtb/core/atomic_file.h"

namespace uavtb::scenarios {

VideoRecorder::~VideoRecorder() {
  if (writer_) {
    writer_->release();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);  // an unfinished video is not left behind
  }
}

void VideoRecorder::DrawZoomInset(const cv::Mat& image, const perception::Detections& detections,
                                  const render::ObjectLabel* truth) {
  // A 4x magnified patch around the first detection (else the true target) in
  // the top-right corner: at 20 m the leader is only a dozen pixels wide.
  constexpr int kPatchW = 60, kPatchH = 40, kZoom = 4;
  cv::Point2d centre;
  if (!detections.empty()) {
    centre = (detections.front().box.tl() + detections.front().box.br()) * 0.5;
  } else if (truth && truth->in_view) {
    centre = (cv::Point2d(truth->box.tl()) + cv::Point2d(truth->box.br())) * 0.5;
  } else {
    return;
  }
  cv::Rect patch(static_cast<int>(centre.x) - kPatchW / 2, static_cast<int>(centre.y) - kPatchH / 2,
                 kPatchW, kPatchH);
  patch &= cv::Rect(0, 0, image.cols, image.rows);
  const cv::Size inset_size(kPatchW * kZoom, kPatchH * kZoom);
  if (patch.area() == 0 || canvas_.cols < inset_size.width + 8 ||
      canvas_.rows < inset_size.height + 56) {
    return;
  }
  cv::Mat zoomed;
  cv::resize(image(patch), zoomed, cv::Size(patch.width * kZoom, patch.height * kZoom), 0, 0,
             cv::INTER_NEAREST);
  const cv::Rect where(canvas_.cols - zoomed.cols - 4, 52, zoomed.cols, zoomed.rows);
  zoomed.copyTo(canvas_(where));
  cv::rectangle(canvas_, where, cv::Scalar(255, 255, 255), 1);
  cv::putText(canvas_, "4x", where.tl() + cv::Point(4, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

Status VideoRecorder::Begin(const render::Frame& frame, cv::Mat& bgr) {
  // Infrared frames are grey; a dropped frame has no image and shows black.
  if (frame.image.empty()) {
    bgr = cv::Mat::zeros(frame.camera_model.height(), frame.camera_model.width(), CV_8UC3);
  } else if (frame.image.channels() == 1) {
    cv::cvtColor(frame.image, bgr, cv::COLOR_GRAY2BGR);
  } else {
    bgr = frame.image;
  }
  if (!writer_) {
    // The temporary keeps the .avi extension so OpenCV picks the container.
    tmp_ = path_.parent_path() /
           (".tmp-" + std::to_string(::getpid()) + "-" + path_.filename().string());
    writer_ = std::make_unique<cv::VideoWriter>();
    if (!writer_->open(tmp_.string(), cv::CAP_OPENCV_MJPEG,
                       cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps_, bgr.size())) {
      writer_.reset();
      return Status::Internal("cannot open video " + tmp_.string());
    }
    // Quality 75 keeps a 60 s 640x480 video near 15 MB while overlays stay sharp.
    writer_->set(cv::VIDEOWRITER_PROP_QUALITY, 75);
  }
  bgr.copyTo(canvas_);
  return Status::Ok();
}

Status VideoRecorder::AddLanding(const render::Frame& frame,
                                 const perception::LandingSpotEstimate* spot) {
  cv::Mat bgr;
  if (Status st = Begin(frame, bgr); !st.ok()) return st;
  const bool seen = spot && spot->found;
  const cv::Scalar colour = seen && spot->accepted ? cv::Scalar(0, 220, 0) : cv::Scalar(0, 140, 255);
  if (spot && !spot->obstacle_mask.empty()) {
    // The obstacle mask, tinted red over the frame.
    cv::Mat mask;
    cv::resize(spot->obstacle_mask, mask, canvas_.size(), 0, 0, cv::INTER_NEAREST);
    cv::Mat tinted = canvas_.clone();
    tinted.setTo(cv::Scalar(0, 0, 255), mask);
    cv::addWeighted(canvas_, 0.55, tinted, 0.45, 0, canvas_);
  }
  if (seen) {
    const cv::Point c(cvRound(spot->spot_px.x()), cvRound(spot->spot_px.y()));
    cv::circle(canvas_, c, std::max(2, cvRound(spot->clearance_px)), colour, 2, cv::LINE_AA);
    cv::drawMarker(canvas_, c, colour, cv::MARKER_CROSS, 12, 2);
  }
  char line[160];
  if (seen) {
    std::snprintf(line, sizeof line, "t %.2f s  spot %s, clearance %.1f m%s", ToSeconds(frame.stamp),
                  spot->accepted ? "accepted" : "too small", spot->clearance_m,
                  frame.valid ? "" : "  (frame dropped)");
  } else {
    std::snprintf(line, sizeof line, "t %.2f s  no spot%s", ToSeconds(frame.stamp),
                  frame.valid ? "" : "  (frame dropped)");
  }
  cv::rectangle(canvas_, cv::Rect(0, 0, canvas_.cols, 28), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(canvas_, line, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, colour, 1,
              cv::LINE_AA);
  writer_->write(canvas_);
  return Status::Ok();
}

Status VideoRecorder::Add(const render::Frame& frame, const perception::Detections& detections,
                          const perception::LeaderEstimate* estimate,
                          const render::ObjectLabel* truth) {
  cv::Mat bgr;
  if (Status st = Begin(frame, bgr); !st.ok()) return st;
  if (truth && truth->in_view) {
    cv::rectangle(canvas_, truth->box, cv::Scalar(200, 200, 200), 1);
  }
  for (const auto& d : detections) {
    cv::rectangle(canvas_, cv::Rect(d.box) + cv::Point(-3, -3) + cv::Size(6, 6),
                  cv::Scalar(0, 220, 0), 2);
  }
  char line[160];
  // A camera without perception shows its name instead of a track state.
  const std::string state =
      estimate ? std::string("track ") + perception::TrackStateName(estimate->state) : frame.camera;
  std::snprintf(line, sizeof line, "t %.2f s  %s%s", ToSeconds(frame.stamp), state.c_str(),
                frame.valid ? "" : "  (frame dropped)");
  const cv::Scalar colour = (estimate && estimate->state == perception::TrackState::kTracked)
                                ? cv::Scalar(0, 220, 0)
                                : cv::Scalar(0, 140, 255);
  cv::rectangle(canvas_, cv::Rect(0, 0, canvas_.cols, 48), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(canvas_, line, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, colour, 1,
              cv::LINE_AA);
  if (estimate) {
    std::snprintf(line, sizeof line, "range est %.1f m  true %.1f m", estimate->range_m,
                  truth ? truth->range_m : 0.0);
    cv::putText(canvas_, line, cv::Point(8, 40), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
  }
  DrawZoomInset(bgr, detections, truth);
  writer_->write(canvas_);
  return Status::Ok();
}

Status VideoRecorder::Finish() {
  if (!writer_) return Status::Ok();
  writer_->release();
  writer_.reset();
  return CommitTempFile(tmp_, path_);
}

}  // namespace uavtb::scenarios

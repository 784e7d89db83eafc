// The one PNG writer of the project (plots, contact sheets, dataset frames,
// the paper's databases): libpng directly, one fixed row filter and zlib
// level 1. OpenCV's encoder lets libpng try every filter on every row, which
// costs more than the compression itself.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "uavtb/core/status.h"

namespace uavtb::scenarios {

// 8-bit BGR (written as RGB), 8-bit grey or 16-bit grey. `sub_filter`: the
// PNG "Sub" row filter (smooth images, depth); otherwise "None" (masks).
StatusOr<std::string> EncodePng(const cv::Mat& image, bool sub_filter);

// EncodePng, then WriteFileAtomic. Errors: an image type EncodePng does not
// take (internal), the disk (its message names the file).
Status WritePng(const std::filesystem::path& path, const cv::Mat& image, bool sub_filter = true);

}  // namespace uavtb::scenarios

#include "uavtb/scenarios/output/png.h"

#include <png.h>

#include <vector>

#include "uavtb/core/atomic_file.h"

namespace uavtb::scenarios {
namespace {

void Append(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void Flush(png_structp) {}

}  // namespace

StatusOr<std::string> EncodePng(const cv::Mat& image, bool sub_filter) {
  const int type = image.type();
  if (type != CV_8UC3 && type != CV_8UC1 && type != CV_16UC1) {
    return Status::Internal("png: unsupported image type " + std::to_string(type));
  }
  std::string out;
  // Room for a typical result up front: growing the string as libpng hands
  // over its chunks costs more than a third of the encoding (reallocation
  // and first-touch page faults).
  out.reserve(image.total() * image.elemSize() / 2 + 1024);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    return Status::Internal("png: out of memory");
  }
  // libpng reports errors by longjmp; nothing here owns resources past it.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return Status::Internal("png: encoding failed");
  }
  png_set_write_fn(png, &out, &Append, &Flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols),
               static_cast<png_uint_32>(image.rows), type == CV_16UC1 ? 16 : 8,
               type == CV_8UC3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, sub_filter ? PNG_FILTER_SUB : PNG_FILTER_NONE);
  png_set_compression_level(png, 1);
  png_write_info(png, info);
  if (type == CV_8UC3) png_set_bgr(png);
  if (type == CV_16UC1) png_set_swap(png);  // PNG stores 16-bit samples big-endian
  std::vector<png_bytep> rows(static_cast<size_t>(image.rows));
  for (int r = 0; r < image.rows; ++r) rows[r] = const_cast<png_bytep>(image.ptr<png_byte>(r));
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

Status WritePng(const std::filesystem::path& path, const cv::Mat& image, bool sub_filter) {
  StatusOr<std::string> png = EncodePng(image, sub_filter);
  if (!png.ok()) return Status::Internal(path.string() + ": " + png.status().message());
  return WriteFileAtomic(path, png.value());
}

}  // namespace uavtb::scenarios

#include "png_decode.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "baseplan/common/libpng_callbacks.h"

namespace baseplan::perception {
namespace {

using libpng::ErrorText;
using libpng::littleEndian;

struct Input {
  const unsigned char* data;
  std::size_t size;
  std::size_t pos;
};

void readFromMemory(png_structp png, png_bytep out, png_size_t n) {
  Input& in = *static_cast<Input*>(png_get_io_ptr(png));
  if (n > in.size - in.pos) png_error(png, "the file ends inside the image (truncated)");
  std::memcpy(out, in.data + in.pos, n);
  in.pos += n;
}

// OpenCV's type for a PNG read unchanged (grfmt_png.cpp, readHeader): 3 channels for RGB and
// palette images, 4 when they have a transparency chunk or an alpha channel (grey + alpha too),
// else 1; 16-bit samples stay 16-bit.
int unchangedType(int bit_depth, int colour, bool transparency) {
  int channels = 1;
  if (colour == PNG_COLOR_TYPE_RGB || colour == PNG_COLOR_TYPE_PALETTE)
    channels = transparency ? 4 : 3;
  else if (colour == PNG_COLOR_TYPE_GRAY_ALPHA || colour == PNG_COLOR_TYPE_RGB_ALPHA)
    channels = 4;
  return CV_MAKETYPE(bit_depth == 16 ? CV_16U : CV_8U, channels);
}

// Everything libpng's longjmp may skip lives outside this function's frame (no destructor runs
// across it): the image and row pointers are the caller's, the error text a fixed buffer.
bool decodeInto(Input& in, PngMode mode, cv::Mat* image, std::vector<png_bytep>* rows,
                bool* declined, ErrorText& error) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, libpng::keepErrorAndJump,
                                           libpng::ignoreWarning);
  if (png == nullptr) {
    std::snprintf(error, sizeof error, "libpng could not start");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  png_infop end = info ? png_create_info_struct(png) : nullptr;
  if (end == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, &end);
    return false;
  }
  png_set_read_fn(png, &in, readFromMemory);
  png_read_info(png, info);
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, colour = 0;
  png_get_IHDR(png, info, &width, &height, &bit_depth, &colour, nullptr, nullptr, nullptr);
  if (mode == PngMode::kGrey8 && png_get_valid(png, info, PNG_INFO_eXIf)) {
    *declined = true;  // imdecode turns the image by the EXIF orientation: left to OpenCV
    png_destroy_read_struct(&png, &info, &end);
    return true;
  }
  png_bytep trans = nullptr;
  int num_trans = 0;
  png_color_16p trans_values = nullptr;
  png_get_tRNS(png, info, &trans, &num_trans, &trans_values);
  const int type =
      mode == PngMode::kGrey8 ? CV_8UC1 : unchangedType(bit_depth, colour, num_trans > 0);
  const int channels = CV_MAT_CN(type);
  // The transformations of OpenCV's PngDecoder::readData, in its order.
  if (CV_MAT_DEPTH(type) == CV_8U && bit_depth == 16)
    png_set_strip_16(png);
  else if (littleEndian())
    png_set_swap(png);
  if (channels < 4)
    png_set_strip_alpha(png);
  else
    png_set_tRNS_to_alpha(png);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((colour & PNG_COLOR_MASK_COLOR) == 0 && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if ((colour & PNG_COLOR_MASK_COLOR) && channels > 1)
    png_set_bgr(png);
  else if (channels > 1)
    png_set_gray_to_rgb(png);
  else
    png_set_rgb_to_gray(png, 1, 0.299, 0.587);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  image->create(static_cast<int>(height), static_cast<int>(width), type);
  if (png_get_rowbytes(png, info) > image->step[0])
    png_error(png, "the decoded rows are longer than the image's");
  rows->resize(height);
  for (png_uint_32 y = 0; y < height; ++y) (*rows)[y] = image->ptr(static_cast<int>(y));
  png_read_image(png, rows->data());
  png_read_end(png, end);
  png_destroy_read_struct(&png, &info, &end);
  return true;
}

}  // namespace

PngDecoding decodePng(const std::string& bytes, PngMode mode) {
  PngDecoding out;
  Input in{reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), 0};
  std::vector<png_bytep> rows;
  ErrorText error = "";
  if (!decodeInto(in, mode, &out.image, &rows, &out.declined, error)) {
    out.image.release();
    out.error = error[0] != '\0' ? error : "libpng stopped without a message";
  }
  return out;
}

}  // namespace baseplan::perception

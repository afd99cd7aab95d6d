#include "baseplan/common/png_encode.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <string>

#include "baseplan/common/error.h"
#include "baseplan/common/libpng_callbacks.h"

namespace baseplan {
namespace {

void appendToString(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))
      ->append(reinterpret_cast<const char*>(data), length);
}

void flushNothing(png_structp) {}

using libpng::ErrorText;
using libpng::littleEndian;

// Everything libpng's longjmp may skip lives outside this function's frame (no destructor runs
// across it): `out` is the caller's, the error text a fixed buffer.
bool encodeInto(const PngPixels& p, std::string* out, ErrorText& error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, libpng::keepErrorAndJump,
                                            libpng::ignoreWarning);
  if (png == nullptr) {
    std::snprintf(error, sizeof error, "libpng could not start");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, appendToString, flushNothing);
  png_set_compression_level(png, 1);
  png_set_compression_strategy(png, Z_RLE);
  const int colour = p.channels == 1   ? PNG_COLOR_TYPE_GRAY
                     : p.channels == 3 ? PNG_COLOR_TYPE_RGB
                                       : PNG_COLOR_TYPE_RGB_ALPHA;
  png_set_IHDR(png, info, static_cast<png_uint_32>(p.width), static_cast<png_uint_32>(p.height),
               p.bit_depth, colour, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (p.channels >= 3) png_set_bgr(png);
  if (p.bit_depth == 16 && littleEndian()) png_set_swap(png);
  for (int row = 0; row < p.height; ++row)
    png_write_row(png, p.data + static_cast<std::size_t>(row) * p.row_bytes);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string encodePng(const PngPixels& pixels) {
  if (pixels.data == nullptr || pixels.width < 1 || pixels.height < 1)
    throw InputError::field("PNG", "image", "a non-empty image",
                            std::to_string(pixels.width) + " x " + std::to_string(pixels.height));
  if (pixels.channels != 1 && pixels.channels != 3 && pixels.channels != 4)
    throw InputError::field("PNG", "channels", "1, 3 or 4", std::to_string(pixels.channels));
  if (pixels.bit_depth != 8 && pixels.bit_depth != 16)
    throw InputError::field("PNG", "bit depth", "8 or 16 bits (unsigned samples)",
                            pixels.bit_depth == 0 ? std::string("another sample type")
                                                  : std::to_string(pixels.bit_depth));
  const std::size_t min_row =
      static_cast<std::size_t>(pixels.width) * pixels.channels * (pixels.bit_depth / 8);
  if (pixels.row_bytes < min_row)
    throw InputError::field("PNG", "row bytes", "at least " + std::to_string(min_row),
                            std::to_string(pixels.row_bytes));
  std::string out;
  ErrorText error = {};
  if (!encodeInto(pixels, &out, error))
    throw InputError::field("PNG", "image", "an image libpng can encode", error);
  return out;
}

}  // namespace baseplan

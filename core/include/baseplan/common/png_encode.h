#pragma once
// Encoding an image as PNG without an image library's codec stack: libpng only. (OpenCV's
// imgcodecs loads GDAL and about 140 other shared libraries, which cost a tool 0.1 s at every
// start.) The pixels are plain data, so this header needs no OpenCV; encodeMatPng takes a cv::Mat.

#include <cstddef>
#include <string>

namespace baseplan {

/// Pixels in memory, row after row. Channel order as OpenCV keeps it: 1 gray, 3 blue-green-red,
/// 4 blue-green-red-alpha; 16-bit samples in the machine's byte order.
struct PngPixels {
  const unsigned char* data = nullptr;
  int width = 0;              ///< [px], 1 to 2^31 - 1
  int height = 0;             ///< [px], 1 to 2^31 - 1
  std::size_t row_bytes = 0;  ///< bytes from one row to the next (>= width x channels x bytes)
  int channels = 1;           ///< 1, 3 or 4
  int bit_depth = 8;          ///< 8 or 16 (unsigned samples)
};

/// The PNG file of `pixels` (zlib level 1 and run-length strategy, as OpenCV writes PNG by
/// default; no ancillary chunks). Throws InputError for an empty image or another channel count or
/// bit depth, and when libpng reports an error.
std::string encodePng(const PngPixels& pixels);

/// encodePng of a cv::Mat (a template, so that this header needs no OpenCV): CV_8U or CV_16U
/// samples (depth() 0 or 2), 1, 3 (BGR) or 4 (BGRA) channels. Other depths are refused.
template <class CvMat>
std::string encodeMatPng(const CvMat& m) {
  const int bits = m.depth() == 0 ? 8 : m.depth() == 2 ? 16 : 0;
  return encodePng({m.data, m.cols, m.rows, m.step[0], m.channels(), bits});
}

}  // namespace baseplan

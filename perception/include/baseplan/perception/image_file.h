#pragma once
// Reading image files without trusting them: the format is recognised by its first bytes (PNG,
// TIFF, JPEG; anything else is refused), the image size is read from the file's header and checked
// against kMaxImageSide / kMaxImagePixels (camera_intrinsics.h) before the decoder allocates
// anything, and a decoder error (libpng's, or OpenCV's cv::Exception) becomes an InputError naming
// the file. Files are
// read through common/input_file.h (only regular files, at most kMaxImageFileBytes).

#include <opencv2/core.hpp>

#include <string>

namespace baseplan::perception {

struct ImageHeader {
  std::string format;  ///< "PNG", "TIFF" or "JPEG"
  int width = 0;       ///< [px]
  int height = 0;      ///< [px]
};

/// The format and size stated by the first bytes of an image file. Throws InputError (naming
/// `source`) for another format, a truncated or inconsistent header, or a size over the limits.
ImageHeader readImageHeader(const std::string& bytes, const std::string& source);

/// Decodes an image held in memory after readImageHeader, as cv::imdecode with `imread_flags`
/// (cv::IMREAD_*) does: PNG read unchanged or as grey by libpng (src/depth/png_decode.h), the rest
/// by imdecode from OpenCV's imgcodecs, loaded at the first such image (src/depth/opencv_decode.h).
/// Throws InputError naming `source`.
cv::Mat decodeImage(const std::string& bytes, const std::string& source, int imread_flags);

/// Reads and decodes an image file; `what` names the expected content in errors ("tag image").
cv::Mat readImageFile(const std::string& path, int imread_flags, const std::string& what);

/// A PNG of `image` with a tEXt chunk "Software: <software>" after its header, which
/// isMarkedPng recognises: a tool writing a single PNG replaces only a PNG it wrote itself.
/// Throws InputError when OpenCV cannot encode the image.
std::string encodeMarkedPng(const cv::Mat& image, const std::string& software);
/// Whether `path` is a regular file holding a PNG that encodeMarkedPng wrote for `software`.
bool isMarkedPng(const std::string& path, const std::string& software);

}  // namespace baseplan::perception

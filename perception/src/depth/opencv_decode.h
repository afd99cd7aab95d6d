#pragma once
// cv::imdecode with OpenCV's imgcodecs loaded only when an image needs it (TIFF, JPEG, and the
// PNG files png_decode.h leaves to it). Linking imgcodecs makes every tool load it at start, with
// GDAL and about 110 other shared libraries (0.1 s per start); tools reading PNG only, and runs
// that stop before reading an image, never load it. Internal to perception (image_file.cpp).

#include <opencv2/core.hpp>

#include <string>

namespace baseplan::perception {

/// cv::imdecode(bytes, imread_flags) from the imgcodecs library loaded at the first call (thread
/// safe). Throws InputError naming `source` when the library cannot be loaded; exceptions of
/// imdecode (cv::Exception) pass through.
cv::Mat imdecodeOnDemand(const std::string& bytes, int imread_flags, const std::string& source);

}  // namespace baseplan::perception

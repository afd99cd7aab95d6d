#pragma once
// Decoding PNG with libpng alone, as OpenCV's imdecode does it (the same libpng transformations,
// so the same pixels), without loading OpenCV's imgcodecs and the ~110 shared libraries it brings
// (GDAL, Poppler, HDF5, …): a tool that reads PNG starts about 0.1 s sooner. Internal to
// perception: image_file.cpp calls it, and OpenCV (opencv_decode.h) for the other formats.

#include <opencv2/core.hpp>

#include <string>

namespace baseplan::perception {

/// How a decoded PNG is returned, as cv::imdecode's two flags that perception uses.
enum class PngMode {
  kUnchanged,  ///< IMREAD_UNCHANGED: 8 or 16-bit samples; 1 (grey), 3 (BGR) or 4 (BGRA) channels
  kGrey8,      ///< IMREAD_GRAYSCALE: 8-bit grey (colour by libpng's 0.299 R + 0.587 G + 0.114 B)
};

/// The outcome of decodePng. `declined`: the file holds something this decoder leaves to OpenCV
/// (an eXIf chunk in kGrey8 mode, whose orientation imdecode applies), nothing was decoded.
struct PngDecoding {
  cv::Mat image;  ///< the pixels; empty when declined or failed
  bool declined = false;
  std::string error;  ///< libpng's message when decoding failed (a damaged or truncated file)
};

/// Decodes the PNG file held in `bytes`. Never throws for bad content: a failure is `error`.
/// The caller has checked the size stated in the header (readImageHeader).
PngDecoding decodePng(const std::string& bytes, PngMode mode);

}  // namespace baseplan::perception

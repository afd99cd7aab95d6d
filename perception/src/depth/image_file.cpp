#include "baseplan/perception/image_file.h"

// The IMREAD_* flags only: imgcodecs is loaded on demand (opencv_decode.h), not linked.
#include <opencv2/imgcodecs.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"
#include "baseplan/common/png_encode.h"
#include "baseplan/perception/camera_intrinsics.h"
#include "opencv_decode.h"
#include "png_decode.h"

namespace baseplan::perception {
namespace {

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}

// Reads 16/32-bit integers of a TIFF in its byte order.
struct TiffReader {
  const unsigned char* data;
  std::size_t size;
  bool little;
  bool has(std::size_t offset, std::size_t n) const { return offset <= size && n <= size - offset; }
  std::uint32_t u16(std::size_t o) const {
    return little ? (data[o] | (data[o + 1] << 8)) : ((data[o] << 8) | data[o + 1]);
  }
  std::uint32_t u32(std::size_t o) const {
    return little ? (std::uint32_t{data[o]} | (std::uint32_t{data[o + 1]} << 8) |
                     (std::uint32_t{data[o + 2]} << 16) | (std::uint32_t{data[o + 3]} << 24))
                  : be32(data + o);
  }
};

[[noreturn]] void bad(const std::string& source, const std::string& field,
                      const std::string& expected, const std::string& got) {
  throw InputError::field(source, field, expected, got);
}

ImageHeader pngHeader(const unsigned char* p, std::size_t n, const std::string& source) {
  // Signature (8), IHDR length (4) = 13, "IHDR", width, height (big-endian).
  if (n < 33 || be32(p + 8) != 13 || std::memcmp(p + 12, "IHDR", 4) != 0)
    bad(source, "PNG header", "an IHDR chunk after the signature", "a truncated or damaged header");
  return {"PNG", static_cast<int>(std::min<std::uint32_t>(be32(p + 16), 1u << 30)),
          static_cast<int>(std::min<std::uint32_t>(be32(p + 20), 1u << 30))};
}

ImageHeader tiffHeader(const unsigned char* p, std::size_t n, const std::string& source) {
  const TiffReader t{p, n, p[0] == 'I'};
  if (t.u16(2) != 42) bad(source, "TIFF header", "a classic TIFF (42)", "another variant");
  const std::size_t ifd = t.u32(4);
  if (!t.has(ifd, 2))
    bad(source, "TIFF header", "a first IFD inside the file", "an offset past it");
  const std::uint32_t entries = t.u16(ifd);
  if (!t.has(ifd + 2, std::size_t{entries} * 12))
    bad(source, "TIFF header", "a complete first IFD", "a truncated one");
  long long width = -1, height = -1;
  for (std::uint32_t e = 0; e < entries; ++e) {
    const std::size_t o = ifd + 2 + std::size_t{e} * 12;
    const std::uint32_t tag = t.u16(o), type = t.u16(o + 2);
    if (tag != 256 && tag != 257) continue;
    long long v = -1;
    if (type == 3)
      v = t.u16(o + 8);  // SHORT
    else if (type == 4)
      v = t.u32(o + 8);  // LONG
    else
      bad(source, "TIFF header", "an image size of type SHORT or LONG",
          "type " + std::to_string(type));
    (tag == 256 ? width : height) = v;
  }
  if (width < 0 || height < 0)
    bad(source, "TIFF header", "ImageWidth and ImageLength tags", "none");
  return {"TIFF", static_cast<int>(std::min<long long>(width, 1 << 30)),
          static_cast<int>(std::min<long long>(height, 1 << 30))};
}

ImageHeader jpegHeader(const unsigned char* p, std::size_t n, const std::string& source) {
  std::size_t o = 2;  // after SOI
  while (o + 4 <= n) {
    if (p[o] != 0xFF) bad(source, "JPEG header", "a marker", "other bytes");
    const unsigned marker = p[o + 1];
    if (marker == 0xFF) {  // fill byte
      ++o;
      continue;
    }
    const std::size_t length = (std::size_t{p[o + 2]} << 8) | p[o + 3];
    if (length < 2) bad(source, "JPEG header", "a segment length >= 2", std::to_string(length));
    const bool sof =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      if (o + 9 > n) break;
      return {"JPEG", static_cast<int>((p[o + 7] << 8) | p[o + 8]),
              static_cast<int>((p[o + 5] << 8) | p[o + 6])};
    }
    o += 2 + length;
  }
  bad(source, "JPEG header", "a frame header (SOF) with the image size", "none");
}

std::uint32_t crc32(const std::string& bytes) {  // the PNG chunk CRC (ISO 3309)
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

std::string be32Bytes(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

std::string markerChunk(const std::string& software) {
  const std::string body = "tEXtSoftware" + std::string(1, '\0') + software;
  return be32Bytes(static_cast<std::uint32_t>(body.size() - 4)) + body + be32Bytes(crc32(body));
}

constexpr std::size_t kPngHeaderEnd = 33;  // signature and IHDR chunk

}  // namespace

std::string encodeMarkedPng(const cv::Mat& image, const std::string& software) {
  const std::string bytes = encodeMatPng(image);  // signature and IHDR first: 33 bytes
  return bytes.substr(0, kPngHeaderEnd) + markerChunk(software) + bytes.substr(kPngHeaderEnd);
}

bool isMarkedPng(const std::string& path, const std::string& software) {
  try {
    const std::string bytes = readRegularFile(path, "PNG image", kMaxImageFileBytes);
    const std::string chunk = markerChunk(software);
    return bytes.size() >= kPngHeaderEnd + chunk.size() &&
           bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
           bytes.compare(kPngHeaderEnd, chunk.size(), chunk) == 0;
  } catch (const InputError&) {
    return false;
  }
}

ImageHeader readImageHeader(const std::string& bytes, const std::string& source) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = bytes.size();
  ImageHeader h;
  if (n >= 8 && std::memcmp(p, "\x89PNG\r\n\x1a\n", 8) == 0)
    h = pngHeader(p, n, source);
  else if (n >= 8 && (std::memcmp(p, "II*\0", 4) == 0 || std::memcmp(p, "MM\0*", 4) == 0))
    h = tiffHeader(p, n, source);
  else if (n >= 4 && p[0] == 0xFF && p[1] == 0xD8 && p[2] == 0xFF)
    h = jpegHeader(p, n, source);
  else
    bad(source, "image format", "a PNG, TIFF or JPEG file",
        n == 0 ? std::string("an empty file") : "other content");
  if (h.width < 1 || h.height < 1 || h.width > kMaxImageSide || h.height > kMaxImageSide ||
      static_cast<long long>(h.width) * h.height > kMaxImagePixels)
    bad(source, h.format + " image size",
        "1 to " + std::to_string(kMaxImageSide) + " px a side and at most " +
            std::to_string(kMaxImagePixels) + " pixels",
        std::to_string(h.width) + " x " + std::to_string(h.height));
  return h;
}

cv::Mat decodeImage(const std::string& bytes, const std::string& source, int imread_flags) {
  const ImageHeader h = readImageHeader(bytes, source);
  cv::Mat image;
  // PNG in the two modes perception reads (depth unchanged, tag images grey) by libpng alone;
  // the rest, and the PNG files it declines, by OpenCV's imdecode.
  const bool own_png = h.format == "PNG" && (imread_flags == cv::IMREAD_UNCHANGED ||
                                             imread_flags == cv::IMREAD_GRAYSCALE);
  PngDecoding png;
  if (own_png) {
    png = decodePng(bytes,
                    imread_flags == cv::IMREAD_GRAYSCALE ? PngMode::kGrey8 : PngMode::kUnchanged);
    if (!png.error.empty()) bad(source, "PNG image", "a complete PNG image", png.error);
  }
  if (own_png && !png.declined) {
    image = png.image;
  } else {
    try {
      image = imdecodeOnDemand(bytes, imread_flags, source);
    } catch (const cv::Exception& e) {
      bad(source, h.format + " image", "an image OpenCV can decode", e.what());
    }
    if (image.empty())
      bad(source, h.format + " image", "an image OpenCV can decode",
          "a damaged or unsupported file");
  }
  const bool rotated = image.cols == h.height && image.rows == h.width;  // EXIF orientation
  if ((image.cols != h.width || image.rows != h.height) && !rotated)
    bad(source, h.format + " image size",
        std::to_string(h.width) + " x " + std::to_string(h.height) + " (its header)",
        std::to_string(image.cols) + " x " + std::to_string(image.rows));
  return image;
}

cv::Mat readImageFile(const std::string& path, int imread_flags, const std::string& what) {
  return decodeImage(readRegularFile(path, what, kMaxImageFileBytes), path, imread_flags);
}

}  // namespace baseplan::perception

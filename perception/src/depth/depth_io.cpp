#include "baseplan/perception/depth_io.h"

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/common/png_encode.h"
#include "baseplan/common/input_file.h"
#include "baseplan/perception/depth_image.h"
#include "baseplan/perception/image_file.h"
#include "baseplan/perception/pcd_depth.h"

namespace baseplan::perception {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i])
      return false;
  return true;
}

// Value of `key` in a .npy header dict such as {'descr': '<f4', 'fortran_order': False, 'shape':
// (3, 4), }.
std::string headerValue(const std::string& header, const std::string& key,
                        const std::string& path) {
  const std::string quoted = "'" + key + "'";
  const size_t k = header.find(quoted);
  if (k == std::string::npos)
    throw InputError::field(path, "npy header", "a '" + key + "' entry", header);
  size_t p = header.find(':', k + quoted.size());
  if (p == std::string::npos)
    throw InputError::field(path, "npy header", "'" + key + "': value", header);
  ++p;
  while (p < header.size() && header[p] == ' ') ++p;
  size_t end = p;
  if (p < header.size() && header[p] == '(') {
    end = header.find(')', p);
    if (end == std::string::npos)
      throw InputError::field(path, "npy header shape", "a tuple", header);
    return header.substr(p, end - p + 1);
  }
  if (p < header.size() && header[p] == '\'') {
    end = header.find('\'', p + 1);
    if (end == std::string::npos)
      throw InputError::field(path, "npy header " + key, "a quoted string", header);
    return header.substr(p + 1, end - p - 1);
  }
  while (end < header.size() && header[end] != ',' && header[end] != '}') ++end;
  std::string v = header.substr(p, end - p);
  while (!v.empty() && v.back() == ' ') v.pop_back();
  return v;
}

}  // namespace

std::string DepthLoadOptions::validate() const {
  if (!(scale > 0) || !std::isfinite(scale))
    return "scale: expected a positive number, got " + std::to_string(scale);
  if (!(min_depth >= 0) || !(max_depth > min_depth))
    return "min_depth, max_depth: expected 0 <= min < max, got " + std::to_string(min_depth) +
           ", " + std::to_string(max_depth);
  return {};
}

cv::Mat readNpyFloat32(const std::string& path) {
  return decodeNpyFloat32(readRegularFile(path, ".npy file", kMaxImageFileBytes), path);
}

cv::Mat decodeNpyFloat32(const std::string& bytes, const std::string& path) {
  std::size_t pos = 0;
  auto take = [&](std::size_t n, const std::string& field, const std::string& expected) {
    if (bytes.size() - pos < n)
      throw InputError::field(path, field, expected, "end of file");
    const char* p = bytes.data() + pos;
    pos += n;
    return p;
  };
  const char* magic = take(8, "npy magic", "\\x93NUMPY and a version");
  if (std::memcmp(magic, "\x93NUMPY", 6) != 0)
    throw InputError::field(path, "npy magic", "\\x93NUMPY", "other bytes (not a .npy file)");
  const int major = static_cast<unsigned char>(magic[6]);
  uint32_t header_len = 0;
  if (major == 1) {
    const auto* b = reinterpret_cast<const unsigned char*>(take(2, "npy header", "a length"));
    header_len = b[0] | (b[1] << 8);
  } else if (major == 2 || major == 3) {
    const auto* b = reinterpret_cast<const unsigned char*>(take(4, "npy header", "a length"));
    header_len = b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<uint32_t>(b[3]) << 24);
  } else {
    throw InputError::field(path, "npy version", "1.0, 2.0 or 3.0", std::to_string(major));
  }
  if (header_len > (1u << 20))
    throw InputError::field(path, "npy header length", "< 1 MiB", std::to_string(header_len));
  const std::string header(take(header_len, "npy header", std::to_string(header_len) + " bytes"),
                           header_len);
  const std::string descr = headerValue(header, "descr", path);
  if (descr != "<f4")
    throw InputError::field(path, "npy descr", "'<f4' (little-endian float32)", "'" + descr + "'");
  const std::string fortran = headerValue(header, "fortran_order", path);
  if (fortran != "False")
    throw InputError::field(path, "npy fortran_order", "False (C order)", fortran);
  const std::string shape = headerValue(header, "shape", path);
  std::vector<long long> dims;
  {
    std::string digits;
    for (char c : shape + ")") {
      if (std::isdigit(static_cast<unsigned char>(c))) {
        if (digits.size() > 12)
          throw InputError::field(path, "npy shape", "(H, W) or (H, W, 1)", shape);
        digits += c;
      } else if (!digits.empty()) {
        dims.push_back(std::stoll(digits));
        digits.clear();
      }
    }
  }
  const std::string limits = "(H, W) or (H, W, 1) with 1 <= H, W <= " +
                             std::to_string(kMaxImageSide) + " and H W <= " +
                             std::to_string(kMaxImagePixels);
  const bool ok = (dims.size() == 2 || (dims.size() == 3 && dims[2] == 1)) && dims[0] > 0 &&
                  dims[1] > 0 && dims[0] <= kMaxImageSide && dims[1] <= kMaxImageSide &&
                  dims[0] * dims[1] <= kMaxImagePixels;
  if (!ok) throw InputError::field(path, "npy shape", limits, shape);
  const int H = static_cast<int>(dims[0]), W = static_cast<int>(dims[1]);
  // The data size is checked before anything is allocated.
  const std::size_t data = static_cast<std::size_t>(H) * W * 4;
  if (bytes.size() - pos != data)
    throw InputError::field(path, "npy data",
                            std::to_string(data) + " bytes of float32 (shape " + shape + ")",
                            std::to_string(bytes.size() - pos) + " bytes");
  cv::Mat out(H, W, CV_32FC1);
  std::memcpy(out.data, bytes.data() + pos, data);
  return out;  // the host is little-endian (x86-64), as '<f4' is
}

// NaN for 0, non-finite and out-of-range values (the depth_image.h convention).
static cv::Mat withoutInvalid(cv::Mat depth, const DepthLoadOptions& options) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < depth.rows; ++v) {
    float* row = depth.ptr<float>(v);
    for (int u = 0; u < depth.cols; ++u) {
      const float z = row[u];
      if (!std::isfinite(z) || z <= 0 || z < options.min_depth || z > options.max_depth)
        row[u] = nan;
    }
  }
  return depth;
}

cv::Mat loadDepth(const std::string& path, const DepthLoadOptions& options) {
  if (auto e = options.validate(); !e.empty()) throw InputError("loadDepth: options." + e);
  if (endsWith(path, ".pcd")) return withoutInvalid(readPcdDepth(path), options);
  return decodeDepth(readRegularFile(path, "depth image", kMaxImageFileBytes), path, options);
}

cv::Mat decodeDepth(const std::string& bytes, const std::string& path,
                    const DepthLoadOptions& options) {
  if (auto e = options.validate(); !e.empty()) throw InputError("loadDepth: options." + e);
  if (endsWith(path, ".pcd"))
    throw InputError(path + ": a PCD cloud is read from its file (loadDepth), not from bytes");
  cv::Mat raw;
  double scale = 1.0;
  if (endsWith(path, ".npy")) {
    raw = decodeNpyFloat32(bytes, path);
  } else {
    raw = decodeImage(bytes, path, cv::IMREAD_UNCHANGED);
    if (raw.channels() != 1)
      throw InputError::field(path, "image type",
                              "one channel, 16-bit unsigned (mm) or float32 (m)", cvTypeName(raw));
    if (raw.depth() == CV_16U) {
      scale = options.scale;
    } else if (raw.depth() != CV_32F) {
      throw InputError::field(path, "image bit depth", "16-bit unsigned (mm) or 32-bit float (m)",
                              cvTypeName(raw));
    }
  }
  cv::Mat depth;
  raw.convertTo(depth, CV_32FC1, scale);
  return withoutInvalid(depth, options);
}

cv::Mat loadDepth(const std::string& path, const CameraIntrinsics& intrinsics,
                  const DepthLoadOptions& options) {
  cv::Mat depth = loadDepth(path, options);
  checkDepthImage(depth, intrinsics, path);
  return depth;
}

void saveDepthPng16(const std::string& path, const cv::Mat& depth, double scale) {
  checkDepthImage(depth, path);
  if (!(scale > 0))
    throw InputError::field(path, "scale", "a positive number", std::to_string(scale));
  cv::Mat out(depth.rows, depth.cols, CV_16UC1);
  for (int v = 0; v < depth.rows; ++v) {
    const float* in = depth.ptr<float>(v);
    uint16_t* o = out.ptr<uint16_t>(v);
    for (int u = 0; u < depth.cols; ++u) {
      const float z = in[u];
      if (!std::isfinite(z) || z <= 0) {
        o[u] = 0;
        continue;
      }
      const double units = std::round(z / scale);
      if (units > 65535)
        throw InputError::field(
            path, "depth at pixel (" + std::to_string(u) + ", " + std::to_string(v) + ")",
            "at most " + std::to_string(65535 * scale) + " m for 16-bit PNG",
            std::to_string(z) + " m");
      o[u] = static_cast<uint16_t>(units);
    }
  }
  std::string png;
  try {
    png = encodeMatPng(out);
  } catch (const InputError& e) {
    throw InputError::field(path, "file", "a 16-bit PNG", e.what());
  }
  writeFileAtomic(path, png);
}

}  // namespace baseplan::perception

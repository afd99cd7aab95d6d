#include "baseplan/perception/pcd_depth.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"
#include "baseplan/perception/camera_intrinsics.h"
#include "lzf_decompress.h"

namespace baseplan::perception {

namespace {

constexpr std::size_t kMaxPcdHeaderBytes = 64 * 1024;
constexpr std::size_t kMaxPcdPointBytes = 1 << 20;

// The header of a PCD file (format version 0.7; 0.6 files read the same), as far as the depth
// image needs it.
struct PcdLayout {
  std::vector<std::string> fields;
  std::vector<long long> sizes, counts;
  std::vector<std::string> types;
  std::size_t point_step = 0;        // bytes per point: sum of SIZE x COUNT
  std::size_t values_per_point = 0;  // values per ascii line: sum of COUNT
  long long width = -1, height = -1, points = -1;
  std::string data;             // ascii, binary or binary_compressed
  std::size_t data_offset = 0;  // first byte after the DATA line
};

long long headerInteger(const std::string& path, const std::string& key, const std::string& text,
                        long long max) {
  if (text.empty() || text.size() > 12 || text.find_first_not_of("0123456789") != std::string::npos)
    throw InputError::field(path, key, "a count (0 to " + std::to_string(max) + ")",
                            "'" + text.substr(0, 20) + "'");
  const long long v = std::stoll(text);
  if (v > max)
    throw InputError::field(path, key, "at most " + std::to_string(max), std::to_string(v));
  return v;
}

PcdLayout readPcdLayout(const std::string& path, const std::string& bytes) {
  PcdLayout L;
  std::size_t offset = 0;
  while (offset < bytes.size() && offset <= kMaxPcdHeaderBytes) {
    const std::size_t end = bytes.find('\n', offset);
    std::string line =
        bytes.substr(offset, end == std::string::npos ? std::string::npos : end - offset);
    offset = end == std::string::npos ? bytes.size() : end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string key, word;
    if (!(ls >> key) || key[0] == '#') continue;
    std::vector<std::string> words;
    while (ls >> word) words.push_back(word);
    const std::string one = words.empty() ? "" : words[0];
    if (key == "FIELDS") {
      L.fields = words;
    } else if (key == "SIZE" || key == "COUNT") {
      auto& list = key == "SIZE" ? L.sizes : L.counts;
      for (const std::string& w : words)
        list.push_back(headerInteger(path, key, w, key == "SIZE" ? 8 : 1 << 16));
    } else if (key == "TYPE") {
      L.types = words;
    } else if (key == "WIDTH") {
      L.width = headerInteger(path, "WIDTH", one, 1LL << 40);
    } else if (key == "HEIGHT") {
      L.height = headerInteger(path, "HEIGHT", one, 1LL << 40);
    } else if (key == "POINTS") {
      L.points = headerInteger(path, "POINTS", one, 1LL << 62);
    } else if (key == "DATA") {
      L.data = one;
      L.data_offset = offset;
      break;
    }
  }
  if (L.data.empty())
    throw InputError::field(
        path, "PCD header",
        "a header of at most " + std::to_string(kMaxPcdHeaderBytes / 1024) +
            " KiB (VERSION, FIELDS, SIZE, TYPE, WIDTH, HEIGHT, POINTS) ending in a DATA line",
        "no DATA line");
  if (L.data != "ascii" && L.data != "binary" && L.data != "binary_compressed")
    throw InputError::field(path, "DATA", "ascii, binary or binary_compressed",
                            "'" + L.data.substr(0, 40) + "'");
  if (L.width < 0 || L.height < 0)
    throw InputError::field(path, L.width < 0 ? "WIDTH" : "HEIGHT", "a line in the header", "none");
  if (L.fields.empty())
    throw InputError::field(path, "FIELDS", "the names of the point's fields", "none");
  if (L.counts.empty()) L.counts.assign(L.fields.size(), 1);  // COUNT is optional
  const auto n = std::to_string(L.fields.size());
  if (L.sizes.size() != L.fields.size())
    throw InputError::field(path, "SIZE", n + " sizes (one per field)",
                            std::to_string(L.sizes.size()));
  if (L.types.size() != L.fields.size())
    throw InputError::field(path, "TYPE", n + " types (one per field)",
                            std::to_string(L.types.size()));
  if (L.counts.size() != L.fields.size())
    throw InputError::field(path, "COUNT", n + " counts (one per field)",
                            std::to_string(L.counts.size()));
  for (std::size_t i = 0; i < L.sizes.size(); ++i) {
    L.point_step += static_cast<std::size_t>(L.sizes[i]) * static_cast<std::size_t>(L.counts[i]);
    L.values_per_point += static_cast<std::size_t>(L.counts[i]);
  }
  if (L.point_step > kMaxPcdPointBytes)  // so that WIDTH x HEIGHT x point_step cannot overflow
    throw InputError::field(path, "SIZE x COUNT",
                            "at most " + std::to_string(kMaxPcdPointBytes) + " bytes per point",
                            std::to_string(L.point_step));
  return L;
}

// Where z is in a point: its byte offset in a packed point, and the number of values before it in
// an ascii line.
struct ZField {
  std::size_t byte_offset = 0, value_offset = 0;
  int size = 4;  // 4 (float) or 8 (double)
};

ZField findZ(const std::string& path, const PcdLayout& L) {
  auto position = [&](const char* name) {
    for (std::size_t i = 0; i < L.fields.size(); ++i)
      if (L.fields[i] == name) return static_cast<long long>(i);
    return -1LL;
  };
  if (position("x") < 0 || position("y") < 0 || position("z") < 0)
    throw InputError::field(path, "FIELDS", "x y z (points in the camera's optical frame, m)",
                            "no x, y and z");
  ZField z;
  const std::size_t index = static_cast<std::size_t>(position("z"));
  for (std::size_t i = 0; i < index; ++i) {
    z.byte_offset += static_cast<std::size_t>(L.sizes[i] * L.counts[i]);
    z.value_offset += static_cast<std::size_t>(L.counts[i]);
  }
  const long long size = L.sizes[index];
  if (L.types[index] != "F" || (size != 4 && size != 8) || L.counts[index] != 1)
    throw InputError::field(path, "z field", "TYPE F, SIZE 4 or 8, COUNT 1",
                            "TYPE " + L.types[index] + ", SIZE " + std::to_string(size) +
                                ", COUNT " + std::to_string(L.counts[index]));
  z.size = static_cast<int>(size);
  return z;
}

float readZ(const char* p, int size) {
  if (size == 4) {
    float v;
    std::memcpy(&v, p, 4);
    return v;
  }
  double v;
  std::memcpy(&v, p, 8);
  return static_cast<float>(v);
}

// ascii: one point per line, its values separated by spaces or tabs; "nan" for no data. Empty lines
// and lines after the last point are ignored.
void readAsciiDepth(const std::string& path, const std::string& bytes, const PcdLayout& L,
                    const ZField& z, float* out, std::size_t points) {
  std::size_t pos = L.data_offset, point = 0;
  long long line_number = 0;
  for (std::size_t i = 0; i < L.data_offset; ++i) line_number += bytes[i] == '\n';
  std::vector<std::string> words;
  while (point < points && pos < bytes.size()) {
    const std::size_t end = std::min(bytes.find('\n', pos), bytes.size());
    ++line_number;
    words.clear();
    std::size_t k = pos;
    while (k < end) {
      while (k < end && (bytes[k] == ' ' || bytes[k] == '\t' || bytes[k] == '\r')) ++k;
      const std::size_t start = k;
      while (k < end && bytes[k] != ' ' && bytes[k] != '\t' && bytes[k] != '\r') ++k;
      if (k > start) words.emplace_back(bytes, start, k - start);
    }
    pos = end + 1;
    if (words.empty()) continue;
    const std::string where = "PCD data (line " + std::to_string(line_number) + ")";
    if (words.size() != L.values_per_point)
      throw InputError::field(path, where,
                              std::to_string(L.values_per_point) + " values (the fields' COUNT)",
                              std::to_string(words.size()));
    const std::string& text = words[z.value_offset];
    char* stop = nullptr;
    const float v = std::strtof(text.c_str(), &stop);
    if (stop == text.c_str() || *stop != '\0')
      throw InputError::field(path, where + " z", "a number or nan",
                              "'" + text.substr(0, 40) + "'");
    out[point++] = v;
  }
  if (point < points)
    throw InputError::field(path, "PCD data", std::to_string(points) + " points (WIDTH x HEIGHT)",
                            std::to_string(point) + " lines of points");
}

}  // namespace

cv::Mat readPcdDepth(const std::string& path) {
  // A regular file of bounded size, read once (no FIFO, no device, no huge file).
  return decodePcdDepth(readRegularFile(path, "PCD point cloud file", kMaxImageFileBytes), path);
}

cv::Mat decodePcdDepth(const std::string& bytes, const std::string& path) {
  const PcdLayout L = readPcdLayout(path, bytes);
  if (L.width > kMaxImageSide || L.height > kMaxImageSide || L.width * L.height > kMaxImagePixels)
    throw InputError::field(path, "WIDTH x HEIGHT",
                            "at most " + std::to_string(kMaxImageSide) + " a side and " +
                                std::to_string(kMaxImagePixels) + " points",
                            std::to_string(L.width) + " x " + std::to_string(L.height));
  const ZField z = findZ(path, L);
  if (L.height <= 1)
    throw InputError::field(path, "HEIGHT", "an organised cloud (HEIGHT > 1, one point per pixel)",
                            std::to_string(L.height) + " (an unorganised cloud of " +
                                std::to_string(L.width) + " points)");
  const std::size_t points = static_cast<std::size_t>(L.width * L.height);
  if (L.points >= 0 && static_cast<std::size_t>(L.points) != points)
    throw InputError::field(path, "POINTS", std::to_string(points) + " (WIDTH x HEIGHT)",
                            std::to_string(L.points));
  if (L.width == 0) throw InputError::field(path, "WIDTH", "at least 1", "0");

  // Every size is checked against the bytes the file holds before anything is allocated, so that
  // a small file cannot make the reader allocate for the points its header announces.
  const std::size_t points_bytes = points * L.point_step;
  const std::size_t left = bytes.size() - L.data_offset;
  std::uint32_t sizes[2] = {0, 0};  // binary_compressed: compressed, uncompressed
  if (L.data == "ascii") {
    const std::size_t least = points * L.values_per_point * 2 - 1;  // "0 0 0\n" per point
    if (left < least)
      throw InputError::field(path, "PCD data",
                              "at least " + std::to_string(least) + " bytes for " +
                                  std::to_string(points) + " points of " +
                                  std::to_string(L.values_per_point) + " ascii values",
                              std::to_string(left) + " bytes");
  } else if (L.data == "binary") {
    // The points one after the other, each its fields packed in header order.
    if (left < points_bytes)
      throw InputError::field(path, "PCD data",
                              std::to_string(points_bytes) + " bytes of binary points",
                              std::to_string(left) + " bytes (a truncated file)");
  } else {
    // binary_compressed: the compressed and the uncompressed size (little-endian 32-bit), then an
    // LZF block holding the points field by field (every point's x, then every y, …).
    if (left < 8)
      throw InputError::field(path, "PCD data", "the two sizes of binary_compressed data",
                              "the end of the file");
    std::memcpy(sizes, bytes.data() + L.data_offset, 8);
    if (sizes[1] != points_bytes)
      throw InputError::field(path, "PCD data (binary_compressed uncompressed size)",
                              std::to_string(points_bytes) + " bytes (WIDTH x HEIGHT x " +
                                  std::to_string(L.point_step) + " bytes per point)",
                              std::to_string(sizes[1]));
    if (sizes[0] > left - 8)
      throw InputError::field(path, "PCD data (binary_compressed compressed size)",
                              "at most the " + std::to_string(left - 8) + " bytes after it",
                              std::to_string(sizes[0]));
    // LZF expands a byte to at most 88 (a 3-byte back reference copies at most 264 bytes); and no
    // more than a binary file of the same points may hold.
    if (points_bytes > kLzfMaxExpansion * std::size_t{sizes[0]} ||
        points_bytes > kMaxImageFileBytes)
      throw InputError::field(path, "PCD data (binary_compressed uncompressed size)",
                              "at most " + std::to_string(kLzfMaxExpansion) + " x the " +
                                  std::to_string(sizes[0]) + " compressed bytes and at most " +
                                  formatBytes(kMaxImageFileBytes),
                              std::to_string(points_bytes) + " bytes");
  }

  cv::Mat depth(static_cast<int>(L.height), static_cast<int>(L.width), CV_32FC1);
  float* out = depth.ptr<float>(0);  // continuous: one row after the other
  if (L.data == "ascii") {
    readAsciiDepth(path, bytes, L, z, out, points);
  } else if (L.data == "binary") {
    const char* p = bytes.data() + L.data_offset + z.byte_offset;
    for (std::size_t i = 0; i < points; ++i) out[i] = readZ(p + i * L.point_step, z.size);
  } else {
    std::vector<char> plain(points_bytes);
    const std::string problem =
        lzfDecompress(bytes.data() + L.data_offset + 8, sizes[0], plain.data(), plain.size());
    if (!problem.empty())
      throw InputError::field(path, "PCD data (binary_compressed block)",
                              "LZF data of " + std::to_string(points_bytes) + " bytes", problem);
    const char* p = plain.data() + points * z.byte_offset;
    for (std::size_t i = 0; i < points; ++i)
      out[i] = readZ(p + i * static_cast<std::size_t>(z.size), z.size);
  }
  return depth;
}

}  // namespace baseplan::perception

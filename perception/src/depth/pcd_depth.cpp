#include "baseplan/perception/pcd_depth.h"

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"
#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/image_file.h"

namespace baseplan::perception {

namespace {

constexpr std::size_t kMaxPcdHeaderBytes = 64 * 1024;
constexpr std::size_t kMaxPcdPointBytes = 1 << 20;

// What PCL's reader allocates and reads, from the header text (read here, before PCL sees the
// file): PCL sizes its buffers from WIDTH x HEIGHT and from binary_compressed's stored
// uncompressed size without bounding either (a 4 GB "uncompressed size" made it allocate 8.5 GB
// and take 41 s; a 100,000 x 100,000 header ran out of memory in its header reader).
struct PcdLayout {
  std::vector<std::string> fields;
  std::size_t point_step = 0;  // bytes per point: sum of SIZE x COUNT
  long long width = -1, height = -1;
  std::string data;            // ascii, binary or binary_compressed
  std::size_t data_offset = 0; // first byte after the DATA line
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

PcdLayout readPcdLayout(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError::field(path, "file", "a readable PCD file", "cannot open");
  PcdLayout L;
  std::vector<long long> sizes, counts;
  std::string line;
  std::size_t offset = 0;
  while (std::getline(in, line)) {
    offset += line.size() + 1;
    if (offset > kMaxPcdHeaderBytes) break;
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
      auto& list = key == "SIZE" ? sizes : counts;
      for (const std::string& w : words)
        list.push_back(headerInteger(path, key, w, key == "SIZE" ? 8 : 1 << 16));
    } else if (key == "WIDTH") {
      L.width = headerInteger(path, "WIDTH", one, 1LL << 40);
    } else if (key == "HEIGHT") {
      L.height = headerInteger(path, "HEIGHT", one, 1LL << 40);
    } else if (key == "DATA") {
      L.data = one;
      L.data_offset = offset;
      break;
    }
  }
  if (L.data.empty())
    throw InputError::field(path, "PCD header",
                            "a header of at most " + std::to_string(kMaxPcdHeaderBytes / 1024) +
                                " KiB (VERSION, FIELDS, WIDTH, HEIGHT, POINTS) ending in a DATA line",
                            "no DATA line");
  if (L.width < 0 || L.height < 0)
    throw InputError::field(path, L.width < 0 ? "WIDTH" : "HEIGHT", "a line in the header",
                            "none");
  for (std::size_t i = 0; i < sizes.size(); ++i)
    L.point_step += static_cast<std::size_t>(sizes[i]) *
                    static_cast<std::size_t>(i < counts.size() ? counts[i] : 1);
  if (L.point_step > kMaxPcdPointBytes)  // so that WIDTH x HEIGHT x point_step cannot overflow
    throw InputError::field(path, "SIZE x COUNT",
                            "at most " + std::to_string(kMaxPcdPointBytes) + " bytes per point",
                            std::to_string(L.point_step));
  return L;
}

// The data section holds what the header announces (binary: the points themselves;
// binary_compressed: two sizes, the stored uncompressed one equal to the points' bytes, and a
// compressed block inside the file). ascii is read line by line by PCL, within WIDTH x HEIGHT.
void checkPcdData(const std::string& path, const PcdLayout& L) {
  const std::uintmax_t file_size = std::filesystem::file_size(path);
  const std::uintmax_t points_bytes =
      static_cast<std::uintmax_t>(L.width) * static_cast<std::uintmax_t>(L.height) * L.point_step;
  const std::uintmax_t left = file_size > L.data_offset ? file_size - L.data_offset : 0;
  if (L.data == "binary" && left < points_bytes)
    throw InputError::field(path, "PCD data",
                            std::to_string(points_bytes) + " bytes of binary points",
                            std::to_string(left) + " bytes (a truncated file)");
  if (L.data != "binary_compressed") return;
  std::uint32_t sizes[2] = {0, 0};  // compressed, uncompressed
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(L.data_offset));
  if (left < 8 || !in.read(reinterpret_cast<char*>(sizes), 8))
    throw InputError::field(path, "PCD data", "the two sizes of binary_compressed data",
                            "the end of the file");
  if (sizes[1] != points_bytes)
    throw InputError::field(path, "PCD data (binary_compressed uncompressed size)",
                            std::to_string(points_bytes) + " bytes (WIDTH x HEIGHT x " +
                                std::to_string(L.point_step) + " bytes per point)",
                            std::to_string(sizes[1]));
  if (sizes[0] > left - 8)
    throw InputError::field(path, "PCD data (binary_compressed compressed size)",
                            "at most the " + std::to_string(left - 8) + " bytes after it",
                            std::to_string(sizes[0]));
}

}  // namespace

cv::Mat readPcdDepth(const std::string& path) {
  // Only a regular file of bounded size reaches PCL (no FIFO, no device, no huge file).
  const int fd = openRegularFile(path, "PCD point cloud file", kMaxImageFileBytes);
  ::close(fd);
  // Our own reading of the header first: PCL allocates from WIDTH x HEIGHT without a bound.
  const PcdLayout layout = readPcdLayout(path);
  if (layout.width > kMaxImageSide || layout.height > kMaxImageSide ||
      layout.width * layout.height > kMaxImagePixels)
    throw InputError::field(path, "WIDTH x HEIGHT",
                            "at most " + std::to_string(kMaxImageSide) + " a side and " +
                                std::to_string(kMaxImagePixels) + " points",
                            std::to_string(layout.width) + " x " + std::to_string(layout.height));
  pcl::PCLPointCloud2 header;
  pcl::PCDReader reader;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_index = 0;
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // our message names the problem
  if (reader.readHeader(path, header, origin, orientation, version, data_type, data_index) < 0)
    throw InputError::field(path, "PCD header", "a PCD header (VERSION, FIELDS, WIDTH, HEIGHT, "
                            "POINTS, DATA)", "one PCL cannot read");
  auto has = [&](const char* name) {
    return std::any_of(header.fields.begin(), header.fields.end(),
                       [&](const pcl::PCLPointField& f) { return f.name == name; });
  };
  if (!has("x") || !has("y") || !has("z"))
    throw InputError::field(path, "FIELDS", "x y z (points in the camera's optical frame, m)",
                            "no x, y and z");
  if (header.height <= 1)
    throw InputError::field(path, "HEIGHT",
                            "an organised cloud (HEIGHT > 1, one point per pixel)",
                            std::to_string(header.height) + " (an unorganised cloud of " +
                                std::to_string(header.width) + " points)");
  checkPcdData(path, layout);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  if (pcl::io::loadPCDFile(path, cloud) < 0)
    throw InputError::field(path, "PCD data",
                            std::to_string(header.width) + " x " + std::to_string(header.height) +
                                " points as the header announces",
                            "data PCL cannot read (truncated or corrupt)");
  if (cloud.width != header.width || cloud.height != header.height ||
      cloud.size() != static_cast<std::size_t>(header.width) * header.height)
    throw InputError::field(path, "POINTS",
                            std::to_string(static_cast<std::size_t>(header.width) * header.height),
                            std::to_string(cloud.size()));
  cv::Mat depth(static_cast<int>(cloud.height), static_cast<int>(cloud.width), CV_32FC1);
  for (int v = 0; v < depth.rows; ++v) {
    float* row = depth.ptr<float>(v);
    for (int u = 0; u < depth.cols; ++u) row[u] = cloud.at(u, v).z;
  }
  return depth;
}

}  // namespace baseplan::perception

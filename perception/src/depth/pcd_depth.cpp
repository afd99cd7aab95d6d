#include "baseplan/perception/pcd_depth.h"

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <unistd.h>

#include <algorithm>

#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"
#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/image_file.h"

namespace baseplan::perception {

cv::Mat readPcdDepth(const std::string& path) {
  // Only a regular file of bounded size reaches PCL (no FIFO, no device, no huge file).
  const int fd = openRegularFile(path, "PCD point cloud file", kMaxImageFileBytes);
  ::close(fd);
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
  if (header.width > static_cast<unsigned>(kMaxImageSide) ||
      header.height > static_cast<unsigned>(kMaxImageSide) ||
      static_cast<long long>(header.width) * header.height > kMaxImagePixels)
    throw InputError::field(path, "WIDTH x HEIGHT",
                            "at most " + std::to_string(kMaxImageSide) + " a side and " +
                                std::to_string(kMaxImagePixels) + " points",
                            std::to_string(header.width) + " x " + std::to_string(header.height));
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

// PCD point clouds where depth frames are accepted (pcd_depth.h through loadDepth): a bundled depth
// frame written as an organised PCD (binary by PCL's writer, and ascii by hand here) loads as the
// same depth image as the frame written as .npy, and fast graspability finds the same grasps on
// both; an unorganised or broken PCD is refused naming the file and the field.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <cstdint>
#include <cstring>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "baseplan/common/error.h"
#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/graspability.h"
#include "test_utils/refusal.h"
#include "test_utils/test_paths.h"

using namespace baseplan::perception;

namespace {

// The message of the InputError that loading `path` throws (a test failure when it throws none).
std::string errorOf(const std::string& path) {
  return baseplan::test::refusal([&] { loadDepth(path); });
}

// Both NaN or bit-equal.
int differingPixels(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return -1;
  int n = 0;
  for (int v = 0; v < a.rows; ++v)
    for (int u = 0; u < a.cols; ++u) {
      const float x = a.at<float>(v, u), y = b.at<float>(v, u);
      if (!(std::isnan(x) && std::isnan(y)) && x != y) ++n;
    }
  return n;
}

}  // namespace

TEST(PcdDepth, AnOrganisedCloudGivesTheSameDepthAndGraspsAsTheNpyFrame) {
  const std::string dir = baseplan::test::makeTempDir();
  const std::string session = baseplan::test::sourcePath("data/sessions/demo_random");
  const CameraIntrinsics K = loadCameraIntrinsics(session + "/camera.yaml");
  const cv::Mat reference = loadDepth(session + "/bin1/depth_0.png", K);

  // The .npy frame (the current format for float depth): float32 metres, NaN where no data.
  const std::string npy = dir + "/frame.npy";
  {
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                         std::to_string(reference.rows) + ", " + std::to_string(reference.cols) +
                         "), }";
    header += std::string((64 - (10 + header.size() + 1) % 64) % 64, ' ') + "\n";
    std::ofstream out(npy, std::ios::binary);
    out.write("\x93NUMPY\x01\x00", 8);
    const auto len = static_cast<std::uint16_t>(header.size());
    out.put(static_cast<char>(len & 0xff));
    out.put(static_cast<char>(len >> 8));
    out << header;
    out.write(reinterpret_cast<const char*>(reference.data),
              static_cast<std::streamsize>(reference.total() * sizeof(float)));
  }

  // The same frame as a cloud: every pixel back-projected into the optical frame.
  pcl::PointCloud<pcl::PointXYZ> cloud(K.width, K.height);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  int valid = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const float z = reference.at<float>(v, u);
      pcl::PointXYZ& p = cloud.at(u, v);
      if (std::isnan(z)) {
        p.x = p.y = p.z = nan;
      } else {
        const Eigen::Vector3d q = K.backProject(u, v, z);
        p.x = static_cast<float>(q.x());
        p.y = static_cast<float>(q.y());
        p.z = z;
        ++valid;
      }
    }
  cloud.is_dense = false;
  ASSERT_GT(valid, K.width * K.height / 2);
  const std::string binary = dir + "/frame_binary.pcd";
  ASSERT_EQ(pcl::io::savePCDFileBinary(binary, cloud), 0);
  const std::string compressed = dir + "/frame_binary_compressed.pcd";
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(compressed, cloud), 0);
  const std::string ascii = dir + "/frame_ascii.pcd";
  {
    std::ofstream out(ascii);
    out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
           "TYPE F F F\nCOUNT 1 1 1\nWIDTH "
        << K.width << "\nHEIGHT " << K.height << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS "
        << K.width * K.height << "\nDATA ascii\n";
    char line[96];
    for (const auto& p : cloud.points) {
      std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", p.x, p.y, p.z);
      out << (std::isnan(p.z) ? std::string("nan nan nan\n") : std::string(line));
    }
  }

  const cv::Mat from_npy = loadDepth(npy, K);
  EXPECT_EQ(differingPixels(from_npy, reference), 0);
  for (const std::string& pcd : {binary, compressed, ascii}) {
    const cv::Mat from_pcd = loadDepth(pcd, K);
    EXPECT_EQ(differingPixels(from_pcd, from_npy), 0) << pcd;

    const GraspabilityResult a = evaluateGraspability(from_npy, K, {});
    const GraspabilityResult b = evaluateGraspability(from_pcd, K, {});
    ASSERT_FALSE(a.grasps.empty());
    ASSERT_EQ(a.grasps.size(), b.grasps.size()) << pcd;
    for (std::size_t i = 0; i < a.grasps.size(); ++i) {
      EXPECT_EQ(a.grasps[i].u, b.grasps[i].u) << pcd << " grasp " << i;
      EXPECT_EQ(a.grasps[i].v, b.grasps[i].v) << pcd << " grasp " << i;
      EXPECT_EQ(a.grasps[i].score, b.grasps[i].score) << pcd << " grasp " << i;
    }
  }
}

TEST(PcdDepth, UnorganisedAndBrokenCloudsAreRefusedNamingTheFileAndField) {
  const std::string dir = baseplan::test::makeTempDir();
  pcl::PointCloud<pcl::PointXYZ> flat;
  for (int i = 0; i < 100; ++i) flat.push_back({0.01f * i, 0.0f, 1.0f});
  const std::string unorganised = dir + "/flat.pcd";
  ASSERT_EQ(pcl::io::savePCDFileBinary(unorganised, flat), 0);
  std::string e = errorOf(unorganised);
  EXPECT_NE(e.find("flat.pcd"), std::string::npos) << e;
  EXPECT_NE(e.find("HEIGHT"), std::string::npos) << e;
  EXPECT_NE(e.find("organised"), std::string::npos) << e;

  const std::string garbage = dir + "/garbage.pcd";
  std::ofstream(garbage) << "this is not a point cloud\n";
  e = errorOf(garbage);
  EXPECT_NE(e.find("garbage.pcd"), std::string::npos) << e;

  e = errorOf(dir + "/missing.pcd");
  EXPECT_NE(e.find("missing.pcd"), std::string::npos) << e;
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;

  const std::string no_z = dir + "/no_z.pcd";
  std::ofstream(no_z) << "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 2\n"
                         "HEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n0 0\n0 0\n0 0\n0 0\n";
  e = errorOf(no_z);
  EXPECT_NE(e.find("no_z.pcd"), std::string::npos) << e;
  EXPECT_NE(e.find("FIELDS"), std::string::npos) << e;
}

// Headers and data sections that made PCL allocate without bound (a 100,000 x 100,000 header: out
// of memory in its header reader; a binary_compressed "uncompressed size" of 4 GB: 8.5 GB and 41 s
// before it gave up) are refused from our own reading of the header, naming the field.
TEST(PcdDepth, SizesPclWouldAllocateFromAreCheckedFirst) {
  const std::string dir = baseplan::test::makeTempDir();
  auto header = [](long long w, long long h, const std::string& data) {
    return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
           std::to_string(w) + "\nHEIGHT " + std::to_string(h) +
           "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(w * h) + "\nDATA " + data + "\n";
  };
  auto sizes = [](std::uint32_t compressed, std::uint32_t uncompressed) {
    std::string b(8, '\0');
    std::memcpy(&b[0], &compressed, 4);
    std::memcpy(&b[4], &uncompressed, 4);
    return b;
  };
  const std::string points(4 * 3 * 12, '\0');  // 4 x 3 points of 12 bytes
  std::string widthText = header(4, 3, "binary");
  widthText.replace(widthText.find("WIDTH 4"), 7, "WIDTH 4x");
  struct Case {
    std::string name, bytes, expected;
  };
  const std::vector<Case> cases = {
      {"huge.pcd", header(100000, 100000, "binary") + points, "WIDTH x HEIGHT: expected at most"},
      {"width_text.pcd", widthText + points, "WIDTH: expected a count"},
      {"short.pcd", header(4, 3, "binary") + points.substr(0, 50),
       "PCD data: expected 144 bytes of binary points, got 50 bytes"},
      {"uncompressed_4gb.pcd", header(4, 3, "binary_compressed") + sizes(10, 0xFFFFFFF0u) +
                                   std::string(10, '\0'),
       "uncompressed size): expected 144 bytes"},
      {"compressed_beyond.pcd", header(4, 3, "binary_compressed") + sizes(0x7FFFFFFF, 144) +
                                    std::string(10, '\0'),
       "compressed size): expected at most the 10 bytes"},
      {"no_sizes.pcd", header(4, 3, "binary_compressed") + "abc", "the two sizes"},
      {"no_data_line.pcd", "VERSION 0.7\nFIELDS x y z\nWIDTH 4\nHEIGHT 3\n", "no DATA line"},
  };
  for (const Case& c : cases) {
    const std::string path = dir + "/" + c.name;
    std::ofstream(path, std::ios::binary) << c.bytes;
    const std::string e = errorOf(path);
    EXPECT_NE(e.find(c.name), std::string::npos) << e;
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.name << ": " << e;
  }
}

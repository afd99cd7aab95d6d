// PCD point clouds where depth frames are accepted (pcd_depth.h through loadDepth): a bundled depth
// frame written as an organised PCD (binary and binary_compressed by PCL's writer, and ascii by
// hand here) loads as the same depth image as the frame written as .npy, and fast graspability
// finds the same grasps on both; PCL's real clouds give the z PCL's own reader gives; an
// unorganised, broken or damaged PCD is refused naming the file and the field.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <cstdint>
#include <cstring>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>

#include "baseplan/common/error.h"
#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/graspability.h"
#include "baseplan/perception/pcd_depth.h"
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
  std::ofstream(no_z)
      << "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 2\n"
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
      {"uncompressed_4gb.pcd",
       header(4, 3, "binary_compressed") + sizes(10, 0xFFFFFFF0u) + std::string(10, '\0'),
       "uncompressed size): expected 144 bytes"},
      {"compressed_beyond.pcd",
       header(4, 3, "binary_compressed") + sizes(0x7FFFFFFF, 144) + std::string(10, '\0'),
       "compressed size): expected at most the 10 bytes"},
      {"no_sizes.pcd", header(4, 3, "binary_compressed") + "abc", "the two sizes"},
      // 1 MB of points from 10 compressed bytes: more than LZF can expand them to.
      {"expands.pcd",
       header(1000, 100, "binary_compressed") + sizes(10, 1200000) + std::string(10, '\0'),
       "uncompressed size): expected at most 88 x the 10 compressed bytes"},
      {"ascii_huge.pcd", header(8000, 8000, "ascii") + "0 0 1\n",
       "expected at least 383999999 bytes for 64000000 points"},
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

// Our reader against PCL's on the real clouds of ../shared/data (binary_compressed, fields
// x y z rgba): the same z at every pixel, bit for bit, NaN where PCL has NaN.
TEST(PcdDepth, RealCloudsGiveTheZPclReads) {
  const char* files[] = {"pointclouds/table_scene_mug_stereo_textured.pcd",
                         "pointclouds/frame_20121214T142255.814212.pcd",
                         "pointclouds/milk_cartoon_all_small_clorox.pcd"};
  int compared = 0;
  for (const char* relative : files) {
    const std::string path = baseplan::test::sharedDataPath(relative);
    if (path.empty()) continue;
    pcl::PointCloud<pcl::PointXYZ> cloud;
    ASSERT_EQ(pcl::io::loadPCDFile(path, cloud), 0) << path;
    const cv::Mat depth = readPcdDepth(path);
    ASSERT_EQ(depth.cols, static_cast<int>(cloud.width)) << path;
    ASSERT_EQ(depth.rows, static_cast<int>(cloud.height)) << path;
    int differing = 0, finite = 0;
    for (int v = 0; v < depth.rows; ++v)
      for (int u = 0; u < depth.cols; ++u) {
        const float ours = depth.at<float>(v, u), theirs = cloud.at(u, v).z;
        finite += std::isfinite(theirs);
        if (std::isnan(theirs) ? !std::isnan(ours)
                               : std::memcmp(&ours, &theirs, sizeof(float)) != 0)
          ++differing;
      }
    EXPECT_EQ(differing, 0) << path;
    EXPECT_GT(finite, depth.rows * depth.cols / 4) << path;
    ++compared;
  }
  if (compared == 0) GTEST_SKIP() << "no cloud of ../shared/data/pointclouds found";
}

// A PCD written by PCL's binary_compressed writer with each byte of its LZF block changed in turn,
// cut short, or given another z type: either the depth PCL reads, or an InputError naming the
// file — never a crash or a read outside the file (the ASan build runs this too).
TEST(PcdDepth, DamagedCompressedBlocksAndOddFieldsAreRefused) {
  const std::string dir = baseplan::test::makeTempDir();
  pcl::PointCloud<pcl::PointXYZ> cloud(8, 6);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    cloud[i] = pcl::PointXYZ(0.01f * i, -0.02f * i, 0.5f + 0.001f * (i % 7));
  const std::string good = dir + "/good.pcd";
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(good, cloud), 0);
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t block = bytes.find("DATA binary_compressed\n") + 23 + 8;
  ASSERT_LT(block, bytes.size());
  EXPECT_EQ(readPcdDepth(good).at<float>(5, 7), cloud.at(7, 5).z);
  int refused = 0, read = 0;
  for (std::size_t k = block; k < bytes.size(); ++k) {
    std::string damaged = bytes;
    damaged[k] = static_cast<char>(damaged[k] ^ 0x5A);
    const std::string path = dir + "/damaged.pcd";
    std::ofstream(path, std::ios::binary | std::ios::trunc) << damaged;
    try {
      const cv::Mat depth = readPcdDepth(path);
      EXPECT_EQ(depth.size(), cv::Size(8, 6));
      ++read;
    } catch (const baseplan::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("damaged.pcd"), std::string::npos) << e.what();
      ++refused;
    }
  }
  EXPECT_GT(refused, 0);
  std::cout << "damaged LZF blocks: " << refused << " refused, " << read << " read\n";

  struct Case {
    std::string name, bytes, expected;
  };
  auto ascii = [](const std::string& fields, const std::string& size, const std::string& type,
                  const std::string& points, const std::string& body) {
    return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type +
           "\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 2\nPOINTS " + points + "\nDATA ascii\n" + body;
  };
  const std::string four = "0 0 1\n0 0 2\n0 0 3\n0 0 4\n";
  const std::vector<Case> cases = {
      {"cut.pcd", bytes.substr(0, bytes.size() - 3), "compressed size): expected at most"},
      {"z_integer.pcd", ascii("x y z", "4 4 4", "F F U", "4", four),
       "z field: expected TYPE F, SIZE 4 or 8, COUNT 1, got TYPE U"},
      {"points.pcd", ascii("x y z", "4 4 4", "F F F", "5", four), "POINTS: expected 4"},
      {"word.pcd", ascii("x y z", "4 4 4", "F F F", "4", "0 0 1\n0 0 two\n0 0 3\n0 0 4\n"),
       "line 11) z: expected a number or nan, got 'two'"},
      {"few_values.pcd", ascii("x y z", "4 4 4", "F F F", "4", "0.0 0.0 1.0\n0 0\n0.0 0.0 3.0\n"),
       "line 11): expected 3 values"},
      {"few_lines.pcd", ascii("x y z", "4 4 4", "F F F", "4", "0.0 0.0 1.0\n\n0.0 0.0 2.0\n"),
       "expected 4 points (WIDTH x HEIGHT), got 2 lines of points"},
      {"few_bytes.pcd", ascii("x y z", "4 4 4", "F F F", "4", "0 0 1\n0 0 2\n"),
       "PCD data: expected at least 23 bytes for 4 points of 3 ascii values, got 12 bytes"},
      {"no_type.pcd",
       "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nWIDTH 2\nHEIGHT 2\nDATA ascii\n" + four,
       "TYPE: expected 3 types"},
      {"data_kind.pcd",
       "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\n"
       "DATA packed\n",
       "DATA: expected ascii, binary or binary_compressed, got 'packed'"},
  };
  for (const Case& c : cases) {
    const std::string path = dir + "/" + c.name;
    std::ofstream(path, std::ios::binary | std::ios::trunc) << c.bytes;
    const std::string e = errorOf(path);
    EXPECT_NE(e.find(c.name), std::string::npos) << e;
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.name << ": " << e;
  }
  // A double z and nan in ascii read as float depth.
  const std::string doubles = dir + "/double_z.pcd";
  std::ofstream(doubles) << ascii("x y z", "4 4 8", "F F F", "4",
                                  "0 0 1.5\n0 0 nan\n0 0 3\n0 0 4\n");
  const cv::Mat d = readPcdDepth(doubles);
  EXPECT_EQ(d.at<float>(0, 0), 1.5f);
  EXPECT_TRUE(std::isnan(d.at<float>(0, 1)));
  EXPECT_EQ(d.at<float>(1, 1), 4.0f);
}

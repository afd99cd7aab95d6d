// Depth image I/O: 16-bit PNG/TIFF (mm, scale option), float32 TIFF, .npy float32 (own reader,
// checked against files written byte by byte here and against the real PhoXi .npy files), and the
// bad-input errors (missing file, wrong bit depth, size not matching the intrinsics).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstring>
#include <fstream>

#include "baseplan/common/error.h"
#include "baseplan/perception/depth_image.h"
#include "baseplan/perception/depth_io.h"
#include "test_utils/test_paths.h"

using namespace baseplan::perception;

namespace {

// Writes a .npy v1.0 file with the given header dict and raw data.
std::string writeNpy(const std::string& path, const std::string& dict, const void* data,
                     size_t bytes, const char* magic = "\x93NUMPY") {
  std::string header = dict;
  const size_t total = 10 + header.size() + 1;
  header += std::string((64 - total % 64) % 64, ' ') + "\n";
  std::ofstream out(path, std::ios::binary);
  out.write(magic, 6);
  out.put(1);
  out.put(0);
  const uint16_t len = static_cast<uint16_t>(header.size());
  out.put(static_cast<char>(len & 0xff));
  out.put(static_cast<char>(len >> 8));
  out << header;
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  return path;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const baseplan::InputError& e) {
    return e.what();
  }
  return "";
}

CameraIntrinsics intrinsics(int w, int h) {
  CameraIntrinsics K;
  K.width = w;
  K.height = h;
  K.fx = K.fy = 500;
  K.cx = w / 2.0;
  K.cy = h / 2.0;
  return K;
}

}  // namespace

TEST(DepthIo, Png16MillimetresRoundTripAndInvalidPixels) {
  const std::string dir = baseplan::test::makeTempDir();
  cv::Mat depth(4, 5, CV_32FC1);
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 5; ++u) depth.at<float>(v, u) = 0.5f + 0.1234f * u + 0.01f * v;
  depth.at<float>(1, 2) = std::numeric_limits<float>::quiet_NaN();
  depth.at<float>(2, 3) = 0.0f;
  const std::string path = dir + "/d.png";
  saveDepthPng16(path, depth);
  // The raw file holds millimetres.
  const cv::Mat raw = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(raw.type(), CV_16UC1);
  EXPECT_EQ(raw.at<uint16_t>(0, 1), 623);  // 0.6234 m
  EXPECT_EQ(raw.at<uint16_t>(1, 2), 0);
  const cv::Mat back = loadDepth(path, intrinsics(5, 4));
  ASSERT_EQ(back.type(), CV_32FC1);
  EXPECT_EQ(countValidDepth(back), 18);
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 5; ++u) {
      const float z = depth.at<float>(v, u);
      if (!(z > 0)) {
        EXPECT_TRUE(std::isnan(back.at<float>(v, u)));
      } else {
        EXPECT_NEAR(back.at<float>(v, u), z, 0.0005 + 1e-6);
      }
    }
  // Scale option: the same file read as 0.1 mm units is ten times smaller; range limits make NaN.
  DepthLoadOptions opt;
  opt.scale = 0.0001;
  EXPECT_NEAR(loadDepth(path, opt).at<float>(0, 1), 0.0623, 1e-6);
  opt = {};
  opt.max_depth = 0.6;
  EXPECT_TRUE(std::isnan(loadDepth(path, opt).at<float>(0, 1)));
  EXPECT_NEAR(loadDepth(path, opt).at<float>(0, 0), 0.5, 1e-6);
  // Depth beyond 65.535 m cannot be stored.
  depth.at<float>(0, 0) = 70.f;
  EXPECT_NE(errorOf([&] { saveDepthPng16(dir + "/far.png", depth); }).find("at most 65.535"),
            std::string::npos);
}

TEST(DepthIo, Tiff16AndFloat32) {
  const std::string dir = baseplan::test::makeTempDir();
  cv::Mat mm(3, 4, CV_16UC1, cv::Scalar(1500));
  mm.at<uint16_t>(0, 0) = 0;
  cv::imwrite(dir + "/mm.tiff", mm);
  const cv::Mat a = loadDepth(dir + "/mm.tiff");
  EXPECT_TRUE(std::isnan(a.at<float>(0, 0)));
  EXPECT_FLOAT_EQ(a.at<float>(2, 3), 1.5f);
  cv::Mat m(3, 4, CV_32FC1, cv::Scalar(0.75));
  m.at<float>(1, 1) = 0;
  m.at<float>(1, 2) = std::numeric_limits<float>::infinity();
  cv::imwrite(dir + "/m.tiff", m);
  const cv::Mat b = loadDepth(dir + "/m.tiff");
  EXPECT_FLOAT_EQ(b.at<float>(0, 0), 0.75f);
  EXPECT_TRUE(std::isnan(b.at<float>(1, 1)));
  EXPECT_TRUE(std::isnan(b.at<float>(1, 2)));
  EXPECT_EQ(countValidDepth(b), 10);
}

TEST(DepthIo, NpyReaderParsesHeaderShapeAndData) {
  const std::string dir = baseplan::test::makeTempDir();
  float data[6] = {0.f, 0.5f, 1.f, 1.5f, -2.f, 3.25f};
  const cv::Mat a = readNpyFloat32(writeNpy(
      dir + "/a.npy", "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }", data, 24));
  ASSERT_EQ(a.rows, 2);
  ASSERT_EQ(a.cols, 3);
  EXPECT_FLOAT_EQ(a.at<float>(1, 0), 1.5f);  // C order: row 1 starts at element 3
  EXPECT_FLOAT_EQ(a.at<float>(1, 2), 3.25f);
  const cv::Mat b = readNpyFloat32(writeNpy(
      dir + "/b.npy", "{'descr': '<f4', 'fortran_order': False, 'shape': (3, 2, 1), }", data, 24));
  EXPECT_EQ(b.rows, 3);
  EXPECT_EQ(b.cols, 2);
  EXPECT_FLOAT_EQ(b.at<float>(2, 1), 3.25f);
  // loadDepth on .npy: 0 and negative become NaN.
  const cv::Mat c = loadDepth(dir + "/a.npy");
  EXPECT_TRUE(std::isnan(c.at<float>(0, 0)));
  EXPECT_TRUE(std::isnan(c.at<float>(1, 1)));
  EXPECT_FLOAT_EQ(c.at<float>(0, 1), 0.5f);

  double d8[6] = {};
  std::string e = errorOf([&] {
    readNpyFloat32(writeNpy(dir + "/f8.npy",
                            "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }", d8, 48));
  });
  EXPECT_NE(e.find("npy descr: expected '<f4' (little-endian float32), got '<f8'"),
            std::string::npos)
      << e;
  e = errorOf([&] {
    readNpyFloat32(writeNpy(
        dir + "/big.npy", "{'descr': '>f4', 'fortran_order': False, 'shape': (2, 3), }", data, 24));
  });
  EXPECT_NE(e.find("got '>f4'"), std::string::npos) << e;
  e = errorOf([&] {
    readNpyFloat32(writeNpy(
        dir + "/f.npy", "{'descr': '<f4', 'fortran_order': True, 'shape': (2, 3), }", data, 24));
  });
  EXPECT_NE(e.find("fortran_order: expected False"), std::string::npos) << e;
  e = errorOf([&] {
    readNpyFloat32(writeNpy(dir + "/s.npy",
                            "{'descr': '<f4', 'fortran_order': False, 'shape': (1, 2, 3), }", data,
                            24));
  });
  EXPECT_NE(e.find("npy shape: expected (H, W) or (H, W, 1) with 1 <= H, W <= 32767 and H W <= "
                   "67108864, got (1, 2, 3)"), std::string::npos)
      << e;
  e = errorOf([&] {
    readNpyFloat32(writeNpy(
        dir + "/t.npy", "{'descr': '<f4', 'fortran_order': False, 'shape': (4, 3), }", data, 24));
  });
  EXPECT_NE(e.find("npy data: expected 48 bytes"), std::string::npos) << e;
  e = errorOf([&] {
    readNpyFloat32(writeNpy(dir + "/m.npy",
                            "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }", data, 24,
                            "XNUMPY"));
  });
  EXPECT_NE(e.find("npy magic"), std::string::npos) << e;
}

TEST(DepthIo, RealPhoxiNpy) {
  BASEPLAN_REQUIRE_SHARED_DATA(path, "depth/gqcnn_phoxi_dexnet4_depth_0.npy");
  CameraIntrinsics K;
  K.width = 516;
  K.height = 386;
  K.fx = K.fy = 552.5;
  K.cx = 255.5;
  K.cy = 191.75;
  const cv::Mat d = loadDepth(path, K);
  const int valid = countValidDepth(d);
  // README: about 62-64k of the 199176 pixels are 0.
  EXPECT_GT(valid, 199176 - 64500);
  EXPECT_LT(valid, 199176 - 61500);
  std::vector<float> z;
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u)
      if (std::isfinite(d.at<float>(v, u))) z.push_back(d.at<float>(v, u));
  std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
  EXPECT_NEAR(z[z.size() / 2], 0.78, 0.02);  // README: median about 0.78 m
  K.width = 640;
  EXPECT_THROW(loadDepth(path, K), baseplan::InputError);
}

TEST(DepthIo, BadInputGivesClearErrors) {
  const std::string dir = baseplan::test::makeTempDir();
  std::string e = errorOf([&] { loadDepth(dir + "/nope.png"); });
  EXPECT_NE(e.find("nope.png: file: expected a regular depth image, got no such file"),
            std::string::npos)
      << e;

  cv::imwrite(dir + "/grey8.png", cv::Mat(4, 4, CV_8UC1, cv::Scalar(9)));
  e = errorOf([&] { loadDepth(dir + "/grey8.png"); });
  EXPECT_NE(e.find("grey8.png: image bit depth: expected 16-bit unsigned (mm) or 32-bit float (m), "
                   "got CV_8UC1"),
            std::string::npos)
      << e;
  cv::imwrite(dir + "/rgb.png", cv::Mat(4, 4, CV_16UC3, cv::Scalar(9, 9, 9)));
  e = errorOf([&] { loadDepth(dir + "/rgb.png"); });
  EXPECT_NE(e.find("got CV_16UC3"), std::string::npos) << e;

  std::ofstream(dir + "/junk.png") << "not an image";
  e = errorOf([&] { loadDepth(dir + "/junk.png"); });
  EXPECT_NE(e.find("junk.png: image"), std::string::npos) << e;

  cv::imwrite(dir + "/d.png", cv::Mat(4, 6, CV_16UC1, cv::Scalar(1000)));
  e = errorOf([&] { loadDepth(dir + "/d.png", intrinsics(640, 480)); });
  EXPECT_NE(e.find("d.png: depth image size: expected 640 x 480 (the intrinsics), got 6 x 4"),
            std::string::npos)
      << e;
  EXPECT_NO_THROW(loadDepth(dir + "/d.png", intrinsics(6, 4)));
  CameraIntrinsics bad = intrinsics(6, 4);
  bad.fy = -1;
  e = errorOf([&] { loadDepth(dir + "/d.png", bad); });
  EXPECT_NE(e.find("intrinsics"), std::string::npos) << e;

  DepthLoadOptions opt;
  opt.scale = 0;
  EXPECT_THROW(loadDepth(dir + "/d.png", opt), baseplan::InputError);
  e = errorOf([&] { checkDepthImage(cv::Mat(4, 6, CV_64FC1), "x"); });
  EXPECT_NE(e.find("got CV_64FC1"), std::string::npos) << e;
}

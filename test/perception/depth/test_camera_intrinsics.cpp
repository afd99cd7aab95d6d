// Loading CameraIntrinsics from camera_info-style YAML: the three accepted layouts give the same
// numbers, and bad files give InputErrors naming the file and field.
#include <gtest/gtest.h>

#include <fstream>

#include "baseplan/common/error.h"
#include "baseplan/perception/camera_intrinsics.h"
#include "test_utils/refusal.h"
#include "test_utils/test_paths.h"

using namespace baseplan::perception;

namespace {
std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}
// The message of the InputError that loading `path` throws (a test failure when it throws none).
std::string errorOf(const std::string& path) {
  return baseplan::test::refusal([&] { loadCameraIntrinsics(path); });
}
}  // namespace

TEST(CameraIntrinsicsYaml, AcceptedLayoutsGiveTheSameNumbers) {
  const std::string dir = baseplan::test::makeTempDir();
  const std::string ros =
      writeFile(dir, "calib.yaml",
                "image_width: 640\nimage_height: 480\ncamera_name: kinect\n"
                "camera_matrix:\n  rows: 3\n  cols: 3\n"
                "  data: [525.0, 0.0, 320.0, 0.0, 526.0, 240.5, 0.0, 0.0, 1.0]\n"
                "distortion_model: plumb_bob\n"
                "distortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}\n");
  const std::string info = writeFile(
      dir, "info.yaml", "height: 480\nwidth: 640\nK: [525, 0, 320, 0, 526, 240.5, 0, 0, 1]\n");
  const std::string plain = writeFile(
      dir, "plain.yaml", "width: 640\nheight: 480\nfx: 525\nfy: 526\ncx: 320\ncy: 240.5\n");
  for (const std::string& p : {ros, info, plain}) {
    const CameraIntrinsics K = loadCameraIntrinsics(p);
    EXPECT_EQ(K.width, 640) << p;
    EXPECT_EQ(K.height, 480) << p;
    EXPECT_DOUBLE_EQ(K.fx, 525) << p;
    EXPECT_DOUBLE_EQ(K.fy, 526) << p;
    EXPECT_DOUBLE_EQ(K.cx, 320) << p;
    EXPECT_DOUBLE_EQ(K.cy, 240.5) << p;
  }
}

TEST(CameraIntrinsicsYaml, BadFilesNameFileAndField) {
  const std::string dir = baseplan::test::makeTempDir();
  std::string e = errorOf(dir + "/missing.yaml");
  EXPECT_NE(e.find("missing.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;

  e = errorOf(
      writeFile(dir, "nowidth.yaml", "height: 480\nK: [525, 0, 320, 0, 525, 240, 0, 0, 1]\n"));
  EXPECT_NE(e.find("nowidth.yaml: width"), std::string::npos) << e;
  EXPECT_NE(e.find("key missing"), std::string::npos) << e;

  e = errorOf(writeFile(dir, "shortk.yaml", "width: 640\nheight: 480\nK: [525, 0, 320]\n"));
  EXPECT_NE(e.find("K: expected a list of 9 numbers"), std::string::npos) << e;
  EXPECT_NE(e.find("3 items"), std::string::npos) << e;

  e = errorOf(
      writeFile(dir, "text.yaml", "width: 640\nheight: 480\nfx: abc\nfy: 1\ncx: 1\ncy: 1\n"));
  EXPECT_NE(e.find("fx: expected a number, got 'abc'"), std::string::npos) << e;

  e = errorOf(writeFile(dir, "neg.yaml", "width: -640\nheight: 480\nfx: 1\nfy: 1\ncx: 1\ncy: 1\n"));
  EXPECT_NE(e.find("width: expected a positive integer of at most 32767, got -640"), std::string::npos) << e;

  e = errorOf(
      writeFile(dir, "zerof.yaml", "width: 640\nheight: 480\nfx: 0\nfy: 1\ncx: 1\ncy: 1\n"));
  EXPECT_NE(e.find("fx, fy"), std::string::npos) << e;
  // Below 1 px a pinhole is no camera (a 1e-9 px lens gave tag poses with corners behind it);
  // 1 px itself is accepted.
  e = errorOf(
      writeFile(dir, "tinyf.yaml", "width: 640\nheight: 480\nfx: 1e-9\nfy: 525\ncx: 1\ncy: 1\n"));
  EXPECT_NE(e.find("tinyf.yaml: fx, fy: expected focal lengths from 1 to 1e+06 px, got 1e-09, 525"),
            std::string::npos)
      << e;
  EXPECT_EQ(loadCameraIntrinsics(writeFile(dir, "onepx.yaml",
                                           "width: 640\nheight: 480\nfx: 1\nfy: 1\ncx: 1\ncy: 1\n"))
                .fx,
            1.0);

  e = errorOf(writeFile(dir, "broken.yaml", "width: [640\n"));
  EXPECT_NE(e.find("broken.yaml"), std::string::npos) << e;

  // A camera_matrix or distortion_coefficients map without its data: named, not a yaml-cpp
  // exception (found by fuzz_camera_yaml: assigning a missing key's node throws InvalidNode).
  e = errorOf(writeFile(dir, "nodata.yaml",
                        "width: 640\nheight: 480\ncamera_matrix: {rows: 3, cols: 3}\n"));
  EXPECT_NE(e.find("nodata.yaml: camera_matrix.data: expected a list of 9 numbers"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("key missing"), std::string::npos) << e;
  e = errorOf(writeFile(dir, "nodistortiondata.yaml",
                        "width: 640\nheight: 480\nK: [525, 0, 320, 0, 525, 240, 0, 0, 1]\n"
                        "distortion_coefficients: {rows: 1, cols: 5}\n"));
  EXPECT_NE(e.find("nodistortiondata.yaml: distortion_coefficients.data: expected a list of "
                   "numbers, got nothing (key missing)"),
            std::string::npos)
      << e;
}

// Lens distortion is never dropped silently: zero coefficients (any layout) load, a non-zero one
// of plumb_bob (5), rational_polynomial (8) or ROS 2's `d` is refused naming the field, its index
// and its value.
TEST(CameraIntrinsicsYaml, NonZeroDistortionIsRefusedNamingTheField) {
  const std::string dir = baseplan::test::makeTempDir();
  const std::string head =
      "image_width: 640\nimage_height: 480\n"
      "camera_matrix: {rows: 3, cols: 3, data: [525, 0, 320, 0, 525, 240, 0, 0, 1]}\n";
  const CameraIntrinsics zero = loadCameraIntrinsics(writeFile(
      dir, "zero.yaml",
      head + "distortion_model: rational_polynomial\n"
             "distortion_coefficients: {rows: 1, cols: 8, data: [0, 0, 0, 0, 0, 0, 0, 0]}\n"));
  EXPECT_DOUBLE_EQ(zero.fx, 525);
  EXPECT_NO_THROW(loadCameraIntrinsics(writeFile(
      dir, "zero_d.yaml",
      "width: 640\nheight: 480\nk: [525, 0, 320, 0, 525, 240, 0, 0, 1]\nd: [0.0, 0.0, 0.0, 0.0, 0.0]\n")));

  std::string e = errorOf(writeFile(
      dir, "plumb_bob.yaml",
      head + "distortion_model: plumb_bob\n"
             "distortion_coefficients: {rows: 1, cols: 5, data: [0.1, -0.2, 0, 0, 0]}\n"));
  EXPECT_NE(e.find("plumb_bob.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("distortion_coefficients.data[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("'0.1'"), std::string::npos) << e;
  EXPECT_NE(e.find("undistort"), std::string::npos) << e;

  e = errorOf(writeFile(dir, "rational.yaml",
                        head + "distortion_model: rational_polynomial\n"
                               "D: [0, 0, 0, 0, 0, 0, 0, 0.003]\n"));
  EXPECT_NE(e.find("rational.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("D[7]"), std::string::npos) << e;
  EXPECT_NE(e.find("rational_polynomial"), std::string::npos) << e;

  e = errorOf(writeFile(dir, "ros2.yaml",
                        "width: 640\nheight: 480\nk: [525, 0, 320, 0, 525, 240, 0, 0, 1]\n"
                        "d: [0, 0, 1e-4, 0, 0]\n"));
  EXPECT_NE(e.find("d[2]"), std::string::npos) << e;

  e = errorOf(writeFile(dir, "not_a_list.yaml", head + "D: 0.1\n"));
  EXPECT_NE(e.find("D"), std::string::npos) << e;
  EXPECT_NE(e.find("a list of numbers"), std::string::npos) << e;
}

// PNG encoding with libpng (common/png_encode.h), checked by a second decoder: OpenCV's imdecode
// (libpng through imgcodecs) gives back every pixel of 8-bit gray, BGR and BGRA images and 16-bit
// gray, also for a region of a larger image (rows not contiguous) and odd sizes; other sample
// types and channel counts are refused naming the field.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <random>
#include <string>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/common/png_encode.h"
#include "test_utils/refusal.h"

namespace baseplan {
namespace {

cv::Mat randomImage(int rows, int cols, int type, unsigned seed) {
  cv::Mat m(rows, cols, type);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, m.depth() == CV_16U ? 65536 : 256);
  return m;
}

cv::Mat decode(const std::string& png) {
  const std::vector<unsigned char> bytes(png.begin(), png.end());
  return cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
}

int differing(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return -1;
  cv::Mat diff;
  cv::compare(a.reshape(1), b.reshape(1), diff, cv::CMP_NE);
  return cv::countNonZero(diff);
}

TEST(PngEncode, AnotherDecoderGivesBackEveryPixel) {
  struct Case {
    const char* name;
    int rows, cols, type;
  };
  const Case cases[] = {{"gray 8", 37, 53, CV_8UC1},  {"BGR 8", 20, 31, CV_8UC3},
                        {"BGRA 8", 17, 9, CV_8UC4},   {"gray 16", 41, 29, CV_16UC1},
                        {"one pixel", 1, 1, CV_8UC3}, {"one row, 16", 1, 300, CV_16UC1}};
  unsigned seed = 1;
  for (const Case& c : cases) {
    const cv::Mat image = randomImage(c.rows, c.cols, c.type, seed++);
    const std::string png = encodeMatPng(image);
    ASSERT_EQ(png.compare(0, 8, "\x89PNG\r\n\x1a\n"), 0) << c.name;
    ASSERT_EQ(png.compare(12, 4, "IHDR"), 0) << c.name;  // the header chunk first
    EXPECT_EQ(differing(decode(png), image), 0) << c.name;
  }
  // A region of a larger image: its rows are not contiguous.
  const cv::Mat big = randomImage(60, 80, CV_16UC1, 99);
  const cv::Mat roi = big(cv::Rect(7, 5, 33, 21));
  ASSERT_FALSE(roi.isContinuous());
  EXPECT_EQ(differing(decode(encodeMatPng(roi)), roi.clone()), 0);
  const cv::Mat colour = randomImage(30, 40, CV_8UC3, 98)(cv::Rect(3, 2, 11, 13));
  EXPECT_EQ(differing(decode(encodeMatPng(colour)), colour.clone()), 0);
}

TEST(PngEncode, OtherImagesAreRefusedNamingTheField) {
  EXPECT_NE(test::refusal([] {
              encodeMatPng(cv::Mat(4, 4, CV_32FC1, 0.5f));
            }).find("bit depth: expected 8 or 16 bits (unsigned samples), got another sample"),
            std::string::npos);
  EXPECT_NE(test::refusal([] {
              encodeMatPng(cv::Mat(4, 4, CV_8UC2, cv::Scalar(1, 2)));
            }).find("channels: expected 1, 3 or 4, got 2"),
            std::string::npos);
  EXPECT_NE(test::refusal([] { encodeMatPng(cv::Mat()); }).find("expected a non-empty image"),
            std::string::npos);
  const unsigned char pixels[4] = {1, 2, 3, 4};
  EXPECT_NE(test::refusal([&] {
              encodePng({pixels, 4, 1, 3, 1, 8});
            }).find("row bytes: expected at least 4, got 3"),
            std::string::npos);
}

}  // namespace
}  // namespace baseplan

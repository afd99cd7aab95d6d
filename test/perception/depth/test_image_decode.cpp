// decodeImage (image_file.h) decodes PNG with libpng alone (src/depth/png_decode.cpp) and leaves
// TIFF and JPEG to OpenCV's imgcodecs, loaded on demand. Checked against a second method,
// cv::imdecode (this test links imgcodecs): on PNG files of every colour type, bit depth,
// transparency and interlacing (written here with libpng), on every PNG in data/, on the real
// captures of ../shared/data (TIFF depth, JPEG tag photos), in both modes perception uses
// (IMREAD_UNCHANGED for depth, IMREAD_GRAYSCALE for tag images): the same type, size and pixels.
// Damaged files are refused naming the file, where imdecode gives an empty image.
#include <gtest/gtest.h>
#include <png.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/perception/image_file.h"
#include "test_utils/test_paths.h"

using namespace baseplan::perception;
namespace fs = std::filesystem;

namespace {

struct PngSpec {
  int colour;         // PNG_COLOR_TYPE_*
  int bit_depth;      // 1, 2, 4, 8 or 16
  bool transparency;  // a tRNS chunk (palette, grey or RGB)
  bool interlaced;    // Adam7
  bool exif_rotated;  // an eXIf chunk before the image data, orientation 6 (90 deg)
  std::string name;
};

void appendBytes(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<char*>(data), n);
}

// A 37 x 23 PNG of random samples (odd sizes: every row has padding bits at low bit depths).
std::string writePng(const PngSpec& s, unsigned seed) {
  const int w = 37, h = 23;
  const int channels = s.colour == PNG_COLOR_TYPE_RGB          ? 3
                       : s.colour == PNG_COLOR_TYPE_RGB_ALPHA  ? 4
                       : s.colour == PNG_COLOR_TYPE_GRAY_ALPHA ? 2
                                                               : 1;
  const int row_bytes = (w * channels * s.bit_depth + 7) / 8;
  std::mt19937 rng(seed);
  std::vector<std::vector<png_byte>> rows(h, std::vector<png_byte>(row_bytes));
  for (auto& row : rows)
    for (auto& b : row) b = static_cast<png_byte>(rng());
  if (s.colour == PNG_COLOR_TYPE_PALETTE && s.bit_depth == 8)
    for (auto& row : rows)
      for (auto& b : row) b %= 16;  // 16 palette entries
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    ADD_FAILURE() << "libpng could not write " << s.name;
    return {};
  }
  png_set_write_fn(png, &out, appendBytes, nullptr);
  png_set_IHDR(png, info, w, h, s.bit_depth, s.colour,
               s.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> palette(16);
  std::vector<png_byte> alpha(16);
  for (int k = 0; k < 16; ++k) {
    palette[k] = {static_cast<png_byte>(17 * k), static_cast<png_byte>(255 - 9 * k),
                  static_cast<png_byte>(rng())};
    alpha[k] = static_cast<png_byte>(16 * k);
  }
  const int entries = std::min(16, 1 << s.bit_depth);
  if (s.colour == PNG_COLOR_TYPE_PALETTE) png_set_PLTE(png, info, palette.data(), entries);
  png_color_16 key{};
  key.gray = static_cast<png_uint_16>(rows[0][0] & ((1 << std::min(s.bit_depth, 8)) - 1));
  key.red = 3, key.green = 5, key.blue = 7;
  if (s.transparency)
    png_set_tRNS(png, info, alpha.data(), s.colour == PNG_COLOR_TYPE_PALETTE ? entries : 0, &key);
  // EXIF, little-endian TIFF structure: one IFD entry, Orientation (0x0112) SHORT 6.
  const png_byte exif[] = {'I', 'I', 42, 0, 8, 0, 0, 0, 1, 0, 0x12, 0x01, 3,
                           0,   1,   0,  0, 0, 6, 0, 0, 0, 0, 0,    0,    0};
  if (s.exif_rotated) png_set_eXIf_1(png, info, sizeof exif, const_cast<png_bytep>(exif));
  png_write_info(png, info);
  std::vector<png_bytep> pointers;
  for (auto& row : rows) pointers.push_back(row.data());
  png_write_image(png, pointers.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// decodeImage and cv::imdecode agree on `bytes` in `flags`: type, size and every sample.
void expectSameAsOpenCv(const std::string& bytes, int flags, const std::string& what) {
  const cv::Mat reference = cv::imdecode(
      cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())), flags);
  ASSERT_FALSE(reference.empty()) << what << ": OpenCV decodes it";
  const cv::Mat ours = decodeImage(bytes, what, flags);
  ASSERT_EQ(ours.type(), reference.type()) << what;
  ASSERT_EQ(ours.size(), reference.size()) << what;
  cv::Mat diff;
  cv::absdiff(ours.reshape(1), reference.reshape(1), diff);
  EXPECT_EQ(cv::countNonZero(diff), 0) << what << ": samples differ";
}

const char* modeName(int flags) { return flags == cv::IMREAD_GRAYSCALE ? "grey" : "unchanged"; }

TEST(ImageDecode, EveryKindOfPngAsOpenCvDecodesIt) {
  std::vector<PngSpec> specs;
  const std::pair<int, const char*> colours[] = {{PNG_COLOR_TYPE_GRAY, "grey"},
                                                 {PNG_COLOR_TYPE_GRAY_ALPHA, "grey+alpha"},
                                                 {PNG_COLOR_TYPE_RGB, "rgb"},
                                                 {PNG_COLOR_TYPE_RGB_ALPHA, "rgba"},
                                                 {PNG_COLOR_TYPE_PALETTE, "palette"}};
  for (const auto& [colour, cname] : colours)
    for (int depth : {1, 2, 4, 8, 16}) {
      const bool low = depth < 8;
      if (colour == PNG_COLOR_TYPE_PALETTE ? depth == 16 : (low && colour != PNG_COLOR_TYPE_GRAY))
        continue;  // not allowed by the PNG specification
      const bool can_trns =
          colour != PNG_COLOR_TYPE_GRAY_ALPHA && colour != PNG_COLOR_TYPE_RGB_ALPHA;
      for (int variant = 0; variant < (can_trns ? 3 : 2); ++variant) {
        const bool trns = variant == 2, interlaced = variant == 1;
        specs.push_back({colour, depth, trns, interlaced, false,
                         std::string(cname) + " " + std::to_string(depth) + "-bit" +
                             (trns ? " tRNS" : "") + (interlaced ? " interlaced" : "")});
      }
    }
  specs.push_back({PNG_COLOR_TYPE_RGB, 8, false, false, true, "rgb 8-bit with EXIF orientation 6"});
  specs.push_back(
      {PNG_COLOR_TYPE_GRAY, 16, false, false, true, "grey 16-bit with EXIF orientation 6"});
  int checked = 0;
  for (const PngSpec& s : specs) {
    const std::string bytes = writePng(s, 7 + checked);
    for (int flags : {cv::IMREAD_UNCHANGED, cv::IMREAD_GRAYSCALE}) {
      SCOPED_TRACE(s.name + ", " + modeName(flags));
      expectSameAsOpenCv(bytes, flags, s.name + ".png");
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2 * static_cast<int>(specs.size()));
  std::cout << checked << " PNG kinds x modes decoded as cv::imdecode does\n";
}

TEST(ImageDecode, TheExifOrientationTurnsAGreyImageAsInOpenCv) {
  // The case png_decode leaves to OpenCV: the image comes back turned (23 x 37 from 37 x 23).
  const std::string bytes = writePng({PNG_COLOR_TYPE_RGB, 8, false, false, true, "exif"}, 3);
  const cv::Mat grey = decodeImage(bytes, "exif.png", cv::IMREAD_GRAYSCALE);
  EXPECT_EQ(grey.cols, 23);
  EXPECT_EQ(grey.rows, 37);
  const cv::Mat unchanged = decodeImage(bytes, "exif.png", cv::IMREAD_UNCHANGED);
  EXPECT_EQ(unchanged.cols, 37);
  EXPECT_EQ(unchanged.rows, 23);
}

TEST(ImageDecode, EveryBundledPngAsOpenCvDecodesIt) {
  int checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(baseplan::test::sourcePath("data"))) {
    if (!e.is_regular_file() || e.path().extension() != ".png") continue;
    const std::string bytes = slurp(e.path().string());
    for (int flags : {cv::IMREAD_UNCHANGED, cv::IMREAD_GRAYSCALE}) {
      SCOPED_TRACE(e.path().string() + ", " + modeName(flags));
      expectSameAsOpenCv(bytes, flags, e.path().string());
      ++checked;
    }
  }
  EXPECT_GE(checked, 2 * 10) << "the bundled sessions hold depth and tag PNGs";
}

TEST(ImageDecode, RealTiffAndJpegThroughOpenCvLoadedOnDemand) {
  std::vector<std::string> files;
  const std::string tiff =
      baseplan::test::sharedDataPath("depth/pcl_frame_20121214T142255.814212_depth.tiff");
  if (!tiff.empty()) files.push_back(tiff);
  const std::string tags = baseplan::test::sharedDataPath("apriltag");
  if (!tags.empty())
    for (const auto& e : fs::directory_iterator(tags))
      if (e.path().extension() == ".jpg") files.push_back(e.path().string());
  if (files.empty()) GTEST_SKIP() << "../shared/data is absent";
  for (const std::string& f : files)
    for (int flags : {cv::IMREAD_UNCHANGED, cv::IMREAD_GRAYSCALE}) {
      SCOPED_TRACE(f + ", " + modeName(flags));
      expectSameAsOpenCv(slurp(f), flags, f);
    }
}

TEST(ImageDecode, DamagedPngIsRefusedNamingTheFile) {
  const std::string good = writePng({PNG_COLOR_TYPE_GRAY, 16, false, false, false, "g"}, 5);
  struct Damage {
    std::string what, bytes;
  };
  std::string bad_crc = good;
  bad_crc[good.size() / 2] ^= 0x55;  // inside the image data
  const std::vector<Damage> damages = {
      {"cut in the image data", good.substr(0, good.size() / 2)},
      {"cut before the image data", good.substr(0, 45)},
      {"a flipped byte in the image data", bad_crc},
  };
  for (const Damage& d : damages) {
    SCOPED_TRACE(d.what);
    const cv::Mat reference = cv::imdecode(
        cv::Mat(1, static_cast<int>(d.bytes.size()), CV_8UC1, const_cast<char*>(d.bytes.data())),
        cv::IMREAD_UNCHANGED);
    EXPECT_TRUE(reference.empty()) << "OpenCV refuses it too";
    try {
      decodeImage(d.bytes, "damaged.png", cv::IMREAD_UNCHANGED);
      ADD_FAILURE() << "accepted";
    } catch (const baseplan::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("damaged.png"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("PNG image"), std::string::npos) << e.what();
    }
  }
}

}  // namespace

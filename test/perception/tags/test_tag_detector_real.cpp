// tag36h11 detection on AprilTag's own reference photos (../shared/data/apriltag): with the
// reference settings (quad_decimate 1, refine_edges off) the detections match upstream's corners.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <regex>

#include "baseplan/perception/tag_detector.h"
#include "baseplan/perception/tag_pose.h"
#include "test_utils/test_paths.h"

using namespace baseplan::perception;

namespace {

struct Reference {
  int id;
  std::array<Eigen::Vector2d, 4> corners;
};

std::vector<Reference> readReference(const std::string& path) {
  std::ifstream in(path);
  std::vector<Reference> out;
  std::string line;
  const std::regex num("[-+]?[0-9]*\\.?[0-9]+");
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), num);
         it != std::sregex_iterator(); ++it)
      v.push_back(std::stod(it->str()));
    if (v.size() != 9) continue;
    Reference r;
    r.id = static_cast<int>(v[0]);
    // Upstream's raw apriltag coordinates -> ours (tag_detector.h).
    for (int k = 0; k < 4; ++k)
      r.corners[k] = {v[1 + 2 * k] - kApriltagPixelOffset, v[2 + 2 * k] - kApriltagPixelOffset};
    out.push_back(r);
  }
  return out;
}

Eigen::Vector2d mean(const std::array<Eigen::Vector2d, 4>& c) {
  return (c[0] + c[1] + c[2] + c[3]) / 4;
}

}  // namespace

class ReferencePhoto : public ::testing::TestWithParam<std::pair<const char*, int>> {};

TEST_P(ReferencePhoto, DetectionsMatchUpstreamCorners) {
  const std::string stem = std::string("apriltag/") + GetParam().first;
  BASEPLAN_REQUIRE_SHARED_DATA(jpg, stem + ".jpg");
  BASEPLAN_REQUIRE_SHARED_DATA(txt, stem + ".txt");
  const std::vector<Reference> ref = readReference(txt);
  ASSERT_EQ(static_cast<int>(ref.size()), GetParam().second);  // README: 12 / 25 / 10 lines
  const cv::Mat grey = cv::imread(jpg, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(grey.empty());
  const TagDetector detector(TagDetectorOptions::reference());
  const std::vector<TagDetection> found = detector.detect(grey);
  ASSERT_EQ(found.size(), ref.size());
  double worst = 0;
  std::vector<bool> used(found.size(), false);
  for (const auto& r : ref) {
    // Nearest unused detection by corner mean (no reliance on order).
    int best = -1;
    double best_d = 1e9;
    for (size_t i = 0; i < found.size(); ++i) {
      const double d = (mean(found[i].corners) - mean(r.corners)).norm();
      if (!used[i] && d < best_d) best_d = d, best = static_cast<int>(i);
    }
    ASSERT_GE(best, 0);
    used[best] = true;
    EXPECT_EQ(found[best].id, r.id);
    for (int k = 0; k < 4; ++k) {  // same corner order
      const double e = (found[best].corners[k] - r.corners[k]).norm();
      worst = std::max(worst, e);
      EXPECT_LE(e, 0.5) << "corner " << k << " of the detection at " << mean(r.corners).transpose();
    }
  }
  std::printf("%s: %zu detections, largest corner deviation %.4f px\n", GetParam().first,
              found.size(), worst);
}

TEST_P(ReferencePhoto, PosesRefineOnTheRealPixels) {
  // The photos come without intrinsics; a pinhole of focal length 800 px (the image width, a
  // normal lens) at the image centre stands in. The refinement's model (the tag's code on a plane,
  // blurred, two grey levels) has to fit real printed tags under real light: most tags refine,
  // and the refined poses still project onto upstream's corners.
  const std::string stem = std::string("apriltag/") + GetParam().first;
  BASEPLAN_REQUIRE_SHARED_DATA(jpg, stem + ".jpg");
  BASEPLAN_REQUIRE_SHARED_DATA(txt, stem + ".txt");
  const std::vector<Reference> ref = readReference(txt);
  const cv::Mat grey = cv::imread(jpg, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(grey.empty());
  CameraIntrinsics K;
  K.width = grey.cols;
  K.height = grey.rows;
  K.fx = K.fy = 800;
  K.cx = (grey.cols - 1) / 2.0;
  K.cy = (grey.rows - 1) / 2.0;
  const std::vector<TagDetection> found = TagDetector(TagDetectorOptions::reference()).detect(grey);
  int refined = 0;
  double worst_to_reference = 0;
  std::vector<double> rms, to_reference;
  for (const TagDetection& d : found) {
    const TagPose p = estimateTagPose(d, K, {}, grey);
    ASSERT_TRUE(p.image_used);
    if (!p.image.ok()) {
      std::printf("  tag %d at (%.0f, %.0f): %s\n", d.id, d.centre.x(), d.centre.y(),
                  p.image.message.c_str());
      continue;
    }
    ++refined;
    rms.push_back(p.image.rms_residual);
    // The nearest reference detection's corners.
    const Reference* r = &ref[0];
    for (const Reference& q : ref)
      if ((mean(q.corners) - d.centre).norm() < (mean(r->corners) - d.centre).norm()) r = &q;
    for (int k = 0; k < 4; ++k) {
      to_reference.push_back(
          (K.project(p.X_CameraTag * tagCorner(k, 0.08)) - r->corners[k]).norm());
      worst_to_reference = std::max(worst_to_reference, to_reference.back());
    }
  }
  ASSERT_FALSE(rms.empty());
  std::sort(rms.begin(), rms.end());
  std::sort(to_reference.begin(), to_reference.end());
  const double median_to_reference = to_reference[to_reference.size() / 2];
  std::printf(
      "%s: %d of %zu tags refined on the image, median rms %.1f grey levels; refined "
      "corners from upstream's: median %.2f px, largest %.2f px\n",
      GetParam().first, refined, found.size(), rms[rms.size() / 2], median_to_reference,
      worst_to_reference);
  EXPECT_GE(refined, 0.8 * found.size());
  EXPECT_LE(median_to_reference, 0.7);
}

INSTANTIATE_TEST_SUITE_P(Upstream, ReferencePhoto,
                         ::testing::Values(std::make_pair("33369213973_9d9bb4cc96_c", 12),
                                           std::make_pair("34085369442_304b6bafd9_c", 25),
                                           std::make_pair("34139872896_defdb2f8d9_c", 10)));

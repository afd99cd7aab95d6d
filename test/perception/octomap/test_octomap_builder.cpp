// OctoMap from synthetic depth of a box on a table seen from four viewpoints: the occupied voxels
// cover the box surface within one voxel (and lie within one voxel of it), space in front of the
// box is carved free, and the .bt file round-trips with the same occupied leaves.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <tuple>

#include "baseplan/common/error.h"
#include "baseplan/perception/depth_renderer.h"
#include "baseplan/perception/octomap_builder.h"
#include "test_utils/test_camera.h"
#include "test_utils/test_paths.h"

using namespace baseplan::perception;

namespace {

constexpr double kRes = 0.01;
const Eigen::Vector3d kBoxSize(0.2, 0.14, 0.1);

CameraIntrinsics smallCamera() { return baseplan::test::centredCamera(200, 150, 190); }

RenderScene boxScene() {
  RenderScene scene;
  addTable(scene, Eigen::Isometry3d::Identity(), {1.0, 1.0});
  RenderBox box;
  box.size = kBoxSize;
  box.X_WorldBox.translation() = Eigen::Vector3d(0.003, -0.004, kBoxSize.z() / 2);
  box.id = 10;
  scene.boxes.push_back(box);
  return scene;
}

std::vector<Eigen::Isometry3d> viewpoints() {
  std::vector<Eigen::Isometry3d> views;
  for (int k = 0; k < 4; ++k) {
    const double a = M_PI / 4 + k * M_PI / 2;
    views.push_back(lookAt({0.5 * std::cos(a), 0.5 * std::sin(a), 0.5}, {0, 0, 0.04}));
  }
  return views;
}

OctoMapBuilder buildMap() {
  OctoMapOptions opt;
  opt.resolution = kRes;
  opt.max_range = 2.0;
  OctoMapBuilder builder(opt);
  const RenderScene scene = boxScene();
  DepthRenderOptions ropt;
  ropt.noise_sigma = 0.001;
  for (const auto& X_WC : viewpoints()) {
    ++ropt.seed;
    builder.insertDepth(renderDepth(scene, smallCamera(), X_WC, ropt).depth, smallCamera(), X_WC);
  }
  return builder;
}

bool occupiedNear(const octomap::OcTree& tree, const Eigen::Vector3d& p) {
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const octomap::OcTreeNode* n =
            tree.search(p.x() + dx * kRes, p.y() + dy * kRes, p.z() + dz * kRes);
        if (n && tree.isNodeOccupied(n)) return true;
      }
  return false;
}

double boxSurfaceDistance(const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = p_W - Eigen::Vector3d(0.003, -0.004, kBoxSize.z() / 2);
  const Eigen::Vector3d q = p.cwiseAbs() - kBoxSize / 2;
  return std::abs(q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0));
}

using KeySet = std::set<std::tuple<int, int, int>>;
KeySet occupiedKeys(octomap::OcTree tree) {  // by value: expand() changes the tree
  tree.expand();
  KeySet keys;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
    if (tree.isNodeOccupied(*it)) {
      const octomap::OcTreeKey k = it.getKey();
      keys.insert({k[0], k[1], k[2]});
    }
  return keys;
}

}  // namespace

TEST(OctoMapBuilder, OccupiedVoxelsCoverTheBoxAndFreeSpaceIsCarved) {
  const OctoMapBuilder builder = buildMap();
  const octomap::OcTree& tree = builder.tree();
  EXPECT_EQ(builder.frameCount(), 4);
  // 1. Every sample of the top and the four side faces has an occupied voxel within one voxel.
  const Eigen::Vector3d c(0.003, -0.004, kBoxSize.z() / 2), h = kBoxSize / 2;
  int samples = 0, covered = 0;
  for (double s = -1; s <= 1.0001; s += 0.1)
    for (double t = -1; t <= 1.0001; t += 0.1) {
      std::vector<Eigen::Vector3d> pts = {c + Eigen::Vector3d(s * h.x(), t * h.y(), h.z()),  // top
                                          c + Eigen::Vector3d(h.x(), s * h.y(), t * h.z()),
                                          c + Eigen::Vector3d(-h.x(), s * h.y(), t * h.z()),
                                          c + Eigen::Vector3d(s * h.x(), h.y(), t * h.z()),
                                          c + Eigen::Vector3d(s * h.x(), -h.y(), t * h.z())};
      for (const auto& p : pts) {
        if (p.z() < 0.015) continue;  // the table's voxels touch the box bottom edge; skip it
        ++samples;
        covered += occupiedNear(tree, p) ? 1 : 0;
      }
    }
  EXPECT_GT(samples, 1500);
  EXPECT_EQ(covered, samples);
  // 2. Every occupied leaf above the table lies within one voxel of the box surface (no clutter).
  int above = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it) || it.getZ() < 2 * kRes) continue;
    ++above;
    const Eigen::Vector3d p(it.getX(), it.getY(), it.getZ());
    EXPECT_LT(boxSurfaceDistance(p), kRes * (1 + std::sqrt(3.0) / 2)) << p.transpose();
  }
  EXPECT_GT(above, 300);
  // 3. In front of the box, along each camera's view of the top and the sides, space is known free.
  int free_checked = 0;
  for (const auto& X_WC : viewpoints()) {
    const Eigen::Vector3d eye = X_WC.translation();
    const Eigen::Vector3d target = c + Eigen::Vector3d(0, 0, h.z());
    const Eigen::Vector3d dir = (eye - target).normalized();
    for (double d = 0.05; d < 0.3; d += 0.02) {
      const Eigen::Vector3d p = target + d * dir;
      const octomap::OcTreeNode* n = tree.search(p.x(), p.y(), p.z());
      ASSERT_NE(n, nullptr) << "unknown space at " << p.transpose();
      EXPECT_FALSE(tree.isNodeOccupied(n)) << p.transpose();
      ++free_checked;
    }
  }
  EXPECT_GT(free_checked, 40);
  std::cout << "surface samples covered: " << covered << "/" << samples
            << ", occupied leaves above table: " << above
            << ", free points checked: " << free_checked << "\n";
  // Inside the box nothing was observed (the rays stop at its surface).
  EXPECT_EQ(tree.search(c.x(), c.y(), c.z()), nullptr);
}

TEST(OctoMapBuilder, BinaryFileRoundTripsAndBadFilesAreRefused) {
  const OctoMapBuilder builder = buildMap();
  const std::string dir = baseplan::test::makeTempDir();
  const std::string path = dir + "/map.bt";
  saveOcTree(builder.tree(), path);
  const std::unique_ptr<octomap::OcTree> loaded = loadOcTree(path);
  EXPECT_DOUBLE_EQ(loaded->getResolution(), kRes);
  const KeySet a = occupiedKeys(builder.tree()), b = occupiedKeys(*loaded);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  std::cout << "occupied finest-level voxels: " << a.size() << " saved, " << b.size()
            << " loaded\n";

  auto errorOf = [](const std::string& p) -> std::string {
    try {
      loadOcTree(p);
    } catch (const baseplan::InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(errorOf(dir + "/none.bt").find("no such file"), std::string::npos);
  std::ofstream(dir + "/text.bt") << "hello\n";
  EXPECT_NE(errorOf(dir + "/text.bt").find("header"), std::string::npos);
  // Truncated: the first half of a valid file.
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir + "/half.bt", std::ios::binary)
      .write(bytes.data(), std::streamsize(bytes.size() / 2));
  EXPECT_NE(errorOf(dir + "/half.bt"), "");
  EXPECT_THROW(saveOcTree(builder.tree(), dir + "/no/such/dir/map.bt"), baseplan::InputError);
  OctoMapOptions bad;
  bad.resolution = 0;
  EXPECT_THROW(OctoMapBuilder{bad}, baseplan::InputError);
  OctoMapBuilder ok;
  EXPECT_THROW(
      ok.insertDepth(cv::Mat(10, 10, CV_32FC1), smallCamera(), Eigen::Isometry3d::Identity()),
      baseplan::InputError);
}

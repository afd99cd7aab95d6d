// Mesh collision geometry (robot/collision_mesh.h, scene/robot_geometry.h): a URDF mesh is read
// with assimp, scaled, resolved through package:// search paths, and tested in FCL as a BVH that
// answers exactly as FCL's own BVH of the same triangles; a missing mesh names the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "baseplan/common/error.h"
#include "test_utils/refusal.h"
#include "baseplan/robot/robot_model.h"
#include "robot_geometry.h"
#include "test_utils/test_paths.h"

namespace baseplan::scene {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A non-convex solid: a U-shaped prism (a bracket 0.2 m wide, 0.1 m deep, 0.15 m high with a
// 0.1 m wide, 0.1 m deep notch from the top), as a closed triangle surface.
struct Solid {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> t;
};
Solid uBracket() {
  // The U outline in x-z (counter-clockwise), extruded along y from -0.05 to 0.05.
  const std::vector<Eigen::Vector2d> outline = {{-0.1, 0},    {0.1, 0},     {0.1, 0.15},
                                                {0.05, 0.15}, {0.05, 0.05}, {-0.05, 0.05},
                                                {-0.05, 0.15}, {-0.1, 0.15}};
  Solid s;
  const int n = static_cast<int>(outline.size());
  for (double y : {-0.05, 0.05})
    for (const auto& p : outline) s.v.emplace_back(p.x(), y, p.y());
  for (int i = 0; i < n; ++i) {  // side walls
    const int j = (i + 1) % n;
    s.t.emplace_back(i, j, n + j);
    s.t.emplace_back(i, n + j, n + i);
  }
  // End caps: the U as three convex quads (left post, bottom bar, right post).
  for (int side = 0; side < 2; ++side) {
    const int o = side * n;
    for (const auto& q : std::vector<std::array<int, 4>>{{0, 5, 6, 7}, {0, 1, 4, 5}, {1, 2, 3, 4}}) {
      s.t.emplace_back(o + q[0], o + q[1], o + q[2]);
      s.t.emplace_back(o + q[0], o + q[2], o + q[3]);
    }
  }
  return s;
}

void writeObj(const std::string& path, const Solid& s) {
  std::ofstream out(path);
  out.precision(17);
  for (const auto& v : s.v) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << "\n";
  for (const auto& t : s.t) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << "\n";
}

void writeStl(const std::string& path, const Solid& s) {
  std::ofstream out(path);
  out.precision(17);
  out << "solid bracket\n";
  for (const auto& t : s.t) {
    const Eigen::Vector3d n = (s.v[t[1]] - s.v[t[0]]).cross(s.v[t[2]] - s.v[t[0]]).normalized();
    out << " facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n  outer loop\n";
    for (int k = 0; k < 3; ++k)
      out << "   vertex " << s.v[t[k]].x() << ' ' << s.v[t[k]].y() << ' ' << s.v[t[k]].z() << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid bracket\n";
}

std::string urdfWithMesh(const std::string& filename, const std::string& scale) {
  return "<robot name=\"m\"><link name=\"base_link\"/>"
         "<joint name=\"j1\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"arm\"/>"
         "<axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/>"
         "</joint><link name=\"arm\"><collision><origin xyz=\"0 0 0\"/><geometry><mesh filename=\"" +
         filename + "\" scale=\"" + scale + "\"/></geometry></collision></link></robot>";
}

robot::RobotModelOptions armOptions() {
  robot::RobotModelOptions o;
  o.tip_link = "arm";
  o.fixed_joint_values.clear();
  o.fixed_chain_joints.clear();
  return o;
}

class CollisionMesh : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::makeTempDir("baseplan_mesh");
    fs::create_directories(dir_ + "/my_robot/meshes");
    fs::create_directories(dir_ + "/my_robot/urdf");
    writeObj(dir_ + "/my_robot/meshes/bracket.obj", solid_);
    writeStl(dir_ + "/my_robot/meshes/bracket.stl", solid_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::shared_ptr<const robot::RobotModel> load(const std::string& filename,
                                                const std::string& scale = "1 1 1") {
    const std::string urdf = dir_ + "/my_robot/urdf/m.urdf";
    std::ofstream(urdf) << urdfWithMesh(filename, scale);
    return robot::RobotModel::fromUrdfFile(urdf, armOptions());
  }
  Solid solid_ = uBracket();
  std::string dir_;
};

// >= 100 random box poses: the mesh link's FCL geometry and FCL's own BVH of the same (scaled)
// triangles, built here from the solid and not through the loader, give the same contact answer.
TEST_F(CollisionMesh, MeshAgainstBoxMatchesFclsOwnBvh) {
  const Eigen::Vector3d scale(1.5, 0.8, 1.2);
  for (const std::string file : {"package://my_robot/meshes/bracket.obj", "../meshes/bracket.stl"}) {
    const auto model = load(file, "1.5 0.8 1.2");
    const robot::CollisionShape& shape = model->links()[model->linkIndex("arm")].collision.at(0);
    ASSERT_EQ(shape.kind, robot::CollisionShape::Kind::kMesh);
    EXPECT_EQ(shape.mesh->triangles.size(), solid_.t.size()) << file;
    // The origin-centred box holding the scaled solid: x +-0.15, y +-0.04, z 0 to 0.18.
    // (assimp reads coordinates in single precision.)
    EXPECT_TRUE(shape.size.isApprox(Eigen::Vector3d(0.3, 0.08, 0.36), 1e-7)) << shape.size;
    const auto geometry = detail::makeGeometry(shape);

    auto reference = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<Eigen::Vector3d> v;
    for (const auto& p : solid_.v)  // the file's numbers as assimp reads them: floats
      v.push_back(p.cast<float>().cast<double>().cwiseProduct(scale));
    std::vector<fcl::Triangle> t;
    for (const auto& f : solid_.t) t.emplace_back(f[0], f[1], f[2]);
    reference->beginModel();
    reference->addSubModel(v, t);
    reference->endModel();
    auto box = std::make_shared<fcl::Boxd>(0.06, 0.03, 0.04);

    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int hits = 0, misses = 0, notch = 0;
    for (int trial = 0; trial < 400; ++trial) {
      Eigen::Isometry3d X_box = Eigen::Isometry3d::Identity();
      X_box.translation() = Eigen::Vector3d(0.2 * u(rng), 0.08 * u(rng), 0.1 + 0.12 * u(rng));
      X_box.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().matrix();
      Eigen::Isometry3d X_mesh = Eigen::Isometry3d::Identity();
      X_mesh.linear() = Eigen::AngleAxisd(0.2 * u(rng), Eigen::Vector3d::UnitX()).matrix();
      fcl::CollisionObjectd a(geometry, X_mesh), r(reference, X_mesh), b(box, X_box);
      fcl::CollisionRequestd request;
      fcl::CollisionResultd ra, rr;
      const bool hit = fcl::collide(&a, &b, request, ra) > 0;
      ASSERT_EQ(hit, fcl::collide(&r, &b, request, rr) > 0) << file << " trial " << trial;
      hit ? ++hits : ++misses;
      // A box in the notch (inside the hull, outside the solid) that misses: what a convex hull
      // would have reported as contact.
      const Eigen::Vector3d c = X_mesh.inverse() * X_box.translation();
      if (!hit && std::abs(c.x()) < 0.03 && std::abs(c.y()) < 0.04 && c.z() > 0.1) ++notch;
    }
    EXPECT_GT(hits, 40) << file;
    EXPECT_GT(misses, 40) << file;
    EXPECT_GT(notch, 0) << file;
  }
}

TEST_F(CollisionMesh, PackagePathSearchAndMissingMeshesNameTheFile) {
  // Found by BASEPLAN_PACKAGE_PATH when the URDF is not inside the package.
  const std::string elsewhere = dir_ + "/elsewhere.urdf";
  std::ofstream(elsewhere) << urdfWithMesh("package://my_robot/meshes/bracket.stl", "1 1 1");
  ::setenv("BASEPLAN_PACKAGE_PATH", (dir_ + "/nothing:" + dir_).c_str(), 1);
  EXPECT_NO_THROW(robot::RobotModel::fromUrdfFile(elsewhere, armOptions()));
  ::unsetenv("BASEPLAN_PACKAGE_PATH");
  try {
    robot::RobotModel::fromUrdfFile(elsewhere, armOptions());
    ADD_FAILURE() << "loaded without the package path";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("link 'arm' collision mesh: expected a readable mesh file"));
    EXPECT_THAT(e.what(), HasSubstr("'package://my_robot/meshes/bracket.stl', which is not there"));
  }
  try {
    load("../meshes/missing.stl");
    ADD_FAILURE() << "loaded a missing mesh";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'../meshes/missing.stl', which is not there (searched: " +
                                    dir_ + "/my_robot/meshes/missing.stl)"));
  }
  std::ofstream(dir_ + "/my_robot/meshes/garbage.stl") << "this is not a mesh\n";
  try {
    load("../meshes/garbage.stl");
    ADD_FAILURE() << "loaded a garbage mesh";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("collision mesh: expected a mesh file assimp can read"));
    EXPECT_THAT(e.what(), HasSubstr("garbage.stl"));
  }
  // Formats URDF meshes do not come in are refused before assimp reads them.
  std::ofstream(dir_ + "/my_robot/meshes/part.3ds") << "MM";
  EXPECT_THAT(test::refusal([&] { load("../meshes/part.3ds"); }),
              HasSubstr("expected a mesh file in STL (.stl), COLLADA (.dae) or Wavefront OBJ "
                        "(.obj), got '../meshes/part.3ds'"));
  // A COLLADA scene 100,000 <node>s deep: assimp's recursive reader died of SIGSEGV on it.
  {
    std::string dae = "<?xml version=\"1.0\"?>\n<COLLADA version=\"1.4.1\"><library_visual_scenes>"
                      "<visual_scene id=\"s\">";
    for (int i = 0; i < 100000; ++i) dae += "<node>";
    for (int i = 0; i < 100000; ++i) dae += "</node>";
    dae += "</visual_scene></library_visual_scenes></COLLADA>\n";
    std::ofstream(dir_ + "/my_robot/meshes/deep.DAE") << dae;
  }
  EXPECT_THAT(test::refusal([&] { load("../meshes/deep.DAE"); }),
              HasSubstr("XML nesting: expected at most 256 levels of elements, got level 257 at "
                        "line 2"));
}

// The upstream Fetch description (reference data, meshes not included) is refused naming its first
// collision mesh.
TEST(UpstreamFetch, MissingMeshesAreNamed) {
  const std::string urdf = test::sourcePath("../shared/reference/fetch.urdf");
  if (!fs::exists(urdf)) GTEST_SKIP() << urdf << " is absent (reference data, not in the repo)";
  robot::RobotModelOptions o;
  o.fixed_joint_values["torso_lift_joint"] = 0.1;
  try {
    robot::RobotModel::fromUrdfFile(urdf, o);
    ADD_FAILURE() << "loaded without its meshes";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("link 'base_link' collision mesh: expected a readable mesh "
                                    "file"));
    EXPECT_THAT(e.what(),
                HasSubstr("'package://fetch_description/meshes/base_link_collision.STL', which is "
                          "not there"));
  }
}

}  // namespace
}  // namespace baseplan::scene

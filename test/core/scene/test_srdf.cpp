// SRDF disable_collisions as allowed collisions (scene/srdf.h): a generated list survives
// write -> read unchanged; a hand-written SRDF in MoveIt's style is read as written (other
// elements ignored, names sorted, a repeated pair kept once, a missing reason "srdf"); bad SRDF is
// refused naming the source and the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <tuple>

#include "baseplan/common/error.h"
#include "baseplan/scene/allowed_collisions.h"
#include "baseplan/scene/srdf.h"
#include "test_utils/fetch_model.h"
#include "test_utils/test_paths.h"

namespace baseplan::scene {
namespace {

using ::testing::HasSubstr;

std::vector<std::tuple<std::string, std::string, std::string>> triples(const AllowedCollisions& l) {
  std::vector<std::tuple<std::string, std::string, std::string>> out;
  for (const auto& p : l.pairs) out.emplace_back(p.a, p.b, p.reason);
  return out;
}

std::string errorOf(const std::string& xml) {
  const auto model = test::fetchWithTorso(0.0);
  try {
    parseSrdfAllowedCollisions(xml, *model, "fixture.srdf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Srdf, GeneratedListRoundTrips) {
  const auto model = test::fetchWithTorso(0.0);
  AllowedCollisionOptions o;
  o.samples = 200;
  const AllowedCollisions list = generateAllowedCollisions(*model, o);
  ASSERT_GT(list.pairs.size(), 10u);
  const std::string dir = test::makeTempDir("baseplan_srdf");
  const std::string path = dir + "/fetch.srdf";
  saveSrdf(path, list, model->name());
  EXPECT_TRUE(isGeneratedSrdf(path));
  const AllowedCollisions back = loadSrdfAllowedCollisions(path, *model);
  EXPECT_EQ(triples(back), triples(list));
  std::filesystem::remove_all(dir);
}

TEST(Srdf, HandWrittenFixture) {
  const auto model = test::fetchWithTorso(0.0);
  const std::string xml = R"(<?xml version="1.0" ?>
<robot name="fetch">
  <group name="arm"><chain base_link="torso_lift_link" tip_link="gripper_link"/></group>
  <virtual_joint name="world" type="planar" parent_frame="odom" child_link="base_link"/>
  <disable_collisions link1="torso_lift_link" link2="base_link" reason="Adjacent"/>
  <!-- a comment -->
  <disable_collisions link1="head_pan_link" link2="head_tilt_link"/>
  <disable_collisions link1="base_link" link2="torso_lift_link" reason="Never"/>
</robot>
)";
  const AllowedCollisions l = parseSrdfAllowedCollisions(xml, *model, "fixture.srdf");
  using T = std::tuple<std::string, std::string, std::string>;
  EXPECT_EQ(triples(l), (std::vector<T>{T{"base_link", "torso_lift_link", "Adjacent"},
                                        T{"head_pan_link", "head_tilt_link", "srdf"}}));
  EXPECT_TRUE(l.allowed("torso_lift_link", "base_link"));
  EXPECT_FALSE(l.allowed("base_link", "head_pan_link"));
}

TEST(Srdf, BadSrdfNamesTheField) {
  EXPECT_THAT(errorOf("<robot name=\"fetch\"><disable_collisions link1=\"base_link\""),
              HasSubstr("fixture.srdf: malformed SRDF XML"));
  EXPECT_THAT(errorOf("<robot name=\"fetch\"><disable_collisions link1=\"base_link\"/></robot>"),
              HasSubstr("fixture.srdf: disable_collisions[0].link2: expected a link name, got none"));
  EXPECT_THAT(errorOf("<robot name=\"fetch\"><disable_collisions link1=\"base_link\" "
                      "link2=\"base_link\"/><disable_collisions link1=\"nope\" "
                      "link2=\"base_link\"/></robot>"),
              HasSubstr("disable_collisions[1].link1: expected a link of robot \"fetch\", got 'nope'"));
  EXPECT_THAT(errorOf("<moveit/>"), HasSubstr("(top level): expected an SRDF <robot> element, got <moveit>"));
}

}  // namespace
}  // namespace baseplan::scene

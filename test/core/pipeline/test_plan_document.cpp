// plan.json and waypoints.yaml (pipeline/plan_document.h) of a hand-built scheme result: the
// values are set by hand here and read back; the quaternion is checked against yaw = 2 atan2(z, w)
// and the status rules against the cases written out below.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/pipeline/plan_document.h"

namespace baseplan::pipeline {
namespace {

using nlohmann::json;

// Trays a (objects a1, a2), b (b1), c (c1, not a target); one stop serving a with objects a2 (mask
// 0 of a is Tray::objects[1]) at (1.25, -0.5), yaw +90 degrees; b unreachable in round 0.
struct Fixture {
  scene::Scenario scenario;
  region::RegionSet regions;
  ScenarioPlan plan;
  Fixture() {
    for (const char* id : {"a", "b", "c"}) {
      scene::Tray t;
      t.id = id;
      scenario.trays.push_back(t);
    }
    for (const char* o : {"a1", "a2"}) {
      scene::TrayObject obj;
      obj.id = o;
      scenario.trays[0].objects.push_back(obj);
    }
    scene::TrayObject b1, c1;
    b1.id = "b1";
    c1.id = "c1";
    scenario.trays[1].objects.push_back(b1);
    scenario.trays[2].objects.push_back(c1);
    scenario.target_trays = {"a", "b"};
    scenario.name = "hand";
    regions.grid.nx = 3;
    regions.grid.ny = 2;
    regions.grid.step = 0.5;
    plan.scheme = plan::Scheme::kRegAll;
    plan.static_plan = true;
    plan.sigma = 0.1;
    plan::TrayObjectMasks ta;
    ta.tray_id = 0;
    grid::RegionMask m(6);
    m.set(4, true);
    ta.object_masks = {m};
    plan::TrayObjectMasks tb;
    tb.tray_id = 1;
    tb.object_masks = {grid::RegionMask(6)};
    plan.trays = {ta, tb};
    plan.object_index = {{1}, {0}};
    plan::SchemeRound r;
    plan::PlanStop s;
    s.position = {1.25, -0.5};
    s.trays = {0};
    s.yaws = {M_PI / 2};
    s.objects = {{0}};
    s.inscribed_radius = 0.3;
    s.p_success = 0.9;
    r.plan.stops = {s};
    r.plan.trays = {{0, plan::TrayStatus::Status::kCovered, ""},
                    {1, plan::TrayStatus::Status::kUnreachable, "no base position"}};
    r.plan.status = plan::Plan::Status::kPartial;
    plan.rounds = {r};
    plan.status = plan::SchemeResult::Status::kOk;
  }
};

TEST(PlanDocument, StopsCarryPoseFrameIdsAndIndices) {
  Fixture f;
  PlanDocumentOptions o;
  o.tool = "test";
  const json j = json::parse(planDocumentJson(f.scenario, f.regions, f.plan, o));
  EXPECT_EQ(j.at("format"), "baseplan.plan");
  EXPECT_EQ(j.at("format_version"), 1);
  EXPECT_EQ(j.at("frame_id"), "map");
  ASSERT_EQ(j.at("stops").size(), 1u);
  const json& s = j.at("stops")[0];
  EXPECT_EQ(s.at("x").get<double>(), 1.25);
  EXPECT_EQ(s.at("y").get<double>(), -0.5);
  EXPECT_EQ(s.at("yaw").get<double>(), M_PI / 2);
  EXPECT_EQ(s.at("frame_id"), "map");
  EXPECT_EQ(s.at("trays"), json({0}));
  EXPECT_EQ(s.at("tray_ids"), json({"a"}));
  EXPECT_EQ(s.at("objects"), json({{1}}));  // mask 0 of tray a is Tray::objects[1]
  EXPECT_EQ(s.at("object_ids"), json({{"a2"}}));
  // One entry per tray: a served, b unreachable, c not a target.
  ASSERT_EQ(j.at("trays").size(), 3u);
  EXPECT_EQ(j.at("trays")[0].at("status"), "served");
  EXPECT_EQ(j.at("trays")[1].at("status"), "unreachable");
  EXPECT_FALSE(j.at("trays")[1].at("served").get<bool>());
  EXPECT_EQ(j.at("trays")[2].at("status"), "not_target");
  EXPECT_FALSE(j.at("trays")[2].at("target").get<bool>());
  // b uncovered: partial, with b listed.
  EXPECT_EQ(j.at("status"), "partial");
  ASSERT_EQ(j.at("dropped").size(), 1u);
  EXPECT_EQ(j.at("dropped")[0].at("kind"), "uncovered_tray");
  EXPECT_EQ(j.at("dropped")[0].at("tray_id"), "b");
  EXPECT_EQ(j.at("dropped")[0].at("round"), 0);
}

TEST(PlanDocument, StatusIsPartialWhenAnythingIsDropped) {
  Fixture f;
  f.plan.rounds[0].plan.trays[1].status = plan::TrayStatus::Status::kCovered;
  EXPECT_EQ(planDocumentStatus(f.plan, {}), "planned");
  DroppedItem groups;
  groups.kind = DroppedItem::Kind::kGraspGroups;
  groups.tray_index = 0;
  groups.object_ids = {"g3", "g7"};
  EXPECT_EQ(planDocumentStatus(f.plan, {groups}), "partial");
  PlanDocumentOptions o;
  o.dropped = {groups};
  const json j = json::parse(planDocumentJson(f.scenario, f.regions, f.plan, o));
  EXPECT_EQ(j.at("status"), "partial");
  EXPECT_EQ(j.at("dropped")[0].at("count"), 2);
  EXPECT_EQ(j.at("trays")[0].at("dropped_grasp_groups"), 2);
  f.plan.status = plan::SchemeResult::Status::kNoPlan;
  EXPECT_EQ(planDocumentStatus(f.plan, {}), "no_plan");
  f.plan.rounds.clear();
  EXPECT_THROW(planDocumentJson(f.scenario, f.regions, f.plan, o), InputError);
}

TEST(PlanDocument, SchemeIsThePlansUnlessALabelIsGiven) {
  Fixture f;
  f.plan.scheme = plan::Scheme::kRegUpdateT;
  PlanDocumentOptions o;
  EXPECT_EQ(json::parse(planDocumentJson(f.scenario, f.regions, f.plan, o)).at("scheme"),
            "Reg/updateT");
  o.scheme_label = "Rand/ALL";  // plan_session on random bins only (session/session_plan.h)
  EXPECT_EQ(json::parse(planDocumentJson(f.scenario, f.regions, f.plan, o)).at("scheme"),
            "Rand/ALL");
}

TEST(PlanDocument, WaypointsArePosesWithTheYawAsAQuaternion) {
  Fixture f;
  const std::string y = waypointsYaml(f.scenario, f.plan, 0);
  // yaw = 90 degrees: q = (0, 0, sin 45°, cos 45°) = (0, 0, 0.7071…, 0.7071…).
  EXPECT_NE(y.find("poses:\n"), std::string::npos) << y;
  EXPECT_NE(y.find("  - header: {frame_id: map}\n"), std::string::npos) << y;
  EXPECT_NE(y.find("position: {x: 1.25, y: -0.5, z: 0.0}"), std::string::npos) << y;
  const auto at = y.find("orientation: {x: 0.0, y: 0.0, z: ");
  ASSERT_NE(at, std::string::npos) << y;
  double z = 0, w = 0;
  ASSERT_EQ(std::sscanf(y.c_str() + at, "orientation: {x: 0.0, y: 0.0, z: %lf, w: %lf}", &z, &w), 2);
  EXPECT_NEAR(z, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(w, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(2 * std::atan2(z, w), M_PI / 2, 1e-15);
  EXPECT_THROW(waypointsYaml(f.scenario, f.plan, 1), InputError);
  // yaw 0: the identity quaternion, written as floats (ROS float64 fields).
  f.plan.rounds[0].plan.stops[0].yaws = {0.0};
  f.plan.rounds[0].plan.stops[0].position = {2.0, 0.0};
  const std::string y0 = waypointsYaml(f.scenario, f.plan, 0);
  EXPECT_NE(y0.find("position: {x: 2.0, y: 0.0, z: 0.0}"), std::string::npos) << y0;
  EXPECT_NE(y0.find("orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}"), std::string::npos) << y0;
  f.plan.rounds[0].plan.stops.clear();
  EXPECT_NE(waypointsYaml(f.scenario, f.plan, 0).find("poses: []\n"), std::string::npos);
}

}  // namespace
}  // namespace baseplan::pipeline

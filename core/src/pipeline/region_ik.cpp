#include "baseplan/pipeline/region_ik.h"

#include "baseplan/common/error.h"
#include <cmath>

#include "baseplan/ik/analytic_ik.h"
#include "baseplan/ik/db_ik_query.h"
#include "baseplan/ik/filtered_ik.h"
#include "baseplan/ik/kdl_ik_solver.h"
#include "baseplan/ik/prefiltered_ik.h"
#include "baseplan/ik/refined_ik.h"

namespace baseplan::pipeline {
namespace {
constexpr RegionIk kAllRegionIks[] = {RegionIk::kQuery, RegionIk::kQueryNeighbourhood,
                                      RegionIk::kQueryFiltered, RegionIk::kQueryRefined,
                                      RegionIk::kKdl, RegionIk::kAnalytic};
}  // namespace

const char* toString(RegionIk ik) {
  switch (ik) {
    case RegionIk::kQuery:
      return "query";
    case RegionIk::kQueryNeighbourhood:
      return "query_neighbourhood";
    case RegionIk::kQueryFiltered:
      return "query_filtered";
    case RegionIk::kQueryRefined:
      return "query_refined";
    case RegionIk::kKdl:
      return "kdl";
    case RegionIk::kAnalytic:
      return "analytic";
  }
  return "?";
}

std::vector<std::string> regionIkNames() {
  std::vector<std::string> names;
  for (RegionIk ik : kAllRegionIks) names.push_back(toString(ik));
  return names;
}

RegionIk parseRegionIk(const std::string& name) {
  for (RegionIk ik : kAllRegionIks)
    if (name == toString(ik)) return ik;
  throw InputError::field("parseRegionIk", "ik",
                          "query, query_neighbourhood, query_filtered, query_refined, kdl or analytic", name);
}

std::string RegionIkOptions::validate() const {
  if (kdl_attempts < 1) return "kdl_attempts: expected >= 1, got " + std::to_string(kdl_attempts);
  if (!(free_joint_step > 0) || !std::isfinite(free_joint_step))
    return "free_joint_step: expected > 0, got " + std::to_string(free_joint_step);
  if (!(border_free_joint_step >= 0) || !std::isfinite(border_free_joint_step))
    return "border_free_joint_step: expected >= 0, got " + std::to_string(border_free_joint_step);
  ik::AnalyticIkOptions analytic;
  analytic.reach_position_tolerance = reach_position_tolerance;
  analytic.reach_orientation_tolerance = reach_orientation_tolerance;
  if (std::string why = analytic.validate(); !why.empty()) return why;
  return {};
}

RegionIkChoice chooseRegionIk(const robot::RobotModel& model, RegionIk requested) {
  RegionIkChoice c;
  c.method = requested;
  const std::string arm = model.name() + "'s arm, " + model.links()[model.rootLink()].name +
                          " -> " + model.links()[model.tipLink()].name;
  if (requested == RegionIk::kAnalytic) {
    const ik::AnalyticStructure s = ik::detectAnalyticStructure(model.armChain());
    if (s.ok) {
      const auto& names = model.armJointNames();
      c.line = "IK: analytic (closed form on " + arm + ": " +
               (s.free_joint >= 0 ? "free joint " + names[s.free_joint] + ", " : "") +
               "shoulder " + names[s.core] + "/" + names[s.core + 1] + ", elbow " +
               names[s.core + 2] + ", spherical wrist " + names[s.core + 3] + "/" +
               names[s.core + 4] + "/" + names[s.core + 5] + ")";
      return c;
    }
    c.method = RegionIk::kQueryRefined;
    c.fell_back = true;
    c.line = "IK: query_refined (the analytic IK does not apply to " + arm + ": " + s.why +
             "; falling back to the reachability database)";
    return c;
  }
  c.line = std::string("IK: ") + toString(requested) + " (" + arm +
           (requested == RegionIk::kKdl ? ", KDL LMA where the database's voxels are non-empty)"
                                        : ", the reachability database)");
  return c;
}

bool regionIkNeedsDatabase(RegionIk ik) { return ik != RegionIk::kAnalytic; }

bool databaseNeeded(RegionIk ik, const DatabaseOptions& options) {
  return regionIkNeedsDatabase(ik) || databaseNamed(options);
}

std::shared_ptr<const ik::IkSolver> makeRegionIk(const PlanningResources& resources,
                                                 const RegionIkOptions& options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("RegionIkOptions: " + why);
  if (!resources.model) throw InputError("makeRegionIk: resources without a robot model");
  if (!resources.db && regionIkNeedsDatabase(options.method))
    throw InputError(std::string("makeRegionIk: --ik ") + toString(options.method) +
                     " needs a reachability database, the resources have none");
  const auto& db = resources.db;
  switch (options.method) {
    case RegionIk::kQuery:
      return std::make_shared<ik::DbIkQuery>(db, false);
    case RegionIk::kQueryNeighbourhood:
      return std::make_shared<ik::DbIkQuery>(db, true);
    case RegionIk::kQueryRefined:
      return std::make_shared<ik::RefinedIk>(
          std::make_shared<ik::DbIkQuery>(db, false), resources.model, ik::RefinedIkOptions{},
          std::make_shared<ik::DbIkQuery>(db, ik::DbIkQuery::Voxels::kNearNeighbours));
    case RegionIk::kQueryFiltered: {
      const auto& vg = db->voxelGrid();
      return std::make_shared<ik::FilteredIk>(std::make_shared<ik::DbIkQuery>(db, true),
                                              resources.model, vg.xyz_resolution,
                                              vg.rpy_resolution);
    }
    case RegionIk::kKdl: {
      // KDL solves only where the database's voxel neighbourhood is non-empty.
      ik::KdlIkOptions ko;
      ko.max_attempts = options.kdl_attempts;
      return std::make_shared<ik::PrefilteredIk>(
          std::make_shared<ik::KdlIkSolver>(resources.model, ko),
          std::make_shared<ik::DbIkQuery>(db, true));
    }
    case RegionIk::kAnalytic: {
      ik::AnalyticIkOptions ao;
      ao.free_joint_step = options.free_joint_step;
      ao.reach_position_tolerance = options.reach_position_tolerance;
      ao.reach_orientation_tolerance = options.reach_orientation_tolerance;
      return std::make_shared<ik::AnalyticIk>(resources.model, ao);
    }
  }
  throw InputError("makeRegionIk: unknown RegionIk");
}

std::shared_ptr<const ik::IkSolver> makeRegionBorderIk(const PlanningResources& resources,
                                                       const RegionIkOptions& options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("RegionIkOptions: " + why);
  if (options.method != RegionIk::kAnalytic || options.border_free_joint_step == 0) return nullptr;
  if (!resources.model) throw InputError("makeRegionBorderIk: resources without a robot model");
  ik::AnalyticIkOptions ao;
  ao.free_joint_step = options.border_free_joint_step;
  ao.reach_position_tolerance = options.reach_position_tolerance;
  ao.reach_orientation_tolerance = options.reach_orientation_tolerance;
  return std::make_shared<ik::AnalyticIk>(resources.model, ao);
}

}  // namespace baseplan::pipeline

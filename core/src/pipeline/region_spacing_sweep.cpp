#include "baseplan/pipeline/region_spacing_sweep.h"

#include <algorithm>
#include <cmath>

#include "baseplan/common/error.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/plan/inscribed_circle.h"

namespace baseplan::pipeline {

std::string RegionSpacingSweepOptions::validate() const {
  if (!(sigma > 0)) return "sigma must be > 0";
  for (double s : spacings)
    if (!(s > 0)) return "spacings must be > 0";
  if (!row_direction.allFinite()) return "row_direction must be finite";
  if (!(regions.grid_step > 0)) return "regions.grid_step must be > 0";
  return "";
}

RegionSpacingSweep sweepRegionSpacing(
    const scene::Scenario& base, int tray, const PlanningResources& resources,
    const RegionSpacingSweepOptions& options,
    const std::function<void(const RegionSpacingRow&)>& progress) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("RegionSpacingSweepOptions: " + err);
  if (tray < 0 || tray >= static_cast<int>(base.trays.size()))
    throw InputError::field("sweepRegionSpacing", "tray", "an index into base.trays",
                            std::to_string(tray));
  std::vector<double> spacings = options.spacings;
  if (spacings.empty())
    for (int i = 0; i <= 16; ++i) spacings.push_back(0.40 + 0.05 * i);
  std::sort(spacings.begin(), spacings.end());
  const scene::Tray& a = base.trays[tray];
  Eigen::Vector2d dir = options.row_direction;
  if (dir.norm() < 1e-12) dir = -a.X_MapTray.rotation().col(0).head<2>();
  if (dir.norm() < 1e-12)
    throw InputError::field("sweepRegionSpacing", "row_direction",
                            "a horizontal direction", "a vertical tray x axis");
  dir.normalize();

  RegionSpacingSweep result;
  bool ok_so_far = true;
  for (double s : spacings) {
    scene::Scenario sc = base;
    scene::Tray ta = a, tb = a;
    tb.id = a.id + "_neighbour";
    tb.X_MapTray.translation().head<2>() += s * dir;
    sc.trays = {ta, tb};
    sc.target_trays = {ta.id, tb.id};
    const std::string verr = sc.validate();
    if (!verr.empty())
      throw InputError("sweepRegionSpacing: spacing " + std::to_string(s) + ": " + verr);
    ScenarioRegionContext ctx(sc, resources, options.ik);
    region::RegionOptions ro = options.regions;
    ro.trays = {0, 1};
    const region::RegionSet rs = ctx.compute(ro);
    RegionSpacingRow row;
    row.spacing = s;
    row.status = rs.status;
    row.region_s = rs.seconds;
    row.cells_a = rs.trays[0].mask.count();
    row.cells_b = rs.trays[1].mask.count();
    const grid::RegionMask both = rs.trays[0].mask & rs.trays[1].mask;
    row.cells_both = both.count();
    const plan::InscribedCircle c = plan::inscribedCircle(rs.grid, both);
    row.radius = c.found ? c.radius : 0.0;
    row.centre = c.found ? c.centre : Eigen::Vector2d(NAN, NAN);
    ok_so_far = ok_so_far && row.radius >= options.sigma;
    if (ok_so_far) result.largest_spacing = s;
    result.rows.push_back(row);
    if (progress) progress(row);
  }
  return result;
}

}  // namespace baseplan::pipeline

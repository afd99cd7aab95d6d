#pragma once
// The tray-layout sweep of the paper's section V-F with regions recomputed at every spacing: two
// neighbouring copies of one tray, each an obstacle for the other's region, and the inscribed radius
// of their intersection against the spacing (plan/mask_spacing_sweep.h is the masks-only version,
// which shifts one region instead).
//
// Frames: Map (x forward, y left, z up). Units m, rad.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "baseplan/pipeline/planning_resources.h"
#include "baseplan/pipeline/region_ik.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/scene/scene.h"

namespace baseplan::pipeline {

struct RegionSpacingSweepOptions {
  double sigma = 0.10;           ///< [m]
  std::vector<double> spacings;  ///< centre-to-centre [m], > 0; empty: 0.40 .. 1.20 every 0.05
  /// Map direction from the tray to its neighbour; zero: the tray's own -x axis projected to the
  /// floor (for paper_row9's trays, yaw -pi/2, that is Map +y, the row direction).
  Eigen::Vector2d row_direction{0, 0};
  region::RegionOptions regions;  ///< grid step, threads (trays are set here)
  RegionIkOptions ik;

  std::string validate() const;
};

struct RegionSpacingRow {
  double spacing = 0.0;  ///< [m]
  double radius = 0.0;   ///< inscribed radius of region(tray) AND region(neighbour) [m]
  Eigen::Vector2d centre{0, 0};
  int cells_a = 0, cells_b = 0, cells_both = 0;
  double region_s = 0.0;  ///< region computation wall time [s]
  region::RegionStatus status = region::RegionStatus::kOk;
};

struct RegionSpacingSweep {
  std::vector<RegionSpacingRow> rows;  ///< ascending spacing
  /// Largest swept spacing such that every swept spacing up to it has radius >= sigma; -1: none.
  double largest_spacing = -1.0;
};

/// For each spacing: a scenario with `base`'s furniture and obstacles, tray `tray` of `base` (with
/// its objects) and a copy of it shifted by the spacing along the row direction (every other tray
/// removed, both trays targets); both trays' regions are recomputed, and the inscribed radius of
/// their intersection is measured. `progress` (optional) is called after each spacing. Throws
/// InputError on bad options, a bad tray index or an invalid shifted scenario.
RegionSpacingSweep sweepRegionSpacing(
    const scene::Scenario& base, int tray, const PlanningResources& resources,
    const RegionSpacingSweepOptions& options,
    const std::function<void(const RegionSpacingRow&)>& progress = {});

}  // namespace baseplan::pipeline

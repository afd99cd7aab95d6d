#pragma once
// The small synthetic scene of the region and pipeline tests: a solid bench (top 0.55 m, front face
// at Map x = 0.45) with trays on it, each holding two 0.04 x 0.06 x 0.05 m boxes 0.16 m apart, and
// the robot (our Fetch, torso down) facing +x. Header only: tests that include it link
// baseplan::scene.

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "baseplan/scene/scene.h"
#include "test_utils/test_paths.h"

namespace baseplan::test {

/// A tray at Map (0.62, y, 0.56), yaw -pi/2 (its x along Map -y), with objects o1 and o2.
inline scene::Tray benchTray(const std::string& id, double y) {
  scene::Tray tray;
  tray.id = id;
  tray.X_MapTray =
      Eigen::Translation3d(0.62, y, 0.56) * Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ());
  for (double x : {-0.08, 0.08})
    tray.objects.push_back({x < 0 ? "o1" : "o2",
                            Eigen::Isometry3d(Eigen::Translation3d(x, 0, 0.025)),
                            {0.04, 0.06, 0.05}});
  return tray;
}

/// A bench of length `bench_length` (along Map y, centred on y = 0) with one tray per entry of
/// tray_y (ids tray1, tray2, …), one grasp per object.
inline scene::Scenario benchScenario(const std::vector<double>& tray_y, double bench_length) {
  scene::Scenario s;
  s.name = "bench";
  s.robot.urdf = sourcePath("data/robots/fetch/fetch.urdf");
  s.robot.allowed_collisions = sourcePath("data/robots/fetch/allowed_collisions.yaml");
  scene::Table bench;
  bench.id = "bench";
  bench.X_MapTable.translation() = Eigen::Vector3d(0.75, 0, 0.55);
  bench.size = {0.6, bench_length};
  bench.leg = 0;
  s.tables.push_back(bench);
  for (std::size_t i = 0; i < tray_y.size(); ++i)
    s.trays.push_back(benchTray("tray" + std::to_string(i + 1), tray_y[i]));
  s.grasps.max_grasps = 1;
  return s;
}

}  // namespace baseplan::test

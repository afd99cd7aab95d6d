// Uses the installed baseplan: loads the robot, plans one tray's stop on a hand-made mask, and
// back-projects a depth pixel (perception) — one call each into core and perception.
#include <iostream>

#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/plan/distance.h"
#include "baseplan/plan/plan.h"
#include "baseplan/robot/kinematics.h"
#include "baseplan/robot/robot_model.h"

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const auto model = baseplan::robot::RobotModel::fromUrdfFile(argv[1]);
  const Eigen::Isometry3d X = baseplan::robot::tipPose(*model, Eigen::VectorXd::Zero(model->armDof()));
  baseplan::grid::BaseGrid grid;
  grid.step = 0.1;
  grid.nx = grid.ny = 11;
  baseplan::plan::TrayMask tray;
  tray.tray_id = 1;
  tray.mask = baseplan::grid::RegionMask(grid.size(), true);
  baseplan::plan::PlanOptions options;
  options.intersections.sigma = 0.1;
  const baseplan::plan::Plan plan =
      baseplan::plan::planSequence(grid, {tray}, {0, 0}, {1, 1},
                                   baseplan::plan::StraightLineDistance(), options);
  baseplan::perception::CameraIntrinsics K;
  K.width = 640;
  K.height = 480;
  K.fx = K.fy = 500;
  K.cx = 320;
  K.cy = 240;
  std::cout << "tip x " << X.translation().x() << " m; plan: " << plan.stops.size()
            << " stop(s); K valid: " << K.validate().empty() << "\n";
  return plan.stops.size() == 1 && K.validate().empty() ? 0 : 1;
}

#include "object_grasps.h"

namespace baseplan::region::detail {

ObjectGrasps mapGrasps(const RegionProblem& p, int tray, int object, CheckerScratch& scratch) {
  const TrayTask& t = p.trays[tray];
  const ObjectTask& o = t.objects[object];
  const Eigen::Isometry3d X_MapObject = t.X_MapTray * o.X_TrayObject;
  ObjectGrasps out;
  const Eigen::Vector3d c = X_MapObject.translation();
  const Eigen::Isometry3d X_MapBase = basePose(p, c.x(), c.y(), t.base_yaw);
  for (const grasp::Grasp& g : o.grasps.grasps) {
    out.X_Map.push_back(X_MapObject * g.X_ObjectGrasp * p.X_GraspTip);
    GraspContext context;
    context.target_object = o.global_index;
    context.opening_width = g.opening_width;
    out.tip_free.push_back(p.checker->isTipCollisionFree(
                               X_MapBase, X_MapBase.inverse() * out.X_Map.back(), context, scratch)
                               ? 1
                               : 0);
  }
  return out;
}

}  // namespace baseplan::region::detail

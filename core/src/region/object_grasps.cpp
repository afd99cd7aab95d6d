#include "object_grasps.h"

namespace baseplan::region::detail {

ObjectGrasps mapGrasps(const RegionProblem& p, int tray, int object, CheckerScratch& scratch) {
  const TrayTask& t = p.trays[tray];
  const ObjectTask& o = t.objects[object];
  const Eigen::Isometry3d X_MapObject = t.X_MapTray * o.X_TrayObject;
  ObjectGrasps out;
  out.tip_apart = p.ik->candidatesReachTarget();
  const Eigen::Vector3d c = X_MapObject.translation();
  const Eigen::Isometry3d X_MapBase = basePose(p, c.x(), c.y(), t.base_yaw);
  for (const grasp::Grasp& g : o.grasps.grasps) {
    out.X_Map.push_back(X_MapObject * g.X_ObjectGrasp * p.X_GraspTip);
    GraspContext context;
    context.target_object = o.global_index;
    context.opening_width = g.opening_width;
    const bool free =
        !out.tip_apart || p.checker->isTipCollisionFree(
                              X_MapBase, X_MapBase.inverse() * out.X_Map.back(), context, scratch);
    out.tip_free.push_back(free ? 1 : 0);
    out.tip_contact.push_back(free ? std::nullopt : p.checker->lastCollision(scratch));
  }
  return out;
}

}  // namespace baseplan::region::detail

#pragma once
// The benchmarks' independent check of one region witness (a configuration the region builder
// accepted for a grasp at a cell): first exact, then within the grasp tolerance.
//   kExact            Ceres refines the witness onto the exact grasp (ik::refineIk) and the result
//                     is collision-free in `fresh` (a collision scene built apart from the
//                     builder's, same margin);
//   kWithinTolerance  otherwise, the witness itself lies within the joint limits, its own FK is
//                     within (tol_position [m], tol_orientation [rad]) of the grasp and it is
//                     collision-free in `fresh`: the analytic IK's grasp tolerance at the reach
//                     limit (pipeline::RegionIkOptions::reach_*_tolerance), the tolerance within
//                     which query_refined accepts a grasp;
//   kNotConfirmed     neither.
// Frames: X_MapBase (the cell's base pose), X_BaseGrasp (the grasp in base_link).
#include <Eigen/Geometry>

#include "baseplan/common/pose.h"
#include "baseplan/ik/ceres_refine.h"
#include "baseplan/robot/arm_chain.h"
#include "baseplan/scene/collision_scene.h"

namespace baseplan::bench {

enum class Confirmation { kNotConfirmed, kExact, kWithinTolerance };

inline Confirmation checkWitness(const robot::ArmChain& chain, const scene::CollisionScene& fresh,
                                 validity::CheckerScratch& scratch,
                                 const Eigen::Isometry3d& X_MapBase,
                                 const Eigen::Isometry3d& X_BaseGrasp, const Eigen::VectorXd& q,
                                 const validity::GraspContext& context, double tol_position,
                                 double tol_orientation, Eigen::VectorXd* exact = nullptr) {
  const ik::RefineResult r = ik::refineIk(chain, X_BaseGrasp, q);
  if (exact) *exact = r.q;
  if (r.converged() && fresh.isCollisionFree(X_MapBase, r.q, ik::kNoConfigId, context, scratch))
    return Confirmation::kExact;
  for (int i = 0; i < chain.dof(); ++i)
    if (!chain.joints()[i].continuous &&
        (q[i] < chain.joints()[i].lower - 1e-9 || q[i] > chain.joints()[i].upper + 1e-9))
      return Confirmation::kNotConfirmed;
  const Eigen::Isometry3d X = chain.tipPose(q);
  if ((X.translation() - X_BaseGrasp.translation()).norm() > tol_position + 1e-6 ||
      rotationDistance(X_BaseGrasp.linear(), X.linear()) > tol_orientation + 1e-6)
    return Confirmation::kNotConfirmed;
  return fresh.isCollisionFree(X_MapBase, q, ik::kNoConfigId, context, scratch)
             ? Confirmation::kWithinTolerance
             : Confirmation::kNotConfirmed;
}

}  // namespace baseplan::bench

#include "robot_geometry.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

namespace baseplan::scene::detail {

std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const robot::CollisionShape& shape) {
  using Kind = robot::CollisionShape::Kind;
  switch (shape.kind) {
    case Kind::kBox:
      return std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
    case Kind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(shape.size.x(), shape.size.z());
    case Kind::kSphere:
      return std::make_shared<fcl::Sphered>(shape.size.x());
    case Kind::kMesh: {
      // A BVH of the triangles themselves (robot_geometry.h says why not a convex hull).
      auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      bvh->beginModel(static_cast<int>(shape.mesh->triangles.size()),
                      static_cast<int>(shape.mesh->vertices.size()));
      std::vector<fcl::Triangle> triangles;
      triangles.reserve(shape.mesh->triangles.size());
      for (const Eigen::Vector3i& t : shape.mesh->triangles)
        triangles.emplace_back(t[0], t[1], t[2]);
      bvh->addSubModel(shape.mesh->vertices, triangles);
      bvh->endModel();
      bvh->computeLocalAABB();
      return bvh;
    }
  }
  return nullptr;
}

RobotGeometry::RobotGeometry(const robot::RobotModel& model) {
  link_shapes.resize(model.links().size());
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    for (const robot::CollisionShape& s : model.links()[l].collision) {
      RobotShape rs;
      rs.link = l;
      rs.geometry = makeGeometry(s);
      rs.geometry->computeLocalAABB();
      rs.X_LinkShape = s.X_LinkShape;
      link_shapes[l].push_back(static_cast<int>(shapes.size()));
      shapes.push_back(std::move(rs));
    }
  }
}

bool linksCollide(const RobotGeometry& geometry, int a, const Eigen::Isometry3d& X_WA, int b,
                  const Eigen::Isometry3d& X_WB) {
  fcl::CollisionRequestd request;
  for (int sa : geometry.link_shapes[a]) {
    const RobotShape& A = geometry.shapes[sa];
    fcl::CollisionObjectd oa(A.geometry, X_WA * A.X_LinkShape);
    for (int sb : geometry.link_shapes[b]) {
      const RobotShape& B = geometry.shapes[sb];
      fcl::CollisionObjectd ob(B.geometry, X_WB * B.X_LinkShape);
      fcl::CollisionResultd result;
      if (fcl::collide(&oa, &ob, request, result) > 0) return true;
    }
  }
  return false;
}

std::vector<std::pair<int, int>> adjacentLinkPairs(const robot::RobotModel& model,
                                                   const RobotGeometry& geometry) {
  std::vector<std::pair<int, int>> pairs;
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    if (geometry.link_shapes[l].empty()) continue;
    int p = l;
    while (true) {
      const int j = model.links()[p].parent_joint;
      if (j < 0) {
        p = -1;
        break;
      }
      p = model.joints()[j].parent_link;
      if (!geometry.link_shapes[p].empty()) break;
    }
    if (p >= 0) pairs.emplace_back(std::min(l, p), std::max(l, p));
  }
  return pairs;
}

}  // namespace baseplan::scene::detail

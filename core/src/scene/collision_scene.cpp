#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/finger_joints.h"
#include "baseplan/scene/robot_description.h"

#include <fcl/geometry/octree/octree.h>
#include <fcl/narrowphase/distance.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <octomap/OcTree.h>

#include <fcl/geometry/shape/sphere.h>

#include <algorithm>
#include <tuple>
#include <atomic>
#include <cmath>
#include <cstdint>

#include "baseplan/common/error.h"
#include "baseplan/robot/kinematics.h"
#include "baseplan/scene/collision_primitives.h"
#include "baseplan/scene/octree_file.h"
#include "obb_prefilter.h"
#include "baseplan/scene/srdf.h"
#include "robot_geometry.h"

namespace baseplan::scene {
namespace {

constexpr std::intptr_t kStaticTag = 1;  // user data of scene primitives that are not tray objects
std::intptr_t objectTag(int global_object) { return global_object + 2; }

// Gap below which the OBB pre-test leaves a pair to FCL (obb_prefilter.h): well above FCL's own
// tolerances (GJK/MPR on cylinders work to about 1e-6), so the pre-test never separates a pair
// that FCL would report in contact.
constexpr double kPrefilterMargin = 1e-5;  // [m]

// Half extents of a robot shape's OBB about its frame's origin (FCL's shapes are centred there).
Eigen::Vector3d halfExtents(const robot::CollisionShape& shape) {
  switch (shape.kind) {
    case robot::CollisionShape::Kind::kBox:
    case robot::CollisionShape::Kind::kMesh:  // size: the origin-centred box holding the mesh
      return 0.5 * shape.size;
    case robot::CollisionShape::Kind::kCylinder:
      return {shape.size.x(), shape.size.x(), 0.5 * shape.size.z()};
    case robot::CollisionShape::Kind::kSphere:
      return Eigen::Vector3d::Constant(shape.size.x());
  }
  return Eigen::Vector3d::Zero();
}

struct FingerLink {
  int link = -1;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  // in the link frame
  double lower = 0, upper = 0, held = 0;
};

class Scratch final : public validity::CheckerScratch {
 public:
  Scratch(const robot::RobotModel& model,
          const std::vector<std::shared_ptr<fcl::CollisionGeometryd>>& scene_shapes)
      : data(model) {
    for (const auto& g : scene_shapes) objects.push_back(std::make_unique<fcl::CollisionObjectd>(g));
  }
  // The robot's own shapes (no margin), for self collision; made on first use.
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> self_objects;
  std::vector<Eigen::Isometry3d> X_shape;  // per shape, root frame (self collision)
  std::vector<Eigen::Vector3d> centre;     // per shape: bounding-sphere centre, root frame
  std::vector<std::uint32_t> posed;        // per shape: pose_stamp when X_shape was computed
  std::uint32_t pose_stamp = 0;
  std::vector<int> pair_order;             // self pairs, most recently colliding first
  validity::QueryRecord* record = nullptr;  // see setRecord
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pending;  // this query's shape boxes
  bool fk_done = false;                    // data holds a full FK: later calls update the arm only
  void pose(const robot::RobotModel& model, const Eigen::VectorXd& q) {
    if (fk_done) {
      robot::forwardKinematicsArm(model, data, q);
    } else {
      robot::forwardKinematics(model, data, q);
      fk_done = true;
    }
  }
  robot::RobotData data;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;  // one per robot shape
  detail::ObbQueryScratch obb;
  // What the last query answering "in collision" hit (lastCollision): a robot shape and a scene
  // primitive (scene_objects.size() for the OctoMap), or two links in self collision (-1: not
  // known, a cached answer). Reset at the start of every query.
  struct LastHit {
    int shape = -1, primitive = -1;
    bool self = false;
    int link_a = -1, link_b = -1;
  } last;
};

}  // namespace

std::string CollisionOptions::validate() const {
  if (!(closed_finger_gap >= 0)) return "closed_finger_gap: expected >= 0";
  if (config_id_count > (std::uint64_t{1} << 32)) return "config_id_count: expected <= 2^32";
  if (!(padding >= 0) || !std::isfinite(padding))
    return "padding: expected a finite margin >= 0 [m], got " + std::to_string(padding);
  return {};
}

struct CollisionScene::Impl {
  std::shared_ptr<const robot::RobotModel> model;
  detail::RobotGeometry geometry;
  CollisionOptions options;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> scene_objects;
  // The scene primitives' OBBs, in scene_objects order (obb_prefilter.h).
  detail::ObbScene obb_scene;
  std::shared_ptr<const octomap::OcTree> octomap;
  std::unique_ptr<fcl::CollisionObjectd> octree_object;
  fcl::AABBd octree_aabb;

  // The robot's shapes grown by options.padding, for the scene test (self collision uses
  // geometry's own shapes).
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> scene_shapes;
  std::vector<char> shape_is_box;  // per robot shape: a box (its OBB is the shape)
  // Per robot shape: the padding a mesh's scene test adds by distance (a mesh is not grown: its
  // shape in scene_shapes is the mesh itself, and "within padding" is FCL's distance < padding).
  std::vector<double> mesh_padding;
  std::vector<char> prim_is_box;   // per scene primitive: a box
  std::vector<char> prim_moves;    // per scene primitive: moves with a tray (moves_with_tray)
  std::vector<std::string> primitive_ids;  // per scene primitive: CollisionPrimitive::id
  std::vector<Eigen::Vector3d> scene_half, self_half;  // per shape: OBB half extents, with/without
                                                       // the margin
  std::vector<int> base_shapes, arm_shapes;          // indices into geometry.shapes
  std::vector<int> tip_shapes;                       // of arm_shapes: rigid with the tip
  std::vector<char> is_tip_shape;                    // per shape
  std::vector<Eigen::Isometry3d> X_TipLink;          // per link; valid for tip-rigid links
  std::vector<Eigen::Isometry3d> X_RootShape_fixed;  // per shape; valid for base shapes
  std::vector<std::pair<int, int>> self_pairs;       // link pairs that can change with the arm
  bool static_self_collision = false;                // fixed links collide with each other
  std::vector<int> finger_of_link;                   // per link: index into fingers or -1
  std::vector<FingerLink> fingers;
  int finger_count = 0;                              // finger joints

  std::unique_ptr<std::atomic<std::uint32_t>[]>
      self_cache;  // 2 bits per config: 0 ?, 1 free, 2 hit
  mutable std::atomic<std::uint64_t> cache_hits{0}, cache_fills{0};

  Impl(std::shared_ptr<const robot::RobotModel> m, const CollisionOptions& o)
      : model(std::move(m)), geometry(*model), options(o) {}

  // Self collision of the posed robot in `data`. Cheapest first: a shape pair whose bounding
  // spheres (FCL's local AABB centre and radius) are apart cannot collide, nor one that the OBB
  // pre-test separates; only the others go to FCL's exact test, on the scratch's persistent
  // objects. Shapes are posed when a pair first needs them, and the pairs are tried most recently
  // colliding first (move to front, per scratch): a colliding configuration usually stops at the
  // first pair. The answer does not depend on the order.
  bool selfFree(const robot::RobotData& data, Scratch& s) const {
    if (static_self_collision) {
      s.last.self = true;  // fixed links in contact with each other: no pair kept
      return false;
    }
    const int n = static_cast<int>(geometry.shapes.size());
    if (s.self_objects.empty()) {
      for (const detail::RobotShape& rs : geometry.shapes)
        s.self_objects.push_back(std::make_unique<fcl::CollisionObjectd>(rs.geometry));
      s.X_shape.resize(n);
      s.centre.resize(n);
      s.posed.assign(n, 0);
      s.pair_order.resize(self_pairs.size());
      for (size_t k = 0; k < self_pairs.size(); ++k) s.pair_order[k] = static_cast<int>(k);
    }
    if (++s.pose_stamp == 0) {
      std::fill(s.posed.begin(), s.posed.end(), 0);
      s.pose_stamp = 1;
    }
    const auto pose = [&](int k) {
      if (s.posed[k] == s.pose_stamp) return;
      const detail::RobotShape& rs = geometry.shapes[k];
      s.X_shape[k] = data.X_RootLink[rs.link] * rs.X_LinkShape;
      s.centre[k] = s.X_shape[k] * rs.geometry->aabb_center;
      s.posed[k] = s.pose_stamp;
    };
    fcl::CollisionRequestd request;
    for (size_t i = 0; i < s.pair_order.size(); ++i) {
      const auto [a, b] = self_pairs[s.pair_order[i]];
      for (int sa : geometry.link_shapes[a])
        for (int sb : geometry.link_shapes[b]) {
          pose(sa);
          pose(sb);
          const double r = geometry.shapes[sa].geometry->aabb_radius +
                           geometry.shapes[sb].geometry->aabb_radius;
          if ((s.centre[sb] - s.centre[sa]).squaredNorm() > r * r) continue;
          const detail::Obb box_a = detail::Obb::at(s.X_shape[sa], self_half[sa]);
          const detail::Obb box_b = detail::Obb::at(s.X_shape[sb], self_half[sb]);
          if (detail::obbSeparated(box_a, box_b, kPrefilterMargin)) continue;
          bool hit = shape_is_box[sa] && shape_is_box[sb] &&
                     detail::obbSurelyOverlap(box_a, box_b, kPrefilterMargin);
          if (!hit) {
            fcl::CollisionObjectd& oa = *s.self_objects[sa];
            fcl::CollisionObjectd& ob = *s.self_objects[sb];
            oa.setTransform(s.X_shape[sa]);
            ob.setTransform(s.X_shape[sb]);
            fcl::CollisionResultd result;
            hit = fcl::collide(&oa, &ob, request, result) > 0;
          }
          if (hit) {
            std::rotate(s.pair_order.begin(), s.pair_order.begin() + i,
                        s.pair_order.begin() + i + 1);
            s.last.self = true;
            s.last.link_a = a;
            s.last.link_b = b;
            return false;
          }
        }
    }
    return true;
  }

  // Self collision of the posed robot in `data`, through the per-configuration cache.
  bool selfFreeCached(const robot::RobotData& data, std::uint32_t config_id, Scratch& s) const {
    if (!options.check_self_collision) return true;
    const bool cached = self_cache && config_id < options.config_id_count;
    if (cached) {
      const std::uint32_t word = self_cache[config_id / 16].load(std::memory_order_relaxed);
      const std::uint32_t bits = (word >> (2 * (config_id % 16))) & 3u;
      if (bits != 0) {
        cache_hits.fetch_add(1, std::memory_order_relaxed);
        if (bits != 1) s.last.self = true;  // which pair is not cached
        return bits == 1;
      }
    }
    const bool free = selfFree(data, s);
    if (cached) {
      self_cache[config_id / 16].fetch_or((free ? 1u : 2u) << (2 * (config_id % 16)),
                                          std::memory_order_relaxed);
      cache_fills.fetch_add(1, std::memory_order_relaxed);
    }
    return free;
  }

  // The pose of `link` given X_RootLink at the fingers' held value: finger links moved to the
  // grasp's opening width.
  Eigen::Isometry3d fingerPose(int link, const Eigen::Isometry3d& X_RootLink,
                               const validity::GraspContext& grasp) const {
    const int f = finger_of_link[link];
    if (f < 0 || grasp.opening_width < 0) return X_RootLink;
    const FingerLink& F = fingers[f];
    const double v = std::clamp((grasp.opening_width - options.closed_finger_gap) / finger_count,
                                F.lower, F.upper);
    return X_RootLink * Eigen::Translation3d((v - F.held) * F.axis);
  }

  // Whether two posed objects are in contact, or (padding > 0) closer than `padding` [m]: the
  // padded test of a mesh, exactly the contact of the mesh grown by a ball of that radius.
  static bool touches(fcl::CollisionObjectd& a, fcl::CollisionObjectd& b, double padding) {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    if (fcl::collide(&a, &b, request, result) > 0) return true;
    if (padding <= 0) return false;
    fcl::DistanceRequestd dreq;
    fcl::DistanceResultd dres;
    fcl::distance(&a, &b, dreq, dres);
    return dres.min_distance < padding;
  }

  // Poses one robot shape in the Map frame and queries the scene: the index of a primitive it
  // collides with (scene_objects.size() for the OctoMap), -1 when none. While recording, the
  // shape's box joins the query's pending boxes.
  int shapeHit(Scratch& s, int shape, const Eigen::Isometry3d& X_MapShape,
               std::intptr_t exclude_tag) const {
    fcl::CollisionObjectd& obj = *s.objects[shape];
    obj.setTransform(X_MapShape);
    const detail::Obb box = detail::Obb::at(X_MapShape, scene_half[shape]);
    if (s.record != nullptr) {
      Eigen::Vector3d lo, hi;
      box.bounds(lo, hi);
      s.pending.emplace_back(lo, hi);
    }
    bool aabb = false;
    // While recording, a hit on a tray part is kept only when the shape touches no fixed
    // primitive (nor the OctoMap): the answer is the same, and it then survives a moved tray.
    int tray_part_hit = -1;
    // FCL's exact test only for the primitives the OBB pre-test cannot separate (and whose AABBs
    // overlap, as FCL's broadphase would require).
    if (obb_scene.mayTouch(box, exclude_tag, kPrefilterMargin, s.obb)) {
      obj.computeAABB();
      aabb = true;
      for (int k : s.obb.maybe) {
        if (tray_part_hit >= 0 && prim_moves[k]) continue;
        // Two boxes overlapping by more than the margin on every axis are in contact.
        const bool hit = (shape_is_box[shape] && prim_is_box[k] &&
                          detail::obbSurelyOverlap(box, obb_scene.box(k), kPrefilterMargin)) ||
                         ((obj.getAABB().overlap(scene_objects[k]->getAABB()) ||
                           mesh_padding[shape] > 0) &&
                          touches(obj, *scene_objects[k], mesh_padding[shape]));
        if (!hit) continue;
        if (s.record == nullptr || !prim_moves[k]) return k;
        if (tray_part_hit < 0) tray_part_hit = k;
      }
    }
    if (!octree_object) return tray_part_hit;
    if (!aabb) obj.computeAABB();
    if (obj.getAABB().overlap(octree_aabb) || mesh_padding[shape] > 0) {
      if (touches(obj, *octree_object, mesh_padding[shape]))
        return static_cast<int>(scene_objects.size());
    }
    return tray_part_hit;
  }

  // The outcome of one query: a collision depends on the primitive hit alone, a free answer on
  // every shape box tested (query_record.h).
  static void begin(Scratch& s) { s.pending.clear(); }
  static bool finishAt(Scratch& s, int shape, int hit) {
    if (hit >= 0) {
      s.last.shape = shape;
      s.last.primitive = hit;
    }
    return finish(s, hit);
  }
  static bool finish(Scratch& s, int hit) {
    if (s.record != nullptr) {
      if (hit >= 0) {
        s.record->addHit(hit);
      } else {
        for (const auto& [lo, hi] : s.pending) s.record->addFree(lo, hi);
      }
    }
    return hit < 0;
  }
};

CollisionScene::CollisionScene(std::shared_ptr<const robot::RobotModel> model,
                               const Scenario& scenario, AllowedCollisions allowed,
                               const CollisionOptions& options)
    : impl_(std::make_unique<Impl>(std::move(model), options)) {
  if (const std::string e = options.validate(); !e.empty())
    throw InputError("CollisionScene: options." + e);
  Impl& I = *impl_;
  const robot::RobotModel& M = *I.model;

  // Scene primitives, indexed as collisionPrimitives lists them.
  for (const CollisionPrimitive& p : collisionPrimitives(scenario)) {
    const std::intptr_t tag =
        p.object >= 0 ? objectTag(scenario.globalObjectIndex(p.tray, p.object)) : kStaticTag;
    std::shared_ptr<fcl::CollisionGeometryd> g;
    Eigen::Vector3d half;
    if (p.kind == CollisionPrimitive::Kind::kBox) {
      g = std::make_shared<fcl::Boxd>(p.size.x(), p.size.y(), p.size.z());
      half = 0.5 * p.size;
    } else {
      g = std::make_shared<fcl::Cylinderd>(p.size.x(), p.size.z());
      half = Eigen::Vector3d(p.size.x(), p.size.x(), 0.5 * p.size.z());
    }
    auto obj = std::make_unique<fcl::CollisionObjectd>(g, p.X_MapPrimitive);
    obj->setUserData(reinterpret_cast<void*>(tag));
    obj->computeAABB();
    I.scene_objects.push_back(std::move(obj));
    I.obb_scene.add(detail::Obb::at(p.X_MapPrimitive, half), tag);
    I.prim_is_box.push_back(p.kind == CollisionPrimitive::Kind::kBox ? 1 : 0);
    I.prim_moves.push_back(p.moves_with_tray ? 1 : 0);
    I.primitive_ids.push_back(p.id);
  }
  I.obb_scene.finish();

  if (!scenario.octomap.empty()) {
    std::shared_ptr<octomap::OcTree> tree;
    try {
      tree = readOcTreeFile(scenario.octomap);
    } catch (const InputError& e) {
      throw InputError::field(scenario.source.empty() ? "<scenario>" : scenario.source, "octomap",
                              "a valid OctoMap binary (.bt) file", e.what());
    }
    I.octomap = tree;
    auto g = std::make_shared<fcl::OcTreed>(I.octomap);
    I.octree_object = std::make_unique<fcl::CollisionObjectd>(g, Eigen::Isometry3d::Identity());
    I.octree_object->setUserData(reinterpret_cast<void*>(kStaticTag));
    I.octree_object->computeAABB();
    I.octree_aabb = I.octree_object->getAABB();
  }

  // The robot's shapes for the scene test, grown by the margin.
  for (int s = 0; s < static_cast<int>(I.geometry.shapes.size()); ++s) {
    const robot::CollisionShape& shape =
        M.links()[I.geometry.shapes[s].link]
            .collision[s - I.geometry.link_shapes[I.geometry.shapes[s].link].front()];
    robot::CollisionShape grown = shape;
    const double p = options.padding;
    switch (shape.kind) {
      case robot::CollisionShape::Kind::kBox:
        grown.size += Eigen::Vector3d::Constant(2 * p);
        break;
      case robot::CollisionShape::Kind::kCylinder:
        grown.size += Eigen::Vector3d(p, p, 2 * p);
        break;
      case robot::CollisionShape::Kind::kSphere:
        grown.size += Eigen::Vector3d::Constant(p);
        break;
      case robot::CollisionShape::Kind::kMesh:  // the OBB grows; the mesh is tested by distance
        grown.size += Eigen::Vector3d::Constant(2 * p);
        break;
    }
    const bool mesh = shape.kind == robot::CollisionShape::Kind::kMesh;
    I.shape_is_box.push_back(shape.kind == robot::CollisionShape::Kind::kBox ? 1 : 0);
    I.mesh_padding.push_back(mesh ? p : 0.0);
    I.scene_half.push_back(halfExtents(grown));
    I.self_half.push_back(halfExtents(shape));
    I.scene_shapes.push_back(p > 0 && !mesh ? detail::makeGeometry(grown)
                                            : I.geometry.shapes[s].geometry);
    if (p > 0) I.scene_shapes.back()->computeLocalAABB();
  }

  // Robot shapes: fixed (base, torso, head) or moving with the arm.
  robot::RobotData data(M);
  robot::forwardKinematics(M, data, defaultConfiguration(M));
  I.X_RootShape_fixed.resize(I.geometry.shapes.size());
  for (int s = 0; s < static_cast<int>(I.geometry.shapes.size()); ++s) {
    const int link = I.geometry.shapes[s].link;
    if (M.armJointAbove(link) < 0) {
      I.base_shapes.push_back(s);
      I.X_RootShape_fixed[s] = data.X_RootLink[link] * I.geometry.shapes[s].X_LinkShape;
    } else {
      I.arm_shapes.push_back(s);
    }
  }
  // Check the links nearest the tip first: the gripper and fingers, close to the tray and the
  // neighbouring objects, collide most often, so rejected configurations are rejected early.
  std::stable_sort(I.arm_shapes.begin(), I.arm_shapes.end(), [&](int a, int b) {
    return M.armJointAbove(I.geometry.shapes[a].link) > M.armJointAbove(I.geometry.shapes[b].link);
  });
  // Shapes rigid with the tip: on links below the last arm joint (no arm joint between them and
  // the tip), posed from the tip by a fixed transform (fingers: plus their opening).
  const int last_arm = M.armDof() - 1;
  const Eigen::Isometry3d X_RootTip0 = data.X_RootLink[M.tipLink()];
  I.X_TipLink.assign(M.links().size(), Eigen::Isometry3d::Identity());
  I.is_tip_shape.assign(I.geometry.shapes.size(), 0);
  for (int s : I.arm_shapes) {
    const int link = I.geometry.shapes[s].link;
    if (M.armJointAbove(link) != last_arm) continue;
    I.tip_shapes.push_back(s);
    I.is_tip_shape[s] = 1;
    I.X_TipLink[link] = X_RootTip0.inverse() * data.X_RootLink[link];
  }
  // Fingers: the gripper's finger joints (CollisionOptions::finger_joints); each moves its child
  // link and every link fixed below it, along the joint's axis expressed in that link's frame.
  const std::vector<int> finger_joints = resolveFingerJoints(M, options.finger_joints);
  I.finger_count = static_cast<int>(finger_joints.size());
  I.finger_of_link.assign(M.links().size(), -1);
  for (int j : finger_joints) {
    const robot::Joint& J = M.joints()[j];
    for (int l = 0; l < static_cast<int>(M.links().size()); ++l) {
      if (rigidAnchor(M, l) != J.child_link) continue;
      FingerLink f;
      f.link = l;
      f.axis = data.X_RootLink[l].linear().transpose() * data.X_RootLink[J.child_link].linear() *
               J.axis;
      f.lower = J.lower;
      f.upper = J.upper;
      f.held = M.heldJointValues()[j];
      I.finger_of_link[l] = static_cast<int>(I.fingers.size());
      I.fingers.push_back(f);
    }
  }
  // Self-collision pairs.
  const int n = static_cast<int>(M.links().size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (I.geometry.link_shapes[a].empty() || I.geometry.link_shapes[b].empty()) continue;
      if (allowed.allowed(M.links()[a].name, M.links()[b].name)) continue;
      const int ja = M.armJointAbove(a), jb = M.armJointAbove(b);
      if (ja < 0 && jb < 0) {
        // Rigidly attached to each other whatever q: check once.
        if (detail::linksCollide(I.geometry, a, data.X_RootLink[a], b, data.X_RootLink[b]))
          I.static_self_collision = true;
        continue;
      }
      I.self_pairs.emplace_back(a, b);
    }
  if (options.check_self_collision && options.config_id_count > 0) {
    const std::uint64_t words = (options.config_id_count + 15) / 16;
    I.self_cache.reset(new std::atomic<std::uint32_t>[words]());
  }
}

CollisionScene::~CollisionScene() = default;

std::unique_ptr<validity::CheckerScratch> CollisionScene::makeScratch() const {
  return std::make_unique<Scratch>(*impl_->model, impl_->scene_shapes);
}

const CollisionOptions& CollisionScene::options() const { return impl_->options; }

bool CollisionScene::isBaseCollisionFree(const Eigen::Isometry3d& X_MapBase,
                                         validity::CheckerScratch& scratch) const {
  const Impl& I = *impl_;
  auto& s = static_cast<Scratch&>(scratch);
  s.last = {};
  Impl::begin(s);
  for (int shape : I.base_shapes)
    if (const int hit = I.shapeHit(s, shape, X_MapBase * I.X_RootShape_fixed[shape], -1); hit >= 0)
      return Impl::finishAt(s, shape, hit);
  return Impl::finish(s, -1);
}

void CollisionScene::setRecord(validity::CheckerScratch& scratch,
                               validity::QueryRecord* record) const {
  static_cast<Scratch&>(scratch).record = record;
}

bool CollisionScene::isSelfCollisionFree(const Eigen::VectorXd& q, std::uint32_t config_id,
                                         validity::CheckerScratch& scratch) const {
  auto& s = static_cast<Scratch&>(scratch);
  s.last = {};
  s.pose(*impl_->model, q);
  return impl_->selfFreeCached(s.data, config_id, s);
}

bool CollisionScene::isArmCollisionFree(const Eigen::Isometry3d& X_MapBase,
                                        const Eigen::VectorXd& q, std::uint32_t config_id,
                                        const validity::GraspContext& grasp,
                                        validity::CheckerScratch& scratch) const {
  const Impl& I = *impl_;
  auto& s = static_cast<Scratch&>(scratch);
  s.last = {};
  s.pose(*I.model, q);
  if (!grasp.self_checked && !I.selfFreeCached(s.data, config_id, s)) return false;
  const std::intptr_t exclude = grasp.target_object >= 0 ? objectTag(grasp.target_object) : -1;
  Impl::begin(s);
  for (int shape : I.arm_shapes) {
    if (grasp.tip_checked && I.is_tip_shape[shape]) continue;
    const detail::RobotShape& rs = I.geometry.shapes[shape];
    const Eigen::Isometry3d X_RootLink = I.fingerPose(rs.link, s.data.X_RootLink[rs.link], grasp);
    if (const int hit = I.shapeHit(s, shape, X_MapBase * X_RootLink * rs.X_LinkShape, exclude);
        hit >= 0)
      return Impl::finishAt(s, shape, hit);
  }
  return Impl::finish(s, -1);
}

bool CollisionScene::isTipCollisionFree(const Eigen::Isometry3d& X_MapBase,
                                        const Eigen::Isometry3d& X_BaseTip,
                                        const validity::GraspContext& grasp,
                                        validity::CheckerScratch& scratch) const {
  const Impl& I = *impl_;
  auto& s = static_cast<Scratch&>(scratch);
  const std::intptr_t exclude = grasp.target_object >= 0 ? objectTag(grasp.target_object) : -1;
  s.last = {};
  Impl::begin(s);
  for (int shape : I.tip_shapes) {
    const detail::RobotShape& rs = I.geometry.shapes[shape];
    const Eigen::Isometry3d X_BaseLink = I.fingerPose(rs.link, X_BaseTip * I.X_TipLink[rs.link], grasp);
    if (const int hit = I.shapeHit(s, shape, X_MapBase * X_BaseLink * rs.X_LinkShape, exclude);
        hit >= 0)
      return Impl::finishAt(s, shape, hit);
  }
  return Impl::finish(s, -1);
}

std::optional<validity::CollisionContact> CollisionScene::lastCollision(
    const validity::CheckerScratch& scratch) const {
  const Impl& I = *impl_;
  const Scratch::LastHit& last = static_cast<const Scratch&>(scratch).last;
  const auto linkName = [&](int link) {
    return link >= 0 ? I.model->links()[link].name : std::string();
  };
  validity::CollisionContact c;
  if (last.self) {
    c.self = true;
    c.link = linkName(last.link_a);
    c.other = linkName(last.link_b);
    return c;
  }
  if (last.shape < 0) return std::nullopt;
  c.link = linkName(I.geometry.shapes[last.shape].link);
  c.other = last.primitive < static_cast<int>(I.primitive_ids.size())
                ? I.primitive_ids[last.primitive]
                : std::string("octomap");
  return c;
}

int CollisionScene::primitiveCount() const {
  return static_cast<int>(impl_->scene_objects.size()) + (impl_->octree_object ? 1 : 0);
}
std::uint64_t CollisionScene::selfCacheHits() const { return impl_->cache_hits.load(); }
std::uint64_t CollisionScene::selfCacheFills() const { return impl_->cache_fills.load(); }

std::shared_ptr<const robot::RobotModel> loadScenarioRobot(const Scenario& scenario) {
  return loadRobot(scenario.robot, scenario.source);
}

std::shared_ptr<const CollisionScene> makeCollisionScene(
    std::shared_ptr<const robot::RobotModel> model, const Scenario& scenario,
    std::uint64_t config_id_count, double padding) {
  if (padding < 0) padding = scenario.robot.padding;
  AllowedCollisions allowed;
  if (!scenario.robot.allowed_collisions.empty())
    allowed = AllowedCollisions::load(scenario.robot.allowed_collisions, *model);
  if (!scenario.robot.srdf.empty()) {
    // The SRDF's pairs join the YAML list's (a pair in both keeps the YAML's reason).
    const AllowedCollisions from_srdf = loadSrdfAllowedCollisions(scenario.robot.srdf, *model);
    for (const AllowedCollisionPair& p : from_srdf.pairs)
      if (!allowed.allowed(p.a, p.b)) allowed.pairs.push_back(p);
    std::sort(allowed.pairs.begin(), allowed.pairs.end(), [](const auto& x, const auto& y) {
      return std::tie(x.a, x.b) < std::tie(y.a, y.b);
    });
  }
  CollisionOptions options;
  options.config_id_count = config_id_count;
  options.padding = padding;
  options.finger_joints = scenario.robot.gripper.finger_joints;
  options.closed_finger_gap = scenario.robot.gripper.closed_gap;
  return std::make_shared<CollisionScene>(std::move(model), scenario, std::move(allowed), options);
}

}  // namespace baseplan::scene

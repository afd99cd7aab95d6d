#pragma once
// The robot's kinematic tree and collision primitives, loaded from a URDF, with the arm chain.
//
// Immutable, shared as std::shared_ptr<const RobotModel>; per-thread scratch lives in RobotData
// (robot_data.h). Frames: every link pose is expressed in the frame of the root link (default
// base_link: x forward, y left, z up; the floor about 5 mm below). Units m, rad.
//
// The *arm chain* is the sequence of movable joints from root_link to tip_link (default
// base_link → gripper_link: Fetch's 7 arm joints; torso_lift_joint is on that path but is held at
// the fixed value given in the options, as the paper keeps the torso fixed). Every other movable
// joint (head, fingers, wheels) is held at its fixed value (default 0, or the value in
// RobotModelOptions::fixed_joint_values).
//
// The root link may be the URDF's root or any link joined to it by fixed joints only (e.g.
// base_link under a base_footprint root); links above it then have constant poses in its frame.
// The defaults of RobotModelOptions are Fetch's; for another robot set root, tip and the held
// joints (scene/robot_description.h reads them from a robot's robot.yaml).

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "baseplan/robot/collision_mesh.h"

namespace baseplan::robot {

class ArmChain;

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;  ///< index into RobotModel::links()
  int child_link = -1;
  Eigen::Isometry3d X_ParentJoint = Eigen::Isometry3d::Identity();  ///< the URDF <origin>
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                  ///< unit, in the joint frame
  double lower = 0.0;     ///< [rad] or [m]; -pi for continuous joints
  double upper = 0.0;     ///< [rad] or [m]; +pi for continuous joints
  double velocity = 0.0;  ///< [rad/s] or [m/s]
  bool movable() const { return type != JointType::kFixed; }
};

/// A collision primitive or mesh attached to a link.
struct CollisionShape {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  /// kBox: full edge lengths (x, y, z); kCylinder: (radius, radius, length), axis along the shape's
  /// z; kSphere: (radius, radius, radius); kMesh: twice the largest |coordinate| of its vertices
  /// per axis (the box centred on the shape frame's origin that holds the mesh). [m]
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_LinkShape = Eigen::Isometry3d::Identity();
  /// kMesh: the triangles, scaled, in the shape frame (robot/collision_mesh.h); null otherwise.
  std::shared_ptr<const CollisionMesh> mesh;
};

struct Link {
  std::string name;
  int parent_joint = -1;  ///< index into RobotModel::joints(); -1 for the root
  std::vector<CollisionShape> collision;
};

struct RobotModelOptions {
  /// The base frame of the arm; "" = the URDF's root link.
  std::string root_link = "base_link";
  std::string tip_link = "gripper_link";
  /// Values of movable joints that are not arm joints (e.g. torso height [m], finger opening [m]).
  /// Joints not listed are held at 0 (clamped into their limits).
  std::map<std::string, double> fixed_joint_values = {{"torso_lift_joint", 0.0}};
  /// Movable joints on the root→tip path that are NOT arm joints but held fixed.
  /// Each must be a movable joint on the root→tip path.
  std::vector<std::string> fixed_chain_joints = {"torso_lift_joint"};
  /// The arm joints in order, root first. Empty: every movable joint on the root→tip path that is
  /// not in fixed_chain_joints. When given, it must be exactly that list (so the order and the
  /// split between arm and held joints are stated, not guessed); a difference is an InputError
  /// naming the joint.
  std::vector<std::string> arm_joints;
  /// Links whose URDF <collision> elements are not used (no collision shape at all), e.g. a
  /// conservative envelope drawn around a hand (TIAGo's hand_safety_box covers the space between
  /// the fingers and 7 cm beyond the grasping frame, so no grasp inside a tray would pass). Each
  /// must be a link of the URDF. Does not enter hash(): the kinematics, and so a reachability
  /// database, do not depend on it.
  std::vector<std::string> ignored_collision_links;

  /// Empty when valid.
  std::string validate() const;
};

class RobotModel {
 public:
  /// Loads a URDF file. Throws InputError naming the file, the field (root_link, tip_link,
  /// fixed_chain_joints, fixed_joint_values, arm_joints) and what is wrong: missing or unreadable
  /// file, malformed XML, no such root or tip link, a root below a movable joint, tip not below
  /// root, a held chain joint not on the root→tip path, a fixed value outside limits.
  static std::shared_ptr<const RobotModel> fromUrdfFile(const std::string& path,
                                                        const RobotModelOptions& options = {});
  /// Same from URDF text; `source` names it in error messages, and its folder is the URDF's folder
  /// for relative mesh paths (robot/collision_mesh.h).
  static std::shared_ptr<const RobotModel> fromUrdfString(const std::string& xml,
                                                          const RobotModelOptions& options = {},
                                                          const std::string& source = "<urdf>");

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  /// Link/joint index by name, -1 when absent.
  int linkIndex(const std::string& name) const;
  int jointIndex(const std::string& name) const;
  int rootLink() const { return root_link_; }
  int tipLink() const { return tip_link_; }

  /// The arm joints (movable joints root→tip that are not held fixed), root first.
  const std::vector<int>& armJoints() const { return arm_joints_; }
  int armDof() const { return static_cast<int>(arm_joints_.size()); }
  std::vector<std::string> armJointNames() const;
  /// Arm joint limits (continuous joints: [-pi, pi]).
  Eigen::VectorXd armLower() const;
  Eigen::VectorXd armUpper() const;
  bool armJointIsContinuous(int arm_index) const;

  /// The value every non-arm movable joint is held at, indexed by joint (0 for fixed joints).
  const std::vector<double>& heldJointValues() const { return held_values_; }
  /// Links in an order where each link's parent comes first (root first).
  const std::vector<int>& linkOrder() const { return link_order_; }
  /// The arm joint nearest above `link` (its parent joint if that is an arm joint, else the first
  /// arm joint met walking up towards the root), as an index into armJoints() (0 … armDof() - 1);
  /// -1 when the link does not move with the arm (base, torso, head). armDof() - 1: the link is
  /// rigid with the tip (e.g. Fetch's wrist_roll_link, gripper_link and fingers).
  int armJointAbove(int link) const { return arm_joint_above_[link]; }

  /// Pose of the URDF's root link in the root frame (identity when root_link is the URDF's root).
  const Eigen::Isometry3d& X_RootUrdfRoot() const { return X_root_urdf_root_; }
  /// The root→tip path's joints (fixed, held and arm), root first.
  const std::vector<int>& chainPath() const { return chain_path_; }

  /// 64-bit FNV-1a hash of the URDF text, the root/tip names and the held joint values; the
  /// reachability database records it to refuse being used with another robot.
  std::uint64_t hash() const { return hash_; }
  /// 64-bit FNV-1a hash of the URDF text alone.
  std::uint64_t urdfHash() const { return urdf_hash_; }
  const RobotModelOptions& options() const { return options_; }

  /// The arm chain flattened into joints with fixed offsets (robot/arm_chain.h): the one form of the
  /// root→tip kinematics that FK (kinematics.h), the database build and every IK evaluate.
  const ArmChain& armChain() const { return *chain_; }

 private:
  RobotModel() = default;

  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  int root_link_ = -1;
  int tip_link_ = -1;
  std::vector<int> arm_joints_;
  std::vector<int> chain_path_;
  Eigen::Isometry3d X_root_urdf_root_ = Eigen::Isometry3d::Identity();
  std::vector<double> held_values_;
  std::vector<int> link_order_;
  std::vector<int> arm_joint_above_;
  std::uint64_t hash_ = 0;
  std::uint64_t urdf_hash_ = 0;
  RobotModelOptions options_;
  std::shared_ptr<const ArmChain> chain_;
};

}  // namespace baseplan::robot

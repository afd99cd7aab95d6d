#include "baseplan/robot/robot_model.h"

#include "baseplan/robot/arm_chain.h"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <console_bridge/console.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>

#include "baseplan/common/error.h"
#include "baseplan/common/format.h"
#include "baseplan/common/input_file.h"
#include "baseplan/common/xml_nesting.h"

namespace baseplan::robot {
namespace {

std::uint64_t fnv1a(const std::string& text, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// urdfdom reports a part it could not parse (a collision element with a bad number, a joint
// without a parent…) through console_bridge and then goes on without that part. Its errors are
// collected here while it parses, and make the URDF bad input instead of silently incomplete;
// warnings go to stderr as before.
class UrdfdomMessages : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (errors.size() < 3) errors.push_back(text);
    } else if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      std::cerr << "urdfdom: " << text << "\n";
    }
  }
  std::vector<std::string> errors;
};

constexpr std::size_t kMaxLinks = 10000;
constexpr double kMaxUrdfLength = 1000.0;  // [m]: offsets, sizes, prismatic travel

// A pose of the URDF with finite numbers and an offset of at most kMaxUrdfLength.
void checkPose(const urdf::Pose& p, const std::string& source, const std::string& field) {
  const double v[] = {p.position.x, p.position.y, p.position.z, p.rotation.x,
                      p.rotation.y, p.rotation.z, p.rotation.w};
  for (double x : v)
    if (!std::isfinite(x))
      throw InputError::field(source, field, "finite numbers", "a NaN or infinite value");
  for (int i = 0; i < 3; ++i)
    if (std::abs(v[i]) > kMaxUrdfLength)
      throw InputError::field(source, field, "an offset of at most 1000 m", "a larger one");
  if (std::abs(p.rotation.x) + std::abs(p.rotation.y) + std::abs(p.rotation.z) +
          std::abs(p.rotation.w) < 1e-12)
    throw InputError::field(source, field, "a rotation", "a zero quaternion");
}

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

}  // namespace

std::string RobotModelOptions::validate() const {
  if (tip_link.empty()) return "tip_link: expected a link name, got an empty string";
  for (const auto& [name, value] : fixed_joint_values)
    if (!std::isfinite(value)) return "fixed_joint_values[" + name + "]: expected a finite number";
  return {};
}

std::shared_ptr<const RobotModel> RobotModel::fromUrdfFile(const std::string& path,
                                                           const RobotModelOptions& options) {
  return fromUrdfString(readRegularFile(path, "URDF file", kMaxTextFileBytes), options, path);
}

std::shared_ptr<const RobotModel> RobotModel::fromUrdfString(const std::string& xml,
                                                             const RobotModelOptions& options,
                                                             const std::string& source) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError(source + ": robot options: " + why);
  if (xml.find("<robot") == std::string::npos)
    throw InputError(source + ": expected URDF XML with a <robot> element, got none");
  // Nesting bounded and NUL-padded for TinyXML (xml_nesting.h).
  const std::string tinyxml_text = tinyXmlInput(xml, source);
  // urdfdom prints its own diagnostics on failure and returns null.
  urdf::ModelInterfaceSharedPtr urdf;
  UrdfdomMessages messages;
  {
    static std::mutex handler_mutex;  // console_bridge's handler is process-wide
    const std::lock_guard<std::mutex> lock(handler_mutex);
    console_bridge::useOutputHandler(&messages);
    try {
      urdf = urdf::parseURDF(tinyxml_text);
    } catch (const std::exception& e) {
      console_bridge::restorePreviousOutputHandler();
      throw InputError(source + ": malformed URDF: " + e.what());
    }
    console_bridge::restorePreviousOutputHandler();
  }
  if (!messages.errors.empty()) {
    std::string why;
    for (const std::string& m : messages.errors) why += (why.empty() ? "" : "; ") + m;
    throw InputError(source + ": malformed URDF: " + why);
  }
  if (!urdf) throw InputError(source + ": malformed URDF (urdfdom could not parse it)");

  std::shared_ptr<RobotModel> model(new RobotModel());
  model->name_ = urdf->getName();
  model->options_ = options;

  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) throw InputError(source + ": the URDF has no root link");
  if (urdf->links_.size() > kMaxLinks)
    throw InputError::field(source, "links", "at most " + std::to_string(kMaxLinks) + " links",
                            std::to_string(urdf->links_.size()));

  // Depth-first walk from the root: parents always precede children.
  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit =
      [&](const urdf::LinkConstSharedPtr& ulink, int parent_joint) {
        const int link_index = static_cast<int>(model->links_.size());
        Link link;
        link.name = ulink->name;
        link.parent_joint = parent_joint;
        // Parts of the URDF this model does not use are still checked: a NaN anywhere is bad input.
        if (ulink->inertial) {
          const auto& in = *ulink->inertial;
          checkPose(in.origin, source, "link '" + ulink->name + "' inertial origin");
          for (double v : {in.mass, in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz})
            if (!std::isfinite(v))
              throw InputError::field(source, "link '" + ulink->name + "' inertial",
                                      "finite numbers", "a NaN or infinite value");
        }
        for (const auto& vis : ulink->visual_array)
          if (vis) checkPose(vis->origin, source, "link '" + ulink->name + "' visual origin");
        const bool ignored = std::find(options.ignored_collision_links.begin(),
                                       options.ignored_collision_links.end(),
                                       ulink->name) != options.ignored_collision_links.end();
        for (const auto& col : ulink->collision_array) {
          if (!col || !col->geometry) continue;
          if (ignored) {
            checkPose(col->origin, source, "link '" + ulink->name + "' collision origin");
            continue;
          }
          CollisionShape shape;
          checkPose(col->origin, source, "link '" + ulink->name + "' collision origin");
          shape.X_LinkShape = toIsometry(col->origin);
          switch (col->geometry->type) {
            case urdf::Geometry::BOX: {
              const auto& b = static_cast<const urdf::Box&>(*col->geometry);
              shape.kind = CollisionShape::Kind::kBox;
              shape.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
              break;
            }
            case urdf::Geometry::CYLINDER: {
              const auto& c = static_cast<const urdf::Cylinder&>(*col->geometry);
              shape.kind = CollisionShape::Kind::kCylinder;
              shape.size = Eigen::Vector3d(c.radius, c.radius, c.length);
              break;
            }
            case urdf::Geometry::SPHERE: {
              const auto& s = static_cast<const urdf::Sphere&>(*col->geometry);
              shape.kind = CollisionShape::Kind::kSphere;
              shape.size = Eigen::Vector3d::Constant(s.radius);
              break;
            }
            case urdf::Geometry::MESH: {
              const auto& m = static_cast<const urdf::Mesh&>(*col->geometry);
              shape.kind = CollisionShape::Kind::kMesh;
              shape.mesh = loadCollisionMesh(
                  m.filename, Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z),
                  std::filesystem::path(source).parent_path().string(), source,
                  "link '" + ulink->name + "' collision mesh");
              Eigen::Vector3d half = Eigen::Vector3d::Zero();
              for (const Eigen::Vector3d& v : shape.mesh->vertices)
                half = half.cwiseMax(v.cwiseAbs());
              // A flat mesh (a plane) still gets a box of some thickness for the pre-tests.
              shape.size = (2 * half).cwiseMax(Eigen::Vector3d::Constant(1e-9));
              break;
            }
            default:
              throw InputError::field(source, "link '" + ulink->name + "' collision geometry",
                                      "box, cylinder, sphere or mesh", "another kind");
          }
          if (!(shape.size.array() > 0).all() || !(shape.size.array() <= kMaxUrdfLength).all())
            throw InputError::field(source, "link '" + ulink->name + "' collision size",
                                    "positive dimensions of at most 1000 m",
                                    "a zero, negative, too large or NaN size");
          link.collision.push_back(shape);
        }
        model->links_.push_back(link);
        model->link_order_.push_back(link_index);
        for (const auto& child : ulink->child_links) {
          const urdf::JointConstSharedPtr& uj = child->parent_joint;
          Joint joint;
          joint.name = uj->name;
          joint.parent_link = link_index;
          checkPose(uj->parent_to_joint_origin_transform, source,
                    "joint '" + uj->name + "' origin");
          joint.X_ParentJoint = toIsometry(uj->parent_to_joint_origin_transform);
          joint.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
          if (!joint.axis.allFinite())
            throw InputError::field(source, "joint '" + uj->name + "' axis", "finite numbers",
                                    "a NaN or infinite value");
          switch (uj->type) {
            case urdf::Joint::FIXED:
              joint.type = JointType::kFixed;
              break;
            case urdf::Joint::REVOLUTE:
              joint.type = JointType::kRevolute;
              break;
            case urdf::Joint::CONTINUOUS:
              joint.type = JointType::kContinuous;
              break;
            case urdf::Joint::PRISMATIC:
              joint.type = JointType::kPrismatic;
              break;
            default:
              throw InputError::field(source, "joint '" + uj->name + "' type",
                                      "fixed, revolute, continuous or prismatic",
                                      "a floating or planar joint");
          }
          if (joint.movable()) {
            if (joint.axis.norm() < 1e-9)
              throw InputError::field(source, "joint '" + uj->name + "' axis", "a non-zero vector",
                                      "0 0 0");
            joint.axis.normalize();
          }
          if (joint.type == JointType::kContinuous) {
            joint.lower = -M_PI;
            joint.upper = M_PI;
          } else if (uj->limits) {
            joint.lower = uj->limits->lower;
            joint.upper = uj->limits->upper;
          }
          if (uj->limits) joint.velocity = uj->limits->velocity;
          if ((joint.type == JointType::kRevolute || joint.type == JointType::kPrismatic) &&
              !(joint.lower <= joint.upper && std::abs(joint.lower) <= kMaxUrdfLength &&
                std::abs(joint.upper) <= kMaxUrdfLength))
            throw InputError::field(source, "joint '" + uj->name + "' limits",
                                    "finite lower <= upper (at most 1000 in size)",
                                    significant(joint.lower) + " / " + significant(joint.upper));
          const int joint_index = static_cast<int>(model->joints_.size());
          model->joints_.push_back(joint);
          const int child_index = static_cast<int>(model->links_.size());
          model->joints_[joint_index].child_link = child_index;
          visit(child, joint_index);
        }
      };
  visit(root, -1);

  const std::string root_name = options.root_link.empty() ? root->name : options.root_link;
  model->root_link_ = model->linkIndex(root_name);
  if (model->root_link_ < 0)
    throw InputError::field(source, "root_link", "a link of the URDF", "'" + root_name + "'");
  model->tip_link_ = model->linkIndex(options.tip_link);
  if (model->tip_link_ < 0)
    throw InputError::field(source, "tip_link", "a link of the URDF", "'" + options.tip_link + "'");
  // The root must be rigidly attached to the URDF's root: its pose there is then a constant.
  {
    Eigen::Isometry3d X_UrdfRootRoot = Eigen::Isometry3d::Identity();
    for (int link = model->root_link_; model->links_[link].parent_joint >= 0;) {
      const Joint& joint = model->joints_[model->links_[link].parent_joint];
      if (joint.movable())
        throw InputError::field(source, "root_link",
                                "a link joined to the URDF's root '" + root->name +
                                    "' by fixed joints only",
                                "'" + root_name + "', below the movable joint '" + joint.name + "'");
      X_UrdfRootRoot = joint.X_ParentJoint * X_UrdfRootRoot;
      link = joint.parent_link;
    }
    model->X_root_urdf_root_ = X_UrdfRootRoot.inverse();
  }

  // Held values for every movable joint, and the arm joints on the root→tip path.
  model->held_values_.assign(model->joints_.size(), 0.0);
  for (const auto& [name, value] : options.fixed_joint_values) {
    const int j = model->jointIndex(name);
    if (j < 0 || !model->joints_[j].movable())
      throw InputError::field(source, "fixed_joint_values[" + name + "]",
                              "a movable joint of the URDF",
                              j < 0 ? "no joint '" + name + "'" : "the fixed joint '" + name + "'");
    const Joint& joint = model->joints_[j];
    if (joint.type != JointType::kContinuous && (value < joint.lower || value > joint.upper))
      throw InputError::field(
          source, "fixed_joint_values[" + name + "]",
          "a value in [" + significant(joint.lower) + ", " + significant(joint.upper) + "]",
          significant(value));
    model->held_values_[j] = value;
  }
  for (size_t j = 0; j < model->joints_.size(); ++j) {
    const Joint& joint = model->joints_[j];
    if (joint.movable() && !options.fixed_joint_values.count(joint.name))
      model->held_values_[j] = std::clamp(0.0, joint.lower, joint.upper);
  }

  std::vector<int> path;
  for (int link = model->tip_link_; link != model->root_link_;) {
    const int j = model->links_[link].parent_joint;
    if (j < 0)
      throw InputError::field(source, "tip_link", "a link below root_link '" + root_name + "'",
                              "'" + options.tip_link + "'");
    path.push_back(j);
    link = model->joints_[j].parent_link;
  }
  std::reverse(path.begin(), path.end());
  model->chain_path_ = path;
  auto onPath = [&](const std::string& name) {
    for (int j : path)
      if (model->joints_[j].name == name && model->joints_[j].movable()) return true;
    return false;
  };
  for (const std::string& name : options.ignored_collision_links)
    if (model->linkIndex(name) < 0)
      throw InputError::field(source, "ignored_collision_links", "links of the URDF",
                              "'" + name + "' (no such link)");
  for (const std::string& name : options.fixed_chain_joints)
    if (!onPath(name))
      throw InputError::field(
          source, "fixed_chain_joints",
          "movable joints on the path from '" + root_name + "' to '" + options.tip_link + "'",
          "'" + name + "'" + (model->jointIndex(name) < 0 ? " (no such joint)" : ""));
  for (int j : path) {
    const Joint& joint = model->joints_[j];
    const bool held =
        std::find(options.fixed_chain_joints.begin(), options.fixed_chain_joints.end(),
                  joint.name) != options.fixed_chain_joints.end();
    if (joint.movable() && !held) model->arm_joints_.push_back(j);
  }
  if (!options.arm_joints.empty()) {
    const std::vector<std::string> names = model->armJointNames();
    for (size_t i = 0; i < std::max(names.size(), options.arm_joints.size()); ++i) {
      const std::string want = i < options.arm_joints.size() ? options.arm_joints[i] : "";
      const std::string have = i < names.size() ? names[i] : "";
      if (want == have) continue;
      std::string all;
      for (const std::string& n : names) all += (all.empty() ? "" : ", ") + n;
      throw InputError::field(source, "arm_joints[" + std::to_string(i) + "]",
                              "the movable joints from '" + root_name + "' to '" +
                                  options.tip_link + "' that are not held, in order (" + all + ")",
                              want.empty() ? "the list ends" : "'" + want + "'");
    }
  }
  if (model->arm_joints_.empty())
    throw InputError(source + ": no movable arm joint between '" + root_name + "' and '" +
                     options.tip_link + "'");

  // For each link, the arm joint nearest above it: its parent joint when that is an arm joint,
  // else its parent link's (parents come first in link_order_).
  model->arm_joint_above_.assign(model->links_.size(), -1);
  for (int link : model->link_order_) {
    const int j = model->links_[link].parent_joint;
    if (j < 0) continue;
    const auto it = std::find(model->arm_joints_.begin(), model->arm_joints_.end(), j);
    model->arm_joint_above_[link] = it != model->arm_joints_.end()
                                        ? static_cast<int>(it - model->arm_joints_.begin())
                                        : model->arm_joint_above_[model->joints_[j].parent_link];
  }

  std::uint64_t h = fnv1a(xml);
  model->urdf_hash_ = h;
  h = fnv1a(root_name + "\n" + options.tip_link, h);
  for (size_t j = 0; j < model->joints_.size(); ++j)
    if (model->joints_[j].movable()) {
      std::uint64_t bits;
      std::memcpy(&bits, &model->held_values_[j], sizeof bits);
      h = fnv1a(std::to_string(bits), h);
    }
  model->hash_ = h;
  model->chain_ = std::make_shared<const ArmChain>(*model);
  return model;
}

int RobotModel::linkIndex(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

int RobotModel::jointIndex(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> RobotModel::armJointNames() const {
  std::vector<std::string> names;
  for (int j : arm_joints_) names.push_back(joints_[j].name);
  return names;
}

Eigen::VectorXd RobotModel::armLower() const {
  Eigen::VectorXd v(armDof());
  for (int i = 0; i < armDof(); ++i) v[i] = joints_[arm_joints_[i]].lower;
  return v;
}

Eigen::VectorXd RobotModel::armUpper() const {
  Eigen::VectorXd v(armDof());
  for (int i = 0; i < armDof(); ++i) v[i] = joints_[arm_joints_[i]].upper;
  return v;
}

bool RobotModel::armJointIsContinuous(int arm_index) const {
  return joints_[arm_joints_[arm_index]].type == JointType::kContinuous;
}

}  // namespace baseplan::robot

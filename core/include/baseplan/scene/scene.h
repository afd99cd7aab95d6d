#pragma once
// The environment of a scenario as plain structs in the Map frame (x forward, y left, z up; the
// floor at z = 0): trays with box objects, tables, shelves, box and cylinder obstacles and an
// optional OctoMap, plus the robot settings and the planning inputs (start, goal, target trays,
// sigma, task). Loaded from YAML by loadScenario (scenario_loader.h); collision geometry by
// CollisionScene (collision_scene.h). Units m, rad.
//
// Tray frame ("Tray"): origin at the centre of the floor's top surface, x along the tray's length
// (size.x, default the 0.4 m side), y along its width (size.y, 0.3 m), z up. The floor occupies
// z in [-floor_thickness, 0]; the four walls stand on the floor's rim, wall_thickness thick, their
// tops at z = size.z - floor_thickness (size.z is the outer height, default 0.1 m). Object frame
// ("Object"): the centre of the object box, axes along its edges. Approach: the robot works at a
// tray with base yaw approach_yaw (Map frame). Default (NaN): it stands on the tray's -y side
// facing along the tray's +y axis, i.e. approach_yaw = yaw(X_MapTray) + pi/2, so the tray's long
// side faces the robot.

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "baseplan/grasp/cuboid_grasps.h"
#include "baseplan/grasp/gripper.h"
#include "baseplan/scene/planning_task.h"

namespace baseplan::scene {

/// A solid box: X_MapBox at its centre, full edge lengths `size` [m].
struct BoxShape {
  std::string id;
  Eigen::Isometry3d X_MapBox = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

/// A solid cylinder: X_MapCylinder at its centre, axis along its z [m].
struct CylinderShape {
  std::string id;
  Eigen::Isometry3d X_MapCylinder = Eigen::Isometry3d::Identity();
  double radius = 0.0;
  double length = 0.0;
};

/// A box-shaped part lying in a tray.
struct TrayObject {
  std::string id;
  Eigen::Isometry3d X_TrayObject = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< full edge lengths [m]
  /// false: a grasp target without collision geometry — a group of grasps on a randomly filled bin,
  /// whose parts' shapes are unknown (perception/random_bin_targets.h); size is then the group's
  /// extent, used only for drawing.
  bool solid = true;
};

struct Tray {
  std::string id;
  Eigen::Isometry3d X_MapTray = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size{0.4, 0.3, 0.1};  ///< outer length (x), width (y), height (z) [m]
  double wall_thickness = 0.01;         ///< [m]
  double floor_thickness = 0.01;        ///< [m]
  std::vector<TrayObject> objects;
  /// Ids of the objects that must be graspable from the tray's region; empty: all objects.
  std::vector<std::string> target_objects;
  /// Map yaw of the base when working at this tray [rad]; NaN: the default (see above).
  double approach_yaw = std::numeric_limits<double>::quiet_NaN();
  int tag_id = -1;  ///< AprilTag (tag36h11) id on the tray, -1 when none
  Eigen::Isometry3d X_TagTray = Eigen::Isometry3d::Identity();
  double tag_size = 0.08;  ///< edge of the tag's black square [m]

  /// Floor and four walls as boxes in the Tray frame (ids "<tray>/floor",
  /// "<tray>/wall_{-x,+x,-y,+y}").
  std::vector<BoxShape> partsInTrayFrame() const;
  /// Half length and half width of the inside, between the walls [m] (Tray frame, centred).
  Eigen::Vector2d innerHalfExtents() const {
    return 0.5 * size.head<2>() - Eigen::Vector2d::Constant(wall_thickness);
  }
  /// Height of the walls' top above the inner floor (z = 0 of the Tray frame) [m].
  double rimHeight() const { return size.z() - floor_thickness; }
  /// Centre of the tray's body, the box its floor and walls fill, in the Map frame [m].
  Eigen::Vector3d bodyCentreInMap() const {
    return X_MapTray * Eigen::Vector3d(0, 0, 0.5 * size.z() - floor_thickness);
  }
  /// The base yaw to use at this tray (approach_yaw or the default).
  double baseYaw() const;
  /// Indices into `objects` of the target objects (all when target_objects is empty).
  std::vector<int> targetIndices() const;
  int objectIndex(const std::string& object_id) const;  ///< -1 when absent
};

/// A table: X_MapTable at the centre of the top surface (its z is the table height), a top slab of
/// `thickness` below that surface and four square legs of side `leg` at the corners down to the
/// floor.
struct Table {
  std::string id;
  Eigen::Isometry3d X_MapTable = Eigen::Isometry3d::Identity();
  Eigen::Vector2d size{1.0, 0.6};       ///< top length (x), width (y) [m]
  double thickness = 0.03;              ///< [m]
  double leg = 0.05;                    ///< [m]; 0: a solid block down to the floor
  std::vector<BoxShape> parts() const;  ///< Map frame
};

/// A shelf: X_MapShelf at the centre of its footprint on the floor, open towards its -x side; two
/// side panels (+-y), a back panel (+x), a top and horizontal boards whose top surfaces are at the
/// given heights above the floor.
struct Shelf {
  std::string id;
  Eigen::Isometry3d X_MapShelf = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size{0.4, 0.8, 1.5};  ///< depth (x), width (y), height (z) [m]
  double thickness = 0.02;              ///< panel thickness [m]
  std::vector<double> board_heights;    ///< [m], each in (0, size.z)
  std::vector<BoxShape> parts() const;  ///< Map frame
};

/// The mobile base as the floor map sees it when it routes the base between stops
/// (pipeline/scenario_floor.h; YAML robot.footprint). The region computation checks the whole robot
/// against the scene in 3D; this is only what keeps routes clear. Default: Fetch's.
struct BaseFootprint {
  /// Radius of the base around base_link's vertical axis: floor obstacles are grown by it [m].
  double radius = 0.30;
  /// Top of the base above the floor: the base fits under a table top or tray higher than this
  /// (kick space), where only the upper body meets it [m]. Fetch's base: 0.36 m tall.
  double base_top = 0.38;
  /// Radius of what stands above the base (Fetch: the torso column ahead of the base centre):
  /// a table top or tray over the base is grown by it instead of `radius` [m].
  double upper_body_radius = 0.10;
  /// Height of the robot: boxes, cylinders and OctoMap voxels below it block the floor (Fetch,
  /// torso down: 1.10 m) [m].
  double height = 1.10;

  /// "" when every field is a finite number within [0, 10] m (radius and height > 0), else what is
  /// wrong ("<field>: expected ..., got ...").
  std::string validate() const;
};

/// The robot of the scenario: which URDF, which chain of it is the arm, which joints are held at
/// which values, and which link pairs skip the self-collision check. Defaults come from the
/// robot's description file (scene/robot_description.h: robot.yaml beside the URDF, or
/// robot.description); the scenario's own keys override them.
struct RobotSettings {
  std::string urdf;                ///< absolute path
  std::string description;         ///< absolute path of the robot.yaml read for defaults, or ""
  std::string allowed_collisions;  ///< absolute path of the allowed-collision list, may be empty
  /// Absolute path of an SRDF whose <disable_collisions> pairs are allowed too (scene/srdf.h),
  /// may be empty (YAML robot.srdf). With allowed_collisions also given, both lists apply.
  std::string srdf;
  std::string root_link;           ///< base frame of the arm ("" = the URDF's root link)
  std::string tip_link;            ///< the tool frame's link (required)
  std::vector<std::string> arm_joints;  ///< in order; empty = the movable root→tip joints not held
  /// Joints on the root→tip path held at a value [rad or m] (a torso), not arm joints.
  std::map<std::string, double> held_joints;
  /// Other movable joints at a value [rad or m] (head, fingers); unlisted ones at 0 (clamped).
  std::map<std::string, double> joint_values;
  /// Links whose collision geometry is not used (YAML robot.ignored_collision_links;
  /// RobotModelOptions::ignored_collision_links), e.g. a hand's conservative safety envelope.
  std::vector<std::string> ignored_collision_links;
  /// The held joint that `torso_height` sets (Fetch: torso_lift_joint), "" when the robot has none.
  std::string torso_joint;
  /// Value of torso_joint [m]; must match the database's. YAML robot.torso_height, a shorthand for
  /// held_joints: {<torso_joint>: h}.
  double torso_height = 0.0;
  /// Height of base_link above the floor [m] (YAML robot.base_height). Default: Fetch's, the wheel
  /// axle 0.055325 m above base_link minus the wheel radius 0.0603 m
  /// (../shared/reference/fetch_kinematics.md): base_link stands 4.975 mm above the floor.
  double base_height = kFetchBaseHeight;
  /// Collision margin between the robot and the scene [m] (YAML robot.padding; see
  /// CollisionOptions::padding). Default 5 mm; 0 reproduces the checks without a margin.
  double padding = kDefaultPadding;
  /// The gripper: finger joints, opening range, the tool frame's approach and closing axes (YAML
  /// robot.gripper; grasp/gripper.h). Default: Fetch's.
  grasp::Gripper gripper;
  /// The file whose robot.gripper block last set `gripper` (a robot.yaml or the scenario), "" when
  /// none did: errors about the finger joints name it.
  std::string gripper_source;
  /// The base on the floor, for routing (YAML robot.footprint; keys merged one by one). Default:
  /// Fetch's.
  BaseFootprint footprint;

  static constexpr double kFetchBaseHeight = 0.0603 - 0.055325;
  static constexpr double kDefaultPadding = 0.005;
};

struct Scenario {
  std::string name;
  std::string source;  ///< the YAML file it was loaded from ("" when built in code)
  /// What messages name it by: `source`, or "scenario" when built in code.
  std::string sourceName() const { return source.empty() ? std::string("scenario") : source; }
  RobotSettings robot;
  std::vector<Tray> trays;
  std::vector<Table> tables;
  std::vector<Shelf> shelves;
  std::vector<BoxShape> boxes;
  std::vector<CylinderShape> cylinders;
  std::string octomap;  ///< absolute path of an OctoMap .bt file, "" when none
  bool has_start = false, has_goal = false;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< (x, y, yaw) in Map [m, rad]
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  std::vector<std::string> target_trays;  ///< trays the task picks from (empty: all)
  double sigma = 0.1;                     ///< base positioning uncertainty for the planner [m]
  PlanningTask task;                      ///< how the plan is chosen (planning_task.h)
  grasp::CuboidGraspOptions grasps;       ///< model-based grasps for the box objects

  int trayIndex(const std::string& id) const;  ///< -1 when absent
  /// Objects over all trays, numbered tray by tray in order: the "global object index" used by the
  /// collision checker to exclude a grasp's target.
  int objectCount() const;
  int globalObjectIndex(int tray, int object) const;
  /// Indices of target_trays (all trays when empty).
  std::vector<int> targetTrayIndices() const;
  /// Empty when consistent (unique ids, positive sizes, targets exist, objects inside their
  /// tray...).
  std::string validate() const;
};

/// How deep the bodies of two trays (the box each one's floor and walls fill: x in ±L/2, y in ±W/2,
/// z in [-floor_thickness, height - floor_thickness] of its frame) interpenetrate [m]: the smallest
/// overlap of their projections over the 15 separating axes of two boxes. 0 or negative when they
/// are apart or only touch (then minus the widest gap found).
double trayPenetration(const Tray& a, const Tray& b);

/// Model-based grasps (grasp::cuboidGrasps with scenario.grasps) of every object of the scenario,
/// indexed by Scenario::globalObjectIndex. The opening range is the tighter of scenario.grasps'
/// and the robot's gripper's (robot.gripper.min_opening/max_opening): an object whose widths all
/// fall outside it has no grasp.
std::vector<grasp::GraspSet> modelBasedGrasps(const Scenario& scenario);

}  // namespace baseplan::scene

// Bindings of core/robot, core/reach and core/ik.

#include "bindings.h"

#include <memory>

#include "baseplan/robot/arm_chain.h"
#include "baseplan/ik/ceres_refine.h"
#include "baseplan/ik/ik_solver.h"
#include "baseplan/ik/filtered_ik.h"
#include "baseplan/ik/kdl_ik_solver.h"
#include "baseplan/ik/prefiltered_ik.h"
#include "baseplan/ik/db_ik_query.h"
#include "baseplan/reach/joint_grid.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/reach/voxel_grid.h"
#include "baseplan/robot/kinematics.h"
#include "baseplan/robot/robot_model.h"

namespace baseplan::python {

namespace {

using robot::RobotModel;
using ModelPtr = std::shared_ptr<RobotModel>;
using reach::ReachabilityDb;
using DbPtr = std::shared_ptr<ReachabilityDb>;

ModelPtr mutableModel(std::shared_ptr<const RobotModel> p) {
  return std::const_pointer_cast<RobotModel>(std::move(p));
}

void checkQ(const RobotModel& model, const Eigen::VectorXd& q) {
  if (q.size() != model.armDof())
    throw InputError::field("<python>", "q", std::to_string(model.armDof()) + " arm joint values",
                            std::to_string(q.size()));
}

// Candidates of an IkSolver as a list of (q, id) pairs, at most max_candidates (0: all).
std::vector<std::pair<Eigen::VectorXd, std::uint32_t>> candidates(const ik::IkSolver& solver,
                                                                  const Eigen::Isometry3d& X,
                                                                  std::size_t max_candidates) {
  std::vector<std::pair<Eigen::VectorXd, std::uint32_t>> out;
  solver.forEachCandidate(X, [&](const Eigen::VectorXd& q, std::uint32_t id) {
    out.emplace_back(q, id);
    return max_candidates > 0 && out.size() >= max_candidates;
  });
  return out;
}

void bindRobotModule(py::module_& m) {
  py::enum_<robot::JointType>(m, "JointType", "URDF joint types.")
      .value("FIXED", robot::JointType::kFixed)
      .value("REVOLUTE", robot::JointType::kRevolute)
      .value("CONTINUOUS", robot::JointType::kContinuous)
      .value("PRISMATIC", robot::JointType::kPrismatic);

  py::class_<robot::Joint>(m, "Joint", "A joint of the kinematic tree (read-only view).")
      .def_readonly("name", &robot::Joint::name, "name")
      .def_readonly("type", &robot::Joint::type, "joint type")
      .def_readonly("parent_link", &robot::Joint::parent_link, "index into RobotModel.links")
      .def_readonly("child_link", &robot::Joint::child_link, "index into RobotModel.links")
      .def_readonly("X_ParentJoint", &robot::Joint::X_ParentJoint, "the URDF <origin>, 4x4 [m]")
      .def_readonly("axis", &robot::Joint::axis, "unit axis in the joint frame")
      .def_readonly("lower", &robot::Joint::lower, "[rad] or [m]")
      .def_readonly("upper", &robot::Joint::upper, "[rad] or [m]")
      .def_readonly("velocity", &robot::Joint::velocity, "[rad/s] or [m/s]")
      .def_property_readonly("movable", &robot::Joint::movable, "not a fixed joint");

  py::class_<robot::CollisionShape> shape(m, "CollisionShape",
                                          "A collision primitive attached to a link.");
  py::enum_<robot::CollisionShape::Kind>(shape, "Kind", "Kind of collision primitive.")
      .value("BOX", robot::CollisionShape::Kind::kBox)
      .value("CYLINDER", robot::CollisionShape::Kind::kCylinder)
      .value("SPHERE", robot::CollisionShape::Kind::kSphere)
      .value("MESH", robot::CollisionShape::Kind::kMesh);
  shape.def_readonly("kind", &robot::CollisionShape::kind, "primitive kind")
      .def_readonly("size", &robot::CollisionShape::size,
                    "box: edge lengths; cylinder: (r, r, length); sphere: (r, r, r) [m]")
      .def_readonly("X_LinkShape", &robot::CollisionShape::X_LinkShape, "4x4 in the link frame");

  py::class_<robot::Link>(m, "Link", "A link of the kinematic tree (read-only view).")
      .def_readonly("name", &robot::Link::name, "name")
      .def_readonly("parent_joint", &robot::Link::parent_joint, "-1 for the root")
      .def_readonly("collision", &robot::Link::collision, "collision primitives");

  py::class_<robot::RobotModelOptions>(m, "RobotModelOptions",
                                       "Root/tip links and the values of held joints.")
      .def(py::init<>())
      .def_readwrite("root_link", &robot::RobotModelOptions::root_link, "root link (index or name)")
      .def_readwrite("tip_link", &robot::RobotModelOptions::tip_link, "tip link (index or name)")
      .def_readwrite("fixed_joint_values", &robot::RobotModelOptions::fixed_joint_values,
                     "dict joint name -> held value [rad or m] (default torso_lift_joint: 0)")
      .def_readwrite("fixed_chain_joints", &robot::RobotModelOptions::fixed_chain_joints,
                     "joints on the root->tip path held fixed (default torso_lift_joint)")
      .def_readwrite("arm_joints", &robot::RobotModelOptions::arm_joints,
                     "arm joints in order ([] = the movable root->tip joints not held)")
      .def("validate", &robot::RobotModelOptions::validate, "Empty string when valid.");

  py::class_<RobotModel, ModelPtr>(
      m, "RobotModel",
      "Kinematic tree and collision primitives from a URDF, with the arm chain root->tip. "
      "Immutable. Poses in the root frame (base_link). Units m, rad.")
      .def_static(
          "from_urdf_file",
          [](const std::string& path, const robot::RobotModelOptions& o) {
            return mutableModel(RobotModel::fromUrdfFile(path, o));
          },
          py::arg("path"), py::arg("options") = robot::RobotModelOptions{},
          "Loads a URDF file. Raises InputError naming the file and the problem.")
      .def_static(
          "from_urdf_string",
          [](const std::string& xml, const robot::RobotModelOptions& o, const std::string& src) {
            return mutableModel(RobotModel::fromUrdfString(xml, o, src));
          },
          py::arg("xml"), py::arg("options") = robot::RobotModelOptions{},
          py::arg("source") = "<urdf>", "Loads URDF text; `source` names it in errors.")
      .def_static(
          "from_torso",
          [](const std::string& path, double torso) {
            robot::RobotModelOptions o;
            o.fixed_joint_values["torso_lift_joint"] = torso;
            return mutableModel(RobotModel::fromUrdfFile(path, o));
          },
          py::arg("path"), py::arg("torso_height") = 0.0,
          "Loads a URDF with torso_lift_joint held at torso_height [m] (as the C++ apps' --torso).")
      .def_property_readonly("name", &RobotModel::name, "name")
      .def_property_readonly("links", &RobotModel::links, "links of the tree")
      .def_property_readonly("joints", &RobotModel::joints, "joints of the tree")
      .def("link_index", &RobotModel::linkIndex, py::arg("name"), "-1 when absent")
      .def("joint_index", &RobotModel::jointIndex, py::arg("name"), "-1 when absent")
      .def_property_readonly("root_link", &RobotModel::rootLink, "root link (index or name)")
      .def_property_readonly("tip_link", &RobotModel::tipLink, "tip link (index or name)")
      .def_property_readonly("arm_joints", &RobotModel::armJoints,
                             "indices into joints of the arm joints, root first")
      .def_property_readonly("arm_dof", &RobotModel::armDof, "number of arm joints")
      .def_property_readonly("arm_joint_names", &RobotModel::armJointNames,
                             "arm joint names, root first")
      .def_property_readonly("arm_lower", &RobotModel::armLower, "arm joint lower limits [rad]")
      .def_property_readonly("arm_upper", &RobotModel::armUpper, "arm joint upper limits [rad]")
      .def("arm_joint_is_continuous", &RobotModel::armJointIsContinuous, py::arg("arm_index"),
           "Whether arm joint arm_index (0 = first arm joint) is continuous (limits [-pi, pi]).")
      .def_property_readonly("held_joint_values", &RobotModel::heldJointValues,
                             "held value per joint index (0 for fixed joints)")
      .def_property_readonly("hash", &RobotModel::hash,
                             "64-bit FNV-1a of URDF text, root/tip and held values")
      .def_property_readonly("options", &RobotModel::options, "the options used");

  py::class_<robot::RobotData>(m, "RobotData", "Scratch and results of forward_kinematics.")
      .def(py::init<const RobotModel&>(), py::arg("model"))
      .def_readonly("X_RootLink", &robot::RobotData::X_RootLink,
                    "list of 4x4 link poses in the root frame, indexed like RobotModel.links")
      .def_readonly("X_RootJoint", &robot::RobotData::X_RootJoint,
                    "list of 4x4 joint frame poses (after the motion), indexed like joints");

  m.def(
      "forward_kinematics",
      [](const RobotModel& model, const Eigen::VectorXd& q) {
        checkQ(model, q);
        robot::RobotData data(model);
        robot::forwardKinematics(model, data, q);
        return data;
      },
      py::arg("model"), py::arg("q"),
      "Poses of every link for arm values q (size arm_dof, [rad]); returns RobotData.");
  m.def(
      "tip_pose",
      [](const RobotModel& model, const Eigen::VectorXd& q) {
        checkQ(model, q);
        return robot::tipPose(model, q);
      },
      py::arg("model"), py::arg("q"),
      "4x4 pose of the tip link (gripper_link) in the root frame (base_link) for arm values q.");
  m.def(
      "tip_jacobian",
      [](const RobotModel& model, const Eigen::VectorXd& q) {
        checkQ(model, q);
        return Eigen::MatrixXd(robot::tipJacobian(model, q));
      },
      py::arg("model"), py::arg("q"),
      "6 x arm_dof geometric Jacobian of the tip in the root frame: rows 0-2 linear velocity of "
      "the tip origin [m/rad], rows 3-5 angular velocity.");
}

void bindReach(py::module_& m) {
  py::class_<reach::JointGrid>(m, "JointGrid",
                               "Uniform grid over the arm joints; a configuration is an index in "
                               "mixed radix over the sample counts (first joint most significant).")
      .def(py::init<>())
      .def_static("for_model", &reach::JointGrid::forModel, py::arg("model"), py::arg("step"),
                  "The grid for the model's arm at the requested step [rad].")
      .def_readwrite("first", &reach::JointGrid::first, "value of sample 0 per joint [rad]")
      .def_readwrite("step", &reach::JointGrid::step, "spacing per joint [rad]")
      .def_readwrite("count", &reach::JointGrid::count, "samples per joint")
      .def_property_readonly("dof", &reach::JointGrid::dof, "number of arm joints")
      .def("size", &reach::JointGrid::size, "number of configurations")
      .def("value", &reach::JointGrid::value, py::arg("joint"), py::arg("sample"),
           "Value [rad] of sample `sample` of arm joint `joint`.")
      .def(
          "decode",
          [](const reach::JointGrid& g, std::uint64_t index) {
            if (index >= g.size())
              throw InputError::field("<python>", "index", "< " + std::to_string(g.size()),
                                      std::to_string(index));
            return g.decode(static_cast<reach::ConfigIndex>(index));
          },
          py::arg("index"), "Joint values [rad] of configuration `index`.")
      .def("samples", &reach::JointGrid::samples, py::arg("index"),
           "Per-joint sample numbers of configuration `index`.")
      .def("encode", &reach::JointGrid::encode, py::arg("samples"),
           "Configuration index of per-joint sample numbers (mixed radix).");

  py::class_<reach::VoxelGrid>(m, "VoxelGrid",
                               "6D voxels over tip poses (x, y, z, roll, pitch, yaw) in base_link.")
      .def(py::init<>())
      .def(py::init([](double xyz, double rpy) {
             reach::VoxelGrid v;
             v.xyz_resolution = xyz;
             v.rpy_resolution = rpy;
             return v;
           }),
           py::arg("xyz_resolution"), py::arg("rpy_resolution"))
      .def_readwrite("xyz_resolution", &reach::VoxelGrid::xyz_resolution, "[m]")
      .def_readwrite("rpy_resolution", &reach::VoxelGrid::rpy_resolution, "[rad]")
      .def_readwrite("binning_rpy", &reach::VoxelGrid::binning_rpy,
                     "rotation (roll, pitch, yaw) [rad] of the binning frame in the tip frame")
      .def(
          "binning_pose",
          [](const reach::VoxelGrid& v, const Eigen::Isometry3d& X) {
            return v.binningPose(X).asArray();
          },
          py::arg("X_RootTip"),
          "(x, y, z [m], roll, pitch, yaw [rad]) of the binning frame of a 4x4 tip pose.")
      .def("validate", &reach::VoxelGrid::validate, "Empty string when valid, else what is wrong.")
      .def(
          "coords_of",
          [](const reach::VoxelGrid& v, const Eigen::Isometry3d& X) { return v.coordsOf(X).c; },
          py::arg("X_RootTip"), "Six voxel numbers (x, y, z, roll, pitch, yaw) of a 4x4 pose.")
      .def("key_of",
           py::overload_cast<const Eigen::Isometry3d&>(&reach::VoxelGrid::keyOf, py::const_),
           py::arg("X_RootTip"), "Packed 64-bit voxel key of a 4x4 pose.")
      .def(
          "lower_corner",
          [](const reach::VoxelGrid& v, const std::array<int, 6>& c) {
            return v.lowerCorner(reach::VoxelCoords{c});
          },
          py::arg("coords"), "Lower corner (x, y, z [m], roll, pitch, yaw [rad]) of a voxel.")
      .def(
          "upper_corner",
          [](const reach::VoxelGrid& v, const std::array<int, 6>& c) {
            return v.upperCorner(reach::VoxelCoords{c});
          },
          py::arg("coords"), "Upper corner (x, y, z [m], roll, pitch, yaw [rad]) of a voxel.")
      .def_static(
          "pack", [](const std::array<int, 6>& c) { return reach::VoxelGrid::pack({c}); },
          py::arg("coords"), "Packed 64-bit key of six voxel numbers.")
      .def_static(
          "unpack", [](reach::VoxelKey k) { return reach::VoxelGrid::unpack(k).c; }, py::arg("key"),
          "Six voxel numbers of a packed key.");

  py::class_<reach::DbBuildOptions>(m, "DbBuildOptions", "Options of ReachabilityDb.build.")
      .def(py::init<>())
      .def(py::init([](double step, double xyz, double rpy, int threads) {
             reach::DbBuildOptions o;
             o.joint_step = step;
             o.voxels.xyz_resolution = xyz;
             o.voxels.rpy_resolution = rpy;
             o.threads = threads;
             return o;
           }),
           py::arg("joint_step"), py::arg("xyz_resolution") = 0.1, py::arg("rpy_resolution") = 0.26,
           py::arg("threads") = 0)
      .def_readwrite("joint_step", &reach::DbBuildOptions::joint_step, "[rad] (paper: 0.35)")
      .def_readwrite("voxels", &reach::DbBuildOptions::voxels, "non-empty voxels / voxel grid")
      .def_readwrite("threads", &reach::DbBuildOptions::threads, "0: all hardware threads")
      .def("validate", &reach::DbBuildOptions::validate,
           "Empty string when valid, else what is wrong.");

  py::class_<reach::DbBuildSummary>(m, "DbBuildSummary",
                                    "What ReachabilityDb.build did: poses, voxels, wall time [s].")
      .def(py::init<>())
      .def_readonly("poses", &reach::DbBuildSummary::poses, "configurations sampled")
      .def_readonly("voxels", &reach::DbBuildSummary::voxels, "non-empty voxels / voxel grid")
      .def_readonly("seconds", &reach::DbBuildSummary::seconds, "wall time [s]");

  py::class_<ReachabilityDb, DbPtr>(
      m, "ReachabilityDb",
      "The paper's reachability database: every joint-grid configuration binned by the 6D voxel of "
      "its tip pose in base_link. Immutable; queries are thread-safe.")
      .def_static(
          "build",
          [](ModelPtr model, const reach::DbBuildOptions& o) {
            reach::DbBuildSummary s;
            auto db = std::const_pointer_cast<ReachabilityDb>(ReachabilityDb::build(model, o, &s));
            return std::make_pair(db, s);
          },
          py::arg("model"), py::arg("options"), py::call_guard<py::gil_scoped_release>(),
          "Samples the model's arm joint grid and bins the tip poses. Returns (db, summary).")
      .def("save", &ReachabilityDb::save, py::arg("path"), py::call_guard<py::gil_scoped_release>(),
           "Writes the file atomically (temporary + rename). Raises InputError on I/O failure.")
      .def_static(
          "load",
          [](const std::string& path, ModelPtr model) {
            return std::const_pointer_cast<ReachabilityDb>(ReachabilityDb::load(path, model));
          },
          py::arg("path"), py::arg("model"),
          "Maps a database file built for `model`. Raises InputError on a missing, truncated, "
          "corrupt file or one built for another robot.")
      .def_property_readonly("model", &ReachabilityDb::modelPtr, "the robot model")
      .def_property_readonly("joint_grid", &ReachabilityDb::jointGrid, "the joint grid")
      .def_property_readonly("voxel_grid", &ReachabilityDb::voxelGrid, "the 6D voxel grid")
      .def_property_readonly("pose_count", &ReachabilityDb::poseCount, "configurations stored")
      .def_property_readonly("voxel_count", &ReachabilityDb::voxelCount, "non-empty voxels")
      .def_property_readonly("file_bytes", &ReachabilityDb::fileBytes, "bytes of the saved file")
      .def(
          "query",
          [](const ReachabilityDb& db, const Eigen::Isometry3d& X) {
            const auto s = db.query(X);
            py::array_t<std::uint32_t> a(static_cast<py::ssize_t>(s.size));
            if (s.size) std::copy(s.begin(), s.end(), a.mutable_data());
            return a;
          },
          py::arg("X_RootTip"),
          "The paper's IK query: uint32 array of the configuration indices in the voxel of the 4x4 "
          "tip pose (base_link), in database order.")
      .def(
          "voxel",
          [](const ReachabilityDb& db, reach::VoxelKey key) {
            const auto s = db.voxel(key);
            return std::vector<std::uint32_t>(s.begin(), s.end());
          },
          py::arg("key"), "Configuration indices of one voxel key.")
      .def("query_neighbourhood", &ReachabilityDb::queryNeighbourhood, py::arg("X_RootTip"),
           "Configuration indices of the voxel and its 3^6 - 1 neighbours.")
      .def("configuration", &ReachabilityDb::configuration, py::arg("index"),
           "Joint values [rad] of configuration `index`.")
      .def(
          "configurations",
          [](const ReachabilityDb& db, const std::vector<std::uint32_t>& idx) {
            const int dof = db.jointGrid().dof();
            Eigen::MatrixXd Q(static_cast<Eigen::Index>(idx.size()), dof);
            for (std::size_t i = 0; i < idx.size(); ++i)
              Q.row(static_cast<Eigen::Index>(i)) = db.configuration(idx[i]).transpose();
            return Q;
          },
          py::arg("indices"), "(N, dof) array of the joint values of N configuration indices.")
      .def_property_readonly("max_horizontal_reach", &ReachabilityDb::maxHorizontalReach, "[m]")
      .def_property_readonly("min_z", &ReachabilityDb::minZ, "[m]")
      .def_property_readonly("max_z", &ReachabilityDb::maxZ, "[m]")
      .def("voxel_keys", &ReachabilityDb::voxelKeys, "Sorted keys of the non-empty voxels.");
}

void bindIk(py::module_& m, py::module_& robot_module) {
  py::class_<ik::IkSolver, std::shared_ptr<ik::IkSolver>>(
      m, "IkSolver", "Candidate arm configurations for a tip pose (base_link).")
      .def(
          "candidates",
          [](const ik::IkSolver& s, const Eigen::Isometry3d& X, std::size_t max) {
            return candidates(s, X, max);
          },
          py::arg("X_RootTip"), py::arg("max_candidates") = 0,
          py::call_guard<py::gil_scoped_release>(),
          "List of (q, id) candidates for a 4x4 tip pose; id is the database index or "
          "NO_CONFIG_ID. max_candidates 0: all.")
      .def("may_have_candidates", &ik::IkSolver::mayHaveCandidates, py::arg("X_RootTip"),
           "Cheap necessary condition for any candidate (e.g. the voxel is non-empty).")
      .def_property_readonly("name", &ik::IkSolver::name, "name");
  m.attr("NO_CONFIG_ID") = ik::kNoConfigId;

  py::class_<ik::DbIkQuery, ik::IkSolver, std::shared_ptr<ik::DbIkQuery>>(
      m, "DbIkQuery", "The paper's IK query: the configurations in the pose's database voxel.")
      .def(py::init([](DbPtr db, bool nb) { return std::make_shared<ik::DbIkQuery>(db, nb); }),
           py::arg("db"), py::arg("neighbourhood") = false);

  py::class_<ik::FilteredIk, ik::IkSolver, std::shared_ptr<ik::FilteredIk>>(
      m, "FilteredIk",
      "Candidates of `inner` whose tip pose lies within position_tolerance [m] and "
      "rotation_tolerance [rad] of the target (with DbIkQuery(db, True): a voxel-free query).")
      .def(py::init([](std::shared_ptr<ik::IkSolver> inner, ModelPtr model, double p, double r) {
             return std::make_shared<ik::FilteredIk>(inner, model, p, r);
           }),
           py::arg("inner"), py::arg("model"), py::arg("position_tolerance"),
           py::arg("rotation_tolerance"));
  py::class_<ik::PrefilteredIk, ik::IkSolver, std::shared_ptr<ik::PrefilteredIk>>(
      m, "PrefilteredIk", "Candidates of `solver` where `prefilter` may have candidates.")
      .def(py::init([](std::shared_ptr<ik::IkSolver> s, std::shared_ptr<ik::IkSolver> f) {
             return std::make_shared<ik::PrefilteredIk>(s, f);
           }),
           py::arg("solver"), py::arg("prefilter"));

  py::class_<ik::KdlIkOptions>(m, "KdlIkOptions", "Options of the KDL LMA baseline solver.")
      .def(py::init<>())
      .def_readwrite("max_solutions", &ik::KdlIkOptions::max_solutions,
                     "distinct solutions at most")
      .def_readwrite("max_attempts", &ik::KdlIkOptions::max_attempts,
                     "LMA solves per query at most")
      .def_readwrite("max_iterations", &ik::KdlIkOptions::max_iterations, "iteration cap")
      .def_readwrite("orientation_weight", &ik::KdlIkOptions::orientation_weight, "[m/rad]")
      .def_readwrite("position_tolerance", &ik::KdlIkOptions::position_tolerance, "[m]")
      .def_readwrite("orientation_tolerance", &ik::KdlIkOptions::orientation_tolerance, "[rad]")
      .def_readwrite("distinct_tolerance", &ik::KdlIkOptions::distinct_tolerance, "[rad]")
      .def_readwrite("seed", &ik::KdlIkOptions::seed, "random seed (same seed, same result)")
      .def("validate", &ik::KdlIkOptions::validate, "Empty string when valid, else what is wrong.");

  py::class_<ik::KdlIkSolver, ik::IkSolver, std::shared_ptr<ik::KdlIkSolver>>(
      m, "KdlIkSolver", "KDL ChainIkSolverPos_LMA with seeded random restarts (the baseline).")
      .def(py::init([](ModelPtr model, const ik::KdlIkOptions& o) {
             return std::make_shared<ik::KdlIkSolver>(model, o);
           }),
           py::arg("model"), py::arg("options") = ik::KdlIkOptions{})
      .def("solve", &ik::KdlIkSolver::solve, py::arg("X_RootTip"),
           py::call_guard<py::gil_scoped_release>(),
           "Distinct solutions (arm values [rad]) for a 4x4 tip pose in base_link.")
      .def("kdl_tip_pose", &ik::KdlIkSolver::kdlTipPose, py::arg("q"),
           "Tip pose (4x4, base_link) computed by KDL's FK on this solver's chain.")
      .def_property_readonly("options", &ik::KdlIkSolver::options, "the options used");

  py::class_<robot::ArmChain>(robot_module, "ArmChain", "The arm as a serial chain with fixed offsets.")
      .def(py::init<const RobotModel&>(), py::arg("model"))
      .def_property_readonly("dof", &robot::ArmChain::dof, "number of arm joints")
      .def(
          "tip_pose", [](const robot::ArmChain& c, const Eigen::VectorXd& q) { return c.tipPose(q); },
          py::arg("q"), "4x4 tip pose in base_link for arm values q [rad].")
      .def(
          "tip_pose_and_jacobian",
          [](const robot::ArmChain& c, const Eigen::VectorXd& q) {
            Eigen::Isometry3d X;
            Eigen::Matrix<double, 6, Eigen::Dynamic> J;
            c.tipPoseAndJacobian(q, X, J);
            return std::make_pair(X, Eigen::MatrixXd(J));
          },
          py::arg("q"), "(4x4 tip pose, 6 x dof Jacobian) as robot.tip_jacobian.");

  py::class_<ik::RefineOptions>(m, "RefineOptions", "Options of refine_ik (Ceres LM).")
      .def(py::init<>())
      .def_readwrite("orientation_weight", &ik::RefineOptions::orientation_weight, "[m/rad]")
      .def_readwrite("position_tolerance", &ik::RefineOptions::position_tolerance, "[m]")
      .def_readwrite("orientation_tolerance", &ik::RefineOptions::orientation_tolerance, "[rad]")
      .def_readwrite("max_iterations", &ik::RefineOptions::max_iterations, "iteration cap")
      .def_readwrite("limit_retry", &ik::RefineOptions::limit_retry,
                     "retry without bounds + limit penalty")
      .def_readwrite("limit_penalty_weight", &ik::RefineOptions::limit_penalty_weight, "[m/rad]")
      .def("validate", &ik::RefineOptions::validate,
           "Empty string when valid, else what is wrong.");

  py::enum_<ik::RefineStatus>(m, "RefineStatus")
      .value("CONVERGED", ik::RefineStatus::kConverged)
      .value("NOT_CONVERGED", ik::RefineStatus::kNotConverged)
      .value("INVALID_INPUT", ik::RefineStatus::kInvalidInput);

  py::class_<ik::RefineResult>(
      m, "RefineResult", "Result of refine_ik: status, final q [rad], errors [m, rad], iterations.")
      .def_readonly("status", &ik::RefineResult::status, "status enum")
      .def_readonly("q", &ik::RefineResult::q, "final arm values [rad], within limits")
      .def_readonly("position_error", &ik::RefineResult::position_error, "[m]")
      .def_readonly("orientation_error", &ik::RefineResult::orientation_error, "[rad]")
      .def_readonly("iterations", &ik::RefineResult::iterations, "LM iterations run")
      .def_readonly("solves", &ik::RefineResult::solves, "Ceres solves run")
      .def_readonly("message", &ik::RefineResult::message, "why (empty when OK)")
      .def_property_readonly("converged", &ik::RefineResult::converged,
                             "both errors within tolerance")
      .def_property_readonly(
          "status_name", [](const ik::RefineResult& r) { return ik::toString(r.status); },
          "the C++ apps' status string");

  m.def(
      "refine_ik",
      [](const RobotModel& model, const Eigen::Isometry3d& X, const Eigen::VectorXd& q,
         const ik::RefineOptions& o) { return ik::refineIk(model, X, q, o); },
      py::arg("model"), py::arg("X_RootTarget"), py::arg("q_seed"),
      py::arg("options") = ik::RefineOptions{}, py::call_guard<py::gil_scoped_release>(),
      "Refines seed arm values [rad] so that the tip reaches the 4x4 target in base_link (Ceres "
      "LM, joint limits respected).");
}

}  // namespace

void bindRobot(py::module_& robot, py::module_& reach, py::module_& ik) {
  bindRobotModule(robot);
  bindReach(reach);
  bindIk(ik, robot);
}

}  // namespace baseplan::python

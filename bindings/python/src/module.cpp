// The _baseplan extension: the InputError exception, the pose helpers of baseplan/common/pose.h,
// and one submodule per C++ module (robot, reach, ik, scene, grasp, region, plan, perception).

#include "bindings.h"

#include <array>

#include "baseplan/common/pose.h"

namespace baseplan::python {

py::array_t<std::uint8_t> maskImage(const grid::BaseGrid& grid, const grid::RegionMask& mask) {
  if (mask.size() != grid.size())
    throw InputError::field("<python>", "mask",
                            std::to_string(grid.size()) + " cells (grid " +
                                std::to_string(grid.ny) + " x " + std::to_string(grid.nx) + ")",
                            std::to_string(mask.size()));
  py::array_t<std::uint8_t> a({grid.ny, grid.nx});
  if (!mask.cells.empty()) std::copy(mask.cells.begin(), mask.cells.end(), a.mutable_data());
  return a;
}

}  // namespace baseplan::python

namespace bp = baseplan;
using namespace baseplan::python;

PYBIND11_MODULE(_baseplan, m) {
  m.doc() =
      "baseplan: plans the sequence of base positions of a mobile manipulator picking from many "
      "trays. Units SI (m, rad, s); frames REP 103 (x forward, y left, z up); a pose X_AB (frame B "
      "in frame A) is a 4x4 float64 array.";
  m.attr("__version__") = BASEPLAN_VERSION;

  // Bad input at an API or file boundary: the message names the source, field, expected and got.
  py::register_exception<bp::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("InputError").attr("__doc__") =
      "Bad input at an API or file boundary (baseplan::InputError). The message names the file or "
      "argument, the field, the value expected and the value found. Subclass of ValueError.";

  m.def(
      "rotation_from_rpy",
      [](double roll, double pitch, double yaw) { return bp::rotationFromRpy(roll, pitch, yaw); },
      py::arg("roll"), py::arg("pitch"), py::arg("yaw"),
      "3x3 rotation R = Rz(yaw) Ry(pitch) Rx(roll) (URDF fixed-axis convention); angles [rad].");
  m.def(
      "rpy_from_rotation", [](const Eigen::Matrix3d& R) { return bp::rpyFromRotation(R); },
      py::arg("R"),
      "(roll, pitch, yaw) [rad] of a 3x3 rotation; pitch in [-pi/2, pi/2], roll and yaw in "
      "[-pi, pi]; roll = 0 at pitch = +-pi/2.");
  m.def(
      "to_isometry",
      [](const std::array<double, 6>& p) { return bp::toIsometry(bp::Pose6::fromArray(p)); },
      py::arg("pose"),
      "4x4 pose from (x, y, z [m], roll, pitch, yaw [rad]), R = Rz(yaw) Ry(pitch) Rx(roll).");
  m.def(
      "from_isometry", [](const Eigen::Isometry3d& X) { return bp::fromIsometry(X).asArray(); },
      py::arg("X"),
      "(x, y, z [m], roll, pitch, yaw [rad]) of a 4x4 pose (inverse of to_isometry).");
  m.def("planar_pose", &bp::planarPose, py::arg("x"), py::arg("y"), py::arg("yaw"),
        "4x4 pose on the floor: position (x, y, 0) [m], rotation yaw [rad] about z.");
  m.def("wrap_angle", &bp::wrapAngle, py::arg("angle"), "Angle wrapped to [-pi, pi) [rad].");
  m.def("rotation_distance", &bp::rotationDistance, py::arg("A"), py::arg("B"),
        "Angle of the relative rotation A^T B of two 3x3 rotations [rad], in [0, pi].");

  auto robot = m.def_submodule(
      "robot", "Robot model (URDF), the flattened arm chain, forward kinematics, tip Jacobian.");
  auto reach = m.def_submodule(
      "reach", "Reachability database: joint grid, 6D voxels, build/save/load/query.");
  auto ik = m.def_submodule(
      "ik", "IK: the database query, decorators, DLS and Ceres refinement, KDL baseline solver.");
  auto scene = m.def_submodule("scene", "Scenarios (YAML), collision scene (FCL).");
  auto grasp = m.def_submodule("grasp", "Grasps (gripper poses in object frames), cuboid grasps.");
  auto region = m.def_submodule("region", "Base grid, region masks, base-region computation.");
  auto plan = m.def_submodule(
      "plan", "Intersections, inscribed circles, stop selection, routes, schemes, writers.");
  auto pipeline = m.def_submodule(
      "pipeline",
      "From a scenario to a plan: planning resources (robot + database), the region IK, scenario "
      "regions, the floor map, scheme planning.");
  auto perception = m.def_submodule(
      "perception",
      "Depth images (float32 HxW arrays [m], NaN invalid), rendering, cuboid fitting, "
      "graspability, AprilTags, OctoMap.");
  auto io = m.def_submodule("io", "Recorded sessions (session.yaml): load_session.");
  auto session = m.def_submodule(
      "session",
      "The recorded-session pipeline: perceive_session, plan_session, write_session_output.");
  bindRobot(robot, reach, ik);
  bindScene(scene, grasp, region);
  bindPlan(plan);
  bindPipeline(pipeline);
  bindPerception(perception);
  bindIo(io);
  bindRecorder(perception);
  bindSession(session);
}

"""The gripper as configuration from Python: robot.gripper read from Fetch's robot.yaml and from a
scenario, grasp.Gripper's tool-frame rotation, the opening range of the model-based grasps."""

import numpy as np
import pytest

import baseplan
from baseplan import grasp, scene
from conftest import ROOT, URDF


def scenario(robot_keys=""):
    return f"""
name: g
robot: {{urdf: {URDF}{robot_keys}}}
trays:
  - id: t1
    pose: [0.9, 0.0, 0.51]
    objects: [{{id: a, pose: [0, 0, 0.025], size: [0.04, 0.06, 0.05]}}]
"""


def test_fetch_gripper_from_its_robot_yaml():
    g = scene.load_scenario_from_string(scenario(), str(ROOT)).robot.gripper
    assert g.finger_joints == ["l_gripper_finger_joint", "r_gripper_finger_joint"]
    assert g.closed_gap == pytest.approx(2 * 0.015425)  # the finger joints' origins in fetch.urdf
    assert (g.min_opening, g.max_opening) == (0.0, 0.1)
    np.testing.assert_array_equal(g.X_GraspTip(), np.eye(4))


def test_scenario_keys_override_and_the_range_limits_grasps():
    s = scene.load_scenario_from_string(
        scenario(", gripper: {max_opening: 0.07, approach_axis: z, closing_axis: -x}"), str(ROOT))
    g = s.robot.gripper
    assert g.finger_joints == ["l_gripper_finger_joint", "r_gripper_finger_joint"]  # robot.yaml's
    # The grasp frame's axes in the tip frame: x = approach (tip z), y = closing (tip -x),
    # z = x cross y = (0, 0, 1) x (-1, 0, 0) = (0, -1, 0).
    R_TipGrasp = g.X_GraspTip()[:3, :3].T
    np.testing.assert_array_equal(R_TipGrasp, [[0, -1, 0], [0, 0, -1], [1, 0, 0]])
    # Widths 0.04 and 0.06 m, openings 0.06 and 0.08 m: only the 0.04 m side fits 0.07 m.
    assert [len(gs) for gs in scene.model_based_grasps(s)] == [1]


def test_min_opening_and_bad_gripper():
    o = grasp.CuboidGraspOptions()
    o.min_opening = 0.05  # the 0.04 m side is too narrow to hold
    gs = grasp.cuboid_grasps("box", np.array([0.04, 0.06, 0.05]), o)
    assert len(gs) == 1 and gs.grasps[0].opening_width == pytest.approx(0.08)
    g = grasp.Gripper()
    with pytest.raises(baseplan.InputError, match="closing_axis: expected an axis orthogonal"):
        g.closing_axis = np.array([1.0, 0.0, 0.0])  # along the approach axis x
    with pytest.raises(baseplan.InputError, match=r"robot\.gripper\.min_opening"):
        scene.load_scenario_from_string(scenario(", gripper: {min_opening: 0.3}"), str(ROOT))

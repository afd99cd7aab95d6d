"""baseplan (pose helpers, InputError), baseplan.robot and baseplan.ik."""

import math

import numpy as np
import pytest

import baseplan
from baseplan import ik, robot
from conftest import random_configurations


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def test_input_error_is_a_value_error():
    assert issubclass(baseplan.InputError, ValueError)
    with pytest.raises(baseplan.InputError, match="nope.urdf"):
        robot.RobotModel.from_urdf_file("nope.urdf")


def test_rpy_matches_hand_derived_rotation():
    roll, pitch, yaw = 0.3, -0.7, 2.1
    R = baseplan.rotation_from_rpy(roll, pitch, yaw)
    np.testing.assert_allclose(R, rot_z(yaw) @ rot_y(pitch) @ rot_x(roll), atol=1e-12)
    np.testing.assert_allclose(baseplan.rpy_from_rotation(R), [roll, pitch, yaw], atol=1e-12)
    X = baseplan.to_isometry([1, 2, 3, roll, pitch, yaw])
    assert X.shape == (4, 4) and X.dtype == np.float64
    np.testing.assert_allclose(X[:3, 3], [1, 2, 3])
    np.testing.assert_allclose(X[3], [0, 0, 0, 1])
    np.testing.assert_allclose(baseplan.from_isometry(X), [1, 2, 3, roll, pitch, yaw], atol=1e-12)
    P = baseplan.planar_pose(0.5, -0.2, 1.0)
    np.testing.assert_allclose(P[:3, :3], rot_z(1.0), atol=1e-15)
    assert baseplan.wrap_angle(3 * math.pi) == pytest.approx(-math.pi)
    assert baseplan.rotation_distance(rot_z(0.0), rot_z(0.4)) == pytest.approx(0.4)


def test_pose_arguments_are_checked(model):
    q = np.zeros(model.arm_dof)
    with pytest.raises(baseplan.InputError):
        robot.tip_pose(model, q[:3])
    bad = np.eye(4)
    bad[3, 0] = 1.0
    with pytest.raises(baseplan.InputError, match="pose"):
        ik.refine_ik(model, bad, q)
    scaled = 2 * np.eye(4)
    scaled[3, 3] = 1
    with pytest.raises(baseplan.InputError, match="rotation"):
        ik.refine_ik(model, scaled, q)


def test_model_structure(model, urdf):
    assert model.name == "fetch"
    assert model.arm_dof == 7
    assert model.arm_joint_names[0] == "shoulder_pan_joint"
    assert model.arm_joint_names[-1] == "wrist_roll_joint"
    assert model.links[model.root_link].name == "base_link"
    assert model.links[model.tip_link].name == "gripper_link"
    assert np.all(model.arm_lower < model.arm_upper)
    torso = robot.RobotModel.from_torso(urdf, 0.2)
    assert torso.hash != model.hash
    # the torso lifts the tip by exactly its height (a prismatic joint along z)
    q = np.zeros(model.arm_dof)
    d = robot.tip_pose(torso, q)[:3, 3] - robot.tip_pose(model, q)[:3, 3]
    np.testing.assert_allclose(d, [0, 0, 0.2], atol=1e-12)


def test_tip_pose_equals_composed_joint_transforms(model, rng):
    """Independent FK: compose the URDF joint origins and axis rotations in numpy."""
    joints = model.joints
    arm = model.arm_joints
    for q in random_configurations(model, rng, 5):
        values = dict(zip(arm, q))
        # walk from the tip up to the root
        chain = []
        link = model.tip_link
        while model.links[link].parent_joint >= 0:
            j = model.links[link].parent_joint
            chain.append(j)
            link = joints[j].parent_link
        X = np.eye(4)
        for j in reversed(chain):
            J = joints[j]
            value = values.get(j, model.held_joint_values[j])
            M = np.eye(4)
            if J.type in (robot.JointType.REVOLUTE, robot.JointType.CONTINUOUS):
                a = J.axis / np.linalg.norm(J.axis)
                K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
                M[:3, :3] = np.eye(3) + math.sin(value) * K + (1 - math.cos(value)) * K @ K
            elif J.type == robot.JointType.PRISMATIC:
                M[:3, 3] = J.axis * value
            X = X @ J.X_ParentJoint @ M
        np.testing.assert_allclose(robot.tip_pose(model, q), X, atol=1e-12)
        data = robot.forward_kinematics(model, q)
        np.testing.assert_allclose(data.X_RootLink[model.tip_link], X, atol=1e-12)


def test_jacobian_matches_finite_differences(model, rng):
    q = random_configurations(model, rng, 1)[0]
    J = robot.tip_jacobian(model, q)
    assert J.shape == (6, model.arm_dof)
    h = 1e-6
    X0 = robot.tip_pose(model, q)
    for k in range(model.arm_dof):
        dq = np.zeros(model.arm_dof)
        dq[k] = h
        Xp, Xm = robot.tip_pose(model, q + dq), robot.tip_pose(model, q - dq)
        np.testing.assert_allclose((Xp[:3, 3] - Xm[:3, 3]) / (2 * h), J[:3, k], atol=1e-6)
        dR = (Xp[:3, :3] - Xm[:3, :3]) / (2 * h) @ X0[:3, :3].T
        omega = np.array([dR[2, 1], dR[0, 2], dR[1, 0]])
        np.testing.assert_allclose(omega, J[3:, k], atol=1e-6)


def test_arm_chain_and_kdl_fk_agree(model, rng):
    chain = robot.ArmChain(model)
    kdl = ik.KdlIkSolver(model)
    for q in random_configurations(model, rng, 3):
        X = robot.tip_pose(model, q)
        np.testing.assert_allclose(chain.tip_pose(q), X, atol=1e-12)
        np.testing.assert_allclose(kdl.kdl_tip_pose(q), X, atol=1e-9)
        Xc, Jc = chain.tip_pose_and_jacobian(q)
        np.testing.assert_allclose(Jc, robot.tip_jacobian(model, q), atol=1e-9)


def test_refine_and_kdl_reach_a_reachable_target(model, rng):
    q_true = random_configurations(model, rng, 1)[0]
    target = robot.tip_pose(model, q_true)
    seed = np.clip(q_true + 0.15, model.arm_lower, model.arm_upper)
    r = ik.refine_ik(model, target, seed)
    assert r.converged, r.message
    assert r.status == ik.RefineStatus.CONVERGED and r.status_name == "converged"
    X = robot.tip_pose(model, r.q)
    assert np.linalg.norm(X[:3, 3] - target[:3, 3]) <= 1e-6
    assert baseplan.rotation_distance(X[:3, :3], target[:3, :3]) <= 1e-5
    assert np.all(r.q >= model.arm_lower - 1e-12) and np.all(r.q <= model.arm_upper + 1e-12)

    sols = ik.KdlIkSolver(model).solve(target)
    assert len(sols) >= 1
    np.testing.assert_allclose(robot.tip_pose(model, sols[0])[:3, 3], target[:3, 3], atol=1e-5)
    far = baseplan.to_isometry([3.0, 0, 0.8, 0, 0, 0])
    assert ik.KdlIkSolver(model).solve(far) == []
    assert ik.refine_ik(model, far, seed).converged is False

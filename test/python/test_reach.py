"""baseplan.reach: joint grid, voxels, build/save/load/query of the reachability database."""

import math

import numpy as np
import pytest

import baseplan
from baseplan import reach, robot
from conftest import COARSE, random_configurations


def expected_counts(model, step):
    """The sample placement rule of joint_grid.h, derived here from the joint limits."""
    counts = []
    for k in range(model.arm_dof):
        if model.arm_joint_is_continuous(k):
            counts.append(int(math.floor(2 * math.pi / step)) + 1)
        else:
            counts.append(int(math.floor((model.arm_upper[k] - model.arm_lower[k]) / step)) + 1)
    return counts


def voxel_of(X, dx, da, binning_rpy):
    """The 6D voxel numbers of a tip pose, computed in Python: the RPY of the binning frame
    (the tip rotated by binning_rpy, voxel_grid.h) floored by the resolutions."""
    B = np.eye(4)
    B[:3, :3] = baseplan.rotation_from_rpy(*binning_rpy)
    p = baseplan.from_isometry(X @ B)
    res = [dx] * 3 + [da] * 3
    return [int(math.floor(v / r + 1e-9)) for v, r in zip(p, res)]


def binning(rpy):
    B = np.eye(4)
    B[:3, :3] = baseplan.rotation_from_rpy(*rpy)
    return B


def test_joint_grid_follows_the_placement_rule(model):
    g = reach.JointGrid.for_model(model, 0.35)
    assert g.count == expected_counts(model, 0.35) == [10, 8, 18, 13, 18, 13, 18]
    assert g.size() == 78848640
    idx = 12345678
    s = g.samples(idx)
    assert g.encode(s) == idx
    q = g.decode(idx)
    np.testing.assert_allclose(q, [g.value(j, s[j]) for j in range(7)])
    with pytest.raises(baseplan.InputError):
        reach.JointGrid.for_model(model, 0.0)


def test_coarse_database_counts(model, coarse_db):
    counts = expected_counts(model, COARSE["joint_step"])
    assert coarse_db.pose_count == int(np.prod(counts))
    assert coarse_db.joint_grid.count == counts
    assert 0 < coarse_db.voxel_count <= coarse_db.pose_count
    assert len(coarse_db.voxel_keys()) == coarse_db.voxel_count
    assert 0.5 < coarse_db.max_horizontal_reach < 2.0


def test_query_returns_exactly_the_configurations_of_the_voxel(model, coarse_db, rng):
    """Brute force: every sampled configuration is found by the query of its own FK pose, and every
    configuration the query returns has its FK pose in that voxel."""
    grid = coarse_db.joint_grid
    dx, da = COARSE["xyz_resolution"], COARSE["rpy_resolution"]
    b = coarse_db.voxel_grid.binning_rpy
    np.testing.assert_allclose(b, [0, -math.pi / 4, 0])
    for index in rng.integers(0, coarse_db.pose_count, 20):
        q = grid.decode(int(index))
        X = robot.tip_pose(model, q)
        found = coarse_db.query(X)
        assert found.dtype == np.uint32
        assert int(index) in set(found.tolist())
        v = voxel_of(X, dx, da, b)
        assert coarse_db.voxel_grid.coords_of(X) == v
        np.testing.assert_allclose(
            coarse_db.voxel_grid.binning_pose(X)[3:], baseplan.from_isometry(X @ binning(b))[3:])
        Q = coarse_db.configurations(found.tolist())
        assert Q.shape == (len(found), 7)
        for qi in Q:
            assert voxel_of(robot.tip_pose(model, qi), dx, da, b) == v


def test_save_load_round_trip_and_refusals(model, coarse_db, coarse_db_file, urdf, tmp_path):
    loaded = reach.ReachabilityDb.load(str(coarse_db_file), model)
    assert loaded.pose_count == coarse_db.pose_count
    assert loaded.voxel_count == coarse_db.voxel_count
    assert loaded.file_bytes == coarse_db_file.stat().st_size
    X = robot.tip_pose(model, coarse_db.configuration(1000))
    np.testing.assert_array_equal(loaded.query(X), coarse_db.query(X))
    # another robot (torso raised): refused
    other = robot.RobotModel.from_torso(urdf, 0.1)
    with pytest.raises(baseplan.InputError):
        reach.ReachabilityDb.load(str(coarse_db_file), other)
    # truncated file: refused with the file named
    cut = tmp_path / "cut.bpdb"
    cut.write_bytes(coarse_db_file.read_bytes()[:1000])
    with pytest.raises(baseplan.InputError, match="cut.bpdb"):
        reach.ReachabilityDb.load(str(cut), model)
    with pytest.raises(baseplan.InputError):
        reach.ReachabilityDb.load(str(tmp_path / "missing.bpdb"), model)


def test_db_ik_query_and_neighbourhood(model, coarse_db):
    q = coarse_db.configuration(4242)
    X = robot.tip_pose(model, q)
    solver = baseplan.ik.DbIkQuery(coarse_db)
    cands = solver.candidates(X)
    assert [c[1] for c in cands] == coarse_db.query(X).tolist()
    for qc, idx in cands[:5]:
        np.testing.assert_allclose(qc, coarse_db.configuration(idx))
    nb = set(coarse_db.query_neighbourhood(X))
    assert set(coarse_db.query(X).tolist()) <= nb
    assert len(baseplan.ik.DbIkQuery(coarse_db, True).candidates(X)) == len(nb)
    assert solver.may_have_candidates(X)
    assert not solver.may_have_candidates(baseplan.to_isometry([5, 5, 5, 0, 0, 0]))
    assert len(solver.candidates(X, max_candidates=1)) == 1

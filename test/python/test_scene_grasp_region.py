"""baseplan.scene, baseplan.grasp and baseplan.region."""

import math

import numpy as np
import pytest

import baseplan
from baseplan import grasp, ik, region, robot, scene
from conftest import ROOT, URDF

YAML = f"""
name: small
robot: {{urdf: {URDF}}}
tables:
  - {{id: bench, pose: [1.0, 0.0, 0.5], size: [0.6, 1.0], leg: 0}}
trays:
  - id: t1
    pose: [0.9, 0.0, 0.51, 0, 0, 0.3]
    objects:
      - {{id: a, pose: [-0.1, 0.0, 0.025], size: [0.04, 0.06, 0.05]}}
      - {{id: b, pose: [0.1, 0.0, 0.025], size: [0.04, 0.06, 0.05]}}
start: [-1.0, 0.0, 0.0]
goal: [-1.0, 1.0, 0.5]
sigma: 0.08
"""


def test_load_scenario_from_string():
    sc = scene.load_scenario_from_string(YAML, str(ROOT))
    assert sc.name == "small" and sc.validate() == ""
    t = sc.trays[0]
    np.testing.assert_allclose(t.X_MapTray, baseplan.to_isometry([0.9, 0.0, 0.51, 0, 0, 0.3]))
    assert t.base_yaw() == pytest.approx(0.3 + math.pi / 2)  # default: facing the tray's +y
    assert [o.id for o in t.objects] == ["a", "b"]
    assert sc.object_count() == 2 and sc.global_object_index(0, 1) == 1
    assert sc.has_start and sc.start[1] == 0.0 and sc.goal[2] == 0.5 and sc.sigma == 0.08
    assert len(t.parts_in_tray_frame()) == 5
    with pytest.raises(baseplan.InputError, match="colour"):
        scene.load_scenario_from_string(YAML + "colour: red\n", str(ROOT))
    with pytest.raises(baseplan.InputError):
        scene.load_scenario(str(ROOT / "no_such.yaml"))


def test_collision_scene_base_and_self(model):
    sc = scene.load_scenario_from_string(YAML, str(ROOT))
    cs = scene.CollisionScene(model, sc)
    assert cs.primitive_count() > 0
    assert cs.is_base_collision_free(baseplan.planar_pose(-1.0, 0.0, 0.0))
    assert not cs.is_base_collision_free(baseplan.planar_pose(1.0, 0.0, 0.0))  # inside the bench
    allowed = scene.AllowedCollisions.load(
        str(ROOT / "data" / "robots" / "fetch" / "allowed_collisions.yaml"), model)
    q0 = scene.default_configuration(model)
    np.testing.assert_allclose(q0, np.clip(np.zeros(7), model.arm_lower, model.arm_upper))
    assert scene.self_colliding_pairs(model, q0, allowed) == []
    assert len(scene.self_colliding_pairs(model, q0)) > 0  # without the list: adjacent links


def test_cuboid_grasps_geometry():
    size = np.array([0.04, 0.06, 0.05])
    gs = grasp.cuboid_grasps("box", size)
    assert gs.object_id == "box"
    assert len(gs) == 2  # both horizontal sides fit the 0.1 m opening with 2 x 0.01 m clearance
    first, second = gs.grasps
    for g in gs.grasps:
        X = g.X_ObjectGrasp
        np.testing.assert_allclose(X[:3, 0], [0, 0, -1], atol=1e-12)  # approach straight down
        assert X[2, 3] == pytest.approx(size[2] / 2 - 0.02)  # fingertips 2 cm below the top
        np.testing.assert_allclose(X[:2, 3], [0, 0], atol=1e-12)
    assert abs(first.X_ObjectGrasp[0, 1]) == pytest.approx(1)  # closes across the 0.04 m side
    assert abs(second.X_ObjectGrasp[1, 1]) == pytest.approx(1)
    assert first.opening_width < second.opening_width
    o = grasp.CuboidGraspOptions()
    o.max_opening = 0.07
    assert len(grasp.cuboid_grasps("box", size, o)) == 1
    with pytest.raises(baseplan.InputError):
        grasp.cuboid_grasps("box", np.array([0.0, 0.1, 0.1]))


def query_regions(sc, model, db, grid_step, trays=()):
    """Regions of `sc` with the IK query over the voxel neighbourhood of `db`: (checker, solver,
    grasps, regions)."""
    checker = scene.make_collision_scene(model, sc, db.joint_grid.size())
    solver = ik.DbIkQuery(db, True)
    grasps = scene.model_based_grasps(sc)
    opts = region.RegionOptions()
    opts.grid_step = grid_step
    opts.reach_radius = db.max_horizontal_reach
    opts.trays = list(trays)
    return checker, solver, grasps, region.compute_regions(sc, grasps, solver, checker, opts)


@pytest.fixture(scope="module")
def exp1_tray1(coarse_db_file, exp1_scenario):
    sc = scene.load_scenario(str(exp1_scenario))
    model = scene.load_scenario_robot(sc)
    db = baseplan.reach.ReachabilityDb.load(str(coarse_db_file), model)
    checker, solver, grasps, regions = query_regions(sc, model, db, 0.05, [0])
    return sc, model, db, checker, solver, grasps, regions


def test_regions_are_ands_and_agree_with_the_off_grid_test(exp1_tray1, rng):
    sc, model, db, checker, solver, grasps, regions = exp1_tray1
    g = regions.grid
    assert len(regions.trays) == 1 and len(regions.objects) == 12
    tray = regions.trays[0]
    both = np.ones(g.size(), np.uint8)
    for o in regions.objects:
        both &= o.mask
    np.testing.assert_array_equal(tray.mask, both)
    assert regions.tray_mask("tray1").shape == (g.ny, g.nx)
    assert regions.object_mask("tray1", "o1").sum() == region.mask_count(regions.objects[0].mask)
    obj = regions.objects[0]
    members = np.flatnonzero(obj.mask)
    assert len(members) > 0, regions.message
    outside = np.flatnonzero(tray.domain & (1 - obj.mask))
    t = sc.trays[0]
    for cell in rng.choice(members, min(5, len(members)), replace=False):
        x, y = g.cell_centre(int(cell))
        X_MapBase = baseplan.planar_pose(x, y, tray.yaw)
        w = region.object_graspable_at(sc, grasps, solver, checker, X_MapBase, 0, 0)
        assert w is not None
        # the exact grasp in base_link follows the frame chain of region_builder.h
        X_ObjectGrasp = grasps[0].grasps[w.grasp].X_ObjectGrasp
        expected = (np.linalg.inv(X_MapBase) @ t.X_MapTray @ t.objects[0].X_TrayObject
                    @ X_ObjectGrasp)
        np.testing.assert_allclose(w.X_BaseGrasp, expected, atol=1e-9)
        # the witness configuration is a database configuration, collision-free there
        np.testing.assert_allclose(w.q, db.configuration(w.config_id))
        assert checker.is_arm_collision_free(X_MapBase, w.q, sc.global_object_index(0, 0),
                                             grasps[0].grasps[w.grasp].opening_width)
        # and its tip lies in a voxel next to the grasp's (the neighbourhood query)
        a = np.array(db.voxel_grid.coords_of(robot.tip_pose(model, w.q)))
        b = np.array(db.voxel_grid.coords_of(w.X_BaseGrasp))
        assert np.abs(a - b).max() <= 1
    for cell in rng.choice(outside, min(5, len(outside)), replace=False):
        x, y = g.cell_centre(int(cell))
        X_MapBase = baseplan.planar_pose(x, y, tray.yaw)
        assert region.object_graspable_at(sc, grasps, solver, checker, X_MapBase, 0, 0) is None


def test_region_rle_round_trip(exp1_tray1):
    regions = exp1_tray1[-1]
    m = regions.trays[0].mask
    runs = region.encode_rle(m)
    assert sum(runs) == m.size
    np.testing.assert_array_equal(region.decode_rle(runs, m.size), m)


def blocked_by_a_pallet(model, coarse_db):
    """The small scenario with a 0.2 m pallet on the floor under every base position of the
    sampling area (x -0.6 ... 2.4, y -1.5 ... 1.5): the base collides wherever it could stand.
    (scenario, checker, solver, grasps, regions) at a 0.1 m grid."""
    blocked = YAML.replace(
        "trays:", "boxes:\n  - {id: pallet, pose: [0.9, 0.0, 0.1, 0, 0, 0], size: [3.0, 3.0, 0.2]}"
        "\ntrays:")
    sc = scene.load_scenario_from_string(blocked, str(ROOT))
    return (sc,) + query_regions(sc, model, coarse_db, 0.1)


def test_an_unreachable_object_is_explained(model, coarse_db):
    sc, checker, solver, grasps, regions = blocked_by_a_pallet(model, coarse_db)
    assert regions.status == region.RegionStatus.UNREACHABLE_OBJECT
    before = regions.message
    message = region.explain_empty_regions(sc, grasps, solver, checker, regions)
    assert message == regions.message
    assert message.startswith(before + "; why: ")
    assert "put the robot's base into a collision" in message
    assert "with pallet" in message  # what the robot meets, by the box's id


def test_the_diagnosis_is_data_too(model, coarse_db):
    # The same blocked scenario: the diagnosis behind the message, field by field.
    sc, checker, solver, grasps, regions = blocked_by_a_pallet(model, coarse_db)
    o = region.first_unreachable_object(regions)
    assert (o.tray_id, o.tray) == ("t1", 0) and o.object_id in ("a", "b")
    assert region.mask_count(o.mask) == 0
    d = region.diagnose_unreachable_object(sc, grasps, solver, checker, regions, o.tray, o.object)
    assert (d.tray_id, d.object_id) == ("t1", o.object_id)
    assert d.grasps == len(grasps[o.global_object].grasps) > 0
    # The pallet lies under every cell: each tested cell's fixed links collide, so no (cell, grasp)
    # pair reaches the IK, and what they touch is the pallet.
    assert d.cells > 0 and d.cells_base_blocked == d.cells
    assert d.pairs == 0 and d.candidates == 0 and d.free_candidates == 0
    assert d.base_contacts and d.base_contacts[0].contact.other == "pallet"
    assert not d.base_contacts[0].contact.self and d.base_contacts[0].count > 0
    # Independently: the checker refuses the base at the diagnosed tray's cells.
    tray = regions.trays[0]
    g = regions.grid
    for cell in np.flatnonzero(tray.domain)[:: max(1, int(tray.domain.sum()) // 20)]:
        x, y = g.cell_centre(int(cell))
        assert not checker.is_base_collision_free(baseplan.planar_pose(x, y, tray.yaw))
    message = region.explain_empty_regions(sc, grasps, solver, checker, regions)
    assert d.explanation() in message
    assert repr(d).startswith("UnreachableObjectDiagnosis(tray_id='t1', object_id=")
    opts = region.UnreachableObjectOptions()
    with pytest.raises(baseplan.InputError):
        opts.max_cells = 0
    with pytest.raises(baseplan.InputError):
        region.diagnose_unreachable_object(sc, grasps, solver, checker, regions, 0, 7)


def test_empty_tray_diagnosis_counts_as_the_masks_do(exp1_tray1):
    # From the masks alone: the most targets one cell of the domain serves, the lowest such cell,
    # recomputed here with numpy.
    sc, model, db, checker, solver, grasps, regions = exp1_tray1
    tray = regions.trays[0]
    targets = [o for o in regions.objects if o.tray == tray.tray and o.object in tray.target_objects]
    counts = np.sum([o.mask & tray.domain for o in targets], axis=0)
    d = region.diagnose_empty_tray_region(regions, tray.tray)
    assert d.tray_id == tray.tray_id and d.targets == len(targets)
    assert d.most_from_one == counts.max()
    best = int(np.argmax(counts))
    np.testing.assert_allclose(d.best_cell, regions.grid.cell_centre(best))
    assert sorted(d.best_objects) == sorted(o.object_id for o in targets if o.mask[best])
    if region.mask_count(tray.mask) > 0:  # every target shares a cell with every other
        assert d.most_from_one == len(targets) and d.apart_a == "" and d.apart_b == ""
    if regions.status == region.RegionStatus.OK:
        assert region.first_unreachable_object(regions) is None

"""The package as an API: the generated stubs list every name and each imports; repr() shows what an
object holds (a plan its stops); options refuse a bad value when it is set; the session pipeline is
bound (load_session, perceive_session, plan_session, write_session_output, record_session)."""

import ast
import importlib
import json
import pathlib

import numpy as np
import pytest

import baseplan
from baseplan import io, ik, pipeline, plan, region, scene, session
from conftest import COARSE, ROOT, schema_problems

PACKAGE = pathlib.Path(baseplan.__file__).parent
STUBS = PACKAGE / "_baseplan"
SUBMODULES = ["grasp", "ik", "io", "perception", "pipeline", "plan", "reach", "region", "robot",
              "scene", "session"]


def stub_names(path):
    """The names a stub file lists in __all__ (checked against its top-level definitions)."""
    tree = ast.parse(path.read_text())
    listed, defined = None, set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            defined.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            if node.target.id == "__all__":
                listed = ast.literal_eval(node.value)
            else:
                defined.add(node.target.id)
        elif isinstance(node, ast.Assign):
            for t in node.targets:
                if isinstance(t, ast.Name):
                    defined.add(t.id)
    assert listed is not None, f"{path}: no __all__"
    missing = [n for n in listed if n not in defined]
    assert not missing, f"{path}: __all__ names without a definition: {missing}"
    return listed


def test_stubs_and_py_typed_are_installed():
    assert (PACKAGE / "py.typed").is_file()
    for name in SUBMODULES:
        assert (STUBS / f"{name}.pyi").is_file(), f"no stub for {name}"
    assert (STUBS / "__init__.pyi").is_file()


@pytest.mark.parametrize("name", SUBMODULES)
def test_every_stub_name_imports_from_the_package(name):
    names = stub_names(STUBS / f"{name}.pyi")
    assert len(names) > 3
    extension = importlib.import_module(f"baseplan._baseplan.{name}")
    wrapper = importlib.import_module(f"baseplan.{name}")
    for n in names:
        assert hasattr(extension, n), f"baseplan._baseplan.{name}.{n} is in the stub but not there"
        assert getattr(wrapper, n) is getattr(extension, n), f"baseplan.{name}.{n}"
    # Nothing public is missing from the stub either.
    public = sorted(n for n in dir(extension) if not n.startswith("_"))
    assert sorted(names) == public
    assert sorted(wrapper.__all__) == public


def tiny_plan():
    grid = region.BaseGrid(0.0, 0.0, 0.1, 21, 11)
    left = np.zeros(grid.size(), np.uint8)
    right = np.zeros(grid.size(), np.uint8)
    cells = grid.cell_centres()
    left[cells[:, 0] <= 1.0] = 1
    right[cells[:, 0] >= 1.0] = 1
    trays = [plan.TrayMask(1, left, 0.0, [0]), plan.TrayMask(2, right, 0.0, [0])]
    return plan.plan_sequence(grid, trays, [0.0, 0.0], [2.0, 0.0], plan.StraightLineDistance(),
                              plan.PlanOptions(0.1))


def test_repr_of_a_plan_shows_its_stops():
    p = tiny_plan()
    text = repr(p)
    assert text.startswith("Plan(")
    assert "stops=[PlanStop(" in text
    assert text.count("PlanStop(") == len(p.stops) >= 1
    assert f"route_length={p.route_length:.6g}" in text
    stop = p.stops[0]
    assert "position=array(shape=(2,)" in repr(stop) and "trays=[" in repr(stop)


def test_repr_of_options_and_scenario_types():
    o = pipeline.DatabaseOptions()
    o.path = "x.bpdb"
    assert repr(o).startswith("DatabaseOptions(") and "path='x.bpdb'" in repr(o)
    assert "sigma=0.1" in repr(plan.IntersectionOptions())
    tray = region.TrayTask()
    assert repr(tray).startswith("TrayTask(") and "X_MapTray=array(shape=(4, 4)" in repr(tray)


@pytest.mark.parametrize(
    "cls, field, bad",
    [
        (plan.IntersectionOptions, "sigma", -0.5),
        (region.RegionOptions, "grid_step", 0.0),
        (region.RegionOptions, "reach_radius", -1.0),
        (pipeline.DatabaseOptions, "joint_step", 0.0),
        (pipeline.DatabaseOptions, "xyz_resolution", float("nan")),
        (pipeline.RegionIkOptions, "kdl_attempts", 0),
        (pipeline.RegionIkOptions, "reach_position_tolerance", 0.05),
        (pipeline.RegionIkOptions, "reach_orientation_tolerance", -1e-3),
        (ik.KdlIkOptions, "max_attempts", 0),
        (session.SessionPlanOptions, "grid_step", -1.0),
    ],
)
def test_options_refuse_a_bad_value_when_it_is_set(cls, field, bad):
    options = cls()
    before = getattr(options, field)
    with pytest.raises(baseplan.InputError, match=field):
        setattr(options, field, bad)
    assert getattr(options, field) == before  # the value is put back


def test_a_bad_value_the_setter_cannot_judge_is_refused_by_the_function():
    # validate() reports the first problem: with reach_radius still 0 (the pipeline fills it in),
    # a bad thread count is judged when the options reach a function.
    from baseplan import scene
    options = region.RegionOptions()
    options.threads = -1
    sc = scene.load_scenario(str(ROOT / "data" / "scenarios" / "paper_exp1.yaml"))
    with pytest.raises(baseplan.InputError):
        region.make_base_grid(sc, options)
    # Once the other fields are valid, the setter itself refuses it.
    options = region.RegionOptions()
    options.reach_radius = 1.0
    with pytest.raises(baseplan.InputError, match="threads"):
        options.threads = -1


def test_a_valid_value_is_kept():
    options = region.RegionOptions()
    options.grid_step = 0.05  # valid although reach_radius (set later by the pipeline) is still 0
    assert options.grid_step == 0.05


def test_session_pipeline_from_python(tmp_path):
    folder = ROOT / "data" / "sessions" / "demo_regular"
    if not folder.is_dir():
        pytest.skip("data/sessions/demo_regular is absent")
    s = io.load_session(str(folder))
    assert s.name == "demo_regular" and len(s.recordings) == 4
    with pytest.raises(baseplan.InputError, match="missing"):
        io.load_session(str(tmp_path / "missing"))
    options = session.SessionPerceptionOptions()
    options.ground_truth = True
    perceived = session.perceive_session(s, options)
    assert perceived.status == session.SessionPerceptionStatus.OK
    assert [t.id for t in perceived.scenario.trays] == [t.id for t in s.scenario.trays]
    db = pipeline.DatabaseOptions()
    db.joint_step, db.xyz_resolution, db.rpy_resolution = (
        COARSE["joint_step"], COARSE["xyz_resolution"], COARSE["rpy_resolution"])
    resources = pipeline.load_planning_resources(s.scenario, db)
    po = session.SessionPlanOptions()
    po.perception.ground_truth = True
    po.grid_step = 0.05
    po.ik = pipeline.RegionIkOptions(pipeline.RegionIk.QUERY_NEIGHBOURHOOD)
    result = session.plan_session(s, resources, po)
    assert result.status != session.SessionPlanStatus.PERCEPTION_FAILED, result.message
    assert len(result.plan.rounds) >= 1
    out = tmp_path / "out"
    session.write_session_output(str(out), s, result)
    doc = json.loads((out / "plan.json").read_text())
    assert doc["session"] == "demo_regular"
    assert schema_problems(doc) == []
    # the same stops as the result, with poses and the perceived scenario's ids
    stops = result.plan.rounds[0].plan.stops
    assert [(s["x"], s["y"], s["frame_id"]) for s in doc["stops"]] == [
        (s.position[0], s.position[1], "map") for s in stops]
    names = [t.id for t in result.perception.scenario.trays]
    assert [s["tray_ids"] for s in doc["stops"]] == [[names[t] for t in s.trays] for s in stops]
    assert (out / "waypoints.yaml").is_file() and (out / "report.html").is_file()
    # the grasp groups dropped before planning are the document's, and make the status partial
    groups = [d for d in doc["dropped"] if d["kind"] == "grasp_groups"]
    assert [(d.tray_index, d.object_ids) for d in result.dropped] == [
        (d["tray_index"], d["object_ids"]) for d in groups]
    assert all(d.kind == "grasp_groups" for d in result.dropped)
    if result.dropped:
        assert result.status == session.SessionPlanStatus.PARTIAL
    assert "stop" in session.session_summary(result)


def test_stated_tray_pose_and_graspability_from_python(tmp_path):
    """A recording that states its tray's pose (no tag images) and the session's graspability
    settings reach Python, and perception takes the stated pose as it is."""
    src = ROOT / "data" / "sessions" / "demo_random"
    if not src.is_dir():
        pytest.skip("data/sessions/demo_random is absent")
    text = (src / "session.yaml").read_text()
    # bin1 keeps its depth frames; its tag image line becomes a stated pose, 2 cm off nominal.
    head, rest = text.split("  - tray: bin2", 1)
    tag = [l for l in head.splitlines() if "tags.png" in l][0]
    head = head.replace("    tag_images:\n" + tag + "\n",
                        "    pose: [0.64, -0.5, 0.56, 0, 0, -1.5707963267948966]\n")
    head = (head.replace("scenario: scenario.yaml", "scenario: %s/scenario.yaml" % src)
            .replace("image: bin1/", "image: %s/bin1/" % src)
            .replace("intrinsics: camera.yaml", "intrinsics: %s/camera.yaml" % src))
    text = ("allow_absolute_paths: true\n"
            "graspability: {levels: 6, level_step: 0.009, pile_above_rim: 0.15}\n" + head)
    folder = tmp_path / "stated"
    folder.mkdir()
    (folder / "session.yaml").write_text(text)
    s = io.load_session(str(folder))
    assert len(s.recordings) == 1
    r = s.recordings[0]
    assert r.pose_stated and len(r.tag_images) == 0
    assert np.allclose(np.asarray(r.X_MapTray)[:3, 3], [0.64, -0.5, 0.56])
    assert (s.graspability.levels, s.graspability.level_step) == (6, 0.009)
    assert s.graspability.pile_above_rim == 0.15
    options = session.SessionPerceptionOptions()
    options.overlays = False
    perceived = session.perceive_session(s, options)
    t = perceived.trays[0]
    assert t.ok and t.pose_stated and t.tags_detected == 0, t.message
    assert np.array_equal(np.asarray(t.X_MapTray), np.asarray(r.X_MapTray))
    assert abs(t.correction_m - 0.02) < 1e-12
    # the stated pose is 2 cm off the tags' one: every grasp still lies inside the bin
    assert len(t.grasps_outside_bin) == len(r.depth_frames) and sum(t.grasps_outside_bin) == 0


def test_region_cache_from_python(tmp_path, coarse_db_file, exp1_scenario):
    """compute_regions_cached: a cold run computes and stores every tray, a second run reads them
    all, and both give the regions of an uncached compute; moving one tray recomputes it and the
    neighbours whose regions depended on its geometry, and the result equals a cold compute."""
    sc = scene.load_scenario(str(exp1_scenario))
    db_options = pipeline.DatabaseOptions()
    db_options.path = str(coarse_db_file)
    resources = pipeline.load_planning_resources(sc, db_options)
    ro = region.RegionOptions()
    ro.grid_step = 0.1
    ro.trays = sc.target_tray_indices()
    ctx = pipeline.ScenarioRegionContext(sc, resources, pipeline.RegionIk.QUERY)
    cold = ctx.compute(ro)
    cache = pipeline.RegionCacheOptions()
    cache.dir = str(tmp_path / "cache")
    n = len(ro.trays)

    def same_masks(a, b):
        assert [t.tray_id for t in a.trays] == [t.tray_id for t in b.trays]
        for x, y in zip(a.trays, b.trays):
            np.testing.assert_array_equal(x.mask, y.mask)
        for x, y in zip(a.objects, b.objects):
            np.testing.assert_array_equal(x.mask, y.mask)

    first, report = pipeline.compute_regions_cached(ctx, ro, cache)
    assert (report.trays_computed, report.trays_from_cache) == (n, 0)
    assert report.dir == cache.dir and report.store_failures == []
    assert all(line.endswith(": no entry") for line in report.recomputed)
    assert pipeline.region_cache_log(report)[0].startswith("0 trays from the region cache")
    same_masks(first, cold)
    second, report = pipeline.compute_regions_cached(ctx, ro, cache)
    assert (report.trays_computed, report.trays_from_cache) == (0, n)
    same_masks(second, cold)
    key = pipeline.tray_region_key(ctx, ro, ro.trays[0])
    assert len(key) == 32 and all(c in "0123456789abcdef" for c in key)

    # The first target tray 5 cm further along x: only it is computed again.
    text = exp1_scenario.read_text()
    moved = scene.load_scenario(str(exp1_scenario))
    trays = moved.trays  # a copy: changed, then set back
    pose = np.asarray(trays[ro.trays[0]].X_MapTray).copy()
    pose[0, 3] += 0.05
    trays[ro.trays[0]].X_MapTray = pose
    moved.trays = trays
    assert np.asarray(moved.trays[ro.trays[0]].X_MapTray)[0, 3] == pytest.approx(pose[0, 3])
    ctx_moved = pipeline.ScenarioRegionContext(moved, resources, pipeline.RegionIk.QUERY)
    third, report = pipeline.compute_regions_cached(ctx_moved, ro, cache)
    # The moved tray's key changed; a neighbour whose regions its walls touched is computed again
    # and says so; the rest come from the cache.
    moved_id = moved.trays[ro.trays[0]].id
    assert report.recomputed[0] == moved_id + ": no entry", report.recomputed
    for line in report.recomputed[1:]:
        assert "the scene changed within what its regions depended on (" + moved_id + "/" in line
    assert report.trays_computed == len(report.recomputed) < n
    assert report.trays_from_cache == n - report.trays_computed
    assert text == exp1_scenario.read_text()
    same_masks(third, ctx_moved.compute(ro))


def test_floor_obstacles_at_names_what_blocks_a_point():
    sc = scene.load_scenario(str(ROOT / "data" / "scenarios" / "paper_exp1.yaml"))
    assert sc.tables, "paper_exp1 has a bench"
    table = sc.tables[0]
    centre = np.asarray(table.X_MapTable)[:2, 3]
    names = pipeline.floor_obstacles_at(sc, centre)
    assert any(n.startswith("tables[0]") for n in names), names
    assert pipeline.floor_obstacles_at(sc, centre + np.array([100.0, 100.0])) == []
    pipeline.require_plannable_targets(sc)  # 9 trays or fewer: no error

"""Python results equal the C++ apps' on the same inputs: the database built by
build_reachability_db, FK and the IK query (with refinement) of query_reachability, the regions of
compute_regions and the plan of plan_scenario. Skips with a message when the apps are not built
(BASEPLAN_APPS_DIR, default build/apps)."""

import json
import subprocess

import numpy as np
import pytest

import baseplan
from baseplan import ik, pipeline, plan, reach, region, robot, scene
from conftest import COARSE, ROOT, app_path, run_app, schema_problems

POSES = [
    [0.7, 0.1, 0.9, 0.0, 0.0, 0.0],
    [0.6, -0.3, 0.7, 0.3, 0.5, -0.8],
    [0.5, 0.2, 1.1, -1.0, 0.2, 1.5],
]


@pytest.fixture(scope="module")
def app_db(tmp_path_factory, urdf):
    path = tmp_path_factory.mktemp("appdb") / "app.bpdb"
    info = run_app(
        "build_reachability_db",
        "--urdf", urdf, "--out", path, "--step", COARSE["joint_step"],
        "--xyz-res", COARSE["xyz_resolution"], "--rpy-res", COARSE["rpy_resolution"], "--quiet",
    )
    return path, info


def test_app_database_equals_python_database(app_db, model, coarse_db, coarse_db_file):
    path, info = app_db
    assert info["poses"] == coarse_db.pose_count
    assert info["voxels"] == coarse_db.voxel_count
    assert info["bytes"] == coarse_db.file_bytes
    # the same bytes: the app's file and the one Python saved hold the same tables
    assert path.read_bytes() == coarse_db_file.read_bytes()
    loaded = reach.ReachabilityDb.load(str(path), model)
    assert loaded.voxel_keys() == coarse_db.voxel_keys()


@pytest.mark.parametrize("pose", POSES)
def test_query_and_fk_equal_query_reachability(app_db, model, pose):
    path, _ = app_db
    out = run_app("query_reachability", "--db", path, "--pose", *pose, "--refine")
    db = reach.ReachabilityDb.load(str(path), model)
    X = baseplan.to_isometry(pose)
    found = db.query(X).tolist()
    assert out["count"] == len(found)
    assert out["voxel"]["coords"] == db.voxel_grid.coords_of(X)
    assert out["joint_names"] == model.arm_joint_names
    assert [c["index"] for c in out["configurations"]] == found
    chain = robot.ArmChain(model)
    for c in out["configurations"]:
        q = db.configuration(c["index"])
        np.testing.assert_allclose(c["q"], q, rtol=0, atol=1e-12)
        fk = baseplan.from_isometry(robot.tip_pose(model, q))
        np.testing.assert_allclose(c["fk_pose"], fk, rtol=0, atol=1e-12)
        r = ik.refine_ik(model, X, q)
        assert c["refined"]["status"] == r.status_name
        np.testing.assert_allclose(c["refined"]["q"], r.q, rtol=0, atol=1e-9)
        np.testing.assert_allclose(c["refined"]["position_error"], r.position_error, atol=1e-9)


def test_neighbourhood_query_equals_app(app_db, model):
    path, _ = app_db
    pose = POSES[1]
    out = run_app("query_reachability", "--db", path, "--pose", *pose, "--neighbours")
    db = reach.ReachabilityDb.load(str(path), model)
    assert [c["index"] for c in out["configurations"]] == db.query_neighbourhood(
        baseplan.to_isometry(pose)
    )


def region_inputs(scenario_path, db_path):
    sc = scene.load_scenario(str(scenario_path))
    model = scene.load_scenario_robot(sc)
    db = reach.ReachabilityDb.load(str(db_path), model)
    checker = scene.make_collision_scene(model, sc, db.joint_grid.size())
    return sc, model, db, checker


@pytest.mark.parametrize("base_height", [None, 0.06])
def test_regions_equal_compute_regions(app_db, tmp_path, exp1_scenario, base_height):
    path, _ = app_db
    scenario_path = exp1_scenario
    if base_height is not None:
        # The robot raised 6 cm above the floor: Python's regions must follow robot.base_height
        # as the app's do (they did not: the binding placed base_link at the floor).
        text = exp1_scenario.read_text().replace(
            "robot:\n", "robot:\n  base_height: %g\n" % base_height, 1)
        assert "base_height" in text
        scenario_path = exp1_scenario.parent / ("raised_%s" % exp1_scenario.name)
        scenario_path.write_text(text)
    app = app_path("compute_regions")
    out_dir = tmp_path / "regions"
    proc = subprocess.run(
        [str(app), "--scenario", str(scenario_path), "--db", str(path), "--grid-step", "0.05",
         "--ik", "query", "--out", str(out_dir)],
        capture_output=True, text=True, timeout=300, cwd=str(ROOT),
    )
    assert proc.returncode in (0, 4), proc.stderr  # 4: some region is empty (no feasible plan)
    doc = json.loads((out_dir / "regions.json").read_text())
    assert schema_problems(doc) == []

    sc, model, db, checker = region_inputs(scenario_path, path)
    opts = region.RegionOptions()
    opts.grid_step = 0.05
    opts.reach_radius = db.max_horizontal_reach
    grasps, solver = scene.model_based_grasps(sc), ik.DbIkQuery(db)
    regions = region.compute_regions(sc, grasps, solver, checker, opts)
    # The app explains an empty region (region_diagnosis.h); so does Python, given the same inputs.
    region.explain_empty_regions(sc, grasps, solver, checker, regions)
    g = regions.grid
    assert doc["grid"] == pytest.approx(
        {"origin_x": g.origin_x, "origin_y": g.origin_y, "step": g.step, "nx": g.nx, "ny": g.ny}
    )
    assert [t["id"] for t in doc["trays"]] == [t.tray_id for t in regions.trays]
    for t_doc, t in zip(doc["trays"], regions.trays):
        mask = region.decode_rle(t_doc["rle"], g.size())
        np.testing.assert_array_equal(mask, t.mask)
        assert t_doc["cells"] == region.mask_count(t.mask)
    for o_doc, o in zip(doc["objects"], regions.objects):
        np.testing.assert_array_equal(region.decode_rle(o_doc["rle"], g.size()), o.mask)
    # and the JSON Python writes is the app's, apart from the timings
    mine = json.loads(region.regions_json(regions, sc))
    for key in ("grid", "trays", "objects", "status", "message"):
        assert mine[key] == doc[key]
    assert schema_problems(mine) == []


@pytest.mark.parametrize("scheme", ["all", "updateR"])
def test_plan_equals_plan_scenario(app_db, tmp_path, scheme, exp1_scenario):
    """The whole pipeline from Python (regions, floor map, scheme) equals plan_scenario's plan."""
    path, _ = app_db
    scenario_path = exp1_scenario
    app = app_path("plan_scenario")
    out_dir = tmp_path / "plan"
    sigma = 0.05
    proc = subprocess.run(
        [str(app), "--scenario", str(scenario_path), "--db", str(path), "--grid-step", "0.05",
         "--ik", "query_neighbourhood", "--scheme", scheme, "--sigma", str(sigma),
         "--out", str(out_dir)],
        capture_output=True, text=True, timeout=300, cwd=str(ROOT),
    )
    assert proc.returncode in (0, 4), proc.stderr
    doc = json.loads((out_dir / "plan.json").read_text())
    assert schema_problems(doc) == []

    sc = scene.load_scenario(str(scenario_path))
    db_options = pipeline.DatabaseOptions()
    db_options.path = str(path)
    ctx = pipeline.ScenarioRegionContext(sc, pipeline.load_planning_resources(sc, db_options),
                                     pipeline.RegionIk.QUERY_NEIGHBOURHOOD)
    ro = region.RegionOptions()
    ro.grid_step = 0.05
    ro.trays = sc.target_tray_indices()
    regions = ctx.compute(ro)
    po = pipeline.ScenarioPlanOptions()
    po.scheme = plan.parse_regular_scheme(scheme)
    po.sigma = sigma
    sp = pipeline.plan_scenario(sc, regions, po)
    res = sp  # a ScenarioPlan is its SchemeResult

    g = regions.grid
    assert doc["grid"]["nx"] == g.nx and doc["grid"]["ny"] == g.ny
    assert doc["grid"]["origin"] == pytest.approx([g.origin_x, g.origin_y])
    assert doc["average_robustness"] == pytest.approx(res.average_robustness, abs=1e-12)
    assert doc["static"] == res.static_plan
    kept = [r for r in res.rounds if not (res.static_plan and r.round > 0)]
    assert len(doc["rounds"]) == len(kept)
    for r_doc, r in zip(doc["rounds"], kept):
        mine = json.loads(plan.plan_to_json(
            pipeline.with_scenario_object_indices(r.plan, sp.trays, sp.object_index), -1))
        theirs = r_doc["plan"]
        for key in ("status", "route_exact", "min_stops"):
            assert theirs[key] == mine[key]
        for key in ("start", "goal", "polyline", "route_length"):
            np.testing.assert_allclose(np.array(theirs[key]), np.array(mine[key]), atol=1e-12)
        assert [(t["id"], t["status"]) for t in theirs["trays"]] == [
            (t["id"], t["status"]) for t in mine["trays"]]
        assert len(theirs["stops"]) == len(mine["stops"])
        for s_doc, s in zip(theirs["stops"], mine["stops"]):
            assert s_doc["trays"] == s["trays"] and s_doc["objects"] == s["objects"]
            assert s_doc["position"] == pytest.approx(s["position"], abs=1e-12)
            assert s_doc["inscribed_radius"] == pytest.approx(s["inscribed_radius"], abs=1e-12)
    # Python writes the same plan document (pipeline.plan_document_json) as the app
    mine_doc = json.loads(pipeline.plan_document_json(sc, regions, sp, tool="plan_scenario",
                                                      ik=doc["ik"]))
    assert schema_problems(mine_doc) == []
    for key in ("format_version", "frame_id", "status", "dropped", "trays", "scheme", "static"):
        assert mine_doc[key] == doc[key], key
    assert mine_doc["status"] == pipeline.plan_document_status(sp)
    assert [(s["tray_ids"], s["object_ids"], s["frame_id"]) for s in mine_doc["stops"]] == [
        (s["tray_ids"], s["object_ids"], s["frame_id"]) for s in doc["stops"]]
    for a, b in zip(mine_doc["stops"], doc["stops"]):
        assert [a["x"], a["y"], a["yaw"]] == pytest.approx([b["x"], b["y"], b["yaw"]], abs=1e-12)
    assert pipeline.waypoints_yaml(sc, sp).count("- header: {frame_id: map}") == len(doc["stops"])
    # round 0's tray masks as listed cells
    for t_doc, t in zip(doc["round0_tray_masks"], sp.trays):
        assert t_doc["tray"] == t.tray_id
        if res.scheme == plan.Scheme.REG_ALL:
            both = np.ones(g.size(), np.uint8)
            for m in t.object_masks:
                both &= m
            assert t_doc["cells"] == np.flatnonzero(both).tolist()


def test_grid_shorthand_gives_the_same_plan(app_db, tmp_path, exp1_scenario):
    """paper_exp1 with each tray's twelve object lines written as one `grid:` entry loads to the
    same objects and plan_scenario gives the same plan.json."""
    path, _ = app_db
    lines = exp1_scenario.read_text().splitlines()
    grid_lines, skipping = [], False
    for line in lines:
        if line == "    objects:":
            grid_lines += [line, "      - grid: {rows: 3, columns: 4, pitch: [0.08, 0.09], "
                                 "first: [-0.12, -0.09, 0.025], size: [0.04, 0.06, 0.05]}"]
            skipping = True
            continue
        if skipping and line.startswith("      - {id: o"):
            continue
        skipping = False
        grid_lines.append(line)
    assert len(lines) - len(grid_lines) == 4 * 11
    grid_path = tmp_path / "paper_exp1_grid.yaml"
    grid_path.write_text("\n".join(grid_lines) + "\n")
    a, b = scene.load_scenario(str(exp1_scenario)), scene.load_scenario(str(grid_path))
    for ta, tb in zip(a.trays, b.trays):
        assert [o.id for o in ta.objects] == [o.id for o in tb.objects]
        for oa, ob in zip(ta.objects, tb.objects):
            assert np.array_equal(oa.X_TrayObject, ob.X_TrayObject)
            assert np.array_equal(oa.size, ob.size)
    docs = []
    for name, scenario_path in (("list", exp1_scenario), ("grid", grid_path)):
        out = tmp_path / name
        proc = subprocess.run(
            [str(app_path("plan_scenario")), "--scenario", str(scenario_path), "--db", str(path),
             "--grid-step", "0.05", "--ik", "query_neighbourhood", "--sigma", "0.05",
             "--out", str(out)],
            capture_output=True, text=True, timeout=300, cwd=str(ROOT))
        assert proc.returncode in (0, 4), proc.stderr
        docs.append((out / "plan.json").read_bytes())
    assert docs[0] == docs[1]
    assert json.loads(docs[0])["stops"], "no stop: the comparison would be empty"

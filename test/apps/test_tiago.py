#!/usr/bin/env python3
"""A second robot end to end: TIAGo (PAL Robotics), whose URDF and meshes come from the PyPI wheel
example-robot-data, installed at test time (never committed here).

    test_tiago.py --apps DIR

Checks, on data/robots/tiago/robot.yaml and data/scenarios/tiago_exp1.yaml:
  1. TIAGo's URDF with its STL/COLLADA meshes loads (through the Python bindings, scene.load_robot);
  2. our forward kinematics of the arm (base_footprint -> hand_grasping_frame, torso held at 0.3 m)
     equals Pinocchio's (PyPI `pin`, an independent URDF parser and FK) on 200 random arm
     configurations within 1e-9 m and 1e-9 rad, and so does every arm link's pose;
  3. the committed allowed-collision list equals a fresh run of generate_allowed_collisions;
  4. build_reachability_db builds a coarse database for TIAGo (its JSON line: poses = the joint
     grid's size, voxels > 0);
  5. plan_scenario plans tiago_exp1 with that database (query_refined) and with the analytic IK,
     says on stderr which IK it uses, and writes plan.png; at every stop, each object the plan
     assigns to it has a collision-free IK solution found here independently (Ceres refinement from
     random seeds, checked with the scene's collision test), with the base at the stop;
  6. SRDF: the wheel has no TIAGo SRDF, so on its Panda arm (panda.urdf, panda.srdf, written with
     MoveIt's setup assistant): our SRDF reader gives the pairs Python's ElementTree reads, and
     every pair our generator finds (--srdf-out) is in MoveIt's list with the matching reason
     (adjacent/Adjacent, default/Default); the counts are printed.

Exit 0 pass, 1 fail, 77 skipped (example-robot-data or pin cannot be installed or imported), with
the reason on stderr. Set BASEPLAN_TEST_NO_PIP=1 to skip rather than pip install.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SKIP = 77
PACKAGES = ["example-robot-data==6.0.0", "pin==4.1.0"]
TORSO = 0.3


def locate_share():
    """The cmeel.prefix/share folder holding example-robot-data, or None."""
    import importlib.metadata as md
    try:
        dist = md.distribution("example-robot-data")
    except md.PackageNotFoundError:
        return None
    share = os.path.join(str(dist.locate_file("cmeel.prefix")), "share")
    urdf = os.path.join(share, "example-robot-data/robots/tiago_description/robots/tiago.urdf")
    return share if os.path.isfile(urdf) else None


def dependencies():
    """(share folder, pinocchio module) or exits 77 saying why."""
    share = locate_share()
    try:
        import pinocchio  # noqa: F401
        have_pin = True
    except ImportError:
        have_pin = False
    if (share is None or not have_pin) and not os.environ.get("BASEPLAN_TEST_NO_PIP"):
        proc = subprocess.run([sys.executable, "-m", "pip", "install", "-q"] + PACKAGES,
                              capture_output=True, text=True, timeout=900)
        if proc.returncode != 0:
            print("SKIP: pip install %s failed: %s" % (" ".join(PACKAGES), proc.stderr[-500:]),
                  file=sys.stderr)
            sys.exit(SKIP)
        # The wheels put their modules on sys.path through .pth files, which Python reads only at
        # start-up: start again (once) in a fresh interpreter.
        if not os.environ.get("BASEPLAN_TIAGO_REEXEC"):
            os.environ["BASEPLAN_TIAGO_REEXEC"] = "1"
            sys.stdout.flush()
            sys.stderr.flush()
            os.execv(sys.executable, [sys.executable, os.path.abspath(__file__)] + sys.argv[1:])
        share = locate_share()
    try:
        import pinocchio
    except ImportError as e:
        print("SKIP: pinocchio (PyPI pin) cannot be imported: %s" % e, file=sys.stderr)
        sys.exit(SKIP)
    if share is None:
        print("SKIP: example-robot-data (PyPI) is not installed, or has no tiago.urdf",
              file=sys.stderr)
        sys.exit(SKIP)
    return share, pinocchio


def run(cmd, env, expect=0):
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env)
    if proc.returncode != expect:
        raise AssertionError("%s exited %d (expected %d):\n%s" %
                             (" ".join(cmd), proc.returncode, expect, proc.stderr[-3000:]))
    return proc


def check_fk(bp, pin, np, scenario_path, urdf):
    sc = bp.scene.load_scenario(scenario_path)
    model = bp.scene.load_robot(sc.robot, scenario_path)
    assert model.arm_joint_names == ["arm_%d_joint" % i for i in range(1, 8)], model.arm_joint_names
    meshes = sum(1 for link in model.links for s in link.collision
                 if s.kind == bp.robot.CollisionShape.Kind.MESH)
    assert meshes >= 20, "expected TIAGo's collision meshes to load, got %d mesh shapes" % meshes
    pm = pin.buildModelFromUrdf(urdf)
    pd = pm.createData()
    held = dict(sc.robot.joint_values)
    held[sc.robot.torso_joint] = sc.robot.torso_height
    lo, hi = np.array(model.arm_lower), np.array(model.arm_upper)
    rng = np.random.default_rng(16)
    arm_links = ["arm_%d_link" % i for i in range(1, 8)] + [model.links[model.tip_link].name]
    worst_p = worst_r = 0.0
    n = 200
    for _ in range(n):
        q = lo + (hi - lo) * rng.random(len(lo))
        qp = pin.neutral(pm)
        for name, value in list(zip(model.arm_joint_names, q)) + list(held.items()):
            j = pm.getJointId(name)
            qp[pm.idx_qs[j]] = value
        pin.framesForwardKinematics(pm, pd, qp)
        data = bp.robot.forward_kinematics(model, q)
        tip = np.array(bp.robot.tip_pose(model, q))
        for name in arm_links:
            ours = np.array(data.X_RootLink[model.link_index(name)])
            if name == arm_links[-1]:
                assert np.allclose(ours, tip, atol=1e-12), "tip_pose differs from the link pose"
            ref = pd.oMf[pm.getFrameId(name)]  # root of Pinocchio's world: base_footprint
            worst_p = max(worst_p, float(np.linalg.norm(ours[:3, 3] - ref.translation)))
            # Rotation: the angle of ours^T ref, from its skew part (arccos of the trace loses
            # half the digits near 0).
            R = ours[:3, :3].T @ ref.rotation
            w = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
            worst_r = max(worst_r, float(np.arcsin(min(1.0, np.linalg.norm(w)))))
            assert np.trace(R) > 0, "rotation error above pi/2 at %s" % name
    print("FK vs Pinocchio: %d configurations, %d links each: max position error %.3g m, max "
          "rotation error %.3g rad" % (n, len(arm_links), worst_p, worst_r))
    assert worst_p <= 1e-9 and worst_r <= 1e-9, (worst_p, worst_r)
    return sc, model


def check_stops(bp, np, sc, model, plan):
    """Each stop's objects: a collision-free IK solution at the stop, found independently."""
    ac = bp.scene.AllowedCollisions.load(sc.robot.allowed_collisions, model)
    options = bp.scene.CollisionOptions()
    checker = bp.scene.CollisionScene(model, sc, ac, options)
    grasps = bp.scene.model_based_grasps(sc)
    lo, hi = np.array(model.arm_lower), np.array(model.arm_upper)
    rng = np.random.default_rng(7)
    checked = 0
    for stop in plan["stops"]:
        x, y = stop["position"]
        for tray_index, objects in zip(stop["trays"], stop["objects"]):
            tray = sc.trays[tray_index]
            X_MapBase = np.eye(4)
            c, s = np.cos(tray.base_yaw()), np.sin(tray.base_yaw())
            X_MapBase[:2, :2] = [[c, -s], [s, c]]
            X_MapBase[:2, 3] = [x, y]
            X_MapBase[2, 3] = sc.robot.base_height
            for o in objects:
                g_index = sc.global_object_index(tray_index, o)
                X_MapObject = np.array(tray.X_MapTray) @ np.array(tray.objects[o].X_TrayObject)
                found = False
                for grasp in grasps[g_index].grasps:
                    T = np.linalg.inv(X_MapBase) @ X_MapObject @ np.array(grasp.X_ObjectGrasp)
                    for _ in range(60):
                        r = bp.ik.refine_ik(model, T, lo + (hi - lo) * rng.random(len(lo)),
                                            bp.ik.RefineOptions())
                        if r.converged and checker.is_arm_collision_free(
                                X_MapBase, r.q, g_index, grasp.opening_width):
                            found = True
                            break
                    if found:
                        break
                assert found, "stop %s: no collision-free IK found for %s/%s" % (
                    stop["position"], tray.id, tray.objects[o].id)
                checked += 1
    print("stops: %d, objects verified reachable and collision-free at their stop: %d" %
          (len(plan["stops"]), checked))
    assert checked > 0


def check_srdf(bp, share, apps, env, out):
    import xml.etree.ElementTree as ET
    panda = os.path.join(share, "example-robot-data/robots/panda_description")
    urdf = os.path.join(panda, "urdf/panda.urdf")
    theirs_path = os.path.join(panda, "srdf/panda.srdf")
    description = os.path.join(out, "panda_robot.yaml")
    with open(description, "w") as f:
        f.write("root_link: panda_link0\ntip_link: panda_hand\ntorso_joint: ''\n")
    settings = bp.scene.RobotSettings()
    settings.urdf = urdf
    settings.root_link = "panda_link0"
    settings.tip_link = "panda_hand"
    settings.torso_joint = ""
    model = bp.scene.load_robot(settings, "panda")

    def et_pairs(path):
        root = ET.parse(path).getroot()
        return {tuple(sorted((e.get("link1"), e.get("link2")))): e.get("reason")
                for e in root.iter("disable_collisions")}

    theirs = et_pairs(theirs_path)
    read = bp.scene.load_srdf_allowed_collisions(theirs_path, model)
    assert {(p.a, p.b): p.reason for p in read.pairs} == theirs, "SRDF reader differs"
    ours_path = os.path.join(out, "panda_ours.srdf")
    proc = run([os.path.join(apps, "generate_allowed_collisions"), "--urdf", urdf, "--robot",
                description, "--srdf-out", ours_path, "--force"], env)
    ours = et_pairs(ours_path)
    common = set(ours) & set(theirs)
    print("SRDF (Panda): generator %s; MoveIt's %d pairs, ours %d, in common %d, only MoveIt's %d "
          "(reasons %s), only ours %d" % (
              proc.stdout.strip(), len(theirs), len(ours), len(common), len(set(theirs) - set(ours)),
              sorted({theirs[k] for k in set(theirs) - set(ours)}), len(set(ours) - set(theirs))))
    assert set(ours) <= set(theirs), sorted(set(ours) - set(theirs))
    for k in common:
        assert theirs[k].lower() == ours[k], (k, theirs[k], ours[k])
    assert any(r == "adjacent" for r in ours.values())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--apps", required=True)
    ap.add_argument("--keep", help="write the outputs into this folder (kept)")
    args = ap.parse_args()
    share, pin = dependencies()
    import numpy as np
    import baseplan as bp

    env = dict(os.environ)
    env["BASEPLAN_PACKAGE_PATH"] = share
    os.environ["BASEPLAN_PACKAGE_PATH"] = share
    urdf = os.path.join(share, "example-robot-data/robots/tiago_description/robots/tiago.urdf")
    description = os.path.join(ROOT, "data/robots/tiago/robot.yaml")
    scenario = os.path.join(ROOT, "data/scenarios/tiago_exp1.yaml")
    apps = args.apps

    sc, model = check_fk(bp, pin, np, scenario, urdf)

    with tempfile.TemporaryDirectory() as tmp:
        out = args.keep or tmp
        os.makedirs(out, exist_ok=True)
        # 3. The committed allowed-collision list is what the generator gives now.
        fresh = os.path.join(out, "allowed_collisions.yaml")
        proc = run([os.path.join(apps, "generate_allowed_collisions"), "--urdf", urdf, "--robot",
                    description, "--torso", str(TORSO), "--out", fresh, "--force"], env)
        print("generate_allowed_collisions:", proc.stdout.strip())
        committed = bp.scene.AllowedCollisions.load(sc.robot.allowed_collisions, model)
        generated = bp.scene.AllowedCollisions.load(fresh, model)
        key = lambda L: sorted((p.a, p.b, p.reason) for p in L.pairs)  # noqa: E731
        assert key(committed) == key(generated), "data/robots/tiago/allowed_collisions.yaml is stale"

        # 4. The reachability database.
        db = os.path.join(out, "tiago.db")
        proc = run([os.path.join(apps, "build_reachability_db"), "--urdf", urdf, "--robot",
                    description, "--torso", str(TORSO), "--step", "0.6", "--xyz-res", "0.2",
                    "--rpy-res", "0.5", "--out", db, "--quiet", "--force"], env)
        line = json.loads(proc.stdout.strip().splitlines()[-1])
        print("build_reachability_db:", proc.stdout.strip().splitlines()[-1])
        grid = bp.reach.JointGrid.for_model(model, 0.6)
        assert line["poses"] == grid.size(), (line["poses"], grid.size())
        assert line["poses"] > 1000 and line["voxels"] > 100 and line["bytes"] > 0, line

        # 5. Plans, with the database's IK and with the analytic one.
        for ik, extra in (("query_refined", ["--db", db, "--db-step", "0.6", "--db-xyz", "0.2",
                                             "--db-rpy", "0.5"]), ("analytic", [])):
            folder = os.path.join(out, "plan_" + ik)
            proc = run([os.path.join(apps, "plan_scenario"), "--scenario", scenario, "--out",
                        folder, "--force", "--no-cache", "--grid-step", "0.05", "--threads", "2",
                        "--ik", ik] + extra, env)
            ik_lines = [l for l in proc.stderr.splitlines() if l.startswith("IK:")]
            assert ik_lines and ik_lines[0].startswith("IK: " + ik), (ik, proc.stderr[-2000:])
            print(ik_lines[0])
            with open(os.path.join(folder, "plan.json")) as f:
                plan = json.load(f)
            assert plan["status"] == "planned", plan["status"]
            assert os.path.getsize(os.path.join(folder, "plan.png")) > 1000
            print("plan_scenario --ik %s: %s, %d stops at %s, route %.3f m, regions %.2f s" % (
                ik, plan["status"], len(plan["stops"]),
                [[round(v, 3) for v in s["position"]] for s in plan["stops"]],
                plan["route_length"], json.loads(proc.stdout.strip().splitlines()[-1])["regions_s"]))
            covered = sorted((t, o) for s in plan["stops"] for t, objs in zip(s["trays"], s["objects"])
                             for o in objs)
            wanted = sorted((t, o) for t in sc.target_tray_indices()
                            for o in sc.trays[t].target_indices())
            assert covered == wanted, (covered, wanted)
            check_stops(bp, np, sc, model, plan)
        check_srdf(bp, share, apps, env, out)
    print("PASS")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except AssertionError as e:
        print("FAIL: %s" % e, file=sys.stderr)
        sys.exit(1)

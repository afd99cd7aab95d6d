#!/usr/bin/env python3
"""plan_session on a session built from real depth captures (issue 15, item 6).

    check_real_capture_session.py --apps DIR [--keep OUT]

The three PhoXi captures of a bin of household objects in <repository>/../shared/data/depth
(gqcnn_phoxi_*_depth_*.npy, 516 x 386 float32 metres, 0 = no data; phoxi.intr, autolab JSON
intrinsics; phoxi_to_world.tf, the camera's pose in the calibration's world frame; see the README
there) become, in a temporary folder, one session with three random bins, one capture each:

  - phoxi.intr is converted here to our camera_info YAML (camera_matrix, zero distortion);
  - the session states `graspability: {levels: 10}` (the heaps are deeper than the default 5 cm);
  - no tag is in view, so each bin's pose is stated in the session (`pose:`). The bin in the
    calibration's world frame W was measured from the captures (floor at z = -0.006 m, inner floor
    x in [0.19, 0.59] m, y in [-0.29, 0.30] m, the near wall at x = 0.155-0.177 m up to z = 0.14 m):
    a 0.64 x 0.45 m bin, walls 0.02 m, its floor centre at W (0.39, 0.0025, -0.006), its length
    along W's y axis (graspability_overlay --tf, which finds the bin from the capture alone, finds
    its floor at -0.0066 m and its rim at 0.1425 m). Each bin stands on a bench in the Map frame;
    its camera pose is X_MapCamera = X_MapTray X_WTray^-1 X_WCamera.

It runs plan_session (analytic IK, no database) and checks:
  - the stated poses agree with the captures: at least 97 % of the valid pixels, taken to the tray
    frame, lie in the bin's footprint and below its rim (a wrong pose or camera composition puts
    them elsewhere);
  - exit 0; stdout is one JSON line; plan.json validates against docs/schema/plan.schema.json;
  - every bin was perceived from its stated pose (localised_by session_pose, no tag detections)
    and grasps were found in each real capture;
  - every target bin is served by a stop of plan.json, or its entry says why not (status and
    reason) and report.html names it with that reason; a drop makes the status partial;
  - report.html renders in chromium (every image loads, one stop row per stop), when chromium is
    installed.

Exit 0 pass, 1 fail, 77 skipped, only when <repository>/../shared/data/depth is absent (or
jsonschema is not installed), with the reason on stderr. --keep OUT copies the session and
plan_session's output folder to OUT (for screenshots).
"""
import argparse
import array
import ast
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DEPTH = os.path.join(os.path.dirname(ROOT), "shared", "data", "depth")
CAPTURES = ["gqcnn_phoxi_dexnet4_depth_0.npy", "gqcnn_phoxi_dexnet4_depth_3.npy",
            "gqcnn_phoxi_fcgqcnn_depth_1.npy"]
SKIP = 77
sys.path.insert(0, HERE)

# The bin in the calibration's world frame W (measured from the captures, see above).
BIN_SIZE = (0.64, 0.45, 0.156)  # outer length (tray x), width (tray y), height [m]
BIN_WALL, BIN_FLOOR = 0.02, 0.01
BIN_IN_W = (0.39, 0.0025, -0.006, -math.pi / 2)  # floor centre x, y, z, yaw [m, rad]
# The heaps are about 10 cm deep: cut planes 1 cm apart down to 10 cm below the top (the default
# 5 levels find no grasp in depth_0 and fcgqcnn depth_1: graspability_overlay --tf
# phoxi_to_world.tf --levels 5 gives 0, 7 and 0 grasps; --levels 10 gives 7, 7 and 7).
GRASP_LEVELS = 10
# Where the three bins stand in the Map frame (on the bench, the robot on their -x side).
BIN_MAP_Y = (-0.75, 0.0, 0.75)
BIN_MAP_X, BIN_MAP_Z = 0.63, 0.56


# --- small rigid-transform helpers (4x4 as nested lists) ---
def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def rz(yaw, t):
    c, s = math.cos(yaw), math.sin(yaw)
    return [[c, -s, 0, t[0]], [s, c, 0, t[1]], [0, 0, 1, t[2]], [0, 0, 0, 1]]


def inverse(x):
    r = [[x[j][i] for j in range(3)] for i in range(3)]
    t = [-sum(r[i][k] * x[k][3] for k in range(3)) for i in range(3)]
    return [r[0] + [t[0]], r[1] + [t[1]], r[2] + [t[2]], [0, 0, 0, 1]]


def orthonormal(r):
    """Gram-Schmidt on the rows of a nearly orthonormal 3x3 (the .tf file has six digits)."""
    def norm(v):
        n = math.sqrt(sum(c * c for c in v))
        return [c / n for c in v]
    x = norm(r[0])
    y = [r[1][i] - sum(r[1][k] * x[k] for k in range(3)) * x[i] for i in range(3)]
    y = norm(y)
    z = [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]
    return [x, y, z]


def pose6(x):
    """[x, y, z, roll, pitch, yaw] with R = Rz(yaw) Ry(pitch) Rx(roll) (our YAML pose form)."""
    pitch = -math.asin(max(-1.0, min(1.0, x[2][0])))
    roll = math.atan2(x[2][1], x[2][2])
    yaw = math.atan2(x[1][0], x[0][0])
    return [x[0][3], x[1][3], x[2][3], roll, pitch, yaw]


def read_tf(path):
    """autolab RigidTransform text: from-frame, to-frame, translation, three rotation rows."""
    with open(path) as f:
        lines = [l.split() for l in f if l.strip()]
    t = [float(v) for v in lines[2]]
    r = orthonormal([[float(v) for v in row] for row in lines[3:6]])
    return [r[0] + [t[0]], r[1] + [t[1]], r[2] + [t[2]], [0, 0, 0, 1]], lines[0][0], lines[1][0]


def read_npy(path):
    """(rows, cols, float32 values) of a little-endian float32 C-order .npy of shape (H, W[, 1])."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:6] != b"\x93NUMPY":
        raise AssertionError("%s: not a .npy file" % path)
    hlen = int.from_bytes(data[8:10], "little")
    header = ast.literal_eval(data[10:10 + hlen].decode("latin1"))
    if header["descr"] != "<f4" or header["fortran_order"]:
        raise AssertionError("%s: header %s" % (path, header))
    shape = header["shape"]
    values = array.array("f")
    values.frombytes(data[10 + hlen:])
    return shape[0], shape[1], values


def camera_info_yaml(intr):
    """Our camera_info YAML from autolab's CameraIntrinsics JSON (no distortion given there)."""
    return ("# %s, converted from autolab's phoxi.intr\n"
            "image_width: %d\nimage_height: %d\ncamera_name: %s\n"
            "camera_matrix: {rows: 3, cols: 3, data: [%r, %r, %r, 0.0, %r, %r, 0.0, 0.0, 1.0]}\n"
            "distortion_model: plumb_bob\n"
            "distortion_coefficients: {rows: 1, cols: 5, data: [0.0, 0.0, 0.0, 0.0, 0.0]}\n"
            % (intr["_frame"], intr["_width"], intr["_height"], intr["_frame"], intr["_fx"],
               intr["_skew"], intr["_cx"], intr["_fy"], intr["_cy"]))


def fmt(v):
    return "[" + ", ".join("%.12g" % c for c in v) + "]"


def build_session(folder):
    """Writes the session; returns (bins: [(tray id, X_MapTray, X_MapCamera, capture)], intr)."""
    with open(os.path.join(DEPTH, "phoxi.intr")) as f:
        intr = json.load(f)
    X_WCamera, frame_from, frame_to = read_tf(os.path.join(DEPTH, "phoxi_to_world.tf"))
    if frame_from != intr["_frame"] or frame_to != "world":
        raise AssertionError("phoxi_to_world.tf maps %s to %s" % (frame_from, frame_to))
    X_WTray = rz(BIN_IN_W[3], BIN_IN_W[:3])
    os.makedirs(folder)
    with open(os.path.join(folder, "phoxi.yaml"), "w") as f:
        f.write(camera_info_yaml(intr))
    bins, trays, recordings = [], [], []
    for k, (capture, y) in enumerate(zip(CAPTURES, BIN_MAP_Y)):
        tray_id = "bin%d" % (k + 1)
        X_MapTray = rz(-math.pi / 2, (BIN_MAP_X, y, BIN_MAP_Z))
        X_MapCamera = matmul(matmul(X_MapTray, inverse(X_WTray)), X_WCamera)
        os.makedirs(os.path.join(folder, tray_id))
        shutil.copyfile(os.path.join(DEPTH, capture), os.path.join(folder, tray_id, capture))
        trays.append("  - {id: %s, pose: %s, size: %s, wall_thickness: %r, floor_thickness: %r}"
                     % (tray_id, fmt(pose6(X_MapTray)), fmt(BIN_SIZE), BIN_WALL, BIN_FLOOR))
        recordings.append(
            "  - tray: %s\n    placement: random\n    pose: %s\n    depth_frames:\n"
            "      - {image: %s/%s, intrinsics: phoxi.yaml, camera_pose: %s}"
            % (tray_id, fmt(pose6(X_MapTray)), tray_id, capture, fmt(pose6(X_MapCamera))))
        bins.append((tray_id, X_MapTray, X_MapCamera, capture))
    with open(os.path.join(folder, "scenario.yaml"), "w") as f:
        f.write("# Three bins on a bench, each holding the heap of one real PhoXi capture.\n"
                "name: real_phoxi_bins\n"
                "robot:\n  urdf: %s\n  allowed_collisions: %s\n  torso_height: 0.38\n"
                "tables:\n  - {id: bench, pose: [0.74, 0.0, 0.55], size: [0.7, 2.4], leg: 0.05}\n"
                "trays:\n%s\nstart: [-0.8, -1.6, 0.0]\ngoal: [-0.8, 1.6, 0.0]\nsigma: 0.1\n"
                % (os.path.join(ROOT, "data", "robots", "fetch", "fetch.urdf"),
                   os.path.join(ROOT, "data", "robots", "fetch", "allowed_collisions.yaml"),
                   "\n".join(trays)))
    with open(os.path.join(folder, "session.yaml"), "w") as f:
        f.write("# Real PhoXi captures (../shared/data/depth), bin poses stated (no tag in view).\n"
                "name: real_phoxi\nallow_absolute_paths: true\nscenario: scenario.yaml\n"
                "graspability: {levels: %d, level_step: 0.01}\n"
                "recordings:\n%s\n" % (GRASP_LEVELS, "\n".join(recordings)))
    return bins, intr


def pose_agrees_with_capture(X_MapTray, X_MapCamera, intr, capture):
    """Fraction of the capture's valid pixels that lie, in the stated tray frame, inside the bin's
    footprint (2 cm slack) and between 2 cm below its floor and 2 cm above its rim."""
    rows, cols, depth = read_npy(os.path.join(DEPTH, capture))
    if (rows, cols) != (intr["_height"], intr["_width"]):
        raise AssertionError("%s is %d x %d, the intrinsics %d x %d" % (
            capture, cols, rows, intr["_width"], intr["_height"]))
    X = matmul(inverse(X_MapTray), X_MapCamera)
    fx, fy, cx, cy = intr["_fx"], intr["_fy"], intr["_cx"], intr["_cy"]
    hx, hy, top = BIN_SIZE[0] / 2 + 0.02, BIN_SIZE[1] / 2 + 0.02, BIN_SIZE[2] - BIN_FLOOR + 0.02
    inside = valid = 0
    for v in range(0, rows, 2):
        for u in range(0, cols, 2):
            z = depth[v * cols + u]
            if not z > 0:
                continue
            valid += 1
            p = ((u - cx) * z / fx, (v - cy) * z / fy, z)
            q = [sum(X[i][k] * p[k] for k in range(3)) + X[i][3] for i in range(3)]
            inside += abs(q[0]) <= hx and abs(q[1]) <= hy and -0.02 <= q[2] <= top
    return inside / valid if valid else 0.0


def check(apps, work, keep):
    try:
        from validate_json import validate
    except ImportError as e:
        print("SKIPPED: %s (the Python package jsonschema is needed)" % e, file=sys.stderr)
        return SKIP
    failures = []
    folder = os.path.join(work, "real_phoxi")
    bins, intr = build_session(folder)
    for tray_id, X_MapTray, X_MapCamera, capture in bins:
        fraction = pose_agrees_with_capture(X_MapTray, X_MapCamera, intr, capture)
        print("%s (%s): %.1f %% of the valid pixels in the stated bin" % (
            tray_id, capture, 100 * fraction), file=sys.stderr)
        # 98.8-98.9 % at the stated poses; 0.3 rad of yaw off gives 94.5 %, 5 cm too low 91.3 %,
        # 10 cm along the bin 74.2 % (depth_0).
        if fraction < 0.97:
            failures.append("%s: only %.1f %% of %s's valid pixels lie in the bin at its stated "
                            "pose" % (tray_id, 100 * fraction, capture))

    out = os.path.join(work, "plan")
    env = dict(os.environ, BASEPLAN_CACHE_DIR=os.path.join(work, "cache"))
    proc = subprocess.run([os.path.join(apps, "plan_session"), folder, "--out", out,
                           "--grid-step", "0.05", "--no-cache", "--quiet"],
                          capture_output=True, text=True, timeout=900, env=env)
    if proc.returncode != 0:
        failures.append("plan_session exited %d: %s" % (proc.returncode, proc.stderr[-3000:]))
        return report(failures)
    lines = proc.stdout.strip().splitlines()
    if len(lines) != 1:
        failures.append("stdout is not one line: %r" % proc.stdout[:500])
    summary = json.loads(lines[-1])
    with open(os.path.join(ROOT, "docs", "schema", "plan.schema.json")) as f:
        schema = json.load(f)
    with open(os.path.join(out, "plan.json")) as f:
        doc = json.load(f)
    for p in validate(doc, schema):
        failures.append("plan.json: %s" % p)
    if summary.get("status") != doc["status"]:
        failures.append("stdout status %s, plan.json %s" % (summary.get("status"), doc["status"]))

    # Perception: every bin from its stated pose, grasps in every real capture.
    perceived = {t["tray"]: t for t in doc.get("perception", [])}
    for tray_id, _, _, capture in bins:
        t = perceived.get(tray_id)
        if t is None:
            failures.append("%s: not in plan.json's perception" % tray_id)
            continue
        if not t["ok"] or t.get("localised_by") != "session_pose" or t["tags_detected"] != 0:
            failures.append("%s: perception %s" % (tray_id, t))
        if len(t.get("grasps_per_capture", [])) != 1 or t["grasps_per_capture"][0] <= 0:
            failures.append("%s: no grasp found in the real capture %s (%s)" % (
                tray_id, capture, t.get("grasps_per_capture")))
        if t["targets"] <= 0:
            failures.append("%s: no grasp group" % tray_id)
        print("%s: %s grasps in %s, %d grasp groups" % (
            tray_id, t.get("grasps_per_capture"), capture, t["targets"]), file=sys.stderr)

    # Every target bin is served by a stop, or plan.json and the report say why not.
    served = {tid for stop in doc["stops"] for tid in stop["tray_ids"]}
    with open(os.path.join(out, "report.html"), encoding="utf-8") as f:
        page = f.read()
    for entry in doc["trays"]:
        if not entry["target"]:
            continue
        tid = entry["id"]
        if tid in served:
            if not entry["served"] or entry["status"] != "served":
                failures.append("%s: served by a stop but its entry says %s" % (tid, entry))
            continue
        if entry["served"] or entry["status"] == "served" or not entry.get("reason"):
            failures.append("%s: served by no stop, entry %s" % (tid, entry))
        row = re.search(r"<tr><td>%s</td>.*?</tr>" % re.escape(tid), page, re.S)
        if not row or entry["reason"][:40] not in row.group(0):
            failures.append("%s: report.html does not say why it is not served" % tid)
    drops = [d for d in doc["dropped"]]
    for d in drops:  # the report names every dropped grasp group
        for oid in d.get("object_ids", []):
            if oid not in page:
                failures.append("report.html does not name the dropped %s" % oid)
    if drops and doc["status"] != "partial":
        failures.append("%d drops but status %s" % (len(drops), doc["status"]))
    if not drops and doc["status"] != "planned":
        failures.append("no drop but status %s" % doc["status"])
    print("status %s, %d stops serving %s, %d drop entries (%s)" % (
        doc["status"], len(doc["stops"]), sorted(served), len(drops),
        ", ".join("%s %s x%d" % (d["kind"], d.get("tray_id", ""), d.get("count", 0))
                  for d in drops)), file=sys.stderr)

    # The report in a real browser (the same check as test_report_in_browser).
    import check_written_outputs as cwo
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium:
        failures += cwo.check_report_in_browser(chromium, out, doc, "real_phoxi", work)
    else:
        print("note: chromium is not installed; report.html not rendered", file=sys.stderr)

    if keep:
        if os.path.exists(keep):
            shutil.rmtree(keep)
        os.makedirs(keep)
        shutil.copytree(folder, os.path.join(keep, "session"))
        shutil.copytree(out, os.path.join(keep, "plan"))
    return report(failures)


def report(failures):
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--apps", required=True, help="folder of the built apps")
    parser.add_argument("--keep", help="copy the session and the output here")
    args = parser.parse_args()
    missing = [c for c in CAPTURES + ["phoxi.intr", "phoxi_to_world.tf"]
               if not os.path.isfile(os.path.join(DEPTH, c))]
    if not os.path.isdir(DEPTH):
        print("SKIPPED: %s is absent (the real captures live beside the repository, in "
              "../shared/data/depth)" % DEPTH, file=sys.stderr)
        return SKIP
    if missing:  # the folder is there but incomplete: a failure, not a skip
        print("FAIL: %s lacks %s" % (DEPTH, ", ".join(missing)), file=sys.stderr)
        return 1
    work = tempfile.mkdtemp(prefix="baseplan_real_capture_")
    try:
        return check(args.apps, work, args.keep)
    except AssertionError as e:
        print("FAIL: %s" % e, file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

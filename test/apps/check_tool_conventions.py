#!/usr/bin/env python3
"""Every tool of apps/ keeps the same conventions (issue 15, item 4), checked by running it:

  help     --help exits 0, shows an "Example:" line starting with the tool's name, and states the
           exit codes 0, 1, 2, 3 and 4 (apps/cli/cli.h);
  usage    an unknown option exits 2;
  missing  a missing input file exits 3 and the message names the file;
  bad      an input file with bad content exits 3 and the message names the file;
  no plan  where an input has no solution (the coarse database's plan, a depth frame whose points
           are collinear, so that it has no plane), exit 4 with the reason on stderr, even with
           --quiet, and no line there but the tool's own ("<tool>: ...") and warnings;
  quiet    a small successful run with --quiet exits 0 with nothing on stderr (a line with
           "warning:" is allowed: warnings are not silenced);
  stdout   stdout of that run, and of the same run without --quiet, is one JSON document or empty
           (human text goes to stderr);
  readme   the README's tool table has a row for the tool whose example is the --help example;
  ik       the tools with --ik offer the same choices (those of compute_regions);
  database the tools that plan say on stderr which database they use ("database: <file>" with
           --db, "database: not loaded" when the IK needs none).

    check_tool_conventions.py --apps DIR --source DIR [--table FILE]

Prints the tool x check table (and writes it as Markdown to --table). Exits 1 when a check fails.
The runs write only into a temporary folder; BASEPLAN_CACHE_DIR points into it, so the user's
region and database cache is neither read nor written.
"""
import argparse
import json
import re
import os
import shutil
import struct
import subprocess
import sys
import tempfile

TOOLS = ["build_reachability_db", "query_reachability", "compute_regions", "plan_scenario",
         "plan_session", "random_schemes", "tray_design", "record_session", "fit_cuboids",
         "graspability_overlay", "generate_allowed_collisions"]
CHECKS = ["help", "readme", "usage", "missing", "bad", "no plan", "quiet", "stdout", "database",
          "ik"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--apps", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--table")
    args = ap.parse_args()
    src = os.path.abspath(args.source)
    tmp = tempfile.mkdtemp(prefix="tool_conventions_")
    env = dict(os.environ, BASEPLAN_CACHE_DIR=os.path.join(tmp, "cache"))
    try:
        return run_all(os.path.abspath(args.apps), src, tmp, env, args.table)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def write_npy_float32(path, rows):
    """rows (a list of equal-length lists) as a little-endian float32 .npy file (format 1.0)."""
    header = "{'descr': '<f4', 'fortran_order': False, 'shape': (%d, %d), }" % (len(rows),
                                                                              len(rows[0]))
    header += " " * (63 - (10 + len(header)) % 64) + "\n"  # the data starts at a multiple of 64
    with open(path, "wb") as f:
        f.write(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode("latin1"))
        for row in rows:
            f.write(struct.pack("<%df" % len(row), *row))


def run_all(apps, src, tmp, env, table_path):
    def S(p):
        return os.path.join(src, p)

    def T(p):
        return os.path.join(tmp, p)

    urdf = S("data/robots/fetch/fetch.urdf")
    exp1 = S("data/scenarios/paper_exp1.yaml")
    regular = S("data/sessions/demo_regular")
    rand = S("data/sessions/demo_random")
    db = T("db.bpdb")
    missing = T("no_such_dir/missing_input")
    bad_yaml = T("bad_input.yaml")
    with open(bad_yaml, "w") as f:
        f.write("{ this is: [not closed\n")
    bad_bin = T("bad_input.bin")
    with open(bad_bin, "wb") as f:
        f.write(b"not a database, not an image, not a URDF\n" * 4)
    bad_session = T("bad_session")
    os.makedirs(bad_session)
    shutil.copy(bad_yaml, os.path.join(bad_session, "session.yaml"))
    grid = ["--grid-step", "0.05"]
    collinear_depth = T("collinear.npy")
    write_npy_float32(collinear_depth, [[1.0 if v == 24 else float("nan") for u in range(64)]
                                        for v in range(48)])

    # tool: (a successful small run, its input replaced by a missing and a bad file, the option or
    # position of that input is given as a function of the path)
    runs = {
        "build_reachability_db": dict(
            ok=["--urdf", urdf, "--torso", "0.38", "--step", "1.0", "--xyz-res", "0.3",
                "--rpy-res", "1.0",
                "--out", db],
            bad=lambda p: ["--urdf", p, "--out", T("x.bpdb")], bad_file=bad_bin),
        "query_reachability": dict(
            ok=["--db", db, "--pose", "0.7", "0", "0.9", "0", "0", "0"],
            bad=lambda p: ["--db", p, "--pose", "0.7", "0", "0.9", "0", "0", "0"],
            bad_file=bad_bin),
        "compute_regions": dict(
            ok=["--scenario", exp1, "--out", T("regions")] + grid,
            bad=lambda p: ["--scenario", p, "--out", T("regions_bad")], bad_file=bad_yaml,
            db_run=["--scenario", exp1, "--out", T("regions_db"), "--ik", "query", "--db", db,
                    "--no-cache"] + grid),
        "plan_scenario": dict(
            ok=["--scenario", exp1, "--out", T("plan")] + grid,
            bad=lambda p: ["--scenario", p, "--out", T("plan_bad")], bad_file=bad_yaml,
            db_run=["--scenario", exp1, "--out", T("plan_db"), "--ik", "query", "--db", db,
                    "--no-cache"] + grid,
            no_plan=["--scenario", exp1, "--out", T("plan_none"), "--ik", "query", "--db", db,
                     "--no-cache"] + grid),
        "plan_session": dict(
            ok=[regular, "--out", T("session_plan")] + grid,
            bad=lambda p: [p, "--out", T("session_bad")], bad_file=bad_session,
            no_plan=[regular, "--out", T("session_none"), "--ik", "query", "--db", db,
                     "--no-cache"] + grid),
        # A 0.1 m grid: its regions are recomputed per capture (3.6 s at 0.05 m in Release,
        # 130 s under ASan).
        "random_schemes": dict(
            ok=["--scenario", exp1, "--levels", "1", "--captures", "1", "--out",
                T("random"), "--grid-step", "0.1"],
            bad=lambda p: ["--scenario", p, "--out", T("random_bad")], bad_file=bad_yaml),
        "tray_design": dict(
            ok=["--scenario", exp1, "--tray", "tray1", "--from", "0.5", "--to", "0.6", "--step",
                "0.1"] + grid,
            bad=lambda p: ["--scenario", p], bad_file=bad_yaml),
        "record_session": dict(
            ok=["--scenario", os.path.join(regular, "scenario.yaml"), "--out", T("recorded")],
            bad=lambda p: ["--scenario", p, "--out", T("recorded_bad")], bad_file=bad_yaml),
        "fit_cuboids": dict(
            ok=["--depth", os.path.join(regular, "tray1/depth_0.png"), "--intrinsics",
                os.path.join(regular, "camera.yaml"), "--min-pixels", "300", "--region", "1.0"],
            bad=lambda p: ["--depth", p, "--intrinsics", os.path.join(regular, "camera.yaml")],
            bad_file=bad_bin,
            # Depth only along one image row: its points are collinear, so there is no plane.
            no_plan=["--depth", collinear_depth, "--width", "64", "--height", "48", "--fx",
                     "60", "--fy", "60", "--cx", "31.5", "--cy", "23.5"]),
        "graspability_overlay": dict(
            ok=["--depth", os.path.join(rand, "bin1/depth_0.png"), "--intrinsics",
                os.path.join(rand, "camera.yaml"), "--out", T("grasps.png")],
            bad=lambda p: ["--depth", os.path.join(rand, "bin1/depth_0.png"), "--intrinsics", p,
                           "--out", T("grasps_bad.png")], bad_file=bad_yaml),
        "generate_allowed_collisions": dict(
            ok=["--urdf", urdf, "--out", T("allowed.yaml"), "--samples", "200"],
            bad=lambda p: ["--urdf", p, "--out", T("allowed_bad.yaml")], bad_file=bad_bin),
    }
    # The plan_session database line (the session's default: not loaded under analytic) and the
    # "--db" line come from the ok runs without --quiet and the db_run runs.
    uses_db = {"compute_regions", "plan_scenario", "plan_session", "random_schemes",
               "tray_design", "query_reachability"}

    def run(tool, argv, timeout=600):
        p = subprocess.run([os.path.join(apps, tool)] + argv, capture_output=True, text=True,
                           env=env, cwd=tmp, timeout=timeout)
        return p.returncode, p.stdout, p.stderr

    def is_json_or_empty(out):
        if not out.strip():
            return True
        try:
            json.loads(out)
            return True
        except ValueError:
            return False

    with open(S("README.md")) as f:
        readme_rows = [l for l in f.read().splitlines() if l.startswith("| `")]
    ik_choices = {}
    results = {t: {} for t in TOOLS}
    notes = []

    def check(tool, name, ok, why=""):
        results[tool][name] = ok
        if not ok:
            notes.append(f"{tool}: {name}: {why}")

    for tool in TOOLS:  # build_reachability_db first: the others' database
        spec = runs[tool]
        code, out, err = run(tool, ["--help"])
        example = [l.strip() for l in out.splitlines()]
        has_example = "Example:" in example and any(
            example[i - 1] == "Example:" and l.startswith(tool + " ")
            for i, l in enumerate(example) if i > 0)
        codes = all(s in out for s in ["0 success", "1 internal error", "2 bad usage",
                                       "3 bad input", "4 no feasible plan"])
        check(tool, "help", code == 0 and has_example and codes,
              f"exit {code}, example {has_example}, exit codes {codes}")
        ex = next((l for i, l in enumerate(example) if i > 0 and example[i - 1] == "Example:"),
                  None)
        row = [r for r in readme_rows if r.startswith(f"| `{tool}` |")]
        check(tool, "readme", ex is not None and len(row) == 1 and f"`{ex}`" in row[0],
              f"README rows {row!r}, help example {ex!r}")
        ik = [l for l in out.splitlines() if l.strip().startswith("--ik ")]
        if ik:
            m = re.search(r"\{([^}]*)\}", ik[0])
            ik_choices[tool] = sorted(m.group(1).split(",")) if m else ik[0]

        code, out, err = run(tool, ["--no-such-flag"] + spec["ok"])
        check(tool, "usage", code == 2 and err.strip() != "", f"exit {code}: {err.strip()[:200]}")

        code, out, err = run(tool, spec["bad"](missing))
        check(tool, "missing", code == 3 and missing in err, f"exit {code}: {err.strip()[:300]}")
        code, out, err = run(tool, spec["bad"](spec["bad_file"]))
        check(tool, "bad", code == 3 and spec["bad_file"] in err,
              f"exit {code}: {err.strip()[:300]}")

        if "no_plan" in spec:
            code, out, err = run(tool, spec["no_plan"] + ["--quiet"])
            # The reason is the tool's own: no line from a library it uses (PCL prints one line
            # per RANSAC sample on a degenerate depth crop, see library_messages.h).
            foreign = [l for l in err.splitlines()
                       if l.strip() and not l.startswith(tool + ":") and "warning:" not in l]
            check(tool, "no plan", code == 4 and err.strip() != "" and not foreign
                  and is_json_or_empty(out),
                  f"exit {code}, stderr {err.strip()[:200]!r}, not the tool's {foreign[:3]!r}")
        else:
            results[tool]["no plan"] = None

        code, out, err = run(tool, spec["ok"] + ["--quiet"])
        stray = [l for l in err.splitlines() if l.strip() and "warning:" not in l]
        check(tool, "quiet", code == 0 and not stray,
              f"exit {code}, stderr {err.strip()[:300]!r}")
        json_quiet = is_json_or_empty(out)
        # Again without --quiet (the outputs are this tool's previous result, which it replaces):
        # stdout is still JSON or empty, the human text goes to stderr.
        code2, out2, err2 = run(tool, spec["ok"])
        check(tool, "stdout", json_quiet and code2 == 0 and is_json_or_empty(out2),
              f"quiet stdout JSON {json_quiet}; loud exit {code2}, stdout {out2[:200]!r}")

        if tool in uses_db:
            lines = [l.strip() for l in err2.splitlines()]
            said = any(l.startswith("database: ") for l in lines) or any(
                l.startswith("query_reachability: database " + db) for l in lines)
            if "db_run" in spec:
                c3, o3, e3 = run(tool, spec["db_run"])
                said = said and c3 in (0, 4) and any(
                    l.strip().startswith("database: " + db) for l in e3.splitlines())
            check(tool, "database", said, f"stderr {err2.strip()[:300]!r}")
        else:
            results[tool]["database"] = None

    reference = ik_choices.get("compute_regions")
    for tool in TOOLS:
        if tool in ik_choices:
            check(tool, "ik", reference is not None and ik_choices[tool] == reference,
                  f"{ik_choices[tool]!r} vs compute_regions' {reference!r}")
        else:
            results[tool]["ik"] = None

    mark = {True: "yes", False: "**NO**", None: "n/a"}
    table = ["| tool | " + " | ".join(CHECKS) + " |", "|---" * (len(CHECKS) + 1) + "|"]
    for tool in TOOLS:
        table.append(f"| {tool} | " + " | ".join(mark[results[tool].get(c)] for c in CHECKS) +
                     " |")
    print("\n".join(table))
    if table_path:
        with open(table_path, "w") as f:
            f.write("\n".join(table) + "\n")
    for n in notes:
        print("FAIL " + n)
    return 1 if notes else 0


if __name__ == "__main__":
    sys.exit(main())

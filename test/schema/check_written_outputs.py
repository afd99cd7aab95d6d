#!/usr/bin/env python3
"""End-to-end checks of what the tools write, on the bundled data with a coarse database.

    check_written_outputs.py --apps DIR [--outputs OUT] schema
                            every plan.json / regions.json that compute_regions, plan_scenario
                            (all, updateT) and plan_session (demo_regular, demo_random) write
                            validates against docs/schema; the schema refuses damaged copies;
                            waypoints.yaml holds plan.json's stops as poses.
    check_written_outputs.py --apps DIR [--outputs OUT] browser
                            report.html of plan_session and plan_scenario renders in a real browser
                            (chromium --headless): every <img> loads (naturalWidth > 0) and the stop
                            table has one row per stop of plan.json, with its numbers.
    check_written_outputs.py --apps DIR --outputs OUT write
                            runs those tools once into OUT (a folder this script made, or a new
                            one), so that schema and browser can check the same outputs without
                            running the tools again (ctest's fixture: test/schema/CMakeLists.txt).

Without --outputs, schema and browser run the tools they need into a temporary folder. With it,
they read the outputs `write` left in OUT and fail when `write` did not complete there.

Exit 0 pass, 1 fail, 2 bad usage (OUT is not ours), 77 skipped (schema: jsonschema not installed;
browser: chromium absent), with the reason on stderr.
"""
import argparse
import copy
import html.parser
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
SKIP = 77


def run(cmd, expect=(0,)):
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if proc.returncode not in expect:
        raise AssertionError("%s exited %d:\n%s" % (" ".join(cmd), proc.returncode, proc.stderr))
    return proc


OUTPUTS_MARKER = ".check_written_outputs"    # in OUT: this script made the folder
OUTPUTS_COMPLETE = ".check_written_outputs_complete"  # in OUT: `write` finished


class Apps:
    """The tool runs the checks read. written=False: each method runs its tool into `work`.
    written=True: `work` holds what `write` wrote; each method returns the folder it left."""

    def __init__(self, apps, work, written=False):
        self.apps, self.work, self.written = apps, work, written
        self.db = os.path.join(work, "coarse.bpdb")
        if written:
            if not os.path.isfile(os.path.join(work, OUTPUTS_COMPLETE)):
                raise AssertionError("%s: no complete outputs of `write` there (run "
                                     "check_written_outputs.py --outputs %s write first)"
                                     % (work, work))
            return
        # The bundled scenarios and sessions hold the torso at 0.38 m.
        run([self.app("build_reachability_db"), "--step", "0.8", "--xyz-res", "0.2", "--rpy-res",
             "0.5", "--quiet", "--torso", "0.38", "--urdf",
             os.path.join(ROOT, "data", "robots", "fetch", "fetch.urdf"), "--out", self.db])

    def app(self, name):
        return os.path.join(self.apps, name)

    def produce(self, out, cmd, expect=(0,), check_run=None):
        """Runs `cmd` (which writes `out`; `check_run` is called with the finished process) unless
        `write` already did; returns `out`."""
        if self.written:
            if not os.path.isdir(out):
                raise AssertionError("%s: not among the outputs `write` left" % out)
            return out
        proc = run(cmd, expect)
        if check_run:
            check_run(proc)
        return out

    def session(self, name):
        out = os.path.join(self.work, "session_" + name)
        return self.produce(out, [
            self.app("plan_session"), os.path.join(ROOT, "data", "sessions", name),
            "--out", out, "--db", self.db, "--grid-step", "0.05", "--quiet", "--no-cache"],
            expect=(0, 4),  # stdout: the JSON line only
            check_run=lambda proc: json.loads(proc.stdout.strip().splitlines()[-1]))

    def scenario(self, scheme):
        out = os.path.join(self.work, "scenario_" + scheme)
        return self.produce(out, [
            self.app("plan_scenario"), "--scenario",
            os.path.join(ROOT, "data", "scenarios", "paper_exp1.yaml"), "--db", self.db,
            "--grid-step", "0.05", "--scheme", scheme, "--sigma", "0.05", "--out", out],
            expect=(0, 4))

    def regions(self):
        out = os.path.join(self.work, "regions")
        return self.produce(out, [
            self.app("compute_regions"), "--scenario",
            os.path.join(ROOT, "data", "scenarios", "paper_exp1.yaml"), "--db", self.db,
            "--grid-step", "0.05", "--out", out])


def write_outputs(apps_dir, out):
    """`write`: every output schema and browser read, into `out`. Refuses a folder it did not
    make (no marker), so that a mistyped --outputs never deletes someone's data."""
    if os.path.lexists(out):
        if not os.path.isfile(os.path.join(out, OUTPUTS_MARKER)):
            print("--outputs %s: exists and was not made by check_written_outputs.py (no %s); "
                  "expected a new folder or one of ours" % (out, OUTPUTS_MARKER), file=sys.stderr)
            return 2
        shutil.rmtree(out)
    os.makedirs(out)
    open(os.path.join(out, OUTPUTS_MARKER), "w").close()
    apps = Apps(apps_dir, out)
    for name in ("demo_regular", "demo_random"):
        apps.session(name)
    for scheme in ("all", "updateT"):
        apps.scenario(scheme)
    apps.regions()
    open(os.path.join(out, OUTPUTS_COMPLETE), "w").close()
    print("outputs written to %s" % out, file=sys.stderr)
    return 0


def load_yaml(path):
    """The subset of YAML waypoints.yaml uses (block lists and flow maps of numbers/words), read
    without PyYAML: each '- header:' opens a pose; flow maps are parsed as JSON after quoting."""
    poses, cur = [], None
    with open(path) as f:
        for line in f:
            text = line.split("#", 1)[0].rstrip()
            if not text.strip():
                continue
            key, _, value = text.strip().lstrip("- ").partition(":")
            value = value.strip()
            if text.strip().startswith("- "):
                cur = {}
                poses.append(cur)
            if value.startswith("{"):
                quoted = re.sub(r"([A-Za-z_]+):", r'"\1":', value)
                quoted = re.sub(r':\s*([A-Za-z_][A-Za-z_0-9]*)', r': "\1"', quoted)
                cur[key] = json.loads(quoted)
            elif key == "poses" and value == "[]":
                return []
    return poses


def check_schema(apps):
    try:
        import jsonschema  # noqa: F401
    except ImportError:
        print("SKIPPED: the Python package jsonschema is not installed for %s" % sys.executable,
              file=sys.stderr)
        return SKIP
    from validate_json import validate
    schemas = {}
    for name in ("plan", "regions"):
        with open(os.path.join(ROOT, "docs", "schema", name + ".schema.json")) as f:
            schemas[name] = json.load(f)

    folders = [apps.session("demo_regular"), apps.session("demo_random"), apps.scenario("all"),
               apps.scenario("updateT")]
    failures = []
    written = 0
    for folder in folders:
        with open(os.path.join(folder, "plan.json")) as f:
            doc = json.load(f)
        written += 1
        for p in validate(doc, schemas["plan"]):
            failures.append("%s/plan.json: %s" % (folder, p))
        # The waypoints are plan.json's stops: position, and the yaw recovered from the quaternion
        # (yaw = atan2(2 w z, 1 - 2 z^2) for a rotation about z only).
        poses = load_yaml(os.path.join(folder, "waypoints.yaml"))
        if len(poses) != len(doc["stops"]):
            failures.append("%s: %d waypoints for %d stops" % (folder, len(poses), len(doc["stops"])))
        for pose, stop in zip(poses, doc["stops"]):
            q = pose["orientation"]
            norm = math.sqrt(q["x"] ** 2 + q["y"] ** 2 + q["z"] ** 2 + q["w"] ** 2)
            yaw = math.atan2(2 * q["w"] * q["z"], 1 - 2 * q["z"] ** 2)
            if (pose["header"]["frame_id"] != stop["frame_id"] or
                    abs(pose["position"]["x"] - stop["x"]) > 1e-12 or
                    abs(pose["position"]["y"] - stop["y"]) > 1e-12 or pose["position"]["z"] != 0 or
                    abs(norm - 1) > 1e-12 or q["x"] != 0 or q["y"] != 0 or
                    abs(math.remainder(yaw - stop["yaw"], 2 * math.pi)) > 1e-12):
                failures.append("%s: waypoint %s differs from stop %s" % (folder, pose, stop))
        # The top view's subtitle (plan.png's caption in report.html) states plan.json's status,
        # "partial" included (it used to state the scheme's "ok").
        with open(os.path.join(folder, "report.html"), encoding="utf-8") as f:
            html = f.read()
        m = re.search(r"<figcaption>The plan \(([^)]*)\): ", html)
        if not m or not m.group(1).endswith("status " + doc["status"]):
            failures.append("%s: plan.png's subtitle %r does not end with status %s"
                            % (folder, m.group(1) if m else None, doc["status"]))
        # The report names the scheme as plan.json does (a session of random bins only: the
        # paper's Rand/ALL in both).
        m = re.search(r"<th>Scheme</th><td>([^ <]+)", html)
        if not m or m.group(1) != doc["scheme"]:
            failures.append("%s: report.html's scheme %r, plan.json's %r"
                            % (folder, m.group(1) if m else None, doc["scheme"]))
        if os.path.basename(folder) == "session_demo_random" and doc["scheme"] != "Rand/ALL":
            failures.append("demo_random (random bins only, static): scheme %r, expected Rand/ALL"
                            % doc["scheme"])
        # A stop carries the scenario's ids beside the indices.
        for stop in doc["stops"]:
            names = [t["id"] for t in doc["trays"]]
            if [names[i] for i in stop["trays"]] != stop["tray_ids"]:
                failures.append("%s: tray_ids %s vs indices %s" % (folder, stop["tray_ids"],
                                                                   stop["trays"]))
        if os.path.basename(folder) == "session_demo_random":
            # Grasp groups reachable from no base position are dropped: the status says partial.
            dropped = [d for d in doc["dropped"] if d["kind"] == "grasp_groups"]
            if dropped and doc["status"] != "partial":
                failures.append("demo_random: %d grasp group drops but status %s"
                                % (len(dropped), doc["status"]))
        if os.path.basename(folder) == "session_demo_regular":
            # tray3 of demo_regular is not a target: listed, not served, with its reason.
            t3 = [t for t in doc["trays"] if t["id"] == "tray3"]
            if not t3 or t3[0]["target"] or t3[0]["served"] or t3[0]["status"] != "not_target":
                failures.append("demo_regular: tray3 entry %s" % t3)

    regions = os.path.join(apps.regions(), "regions.json")
    with open(regions) as f:
        rdoc = json.load(f)
    written += 1
    for p in validate(rdoc, schemas["regions"]):
        failures.append("regions.json: %s" % p)

    # The schema and the extra checks refuse damaged documents (the check can fail).
    with open(os.path.join(folders[0], "plan.json")) as f:
        good = json.load(f)
    damages = {
        "a stop without frame_id": lambda d: d["stops"][0].pop("frame_id"),
        "status planned with a drop": lambda d: (d.__setitem__("status", "planned"),
                                                 d["dropped"].append(
                                                     {"kind": "grasp_groups", "tray_id": "t",
                                                      "tray_index": 0, "round": -1, "count": 1,
                                                      "object_ids": ["g"], "reason": "r"})),
        "format_version 2": lambda d: d.__setitem__("format_version", 2),
        "stops not round 0's": lambda d: d["stops"][0].__setitem__("x", d["stops"][0]["x"] + 1),
    }
    if not good["stops"]:
        failures.append("demo_regular has no stop to damage")
    else:
        for what, damage in damages.items():
            bad = copy.deepcopy(good)
            damage(bad)
            if not validate(bad, schemas["plan"]):
                failures.append("a plan.json with %s validates" % what)
    bad = copy.deepcopy(rdoc)
    bad["trays"][0]["rle"].append(1)
    if not validate(bad, schemas["regions"]):
        failures.append("a regions.json whose rle is one cell long validates")

    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    print("%d documents validated, %d damaged copies refused, %d failure(s)"
          % (written, len(damages) + 1, len(failures)), file=sys.stderr)
    return 1 if failures else 0


class ReportTable(html.parser.HTMLParser):
    """Rows of table#stops of the DOM chromium dumps, and the check's JSON."""

    def __init__(self):
        super().__init__()
        self.rows, self.in_stops, self.in_body, self.cell, self.check = [], False, False, None, ""
        self.in_check = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table" and a.get("id") == "stops":
            self.in_stops = True
        elif self.in_stops and tag == "tbody":
            self.in_body = True
        elif self.in_body and tag == "tr":
            self.rows.append([])
        elif self.in_body and tag == "td":
            self.cell = ""
        elif tag == "pre" and a.get("id") == "bp-check":
            self.in_check = True

    def handle_endtag(self, tag):
        if tag == "table" and self.in_stops:
            self.in_stops = self.in_body = False
        elif tag == "td" and self.cell is not None:
            self.rows[-1].append(self.cell.strip())
            self.cell = None
        elif tag == "pre":
            self.in_check = False

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data
        if self.in_check:
            self.check += data


CHECK_SCRIPT = """<script>
window.addEventListener('load', function () {
  var imgs = Array.prototype.slice.call(document.images);
  var broken = imgs.filter(function (i) { return !(i.complete && i.naturalWidth > 0); })
                   .map(function (i) { return i.alt; });
  var pre = document.createElement('pre');
  pre.id = 'bp-check';
  pre.textContent = JSON.stringify({images: imgs.length, broken: broken,
      widths: imgs.map(function (i) { return i.naturalWidth; }),
      stop_rows: document.querySelectorAll('table#stops tbody tr').length});
  document.body.appendChild(pre);
});
</script>"""


def check_report_in_browser(chromium, out, doc, name, work):
    """Failures of out/report.html against plan.json's `doc` rendered in chromium: self-contained
    (no script, no remote resource; checked in a copy in an empty folder), every linked image
    written beside it, every <img> loaded, table#stops with one row per stop and its numbers."""
    failures = []
    with open(os.path.join(out, "report.html")) as f:
        page = f.read()
    if "<script" in page or "src=\"http" in page:
        failures.append("%s: report.html has a script or a remote resource" % name)
    # Each embedded image links to its file beside the page: plan.png and the rest exist.
    links = re.findall(r'<a href="([^"]+)"><img', page)
    if "plan.png" not in links:
        failures.append("%s: no link to plan.png in %s" % (name, links))
    for link in links:
        if not os.path.isfile(os.path.join(out, link)):
            failures.append("%s: report.html links %s, not written" % (name, link))
    # The check runs in a copy of the page, in another folder: the report must not need the
    # files beside it (self-contained).
    alone = os.path.join(work, "alone_" + name)
    os.makedirs(alone)
    check_html = os.path.join(alone, "check.html")
    with open(check_html, "w") as f:
        f.write(page.replace("</body>", CHECK_SCRIPT + "</body>"))
    proc = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu",
                           "--virtual-time-budget=10000", "--dump-dom",
                           "file://" + check_html], capture_output=True, text=True,
                          timeout=180)
    parser = ReportTable()
    parser.feed(proc.stdout)
    if not parser.check:
        failures.append("%s: chromium gave no check result (exit %d): %s"
                        % (name, proc.returncode, proc.stderr[-2000:]))
        return failures
    check = json.loads(parser.check)
    n_img = page.count("<img ")
    if check["images"] != n_img or check["images"] < 2:
        failures.append("%s: the browser saw %d images, the page has %d"
                        % (name, check["images"], n_img))
    if check["broken"]:
        failures.append("%s: images not loaded: %s" % (name, check["broken"]))
    if check["stop_rows"] != len(doc["stops"]) or len(parser.rows) != len(doc["stops"]):
        failures.append("%s: %d / %d stop rows for %d stops" % (
            name, check["stop_rows"], len(parser.rows), len(doc["stops"])))
    for k, (row, stop) in enumerate(zip(parser.rows, doc["stops"])):
        yaw = "%.1f" % math.degrees(stop["yaw"])
        want = [str(k + 1), "%.3f" % stop["x"], "%.3f" % stop["y"],
                "0.0" if float(yaw) == 0 else yaw, stop["frame_id"],
                ", ".join(stop["tray_ids"])]
        if row[:6] != want or row[7] != "%.3f" % stop["inscribed_radius"] or \
                row[8] != "%.3f" % stop["p_success"]:
            failures.append("%s: stop row %s, plan.json %s" % (name, row, want))
    print("%s: %d images loaded (widths %s), %d stop rows" % (
        name, check["images"], check["widths"], check["stop_rows"]), file=sys.stderr)
    return failures


def check_browser(apps_dir, scratch):
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        print("SKIPPED: chromium is not installed (Debian: apt-get install chromium; "
              "scripts/setup installs it)", file=sys.stderr)
        return SKIP
    failures = []
    runs = [("demo_regular", apps_dir.session), ("demo_random", apps_dir.session),
            ("updateT", apps_dir.scenario)]  # plan_session twice, plan_scenario on paper_exp1
    for name, make in runs:
        out = make(name)
        with open(os.path.join(out, "plan.json")) as f:
            doc = json.load(f)
        failures += check_report_in_browser(chromium, out, doc, name, scratch)
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--apps", required=True, help="folder of the built apps")
    parser.add_argument("--outputs", help="folder of the outputs `write` writes and the checks "
                        "read (default: the checks run the tools into a temporary folder)")
    parser.add_argument("check", choices=["schema", "browser", "write"])
    args = parser.parse_args()
    if args.check == "write":
        if not args.outputs:
            parser.error("write: --outputs is required")
        try:
            return write_outputs(args.apps, os.path.abspath(args.outputs))
        except AssertionError as e:
            print("FAIL: %s" % e, file=sys.stderr)
            return 1
    if args.check == "browser" and not (shutil.which("chromium") or shutil.which("chromium-browser")):
        return check_browser(None, None)
    scratch = tempfile.mkdtemp(prefix="baseplan_outputs_")
    try:
        apps = (Apps(args.apps, os.path.abspath(args.outputs), written=True) if args.outputs
                else Apps(args.apps, scratch))
        return check_schema(apps) if args.check == "schema" else check_browser(apps, scratch)
    except AssertionError as e:
        print("FAIL: %s" % e, file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

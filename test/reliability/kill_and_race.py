#!/usr/bin/env python3
"""Kill and race tests of baseplan's result writers (issue 12, reliability).

Checks, against the built tools:

  kill-db    build_reachability_db killed (SIGKILL, every fourth SIGTERM) at random moments and
             right after its staging file appears. After each kill the target at --out is either
             the previous complete database (byte-identical), or absent when there was none, or a
             complete new database; never a partial file. The next complete run leaves no
             ".*.baseplan-tmp-*" beside --out and writes a valid database.
  kill-plan  plan_session (bundled session data/sessions/demo_regular, coarse --db, coarse
             --grid-step) killed the same way, also right after its staging folder or a region
             cache staging file appears. The result folder at --out is the previous result (same
             folder, same bytes), absent, or a complete new result (marker lists exactly what the
             folder holds, plan.json equal to the reference); the next complete run leaves no
             staging beside --out nor in the region cache.
  kill-cache plan_session killed while it builds a missing database in $BASEPLAN_CACHE_DIR (a
             copy of the session stating a coarse database): never a partial database file, and
             the next run builds and saves it with no staging left.
  race-N     N concurrent plan_session runs on an empty $BASEPLAN_CACHE_DIR (no --db: the
             session's cache database is missing and built): exactly one run builds the database
             (JSON "database_built", its log notice, one .bpdb file whose inode is kept by a later
             run), every run succeeds and all plan.json are byte-identical.
  race-kill  run A killed at its first region cache write while run B on the same cache
             completes; the next run C must leave no staging in the cache and plan as B did.

Every run gets its own fresh $BASEPLAN_CACHE_DIR (a killed run shares it with the run that
follows it, so that run's clean-up is what is checked). Only the Python 3 standard library is used.
Exit code: 0 when no violation was seen, 1 on any violation, 2 when the setup failed.

Example:
  test/reliability/kill_and_race.py --apps build/apps --iterations 24
"""

import argparse
import hashlib
import json
import os
import random
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

TMP_TAG = ".baseplan-tmp-"
MARKER = ".baseplan-result"
DB_MAGIC = b"BPRDB\0\0\1"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
RUN_TIMEOUT_S = 900


class SetupError(Exception):
    pass


# ----------------------------------------------------------------------------------------------
# Small helpers


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def staging_names(folder):
    """Hidden staging entries (".<name>.baseplan-tmp-<pid>[-old]") directly in `folder`."""
    try:
        return sorted(n for n in os.listdir(folder) if n.startswith(".") and TMP_TAG in n)
    except FileNotFoundError:
        return []


def staging_tree(folder):
    """Staging entries anywhere below `folder` (relative paths)."""
    found = []
    for root, dirs, files in os.walk(folder):
        for n in dirs + files:
            if n.startswith(".") and TMP_TAG in n:
                found.append(os.path.relpath(os.path.join(root, n), folder))
    return sorted(found)


def fresh_dir(parent, name):
    path = os.path.join(parent, name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def env_with_cache(cache_dir):
    env = dict(os.environ)
    env["BASEPLAN_CACHE_DIR"] = cache_dir
    return env


def start(cmd, env, log_base):
    """Starts `cmd` directly (no shell, so the pid is the tool's), logging to log_base.{out,err}."""
    out = open(log_base + ".out", "wb")
    err = open(log_base + ".err", "wb")
    proc = subprocess.Popen(cmd, stdout=out, stderr=err, env=env, stdin=subprocess.DEVNULL)
    out.close()
    err.close()
    return proc


def read_text(path):
    try:
        with open(path, "rb") as f:
            return f.read().decode("utf-8", "replace")
    except FileNotFoundError:
        return ""


def last_json_line(text):
    for line in reversed(text.strip().splitlines()):
        line = line.strip()
        if line.startswith("{"):
            try:
                return json.loads(line)
            except ValueError:
                return None
    return None


@dataclass
class Run:
    rc: int
    seconds: float
    stdout: str
    stderr: str


def run(cmd, env, log_base):
    t0 = time.monotonic()
    proc = start(cmd, env, log_base)
    try:
        rc = proc.wait(timeout=RUN_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        rc = -999
    return Run(rc, time.monotonic() - t0, read_text(log_base + ".out"), read_text(log_base + ".err"))


# ----------------------------------------------------------------------------------------------
# What a complete result is


def fnv_words(data):
    """The database checksum: FNV-1a over little-endian 64-bit words, the tail zero-padded."""
    h = 1469598103934665603
    mask = (1 << 64) - 1
    tail = len(data) % 8
    if tail:
        data = data + b"\0" * (8 - tail)
    for (w,) in struct.iter_unpack("<Q", data):
        h = ((h ^ w) * 1099511628211) & mask
    return h


def validate_db(path):
    """'' when `path` is a complete reachability database (magic, size the header announces,
    checksum), else why not. Independent of the C++ loader: the layout is reach_db's FileHeader
    (96 bytes), dof joint records of 24 bytes, keys 8 B/voxel, offsets 8 B/(voxel+1),
    configurations 4 B each, and from version 2 the robot record and its 8-byte length."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        return "unreadable: %s" % e
    if len(data) < 96:
        return "truncated: %d bytes" % len(data)
    if data[:8] != DB_MAGIC:
        return "wrong magic"
    dof = struct.unpack_from("<I", data, 12)[0]
    voxels, configs, checksum = struct.unpack_from("<QQQ", data, 72)
    expected = 96 + 24 * dof + 8 * voxels + 8 * (voxels + 1) + 4 * configs
    version = struct.unpack_from("<I", data, 8)[0]
    if version >= 2 and len(data) >= expected + 8:
        # Version 2: the robot record (text, zero-padded to 8 bytes) and its length end the file.
        record = struct.unpack_from("<Q", data, len(data) - 8)[0]
        expected += (record + 7) // 8 * 8 + 8
    if len(data) != expected:
        return "size %d, header announces %d" % (len(data), expected)
    zeroed = data[:88] + b"\0" * 8 + data[96:]
    if fnv_words(zeroed) != checksum:
        return "checksum mismatch"
    return ""


def folder_entries(path):
    """Relative entries below `path` ('/'-separated, folders ending in '/'), the marker excluded."""
    names = set()
    for root, dirs, files in os.walk(path):
        for d in dirs:
            names.add(os.path.relpath(os.path.join(root, d), path).replace(os.sep, "/") + "/")
        for f in files:
            rel = os.path.relpath(os.path.join(root, f), path).replace(os.sep, "/")
            if rel != MARKER:
                names.add(rel)
    return names


def validate_plan_folder(path, reference_plan):
    """'' when `path` is a complete plan_session result, else why not: the marker names
    plan_session and lists exactly what the folder holds, plan.json and timings.json parse,
    plan.json equals `reference_plan` (bytes; None: not compared), PNGs are whole, report.html is
    closed."""
    if not os.path.isdir(path):
        return "not a folder"
    marker = os.path.join(path, MARKER)
    if not os.path.isfile(marker):
        return "no %s" % MARKER
    lines = read_text(marker).splitlines()
    if not lines or "plan_session" not in lines[0]:
        return "marker does not name plan_session"
    listed = set(l for l in lines[1:] if l)
    actual = folder_entries(path)
    if listed != actual:
        return "marker lists %s, folder holds %s" % (
            sorted(listed - actual)[:3], sorted(actual - listed)[:3])
    for need in ("plan.json", "timings.json", "report.html", "plan.png"):
        if need not in actual:
            return "missing " + need
    with open(os.path.join(path, "plan.json"), "rb") as f:
        plan = f.read()
    try:
        json.loads(plan)
        json.loads(read_text(os.path.join(path, "timings.json")))
    except ValueError as e:
        return "JSON does not parse: %s" % e
    if reference_plan is not None and plan != reference_plan:
        return "plan.json differs from the reference"
    for name in actual:
        if name.endswith(".png"):
            with open(os.path.join(path, name), "rb") as f:
                png = f.read()
            if not png.startswith(PNG_MAGIC) or b"IEND" not in png[-12:]:
                return "incomplete PNG " + name
    if not read_text(os.path.join(path, "report.html")).endswith("</html>\n"):
        return "report.html not closed"
    return ""


def snapshot(path):
    """(inode, {relative path: sha256 or 'dir'}) of a file or folder; None when absent."""
    if not os.path.lexists(path):
        return None
    ino = os.lstat(path).st_ino
    if os.path.isfile(path):
        return ino, {".": sha256(path)}
    content = {}
    for root, dirs, files in os.walk(path):
        for d in dirs:
            content[os.path.relpath(os.path.join(root, d), path)] = "dir"
        for f in files:
            p = os.path.join(root, f)
            content[os.path.relpath(p, path)] = sha256(p)
    return ino, content


# ----------------------------------------------------------------------------------------------
# Killing a run


@dataclass
class Tool:
    """What a kill campaign needs to know about one tool."""
    name: str
    command: object          # (out, cache_dir) -> argv
    out_name: str            # basename of --out in its parent folder
    validate: object         # (out) -> '' or why the result is not complete
    phase: object            # (stderr so far) -> phase name
    reference_seconds: float
    targeted_modes: list     # modes besides "random": "out-staging", "cache-staging"
    fresh_target_every: int = 5  # every n-th kill starts without a previous result
    cache_leftover_check: bool = True


@dataclass
class KillRecord:
    iteration: int
    signal: str
    mode: str
    delay_s: float
    phase: str
    before: str                  # "previous" | "none"
    after: str = ""              # unchanged | replaced | absent | complete | VIOLATION: ...
    staging_after_kill: int = 0
    leftovers_after_next: list = field(default_factory=list)
    next_run: str = ""           # "" ok, else what went wrong
    killed: bool = True


def wait_and_kill(proc, mode, sig, delay, out_parent, out_name, cache_dir, rng):
    """Kills `proc` after `delay` s (mode random) or just after a staging entry of this pid appears
    (beside --out, or in the region/database cache). Returns (killed, seconds since start, whether
    the --out staging of this pid existed just before the signal)."""
    t0 = time.monotonic()
    suffix = TMP_TAG + str(proc.pid)
    out_prefix = "." + out_name
    while True:
        if proc.poll() is not None:
            return False, time.monotonic() - t0, False
        now = time.monotonic() - t0
        if mode == "random":
            if now >= delay:
                break
        else:
            if mode == "out-staging":
                hits = [n for n in staging_names(out_parent)
                        if n.startswith(out_prefix) and n.endswith(suffix)]
            else:  # cache-staging
                hits = [n for n in staging_tree(cache_dir) if n.endswith(suffix)]
            if hits:
                time.sleep(rng.uniform(0.0, delay))
                break
        time.sleep(0.0005 if mode != "random" else 0.002)
    writing = any(n.startswith(out_prefix) and n.endswith(suffix)
                  for n in staging_names(out_parent))
    try:
        os.kill(proc.pid, sig)
    except ProcessLookupError:
        return False, time.monotonic() - t0, writing
    return True, time.monotonic() - t0, writing


def judge_target(out, before_snapshot, tool):
    """Classifies the --out target after a killed run against what it was before."""
    after = snapshot(out)
    if before_snapshot is None:
        if after is None:
            return "absent"
        why = tool.validate(out)
        return "complete" if not why else "VIOLATION: partial output at --out (%s)" % why
    if after is None:
        return "VIOLATION: the previous result is gone"
    if after[0] == before_snapshot[0]:
        if after[1] == before_snapshot[1]:
            return "unchanged"
        return "VIOLATION: the previous result was modified in place"
    why = tool.validate(out)
    return "replaced" if not why else "VIOLATION: replaced by an incomplete result (%s)" % why


def kill_campaign(tool, kills, work, rng):
    """Kills `tool` `kills` times; each killed run is followed by a complete run into the same
    --out and cache. Returns the KillRecords (including runs that ended before the kill)."""
    base = fresh_dir(work, "kill-" + tool.name)
    out_parent = fresh_dir(base, "out")
    out = os.path.join(out_parent, tool.out_name)
    logs = fresh_dir(base, "logs")
    records = []
    # A first complete result to protect.
    cache = fresh_dir(base, "cache-initial")
    first = run(tool.command(out, cache), env_with_cache(cache), os.path.join(logs, "initial"))
    if first.rc != 0 or tool.validate(out):
        raise SetupError("%s: initial run failed (rc %d): %s\n%s" % (
            tool.name, first.rc, tool.validate(out), first.stderr[-2000:]))
    modes = ["random", "random"] + tool.targeted_modes
    attempt = 0
    while sum(r.killed for r in records) < kills and attempt < 3 * kills:
        i = sum(r.killed for r in records)
        mode = modes[attempt % len(modes)]
        sig = signal.SIGTERM if i % 4 == 3 else signal.SIGKILL
        attempt += 1
        if i % tool.fresh_target_every == tool.fresh_target_every - 1:
            if os.path.isdir(out) and not os.path.islink(out):
                shutil.rmtree(out)
            elif os.path.lexists(out):
                os.remove(out)
        before = snapshot(out)
        cache = fresh_dir(base, "cache-%03d" % attempt)
        delay = (rng.uniform(0.0, 1.1 * tool.reference_seconds) if mode == "random"
                 else rng.uniform(0.0, 0.02))
        log = os.path.join(logs, "kill-%03d" % attempt)
        proc = start(tool.command(out, cache), env_with_cache(cache), log)
        killed, at, writing = wait_and_kill(proc, mode, sig, delay, out_parent, tool.out_name,
                                            cache, rng)
        proc.wait()
        phase = "writing --out (staging present)" if writing else tool.phase(read_text(log + ".err"))
        rec = KillRecord(attempt, sig.name, mode, at, phase, "previous" if before else "none",
                         killed=killed)
        if killed and proc.returncode != -sig:
            killed = rec.killed = False  # it ended on its own just before the signal
        if not killed:
            rec.phase = "finished before the kill (rc %d)" % proc.returncode
        rec.after = judge_target(out, before, tool)
        stray = [n for n in os.listdir(out_parent) if n != tool.out_name and TMP_TAG not in n]
        if stray and not rec.after.startswith("VIOLATION"):
            rec.after = "VIOLATION: stray entries beside --out: %s" % stray
        rec.staging_after_kill = len(staging_names(out_parent)) + len(staging_tree(cache))
        nxt = run(tool.command(out, cache), env_with_cache(cache), log + "-next")
        if nxt.rc != 0:
            rec.next_run = "rc %d: %s" % (nxt.rc, nxt.stderr.strip()[-300:])
        elif tool.validate(out):
            rec.next_run = "invalid result: " + tool.validate(out)
        rec.leftovers_after_next = staging_names(out_parent)
        if tool.cache_leftover_check:
            rec.leftovers_after_next += ["cache/" + n for n in staging_tree(cache)]
        records.append(rec)
        shutil.rmtree(cache, ignore_errors=True)
    return records


def violations_of(records):
    v = []
    for r in records:
        if r.after.startswith("VIOLATION"):
            v.append("attempt %d (%s, %s, %.2f s, %s): %s" % (r.iteration, r.signal, r.mode,
                                                             r.delay_s, r.phase, r.after))
        if r.leftovers_after_next:
            v.append("attempt %d: left over after the next run: %s" % (
                r.iteration, r.leftovers_after_next))
        if r.next_run:
            v.append("attempt %d: next run failed: %s" % (r.iteration, r.next_run))
    return v


def summarise_kills(name, records):
    kills = [r for r in records if r.killed]
    lines = ["== %s ==" % name]
    lines.append("  attempts %d, kills %d (SIGKILL %d, SIGTERM %d), ended before the kill %d" % (
        len(records), len(kills), sum(r.signal == "SIGKILL" for r in kills),
        sum(r.signal == "SIGTERM" for r in kills), len(records) - len(kills)))
    lines.append("  %-34s %5s %17s" % ("phase at the kill", "kills", "time range [s]"))
    phases = {}
    for r in kills:
        phases.setdefault(r.phase, []).append(r.delay_s)
    for p, ts in sorted(phases.items(), key=lambda kv: min(kv[1])):
        lines.append("  %-34s %5d %8.3f-%-8.3f" % (p, len(ts), min(ts), max(ts)))
    modes = {}
    for r in kills:
        modes[r.mode] = modes.get(r.mode, 0) + 1
    lines.append("  kill trigger: " + ", ".join("%s %d" % kv for kv in sorted(modes.items())))
    outcome = {}
    for r in records:
        key = r.after if not r.after.startswith("VIOLATION") else "VIOLATION"
        outcome[(r.before, key)] = outcome.get((r.before, key), 0) + 1
    lines.append("  --out after the kill: " + ", ".join(
        "%s->%s %d" % (b, a, n) for (b, a), n in sorted(outcome.items())))
    partial = sum(r.after.startswith("VIOLATION") for r in records)
    lines.append("  partial/mixed outputs %d; runs leaving staging at kill %d; "
                 "leftovers after the next run %d; next runs failed %d; "
                 "previous results surviving %d/%d" % (
                     partial, sum(r.staging_after_kill > 0 for r in records),
                     sum(bool(r.leftovers_after_next) for r in records),
                     sum(bool(r.next_run) for r in records),
                     sum(r.before == "previous" and r.after in ("unchanged", "replaced")
                         for r in records),
                     sum(r.before == "previous" for r in records)))
    return lines


# ----------------------------------------------------------------------------------------------
# The tools


def db_phase(stderr):
    text = stderr.replace("\r", "\n")
    phase = "startup"
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("sampling"):
            phase = "joint grid set up"
        elif "%" in line and line[:1].isdigit():
            phase = "build: " + line.split("%", 1)[1].strip()
        elif line.startswith("writing"):
            phase = "writing the file"
    return phase


def plan_phase(stderr):
    phase = "startup"
    for line in stderr.replace("\r", "\n").splitlines():
        s = line.strip()
        if not s or "%" in s:
            continue
        if s.startswith("session "):
            phase = "session loaded"
        elif s.startswith("loading the reachability"):
            phase = "database load"
        elif s.startswith("building the reachability"):
            phase = "database build"
        elif s.startswith("waiting for another"):
            phase = "database lock wait"
        elif s.startswith("database:"):
            phase = "database ready"
        elif s.endswith("…"):
            phase = "stage: " + s[:-1]
    return phase


def db_tool(args, reference_seconds, reference_db):
    urdf = os.path.join(args.repo, "data", "robots", "fetch", "fetch.urdf")

    def command(out, cache):
        return [os.path.join(args.apps, "build_reachability_db"), "--urdf", urdf, "--out", out,
                "--step", str(args.db_step), "--xyz-res", str(args.db_xyz), "--rpy-res",
                str(args.db_rpy), "--torso", "0.38", "--threads", str(args.threads)]

    def validate(out):
        if reference_db is not None and os.path.isfile(out) and sha256(out) == reference_db:
            return ""  # the reference itself passed validate_db
        why = validate_db(out)
        if not why and reference_db is not None:
            why = "valid but different bytes from the reference build"
        return why

    return Tool("build_reachability_db", command, "coarse.bpdb", validate, db_phase,
                reference_seconds, ["out-staging"], cache_leftover_check=False)


def plan_tool(args, db, reference_seconds, reference_plan, session=None, name="plan_session"):
    session = session or os.path.join(args.repo, "data", "sessions", "demo_regular")

    def command(out, cache):
        cmd = [os.path.join(args.apps, "plan_session"), session, "--out", out,
               "--grid-step", str(args.grid_step), "--threads", str(args.threads)]
        return cmd + (["--db", db] if db else [])

    return Tool(name, command, "result", lambda out: validate_plan_folder(out, reference_plan),
                plan_phase, reference_seconds,
                ["out-staging", "cache-staging"] if db else ["cache-staging"])


def make_race_session(args, work):
    """A copy of demo_regular stating a coarse database (so that a missing cache database is built
    in seconds); its scenario's ../../robots resolves to the repository's robots by a link."""
    root = fresh_dir(work, "race-data")
    sessions = os.path.join(root, "sessions")
    os.makedirs(sessions)
    os.symlink(os.path.join(args.repo, "data", "robots"), os.path.join(root, "robots"))
    dst = os.path.join(sessions, "demo_regular")
    shutil.copytree(os.path.join(args.repo, "data", "sessions", "demo_regular"), dst)
    with open(os.path.join(dst, "session.yaml"), "a") as f:
        f.write("database:\n  joint_step: %r\n  xyz_resolution: %r\n  rpy_resolution: %r\n" % (
            args.db_step, args.db_xyz, args.db_rpy))
    return dst


# ----------------------------------------------------------------------------------------------
# The checks


@dataclass
class Context:
    args: object
    work: str
    rng: random.Random
    db: str = ""                 # a complete coarse database built by build_reachability_db
    db_sha: str = ""
    db_seconds: float = 0.0
    plan: bytes = b""            # plan.json of a clean plan_session run with that database
    plan_seconds: float = 0.0
    race_session: str = ""
    lines: list = field(default_factory=list)
    violations: list = field(default_factory=list)


def setup_references(ctx):
    """Builds the reference database twice (the build must be deterministic for byte comparisons)
    and plans the bundled session with it once."""
    a = ctx.args
    base = fresh_dir(ctx.work, "reference")
    tool = db_tool(a, 0.0, None)
    shas, secs = [], []
    for k in range(2):
        out = os.path.join(base, "ref%d.bpdb" % k)
        r = run(tool.command(out, base), env_with_cache(base), os.path.join(base, "db%d" % k))
        if r.rc != 0 or validate_db(out):
            raise SetupError("reference database build failed (rc %d, %s): %s" % (
                r.rc, validate_db(out), r.stderr[-2000:]))
        shas.append(sha256(out))
        secs.append(r.seconds)
    ctx.db, ctx.db_sha, ctx.db_seconds = os.path.join(base, "ref0.bpdb"), shas[0], min(secs)
    ctx.lines.append("reference database: %d bytes, %.2f s per build, builds byte-identical: %s" % (
        os.path.getsize(ctx.db), ctx.db_seconds, shas[0] == shas[1]))
    if shas[0] != shas[1]:
        ctx.violations.append("two builds of the same database differ in bytes")
    cache = fresh_dir(base, "plan-cache")
    out = os.path.join(base, "plan")
    r = run(plan_tool(a, ctx.db, 0.0, None).command(out, cache), env_with_cache(cache),
            os.path.join(base, "plan"))
    if r.rc != 0 or validate_plan_folder(out, None):
        raise SetupError("reference plan_session failed (rc %d, %s): %s" % (
            r.rc, validate_plan_folder(out, None), r.stderr[-2000:]))
    with open(os.path.join(out, "plan.json"), "rb") as f:
        ctx.plan = f.read()
    ctx.plan_seconds = r.seconds
    info = last_json_line(r.stdout) or {}
    ctx.lines.append("reference plan_session: %.2f s, status %s, %s stops" % (
        r.seconds, info.get("status"), info.get("stops")))


def check_kill_build_db(ctx):
    tool = db_tool(ctx.args, ctx.db_seconds, ctx.db_sha)
    records = kill_campaign(tool, ctx.args.iterations, ctx.work, ctx.rng)
    ctx.lines += summarise_kills("kill: build_reachability_db", records)
    ctx.violations += ["build_reachability_db " + v for v in violations_of(records)]


def check_kill_plan_session(ctx):
    tool = plan_tool(ctx.args, ctx.db, ctx.plan_seconds, ctx.plan)
    records = kill_campaign(tool, ctx.args.iterations, ctx.work, ctx.rng)
    ctx.lines += summarise_kills("kill: plan_session (--db given)", records)
    ctx.violations += ["plan_session " + v for v in violations_of(records)]


def check_kill_cache_build(ctx):
    """plan_session killed while it builds the session's missing cache database."""
    if ctx.args.cache_kills <= 0:
        return
    # A clean run first, for the time range and the reference plan of this database.
    cache = fresh_dir(ctx.work, "cache-build-ref")
    out = os.path.join(ctx.work, "cache-build-ref-out")
    shutil.rmtree(out, ignore_errors=True)
    probe = plan_tool(ctx.args, "", 0.0, None, ctx.race_session)
    r = run(probe.command(out, cache), env_with_cache(cache), out + "-log")
    if r.rc != 0:
        raise SetupError("plan_session building its cache database failed: " + r.stderr[-2000:])
    with open(os.path.join(out, "plan.json"), "rb") as f:
        plan = f.read()
    tool = plan_tool(ctx.args, "", r.seconds, plan, ctx.race_session, "plan_session-cache-db")
    records = kill_campaign(tool, ctx.args.cache_kills, ctx.work, ctx.rng)
    # Every cache folder was checked for staging after the next run by kill_campaign; the next
    # run's database must be complete too: it was loaded by that run (rc 0) and the plan matched.
    ctx.lines += summarise_kills("kill: plan_session building the cache database", records)
    ctx.lines.append("  (the same plan as with build_reachability_db's database: %s)" % (
        plan == ctx.plan))
    ctx.violations += ["plan_session (cache db) " + v for v in violations_of(records)]


def check_race(ctx, n, repeat):
    """`n` concurrent plan_session runs on an empty cache: one database build, identical plans."""
    base = fresh_dir(ctx.work, "race-%d-%d" % (n, repeat))
    cache = fresh_dir(base, "cache")
    tool = plan_tool(ctx.args, "", 0.0, None, ctx.race_session)
    outs = [os.path.join(base, "out%d" % k) for k in range(n)]
    env = env_with_cache(cache)
    procs = [start(tool.command(o, cache), env, o + "-log") for o in outs]
    rcs = []
    for p in procs:
        try:
            rcs.append(p.wait(timeout=RUN_TIMEOUT_S))
        except subprocess.TimeoutExpired:
            p.kill()
            rcs.append(p.wait())
    infos = [last_json_line(read_text(o + "-log.out")) or {} for o in outs]
    errs = [read_text(o + "-log.err") for o in outs]
    built_json = sum(bool(i.get("database_built")) for i in infos)
    build_notices = sum(e.count("building the reachability database") for e in errs)
    waited = sum("waiting for another process" in e for e in errs)
    dbs = sorted(f for f in os.listdir(cache) if f.endswith(".bpdb"))
    plans = set()
    for o in outs:
        try:
            with open(os.path.join(o, "plan.json"), "rb") as f:
                plans.add(f.read())
        except OSError:
            plans.add(None)
    invalid = [o for o in outs if validate_plan_folder(o, None)]
    leftovers = staging_tree(cache) + staging_names(base)
    db_state = ""
    db_path = os.path.join(cache, dbs[0]) if len(dbs) == 1 else ""
    if db_path:
        db_state = validate_db(db_path) or "valid"
        ino = os.stat(db_path).st_ino
        # A later run must load (not rebuild or replace) it.
        again = run(tool.command(os.path.join(base, "again"), cache), env,
                    os.path.join(base, "again-log"))
        info = last_json_line(again.stdout) or {}
        kept = again.rc == 0 and not info.get("database_built") and os.stat(db_path).st_ino == ino
        try:
            with open(os.path.join(base, "again", "plan.json"), "rb") as f:
                plans_again_same = f.read() in plans
        except OSError:
            plans_again_same = False
        from_cache = info.get("trays_from_region_cache")
    else:
        kept, plans_again_same, from_cache = False, False, None
    ok = (all(rc == 0 for rc in rcs) and built_json == 1 and build_notices == 1 and len(dbs) == 1
          and db_state == "valid" and len(plans) == 1 and None not in plans and not invalid
          and not leftovers and kept and plans_again_same)
    ctx.lines.append("  %d-way #%d  rc %-12s builds(json) %d  build notices %d  lock waits %d  "
                     ".bpdb files %d (%s)  distinct plan.json %d  invalid results %d  leftovers %d  "
                     "later run loads it (inode kept) %s, same plan %s, trays from region cache %s"
                     "  => %s" % (n, repeat, ",".join(map(str, rcs)), built_json, build_notices,
                                  waited, len(dbs), db_state, len(plans), len(invalid),
                                  len(leftovers), kept, plans_again_same, from_cache,
                                  "ok" if ok else "VIOLATION"))
    if not ok:
        ctx.violations.append("race %d-way #%d: see the table (logs in %s)" % (n, repeat, base))


def check_kill_during_race(ctx):
    """Run A is killed as soon as it writes a region cache entry while run B, started `lag` s
    earlier on the same cache, completes; then run C (same cache) must leave no staging in the
    cache and plan what B planned. The cache database is put in place first (a copy of one
    plan_session built), so that only the region cache is raced."""
    trials = ctx.args.race_kills
    if trials <= 0:
        return
    ctx.lines.append("== kill during a race: A killed at its first region cache write, B "
                     "completes, then C ==")
    tool = plan_tool(ctx.args, "", 0.0, None, ctx.race_session)
    seed_cache = fresh_dir(ctx.work, "race-kill-seed")
    r = run(tool.command(os.path.join(seed_cache, "out"), seed_cache), env_with_cache(seed_cache),
            os.path.join(seed_cache, "log"))
    dbs = [f for f in os.listdir(seed_cache) if f.endswith(".bpdb")]
    if r.rc != 0 or len(dbs) != 1:
        raise SetupError("plan_session building the race database failed: " + r.stderr[-2000:])
    for t in range(trials):
        lag = 0.05 + 0.4 * t / max(1, trials - 1)
        base = fresh_dir(ctx.work, "race-kill-%d" % t)
        cache = fresh_dir(base, "cache")
        shutil.copy(os.path.join(seed_cache, dbs[0]), cache)
        env = env_with_cache(cache)
        b = start(tool.command(os.path.join(base, "b"), cache), env, os.path.join(base, "b-log"))
        time.sleep(lag)
        a = start(tool.command(os.path.join(base, "a"), cache), env, os.path.join(base, "a-log"))
        killed, at, _ = wait_and_kill(a, "cache-staging", signal.SIGKILL, 0.0, base, "a", cache,
                                      ctx.rng)
        a.wait()
        b.wait()
        after_kill = staging_tree(cache)
        c = run(tool.command(os.path.join(base, "c"), cache), env, os.path.join(base, "c-log"))
        info = last_json_line(c.stdout) or {}
        left = staging_tree(cache) + staging_names(base)
        same = (b.returncode == 0 and c.rc == 0 and
                not validate_plan_folder(os.path.join(base, "c"), None) and
                sha256(os.path.join(base, "b", "plan.json")) ==
                sha256(os.path.join(base, "c", "plan.json")))
        a_out_ok = (not os.path.lexists(os.path.join(base, "a")) if killed
                    else not validate_plan_folder(os.path.join(base, "a"), None))
        ok = same and not left and a_out_ok
        ctx.lines.append(
            "  lag %.2f s: A %s, B rc %d, staging after A+B %d, C rc %d (trays from cache %s, "
            "computed %s), staging left after C: %s, C plan = B plan %s  => %s" % (
                lag, "killed at %.2f s" % at if killed else "ended (rc %d)" % a.returncode,
                b.returncode, len(after_kill), c.rc, info.get("trays_from_region_cache"),
                info.get("trays_computed"), left or "none", same, "ok" if ok else "VIOLATION"))
        if not ok:
            ctx.violations.append("kill during race (lag %.2f s): %s" % (
                lag, "left over after the next run: %s" % left if left else "see the table"))


def check_races(ctx):
    ctx.lines.append("== race: concurrent plan_session on an empty cache (no --db) ==")
    for n in ctx.args.races:
        for k in range(ctx.args.race_repeats):
            check_race(ctx, n, k)


# ----------------------------------------------------------------------------------------------


def parse_args(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0] + " Kills build_reachability_db and plan_session "
        "at random moments and races plan_session runs on an empty cache; prints a summary table "
        "and exits 1 on any violation.",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--apps", required=True, help="folder holding the built tools")
    p.add_argument("--repo", default=os.path.normpath(os.path.join(here, "..", "..")),
                   help="repository root (for data/)")
    p.add_argument("--iterations", type=int, default=20, help="kills per tool")
    p.add_argument("--cache-kills", type=int, default=8,
                   help="kills of plan_session while it builds its cache database (0: skip)")
    p.add_argument("--races", type=lambda s: [int(x) for x in s.split(",")], default=[2, 4],
                   help="numbers of concurrent runs, comma-separated (empty: skip)")
    p.add_argument("--race-repeats", type=int, default=2, help="repetitions of each race")
    p.add_argument("--race-kills", type=int, default=6,
                   help="kill-during-race trials (0: skip)")
    p.add_argument("--db-step", type=float, default=0.5, help="coarse database joint step [rad]")
    p.add_argument("--db-xyz", type=float, default=0.2, help="coarse database voxel size [m]")
    p.add_argument("--db-rpy", type=float, default=0.5, help="coarse database voxel angle [rad]")
    p.add_argument("--grid-step", type=float, default=0.05, help="plan_session --grid-step [m]")
    p.add_argument("--threads", type=int, default=1, help="--threads of every tool run")
    p.add_argument("--seed", type=int, default=12, help="random seed of the kill moments")
    p.add_argument("--work", default="", help="scratch folder (default: a new temporary one)")
    p.add_argument("--keep", action="store_true", help="keep the scratch folder")
    p.add_argument("--only", default="", help="comma-separated subset of: db,plan,cache,race,race-kill")
    args = p.parse_args(argv)
    args.apps = os.path.abspath(args.apps)
    args.repo = os.path.abspath(args.repo)
    if args.iterations < 1:
        p.error("--iterations: expected >= 1")
    for tool in ("build_reachability_db", "plan_session"):
        if not os.access(os.path.join(args.apps, tool), os.X_OK):
            p.error("--apps: no executable %s in %s" % (tool, args.apps))
    return args


def main(argv):
    args = parse_args(argv)
    work = os.path.abspath(args.work) if args.work else tempfile.mkdtemp(prefix="kill_and_race-")
    os.makedirs(work, exist_ok=True)
    ctx = Context(args, work, random.Random(args.seed))
    only = set(filter(None, args.only.split(",")))
    want = lambda name: not only or name in only
    t0 = time.monotonic()
    ctx.lines.append("load average at the start: " + read_text("/proc/loadavg").strip())
    try:
        setup_references(ctx)
        ctx.race_session = make_race_session(args, work)
        if want("db"):
            check_kill_build_db(ctx)
        if want("plan"):
            check_kill_plan_session(ctx)
        if want("cache"):
            check_kill_cache_build(ctx)
        if want("race") and args.races:
            check_races(ctx)
        if want("race-kill"):
            check_kill_during_race(ctx)
    except SetupError as e:
        print("\n".join(ctx.lines))
        print("SETUP FAILED: %s (scratch: %s)" % (e, work))
        return 2
    ctx.lines.append("load average at the end: " + read_text("/proc/loadavg").strip())
    print("\n".join(ctx.lines))
    print("== %d violation(s) in %.0f s ==" % (len(ctx.violations), time.monotonic() - t0))
    for v in ctx.violations:
        print("  " + v)
    if args.keep or ctx.violations:
        print("scratch kept: " + work)
    else:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if ctx.violations else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

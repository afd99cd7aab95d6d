#!/usr/bin/env python3
"""The layering test: reads every #include of core/, perception/, apps/ and bindings/ and fails when
a module includes a module it must not (or a library it must not), naming file, line, the include
and what the module may include. The allowed arrows below are the ones of docs/ARCHITECTURE.md; the
test also fails when that table and this one differ.

Usage: check_layering.py [--root DIR]       check the tree at DIR (default: the repository)
       check_layering.py --self-test        show that a forbidden include is caught
Exit code 0: no violation; 1: violations (printed); 2: bad usage or an unreadable tree.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

# Module -> the modules its files may include (besides itself). Keep in step with
# docs/ARCHITECTURE.md ("Allowed dependencies").
ALLOWED = {
    "common": [],
    "robot": ["common"],
    "grasp": ["common"],
    "grid": ["common"],
    "validity": [],
    "reach": ["common", "robot"],
    "ik": ["common", "robot", "reach"],
    "region": ["common", "grid", "grasp", "ik", "robot", "validity"],
    "scene": ["common", "robot", "grasp", "validity"],
    "io": ["common", "robot", "scene"],
    "plan": ["common", "grid"],
    "pipeline": ["common", "robot", "grasp", "grid", "validity", "reach", "ik", "region", "scene",
                 "io", "plan"],
    "report": ["common", "robot", "grasp", "grid", "validity", "reach", "ik", "region", "scene",
               "io", "plan", "pipeline"],
    "perception": ["common", "robot", "grasp", "scene", "io"],
    "session": ["common", "robot", "grasp", "grid", "validity", "reach", "ik", "region", "scene",
                "io", "plan", "pipeline", "report", "perception"],
    "apps": "*",
    "bindings": "*",
}

# Libraries a module must not include (by the first path component of an angle-bracket include).
CORE = ["common", "robot", "grasp", "grid", "validity", "reach", "ik", "region", "scene", "io",
        "plan", "pipeline", "report"]
FORBIDDEN_LIBRARIES = {m: ["pcl", "apriltag"] for m in CORE}
for m in ["common", "robot", "grasp", "grid", "validity", "reach", "ik", "region", "plan"]:
    FORBIDDEN_LIBRARIES[m] = FORBIDDEN_LIBRARIES[m] + ["fcl"]

SOURCE = re.compile(r"\.(h|hpp|cpp|cc)$")
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def module_of(rel):
    """The module a file (path relative to the root) belongs to, or None when not checked."""
    parts = rel.split("/")
    if parts[0] == "core":
        if len(parts) > 3 and parts[1] == "include" and parts[2] == "baseplan":
            return parts[3]
        if len(parts) > 2 and parts[1] == "src":
            return parts[2]
        return None
    if parts[0] == "perception":
        if len(parts) > 3 and parts[1] == "include" and parts[2] == "baseplan":
            return parts[3]
        if len(parts) > 2 and parts[1] == "src":
            return "session" if parts[2] == "session" else "perception"
        return None
    if parts[0] in ("apps", "bindings"):
        return parts[0]
    return None


def included_module(root, rel, quote, target):
    """The module an include names: "baseplan/<m>/..." or a relative path into another module."""
    if target.startswith("baseplan/"):
        return target.split("/")[1]
    if quote != '"':
        return None
    resolved = os.path.normpath(os.path.join(os.path.dirname(rel), target))
    if os.path.exists(os.path.join(root, resolved)):
        return module_of(resolved.replace(os.sep, "/"))
    return None


def check(root):
    violations = []
    files = 0
    for top in ("core", "perception", "apps", "bindings"):
        for dirpath, _, names in os.walk(os.path.join(root, top)):
            for name in sorted(names):
                if not SOURCE.search(name):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root).replace(os.sep, "/")
                module = module_of(rel)
                if module is None:
                    continue
                files += 1
                if module not in ALLOWED:
                    violations.append(f"{rel}: unknown module '{module}' (not in the table)")
                    continue
                allowed = ALLOWED[module]
                with open(path, encoding="utf-8", errors="replace") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        quote, target = m.group(1), m.group(2)
                        dep = included_module(root, rel, quote, target)
                        if dep is not None and dep != module:
                            if dep not in ALLOWED:
                                violations.append(
                                    f"{rel}:{number}: includes {target}: no module '{dep}'")
                            elif allowed != "*" and dep not in allowed:
                                violations.append(
                                    f"{rel}:{number}: {module} must not include {dep} ({target}); "
                                    f"{module} may include: {' '.join(allowed) or 'nothing'}")
                        if quote == "<":
                            library = target.split("/")[0]
                            if library in FORBIDDEN_LIBRARIES.get(module, []):
                                violations.append(
                                    f"{rel}:{number}: {module} must not include the library "
                                    f"{library} ({target})")
    return files, violations


def documented_table(root):
    """The allowed table of docs/ARCHITECTURE.md: rows '| `module` | `a` `b` ... |'."""
    path = os.path.join(root, "docs", "ARCHITECTURE.md")
    table = {}
    with open(path, encoding="utf-8") as f:
        in_section = False
        for line in f:
            if line.startswith("## "):
                in_section = line.strip() == "## Allowed dependencies"
                continue
            m = re.match(r"^\|\s*`([a-z_]+)`\s*\|(.*)\|\s*$", line)
            if in_section and m:
                cell = m.group(2)
                table[m.group(1)] = "*" if "anything" in cell else sorted(re.findall(r"`([a-z_]+)`", cell))
    return table


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    if args.self_test:
        return self_test(root)
    if not os.path.isdir(os.path.join(root, "core")):
        print(f"check_layering: {root}: expected a baseplan tree (no core/)", file=sys.stderr)
        return 2
    files, violations = check(root)
    doc = documented_table(root) if os.path.exists(os.path.join(root, "docs", "ARCHITECTURE.md")) else None
    if doc is not None:
        code = {m: ("*" if v == "*" else sorted(v)) for m, v in ALLOWED.items()}
        if doc != code:
            for m in sorted(set(doc) | set(code)):
                if doc.get(m) != code.get(m):
                    violations.append(f"docs/ARCHITECTURE.md: module {m}: the table says "
                                      f"{doc.get(m)}, check_layering.py says {code.get(m)}")
    else:
        violations.append("docs/ARCHITECTURE.md: missing (it holds the allowed-dependency table)")
    for v in violations:
        print(v)
    print(f"check_layering: {files} files, {len(violations)} violations")
    return 1 if violations else 0


def self_test(root):
    """Copies the tree's checked folders, adds a forbidden include, and expects a violation."""
    with tempfile.TemporaryDirectory() as tmp:
        for top in ("core", "perception", "apps", "bindings", "docs"):
            src = os.path.join(root, top)
            if os.path.isdir(src):
                shutil.copytree(src, os.path.join(tmp, top), ignore=shutil.ignore_patterns("*.png"))
        bad = os.path.join(tmp, "core", "include", "baseplan", "region", "forbidden_include.h")
        with open(bad, "w") as f:
            f.write('#pragma once\n#include "baseplan/scene/scene.h"\n')
        proc = subprocess.run([sys.executable, __file__, "--root", tmp], capture_output=True,
                              text=True)
        print(proc.stdout, end="")
        expected = ("core/include/baseplan/region/forbidden_include.h:2: region must not include "
                    "scene (baseplan/scene/scene.h)")
        if proc.returncode != 1 or expected not in proc.stdout:
            print(f"self-test FAILED: expected exit 1 and '{expected}'", file=sys.stderr)
            return 1
        print("self-test passed: the forbidden include was reported")
        return 0


if __name__ == "__main__":
    sys.exit(main())

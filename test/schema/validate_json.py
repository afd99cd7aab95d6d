#!/usr/bin/env python3
"""Validates JSON files against baseplan's versioned schemas (docs/schema/).

    validate_json.py [--schema plan|regions|FILE] FILE...

Without --schema the schema is chosen by the file's "format" ("baseplan.plan" -> plan.schema.json,
"baseplan.regions" -> regions.schema.json). Beyond the schema, the checks a schema cannot state:
for plan.json, "stops" equals "plan"."stops" and every stop's x, y equals its position; for
regions.json, every "rle" adds up to nx * ny and its inside runs to "cells".
Exit 0 when every file is valid; 1 (with one line per problem on stderr) otherwise; 77 when the
Python package jsonschema is not installed (ctest reports the test as skipped).
"""
import argparse
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCHEMAS = {"baseplan.plan": "plan", "baseplan.regions": "regions"}


def schema_path(name):
    if os.path.isfile(name):
        return name
    return os.path.join(ROOT, "docs", "schema", name + ".schema.json")


def semantic_problems(doc):
    problems = []
    if doc.get("format") == "baseplan.plan":
        if "plan" in doc and doc["stops"] != doc["plan"]["stops"]:
            problems.append("stops differ from plan.stops")
        for r in doc.get("rounds", []):
            for k, s in enumerate(r["plan"]["stops"]):
                if [s["x"], s["y"]] != s["position"]:
                    problems.append("round %d stop %d: x, y != position" % (r["round"], k))
                if s["tray_yaws"] and s["yaw"] != s["tray_yaws"][0]:
                    problems.append("round %d stop %d: yaw != tray_yaws[0]" % (r["round"], k))
    elif doc.get("format") == "baseplan.regions":
        size = doc["grid"]["nx"] * doc["grid"]["ny"]
        for kind in ("trays", "objects"):
            for e in doc[kind]:
                if sum(e["rle"]) != size:
                    problems.append("%s %s: rle adds up to %d, not nx * ny = %d"
                                    % (kind, e["id"], sum(e["rle"]), size))
                if sum(e["rle"][1::2]) != e["cells"]:
                    problems.append("%s %s: rle holds %d cells, 'cells' says %d"
                                    % (kind, e["id"], sum(e["rle"][1::2]), e["cells"]))
    return problems


def validate(doc, schema):
    """The problems of one document (empty when valid)."""
    import jsonschema
    validator = jsonschema.Draft202012Validator(schema)
    problems = ["%s: %s" % ("/".join(str(p) for p in e.absolute_path) or "(top)", e.message)
                for e in validator.iter_errors(doc)]
    return problems or semantic_problems(doc)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--schema", help="plan, regions or a schema file (default: by 'format')")
    parser.add_argument("files", nargs="+")
    args = parser.parse_args()
    try:
        import jsonschema  # noqa: F401
    except ImportError:
        print("SKIPPED: the Python package jsonschema is not installed for %s "
              "(Debian: apt-get install python3-jsonschema; pip: pip install jsonschema)"
              % sys.executable, file=sys.stderr)
        return 77
    bad = 0
    for f in args.files:
        with open(f) as fh:
            doc = json.load(fh)
        name = args.schema or SCHEMAS.get(doc.get("format") if isinstance(doc, dict) else None)
        if name is None:
            print("%s: no 'format' naming a baseplan schema" % f, file=sys.stderr)
            bad += 1
            continue
        with open(schema_path(name)) as fh:
            schema = json.load(fh)
        for p in validate(doc, schema):
            print("%s: %s" % (f, p), file=sys.stderr)
            bad += 1
    print("%d file(s), %d problem(s)" % (len(args.files), bad), file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

"""TIAGo end to end (issue 16, step 5): runs test/apps/test_tiago.py with this Python (the
installed baseplan package and the C++ apps of BASEPLAN_APPS_DIR). That script installs
example-robot-data and pin from PyPI when they are missing; its exit 77 (they cannot be installed or
imported) is a skip here, with the script's reason; any other failure fails with its output."""
import pathlib
import subprocess
import sys

import pytest

from conftest import app_path, apps_dir

SCRIPT = pathlib.Path(__file__).resolve().parents[1] / "apps" / "test_tiago.py"


def test_tiago_loads_plans_and_matches_pinocchio():
    app_path("plan_scenario")  # skips when the C++ apps are not built
    proc = subprocess.run([sys.executable, str(SCRIPT), "--apps", str(apps_dir())],
                          capture_output=True, text=True, timeout=1500)
    sys.stdout.write(proc.stdout)
    if proc.returncode == 77:
        pytest.skip(proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else "skipped")
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]

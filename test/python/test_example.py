"""The example script plans the demo scenario and writes its plot."""

import pathlib
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLE = ROOT / "bindings" / "python" / "examples" / "plan_demo.py"


def test_plan_demo_writes_its_plot(tmp_path, coarse_db_file, exp1_scenario):
    out = tmp_path / "plan_demo.png"
    proc = subprocess.run(
        [sys.executable, str(EXAMPLE), "--db", str(coarse_db_file), "--scenario", str(exp1_scenario),
         "--grid-step", "0.05", "--out", str(out)],
        capture_output=True, text=True, timeout=600, cwd=str(tmp_path),
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert f"wrote {out}" in proc.stdout
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10000
    import matplotlib.image

    img = matplotlib.image.imread(str(out))
    assert img.shape[0] > 500 and img.shape[1] > 400
    # the plan serves every target tray (1, 2, 4 of paper_exp1) at exactly one stop
    served = []
    for line in proc.stdout.splitlines():
        if line.strip().startswith("stop ") and " trays " in line:
            served += line.split(" trays ")[1].split(", inscribed")[0].split(", ")
    assert sorted(served) == ["tray1", "tray2", "tray4"]

"""Shared fixtures of the Python tests: the repository paths, the Fetch model, a coarse
reachability database (joint step 0.8 rad, voxels 0.2 m / 0.5 rad: 368,640 configurations, built in
about 0.1 s), and the folder of the C++ apps (BASEPLAN_APPS_DIR, default build/apps)."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import baseplan
from baseplan import reach, robot

ROOT = pathlib.Path(__file__).resolve().parents[2]
URDF = ROOT / "data" / "robots" / "fetch" / "fetch.urdf"
SCENARIOS = ROOT / "data" / "scenarios"
COARSE = dict(joint_step=0.8, xyz_resolution=0.2, rpy_resolution=0.5)


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def urdf():
    return str(URDF)


@pytest.fixture(scope="session")
def model():
    return robot.RobotModel.from_urdf_file(str(URDF))


@pytest.fixture(scope="session")
def coarse_db(model):
    db, summary = reach.ReachabilityDb.build(model, reach.DbBuildOptions(**COARSE))
    return db


@pytest.fixture(scope="session")
def coarse_db_file(coarse_db, tmp_path_factory):
    path = tmp_path_factory.mktemp("db") / "coarse.bpdb"
    coarse_db.save(str(path))
    return path


@pytest.fixture(scope="session")
def exp1_scenario(tmp_path_factory):
    """paper_exp1.yaml for the coarse database's robot: the bundled file holds the torso at 0.38 m,
    the Fetch model of these tests (and its coarse database) at 0 m."""
    source = SCENARIOS / "paper_exp1.yaml"
    if not source.is_file():
        pytest.skip("data/scenarios/paper_exp1.yaml is absent")
    text = source.read_text()
    assert "torso_height: 0.38" in text and "../robots/" in text
    text = text.replace("torso_height: 0.38", "torso_height: 0.0")
    text = text.replace("../robots/", str(ROOT / "data" / "robots") + "/")
    path = tmp_path_factory.mktemp("scenarios") / "paper_exp1.yaml"
    path.write_text(text)
    return path


def apps_dir():
    return pathlib.Path(os.environ.get("BASEPLAN_APPS_DIR", str(ROOT / "build" / "apps")))


def app_path(name):
    """Path of a built C++ app, or pytest.skip with the reason."""
    path = apps_dir() / name
    if not path.is_file() or not os.access(path, os.X_OK):
        pytest.skip(
            f"C++ app {name} not built in {apps_dir()} (build the C++ apps, e.g. scripts/build, "
            "or set BASEPLAN_APPS_DIR)"
        )
    return path


def run_app(name, *args, timeout=300):
    """Runs a C++ app, asserts exit code 0, returns the JSON of its last stdout line."""
    proc = subprocess.run(
        [str(app_path(name)), *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=str(ROOT),
    )
    assert proc.returncode == 0, f"{name} failed ({proc.returncode}): {proc.stderr}"
    lines = [line for line in proc.stdout.splitlines() if line.strip()]
    return json.loads(lines[-1])


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


def random_configurations(model, rng, n):
    lo, hi = model.arm_lower, model.arm_upper
    return lo + (hi - lo) * rng.random((n, model.arm_dof))


__all__ = ["baseplan", "app_path", "run_app", "random_configurations", "COARSE", "ROOT"]


def schema_problems(doc):
    """The problems of a written plan.json / regions.json against docs/schema (its "format" picks
    the schema), via test/schema/validate_json.py; empty when valid. Needs the Python package
    jsonschema (scripts/test_python installs it)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        "validate_json", ROOT / "test" / "schema" / "validate_json.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    name = module.SCHEMAS[doc["format"]]
    schema = json.loads((ROOT / "docs" / "schema" / (name + ".schema.json")).read_text())
    return module.validate(doc, schema)

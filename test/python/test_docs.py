"""Every binding carries a docstring: classes, enums, functions, methods and properties of every
submodule of the extension."""

import inspect

import pytest

import baseplan
from baseplan import _baseplan as ext

MODULES = ["robot", "reach", "ik", "scene", "grasp", "region", "plan", "perception"]


def has_text(doc, name):
    """True when the docstring has text beyond pybind11's signature line(s) "name(...) -> ..."."""
    lines = [line.strip() for line in (doc or "").splitlines() if line.strip()]
    lines = [line for line in lines if not line.lstrip("0123456789. ").startswith(name + "(")]
    return len(lines) > 0


def undocumented(mod):
    missing = []
    for name in dir(mod):
        if name.startswith("_"):
            continue
        obj = getattr(mod, name)
        if inspect.isclass(obj):
            if not (obj.__doc__ or "").strip():
                missing.append(name)
            for attr, value in vars(obj).items():
                if attr.startswith("_") or attr in ("name", "value"):
                    continue
                if isinstance(value, property):
                    if not (value.__doc__ or "").strip():
                        missing.append(f"{name}.{attr}")
                elif callable(value) and not inspect.isclass(value):
                    if not has_text(value.__doc__, attr):
                        missing.append(f"{name}.{attr}()")
        elif callable(obj):
            if not has_text(obj.__doc__, name):
                missing.append(f"{name}()")
    return missing


@pytest.mark.parametrize("name", MODULES)
def test_every_binding_has_a_docstring(name):
    mod = getattr(ext, name)
    assert mod.__doc__
    assert getattr(baseplan, name).__doc__
    assert undocumented(mod) == []


def test_top_level_helpers_are_documented():
    for f in (baseplan.to_isometry, baseplan.from_isometry, baseplan.rotation_from_rpy):
        assert has_text(f.__doc__, f.__name__)
    assert "ValueError" in baseplan.InputError.__doc__

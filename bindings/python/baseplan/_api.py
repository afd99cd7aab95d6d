"""What the pure-Python package adds to every extension class, in one place:

- ``__repr__``: ``TypeName(field=value, ...)`` from the class's readable properties, so that
  options, results and scenario types print what they hold (numpy arrays as their shape, long lists
  shortened; a plan's stops are listed);
- options that refuse a bad value when it is set: on a class with ``validate()`` (the C++
  ``Options::validate``), setting a property re-validates, and when the message names that
  property the value is put back and ``baseplan.InputError`` is raised with the message. Checks
  that involve several fields are made when the options are passed to a function, which validates
  them again (C++ side).
"""

import inspect

import numpy as np

from ._baseplan import InputError

_MAX_ITEMS = 6
_MAX_DEPTH = 2


def _short(value, depth):
    if isinstance(value, np.ndarray):
        return f"array(shape={value.shape}, dtype={value.dtype})"
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, (list, tuple)):
        items = [_short(v, depth + 1) for v in value[:_MAX_ITEMS]]
        more = f", ... ({len(value)} items)" if len(value) > _MAX_ITEMS else ""
        return "[" + ", ".join(items) + more + "]"
    if depth >= _MAX_DEPTH and _is_extension_object(value):
        return f"{type(value).__name__}(...)"
    if _is_extension_object(value):
        return _repr(value, depth + 1)
    return repr(value)


def _is_extension_object(value):
    module = getattr(type(value), "__module__", "") or ""
    return module.startswith("baseplan._baseplan") and not isinstance(value, type)


def _properties(cls):
    names = []
    for klass in reversed(cls.__mro__):
        for name, member in vars(klass).items():
            if isinstance(member, property) and not name.startswith("_") and name not in names:
                names.append(name)
    return names


def _repr(obj, depth=0):
    fields = []
    for name in _properties(type(obj)):
        try:
            value = getattr(obj, name)
        except Exception:  # a property that needs more than the object (e.g. a released buffer)
            continue
        if callable(value) and not isinstance(value, type):
            continue
        fields.append(f"{name}={_short(value, depth)}")
    return f"{type(obj).__name__}(" + ", ".join(fields) + ")"


def _validating_property(name, prop):
    def setter(self, value):
        old = prop.fget(self)
        prop.fset(self, value)
        why = self.validate()
        if why and (why.startswith(name) or f".{name}" in why.split(":")[0]):
            prop.fset(self, old)
            raise InputError(f"{type(self).__name__}.{name}: {why}")

    return property(prop.fget, setter, prop.fdel, prop.__doc__)


def install(module):
    """Adds __repr__ to every class of an extension submodule, and validating setters to every
    class with validate()."""
    for _, cls in inspect.getmembers(module, inspect.isclass):
        if not (cls.__module__ or "").startswith("baseplan._baseplan"):
            continue
        if issubclass(cls, BaseException) or hasattr(cls, "__members__"):  # exceptions, enums
            continue
        if "__repr__" not in vars(cls) or vars(cls)["__repr__"] is object.__repr__:
            try:
                cls.__repr__ = _repr
            except (AttributeError, TypeError):
                pass
        if callable(getattr(cls, "validate", None)):
            for name in _properties(cls):
                prop = inspect.getattr_static(cls, name)
                if isinstance(prop, property) and prop.fset is not None:
                    try:
                        setattr(cls, name, _validating_property(name, prop))
                    except (AttributeError, TypeError):
                        pass

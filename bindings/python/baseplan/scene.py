"""Scenarios (YAML loader, plain structs in the Map frame) and the FCL collision scene (core/scene).

Re-exports the extension submodule baseplan._baseplan.scene; see help() of each name for units
and frames.
"""

from ._baseplan.scene import *  # noqa: F401,F403
from ._baseplan import scene as _ext

__all__ = [n for n in dir(_ext) if not n.startswith("_")]

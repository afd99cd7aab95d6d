"""Perception on numpy arrays: depth I/O, rendering, cuboid fitting, graspability, AprilTags, tray localisation, OctoMap.

Re-exports the extension submodule baseplan._baseplan.perception; see help() of each name for units
and frames.
"""

from ._baseplan.perception import *  # noqa: F401,F403
from ._baseplan import perception as _ext

__all__ = [n for n in dir(_ext) if not n.startswith("_")]

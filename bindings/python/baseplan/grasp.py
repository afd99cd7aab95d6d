"""Grasps (gripper poses in object frames) and model-based cuboid grasps (core/grasp).

Re-exports the extension submodule baseplan._baseplan.grasp; see help() of each name for units
and frames.
"""

from ._baseplan.grasp import *  # noqa: F401,F403
from ._baseplan import grasp as _ext

__all__ = [n for n in dir(_ext) if not n.startswith("_")]

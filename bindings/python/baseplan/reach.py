"""Reachability database: joint grid, 6D voxels, build/save/load/query (core/reach).

Re-exports the extension submodule baseplan._baseplan.reach; see help() of each name for units
and frames.
"""

from ._baseplan.reach import *  # noqa: F401,F403
from ._baseplan import reach as _ext

__all__ = [n for n in dir(_ext) if not n.startswith("_")]

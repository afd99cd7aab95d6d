"""Intersections, inscribed circles, stop selection, routes, update schemes, Monte Carlo check, writers (core/plan).

Re-exports the extension submodule baseplan._baseplan.plan; see help() of each name for units
and frames.
"""

from ._baseplan.plan import *  # noqa: F401,F403
from ._baseplan import plan as _ext

__all__ = [n for n in dir(_ext) if not n.startswith("_")]

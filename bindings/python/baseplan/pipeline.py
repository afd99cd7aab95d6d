"""From a scenario to a plan: planning resources, the region IK, scenario regions, floor map, schemes (core/pipeline).

Re-exports the extension submodule baseplan._baseplan.pipeline; see help() of each name for units
and frames.
"""

from ._baseplan.pipeline import *  # noqa: F401,F403
from ._baseplan import pipeline as _ext

__all__ = [n for n in dir(_ext) if not n.startswith("_")]

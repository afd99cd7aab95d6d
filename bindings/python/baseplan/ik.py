"""IK: arm chain, Ceres refinement (refine_ik), KDL baseline solver, DB query solver (core/ik).

Re-exports the extension submodule baseplan._baseplan.ik; see help() of each name for units
and frames.
"""

from ._baseplan.ik import *  # noqa: F401,F403
from ._baseplan import ik as _ext

__all__ = [n for n in dir(_ext) if not n.startswith("_")]

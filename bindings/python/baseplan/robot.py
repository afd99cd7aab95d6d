"""Robot model (URDF), forward kinematics and the tip Jacobian (core/robot).

Re-exports the extension submodule baseplan._baseplan.robot; see help() of each name for units
and frames.
"""

from ._baseplan.robot import *  # noqa: F401,F403
from ._baseplan import robot as _ext

__all__ = [n for n in dir(_ext) if not n.startswith("_")]

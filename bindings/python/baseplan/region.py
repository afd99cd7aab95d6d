"""Base grid, region masks and base-region computation (core/region).

Re-exports the extension submodule baseplan._baseplan.region; see help() of each name for units
and frames.
"""

from ._baseplan.region import *  # noqa: F401,F403
from ._baseplan import region as _ext

__all__ = [n for n in dir(_ext) if not n.startswith("_")]

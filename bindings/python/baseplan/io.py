"""Recorded sessions: load_session, Session and its recordings (core/io).

Re-exports the extension submodule baseplan._baseplan.io; see help() of each name for units and
frames.
"""

from ._baseplan.io import *  # noqa: F401,F403
from ._baseplan import io as _ext

__all__ = [n for n in dir(_ext) if not n.startswith("_")]

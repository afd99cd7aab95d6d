"""The recorded-session pipeline: perceive_session, plan_session, write_session_output (session).

Re-exports the extension submodule baseplan._baseplan.session; see help() of each name for units
and frames.
"""

from ._baseplan.session import *  # noqa: F401,F403
from ._baseplan import session as _ext

__all__ = [n for n in dir(_ext) if not n.startswith("_")]

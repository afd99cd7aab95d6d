"""baseplan: plans the sequence of base positions for a mobile manipulator picking parts from
many trays (Xu et al., "Planning a Sequence of Base Positions for a Mobile Manipulator to Perform
Multiple Pick-and-Place Tasks").

Conventions: SI units (m, rad, s); frames REP 103 (x forward, y left, z up); a pose X_AB (frame B
in frame A) is a float64 (4, 4) numpy array; depth images are float32 (H, W) arrays in metres with
NaN for invalid pixels; region masks are uint8 arrays over a region.BaseGrid (flat, index
iy * nx + ix; BaseGrid.reshape gives the (ny, nx) image). Bad input raises baseplan.InputError
(a ValueError).

Submodules mirror the C++ modules: robot, reach, ik, scene, grasp, region, plan, pipeline, io,
perception, session. Every class prints its fields (repr), and options refuse a bad value when it
is set (baseplan.InputError, naming the field).
"""

from ._baseplan import (  # noqa: F401
    InputError,
    __version__,
    from_isometry,
    planar_pose,
    rotation_distance,
    rotation_from_rpy,
    rpy_from_rotation,
    to_isometry,
    wrap_angle,
)
from . import _api
from . import grasp, ik, io, perception, pipeline, plan, reach, region, robot, scene, session  # noqa: F401
from ._baseplan import grasp as _grasp, ik as _ik, io as _io, perception as _perception  # noqa: E402
from ._baseplan import pipeline as _pipeline, plan as _plan, reach as _reach  # noqa: E402
from ._baseplan import region as _region, robot as _robot, scene as _scene  # noqa: E402
from ._baseplan import session as _session  # noqa: E402

for _module in (_grasp, _ik, _io, _perception, _pipeline, _plan, _reach, _region, _robot, _scene,
                _session):
    _api.install(_module)

__all__ = [
    "InputError",
    "__version__",
    "from_isometry",
    "planar_pose",
    "rotation_distance",
    "rotation_from_rpy",
    "rpy_from_rotation",
    "to_isometry",
    "wrap_angle",
    "grasp",
    "ik",
    "io",
    "perception",
    "pipeline",
    "plan",
    "reach",
    "region",
    "robot",
    "scene",
    "session",
]

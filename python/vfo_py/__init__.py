"""vfo: VFO trajectory tracking with skid-slip compensation (Michałek et al., AMCS 2009).

The compiled core lives in ``vfo_py._core``; its names are re-exported here.
"""

from vfo_py._core import *  # noqa: F401,F403
from vfo_py._core import (  # noqa: F401  (names scripts and tests rely on)
    AngleUnwrapper,
    CircleParams,
    CircleTrajectory,
    KalmanAxis,
    KalmanAxisParams,
    KinematicPlant,
    KinematicPlantParams,
    LemniscateParams,
    LemniscateTrajectory,
    LineParams,
    LineTrajectory,
    PoseFilter,
    PoseFilterParams,
    SinusoidParams,
    SinusoidTrajectory,
    SkidSlip,
    SkidSlipEstimator,
    SkidSlipEstimatorParams,
    StationCore,
    TrackingLoop,
    TrackingLoopParams,
    VfoController,
    VfoOutput,
    VfoParams,
    WheelMapping,
    WheelParams,
    atan2c,
    wrap_angle,
)

__version__ = "0.1.0"

"""
vfo: VFO trajectory tracking with skid-slip compensation (Michałek et al., AMCS 2009)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
from . import _vision
__all__: list[str] = ['AUTH_MAX_AGE_US', 'AngleUnwrapper', 'CircleParams', 'CircleTrajectory', 'ClosedLoopSim', 'ClosedLoopStep', 'ConfigKey', 'CorrectedReference', 'DflController', 'DflParams', 'ESTIMATOR_KINDS', 'ExperimentConfig', 'ExperimentParams', 'FrameCounters', 'FrameStatus', 'GroundParams', 'KalmanAxis', 'KalmanAxisParams', 'KanayamaController', 'KanayamaParams', 'KinematicPlant', 'KinematicPlantParams', 'LcmConfig', 'LearningParams', 'LemniscateParams', 'LemniscateTrajectory', 'LineParams', 'LineTrajectory', 'LtvUnicycleController', 'LtvUnicycleParams', 'Mtv3Params', 'Mtv3Plant', 'PAPER_GROUNDS', 'PI', 'PoseFilter', 'PoseFilterParams', 'RamseteController', 'RamseteParams', 'ReferenceSample', 'ScheduleParams', 'SinusoidParams', 'SinusoidTrajectory', 'SkidMemory', 'SkidSlip', 'SkidSlipEstimate', 'SkidSlipEstimator', 'SkidSlipEstimatorParams', 'SkidSlipObserverParams', 'StationCore', 'StationGuardParams', 'TRACKER_KINDS', 'TRAJECTORY_TYPES', 'TrackerOutput', 'TrackingLoop', 'TrackingLoopParams', 'TrackingStatus', 'Trajectory', 'TrajectoryConfig', 'TrueSkidSlip', 'VfoController', 'VfoOutput', 'VfoParams', 'VisionFrame', 'VisionSensor', 'VisionSensorParams', 'WheelCommand', 'WheelMapping', 'WheelParams', 'apply_overrides', 'apply_overrides_toml', 'atan2c', 'compensation_at', 'config_hash', 'config_keys', 'config_keys_markdown', 'default_experiment_config', 'friction_factor', 'ground_preset', 'ground_preset_names', 'load_experiment_config_file', 'make_trajectory', 'memory_hash', 'paper_experiment_config', 'parse_experiment_config', 'parse_toml', 'run_experiment', 'save_map_atomically', 'skid_corrected_reference', 'to_toml', 'trace_signals', 'validate_config', 'wrap_angle']
class AngleUnwrapper:
    """
    Makes a stream of wrapped angles continuous.
    """
    def __init__(self) -> None:
        ...
    def reset(self) -> None:
        ...
    def unwrap(self, wrapped: typing.SupportsFloat | typing.SupportsIndex) -> float:
        ...
    @property
    def initialised(self) -> bool:
        ...
    @property
    def last(self) -> float:
        ...
class ReferenceSample:
    """
    Reference q_t(tau) with derivatives.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def ddx(self) -> float:
        ...
    @ddx.setter
    def ddx(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ddy(self) -> float:
        ...
    @ddy.setter
    def ddy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dx(self) -> float:
        ...
    @dx.setter
    def dx(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dy(self) -> float:
        ...
    @dy.setter
    def dy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def theta(self) -> float:
        ...
    @theta.setter
    def theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u1(self) -> float:
        ...
    @u1.setter
    def u1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u2(self) -> float:
        ...
    @u2.setter
    def u2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x(self) -> float:
        ...
    @x.setter
    def x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        ...
    @y.setter
    def y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Trajectory:
    """
    Base of the reference trajectories.
    """
    def __repr__(self) -> str:
        ...
    def describe(self) -> str:
        ...
    def sample(self, tau: typing.SupportsFloat | typing.SupportsIndex) -> ReferenceSample:
        """
        Reference at time tau [s].
        """
    def sample_many(self, tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 9]"]:
        """
        Array (N, 9): theta, x, y, dx, dy, ddx, ddy, u1, u2 at each tau [s].
        """
class CircleParams:
    """
    Circle; defaults are the paper's.
    """
    _fields: typing.ClassVar[tuple] = ('radius', 'speed', 'center_x', 'center_y', 'start_phase', 'counterclockwise', 'backward')
    def __copy__(self) -> CircleParams:
        ...
    def __deepcopy__(self, memo: dict) -> CircleParams:
        ...
    def __init__(self, *, radius: float = ..., speed: float = ..., center_x: float = ..., center_y: float = ..., start_phase: float = ..., counterclockwise: bool = ..., backward: bool = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def backward(self) -> bool:
        """
        driven in reverse gear (u2t < 0)
        """
    @backward.setter
    def backward(self, arg1: bool) -> None:
        ...
    @property
    def center_x(self) -> float:
        """
        centre x [m]; plausible range [-10000.0, 10000.0] (within 10 km (the station rejects poses beyond 100 m))
        """
    @center_x.setter
    def center_x(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_y(self) -> float:
        """
        centre y [m]; plausible range [-10000.0, 10000.0] (within 10 km (the station rejects poses beyond 100 m))
        """
    @center_y.setter
    def center_y(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def counterclockwise(self) -> bool:
        """
        turning direction
        """
    @counterclockwise.setter
    def counterclockwise(self, arg1: bool) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        circle radius [m]; plausible range (0.0, 1000.0] (> 0; a lab floor, not a race track)
        """
    @radius.setter
    def radius(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed(self) -> float:
        """
        |u2t| > 0; u1t = speed / radius [m/s]; plausible range (0.0, 10.0] (> 0; 10 m/s is 6× the MTv3's top speed r·ω_max)
        """
    @speed.setter
    def speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_phase(self) -> float:
        """
        polar angle of the start point about the centre [rad]; plausible range [-1000.0, 1000.0] (an angle; beyond ±1000 rad a typo)
        """
    @start_phase.setter
    def start_phase(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CircleTrajectory(Trajectory):
    def __init__(self, params: CircleParams = ...) -> None:
        ...
    @property
    def params(self) -> CircleParams:
        ...
class LineParams:
    """
    Straight line.
    """
    _fields: typing.ClassVar[tuple] = ('start_x', 'start_y', 'heading', 'speed', 'backward')
    def __copy__(self) -> LineParams:
        ...
    def __deepcopy__(self, memo: dict) -> LineParams:
        ...
    def __init__(self, *, start_x: float = ..., start_y: float = ..., heading: float = ..., speed: float = ..., backward: bool = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def backward(self) -> bool:
        """
        driven in reverse gear (u2t < 0)
        """
    @backward.setter
    def backward(self, arg1: bool) -> None:
        ...
    @property
    def heading(self) -> float:
        """
        direction of travel along the line [rad]; plausible range [-1000.0, 1000.0] (an angle; beyond ±1000 rad a typo)
        """
    @heading.setter
    def heading(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed(self) -> float:
        """
        |u2t| > 0 [m/s]; plausible range (0.0, 10.0] (> 0; 10 m/s is 6× the MTv3's top speed r·ω_max)
        """
    @speed.setter
    def speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_x(self) -> float:
        """
        start x [m]; plausible range [-10000.0, 10000.0] (within 10 km (the station rejects poses beyond 100 m))
        """
    @start_x.setter
    def start_x(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_y(self) -> float:
        """
        start y [m]; plausible range [-10000.0, 10000.0] (within 10 km (the station rejects poses beyond 100 m))
        """
    @start_y.setter
    def start_y(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LineTrajectory(Trajectory):
    def __init__(self, params: LineParams = ...) -> None:
        ...
    @property
    def params(self) -> LineParams:
        ...
class SinusoidParams:
    """
    Sinusoid about a straight axis.
    """
    _fields: typing.ClassVar[tuple] = ('start_x', 'start_y', 'heading', 'axis_speed', 'amplitude', 'angular_frequency', 'backward')
    def __copy__(self) -> SinusoidParams:
        ...
    def __deepcopy__(self, memo: dict) -> SinusoidParams:
        ...
    def __init__(self, *, start_x: float = ..., start_y: float = ..., heading: float = ..., axis_speed: float = ..., amplitude: float = ..., angular_frequency: float = ..., backward: bool = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def amplitude(self) -> float:
        """
        amplitude a ≥ 0 across the axis [m]; plausible range [0.0, 1000.0] (≥ 0; a lab floor, not a race track)
        """
    @amplitude.setter
    def amplitude(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angular_frequency(self) -> float:
        """
        angular frequency ω ≥ 0 in time [rad/s]; plausible range [0.0, 1000.0] (≥ 0; above 1000 rad/s beyond any camera rate)
        """
    @angular_frequency.setter
    def angular_frequency(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def axis_speed(self) -> float:
        """
        speed v > 0 along the axis [m/s]; plausible range (0.0, 10.0] (> 0; 10 m/s is 6× the MTv3's top speed r·ω_max)
        """
    @axis_speed.setter
    def axis_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def backward(self) -> bool:
        """
        driven in reverse gear (u2t < 0)
        """
    @backward.setter
    def backward(self, arg1: bool) -> None:
        ...
    @property
    def heading(self) -> float:
        """
        direction of the sinusoid's axis [rad]; plausible range [-1000.0, 1000.0] (an angle; beyond ±1000 rad a typo)
        """
    @heading.setter
    def heading(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_x(self) -> float:
        """
        start x [m]; plausible range [-10000.0, 10000.0] (within 10 km (the station rejects poses beyond 100 m))
        """
    @start_x.setter
    def start_x(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_y(self) -> float:
        """
        start y [m]; plausible range [-10000.0, 10000.0] (within 10 km (the station rejects poses beyond 100 m))
        """
    @start_y.setter
    def start_y(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SinusoidTrajectory(Trajectory):
    def __init__(self, params: SinusoidParams = ...) -> None:
        ...
    @property
    def params(self) -> SinusoidParams:
        ...
class LemniscateParams:
    """
    Figure eight (lemniscate of Gerono).
    """
    _fields: typing.ClassVar[tuple] = ('center_x', 'center_y', 'size', 'angular_frequency', 'backward')
    def __copy__(self) -> LemniscateParams:
        ...
    def __deepcopy__(self, memo: dict) -> LemniscateParams:
        ...
    def __init__(self, *, center_x: float = ..., center_y: float = ..., size: float = ..., angular_frequency: float = ..., backward: bool = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def angular_frequency(self) -> float:
        """
        angular frequency ω > 0 (one lap 2π/ω) [rad/s]; plausible range (0.0, 1000.0] (> 0; above 1000 rad/s beyond any camera rate)
        """
    @angular_frequency.setter
    def angular_frequency(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def backward(self) -> bool:
        """
        driven in reverse gear (u2t < 0)
        """
    @backward.setter
    def backward(self, arg1: bool) -> None:
        ...
    @property
    def center_x(self) -> float:
        """
        centre x [m]; plausible range [-10000.0, 10000.0] (within 10 km (the station rejects poses beyond 100 m))
        """
    @center_x.setter
    def center_x(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_y(self) -> float:
        """
        centre y [m]; plausible range [-10000.0, 10000.0] (within 10 km (the station rejects poses beyond 100 m))
        """
    @center_y.setter
    def center_y(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def size(self) -> float:
        """
        half-width a > 0 of the figure eight [m]; plausible range (0.0, 1000.0] (> 0; a lab floor, not a race track)
        """
    @size.setter
    def size(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LemniscateTrajectory(Trajectory):
    def __init__(self, params: LemniscateParams = ...) -> None:
        ...
    @property
    def params(self) -> LemniscateParams:
        ...
class SkidSlip:
    """
    Skid-slip velocity and acceleration, global frame.
    """
    _fields: typing.ClassVar[tuple] = ('omega_s', 'v_s', 'dv_s', 'dv_s_du2')
    def __copy__(self) -> SkidSlip:
        ...
    def __deepcopy__(self, memo: dict) -> SkidSlip:
        ...
    def __init__(self, *, omega_s: float = ..., v_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., dv_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., dv_s_du2: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def acceleration(self, u2: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        dv_s/dt = dv_s + u2 dv_s_du2
        """
    @property
    def dv_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        part of dv_s/dt free of u2 [m/s^2]
        """
    @dv_s.setter
    def dv_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def dv_s_du2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        coefficient of u2 in dv_s/dt [1/s]
        """
    @dv_s_du2.setter
    def dv_s_du2(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def omega_s(self) -> float:
        """
        [rad/s]
        """
    @omega_s.setter
    def omega_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        [v_sx, v_sy] [m/s]
        """
    @v_s.setter
    def v_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class VfoParams:
    """
    VFO gains (paper: k1=2, kp=1).
    """
    _fields: typing.ClassVar[tuple] = ('k1', 'kp', 'epsilon')
    def __copy__(self) -> VfoParams:
        ...
    def __deepcopy__(self, memo: dict) -> VfoParams:
        ...
    def __init__(self, *, k1: float = ..., kp: float = ..., epsilon: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def epsilon(self) -> float:
        """
        radius ε > 0 of the vicinity of H* = 0 in which θ_a is held (section 3) [m/s]; plausible range (0.0, 10.0] (ε > 0; a vicinity above 10 m/s holds θ_a for ever on any ground robot)
        """
    @epsilon.setter
    def epsilon(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k1(self) -> float:
        """
        orienting gain k1 > 0 of (19) [1/s]; plausible range (0.0, 1000.0] (k1 > 0 (19); a heading gain above 1000 1/s is beyond any camera rate)
        """
    @k1.setter
    def k1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kp(self) -> float:
        """
        position gain kp > 0 of (22) [1/s]; plausible range (0.0, 1000.0] (kp > 0 (22); a position gain above 1000 1/s is beyond any camera rate)
        """
    @kp.setter
    def kp(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class VfoOutput:
    """
    One controller evaluation, every signal.
    """
    _fields: typing.ClassVar[tuple] = ('u1', 'u2', 'theta_a', 'dtheta_a', 'e_a', 'H', 'dH', 'e', 'in_vicinity')
    in_vicinity: bool
    def __copy__(self) -> VfoOutput:
        ...
    def __deepcopy__(self, memo: dict) -> VfoOutput:
        ...
    def __init__(self, *, u1: float = ..., u2: float = ..., theta_a: float = ..., dtheta_a: float = ..., e_a: float = ..., H: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., dH: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., e: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., in_vicinity: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def H(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @H.setter
    def H(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def dH(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @dH.setter
    def dH(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def dtheta_a(self) -> float:
        ...
    @dtheta_a.setter
    def dtheta_a(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def e(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @e.setter
    def e(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def e_a(self) -> float:
        ...
    @e_a.setter
    def e_a(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def theta_a(self) -> float:
        ...
    @theta_a.setter
    def theta_a(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u1(self) -> float:
        ...
    @u1.setter
    def u1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u2(self) -> float:
        ...
    @u2.setter
    def u2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class VfoController:
    """
    VFO law with skid-slip compensation, (10)-(20).
    """
    def __init__(self, params: VfoParams = ...) -> None:
        ...
    def compute(self, reference: ReferenceSample, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], slip: SkidSlip = ...) -> VfoOutput:
        """
        Controls for reference sample, pose q=[theta, x, y] and skid-slip estimate.
        """
    def reset(self) -> None:
        ...
    @property
    def params(self) -> VfoParams:
        ...
class TrackerOutput:
    """
    One baseline tracker evaluation.
    """
    _fields: typing.ClassVar[tuple] = ('u1', 'u2', 'e', 'singular')
    def __copy__(self) -> TrackerOutput:
        ...
    def __deepcopy__(self, memo: dict) -> TrackerOutput:
        ...
    def __init__(self, *, u1: float = ..., u2: float = ..., e: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., singular: bool = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def e(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        posture error [e_theta, e_x, e_y] [rad, m, m]
        """
    @e.setter
    def e(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def singular(self) -> bool:
        """
        the law ran its fallback
        """
    @singular.setter
    def singular(self, arg0: bool) -> None:
        ...
    @property
    def u1(self) -> float:
        """
        [rad/s]
        """
    @u1.setter
    def u1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u2(self) -> float:
        """
        [m/s]
        """
    @u2.setter
    def u2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CorrectedReference:
    """
    Reference the wheels must realise under skid-slip.
    """
    _fields: typing.ClassVar[tuple] = ('theta', 'v', 'dtheta', 'omega', 'velocity', 'acceleration', 'singular')
    singular: bool
    def __copy__(self) -> CorrectedReference:
        ...
    def __deepcopy__(self, memo: dict) -> CorrectedReference:
        ...
    def __init__(self, *, theta: float = ..., v: float = ..., dtheta: float = ..., omega: float = ..., velocity: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., acceleration: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., singular: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        [m/s^2]
        """
    @acceleration.setter
    def acceleration(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def dtheta(self) -> float:
        """
        [rad/s]
        """
    @dtheta.setter
    def dtheta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega(self) -> float:
        """
        [rad/s]
        """
    @omega.setter
    def omega(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def theta(self) -> float:
        """
        [rad]
        """
    @theta.setter
    def theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v(self) -> float:
        """
        [m/s]
        """
    @v.setter
    def v(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        q_t' - v_s [m/s]
        """
    @velocity.setter
    def velocity(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class RamseteParams:
    """
    RAMSETE gains (WPILib: b=2, zeta=0.7).
    """
    _fields: typing.ClassVar[tuple] = ('b', 'zeta')
    def __copy__(self) -> RamseteParams:
        ...
    def __deepcopy__(self, memo: dict) -> RamseteParams:
        ...
    def __init__(self, *, b: float = ..., zeta: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def b(self) -> float:
        """
        aggressiveness b > 0 of RAMSETE (WPILib default 2) [rad²/m²]; plausible range (0.0, 1000.0] (b > 0; WPILib suggests 2)
        """
    @b.setter
    def b(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def zeta(self) -> float:
        """
        damping ζ ∈ (0, 1) of RAMSETE (WPILib default 0.7); plausible range (0.0, 1.0) (the RAMSETE damping is defined in (0, 1))
        """
    @zeta.setter
    def zeta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RamseteController:
    """
    RAMSETE (WPILib RamseteController).
    """
    def __init__(self, params: RamseteParams = ...) -> None:
        ...
    def compute(self, reference: ReferenceSample, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], slip: SkidSlip = ...) -> TrackerOutput:
        """
        (u1, u2), posture error and singular flag for reference sample, pose q=[theta, x, y] and skid-slip estimate (zero: the published law).
        """
    def reset(self) -> None:
        ...
    @property
    def params(self) -> RamseteParams:
        ...
class KanayamaParams:
    """
    Kanayama et al. 1990 gains.
    """
    _fields: typing.ClassVar[tuple] = ('kx', 'ky', 'ktheta')
    def __copy__(self) -> KanayamaParams:
        ...
    def __deepcopy__(self, memo: dict) -> KanayamaParams:
        ...
    def __init__(self, *, kx: float = ..., ky: float = ..., ktheta: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def ktheta(self) -> float:
        """
        heading gain K_θ > 0 (Kanayama et al. 1990: 0.16 1/cm) [1/m]; plausible range (0.0, 1000.0] (K_θ > 0; Kanayama's 16 1/m times 60)
        """
    @ktheta.setter
    def ktheta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kx(self) -> float:
        """
        longitudinal gain K_x > 0 (Kanayama et al. 1990: 10) [1/s]; plausible range (0.0, 1000.0] (K_x > 0; above 1000 1/s beyond any camera rate)
        """
    @kx.setter
    def kx(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ky(self) -> float:
        """
        lateral gain K_y > 0 (Kanayama et al. 1990: 6.4e-3 1/cm²) [1/m²]; plausible range (0.0, 10000.0] (K_y > 0; Kanayama's 64 1/m² times 150)
        """
    @ky.setter
    def ky(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class KanayamaController:
    """
    Kanayama et al. 1990 tracking law.
    """
    def __init__(self, params: KanayamaParams = ...) -> None:
        ...
    def compute(self, reference: ReferenceSample, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], slip: SkidSlip = ...) -> TrackerOutput:
        """
        (u1, u2), posture error and singular flag for reference sample, pose q=[theta, x, y] and skid-slip estimate (zero: the published law).
        """
    def reset(self) -> None:
        ...
    @property
    def params(self) -> KanayamaParams:
        ...
class LtvUnicycleParams:
    """
    LTV unicycle LQR tolerances (WPILib defaults).
    """
    _fields: typing.ClassVar[tuple] = ('q_x', 'q_y', 'q_theta', 'r_v', 'r_omega', 'period')
    def __copy__(self) -> LtvUnicycleParams:
        ...
    def __deepcopy__(self, memo: dict) -> LtvUnicycleParams:
        ...
    def __init__(self, *, q_x: float = ..., q_y: float = ..., q_theta: float = ..., r_v: float = ..., r_omega: float = ..., period: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def period(self) -> float:
        """
        discretisation period T > 0 of the LQR: the frame period 1/[sensor] rate [s]; plausible range [1e-04, 1.0] (a frame period of a 1 Hz … 10 kHz camera)
        """
    @period.setter
    def period(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q_theta(self) -> float:
        """
        tolerated heading error (WPILib 2) [rad]; plausible range (0.0, 100.0] (a tolerance beyond 100 rad means no heading feedback)
        """
    @q_theta.setter
    def q_theta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q_x(self) -> float:
        """
        tolerated longitudinal error, Q = diag(1/q²) (Bryson; WPILib 0.0625) [m]; plausible range (0.0, 100.0] (a tolerance beyond 100 m means no position feedback)
        """
    @q_x.setter
    def q_x(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q_y(self) -> float:
        """
        tolerated lateral error (WPILib 0.125) [m]; plausible range (0.0, 100.0] (a tolerance beyond 100 m means no position feedback)
        """
    @q_y.setter
    def q_y(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_omega(self) -> float:
        """
        tolerated yaw-rate correction (WPILib 2) [rad/s]; plausible range (0.0, 1000.0] (beyond 1000 rad/s no ground robot follows the correction)
        """
    @r_omega.setter
    def r_omega(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_v(self) -> float:
        """
        tolerated speed correction, R = diag(1/r²) (WPILib 1) [m/s]; plausible range (0.0, 100.0] (beyond 100 m/s no ground robot follows the correction)
        """
    @r_v.setter
    def r_v(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LtvUnicycleController:
    """
    LTV unicycle LQR (WPILib LTVUnicycleController).
    """
    def __init__(self, params: LtvUnicycleParams = ...) -> None:
        ...
    def compute(self, reference: ReferenceSample, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], slip: SkidSlip = ...) -> TrackerOutput:
        """
        (u1, u2), posture error and singular flag for reference sample, pose q=[theta, x, y] and skid-slip estimate (zero: the published law).
        """
    def gain(self, v: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 3]"]:
        """
        LQR gain K (2x3) at speed v [m/s].
        """
    def reset(self) -> None:
        ...
    @property
    def params(self) -> LtvUnicycleParams:
        ...
class DflParams:
    """
    Dynamic feedback linearisation gains.
    """
    _fields: typing.ClassVar[tuple] = ('kp', 'kd', 'min_speed', 'period')
    def __copy__(self) -> DflParams:
        ...
    def __deepcopy__(self, memo: dict) -> DflParams:
        ...
    def __init__(self, *, kp: float = ..., kd: float = ..., min_speed: float = ..., period: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def kd(self) -> float:
        """
        velocity gain kd > 0 of the linearised output [1/s]; plausible range (0.0, 1000.0] (kd > 0; above 1000 1/s beyond any camera rate)
        """
    @kd.setter
    def kd(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kp(self) -> float:
        """
        position gain kp > 0 of the linearised output y = (x, y) [1/s²]; plausible range (0.0, 10000.0] (kp > 0; above 1e4 1/s² beyond any camera rate)
        """
    @kp.setter
    def kp(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_speed(self) -> float:
        """
        |ξ| below this divides by ±min_speed (the singularity ξ = 0) [m/s]; plausible range (0.0, 10.0] (> 0 (the singularity); above any ground robot's speed)
        """
    @min_speed.setter
    def min_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def period(self) -> float:
        """
        integration period T > 0 of the speed state ξ: the frame period 1/[sensor] rate [s]; plausible range [1e-04, 1.0] (a frame period of a 1 Hz … 10 kHz camera)
        """
    @period.setter
    def period(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DflController:
    """
    Dynamic feedback linearisation (Oriolo et al. 2002).
    """
    def __init__(self, params: DflParams = ...) -> None:
        ...
    def compute(self, reference: ReferenceSample, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], slip: SkidSlip = ...) -> TrackerOutput:
        """
        (u1, u2), posture error and singular flag for reference sample, pose q=[theta, x, y] and skid-slip estimate (zero: the published law).
        """
    def limit(self, scale: typing.SupportsFloat | typing.SupportsIndex, max_speed: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        The wheel mapping scaled the last command by scale in [0, 1]; the wheels give at most max_speed = r omega_max [m/s]: anti-windup of xi.
        """
    def reset(self) -> None:
        ...
    @property
    def params(self) -> DflParams:
        ...
    @property
    def xi(self) -> float:
        """
        speed state xi after the last call [m/s]
        """
class WheelParams:
    """
    Differential-drive geometry and wheel limit.
    """
    _fields: typing.ClassVar[tuple] = ('wheel_radius', 'track_width', 'omega_max')
    def __copy__(self) -> WheelParams:
        ...
    def __deepcopy__(self, memo: dict) -> WheelParams:
        ...
    def __init__(self, *, wheel_radius: float = ..., track_width: float = ..., omega_max: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def omega_max(self) -> float:
        """
        largest wheel speed command; larger pairs are rescaled, curvature kept [rad/s]; plausible range (0.0, 10000.0] (> 0; 1e4 rad/s is ~100 000 rpm at the wheel)
        """
    @omega_max.setter
    def omega_max(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_width(self) -> float:
        """
        controller's track width b (default: [robot] track_width) [m]; plausible range (0.0, 10.0] (> 0; a robot up to 10 m wide)
        """
    @track_width.setter
    def track_width(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_radius(self) -> float:
        """
        controller's wheel radius r (default: [robot] wheel_radius) [m]; plausible range (0.0, 1.0] (> 0; a wheel up to 2 m across)
        """
    @wheel_radius.setter
    def wheel_radius(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class WheelCommand:
    """
    Rescaled wheel speeds.
    """
    _fields: typing.ClassVar[tuple] = ('omega_left', 'omega_right', 'scale', 'u_applied')
    def __copy__(self) -> WheelCommand:
        ...
    def __deepcopy__(self, memo: dict) -> WheelCommand:
        ...
    def __init__(self, *, omega_left: float = ..., omega_right: float = ..., scale: float = ..., u_applied: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def omega_left(self) -> float:
        """
        [rad/s]
        """
    @omega_left.setter
    def omega_left(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega_right(self) -> float:
        """
        [rad/s]
        """
    @omega_right.setter
    def omega_right(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def scale(self) -> float:
        """
        common factor in (0, 1]
        """
    @scale.setter
    def scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u_applied(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        [u1, u2] realised by the wheels
        """
    @u_applied.setter
    def u_applied(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class WheelMapping:
    """
    (u1, u2) <-> (omega_L, omega_R) with rescaling.
    """
    def __init__(self, params: WheelParams = ...) -> None:
        ...
    def to_platform(self, omega_left: typing.SupportsFloat | typing.SupportsIndex, omega_right: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    def to_wheels(self, u1: typing.SupportsFloat | typing.SupportsIndex, u2: typing.SupportsFloat | typing.SupportsIndex) -> WheelCommand:
        ...
    @property
    def params(self) -> WheelParams:
        ...
class KalmanAxisParams:
    """
    Noise model of one filter axis (27)-(28).
    """
    _fields: typing.ClassVar[tuple] = ('sigma_q', 'sigma_v', 'sigma_a', 'sigma_y', 'initial_sigma_v', 'initial_sigma_a')
    def __copy__(self) -> KalmanAxisParams:
        ...
    def __deepcopy__(self, memo: dict) -> KalmanAxisParams:
        ...
    def __init__(self, *, sigma_q: float = ..., sigma_v: float = ..., sigma_a: float = ..., sigma_y: float = ..., initial_sigma_v: float = ..., initial_sigma_a: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def initial_sigma_a(self) -> float:
        """
        initial acceleration spread σa0 of P0 [m/s² | rad/s²]; plausible range (0.0, 10000.0] (> 0; beyond 1e4 m/s² (rad/s²) P0 is ill-conditioned)
        """
    @initial_sigma_a.setter
    def initial_sigma_a(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_sigma_v(self) -> float:
        """
        initial velocity spread σv0 of P0 [m/s | rad/s]; plausible range (0.0, 1000.0] (> 0; beyond 1000 m/s (rad/s) P0 is ill-conditioned)
        """
    @initial_sigma_v.setter
    def initial_sigma_v(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_a(self) -> float:
        """
        process noise σa on the acceleration per step (27) [m/s² | rad/s²]; plausible range [0.0, 1000.0] (≥ 0; 1000 m/s² (rad/s²) per step is no model at all)
        """
    @sigma_a.setter
    def sigma_a(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_q(self) -> float:
        """
        process noise σq on the displacement per step (27) [m | rad]; plausible range [0.0, 100.0] (≥ 0; 100 m (rad) per step is no model at all)
        """
    @sigma_q.setter
    def sigma_q(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_v(self) -> float:
        """
        process noise σv on the velocity per step (27) [m/s | rad/s]; plausible range [0.0, 100.0] (≥ 0; 100 m/s (rad/s) per step is no model at all)
        """
    @sigma_v.setter
    def sigma_v(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_y(self) -> float:
        """
        measurement noise σy (28) [m | rad]; plausible range (0.0, 10.0] (> 0; a camera with 10 m (rad) noise measures nothing)
        """
    @sigma_y.setter
    def sigma_y(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class KalmanAxis:
    """
    Kalman filter of one pose coordinate, state [q, v, a].
    """
    @staticmethod
    def transition(T: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    def __init__(self, params: KalmanAxisParams = ...) -> None:
        ...
    def correct(self, y: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def initialise(self, y: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def predict(self, T: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def predicted(self, T: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def covariance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def initialised(self) -> bool:
        ...
    @property
    def params(self) -> KalmanAxisParams:
        ...
    @property
    def state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
class FrameStatus:
    """
    Members:
    
      INITIALISED
    
      ACCEPTED
    
      PREDICTED_ONLY
    
      REJECTED_TIMESTAMP
    """
    ACCEPTED: typing.ClassVar[FrameStatus]
    INITIALISED: typing.ClassVar[FrameStatus]
    PREDICTED_ONLY: typing.ClassVar[FrameStatus]
    REJECTED_TIMESTAMP: typing.ClassVar[FrameStatus]
    __members__: typing.ClassVar[dict[str, FrameStatus]]
    @typing.overload
    def __eq__(self, other: FrameStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: FrameStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class PoseFilterParams:
    """
    Noise models of the theta and x/y axes.
    """
    _fields: typing.ClassVar[tuple] = ('theta', 'position')
    def __copy__(self) -> PoseFilterParams:
        ...
    def __deepcopy__(self, memo: dict) -> PoseFilterParams:
        ...
    def __init__(self, *, theta: KalmanAxisParams = ..., position: KalmanAxisParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def position(self) -> KalmanAxisParams:
        """
        Kalman filters of x and y (27)–(28)
        """
    @position.setter
    def position(self, arg1: KalmanAxisParams) -> None:
        ...
    @property
    def theta(self) -> KalmanAxisParams:
        """
        Kalman filter of θ (27)–(28)
        """
    @theta.setter
    def theta(self, arg1: KalmanAxisParams) -> None:
        ...
class PoseFilter:
    """
    Three Kalman axes for theta, x, y with theta unwrapping.
    """
    def __init__(self, params: PoseFilterParams = ...) -> None:
        ...
    def axis(self, i: typing.SupportsInt | typing.SupportsIndex) -> KalmanAxis:
        ...
    def predict_to(self, t: typing.SupportsFloat | typing.SupportsIndex) -> FrameStatus:
        ...
    def reset(self) -> None:
        ...
    def update(self, t: typing.SupportsFloat | typing.SupportsIndex, theta: typing.SupportsFloat | typing.SupportsIndex, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex) -> FrameStatus:
        ...
    @property
    def acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def initialised(self) -> bool:
        ...
    @property
    def pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def time(self) -> float:
        ...
    @property
    def velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
class SkidSlipEstimatorParams:
    """
    Cautious coefficients (paper: 0.45, 0.4, 0.4) and T_f.
    """
    _fields: typing.ClassVar[tuple] = ('delta_omega', 'delta_x', 'delta_y', 'u2_rate_time_constant', 'align_to_filter_time')
    def __copy__(self) -> SkidSlipEstimatorParams:
        ...
    def __deepcopy__(self, memo: dict) -> SkidSlipEstimatorParams:
        ...
    def __init__(self, *, delta_omega: float = ..., delta_x: float = ..., delta_y: float = ..., u2_rate_time_constant: float = ..., align_to_filter_time: bool = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def align_to_filter_time(self) -> bool:
        """
        project u2⁻ on the heading at t + T/2, the instant ẑ_v refers to (false: literal (30)–(31))
        """
    @align_to_filter_time.setter
    def align_to_filter_time(self, arg1: bool) -> None:
        ...
    @property
    def delta_omega(self) -> float:
        """
        cautious coefficient δω ∈ [0, 1] of (29); plausible range [0.0, 1.0] (a cautious coefficient of (29))
        """
    @delta_omega.setter
    def delta_omega(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def delta_x(self) -> float:
        """
        cautious coefficient δx ∈ [0, 1] of (30); plausible range [0.0, 1.0] (a cautious coefficient of (30))
        """
    @delta_x.setter
    def delta_x(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def delta_y(self) -> float:
        """
        cautious coefficient δy ∈ [0, 1] of (31); plausible range [0.0, 1.0] (a cautious coefficient of (31))
        """
    @delta_y.setter
    def delta_y(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u2_rate_time_constant(self) -> float:
        """
        time constant T_f > 0 of the low-pass on the finite difference of u2 [s]; plausible range (0.0, 100.0] (T_f > 0; a low-pass slower than 100 s never follows u2)
        """
    @u2_rate_time_constant.setter
    def u2_rate_time_constant(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SkidSlipObserverParams:
    """
    Extended-state skid-slip observer (kind 'observer').
    """
    _fields: typing.ClassVar[tuple] = ('position_noise', 'heading_noise', 'skid_rate', 'yaw_skid_rate', 'coefficient_rate', 'drift_rate', 'feedforward', 'max_skid_angle')
    def __copy__(self) -> SkidSlipObserverParams:
        ...
    def __deepcopy__(self, memo: dict) -> SkidSlipObserverParams:
        ...
    def __init__(self, *, position_noise: float = ..., heading_noise: float = ..., skid_rate: float = ..., yaw_skid_rate: float = ..., coefficient_rate: float = ..., drift_rate: float = ..., feedforward: bool = ..., max_skid_angle: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def coefficient_rate(self) -> float:
        """
        random-walk rate of the skid's coefficients on the lateral/longitudinal acceleration [s per √s]; plausible range [0.0, 100.0] (≥ 0; 100 s per √s is no model at all)
        """
    @coefficient_rate.setter
    def coefficient_rate(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def drift_rate(self) -> float:
        """
        random-walk rate of the world-frame drift (a sloped floor) [m/s per √s]; plausible range [0.0, 100.0] (≥ 0; 100 m/s per √s is no model at all)
        """
    @drift_rate.setter
    def drift_rate(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def feedforward(self) -> bool:
        """
        learn the skid's dependence on the reference accelerations (false: constant terms only)
        """
    @feedforward.setter
    def feedforward(self, arg1: bool) -> None:
        ...
    @property
    def heading_noise(self) -> float:
        """
        heading change the skid model does not explain, per √s; 0: σy(θ)/√T [rad/√s]; plausible range [0.0, 10.0] (≥ 0; 10 rad/√s is no model at all)
        """
    @heading_noise.setter
    def heading_noise(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_skid_angle(self) -> float:
        """
        largest skid angle atan(|v_s^l|/|u2t|) fed back: beyond it the wheels slide [rad]; plausible range [0.0, 1.5] (an angle below π/2 (the observer's own check))
        """
    @max_skid_angle.setter
    def max_skid_angle(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position_noise(self) -> float:
        """
        displacement the skid model does not explain, per √s; 0: one vision σy per frame (σy/√T) [m/√s]; plausible range [0.0, 10.0] (≥ 0; 10 m/√s is no model at all)
        """
    @position_noise.setter
    def position_noise(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def skid_rate(self) -> float:
        """
        random-walk rate of the constant robot-frame skid [m/s per √s]; plausible range (0.0, 100.0] (> 0; 100 m/s per √s is no model at all)
        """
    @skid_rate.setter
    def skid_rate(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_skid_rate(self) -> float:
        """
        random-walk rate of the constant yaw-rate skid [rad/s per √s]; plausible range (0.0, 100.0] (> 0; 100 rad/s per √s is no model at all)
        """
    @yaw_skid_rate.setter
    def yaw_skid_rate(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LearningParams:
    """
    Spatial skid memory ([learning], off by default).
    """
    _fields: typing.ClassVar[tuple] = ('enabled', 'cell_size', 'extent', 'heading_bins', 'lead', 'learning_gain', 'q_length', 'forgetting', 'smoothing_window', 'sliding_angle', 'slide_weight', 'pass_gap', 'settle', 'distrust', 'memory_passes', 'confident_passes', 'max_share', 'max_correction', 'map_file', 'save_file')
    def __copy__(self) -> LearningParams:
        ...
    def __deepcopy__(self, memo: dict) -> LearningParams:
        ...
    def __init__(self, *, enabled: bool = ..., cell_size: float = ..., extent: float = ..., heading_bins: int = ..., lead: float = ..., learning_gain: float = ..., q_length: float = ..., forgetting: float = ..., smoothing_window: float = ..., sliding_angle: float = ..., slide_weight: float = ..., pass_gap: float = ..., settle: float = ..., distrust: float = ..., memory_passes: float = ..., confident_passes: float = ..., max_share: float = ..., max_correction: float = ..., map_file: str = ..., save_file: str = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def cell_size(self) -> float:
        """
        grid spacing of the skid memory over the floor [m]; plausible range [0.001, 10.0] (a millimetre … 10 m (the memory's own check))
        """
    @cell_size.setter
    def cell_size(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def confident_passes(self) -> float:
        """
        weight of a place at full confidence [passes]; plausible range [0.001, 1e+06] (> 0 and ≤ memory_passes (the memory's own check))
        """
    @confident_passes.setter
    def confident_passes(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def distrust(self) -> float:
        """
        how fast a place whose miss opposes what it learned loses its earlier passes (0: never); plausible range [0.0, 1000.0] (≥ 0 (the memory's own check))
        """
    @distrust.setter
    def distrust(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def enabled(self) -> bool:
        """
        learn the skid-slip per place of the floor and feed it ahead of time (off: the estimator alone)
        """
    @enabled.setter
    def enabled(self, arg1: bool) -> None:
        ...
    @property
    def extent(self) -> float:
        """
        side of the square mapped region, centred on the reference's [m]; plausible range [0.001, 1000.0] (≥ one cell; a lab floor up to 1 km (at most 4095 cells per side))
        """
    @extent.setter
    def extent(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def forgetting(self) -> float:
        """
        leak of the learned correction towards zero at each update of a place (ILC's Q < 1: bounds the learning noise); plausible range [0.0, 0.999] (in [0, 1) (the memory's own check))
        """
    @forgetting.setter
    def forgetting(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_bins(self) -> int:
        """
        heading bins over 2π: the skid depends on the direction of travel; plausible range [1.0, 64.0] (1 … 64 (the memory's own check))
        """
    @heading_bins.setter
    def heading_bins(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def lead(self) -> float:
        """
        ILC phase lead: the memory is read this much further along the reference than the law's instant [s]; plausible range [0.0, 10.0] (≥ 0; beyond 10 s the robot is somewhere else)
        """
    @lead.setter
    def lead(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def learning_gain(self) -> float:
        """
        ILC gain: share of the skid the compensation missed (−(ė + kp e)) added per pass; plausible range [0.0, 10.0] (in [0, 10] (the memory's own check))
        """
    @learning_gain.setter
    def learning_gain(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def map_file(self) -> str:
        """
        skid map read at start (format in skid_memory.hpp; empty: start empty)
        """
    @map_file.setter
    def map_file(self, arg1: str) -> None:
        ...
    @property
    def max_correction(self) -> float:
        """
        largest correction of the velocity skid per axis [m/s]; plausible range [0.0, 100.0] (≥ 0; 100 m/s is no bound)
        """
    @max_correction.setter
    def max_correction(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_share(self) -> float:
        """
        largest confidence given to the memory's correction; plausible range [0.0, 1.0] (a share in [0, 1])
        """
    @max_share.setter
    def max_share(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def memory_passes(self) -> float:
        """
        weight a place keeps at most (passes over it): beyond it older laps are forgotten [passes]; plausible range [0.001, 1e+06] (> 0 (the memory's own check))
        """
    @memory_passes.setter
    def memory_passes(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pass_gap(self) -> float:
        """
        path travelled away from a place after which its next visit is a new pass [m]; plausible range [0.0, 1000.0] (≥ 0 (the memory's own check))
        """
    @pass_gap.setter
    def pass_gap(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q_length(self) -> float:
        """
        ILC Q-filter: path length over which the missed skid is averaged before it is learned [m]; plausible range [0.0, 10.0] (≥ 0 (the memory's own check))
        """
    @q_length.setter
    def q_length(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def save_file(self) -> str:
        """
        skid map written atomically at each run's end (vfo-station: STOP, run complete, FAULT, signal; never by vfo replay; empty: not saved)
        """
    @save_file.setter
    def save_file(self, arg1: str) -> None:
        ...
    @property
    def settle(self) -> float:
        """
        time after the compensator is switched on before the memory learns (the loop's own transient) [s]; plausible range [0.0, 1000.0] (≥ 0 (the memory's own check))
        """
    @settle.setter
    def settle(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def slide_weight(self) -> float:
        """
        weight a frame still learns with where the wheels slide (0: nothing learned there; 0.05 with lead 0.05 s: docs/skid_memory.md); plausible range [0.0, 1.0] (in [0, 1] (the memory's own check))
        """
    @slide_weight.setter
    def slide_weight(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sliding_angle(self) -> float:
        """
        skid angle measured after the fact beyond which a place learns nothing (the wheels slide) [rad]; plausible range [0.001, 1.5] (an angle below π/2 (the memory's own check))
        """
    @sliding_angle.setter
    def sliding_angle(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def smoothing_window(self) -> float:
        """
        window over which the skid really had is measured after the fact (where the wheels slide) [s]; plausible range [0.001, 1.0] (a frame … a second (the memory's own check))
        """
    @smoothing_window.setter
    def smoothing_window(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SkidMemory:
    """
    ILC skid correction per place of the floor (kernel regression on a grid).
    """
    def __init__(self, params: LearningParams, centre_x: typing.SupportsFloat | typing.SupportsIndex, centre_y: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def arrays(self) -> dict:
        """
        The map as NumPy arrays: x [n], y [n] (corner positions, m), weight [heading_bins, n, n] (passes), value [heading_bins, n, n, 2] ([v_sx^l, v_sy^l], m/s), indexed [ih, iy, ix].
        """
    def clear(self) -> None:
        ...
    def commit_all(self) -> None:
        ...
    def load(self, path: str) -> None:
        ...
    def mean(self, ix: typing.SupportsInt | typing.SupportsIndex, iy: typing.SupportsInt | typing.SupportsIndex, ih: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    def query(self, pose: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], odometer: typing.SupportsFloat | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], float]:
        """
        (value [v_sx^l, v_sy^l], confidence) at pose [theta, x, y]
        """
    def save(self, path: str) -> None:
        ...
    def update(self, pose: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], value: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], distance: typing.SupportsFloat | typing.SupportsIndex, odometer: typing.SupportsFloat | typing.SupportsIndex, weight: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def weight(self, ix: typing.SupportsInt | typing.SupportsIndex, iy: typing.SupportsInt | typing.SupportsIndex, ih: typing.SupportsInt | typing.SupportsIndex) -> float:
        ...
    @property
    def cell_size(self) -> float:
        ...
    @property
    def cells(self) -> int:
        ...
    @property
    def centre_x(self) -> float:
        ...
    @property
    def centre_y(self) -> float:
        ...
    @property
    def heading_bins(self) -> int:
        ...
class SkidSlipEstimate:
    """
    Estimate (29)-(33) and its local frame.
    """
    _fields: typing.ClassVar[tuple] = ('slip', 'v_s_local', 'raw', 'v_s_local_raw', 'du2_filtered')
    raw: SkidSlip
    slip: SkidSlip
    def __copy__(self) -> SkidSlipEstimate:
        ...
    def __deepcopy__(self, memo: dict) -> SkidSlipEstimate:
        ...
    def __init__(self, *, slip: typing.Any = ..., v_s_local: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., raw: typing.Any = ..., v_s_local_raw: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., du2_filtered: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def du2_filtered(self) -> float:
        ...
    @du2_filtered.setter
    def du2_filtered(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_s_local(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @v_s_local.setter
    def v_s_local(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def v_s_local_raw(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @v_s_local_raw.setter
    def v_s_local_raw(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class SkidSlipEstimator:
    """
    Skid-slip estimator (29)-(33).
    """
    def __init__(self, params: SkidSlipEstimatorParams = ...) -> None:
        ...
    def estimate(self, filter: PoseFilter) -> SkidSlipEstimate:
        ...
    def record_control(self, t: typing.SupportsFloat | typing.SupportsIndex, u1: typing.SupportsFloat | typing.SupportsIndex, u2: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def reset(self) -> None:
        ...
    @property
    def du2_filtered(self) -> float:
        ...
    @property
    def params(self) -> SkidSlipEstimatorParams:
        ...
    @property
    def u1_previous(self) -> float:
        ...
    @property
    def u2_previous(self) -> float:
        ...
class KinematicPlantParams:
    """
    RK4 step of the kinematic plant.
    """
    _fields: typing.ClassVar[tuple] = ('step')
    def __copy__(self) -> KinematicPlantParams:
        ...
    def __deepcopy__(self, memo: dict) -> KinematicPlantParams:
        ...
    def __init__(self, *, step: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def step(self) -> float:
        """
        [s]
        """
    @step.setter
    def step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class KinematicPlant:
    """
    Kinematic model (2): qdot = G(q)u + v_s, integrated by RK4.
    """
    def __init__(self, *, params: KinematicPlantParams = ..., skid_slip: typing.Any = None) -> None:
        """
        skid_slip: None, a constant [omega_s, v_sx, v_sy], or a callable f(t, q, u) -> 3-vector.
        """
    def advance(self, duration: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def reset(self, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], t0: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def set_input(self, u1: typing.SupportsFloat | typing.SupportsIndex, u2: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def input(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def pose_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def skid_slip(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def time(self) -> float:
        ...
class GroundParams:
    """
    Wheel-ground friction (regularised Coulomb).
    """
    _fields: typing.ClassVar[tuple] = ('name', 'mu', 'creep_longitudinal', 'creep_lateral', 'support_mu', 'support_creep', 'mu_variation', 'patch_size', 'field_seed', 'field_grid')
    def __copy__(self) -> GroundParams:
        ...
    def __deepcopy__(self, memo: dict) -> GroundParams:
        ...
    def __init__(self, *, name: str = ..., mu: float = ..., creep_longitudinal: float = ..., creep_lateral: float = ..., support_mu: float = ..., support_creep: float = ..., mu_variation: float = ..., patch_size: float = ..., field_seed: int = ..., field_grid: bool = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def creep_lateral(self) -> float:
        """
        the same, lateral direction [m/s]; plausible range (0.0, 10.0] (> 0; above 10 m/s there is no traction)
        """
    @creep_lateral.setter
    def creep_lateral(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def creep_longitudinal(self) -> float:
        """
        longitudinal slip speed at which the force reaches tanh(1) of μN [m/s]; plausible range (0.0, 10.0] (> 0; above 10 m/s there is no traction)
        """
    @creep_longitudinal.setter
    def creep_longitudinal(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def field_grid(self) -> bool:
        """
        sample the friction field from its interpolation grid (false: the exact sum of modes, to check the grid)
        """
    @field_grid.setter
    def field_grid(self, arg1: bool) -> None:
        ...
    @property
    def field_seed(self) -> int:
        """
        seed of the friction field's realisation
        """
    @field_seed.setter
    def field_seed(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mu(self) -> float:
        """
        wheel–ground Coulomb coefficient (force saturates at μN); plausible range (0.0, 10.0] (> 0; rubber on dry concrete is ~1, adhesives ~3)
        """
    @mu.setter
    def mu(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mu_variation(self) -> float:
        """
        relative RMS of μ over the ground, in [0, 1] (0: uniform ground); plausible range [0.0, 1.0] (a relative RMS in [0, 1])
        """
    @mu_variation.setter
    def mu_variation(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def name(self) -> str:
        """
        preset name ("A", "C+overrides", "custom"), for messages and logs
        """
    @name.setter
    def name(self, arg1: str) -> None:
        ...
    @property
    def patch_size(self) -> float:
        """
        size of the friction patches [m]; plausible range (0.0, 1000.0] (> 0; patches beyond 1 km are one uniform ground)
        """
    @patch_size.setter
    def patch_size(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def support_creep(self) -> float:
        """
        regularisation speed of the support friction [m/s]; plausible range (0.0, 10.0] (> 0; as the creep speeds)
        """
    @support_creep.setter
    def support_creep(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def support_mu(self) -> float:
        """
        Coulomb coefficient of the passive support; plausible range [0.0, 10.0] (≥ 0; as μ)
        """
    @support_mu.setter
    def support_mu(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Mtv3Params:
    """
    Simulated MTv3: body, wheels, motors, PI loops.
    """
    _fields: typing.ClassVar[tuple] = ('mass', 'yaw_inertia', 'com_offset', 'support_x', 'gravity', 'wheel_radius', 'track_width', 'wheel_inertia', 'wheel_damping', 'stall_torque', 'free_speed', 'motor_time_constant', 'pi_kp', 'pi_ki', 'pi_antiwindup', 'dt')
    def __copy__(self) -> Mtv3Params:
        ...
    def __deepcopy__(self, memo: dict) -> Mtv3Params:
        ...
    def __init__(self, *, mass: float = ..., yaw_inertia: float = ..., com_offset: float = ..., support_x: float = ..., gravity: float = ..., wheel_radius: float = ..., track_width: float = ..., wheel_inertia: float = ..., wheel_damping: float = ..., stall_torque: float = ..., free_speed: float = ..., motor_time_constant: float = ..., pi_kp: float = ..., pi_ki: float = ..., pi_antiwindup: float = ..., dt: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def com_offset(self) -> float:
        """
        centre of mass ahead (+) of the wheel axle [m]; plausible range [-10.0, 10.0] (within a robot 20 m long)
        """
    @com_offset.setter
    def com_offset(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        largest RK4 step of the plant (stiff grounds are sub-stepped) [s]; plausible range [1e-05, 0.001] (the plant's own bounds: ≥ 1e-5 s (cost), ≤ 1 ms (accuracy))
        """
    @dt.setter
    def dt(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def free_speed(self) -> float:
        """
        no-load wheel speed at full voltage (back-EMF limit) [rad/s]; plausible range (0.0, 10000.0] (> 0; 1e4 rad/s is ~100 000 rpm at the wheel)
        """
    @free_speed.setter
    def free_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gravity(self) -> float:
        """
        gravitational acceleration [m/s²]; plausible range (0.0, 100.0] (> 0; any planet (Earth 9.81))
        """
    @gravity.setter
    def gravity(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mass(self) -> float:
        """
        robot mass [kg]; plausible range (0.0, 1000.0] (a mobile robot, not a vehicle: up to a tonne)
        """
    @mass.setter
    def mass(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def motor_time_constant(self) -> float:
        """
        lag from torque demand to torque [s]; plausible range (0.0, 10.0] (> 0; a motor slower than 10 s is no actuator)
        """
    @motor_time_constant.setter
    def motor_time_constant(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pi_antiwindup(self) -> float:
        """
        back-calculation rate of the PI anti-windup [1/s]; plausible range [0.0, 1e+06] (≥ 0; beyond 1e6 1/s faster than the plant step)
        """
    @pi_antiwindup.setter
    def pi_antiwindup(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pi_ki(self) -> float:
        """
        integral gain of the on-board wheel-speed PI loop [N m/rad]; plausible range [0.0, 1e+06] (≥ 0; beyond 1e6 N m/rad the PI is unstable at the plant step)
        """
    @pi_ki.setter
    def pi_ki(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pi_kp(self) -> float:
        """
        proportional gain of the on-board wheel-speed PI loop [N m s/rad]; plausible range (0.0, 10000.0] (> 0; beyond 1e4 N m s/rad the PI is unstable at the plant step)
        """
    @pi_kp.setter
    def pi_kp(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stall_torque(self) -> float:
        """
        current-limited motor torque at the wheel [N m]; plausible range (0.0, 10000.0] (> 0; up to a tonne-sized robot)
        """
    @stall_torque.setter
    def stall_torque(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def support_x(self) -> float:
        """
        passive support (skid) position ahead (+) of the axle [m]; plausible range [-10.0, 10.0] (within a robot 20 m long)
        """
    @support_x.setter
    def support_x(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_width(self) -> float:
        """
        distance b between the wheel contact points [m]; plausible range (0.0, 10.0] (> 0; a robot up to 10 m wide)
        """
    @track_width.setter
    def track_width(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_damping(self) -> float:
        """
        gearbox viscous loss at the wheel [N m s/rad]; plausible range [0.0, 100.0] (≥ 0; beyond 100 N m s/rad the wheel cannot turn)
        """
    @wheel_damping.setter
    def wheel_damping(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_inertia(self) -> float:
        """
        wheel + reflected rotor inertia about the wheel axis [kg m²]; plausible range (0.0, 10.0] (> 0; a 2 m wheel of 20 kg is 10 kg m²)
        """
    @wheel_inertia.setter
    def wheel_inertia(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_radius(self) -> float:
        """
        wheel radius r of the real robot [m]; plausible range (0.0, 1.0] (> 0; a wheel up to 2 m across)
        """
    @wheel_radius.setter
    def wheel_radius(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_inertia(self) -> float:
        """
        yaw inertia about the centre of mass [kg m²]; plausible range (0.0, 1000.0] (> 0; up to a tonne-sized robot)
        """
    @yaw_inertia.setter
    def yaw_inertia(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TrueSkidSlip:
    """
    The plant's true skid-slip of model (2).
    """
    _fields: typing.ClassVar[tuple] = ('omega_s', 'v_s', 'v_s_local', 'delta_s', 'omega_s_wheels', 'v_s_wheels', 'v_s_local_wheels')
    def __copy__(self) -> TrueSkidSlip:
        ...
    def __deepcopy__(self, memo: dict) -> TrueSkidSlip:
        ...
    def __init__(self, *, omega_s: float = ..., v_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., v_s_local: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., delta_s: float = ..., omega_s_wheels: float = ..., v_s_wheels: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., v_s_local_wheels: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def delta_s(self) -> float:
        ...
    @delta_s.setter
    def delta_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega_s(self) -> float:
        ...
    @omega_s.setter
    def omega_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega_s_wheels(self) -> float:
        ...
    @omega_s_wheels.setter
    def omega_s_wheels(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @v_s.setter
    def v_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def v_s_local(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @v_s_local.setter
    def v_s_local(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def v_s_local_wheels(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @v_s_local_wheels.setter
    def v_s_local_wheels(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def v_s_wheels(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @v_s_wheels.setter
    def v_s_wheels(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class Mtv3Plant:
    """
    Planar dynamics of the MTv3 on a slippery ground, RK4.
    """
    def __init__(self, params: Mtv3Params = ..., ground: GroundParams = ...) -> None:
        ...
    def advance(self, duration: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def reset(self, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], forward_speed: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def set_drive_enabled(self, enabled: bool) -> None:
        ...
    def set_ground(self, ground: GroundParams) -> None:
        ...
    def set_wheel_command(self, omega_left: typing.SupportsFloat | typing.SupportsIndex, omega_right: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        Sets the PI set-points [rad/s]; a non-finite one is refused (False; the previous command stays).
        """
    @property
    def ground(self) -> GroundParams:
        ...
    @property
    def integration_step(self) -> float:
        ...
    @property
    def normal_loads(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def params(self) -> Mtv3Params:
        ...
    @property
    def pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def pose_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def rejected_commands(self) -> int:
        """
        non-finite set-points refused since construction
        """
    @property
    def skid_slip(self) -> TrueSkidSlip:
        ...
    @property
    def time(self) -> float:
        ...
    @property
    def wheel_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def wheel_speeds(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
class VisionSensorParams:
    """
    64 Hz camera: noise, latency, drops.
    """
    _fields: typing.ClassVar[tuple] = ('rate', 'sigma_position', 'sigma_theta', 'latency_frames', 'drop_probability', 'drop_burst_length', 'seed')
    def __copy__(self) -> VisionSensorParams:
        ...
    def __deepcopy__(self, memo: dict) -> VisionSensorParams:
        ...
    def __init__(self, *, rate: float = ..., sigma_position: float = ..., sigma_theta: float = ..., latency_frames: int = ..., drop_probability: float = ..., drop_burst_length: int = ..., seed: int = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def drop_burst_length(self) -> int:
        """
        length of each drop burst (≥ 1) [frames]; plausible range [1.0, 1e+06] (≥ 1 frame; 1e6 frames is 4 h dark at 64 Hz)
        """
    @drop_burst_length.setter
    def drop_burst_length(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def drop_probability(self) -> float:
        """
        per frame, probability that a drop burst starts; plausible range [0.0, 1.0] (a probability)
        """
    @drop_probability.setter
    def drop_probability(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_frames(self) -> int:
        """
        delivery delay of each frame after exposure [frames]; plausible range [0.0, 31.0] (the simulated camera's delay ring holds 31 frames)
        """
    @latency_frames.setter
    def latency_frames(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def rate(self) -> float:
        """
        frame rate of the camera (the paper's 64 Hz) [Hz]; plausible range [1.0, 10000.0] (1 Hz … 10 kHz: the station answers every frame over LCM; 1e9 Hz is a typo)
        """
    @rate.setter
    def rate(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        seed of the vision noise (a configuration file sets it from [experiment] seed)
        """
    @seed.setter
    def seed(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_position(self) -> float:
        """
        position noise per axis [m]; plausible range [0.0, 1.0] (≥ 0; a camera with 1 m noise measures nothing)
        """
    @sigma_position.setter
    def sigma_position(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_theta(self) -> float:
        """
        heading noise [rad]; plausible range [0.0, 3.15] (≥ 0; a heading noise beyond π measures nothing)
        """
    @sigma_theta.setter
    def sigma_theta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class VisionFrame:
    """
    One camera frame (theta wrapped).
    """
    _fields: typing.ClassVar[tuple] = ('t', 'sequence', 'theta', 'x', 'y', 'valid')
    valid: bool
    def __copy__(self) -> VisionFrame:
        ...
    def __deepcopy__(self, memo: dict) -> VisionFrame:
        ...
    def __init__(self, *, t: float = ..., sequence: int = ..., theta: float = ..., x: float = ..., y: float = ..., valid: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def sequence(self) -> int:
        ...
    @sequence.setter
    def sequence(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def t(self) -> float:
        ...
    @t.setter
    def t(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def theta(self) -> float:
        ...
    @theta.setter
    def theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x(self) -> float:
        ...
    @x.setter
    def x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        ...
    @y.setter
    def y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class VisionSensor:
    """
    Simulated vision system.
    """
    def __init__(self, params: VisionSensorParams = ...) -> None:
        ...
    def capture(self, t_exposure: typing.SupportsFloat | typing.SupportsIndex, true_pose: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> VisionFrame:
        ...
    def reset(self, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def period(self) -> float:
        ...
class TrackingLoopParams:
    """
    Parameters of every loop component.
    """
    _fields: typing.ClassVar[tuple] = ('controller_kind', 'vfo', 'ramsete', 'ltv', 'kanayama', 'dfl', 'filter', 'estimator_kind', 'paper', 'observer', 'learning', 'wheels', 'use_filtered_pose', 'compensation', 'vision_latency', 'predict_half_step')
    def __copy__(self) -> TrackingLoopParams:
        ...
    def __deepcopy__(self, memo: dict) -> TrackingLoopParams:
        ...
    def __init__(self, *, controller_kind: str = ..., vfo: VfoParams = ..., ramsete: RamseteParams = ..., ltv: LtvUnicycleParams = ..., kanayama: KanayamaParams = ..., dfl: DflParams = ..., filter: PoseFilterParams = ..., estimator_kind: str = ..., paper: SkidSlipEstimatorParams = ..., observer: SkidSlipObserverParams = ..., learning: LearningParams = ..., wheels: WheelParams = ..., use_filtered_pose: bool = ..., compensation: bool = ..., vision_latency: float = ..., predict_half_step: bool = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def compensation(self) -> bool:
        """
        initial compensator state of a station run (experiments follow [experiment] compensation_on)
        """
    @compensation.setter
    def compensation(self, arg1: bool) -> None:
        ...
    @property
    def controller_kind(self) -> str:
        """
        the tracking law: one of TRACKER_KINDS
        """
    @controller_kind.setter
    def controller_kind(self, arg1: str) -> None:
        ...
    @property
    def dfl(self) -> DflParams:
        """
        gains of dynamic feedback linearisation (controller_kind 'dfl')
        """
    @dfl.setter
    def dfl(self, arg1: DflParams) -> None:
        ...
    @property
    def estimator_kind(self) -> str:
        """
        the skid-slip estimator: one of ESTIMATOR_KINDS
        """
    @estimator_kind.setter
    def estimator_kind(self, arg1: str) -> None:
        ...
    @property
    def filter(self) -> PoseFilterParams:
        """
        the three Kalman filters (27)–(28)
        """
    @filter.setter
    def filter(self, arg1: PoseFilterParams) -> None:
        ...
    @property
    def kanayama(self) -> KanayamaParams:
        """
        gains of Kanayama's law (controller_kind 'kanayama')
        """
    @kanayama.setter
    def kanayama(self, arg1: KanayamaParams) -> None:
        ...
    @property
    def learning(self) -> LearningParams:
        """
        the spatial skid memory (off by default)
        """
    @learning.setter
    def learning(self, arg1: LearningParams) -> None:
        ...
    @property
    def ltv(self) -> LtvUnicycleParams:
        """
        tolerances of the LTV unicycle LQR (controller_kind 'ltv')
        """
    @ltv.setter
    def ltv(self, arg1: LtvUnicycleParams) -> None:
        ...
    @property
    def observer(self) -> SkidSlipObserverParams:
        """
        the extended-state observer (estimator_kind 'observer')
        """
    @observer.setter
    def observer(self, arg1: SkidSlipObserverParams) -> None:
        ...
    @property
    def paper(self) -> SkidSlipEstimatorParams:
        """
        the paper's estimator (29)–(33) (estimator_kind 'paper')
        """
    @paper.setter
    def paper(self, arg1: SkidSlipEstimatorParams) -> None:
        ...
    @property
    def predict_half_step(self) -> bool:
        """
        evaluate the law at the middle of the coming interval (removes the zero-order-hold error)
        """
    @predict_half_step.setter
    def predict_half_step(self, arg1: bool) -> None:
        ...
    @property
    def ramsete(self) -> RamseteParams:
        """
        gains of RAMSETE (controller_kind 'ramsete')
        """
    @ramsete.setter
    def ramsete(self, arg1: RamseteParams) -> None:
        ...
    @property
    def use_filtered_pose(self) -> bool:
        """
        feed the controller the filtered pose instead of the vision pose (paper: false)
        """
    @use_filtered_pose.setter
    def use_filtered_pose(self, arg1: bool) -> None:
        ...
    @property
    def vfo(self) -> VfoParams:
        """
        gains of the VFO law (10)–(20) (controller_kind 'vfo')
        """
    @vfo.setter
    def vfo(self, arg1: VfoParams) -> None:
        ...
    @property
    def vision_latency(self) -> float:
        """
        frames arrive this long after exposure (default: [sensor] latency_frames / rate) [s]; plausible range [0.0, 1.0] (a frame a second old is no pose to track with)
        """
    @vision_latency.setter
    def vision_latency(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheels(self) -> WheelParams:
        """
        the controller's wheel model and command limit
        """
    @wheels.setter
    def wheels(self, arg1: WheelParams) -> None:
        ...
class FrameCounters:
    """
    What the loop did with its frames.
    """
    _fields: typing.ClassVar[tuple] = ('received', 'accepted', 'predicted_only', 'rejected_timestamp')
    def __copy__(self) -> FrameCounters:
        ...
    def __deepcopy__(self, memo: dict) -> FrameCounters:
        ...
    def __init__(self, *, received: int = ..., accepted: int = ..., predicted_only: int = ..., rejected_timestamp: int = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def accepted(self) -> int:
        ...
    @accepted.setter
    def accepted(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def predicted_only(self) -> int:
        ...
    @predicted_only.setter
    def predicted_only(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def received(self) -> int:
        ...
    @received.setter
    def received(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def rejected_timestamp(self) -> int:
        ...
    @rejected_timestamp.setter
    def rejected_timestamp(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class TrackingStatus:
    """
    Every signal of one loop step.
    """
    _fields: typing.ClassVar[tuple] = ('t', 'tau', 'frame', 'compensation', 'reference', 'pose_used', 'pose_estimate', 'velocity_estimate', 'acceleration_estimate', 'skid_slip', 'memory_correction', 'memory_confidence', 'control', 'command', 'counters')
    command: WheelCommand
    compensation: bool
    control: VfoOutput
    counters: FrameCounters
    frame: FrameStatus
    reference: ReferenceSample
    skid_slip: SkidSlipEstimate
    def __copy__(self) -> TrackingStatus:
        ...
    def __deepcopy__(self, memo: dict) -> TrackingStatus:
        ...
    def __init__(self, *, t: float = ..., tau: float = ..., frame: typing.Any = ..., compensation: typing.Any = ..., reference: typing.Any = ..., pose_used: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., pose_estimate: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., velocity_estimate: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., acceleration_estimate: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., skid_slip: typing.Any = ..., memory_correction: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., memory_confidence: float = ..., control: typing.Any = ..., command: typing.Any = ..., counters: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def acceleration_estimate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @acceleration_estimate.setter
    def acceleration_estimate(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def memory_confidence(self) -> float:
        ...
    @memory_confidence.setter
    def memory_confidence(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def memory_correction(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @memory_correction.setter
    def memory_correction(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def pose_estimate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @pose_estimate.setter
    def pose_estimate(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def pose_used(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @pose_used.setter
    def pose_used(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def t(self) -> float:
        ...
    @t.setter
    def t(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tau(self) -> float:
        ...
    @tau.setter
    def tau(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def velocity_estimate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @velocity_estimate.setter
    def velocity_estimate(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class TrackingLoop:
    """
    Filter -> estimator -> tracker (VFO or a baseline) -> wheel mapping, no I/O.
    """
    compensation: bool
    def __init__(self, trajectory: Trajectory, params: TrackingLoopParams = ...) -> None:
        ...
    def memory(self) -> SkidMemory:
        """
        The skid memory ([learning]; a minimal empty grid while learning is off).
        """
    def reset(self) -> None:
        ...
    def set_compensation(self, on: bool) -> None:
        ...
    def set_reference_start(self, t0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def step(self, t: typing.SupportsFloat | typing.SupportsIndex, theta: typing.SupportsFloat | typing.SupportsIndex, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex) -> tuple[tuple[float, float], TrackingStatus]:
        """
        One frame -> ((omega_left, omega_right), TrackingStatus copy).
        """
    def step_command(self, t: typing.SupportsFloat | typing.SupportsIndex, theta: typing.SupportsFloat | typing.SupportsIndex, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
        """
        One frame -> (omega_left, omega_right) only (fast path).
        """
    def step_missing(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[tuple[float, float], TrackingStatus]:
        ...
    @property
    def counters(self) -> FrameCounters:
        ...
    @property
    def params(self) -> TrackingLoopParams:
        ...
    @property
    def status(self) -> TrackingStatus:
        ...
class ScheduleParams:
    """
    Warm-up, duration and Table 1 schedule.
    """
    _fields: typing.ClassVar[tuple] = ('warmup', 'duration', 'warmup_compensation', 'compensation_on', 'initial_offset', 'start')
    def __copy__(self) -> ScheduleParams:
        ...
    def __deepcopy__(self, memo: dict) -> ScheduleParams:
        ...
    def __init__(self, *, warmup: float = ..., duration: float = ..., warmup_compensation: bool = ..., compensation_on: list[tuple[float, float]] = ..., initial_offset: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., start: str = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def compensation_on(self) -> list[tuple[float, float]]:
        """
        [start, end) intervals with the compensator ON, OFF elsewhere (Table 1) [s]; plausible range [-1e+06, 1e+06] (each start and end: finite times within 11 days)
        """
    @compensation_on.setter
    def compensation_on(self, arg1: collections.abc.Sequence[tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex]]) -> None:
        ...
    @property
    def duration(self) -> float:
        """
        recorded time after the warm-up [s]; plausible range (0.0, 86400.0] (> 0; a day is 5.5 M frames at 64 Hz, the most a trace holds in memory)
        """
    @duration.setter
    def duration(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_offset(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        robot start pose minus the reference start [Δθ, Δx, Δy] [rad, m, m]; plausible range [-100.0, 100.0] (each of Δθ, Δx, Δy: a start 100 rad or 100 m off the reference is a typo)
        """
    @initial_offset.setter
    def initial_offset(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def start(self) -> str:
        """
        "moving": the robot starts with the reference's speed; "rest": standing still
        """
    @start.setter
    def start(self, arg1: str) -> None:
        ...
    @property
    def warmup(self) -> float:
        """
        time before t = 0 with the compensator in warmup_compensation [s]; plausible range [0.0, 3600.0] (≥ 0; a warm-up beyond an hour is a typo)
        """
    @warmup.setter
    def warmup(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def warmup_compensation(self) -> bool:
        """
        compensator state during the warm-up
        """
    @warmup_compensation.setter
    def warmup_compensation(self, arg1: bool) -> None:
        ...
class ExperimentParams:
    """
    Everything but the trajectory.
    """
    _fields: typing.ClassVar[tuple] = ('loop', 'robot', 'ground', 'sensor', 'schedule')
    def __copy__(self) -> ExperimentParams:
        ...
    def __deepcopy__(self, memo: dict) -> ExperimentParams:
        ...
    def __init__(self, *, loop: TrackingLoopParams = ..., robot: Mtv3Params = ..., ground: GroundParams = ..., sensor: VisionSensorParams = ..., schedule: ScheduleParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def ground(self) -> GroundParams:
        """
        the ground
        """
    @ground.setter
    def ground(self, arg1: GroundParams) -> None:
        ...
    @property
    def loop(self) -> TrackingLoopParams:
        """
        the tracking loop
        """
    @loop.setter
    def loop(self, arg1: TrackingLoopParams) -> None:
        ...
    @property
    def robot(self) -> Mtv3Params:
        """
        the simulated MTv3
        """
    @robot.setter
    def robot(self, arg1: Mtv3Params) -> None:
        ...
    @property
    def schedule(self) -> ScheduleParams:
        """
        warm-up, duration and the Table 1 schedule
        """
    @schedule.setter
    def schedule(self, arg1: ScheduleParams) -> None:
        ...
    @property
    def sensor(self) -> VisionSensorParams:
        """
        the simulated camera
        """
    @sensor.setter
    def sensor(self, arg1: VisionSensorParams) -> None:
        ...
class ClosedLoopStep:
    """
    One simulated frame (ClosedLoopSim.step()).
    """
    @property
    def compensation(self) -> bool:
        ...
    @property
    def frame(self) -> VisionFrame:
        """
        the frame the loop received
        """
    @property
    def index(self) -> int:
        ...
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        true pose at the exposure
        """
    @property
    def reference(self) -> ReferenceSample:
        ...
    @property
    def status(self) -> TrackingStatus:
        """
        the loop's TrackingStatus (a copy)
        """
    @property
    def t(self) -> float:
        """
        [s] from the end of the warm-up
        """
    @property
    def truth(self) -> TrueSkidSlip:
        ...
    @property
    def wheel_speeds(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
class ClosedLoopSim:
    """
    The closed loop of section 4 frame by frame: plant -> camera -> loop.
    """
    def __init__(self, trajectory: Trajectory, params: ExperimentParams, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def reset(self) -> None:
        ...
    def step(self) -> ClosedLoopStep:
        """
        Simulate the next frame.
        """
    @property
    def done(self) -> bool:
        ...
    @property
    def frames(self) -> int:
        ...
    @property
    def next_index(self) -> int:
        ...
    @property
    def period(self) -> float:
        ...
class TrajectoryConfig:
    """
    Trajectory type and parameters.
    """
    _fields: typing.ClassVar[tuple] = ('type', 'circle', 'line', 'sinusoid', 'lemniscate')
    def __copy__(self) -> TrajectoryConfig:
        ...
    def __deepcopy__(self, memo: dict) -> TrajectoryConfig:
        ...
    def __init__(self, *, type: str = ..., circle: CircleParams = ..., line: LineParams = ..., sinusoid: SinusoidParams = ..., lemniscate: LemniscateParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def circle(self) -> CircleParams:
        """
        parameters of type 'circle'
        """
    @circle.setter
    def circle(self, arg1: CircleParams) -> None:
        ...
    @property
    def lemniscate(self) -> LemniscateParams:
        """
        parameters of type 'lemniscate'
        """
    @lemniscate.setter
    def lemniscate(self, arg1: LemniscateParams) -> None:
        ...
    @property
    def line(self) -> LineParams:
        """
        parameters of type 'line'
        """
    @line.setter
    def line(self, arg1: LineParams) -> None:
        ...
    @property
    def sinusoid(self) -> SinusoidParams:
        """
        parameters of type 'sinusoid'
        """
    @sinusoid.setter
    def sinusoid(self, arg1: SinusoidParams) -> None:
        ...
    @property
    def type(self) -> str:
        """
        which trajectory: one of TRAJECTORY_TYPES
        """
    @type.setter
    def type(self, arg1: str) -> None:
        ...
class LcmConfig:
    """
    LCM URL, channel names and watchdog.
    """
    _fields: typing.ClassVar[tuple] = ('url', 'vision_channel', 'command_channel', 'status_channel', 'station_command_channel', 'wheel_state_channel', 'config_channel', 'command_ack_channel', 'watchdog_timeout', 'key_file')
    def __copy__(self) -> LcmConfig:
        ...
    def __deepcopy__(self, memo: dict) -> LcmConfig:
        ...
    def __init__(self, *, url: str = ..., vision_channel: str = ..., command_channel: str = ..., status_channel: str = ..., station_command_channel: str = ..., wheel_state_channel: str = ..., config_channel: str = ..., command_ack_channel: str = ..., watchdog_timeout: float = ..., key_file: str = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def command_ack_channel(self) -> str:
        """
        the station's answer to each operator command (accepted, or refused and why)
        """
    @command_ack_channel.setter
    def command_ack_channel(self, arg1: str) -> None:
        ...
    @property
    def command_channel(self) -> str:
        """
        wheel commands, station → robot
        """
    @command_channel.setter
    def command_channel(self, arg1: str) -> None:
        ...
    @property
    def config_channel(self) -> str:
        """
        the station's whole config as TOML (at start, on START, about once a second): logs carry it
        """
    @config_channel.setter
    def config_channel(self, arg1: str) -> None:
        ...
    @property
    def key_file(self) -> str:
        """
        authenticated LCM: file of ≥ 32 raw key bytes (HMAC-SHA256 on every message); empty: off
        """
    @key_file.setter
    def key_file(self, arg1: str) -> None:
        ...
    @property
    def station_command_channel(self) -> str:
        """
        operator commands START, STOP, COMPENSATION_ON/OFF
        """
    @station_command_channel.setter
    def station_command_channel(self, arg1: str) -> None:
        ...
    @property
    def status_channel(self) -> str:
        """
        station telemetry
        """
    @status_channel.setter
    def status_channel(self, arg1: str) -> None:
        ...
    @property
    def url(self) -> str:
        """
        LCM URL (ttl=0: traffic never leaves the host)
        """
    @url.setter
    def url(self, arg1: str) -> None:
        ...
    @property
    def vision_channel(self) -> str:
        """
        vision frames, camera → station
        """
    @vision_channel.setter
    def vision_channel(self, arg1: str) -> None:
        ...
    @property
    def watchdog_timeout(self) -> float:
        """
        no valid frame for this long: zero command, FAULT [s]; plausible range [0.02, 60.0] (≥ 20 ms: more than a 64 Hz frame period (1e-9 restarts the loop every frame); ≤ 60 s (1e9 switches the watchdog off))
        """
    @watchdog_timeout.setter
    def watchdog_timeout(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_state_channel(self) -> str:
        """
        wheel states, robot → station
        """
    @wheel_state_channel.setter
    def wheel_state_channel(self, arg1: str) -> None:
        ...
class StationGuardParams:
    """
    vfo-station's guards against bad frames.
    """
    _fields: typing.ClassVar[tuple] = ('max_utime_step', 'resync_frames', 'workspace_bound', 'theta_bound', 'max_speed', 'max_yaw_rate', 'gate_margin_position', 'gate_margin_theta', 'max_frame_age', 'frame_clock_drift')
    def __copy__(self) -> StationGuardParams:
        ...
    def __deepcopy__(self, memo: dict) -> StationGuardParams:
        ...
    def __init__(self, *, max_utime_step: float = ..., resync_frames: int = ..., workspace_bound: float = ..., theta_bound: float = ..., max_speed: float = ..., max_yaw_rate: float = ..., gate_margin_position: float = ..., gate_margin_theta: float = ..., max_frame_age: float = ..., frame_clock_drift: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def frame_clock_drift(self) -> float:
        """
        rate at which the best utime − now offset is forgotten (a lasting latency step is accepted) [s/s]; plausible range [0.0, 1.0] (the station's own bounds: a rate in s/s)
        """
    @frame_clock_drift.setter
    def frame_clock_drift(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_margin_position(self) -> float:
        """
        innovation gate: position margin beyond max_speed · Δt [m]; plausible range [0.0, 1e+06] (the station's own bounds)
        """
    @gate_margin_position.setter
    def gate_margin_position(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_margin_theta(self) -> float:
        """
        innovation gate: heading margin beyond max_yaw_rate · Δt [rad]; plausible range [0.0, 1000.0] (the station's own bounds)
        """
    @gate_margin_theta.setter
    def gate_margin_theta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_frame_age(self) -> float:
        """
        a frame this much older than the frame clock predicts at receipt: zero command, FAULT [s]; plausible range [0.001, 3600.0] (the station's own bounds)
        """
    @max_frame_age.setter
    def max_frame_age(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_speed(self) -> float:
        """
        innovation gate: largest robot speed [m/s]; plausible range [0.001, 1000.0] (the station's own bounds)
        """
    @max_speed.setter
    def max_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_utime_step(self) -> float:
        """
        a frame more than this ahead of the last accepted one is rejected [s]; plausible range [0.001, 3600.0] (the station's own bounds: a frame period … an hour)
        """
    @max_utime_step.setter
    def max_utime_step(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_yaw_rate(self) -> float:
        """
        innovation gate: largest robot yaw rate [rad/s]; plausible range [0.001, 10000.0] (the station's own bounds)
        """
    @max_yaw_rate.setter
    def max_yaw_rate(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def resync_frames(self) -> int:
        """
        a consistent run of this many rejected frames re-anchors the clock / re-initialises the loop [frames]; plausible range [2.0, 1000.0] (the station's own bounds: a run needs 2 frames; 1000 is 16 s at 64 Hz)
        """
    @resync_frames.setter
    def resync_frames(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def theta_bound(self) -> float:
        """
        a heading with |θ| beyond this is rejected [rad]; plausible range [10.0, 1e+09] (the station's own bounds: ≥ 10 rad (the heading is continuous))
        """
    @theta_bound.setter
    def theta_bound(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def workspace_bound(self) -> float:
        """
        a pose with |x| or |y| beyond this is rejected [m]; plausible range [0.001, 1e+06] (the station's own bounds)
        """
    @workspace_bound.setter
    def workspace_bound(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ExperimentConfig:
    """
    A whole TOML configuration.
    """
    _fields: typing.ClassVar[tuple] = ('experiment', 'trajectory', 'lcm', 'station', 'vision', 'seed')
    def __copy__(self) -> ExperimentConfig:
        ...
    def __deepcopy__(self, memo: dict) -> ExperimentConfig:
        ...
    def __init__(self, *, experiment: ExperimentParams = ..., trajectory: TrajectoryConfig = ..., lcm: LcmConfig = ..., station: StationGuardParams = ..., vision: _vision.VisionParams = ..., seed: int = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def experiment(self) -> ExperimentParams:
        """
        everything but the trajectory
        """
    @experiment.setter
    def experiment(self, arg1: ExperimentParams) -> None:
        ...
    @property
    def lcm(self) -> LcmConfig:
        """
        LCM transport
        """
    @lcm.setter
    def lcm(self, arg1: LcmConfig) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        seed of the vision noise
        """
    @seed.setter
    def seed(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def station(self) -> StationGuardParams:
        """
        the station's guards against bad frames
        """
    @station.setter
    def station(self, arg1: StationGuardParams) -> None:
        ...
    @property
    def trajectory(self) -> TrajectoryConfig:
        """
        the reference trajectory
        """
    @trajectory.setter
    def trajectory(self, arg1: TrajectoryConfig) -> None:
        ...
    @property
    def vision(self) -> _vision.VisionParams:
        """
        vfo-vision: camera and marker
        """
    @vision.setter
    def vision(self, arg1: _vision.VisionParams) -> None:
        ...
class ConfigKey:
    """
    One key of the configuration file format.
    """
    def __repr__(self) -> str:
        ...
    @property
    def applies_to(self) -> str:
        ...
    @property
    def default(self) -> str:
        ...
    @property
    def key(self) -> str:
        ...
    @property
    def meaning(self) -> str:
        ...
    @property
    def type(self) -> str:
        ...
    @property
    def unit(self) -> str:
        ...
class StationCore:
    """
    vfo-station's logic without transport: bytes of vfo_lcm messages in, wheel command and status out.
    """
    @staticmethod
    def from_config(config_path: str = '', watchdog_timeout: typing.SupportsFloat | typing.SupportsIndex | None = None, autostart: bool = True) -> StationCore:
        """
        The station vfo-station builds from the TOML at config_path ('' = defaults); watchdog_timeout [s] (finite, > 0) overrides [lcm] watchdog_timeout, None takes it.
        """
    @staticmethod
    def from_experiment_config(config: ExperimentConfig, watchdog_timeout: typing.SupportsFloat | typing.SupportsIndex | None = None, autostart: bool = True, config_hash: typing.SupportsInt | typing.SupportsIndex | None = None) -> StationCore:
        """
        The station of an ExperimentConfig; config_hash: config_hash(config) if already known (None: computed); watchdog_timeout as for from_config.
        """
    def __init__(self, trajectory: Trajectory, loop_params: TrackingLoopParams = ..., watchdog_timeout: typing.SupportsFloat | typing.SupportsIndex | None = None, autostart: bool = True, config_hash: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        """
        watchdog_timeout: the vision timeout [s], finite and > 0 (None: LcmConfig's default).
        """
    def ack_bytes(self) -> bytes:
        """
        The answer to the last operator command, encoded (vfo_lcm.station_command_ack_t).
        """
    def check_watchdog(self, now: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        ...
    def command_bytes(self) -> bytes:
        """
        The last wheel command, encoded (vfo_lcm.mtv3_wheel_cmd_t).
        """
    def handle_station_command(self, data: bytes, now: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> bool:
        ...
    def handle_vision(self, data: bytes, now: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> bool:
        """
        Bytes of one vision message -> True if a new wheel command is to be published.
        """
    def memory(self) -> SkidMemory:
        """
        The loop's skid memory ([learning]; a minimal empty grid while learning is off).
        """
    def status_bytes(self) -> bytes:
        """
        The status, encoded (vfo_lcm.vfo_status_t).
        """
    @property
    def command(self) -> tuple[float, float, int, int]:
        """
        (omega_left, omega_right, frame_sequence, source) of the last command.
        """
    @property
    def config_hash(self) -> int:
        ...
    @property
    def run_ends(self) -> int:
        """
        Ends of runs that tracked (STOP, run complete, FAULT): vfo-station saves the skid map at each.
        """
    @property
    def runs_completed(self) -> int:
        """
        Runs that ended normally (the vision stopped at the experiment's end).
        """
    @property
    def state(self) -> int:
        ...
    @property
    def watchdog_timeout(self) -> float:
        ...
def apply_overrides(config: ExperimentConfig, overrides: dict) -> None:
    """
    Set keys in place, e.g. {'controller.k1': 2.5, 'trajectory.type': 'lemniscate'}; the file reader's checks apply and on error nothing changes.
    """
def apply_overrides_toml(config: ExperimentConfig, toml_text: str) -> None:
    """
    apply_overrides with the keys as TOML text (dotted keys).
    """
def atan2c(y: typing.SupportsFloat | typing.SupportsIndex, x: typing.SupportsFloat | typing.SupportsIndex, previous: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Continuous atan2 of eq. (13): the branch of atan2(y, x) nearest `previous` [rad].
    """
def compensation_at(schedule: ScheduleParams, t: typing.SupportsFloat | typing.SupportsIndex) -> bool:
    ...
def config_hash(config: ExperimentConfig) -> int:
    """
    FNV-1a 64 of the config's TOML as the writer prints it: the station's config_hash.
    """
def config_keys() -> list[ConfigKey]:
    """
    Every key with type, default, unit and meaning.
    """
def config_keys_markdown() -> str:
    """
    config_keys() as Markdown (configs/README.md).
    """
def default_experiment_config() -> ExperimentConfig:
    """
    The recommended configuration (configs/recommended.toml), every struct's defaults: the paper's experiment with the skid-slip observer and half-step prediction.
    """
def friction_factor(ground: GroundParams, x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], y: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    The plant's friction field of `ground`, mu(x, y)/mu0 at the points (x, y) [m] (same shape).
    """
def ground_preset(name: str) -> GroundParams:
    """
    Ground 'A', 'B', 'C' (paper's surfaces) or 'adhesive' (nominal model).
    """
def ground_preset_names() -> list[str]:
    """
    The ground presets, in order.
    """
def load_experiment_config_file(path: str) -> ExperimentConfig:
    """
    Read a TOML file; ValueError names the file and a bad key.
    """
def make_trajectory(config: TrajectoryConfig) -> Trajectory:
    ...
def memory_hash(memory: SkidMemory) -> int:
    """
    FNV-1a 64 of the memory's content (0: empty): vfo-station's status map_hash.
    """
def paper_experiment_config() -> ExperimentConfig:
    """
    The paper's experiment exactly (configs/paper.toml): the recommended configuration with the paper's estimator and the law at the frame.
    """
def parse_experiment_config(toml_text: str) -> ExperimentConfig:
    """
    Parse TOML text (the one reader, toml++); ValueError names a bad key.
    """
def parse_toml(text: str) -> typing.Any:
    """
    Any TOML document as dicts and lists (the toml++ reader; e.g. the sweep spec). ValueError on a syntax error.
    """
def run_experiment(trajectory: Trajectory, params: ExperimentParams, seed: typing.SupportsInt | typing.SupportsIndex) -> dict:
    """
    Run one experiment in C++; returns a dict of numpy arrays at the vision rate.
    """
def save_map_atomically(memory: SkidMemory, path: str) -> None:
    """
    Writes the memory's map to path through a checked temporary renamed over it (vfo-station's save at a run's end). Raises ValueError (one line) on failure; path is then left as it was.
    """
def skid_corrected_reference(reference: ReferenceSample, slip: SkidSlip) -> CorrectedReference:
    """
    The skid-corrected reference of the baseline trackers.
    """
def to_toml(config: ExperimentConfig) -> str:
    """
    The configuration as commented TOML that parses back to it exactly.
    """
def trace_signals() -> list:
    """
    The recorded signals of run_experiment in order: (name, columns, units, components, boolean); units has one entry for all columns or one per column, components labels the columns of a matrix.
    """
def validate_config(config: ExperimentConfig) -> None:
    """
    Constructs every component once; ValueError names a bad parameter.
    """
def wrap_angle(angle: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Wraps angles [rad] to (-pi, pi]; works element-wise on arrays.
    """
AUTH_MAX_AGE_US: int = 30000000
ESTIMATOR_KINDS: tuple = ('paper', 'observer')
PAPER_GROUNDS: tuple = ('A', 'B', 'C')
PI: float = 3.141592653589793
TRACKER_KINDS: tuple = ('vfo', 'ramsete', 'ltv', 'kanayama', 'dfl')
TRAJECTORY_TYPES: tuple = ('circle', 'line', 'sinusoid', 'lemniscate')

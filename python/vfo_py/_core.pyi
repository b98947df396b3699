"""
vfo: VFO trajectory tracking with skid-slip compensation (Michałek et al., AMCS 2009)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AUTH_MAX_AGE_US', 'AngleUnwrapper', 'CircleParams', 'CircleTrajectory', 'ClosedLoopSim', 'ClosedLoopStep', 'ConfigKey', 'CorrectedReference', 'DflController', 'DflParams', 'ExperimentConfig', 'ExperimentParams', 'FrameCounters', 'FrameStatus', 'GroundParams', 'KalmanAxis', 'KalmanAxisParams', 'KanayamaController', 'KanayamaParams', 'KinematicPlant', 'KinematicPlantParams', 'LcmConfig', 'LemniscateParams', 'LemniscateTrajectory', 'LineParams', 'LineTrajectory', 'LtvUnicycleController', 'LtvUnicycleParams', 'Mtv3Params', 'Mtv3Plant', 'PI', 'PoseFilter', 'PoseFilterParams', 'RamseteController', 'RamseteParams', 'ReferenceSample', 'ScheduleParams', 'SinusoidParams', 'SinusoidTrajectory', 'SkidSlip', 'SkidSlipEstimate', 'SkidSlipEstimator', 'SkidSlipEstimatorParams', 'SkidSlipObserverParams', 'StationCore', 'TrackerOutput', 'TrackingLoop', 'TrackingLoopParams', 'TrackingStatus', 'Trajectory', 'TrajectoryConfig', 'TrueSkidSlip', 'VfoController', 'VfoOutput', 'VfoParams', 'VisionFrame', 'VisionSensor', 'VisionSensorParams', 'WheelCommand', 'WheelMapping', 'WheelParams', 'apply_overrides', 'apply_overrides_toml', 'atan2c', 'compensation_at', 'config_keys', 'config_keys_markdown', 'default_experiment_config', 'ground_preset', 'ground_preset_names', 'load_experiment_config_file', 'make_trajectory', 'paper_experiment_config', 'parse_experiment_config', 'parse_toml', 'run_experiment', 'skid_corrected_reference', 'to_toml', 'validate_config', 'wrap_angle']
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
    counterclockwise: bool
    def __copy__(self) -> CircleParams:
        ...
    def __deepcopy__(self, memo: dict) -> CircleParams:
        ...
    def __init__(self, *, radius: float = ..., speed: float = ..., center_x: float = ..., center_y: float = ..., start_phase: float = ..., counterclockwise: typing.Any = ..., backward: bool = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def backward(self) -> bool:
        """
        reverse gear (u2t < 0)
        """
    @backward.setter
    def backward(self, arg0: bool) -> None:
        ...
    @property
    def center_x(self) -> float:
        """
        [m]
        """
    @center_x.setter
    def center_x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_y(self) -> float:
        """
        [m]
        """
    @center_y.setter
    def center_y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        [m]
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed(self) -> float:
        """
        |u2t| [m/s]
        """
    @speed.setter
    def speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_phase(self) -> float:
        """
        [rad]
        """
    @start_phase.setter
    def start_phase(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    backward: bool
    def __copy__(self) -> LineParams:
        ...
    def __deepcopy__(self, memo: dict) -> LineParams:
        ...
    def __init__(self, *, start_x: float = ..., start_y: float = ..., heading: float = ..., speed: float = ..., backward: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def heading(self) -> float:
        """
        [rad]
        """
    @heading.setter
    def heading(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed(self) -> float:
        """
        |u2t| [m/s]
        """
    @speed.setter
    def speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_x(self) -> float:
        """
        [m]
        """
    @start_x.setter
    def start_x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_y(self) -> float:
        """
        [m]
        """
    @start_y.setter
    def start_y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    backward: bool
    def __copy__(self) -> SinusoidParams:
        ...
    def __deepcopy__(self, memo: dict) -> SinusoidParams:
        ...
    def __init__(self, *, start_x: float = ..., start_y: float = ..., heading: float = ..., axis_speed: float = ..., amplitude: float = ..., angular_frequency: float = ..., backward: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def amplitude(self) -> float:
        """
        [m]
        """
    @amplitude.setter
    def amplitude(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angular_frequency(self) -> float:
        """
        [rad/s]
        """
    @angular_frequency.setter
    def angular_frequency(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def axis_speed(self) -> float:
        """
        [m/s]
        """
    @axis_speed.setter
    def axis_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading(self) -> float:
        """
        [rad]
        """
    @heading.setter
    def heading(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_x(self) -> float:
        """
        [m]
        """
    @start_x.setter
    def start_x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_y(self) -> float:
        """
        [m]
        """
    @start_y.setter
    def start_y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    backward: bool
    def __copy__(self) -> LemniscateParams:
        ...
    def __deepcopy__(self, memo: dict) -> LemniscateParams:
        ...
    def __init__(self, *, center_x: float = ..., center_y: float = ..., size: float = ..., angular_frequency: float = ..., backward: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def angular_frequency(self) -> float:
        """
        [rad/s]
        """
    @angular_frequency.setter
    def angular_frequency(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_x(self) -> float:
        """
        [m]
        """
    @center_x.setter
    def center_x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_y(self) -> float:
        """
        [m]
        """
    @center_y.setter
    def center_y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def size(self) -> float:
        """
        [m]
        """
    @size.setter
    def size(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
        radius of the H*=0 vicinity > 0 [m/s]
        """
    @epsilon.setter
    def epsilon(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k1(self) -> float:
        """
        orienting gain > 0 [1/s]
        """
    @k1.setter
    def k1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kp(self) -> float:
        """
        position gain > 0 [1/s]
        """
    @kp.setter
    def kp(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
        [rad^2/m^2]
        """
    @b.setter
    def b(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def zeta(self) -> float:
        """
        [-]
        """
    @zeta.setter
    def zeta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
        [1/m]
        """
    @ktheta.setter
    def ktheta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kx(self) -> float:
        """
        [1/s]
        """
    @kx.setter
    def kx(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ky(self) -> float:
        """
        [1/m^2]
        """
    @ky.setter
    def ky(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
        [s]
        """
    @period.setter
    def period(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q_theta(self) -> float:
        """
        [rad]
        """
    @q_theta.setter
    def q_theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q_x(self) -> float:
        """
        [m]
        """
    @q_x.setter
    def q_x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q_y(self) -> float:
        """
        [m]
        """
    @q_y.setter
    def q_y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_omega(self) -> float:
        """
        [rad/s]
        """
    @r_omega.setter
    def r_omega(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_v(self) -> float:
        """
        [m/s]
        """
    @r_v.setter
    def r_v(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
        [1/s]
        """
    @kd.setter
    def kd(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kp(self) -> float:
        """
        [1/s^2]
        """
    @kp.setter
    def kp(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_speed(self) -> float:
        """
        [m/s]
        """
    @min_speed.setter
    def min_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def period(self) -> float:
        """
        [s]
        """
    @period.setter
    def period(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
        [rad/s]
        """
    @omega_max.setter
    def omega_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_width(self) -> float:
        """
        [m]
        """
    @track_width.setter
    def track_width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_radius(self) -> float:
        """
        [m]
        """
    @wheel_radius.setter
    def wheel_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
        ...
    @initial_sigma_a.setter
    def initial_sigma_a(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_sigma_v(self) -> float:
        ...
    @initial_sigma_v.setter
    def initial_sigma_v(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_a(self) -> float:
        ...
    @sigma_a.setter
    def sigma_a(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_q(self) -> float:
        ...
    @sigma_q.setter
    def sigma_q(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_v(self) -> float:
        ...
    @sigma_v.setter
    def sigma_v(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_y(self) -> float:
        ...
    @sigma_y.setter
    def sigma_y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    position: KalmanAxisParams
    theta: KalmanAxisParams
    def __copy__(self) -> PoseFilterParams:
        ...
    def __deepcopy__(self, memo: dict) -> PoseFilterParams:
        ...
    def __init__(self, *, theta: typing.Any = ..., position: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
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
    align_to_filter_time: bool
    def __copy__(self) -> SkidSlipEstimatorParams:
        ...
    def __deepcopy__(self, memo: dict) -> SkidSlipEstimatorParams:
        ...
    def __init__(self, *, delta_omega: float = ..., delta_x: float = ..., delta_y: float = ..., u2_rate_time_constant: float = ..., align_to_filter_time: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def delta_omega(self) -> float:
        ...
    @delta_omega.setter
    def delta_omega(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def delta_x(self) -> float:
        ...
    @delta_x.setter
    def delta_x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def delta_y(self) -> float:
        ...
    @delta_y.setter
    def delta_y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u2_rate_time_constant(self) -> float:
        """
        [s]
        """
    @u2_rate_time_constant.setter
    def u2_rate_time_constant(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SkidSlipObserverParams:
    """
    Extended-state skid-slip observer (kind 'observer').
    """
    _fields: typing.ClassVar[tuple] = ('position_noise', 'heading_noise', 'skid_rate', 'yaw_skid_rate', 'coefficient_rate', 'drift_rate', 'feedforward', 'max_skid_angle')
    feedforward: bool
    def __copy__(self) -> SkidSlipObserverParams:
        ...
    def __deepcopy__(self, memo: dict) -> SkidSlipObserverParams:
        ...
    def __init__(self, *, position_noise: float = ..., heading_noise: float = ..., skid_rate: float = ..., yaw_skid_rate: float = ..., coefficient_rate: float = ..., drift_rate: float = ..., feedforward: typing.Any = ..., max_skid_angle: float = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def coefficient_rate(self) -> float:
        """
        [s per sqrt(s)]
        """
    @coefficient_rate.setter
    def coefficient_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def drift_rate(self) -> float:
        """
        [m/s per sqrt(s)]
        """
    @drift_rate.setter
    def drift_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_noise(self) -> float:
        """
        [rad/sqrt(s)]
        """
    @heading_noise.setter
    def heading_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_skid_angle(self) -> float:
        """
        [rad]
        """
    @max_skid_angle.setter
    def max_skid_angle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position_noise(self) -> float:
        """
        [m/sqrt(s)]
        """
    @position_noise.setter
    def position_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def skid_rate(self) -> float:
        """
        [m/s per sqrt(s)]
        """
    @skid_rate.setter
    def skid_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_skid_rate(self) -> float:
        """
        [rad/s per sqrt(s)]
        """
    @yaw_skid_rate.setter
    def yaw_skid_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    name: str
    def __copy__(self) -> GroundParams:
        ...
    def __deepcopy__(self, memo: dict) -> GroundParams:
        ...
    def __init__(self, *, name: typing.Any = ..., mu: float = ..., creep_longitudinal: float = ..., creep_lateral: float = ..., support_mu: float = ..., support_creep: float = ..., mu_variation: float = ..., patch_size: float = ..., field_seed: int = ..., field_grid: bool = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def creep_lateral(self) -> float:
        """
        [m/s]
        """
    @creep_lateral.setter
    def creep_lateral(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def creep_longitudinal(self) -> float:
        """
        [m/s]
        """
    @creep_longitudinal.setter
    def creep_longitudinal(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def field_grid(self) -> bool:
        """
        sample the friction field from its interpolation grid (False: the exact mode sums)
        """
    @field_grid.setter
    def field_grid(self, arg0: bool) -> None:
        ...
    @property
    def field_seed(self) -> int:
        """
        seed of the friction field
        """
    @field_seed.setter
    def field_seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mu(self) -> float:
        ...
    @mu.setter
    def mu(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mu_variation(self) -> float:
        """
        [-] relative RMS of the friction field
        """
    @mu_variation.setter
    def mu_variation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def patch_size(self) -> float:
        """
        [m] friction patch size
        """
    @patch_size.setter
    def patch_size(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def support_creep(self) -> float:
        """
        [m/s]
        """
    @support_creep.setter
    def support_creep(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def support_mu(self) -> float:
        ...
    @support_mu.setter
    def support_mu(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
        [m]
        """
    @com_offset.setter
    def com_offset(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        [s]
        """
    @dt.setter
    def dt(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def free_speed(self) -> float:
        """
        [rad/s]
        """
    @free_speed.setter
    def free_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gravity(self) -> float:
        """
        [m/s^2]
        """
    @gravity.setter
    def gravity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mass(self) -> float:
        """
        [kg]
        """
    @mass.setter
    def mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def motor_time_constant(self) -> float:
        """
        [s]
        """
    @motor_time_constant.setter
    def motor_time_constant(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pi_antiwindup(self) -> float:
        ...
    @pi_antiwindup.setter
    def pi_antiwindup(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pi_ki(self) -> float:
        ...
    @pi_ki.setter
    def pi_ki(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pi_kp(self) -> float:
        ...
    @pi_kp.setter
    def pi_kp(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stall_torque(self) -> float:
        """
        [N m]
        """
    @stall_torque.setter
    def stall_torque(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def support_x(self) -> float:
        """
        [m]
        """
    @support_x.setter
    def support_x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_width(self) -> float:
        """
        [m]
        """
    @track_width.setter
    def track_width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_damping(self) -> float:
        """
        [N m s/rad]
        """
    @wheel_damping.setter
    def wheel_damping(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_inertia(self) -> float:
        """
        [kg m^2]
        """
    @wheel_inertia.setter
    def wheel_inertia(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_radius(self) -> float:
        """
        [m]
        """
    @wheel_radius.setter
    def wheel_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_inertia(self) -> float:
        """
        [kg m^2]
        """
    @yaw_inertia.setter
    def yaw_inertia(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
        ...
    @drop_burst_length.setter
    def drop_burst_length(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def drop_probability(self) -> float:
        ...
    @drop_probability.setter
    def drop_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_frames(self) -> int:
        ...
    @latency_frames.setter
    def latency_frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def rate(self) -> float:
        """
        [Hz]
        """
    @rate.setter
    def rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_position(self) -> float:
        """
        [m]
        """
    @sigma_position.setter
    def sigma_position(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_theta(self) -> float:
        """
        [rad]
        """
    @sigma_theta.setter
    def sigma_theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    _fields: typing.ClassVar[tuple] = ('controller_kind', 'controller', 'ramsete', 'ltv', 'kanayama', 'dfl', 'filter', 'estimator_kind', 'estimator', 'observer', 'wheels', 'use_filtered_pose', 'compensation', 'vision_latency', 'predict_half_step')
    compensation: bool
    controller: VfoParams
    dfl: DflParams
    estimator: SkidSlipEstimatorParams
    filter: PoseFilterParams
    kanayama: KanayamaParams
    ltv: LtvUnicycleParams
    observer: SkidSlipObserverParams
    predict_half_step: bool
    ramsete: RamseteParams
    use_filtered_pose: bool
    wheels: WheelParams
    def __copy__(self) -> TrackingLoopParams:
        ...
    def __deepcopy__(self, memo: dict) -> TrackingLoopParams:
        ...
    def __init__(self, *, controller_kind: str = ..., controller: typing.Any = ..., ramsete: typing.Any = ..., ltv: typing.Any = ..., kanayama: typing.Any = ..., dfl: typing.Any = ..., filter: typing.Any = ..., estimator_kind: str = ..., estimator: typing.Any = ..., observer: typing.Any = ..., wheels: typing.Any = ..., use_filtered_pose: typing.Any = ..., compensation: typing.Any = ..., vision_latency: float = ..., predict_half_step: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def controller_kind(self) -> str:
        """
        'vfo', 'ramsete', 'ltv', 'kanayama' or 'dfl'
        """
    @controller_kind.setter
    def controller_kind(self, arg0: str) -> None:
        ...
    @property
    def estimator_kind(self) -> str:
        """
        'paper' or 'observer'
        """
    @estimator_kind.setter
    def estimator_kind(self, arg0: str) -> None:
        ...
    @property
    def vision_latency(self) -> float:
        """
        [s]
        """
    @vision_latency.setter
    def vision_latency(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    _fields: typing.ClassVar[tuple] = ('t', 'tau', 'frame', 'compensation', 'reference', 'pose_used', 'pose_estimate', 'velocity_estimate', 'acceleration_estimate', 'skid_slip', 'control', 'command', 'counters')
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
    def __init__(self, *, t: float = ..., tau: float = ..., frame: typing.Any = ..., compensation: typing.Any = ..., reference: typing.Any = ..., pose_used: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., pose_estimate: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., velocity_estimate: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., acceleration_estimate: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., skid_slip: typing.Any = ..., control: typing.Any = ..., command: typing.Any = ..., counters: typing.Any = ...) -> None:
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
    warmup_compensation: bool
    def __copy__(self) -> ScheduleParams:
        ...
    def __deepcopy__(self, memo: dict) -> ScheduleParams:
        ...
    def __init__(self, *, warmup: float = ..., duration: float = ..., warmup_compensation: typing.Any = ..., compensation_on: list[tuple[float, float]] = ..., initial_offset: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., start: str = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def compensation_on(self) -> list[tuple[float, float]]:
        """
        list of (start, end) [s]
        """
    @compensation_on.setter
    def compensation_on(self, arg0: collections.abc.Sequence[tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex]]) -> None:
        ...
    @property
    def duration(self) -> float:
        """
        [s]
        """
    @duration.setter
    def duration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_offset(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [dtheta, dx, dy]
        """
    @initial_offset.setter
    def initial_offset(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def start(self) -> str:
        """
        'moving' (with the reference) or 'rest'
        """
    @start.setter
    def start(self, arg0: str) -> None:
        ...
    @property
    def warmup(self) -> float:
        """
        [s]
        """
    @warmup.setter
    def warmup(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ExperimentParams:
    """
    Everything but the trajectory.
    """
    _fields: typing.ClassVar[tuple] = ('loop', 'robot', 'ground', 'sensor', 'schedule')
    ground: GroundParams
    loop: TrackingLoopParams
    robot: Mtv3Params
    schedule: ScheduleParams
    sensor: VisionSensorParams
    def __copy__(self) -> ExperimentParams:
        ...
    def __deepcopy__(self, memo: dict) -> ExperimentParams:
        ...
    def __init__(self, *, loop: typing.Any = ..., robot: typing.Any = ..., ground: typing.Any = ..., sensor: typing.Any = ..., schedule: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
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
    circle: CircleParams
    lemniscate: LemniscateParams
    line: LineParams
    sinusoid: SinusoidParams
    type: str
    def __copy__(self) -> TrajectoryConfig:
        ...
    def __deepcopy__(self, memo: dict) -> TrajectoryConfig:
        ...
    def __init__(self, *, type: typing.Any = ..., circle: typing.Any = ..., line: typing.Any = ..., sinusoid: typing.Any = ..., lemniscate: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
class LcmConfig:
    """
    LCM URL, channel names and watchdog.
    """
    _fields: typing.ClassVar[tuple] = ('url', 'vision_channel', 'command_channel', 'status_channel', 'station_command_channel', 'wheel_state_channel', 'watchdog_timeout', 'key_file')
    command_channel: str
    key_file: str
    station_command_channel: str
    status_channel: str
    url: str
    vision_channel: str
    wheel_state_channel: str
    def __copy__(self) -> LcmConfig:
        ...
    def __deepcopy__(self, memo: dict) -> LcmConfig:
        ...
    def __init__(self, *, url: typing.Any = ..., vision_channel: typing.Any = ..., command_channel: typing.Any = ..., status_channel: typing.Any = ..., station_command_channel: typing.Any = ..., wheel_state_channel: typing.Any = ..., watchdog_timeout: float = ..., key_file: typing.Any = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def watchdog_timeout(self) -> float:
        """
        [s]
        """
    @watchdog_timeout.setter
    def watchdog_timeout(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ExperimentConfig:
    """
    A whole TOML configuration.
    """
    _fields: typing.ClassVar[tuple] = ('experiment', 'trajectory', 'lcm', 'seed')
    experiment: ExperimentParams
    lcm: LcmConfig
    trajectory: TrajectoryConfig
    def __copy__(self) -> ExperimentConfig:
        ...
    def __deepcopy__(self, memo: dict) -> ExperimentConfig:
        ...
    def __init__(self, *, experiment: typing.Any = ..., trajectory: typing.Any = ..., lcm: typing.Any = ..., seed: int = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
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
    def __init__(self, trajectory: Trajectory, loop_params: TrackingLoopParams = ..., watchdog_timeout: typing.SupportsFloat | typing.SupportsIndex | None = None, autostart: bool = True, config_hash: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        """
        watchdog_timeout: the vision timeout [s], finite and > 0 (None: LcmConfig's default).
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
    Every struct's defaults (the paper's values; the skid-slip observer as estimator).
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
def paper_experiment_config() -> ExperimentConfig:
    """
    The paper's experiment (configs/paper.toml): the defaults with the paper's estimator.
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
def skid_corrected_reference(reference: ReferenceSample, slip: SkidSlip) -> CorrectedReference:
    """
    The skid-corrected reference of the baseline trackers.
    """
def to_toml(config: ExperimentConfig) -> str:
    """
    The configuration as commented TOML that parses back to it exactly.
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
PI: float = 3.141592653589793

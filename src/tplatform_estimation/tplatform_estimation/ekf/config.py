"""Parameters of the pose estimator (node ``pose_estimator``) and their typed view.

The :data:`POSE_ESTIMATOR_PARAMS` table is the one declaration: the node
declares it as ROS parameters, ``config/estimation/pose_estimator.yaml`` is
written from it (``to_yaml``), and offline tools read that file with
:meth:`PoseEstimatorConfig.from_yaml`. States follow the paper: x = [q; q_dot],
q = [q_x, q_y, alpha] (1); EKF2 uses xi = [q_x, alpha, q_x_dot, alpha_dot] (17).
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from tplatform_core.params import ParameterError, ParamSpec, ParamTable, Value
from tplatform_core.paths import resolve_platform_file  # noqa: F401 - part of this module's API

MODELS = ('EKF2', 'EKF3')
INTEGRATORS = ('fwe', 'rk4', 'rk45', 'rosenbrock')
#: The integrator of each model in Table I at 1 kHz: RK4 for the reduced model (17), the
#: paper's real-time choice (Section V-E); for the stiff full model (12) the L-stable
#: Rosenbrock method, one step per update (halved where P would leave the positive
#: definite cone), where the explicit RK45 needs about 15 (its stability bound, Section
#: III-C) for the same estimates.
TABLE_INTEGRATOR = {'EKF2': 'rk4', 'EKF3': 'rosenbrock'}

POSE_ESTIMATOR_PARAMS = ParamTable('pose_estimator', (
    ParamSpec('model', 'EKF2', '-', 'Estimator model: EKF3 = full model (12), 6 states; '
              'EKF2 = reduced model (17), 4 states', choices=MODELS),
    ParamSpec('integrator', 'auto', '-', "Integration of the prediction (21a)-(21b): "
              "forward Euler, classic RK4, adaptive Dormand-Prince RK45 (the paper's three), "
              "the L-stable Rosenbrock method ROS2 (fixed step, stable over the stiff beam "
              "compression of EKF3; an interval whose P would not stay positive definite is "
              "redone with up to 64 times the steps), or 'auto': the integrator of Table I "
              'for the model (EKF2: rk4, EKF3: rosenbrock)',
              choices=('auto',) + INTEGRATORS),
    ParamSpec('allow_unstable', False, '-', 'Accept a model, integrator and rate that is '
              'known to diverge (the calibration marks it diverged, or Fig. 8: EKF3 with '
              'fwe at any rate or rk4 below 25.6 kHz, EKF2 with fwe below 3.2 kHz); '
              'false refuses it'),
    ParamSpec('calibration', 'auto', '-', "Calibration folder (written by calibrate) that "
              "supplies the identified platform, the noise and the covariance scale of the "
              "running configuration: 'auto' = the installed config/calibration "
              "(share/tplatform_estimation, else the source tree), a folder path, or "
              "'none' = run the parameters as given (uncalibrated appendix values unless "
              'set). A parameter given explicitly overrides the calibration'),
    ParamSpec('update_rate', 1000.0, 'Hz', 'Filter update frequency; l_DE and u are '
              'interpolated linearly between measurements (above the measurement rate) or '
              'decimated (below it)', low=1.0, high=1.0e6),
    ParamSpec('substeps', 1, '-', 'Fixed integrator substeps per update interval (fwe, rk4, '
              'rosenbrock)',
              low=1, high=1000),
    ParamSpec('rk45_rtol', 1.0e-6, '-', 'RK45 relative tolerance on x and P', low=1e-14,
              high=1.0),
    ParamSpec('rk45_atol_x', 1.0e-9, 'SI', 'RK45 absolute tolerance on the state entries',
              low=1e-18, high=1.0),
    ParamSpec('rk45_atol_P', 1.0e-14, 'SI^2', 'RK45 absolute tolerance on the covariance '
              'entries', low=1e-30, high=1.0),
    ParamSpec('rk45_max_substeps', 512, '-', 'RK45 bound on attempted substeps per update '
              'interval; at the bound the rest is taken in one step and flagged', low=1,
              high=100000, calibrated=True),
    ParamSpec('S_f_ekf2', (1.0e-10, 1.0e-8, 1.0e-4, 1.0e3), 'SI^2/s', 'Diagonal of the '
              'process noise S_f (20)-(21b) for EKF2, order [q_x, alpha, q_x_dot, alpha_dot]',
              low=0.0, high=1.0e6, length=4, calibrated=True),
    ParamSpec('S_f_ekf3', (1.0e-10, 1.0e-10, 1.0e-8, 1.0e-3, 1.0e-3, 1.0), 'SI^2/s',
              'Diagonal of the process noise S_f for EKF3, order [q; q_dot]', low=0.0,
              high=1.0e6, length=6, calibrated=True),
    ParamSpec('S_h', (1.0e-8, 1.0e-8), 'm^2', 'Diagonal of the measurement noise S_h (20), '
              '(23) of [l_DE1, l_DE2]', low=1e-20, high=1.0, length=2,
              calibrated=True),
    ParamSpec('initial_state', 'kinematic', '-', "Start (and reset) state: 'x0' = the x0 "
              "parameter; 'kinematic' = at the first measurement valid in both lengths, the "
              'stable rest state of the statics for its input whose lengths are nearest (EKF3), '
              'or the kinematic inversion (3) with (14) started there (EKF2; falls back to that '
              'rest state, then x0), velocity zero; until that measurement the filter runs '
              'from x0',
              choices=('x0', 'kinematic')),
    ParamSpec('x0', (-0.01196, -0.002953, 0.5205, 0.0, 0.0, 0.0), 'm, m, rad, m/s, m/s, rad/s',
              'Initial state [q_x, q_y, alpha, q_x_dot, q_y_dot, alpha_dot], also the first '
              'guess of the kinematic inversion; EKF2 uses q_x, alpha and their rates '
              '(default: zero-voltage equilibrium of paper_appendix.yaml)', low=-10.0,
              high=10.0, length=6),
    ParamSpec('P0', (1.0e-6, 1.0e-8, 1.0e-3, 1.0e-4, 1.0e-6, 1.0e-1), 'SI^2', 'Diagonal of '
              'the initial covariance of [q; q_dot] (EKF2: the q_x, alpha entries)',
              low=1e-24, high=1.0e3, length=6),
    ParamSpec('platform_file', 'paper_appendix.yaml', '-', 'Platform parameter file; a '
              'relative name is looked up in config/platform (source tree or installed '
              'share folder)', calibrated=True),
    ParamSpec('ekf2_d_y', 0.0, 'N s/m', 'Viscous damping d_y used by EKF2 (the appendix '
              'gives d_y = 0 for EKF2); negative keeps the value of the platform file',
              low=-1.0, high=1.0e4, calibrated=True),
    ParamSpec('staleness_timeout', 0.05, 's', 'Input older than this is stale: the estimate '
              'is marked invalid, and a gap longer than this re-initialises the filter',
              low=1e-4, high=60.0),
    ParamSpec('nis_window', 200, 'steps', 'Length of the moving window of NIS/dof',
              low=1, high=1000000),
    ParamSpec('nis_alarm_level', 50.0, '-', 'Divergence alarm when the windowed mean of '
              'NIS/dof (expected 1) stays above this level; 0 disables the alarm', low=0.0,
              high=1e9),
    ParamSpec('nis_alarm_duration', 0.2, 's', 'How long the windowed NIS must stay above '
              'the alarm level before the filter is re-initialised', low=0.0, high=60.0),
    ParamSpec('nis_band_probability', 0.95, '-', 'Two-sided probability of the chi-square '
              'band (2 dof, window averaged) reported as NIS consistency', low=0.5,
              high=0.999999),
    ParamSpec('recovery', 'kinematic', '-', "Re-initialisation after divergence: 'kinematic' "
              "(inversion of the current measurement, falls back to the last good state) "
              "or 'last_good' (the last state that passed the checks)",
              choices=('kinematic', 'last_good')),
    ParamSpec('last_good_interval', 0.1, 's', 'Age of the saved last good state: a '
              'healthy state is kept as candidate for this long before it becomes the '
              'last good state', low=1e-3, high=60.0),
    ParamSpec('recovery_alarm_count', 3, '-', 'Re-initialisations within '
              'recovery_alarm_window that make the filter\'s diagnostic an ERROR: each one '
              'succeeded, yet the model keeps failing the measurements, so the estimate is not '
              'to be trusted (a model or calibration that does not fit); 0 disables it',
              low=0, high=1000000),
    ParamSpec('recovery_alarm_window', 10.0, 's', 'Time span (of measurement time) over '
              'which re-initialisations are counted for recovery_alarm_count', low=0.1,
              high=3600.0),
    ParamSpec('covariance_scale', (1.0, 1.0, 1.0, 1.0, 1.0, 1.0), '-', 'Factors on the '
              'variances of [q; q_dot] in the published covariance (the filter\'s P scaled so '
              'that its errors are consistent with it; fitted by calibrate)', low=1e-6,
              high=1e6, length=6, calibrated=True),
    ParamSpec('covariance_nis_reference', 1.0, '-', 'Level of the windowed mean of NIS/dof '
              'at which the published covariance is consistent (that of the calibration '
              'run; 1 = a consistent filter): beyond the upper edge of its chi-square band the '
              'published covariance is inflated by 1 + excess / covariance_nis_state_share '
              '(covariance matching, ekf/covariance.py; fitted by calibrate); 0 switches the '
              'inflation off', low=0.0, high=1e6, calibrated=True),
    ParamSpec('covariance_nis_state_share', 1.0, '-', 'Part of covariance_nis_reference '
              'that the state error makes, tr(S^-1 C P^- C^T)/m with the published P (the '
              'rest is measurement noise): the NIS/dof rise per unit of covariance '
              'inflation (fitted by calibrate)', low=1e-9, high=1e6, calibrated=True),
    ParamSpec('ekf2_constraint_variance', (1.0e-10, 1.0e-10), 'm^2, m^2/s^2', 'EKF2: '
              'variance of the error of the constraint (14), q_y - q_y(q_x, alpha), and of '
              'its rate, added to the published q_y, q_y_dot variances (the reduced model '
              'holds tau_y constant and cannot represent it; it makes the published '
              'covariance full rank). Fitted by calibrate on the identified full model; '
              'default (10 um)^2, (10 um/s)^2, the order measured on the calibration run',
              low=1e-20, high=1e-4, length=2, calibrated=True),
    ParamSpec('frame_id', 'tplatform_base', '-', 'frame_id of the published messages: the '
              'fixed frame of q (x horizontal towards DEA 2, y up against gravity, z out of '
              'the plane; origin at the plate centre of mass with the beam straight)'),
    ParamSpec('child_frame_id', 'tplatform_plate', '-', 'The moving plate\'s frame (origin at '
              'its centre of mass, axes turned by alpha about z): child frame of the /tf '
              'transform and of the odometry; must differ from frame_id'),
    ParamSpec('publish_tf', True, '-', 'Publish the transform frame_id -> child_frame_id '
              '(translation q_x, q_y, 0; rotation alpha about z) on /tf with every valid '
              'pose. Needs tf2_msgs (in every apt ROS 2 install; no PyPI wheel): without it '
              '/tf is off, and the node says so once'),
    ParamSpec('publish_odom', False, '-', 'Also publish nav_msgs/Odometry on /tplatform/odom '
              'with every valid pose: pose and its covariance in frame_id, twist and its '
              'covariance in child_frame_id (REP 105; ekf/odometry.py)'),
    ParamSpec('diagnostics_period', 1.0, 's', 'Period of /diagnostics messages', low=0.05,
              high=60.0),
))


@dataclass(frozen=True)
class PoseEstimatorConfig:
    """Validated values of :data:`POSE_ESTIMATOR_PARAMS` (same names, SI units)."""

    model: str
    integrator: str
    allow_unstable: bool
    calibration: str
    update_rate: float
    substeps: int
    rk45_rtol: float
    rk45_atol_x: float
    rk45_atol_P: float
    rk45_max_substeps: int
    S_f_ekf2: tuple[float, ...]
    S_f_ekf3: tuple[float, ...]
    S_h: tuple[float, ...]
    initial_state: str
    x0: tuple[float, ...]
    P0: tuple[float, ...]
    platform_file: str
    ekf2_d_y: float
    staleness_timeout: float
    nis_window: int
    nis_alarm_level: float
    nis_alarm_duration: float
    nis_band_probability: float
    recovery: str
    last_good_interval: float
    recovery_alarm_count: int
    recovery_alarm_window: float
    covariance_scale: tuple[float, ...]
    covariance_nis_reference: float
    covariance_nis_state_share: float
    ekf2_constraint_variance: tuple[float, ...]
    frame_id: str
    child_frame_id: str
    publish_tf: bool
    publish_odom: bool
    diagnostics_period: float

    def __post_init__(self) -> None:
        if not self.frame_id or not self.child_frame_id or self.frame_id == self.child_frame_id:
            # tf2 refuses a transform without a frame name or from a frame to itself
            raise ParameterError(f"'child_frame_id' ({self.child_frame_id!r}) and 'frame_id' "
                                 f'({self.frame_id!r}) must be two different, non-empty names')
        if self.integrator == 'auto':
            object.__setattr__(self, 'integrator', TABLE_INTEGRATOR[self.model])

    @classmethod
    def from_values(cls, values: Mapping[str, Any] | None = None) -> 'PoseEstimatorConfig':
        """Defaults overridden by ``values`` (validated; unknown keys are errors)."""
        return cls(**POSE_ESTIMATOR_PARAMS.validate(values or {}))

    @classmethod
    def from_yaml(cls, path: str | Path | None,
                  overrides: Mapping[str, Any] | None = None) -> 'PoseEstimatorConfig':
        """Read a ROS 2 parameter file (section ``pose_estimator``), then ``overrides``."""
        return cls(**POSE_ESTIMATOR_PARAMS.load_yaml(path, overrides=overrides))

    def replace(self, **changes: Value) -> 'PoseEstimatorConfig':
        """A validated copy with some values changed."""
        values = asdict(self)
        values.update(changes)
        return self.from_values(values)

    def as_dict(self) -> dict[str, Value]:
        return asdict(self)

    @property
    def S_f(self) -> tuple[float, ...]:
        """S_f diagonal of the selected model."""
        return self.S_f_ekf2 if self.model == 'EKF2' else self.S_f_ekf3

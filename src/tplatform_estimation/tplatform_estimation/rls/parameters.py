"""Parameters of the actuator-level estimator (node ``capacitance_estimator``).

The one declaration of every parameter of the RLS capacitance estimator, eqs. (18)-(19),
its input checks and its output to the length map (25). The node declares them
through ``tplatform_core.ros.parameters.DeclaredParameters``; offline tools and
tests read ``config/estimation/capacitance_estimator.yaml`` with
``CAPACITANCE_ESTIMATOR_PARAMS.load_yaml``. Cross-parameter consistency (Nyquist,
ordered ranges, covariance bounds) is checked by :class:`CapacitanceEstimatorConfig`.

No rclpy here.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from tplatform_core.params import ParameterError, ParamSpec, ParamTable

NODE_NAME = 'capacitance_estimator'

CAPACITANCE_ESTIMATOR_PARAMS = ParamTable(NODE_NAME, (
    # --- the regression (18)-(19) -------------------------------------------------------
    ParamSpec('forgetting_factor', 0.92, '-',
              'RLS exponential forgetting factor lambda; memory ~ T_s/(1-lambda) '
              '(0.92: 1.25 ms, lag ~1.2 ms, C noise ~0.1 %)', low=0.5, high=1.0),
    ParamSpec('excitation_frequency', 1000.0, 'Hz',
              'frequency f_e of the sensing excitation superimposed on the drive; sets the '
              'prewarping of (18) and C = tan(pi f_e T_s) / (2 pi f_e theta_2), eq. (19)',
              low=1.0, high=1.0e5),
    ParamSpec('sample_period', 1.0e-4, 's',
              'nominal sample period T_s of the electrical samples (10 kHz); blocks whose '
              'sample_period differs by more than sample_period_tolerance are rejected',
              low=1.0e-7, high=1.0),
    ParamSpec('sample_period_tolerance', 1.0e-3, '-',
              'accepted relative deviation of a block\'s sample_period from sample_period',
              low=0.0, high=0.5),
    ParamSpec('initial_capacitance', 1.5e-9, 'F',
              'capacitance C_DE the regression starts from after a reset', low=1.0e-13, high=1.0e-5),
    ParamSpec('initial_resistance', 1.0e4, 'Ohm',
              'series resistance R_DE the regression starts from after a reset',
              low=0.0, high=1.0e8),
    ParamSpec('initial_covariance', 1.0e9, 'A^-2',
              'RLS covariance P (isotropic) after a reset; large = trust the first samples',
              low=1.0, high=1.0e14),
    ParamSpec('covariance_bound', 1.0e9, 'A^-2',
              'largest eigenvalue allowed for P (bounded-covariance windup protection); must '
              'exceed the working level (1-lambda) / E[phi phi^T] of the smallest expected '
              'excitation current (~4e5 A^-2 for 1.7 nF, 100 V, lambda 0.92)',
              low=1.0, high=1.0e14),
    ParamSpec('covariance_floor', 1.0e2, 'A^-2',
              'smallest eigenvalue allowed for P; keeps the estimator alert (lower bound of '
              'the bounded-covariance scheme)', low=0.0, high=1.0e12),
    ParamSpec('residual_clip', 3.0, 'sigma',
              'Huber clipping of the RLS a-priori error at this many robust standard deviations '
              '(running median of |e|): bounds the effect of transients that (18) does not '
              'model, such as the excitation switching on or off; 0 disables', low=0.0, high=100.0),
    ParamSpec('outlier_threshold', 8.0, 'sigma',
              'an a-priori error beyond this many standard deviations restarts settling (the '
              'estimate is invalid for settle_samples); 0 disables', low=0.0, high=1000.0),
    ParamSpec('noise_tracking_rate', 0.02, '-',
              'step (in log units per update) of the running-median tracker of |e| that sets '
              'the error scale; ~1/rate updates to follow a change', low=1.0e-4, high=0.5),
    # --- excitation monitor and validity ------------------------------------------------
    ParamSpec('excitation_threshold', 20.0, 'V',
              'minimum RMS of the excitation (from the voltage increments over one excitation '
              'period) for the regression to update and the estimate to be valid; the '
              'nominal +-100 V excitation has 70.7 V RMS', low=0.0, high=1.0e4),
    ParamSpec('current_threshold', 5.0e-5, 'A',
              'minimum RMS of the excitation current (from the current increments over one '
              'excitation period) for the regression to update; nominal ~0.75 mA RMS for '
              '1.7 nF at 1 kHz, 100 V; catches an open circuit or a dead current monitor',
              low=0.0, high=1.0),
    ParamSpec('settle_samples', 20, 'samples',
              'consecutive updates needed after a reset, a hold (no excitation) or an input '
              'fault before an estimate is reported valid again', low=0, high=100000),
    ParamSpec('capacitance_range', (1.0e-11, 1.0e-7), 'F',
              'plausible capacitance [min, max]; an estimate outside is reported invalid',
              low=0.0, high=1.0, length=2),
    ParamSpec('resistance_range', (0.0, 1.0e6), 'Ohm',
              'plausible series resistance [min, max]; an estimate outside is reported invalid',
              low=-1.0e9, high=1.0e9, length=2),
    # --- input checks -------------------------------------------------------------------
    ParamSpec('block_length', 10, 'samples',
              'expected samples per ElectricalSamples block (0: any length); another length '
              'is processed but reported', low=0, high=1000000),
    ParamSpec('clock_jump_tolerance', 1.0e-3, 's',
              'largest accepted difference between a block\'s stamp and the previous block\'s '
              'stamp advanced by (sequence difference) * T_s; more is reported as a clock jump',
              low=0.0, high=3600.0),
    ParamSpec('resync_after_blocks', 10, 'blocks',
              'consecutive blocks older than the stream after which the stream is taken as '
              'restarted (driver restart) and followed again', low=1, high=100000),
    # --- length map (25) and node -------------------------------------------------------
    ParamSpec('length_map_file', 'config/calibration/length_map.yaml', '-',
              'length-map calibration YAML, eq. (25) (written by LengthMap.save / the '
              'calibrate tool); a relative path is tried against the working directory, then '
              'the package share folder; empty, missing or unreadable: lengths are published '
              'as NaN and /diagnostics says why'),
    ParamSpec('diagnostics_period', 1.0, 's',
              'period of the /diagnostics summary (faults are also reported when they occur)',
              low=0.05, high=60.0),
))


@dataclass(frozen=True)
class CapacitanceEstimatorConfig:
    """Validated, cross-checked settings of :class:`~.estimator.CapacitanceEstimator` (SI).

    Build it with :meth:`from_params` from the table's values (defaults fill the rest).
    """

    forgetting_factor: float
    excitation_frequency: float
    sample_period: float
    sample_period_tolerance: float
    initial_capacitance: float
    initial_resistance: float
    initial_covariance: float
    covariance_bound: float
    covariance_floor: float
    excitation_threshold: float
    current_threshold: float
    residual_clip: float
    outlier_threshold: float
    noise_tracking_rate: float
    settle_samples: int
    capacitance_range: tuple[float, float]
    resistance_range: tuple[float, float]
    block_length: int
    clock_jump_tolerance: float
    resync_after_blocks: int
    length_map_file: str
    diagnostics_period: float

    @classmethod
    def from_params(cls, values: Mapping[str, Any] | None = None) -> 'CapacitanceEstimatorConfig':
        """Validate ``values`` against the table (unknown keys are errors), then check the
        relations between them; raises :class:`ParameterError` naming the keys."""
        v = CAPACITANCE_ESTIMATOR_PARAMS.validate(dict(values or {}))
        cfg = cls(**v)
        cfg._check()
        return cfg

    def _check(self) -> None:
        if self.excitation_frequency * self.sample_period >= 0.5:
            raise ParameterError(
                f"parameters 'excitation_frequency' ({self.excitation_frequency:g} Hz) and "
                f"'sample_period' ({self.sample_period:g} s): f_e * T_s must be below 0.5 "
                '(Nyquist) for the prewarped Tustin regression (18)')
        if self.window_samples > 256:
            raise ParameterError(
                f"parameters 'excitation_frequency' and 'sample_period': one excitation period "
                f'is {self.window_samples} samples; at most 256 are supported')
        lo, hi = self.capacitance_range
        if not lo < hi:
            raise ParameterError(f"parameter 'capacitance_range': min must be below max "
                                 f'(got {self.capacitance_range})')
        lo, hi = self.resistance_range
        if not lo < hi:
            raise ParameterError(f"parameter 'resistance_range': min must be below max "
                                 f'(got {self.resistance_range})')
        if not self.covariance_floor < self.covariance_bound:
            raise ParameterError(
                f"parameters 'covariance_floor' ({self.covariance_floor:g}) and "
                f"'covariance_bound' ({self.covariance_bound:g}): floor must be below bound")
        if not self.covariance_floor <= self.initial_covariance <= self.covariance_bound:
            raise ParameterError(
                f"parameter 'initial_covariance' ({self.initial_covariance:g} A^-2) must lie "
                f"within ['covariance_floor', 'covariance_bound'] = "
                f'[{self.covariance_floor:g}, {self.covariance_bound:g}]')

    @property
    def window_samples(self) -> int:
        """Samples in one excitation period, round(1 / (f_e T_s)) (10 at 1 kHz / 10 kHz).

        The excitation monitor and the drive-voltage moving average use this window; when
        1/(f_e T_s) is an integer the moving average removes the excitation exactly."""
        return max(2, int(round(1.0 / (self.excitation_frequency * self.sample_period))))

    @property
    def prewarp_gain(self) -> float:
        """tan(pi f_e T_s) / (2 pi f_e) [s]: C = prewarp_gain / theta_2, eq. (19)."""
        f = self.excitation_frequency
        return math.tan(math.pi * f * self.sample_period) / (2.0 * math.pi * f)

    @property
    def increment_gain(self) -> float:
        """2 sin(pi f_e T_s) [-]: a sinusoid of RMS a at f_e has increments of RMS a * gain."""
        return 2.0 * math.sin(math.pi * self.excitation_frequency * self.sample_period)

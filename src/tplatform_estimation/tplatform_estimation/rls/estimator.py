"""Actuator-level self-sensing: RLS estimation of C_DE and R_DE for both DEAs, eqs. (18)-(19).

Per actuator j and sample pair (k-1, k), the prewarped-Tustin discretisation of the
series RC circuit gives the linear regression (18)

    v[k] - v[k-1] = theta_1 (i[k] - i[k-1]) + theta_2 (i[k] + i[k-1])

with R = theta_1 and C = tan(pi f_e T_s) / (2 pi f_e theta_2), eq. (19). Prewarping at the
excitation frequency f_e makes (18) exact for the f_e component, which carries almost all
of the regressor energy (the drive's own increments are ~1e-3 of the excitation's).

Estimator: exponentially weighted recursive least squares (forgetting factor lambda)

    K = P phi / (lambda + phi^T P phi),  theta += K (y - phi^T theta),
    P = (P - K phi^T P) / lambda,

Windup protection: **bounded covariance** (after every update the eigenvalues of the
2x2 P are clipped to [covariance_floor, covariance_bound]), combined with an
**excitation gate** (no update and no forgetting while the excitation is below threshold).
Why this and not directional forgetting:

* The failure this system sees is the excitation vanishing altogether (amplifier
  disabled, excitation switched off, open circuit), not excitation in one direction
  only: whenever the 1 kHz excitation is present, the two regressors i[k] -+ i[k-1] are
  in quadrature and excite both parameters. With nothing to learn, the right action
  is to stop learning: the gate holds theta and P exactly, so the estimate neither
  drifts on noise nor winds up, and when the excitation returns the estimator resumes
  with the covariance it had, i.e. with its nominal tracking bandwidth (recovery
  within a few memory lengths, ~ms).
* Between "off" and "nominal" (weak excitation above the gate threshold, slow decay of
  the monitor window, or the gate disabled by threshold 0) the covariance bound gives a
  hard, signal-independent limit on P and hence on the gain and on the noise
  sensitivity; the floor keeps the estimator from going to sleep (lambda = 1). For a 2x2
  symmetric P the clipping is closed-form and costs a square root per sample.
* Directional forgetting (Kulhavy) would also stop P growing without excitation, but it
  keeps updating theta with the noise-only regressor and, since it forgets only along
  the regressor direction, lets the tracking bandwidth depend on the excitation's
  spectrum; it offers no explicit bound to check a configuration against.

Excitation monitor: over the last excitation period (round(1/(f_e T_s)) sample pairs) the
RMS of the voltage increments and of the current increments, divided by 2 sin(pi f_e T_s),
which is the RMS of an f_e sinusoid; the drive's slow increments contribute next to
nothing (a band-limited measure). Both must exceed their thresholds for an update.

Drive voltage v_DE (needed by the length map (25)): the moving average of v over the last
excitation period, which removes the excitation exactly when 1/(f_e T_s) is an integer; it
is centred (window-1)/2 samples (0.45 ms at 10 kHz) before the block's last sample.

Timing: a result is stamped at the block's last sample, but exponential forgetting makes
it an average over the recent past, lagging the true capacitance by about
lambda / (1 - lambda) T_s (1.15 ms at lambda = 0.92; 1.18 ms measured on a 5 Hz change,
amplitude within 0.2 %); the drive voltage lags (window - 1) / 2 T_s. The length-map
calibration uses the same outputs, so constant lags are absorbed there.

Robust step: the a-priori error is clipped at ``residual_clip`` robust standard deviations
(Huber), from a running median of |e|; an error beyond ``outlier_threshold`` restarts the
settling count. This bounds the effect of transients that (18) does not model (the
excitation switching on or off mid-period, a drive corner, an ADC glitch).

Input checking and recovery are in :meth:`CapacitanceEstimator.process_block`.
No rclpy here.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import SimpleNamespace
from typing import Any

import numpy as np

from tplatform_estimation.rls import kernels as K
from tplatform_estimation.rls.length_map import LengthMap, length_map_eval
from tplatform_estimation.rls.sequence import SequenceTracker
from tplatform_estimation.rls.parameters import CapacitanceEstimatorConfig
from tplatform_estimation.rls.status import REJECTING_FAULTS, ChannelStatus, InputFault

# InputFault values as plain ints: IntFlag arithmetic costs ~2 us per operation, and a block
# passes a dozen of them.
_F = SimpleNamespace(**{f.name: int(f) for f in InputFault if f.name})
_REJECTING = int(REJECTING_FAULTS)
_STATUS = {v: ChannelStatus(v) for v in range(64)}

_EMPTY_TRACE_F = np.zeros((2, 0))
_EMPTY_TRACE_B = np.zeros((2, 0), dtype=np.bool_)


@dataclass(frozen=True)
class BlockResult:
    """Outcome of one block. Arrays have shape (2,), index 0 = actuator 1.

    ``accepted`` False means the block was rejected (see ``faults``): the values are the
    previous ones, ``valid`` is all False, and a node should publish nothing for it.
    """

    accepted: bool
    last_sequence: int              # sequence index of the last sample that went in
    stamp_ns: int                   # stamp of that sample [ns] (first stamp + (n-1) T_s)
    capacitance: np.ndarray         # C_DEj, eq. (19) [F] (NaN when theta_2 <= 0)
    resistance: np.ndarray          # R_DEj, eq. (19) [Ohm]
    length: np.ndarray              # l_DEj, eq. (25) [m] (NaN without a length map)
    drive_voltage: np.ndarray       # v_DEj, excitation removed [V]
    excitation_amplitude: np.ndarray  # excitation RMS seen in the voltage [V]
    excitation_current: np.ndarray  # excitation RMS seen in the current [A]
    valid: np.ndarray               # bool: the estimate can be trusted
    faults: InputFault
    channel_status: tuple[ChannelStatus, ChannelStatus]
    messages: tuple[str, ...]       # human-readable fault descriptions for /diagnostics
    updates: np.ndarray             # RLS updates made in this block (int)
    invalid_samples: np.ndarray     # NaN/inf/absurd samples skipped in this block (int)
    lost_samples: int               # samples missing before this block (sequence gap)
    covariance_max_eig: np.ndarray  # largest eigenvalue of P [A^-2]


def accepted_actions(action: np.ndarray) -> np.ndarray:
    """Which blocks went into the regression, from their sequence decisions (rls.kernels.SEQ_*)."""
    return (action != K.SEQ_REJECTED) & (action != K.SEQ_DUPLICATE) \
        & (action != K.SEQ_OUT_OF_ORDER)


@dataclass(frozen=True)
class StreamResult:
    """What :meth:`CapacitanceEstimator.process_stream` gives: one row per accepted block
    (the values a :class:`BlockResult` carries), arrays (K, 2) unless said."""

    stamp_ns: np.ndarray       # (K,) int64 stamp of the block's last sample [ns]
    capacitance: np.ndarray    # [F]
    resistance: np.ndarray     # [Ohm]
    length: np.ndarray         # [m] (NaN without a length map)
    drive_voltage: np.ndarray  # [V]
    valid: np.ndarray          # bool
    action: np.ndarray         # (B,) per block: rls.kernels.SEQ_* (its sequence decision)

    @property
    def accepted(self) -> np.ndarray:
        """(B,) bool: the block went into the regression (it has a row)."""
        return accepted_actions(self.action)

    @property
    def rejected_blocks(self) -> int:
        return int(np.count_nonzero(~self.accepted))


@dataclass
class SampleTrace:
    """Per-sample estimates of one block, for offline analysis: preallocate once with
    :meth:`allocate` and pass to :meth:`CapacitanceEstimator.process_block`."""

    capacitance: np.ndarray   # (2, capacity) [F]
    resistance: np.ndarray    # (2, capacity) [Ohm]
    valid: np.ndarray         # (2, capacity) bool

    @classmethod
    def allocate(cls, capacity: int) -> 'SampleTrace':
        return cls(np.full((2, capacity), np.nan), np.full((2, capacity), np.nan),
                   np.zeros((2, capacity), dtype=np.bool_))

    @property
    def capacity(self) -> int:
        return self.capacitance.shape[1]


@dataclass
class FaultCounters:
    """Cumulative counts since the last reset, for /diagnostics."""

    blocks: int = 0
    blocks_rejected: int = 0
    invalid_samples: list[int] = field(default_factory=lambda: [0, 0])
    lost_samples: int = 0
    by_fault: dict[str, int] = field(default_factory=dict)

    def count(self, faults: InputFault) -> None:
        for name in faults.describe():
            self.by_fault[name] = self.by_fault.get(name, 0) + 1


class CapacitanceEstimator:
    """RLS capacitance/resistance estimator for both actuators, fed block by block.

    >>> est = CapacitanceEstimator(CapacitanceEstimatorConfig.from_params({}))
    >>> res = est.process_block(v1, i1, v2, i2, first_sequence=0, stamp_ns=0,
    ...                         sample_period=1e-4)        # doctest: +SKIP
    """

    def __init__(self, config: CapacitanceEstimatorConfig | Mapping[str, Any] | None = None,
                 length_map: LengthMap | None = None) -> None:
        self._config = (config if isinstance(config, CapacitanceEstimatorConfig)
                        else CapacitanceEstimatorConfig.from_params(config))
        self._length_map = length_map
        w = K.WINDOW_MAX
        self._cfg = np.zeros(K.CFG_SIZE)
        self._theta = np.zeros((2, 2))
        self._cov = np.zeros((2, 2, 2))
        self._fstate = np.zeros((2, K.FS_SIZE))
        self._ring_dv2 = np.zeros((2, w))
        self._ring_di2 = np.zeros((2, w))
        self._ring_v = np.zeros((2, w))
        self._istate = np.zeros((2, K.IS_SIZE), dtype=np.int64)
        self._counts = np.zeros((2, K.CT_SIZE), dtype=np.int64)
        self._out = np.full((2, K.OUT_SIZE), np.nan)
        self._map_coeffs = np.zeros((2, 8))
        self.counters = FaultCounters()
        self._sequence = SequenceTracker(self._config.resync_after_blocks,
                                         self._config.clock_jump_tolerance)
        self._apply_config()
        self._apply_length_map()
        self.reset()

    # ----------------------------------------------------------------------- configuration
    @property
    def config(self) -> CapacitanceEstimatorConfig:
        return self._config

    @property
    def length_map(self) -> LengthMap | None:
        return self._length_map

    def reconfigure(self, values: Mapping[str, Any]) -> bool:
        """Apply changed parameter values (validated; unknown keys raise ParameterError).

        Returns True when the change needed a reset (excitation frequency, sample period,
        initial values); other settings take effect at the next block with the estimate
        kept."""
        merged = {**self._config.__dict__, **values}
        new = CapacitanceEstimatorConfig.from_params(merged)
        needs_reset = any(getattr(new, k) != getattr(self._config, k) for k in (
            'excitation_frequency', 'sample_period', 'initial_capacitance',
            'initial_resistance', 'initial_covariance'))
        self._config = new
        self._apply_config()
        if needs_reset:
            self.reset()
        return needs_reset

    def set_length_map(self, length_map: LengthMap | None) -> None:
        """Use ``length_map`` for eq. (25) from the next block on (None: lengths NaN)."""
        self._length_map = length_map
        self._apply_length_map()

    def _apply_config(self) -> None:
        c = self._config
        cfg = self._cfg
        cfg[K.CFG_LAMBDA] = c.forgetting_factor
        cfg[K.CFG_P_MIN] = c.covariance_floor
        cfg[K.CFG_P_MAX] = c.covariance_bound
        cfg[K.CFG_INC_GAIN] = c.increment_gain
        cfg[K.CFG_V_THRESH] = c.excitation_threshold
        cfg[K.CFG_I_THRESH] = c.current_threshold
        cfg[K.CFG_PREWARP] = c.prewarp_gain
        cfg[K.CFG_C_MIN], cfg[K.CFG_C_MAX] = c.capacitance_range
        cfg[K.CFG_R_MIN], cfg[K.CFG_R_MAX] = c.resistance_range
        cfg[K.CFG_WINDOW] = c.window_samples
        cfg[K.CFG_SETTLE] = c.settle_samples
        cfg[K.CFG_CLIP] = c.residual_clip
        cfg[K.CFG_OUTLIER] = c.outlier_threshold
        cfg[K.CFG_SCALE_RATE] = c.noise_tracking_rate
        self._sequence.resync_after_blocks = c.resync_after_blocks
        self._sequence.clock_jump_tolerance = c.clock_jump_tolerance

    def _apply_length_map(self) -> None:
        lmap = self._length_map
        self._cfg[K.CFG_HAS_MAP] = 0.0 if lmap is None else 1.0
        if lmap is not None:
            self._map_coeffs[:] = lmap.coefficients.reshape(2, 8)
            self._cfg[K.CFG_MAP_C_SCALE] = lmap.capacitance_scale
            self._cfg[K.CFG_MAP_V_SCALE] = lmap.voltage_scale
        # Re-evaluate the held estimate with the new map (no new samples needed).
        if not np.isnan(self._out[0, K.OUT_C]):
            for j in range(2):
                self._out[j, K.OUT_LENGTH] = (
                    np.nan if lmap is None else
                    lmap.evaluate(j, self._out[j, K.OUT_C], self._out[j, K.OUT_DRIVE]).item())

    def warm_up(self) -> None:
        """Compile (or load from the numba cache) every kernel now, on scratch state, so
        that the first real block is not delayed by compilation; this estimator's state is
        untouched."""
        scratch = CapacitanceEstimator(self._config, self._length_map)
        k = np.arange(4 * self._config.window_samples, dtype=np.float64)
        v = 100.0 * np.sin(2.0 * np.pi * k / self._config.window_samples)
        i = 1e-3 * np.cos(2.0 * np.pi * k / self._config.window_samples)
        scratch.process_block(v, i, v, i, 0, 0, self._config.sample_period,
                              SampleTrace.allocate(k.size))
        # the whole-stream call of the offline evaluation
        blocks = np.stack([np.stack([v, v]), np.stack([v, v])])
        scratch.process_stream(blocks, blocks * 1e-5, np.array([k.size, 2 * k.size]),
                               np.zeros(2, dtype=np.int64),
                               np.full(2, self._config.sample_period))
        length_map_eval(self._map_coeffs[0], 1.0e-9, 1.0e3, 1.0e-9, 1.0)

    # ------------------------------------------------------------------------------ state
    def reset(self) -> None:
        """Back to the initial estimate and covariance; forget the stream and counters."""
        c = self._config
        self._theta[:, 0] = c.initial_resistance
        self._theta[:, 1] = c.prewarp_gain / c.initial_capacitance
        self._cov[:] = 0.0
        self._cov[:, 0, 0] = c.initial_covariance
        self._cov[:, 1, 1] = c.initial_covariance
        self._istate[:] = 0
        self._fstate[:] = 0.0
        self._fstate[:, K.FS_ERR_MEDIAN] = np.nan
        self._restart_regression()
        self._out[:] = np.nan
        self._out[:, K.OUT_C] = c.initial_capacitance
        self._out[:, K.OUT_R] = c.initial_resistance
        self._out[:, K.OUT_VALID] = 0.0
        self._sequence.reset()
        self.counters = FaultCounters()

    def _restart_regression(self) -> None:
        """Forget the sample pair and the monitor windows; keep theta and P (a restart after
        a gap or stream reset: the actuator is the same, the data are not continuous)."""
        ist = self._istate
        for col in (K.IS_HAS_PREV, K.IS_PAIR_POS, K.IS_PAIR_COUNT, K.IS_V_POS, K.IS_V_COUNT,
                    K.IS_SETTLE, K.IS_EXCITED):
            ist[:, col] = 0
        self._ring_dv2[:] = 0.0
        self._ring_di2[:] = 0.0
        self._fstate[:, K.FS_SUM_DV2] = 0.0
        self._fstate[:, K.FS_SUM_DI2] = 0.0

    @property
    def theta(self) -> np.ndarray:
        """Copy of theta (2, 2): [j, 0] = R [Ohm], [j, 1] = theta_2 [Ohm]."""
        return self._theta.copy()

    @property
    def covariance(self) -> np.ndarray:
        """Copy of P (2, 2, 2) [A^-2]."""
        return self._cov.copy()

    # ------------------------------------------------------------------------- processing
    def process_block(self, v1, i1, v2, i2, first_sequence: int, stamp_ns: int,
                      sample_period: float, trace: SampleTrace | None = None) -> BlockResult:
        """Process one block of n samples of both actuators.

        v1, v2: monitored voltages [V]; i1, i2: monitored currents [A] (sequences of float,
        one entry per sample); first_sequence: sequence index of the first sample;
        stamp_ns: its measurement time [ns]; sample_period: T_s [s] as the block states.
        One compiled call handles all samples. With ``trace`` (capacity >= n), per-sample
        C, R and validity are written to its columns 0..n-1.
        """
        return self._process(v1, i1, v2, i2, first_sequence, stamp_ns, sample_period, trace,
                             check_length=True)

    def _process(self, v1, i1, v2, i2, first_sequence: int, stamp_ns: int,
                 sample_period: float, trace: SampleTrace | None,
                 check_length: bool) -> BlockResult:
        cfg = self._config
        faults = 0
        messages: list[str] = []
        arrays = [np.asarray(x, dtype=np.float64) for x in (v1, i1, v2, i2)]
        lengths = [a.shape[0] if a.ndim == 1 else -1 for a in arrays]
        n = lengths[0]
        first_sequence = int(first_sequence)
        stamp_ns = int(stamp_ns)

        if any(m != n for m in lengths) or n < 0:
            faults |= _F.UNEQUAL_LENGTHS
            messages.append('voltage_1/current_1/voltage_2/current_2 lengths differ '
                            f'({lengths}): block rejected')
        elif n == 0:
            faults |= _F.EMPTY_BLOCK
            messages.append('block has no samples: ignored')
        try:
            sample_period = float(sample_period)
            period_ok = math.isfinite(sample_period) and sample_period > 0.0
        except (TypeError, ValueError):
            period_ok = False
        if not period_ok:
            faults |= _F.BAD_SAMPLE_PERIOD
            messages.append(f'sample_period {sample_period!r} is not a positive number: '
                            'block rejected')
        elif abs(sample_period - cfg.sample_period) > cfg.sample_period_tolerance * cfg.sample_period:
            faults |= _F.SAMPLE_PERIOD_MISMATCH
            messages.append(f'sample_period {sample_period:g} s differs from the configured '
                            f'{cfg.sample_period:g} s by more than '
                            f'{cfg.sample_period_tolerance:g} (relative): block rejected')

        if faults & _REJECTING:
            seq = None
        else:
            seq = self._sequence.decide(first_sequence, n)
            if seq.message:             # FIRST and CONTINUE (the 1 kHz case) have no fault
                faults |= seq.fault
                messages.append(seq.message)
        self.counters.blocks += 1
        if seq is None or not seq.accepted:
            self.counters.blocks_rejected += 1
            self.counters.count(InputFault(faults))
            return self._result(False, InputFault(faults), messages, 0 if seq is None else seq.lost)
        lost, start, restart = seq.lost, seq.skip, seq.restart

        jump = self._sequence.clock_jump(seq, first_sequence, stamp_ns, sample_period)
        if jump is not None:
            faults |= jump.fault
            messages.append(jump.message)
        if check_length and cfg.block_length and n != cfg.block_length:
            faults |= _F.BLOCK_LENGTH_MISMATCH
            messages.append(f'block has {n} samples, expected {cfg.block_length}: processed')
        if restart:
            self._restart_regression()

        if trace is None:
            tc, tr, tv = _EMPTY_TRACE_F, _EMPTY_TRACE_F, _EMPTY_TRACE_B
        else:
            if trace.capacity < n:
                raise ValueError(f'trace capacity {trace.capacity} < block length {n}')
            tc, tr, tv = trace.capacitance, trace.resistance, trace.valid
        a = [np.ascontiguousarray(x) for x in arrays]
        K.rls_block(a[0], a[1], a[2], a[3], start, self._cfg, self._theta, self._cov,
                    self._fstate, self._ring_dv2, self._ring_di2, self._ring_v, self._istate,
                    self._counts, self._out, tc, tr, tv, self._map_coeffs)
        invalid = self._counts[:, K.CT_INVALID]
        if invalid[0] or invalid[1]:
            faults |= _F.INVALID_SAMPLE
            messages.append(f'non-finite or absurd samples skipped: actuator 1: {invalid[0]}, '
                            f'actuator 2: {invalid[1]}; sample pair restarted after each')
            self.counters.invalid_samples[0] += int(invalid[0])
            self.counters.invalid_samples[1] += int(invalid[1])

        self._sequence.commit(first_sequence, n, stamp_ns, sample_period)
        self.counters.lost_samples += lost
        result_faults = InputFault(faults)
        if faults:
            self.counters.count(result_faults)
        return self._result(True, result_faults, messages, lost)

    def process_stream(self, voltage: np.ndarray, current: np.ndarray,
                       first_sequence: np.ndarray, stamp_ns: np.ndarray,
                       sample_period: np.ndarray) -> StreamResult:
        """Offline: a whole recorded block stream in one compiled call, with the results that
        B calls of :meth:`process_block` give (same checks, sequence decisions, regression
        restarts and arithmetic).

        voltage, current: (B, 2, N) [V], [A], every block N >= 1 samples; first_sequence
        (B,) sequence index of each block's first sample; stamp_ns (B,) its stamp [ns];
        sample_period (B,) [s] as each block states it. The estimate continues from this
        estimator's state and the stream tracker ends where the blocks leave it; the fault
        counters count blocks and rejections only (no per-fault detail).
        """
        cfg = self._config
        voltage = np.ascontiguousarray(voltage, dtype=np.float64)
        current = np.ascontiguousarray(current, dtype=np.float64)
        B = voltage.shape[0]
        if voltage.ndim != 3 or voltage.shape[1] != 2 or voltage.shape[2] < 1 \
                or current.shape != voltage.shape:
            raise ValueError('voltage and current must both have shape (B, 2, N >= 1); got '
                             f'{voltage.shape} and {current.shape}')
        first = np.asarray(first_sequence).astype(np.int64)
        if np.any(np.asarray(first_sequence) > np.iinfo(np.int64).max // 2):
            raise ValueError('process_stream: sequence indices beyond int64')
        period = np.asarray(sample_period, dtype=np.float64)
        # the input checks of process_block that reject a block before its sequence check
        with np.errstate(invalid='ignore'):
            refused = ~(np.isfinite(period) & (period > 0.0))
            refused |= np.abs(period - cfg.sample_period) > (cfg.sample_period_tolerance
                                                             * cfg.sample_period)
        seq = self._sequence
        seq_state = np.zeros(K.SQ_SIZE, dtype=np.int64)
        if seq.expected is not None:
            seq_state[K.SQ_HAS_EXPECTED] = 1
            seq_state[K.SQ_EXPECTED] = seq.expected
        seq_state[K.SQ_LAST_FIRST] = seq.last_first
        seq_state[K.SQ_OLD_RUN] = seq.old_run
        action = np.zeros(B, dtype=np.int64)
        out = np.empty((B, 2, K.OUT_SIZE))
        accepted = K.rls_run(voltage, current, first, refused, int(cfg.resync_after_blocks),
                             self._cfg, self._theta, self._cov, self._fstate, self._ring_dv2,
                             self._ring_di2, self._ring_v, self._istate, self._counts,
                             self._out, self._map_coeffs, seq_state, action, out)
        out = out[:accepted]
        is_accepted = accepted_actions(action)
        n = voltage.shape[2]
        stamps = np.asarray(stamp_ns, dtype=np.int64)
        # stamp of each accepted block's last sample, as SequenceTracker.commit computes it
        # (np.rint rounds half to even as round does)
        out_stamp = stamps[is_accepted] + np.rint(
            (n - 1) * np.asarray(period, dtype=np.float64)[is_accepted] * 1e9).astype(np.int64)
        seq.old_run = int(seq_state[K.SQ_OLD_RUN])
        if accepted:
            last = int(np.flatnonzero(is_accepted)[-1])
            seq.commit(int(first[last]), n, int(stamps[last]), float(period[last]))
        self.counters.blocks += B
        self.counters.blocks_rejected += B - accepted
        return StreamResult(stamp_ns=out_stamp, capacitance=out[:, :, K.OUT_C].copy(),
                            resistance=out[:, :, K.OUT_R].copy(),
                            length=out[:, :, K.OUT_LENGTH].copy(),
                            drive_voltage=out[:, :, K.OUT_DRIVE].copy(),
                            valid=out[:, :, K.OUT_VALID] > 0.5, action=action)

    def process_recording(self, voltage: np.ndarray, current: np.ndarray,
                          sample_period: float, *, first_sequence: int = 0,
                          stamp_ns: int = 0) -> tuple[BlockResult, SampleTrace]:
        """Offline: one compiled pass over a whole recording, voltage/current (2, n) [V]/[A].

        Returns the final result and the per-sample trace (allocated here, once)."""
        voltage = np.asarray(voltage, dtype=np.float64)
        current = np.asarray(current, dtype=np.float64)
        if voltage.ndim != 2 or voltage.shape[0] != 2 or current.shape != voltage.shape:
            raise ValueError('voltage and current must both have shape (2, n); got '
                             f'{voltage.shape} and {current.shape}')
        trace = SampleTrace.allocate(voltage.shape[1])
        res = self._process(voltage[0], current[0], voltage[1], current[1], first_sequence,
                            stamp_ns, sample_period, trace, check_length=False)
        return res, trace

    def _result(self, accepted: bool, faults: InputFault, messages: list[str],
                lost: int) -> BlockResult:
        # one copy of the output rows (transposed: each quantity's two actuators contiguous);
        # the result's arrays are rows of it, so no later block changes them
        out = self._out.T.copy()
        if accepted:
            status = (_STATUS[int(out[K.OUT_STATUS, 0])], _STATUS[int(out[K.OUT_STATUS, 1])])
            valid = out[K.OUT_VALID] > 0.5
            counts = self._counts.T.copy()
            updates = counts[K.CT_UPDATES]
            invalid = counts[K.CT_INVALID]
        else:
            status = (ChannelStatus.NO_DATA, ChannelStatus.NO_DATA)
            valid = np.zeros(2, dtype=np.bool_)
            updates = np.zeros(2, dtype=np.int64)
            invalid = np.zeros(2, dtype=np.int64)
        return BlockResult(
            accepted=accepted,
            last_sequence=self._sequence.last_sequence,
            stamp_ns=self._sequence.last_out_stamp_ns,
            capacitance=out[K.OUT_C],
            resistance=out[K.OUT_R],
            length=out[K.OUT_LENGTH],
            drive_voltage=out[K.OUT_DRIVE],
            excitation_amplitude=out[K.OUT_EXC_V],
            excitation_current=out[K.OUT_EXC_I],
            valid=valid,
            faults=faults,
            channel_status=status,
            messages=tuple(messages),
            updates=updates,
            invalid_samples=invalid,
            lost_samples=lost,
            covariance_max_eig=out[K.OUT_P_MAX_EIG],
        )

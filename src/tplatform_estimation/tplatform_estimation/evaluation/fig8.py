"""The paper's Fig. 8: accuracy and real-time factor per integrator, model and update frequency.

For every (model, integrator, update rate) the filter is configured with the noise
tuned for that configuration (the calibration's where it has it; else
``calibration.tuning.tune_noise`` on the calibration bag with a bounded budget;
else the node's defaults, marked untuned), run offline over every bag's actuator
signals (the RLS output of the node chain, computed once per bag), and scored by
the mean over bags of the alpha RMS error and by the real-time factor (compute
time of the offline filter / duration of the experiments). A configuration whose
run needed a divergence recovery, or whose error exceeds ``DIVERGED_ALPHA_DEG``,
is reported as diverged (the paper omits those from the plot).

No rclpy.
"""
from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.evaluation.inputs import EvaluationInputs
from tplatform_estimation.evaluation.metrics import pose_rms_errors
from tplatform_estimation.evaluation.signals import BagSignals, bag_signals  # noqa: F401
from tplatform_estimation.evaluation.noise import noise_for
from tplatform_estimation.ekf import kernels as kn
from tplatform_estimation.ekf.filterpy_twin import FilterpyTwin

RATES = (400.0, 800.0, 1600.0, 3200.0, 6400.0, 12800.0, 25600.0)
#: Default: the rates of the calibration's standard set (``calibrate --standard-set``), so
#: that the default run on such a calibration uses tuned noise everywhere without tuning
#: of its own.
DEFAULT_RATES = (400.0, 1000.0, 3200.0, 25600.0)
RK45_MAX_SUBSTEPS = 512
MODELS = ('EKF2', 'EKF3')
#: The paper's integrators (Fig. 8); a run may add others (ekf.config.INTEGRATORS).
INTEGRATORS = ('fwe', 'rk4', 'rk45')
#: Mean alpha RMS error [deg] above which a configuration counts as diverged (the paper
#: omits "diverging configurations and those with large average errors").
DIVERGED_ALPHA_DEG = 5.0
#: Probe: seconds of the first bag run first, and the recoveries there that stop a configuration.
PROBE_SECONDS = 1.0
PROBE_MAX_RECOVERIES = 5


@dataclass
class ConfigResult:
    model: str
    integrator: str
    rate: float
    tuning: str                      # 'calibration', 'tuned here', 'untuned'
    alpha_deg: dict[str, float] = field(default_factory=dict)   # per bag
    compute_s: float = 0.0
    duration_s: float = 0.0
    recoveries: int = 0
    mean_substeps: float = float('nan')
    config: PoseEstimatorConfig | None = None

    @property
    def mean_alpha_deg(self) -> float:
        vals = list(self.alpha_deg.values())
        return float(np.mean(vals)) if vals else float('nan')

    @property
    def real_time_factor(self) -> float:
        return self.compute_s / self.duration_s if self.duration_s > 0 else float('nan')

    @property
    def diverged(self) -> bool:
        a = self.mean_alpha_deg
        return self.recoveries > 0 or not math.isfinite(a) or a > DIVERGED_ALPHA_DEG

    def as_dict(self) -> dict:
        return {'model': self.model, 'integrator': self.integrator, 'update_rate_hz': self.rate,
                'tuning': self.tuning, 'mean_alpha_deg': self.mean_alpha_deg,
                'alpha_deg': dict(self.alpha_deg), 'compute_s': self.compute_s,
                'duration_s': self.duration_s, 'real_time_factor': self.real_time_factor,
                'recoveries': self.recoveries, 'diverged': self.diverged,
                'mean_substeps': self.mean_substeps,
                'S_f': list(self.config.S_f) if self.config else None,
                'S_h': list(self.config.S_h) if self.config else None}


def run_config(cfg: PoseEstimatorConfig, bags: Sequence[BagSignals], tuning: str) -> ConfigResult:
    """Offline filter (compiled loop, linear interpolation of l_DE and u onto the update
    grid, as the paper's Section V-E) over every bag; timed per bag and summed."""
    res = ConfigResult(cfg.model, cfg.integrator, cfg.update_rate, tuning, config=cfg)
    est = PoseEstimator(cfg)
    # compile / load the kernels outside the timing, and probe the first second: a
    # configuration that keeps diverging there is reported as such without spending
    # minutes in thousands of recoveries
    probe = bags[0].t <= bags[0].t[0] + PROBE_SECONDS
    try:
        first = est.run_offline(bags[0].t[probe], bags[0].z[probe], bags[0].u[probe],
                                bags[0].valid[probe])
        probe_recoveries = len(first.events)
    except (ArithmeticError, ValueError):
        probe_recoveries = PROBE_MAX_RECOVERIES + 1
    if probe_recoveries > PROBE_MAX_RECOVERIES:
        res.recoveries = probe_recoveries
        res.tuning += ' (stopped after the probe)'
        return res
    subs = []
    for b in bags:
        t0 = time.perf_counter()
        try:
            out = est.run_offline(b.t, b.z, b.u, b.valid)
        except (ArithmeticError, ValueError):
            res.alpha_deg[b.name] = float('nan')
            res.recoveries += 1
            continue
        res.compute_s += time.perf_counter() - t0
        res.duration_s += b.duration
        res.recoveries += len(out.events)
        res.alpha_deg[b.name] = pose_rms_errors(b.t_camera, b.q_camera, out.t, out.q).alpha_deg
        subs.append(float(np.nanmean(out.substeps[1:])))
    res.mean_substeps = float(np.mean(subs)) if subs else float('nan')
    return res


def tuned_config(inputs: EvaluationInputs, model: str, integrator: str, rate: float,
                 calibration: BagSignals | None, budget: int
                 ) -> tuple[PoseEstimatorConfig, str]:
    """(configuration, how its noise was obtained) for one point of the sweep: the
    calibration's tuned noise, else ``tune_noise`` on the calibration bag with ``budget``
    passes (:func:`~tplatform_estimation.evaluation.noise.noise_for`). RK45 may take up to
    RK45_MAX_SUBSTEPS substeps per step (as Table I's EKF3)."""
    # the sweep runs the configurations known to diverge on purpose (that is what it shows)
    extra = {'allow_unstable': True}
    if integrator == 'rk45':
        extra['rk45_max_substeps'] = RK45_MAX_SUBSTEPS
    try:
        return noise_for(inputs, model, integrator, rate, calibration, budget, extra)
    except Exception as exc:  # noqa: BLE001 - a failed tuning is reported, not fatal
        return inputs.estimator(model, integrator, rate, extra), \
            f'untuned (tuning failed: {type(exc).__name__}: {exc})'


def sweep(inputs: EvaluationInputs, bags: Sequence[BagSignals], *,
          models: Sequence[str] = MODELS, integrators: Sequence[str] = INTEGRATORS,
          rates: Sequence[float] = DEFAULT_RATES, tune_budget: int = 0,
          calibration: BagSignals | None = None,
          progress: Callable[[str], None] | None = None) -> list[ConfigResult]:
    """Every (model, integrator, rate) of the grid; see the module docstring. Tuning (where
    the calibration has no noise) runs on ``calibration`` (default: the sine among bags)."""
    if calibration is None:
        calibration = next((b for b in bags if b.name == 'sine'), None)
    out = []
    for model in models:
        for integrator in integrators:
            for rate in rates:
                cfg, how = tuned_config(inputs, model, integrator, rate, calibration, tune_budget)
                out.append(run_config(cfg, bags, how))
                if progress is not None:
                    r = out[-1]
                    progress(f'{model} {integrator} {rate:g} Hz: alpha {r.mean_alpha_deg:.3f} deg, '
                             f'RTF {r.real_time_factor:.3g}{" (diverged)" if r.diverged else ""}')
    return out


def grid_inputs(b: BagSignals, rate: float) -> tuple[float, np.ndarray, np.ndarray]:
    """(h, U, Z) on the update grid, as ``PoseEstimator.run_offline`` builds them."""
    h = 1.0 / rate
    K = int(math.floor((b.t[-1] - b.t[0]) / h * (1.0 + 1e-12) + 1e-9)) + 1
    grid = b.t[0] + h * np.arange(K)
    Z = np.ascontiguousarray(np.stack([np.interp(grid, b.t, b.z[:, r]) for r in range(2)], 1))
    U = np.ascontiguousarray(np.stack([np.interp(grid, b.t, b.u[:, r]) for r in range(2)], 1))
    return h, U, Z


@dataclass
class TwinTiming:
    model: str
    integrator: str
    rate: float
    steps: int
    compiled_us: float     # per step, compiled offline loop
    twin_us: float         # per step, filterpy twin
    max_state_diff: float  # over the compared steps, relative to the state's magnitude

    @property
    def ratio(self) -> float:
        return self.twin_us / self.compiled_us


def time_twin(cfg: PoseEstimatorConfig, b: BagSignals, steps: int) -> TwinTiming:
    """The filterpy twin and the compiled loop on the same grid steps of bag ``b``."""

    est = PoseEstimator(cfg)
    h, U, Z = grid_inputs(b, cfg.update_rate)
    # start where both RLS estimates are valid (the twin has no validity mask)
    ok = np.flatnonzero(np.all(b.valid, axis=1))
    k0 = int(round((b.t[ok[0]] - b.t[0]) / h)) + 1 if ok.size else 0
    K = min(steps + 1, U.shape[0] - k0)
    U, Z = U[k0:k0 + K], Z[k0:k0 + K]
    x0 = est.model.kinematic(Z[0].copy(), est.x0.copy())
    x0 = est.x0.copy() if x0 is None else np.asarray(x0)
    n = est.model.n
    best = math.inf
    X = None
    for _ in range(3):
        ws = kn.FilterWorkspace.allocate(n, 2, cfg.nis_window)
        x, P = x0.copy(), est.P0.copy()
        X_out = np.empty((K, n))
        X_out[0] = x
        info = np.zeros((K, kn.INFO_SIZE))
        innov = np.zeros((K, 2))
        t0 = time.perf_counter()
        est.model.kernels.run(x, P, h, U, Z, np.ones_like(Z), np.zeros(3), est.Sf, est.Sh,
                              est.model.p, est.kernel_cfg, 1, 0, *ws.arrays(), X_out,
                              np.zeros((0, n, n)), info, innov)
        best = min(best, time.perf_counter() - t0)
        X = X_out
    twin = FilterpyTwin(est.model, est.Sf, est.Sh, x0, est.P0, integrator=cfg.integrator,
                        substeps=cfg.substeps)
    t0 = time.perf_counter()
    try:
        Xt = twin.run(h, U, Z)
    except (ValueError, np.linalg.LinAlgError, ArithmeticError):
        Xt = np.full_like(X, np.nan)  # the twin diverged: its time is still the cost
    twin_s = time.perf_counter() - t0
    scale = np.maximum(np.abs(X), 1e-12)
    diff = float(np.nanmax(np.abs(Xt[1:] - X[1:]) / np.maximum(scale[1:], np.abs(X).max(0))))
    return TwinTiming(cfg.model, cfg.integrator, cfg.update_rate, K - 1, best / (K - 1) * 1e6,
                      twin_s / (K - 1) * 1e6, diff)


def short_source(source: str) -> str:
    """Table form of a noise source: calibration / tuned here / node file / untuned."""
    for prefix, tag in (('calibration', 'calibration'), ('tune_noise here', 'tuned here'),
                        ('node parameter file', 'node file'), ('untuned', 'untuned')):
        if source.startswith(prefix):
            return tag + (' *' if 'stopped after the probe' in source else '')
    return source[:12]


def format_table(results: Sequence[ConfigResult]) -> str:
    """The printed Fig. 8 table."""
    lines = [f'{"model":5} {"integr.":7} {"rate [Hz]":>9} {"mean alpha RMS [deg]":>20} '
             f'{"real-time factor":>16} {"substeps":>8}  {"noise":<12} status',
             '-' * 100]
    for r in results:
        status = 'DIVERGED' + (f' ({r.recoveries} recoveries)' if r.recoveries else '') \
            if r.diverged else 'ok'
        lines.append(f'{r.model:5} {r.integrator:7} {r.rate:9.0f} {r.mean_alpha_deg:20.3f} '
                     f'{r.real_time_factor:16.4f} {r.mean_substeps:8.2f}  {short_source(r.tuning):<12} '
                     f'{status}')
    return '\n'.join(lines)


def plot(results: Sequence[ConfigResult], path) -> None:
    """Fig. 8: upper row mean alpha error, lower row real-time factor, EKF2 left, EKF3 right;
    diverged configurations drawn as crosses on the upper border."""
    import matplotlib  # noqa: PLC0415
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt  # noqa: PLC0415

    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    markers = {'fwe': 'o-', 'rk4': 's-', 'rk45': '^-', 'rosenbrock': 'D-'}
    # the paper's three, then any other integrator the run has
    integrators = list(INTEGRATORS) + sorted({r.integrator for r in results} - set(INTEGRATORS))
    for col, model in enumerate(MODELS):
        good = [r for r in results if r.model == model and not r.diverged]
        top = max([r.mean_alpha_deg for r in good], default=1.0) * 1.3
        for integ in integrators:
            rs = [r for r in results if r.model == model and r.integrator == integ]
            if not rs:
                continue
            ok = [r for r in rs if not r.diverged]
            bad = [r for r in rs if r.diverged]
            line = ax[0, col].plot([r.rate for r in ok], [r.mean_alpha_deg for r in ok],
                                   markers.get(integ, 'v-'), label=integ.upper())[0]
            if bad:
                ax[0, col].plot([r.rate for r in bad], [top] * len(bad), 'x', ms=9,
                                color=line.get_color(), label=f'{integ.upper()} diverged')
            ax[1, col].plot([r.rate for r in ok], [r.real_time_factor for r in ok],
                            markers.get(integ, 'v-'), color=line.get_color(),
                            label=integ.upper())
        ax[0, col].set_title(model)
        ax[0, col].set_ylabel('mean alpha RMS error [deg]')
        ax[1, col].set_ylabel('real-time factor')
        ax[1, col].axhline(1.0, color='k', lw=0.8, ls=':')
        ax[1, col].set_yscale('log')
        ax[1, col].set_xlabel('update frequency [Hz]')
        for a in ax[:, col]:
            a.set_xscale('log')
            a.grid(alpha=0.3, which='both')
            if a.get_legend_handles_labels()[0]:
                a.legend(fontsize=7)
    fig.suptitle('Fig. 8 (simulated runs): accuracy and real-time factor per integrator')
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)

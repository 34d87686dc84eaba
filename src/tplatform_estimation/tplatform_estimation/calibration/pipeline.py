"""The calibration pipeline: one calibration bag -> every file the estimators need (Section V-B).

Steps (each a function of its own module, each writing a record with its result, the date,
the bag's name and SHA-256 and its fit quality, into the output folder):

====  ===========  ===================================================  =======================
step  name         what                                                 record / outputs
====  ===========  ===================================================  =======================
1     length_map   RLS over the bag, eq. (25) fitted to camera lengths  step1_length_map.yaml,
                                                                        length_map.yaml
2     kinematics   w_j, v_j, a_j, b_j from camera q and lengths, l_cr=0 step2_kinematics.yaml
3     dynamics     b_top, l_crj, C_jh, eta_j, d_x, d_y, d_alpha from    step3_dynamics.yaml
                   the full model's response (12) to the bag's input
4     reduced      tau_y (and the reduced model's d_y) so that (17)     step4_reduced.yaml,
                   matches (12)                                         platform_identified.yaml
5     noise        S_f, S_h per estimator configuration                 step5_noise.yaml,
                                                                        noise_tuning.yaml
6     estimator_   what the estimators run, per configuration: the      step6_estimator_noise
      noise        tuned noise with the robust widening of the velocity .yaml,
                   noise (:mod:`.widening`) and the numbers of the      estimator_noise.yaml
                   published covariance (:mod:`.consistency`)
====  ===========  ===================================================  =======================

The pose estimator node and ``evaluate`` read the folder through
:mod:`tplatform_estimation.ekf.calibrated` (identified platform, estimator_noise.yaml).

The model starts from the paper's appendix (``config/platform/paper_appendix.yaml``); the
simulator's plant file is never read (a start file named ``plant_default.yaml`` is refused).

Resume: a step whose record exists, was made from a bag with the same SHA-256, with the
same settings and from the same upstream records (their SHA-256 is stored) is loaded
instead of recomputed. ``steps`` selects the steps to (re)compute; the steps they build on
are then loaded from their records (which must be valid), later steps are left alone.

No rclpy.
"""
from __future__ import annotations

import datetime as _dt
import hashlib
import json
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from tqdm import tqdm

from tplatform_estimation.calibration.bagdata import (BadBagError, CalibrationData,
                                                      load_calibration_bag)
from tplatform_estimation.calibration.dynamics import ResponseProblem, fit_dynamics
from tplatform_estimation.calibration.kinematics import (KinematicFit, KinematicsOfLcr,
                                                         fit_kinematics)
from tplatform_estimation.calibration.length_map_step import (ActuatorSignals, actuator_signals,
                                                              fit_length_map_step)
from tplatform_estimation.calibration.reduced import fit_tau_y
from tplatform_estimation.calibration.tuning import (TABLE_TUNING_SET, NoiseTuning,
                                                     TuningData, estimator_model, missing_start,
                                                     most_active_window, tune_noise_on,
                                                     tuning_start)
from tplatform_estimation.calibration.consistency import fit_covariance_scale
from tplatform_estimation.calibration.widening import WIDEN_TOLERANCE, widen
from tplatform_estimation.ekf.calibrated import (ESTIMATOR_NOISE_FILE, PLATFORM_FILE,
                                                 TUNED_NOISE_FILE, config_key, file_digest)
from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_core.model.platform_params import (PlatformParams, load_platform,
                                                        params_from_mapping)
from tplatform_core.params import ParamSpec, ParamTable
from tplatform_estimation.rls import LengthMap
from tplatform_estimation.ekf.config import resolve_platform_file
from tplatform_estimation.ekf.calibrated import (CalibrationFileError,
                                                 ConfigurationRefused, load_calibration,
                                                 resolve_config)

STEP_NAMES = ('length_map', 'kinematics', 'dynamics', 'reduced', 'noise', 'estimator_noise')
RECORD_FILES = {name: f'step{k + 1}_{name}.yaml' for k, name in enumerate(STEP_NAMES)}
UPSTREAM = {'length_map': (), 'kinematics': (), 'dynamics': ('kinematics',),
            'reduced': ('dynamics',), 'noise': ('length_map', 'reduced'),
            'estimator_noise': ('noise',)}
LENGTH_MAP_FILE = 'length_map.yaml'
NOISE_FILE = TUNED_NOISE_FILE
FORBIDDEN_START = 'plant_default.yaml'

CALIBRATE_PARAMS = ParamTable('calibrate', (
    ParamSpec('start_file', 'paper_appendix.yaml', '-', 'platform file the identification '
              'starts from (and whose fixed parameters l_b, E, I, A, m_H, J_H, eps, g, R, '
              'alpha_e, L_1, L_3 it keeps); a relative name is looked up in config/platform. '
              'The simulator\'s plant file is refused'),
    ParamSpec('simulation_step', 1.0e-3, 's', 'step of the compiled L-stable Rosenbrock '
              'simulation of (12) and (17) in steps 3 and 4', low=1e-5, high=1e-2),
    ParamSpec('screen_points', 24, '-', 'step 3: quasi-random points screened for start '
              'values of the multi-start', low=0, high=10000),
    ParamSpec('starts', 3, '-', 'step 3: local least-squares fits (the start values and the '
              'best screened points)', low=1, high=100),
    ParamSpec('max_nfev', 20, '-', 'step 3: residual evaluations per local fit (each also '
              'costs one finite-difference Jacobian)', low=1, high=100000),
    ParamSpec('seed', 0, '-', 'seed of the quasi-random screen', low=0, high=2**31 - 1),
    ParamSpec('tau_y_target', 'full_model', '-', 'step 4: what tau_y is fitted to: '
              '"full_model", the paper\'s (17) matching the response of (12); or "camera", the '
              'constraint (14) through the camera\'s poses (least squares in q_y), for a '
              'platform whose beam (12) does not follow in q_y. The record gives the '
              'constraint\'s q_y residual to the camera in both cases',
              choices=('full_model', 'camera')),
    ParamSpec('tau_y_half_width', 15.0, 'N', 'step 4: half width of the tau_y interval '
              'around the static beam force', low=0.1, high=1000.0),
    ParamSpec('fit_reduced_d_y', False, '-', 'step 4: also fit the reduced model\'s d_y '
              '(pose_estimator.ekf2_d_y). Off by default, as in the appendix (d_y = 0 for '
              'EKF2): the fitted d_y (~ the full model\'s) matches (12) better open loop but '
              'makes (17) stiff, so that RK4 at 400 Hz and FWE below 25.6 kHz diverge'),
    ParamSpec('reduced_d_y', 0.0, 'N s/m', 'step 4: d_y of the reduced model when not fitted '
              '(the appendix gives 0 for EKF2)', low=0.0, high=1e4),
    ParamSpec('rk45_max_substeps', 512, '-', 'step 5 and the written pose-estimator files: '
              'RK45 substep bound; the default 64 is too few for the stiff EKF3 at 1 kHz '
              '(the bound is hit and the covariance loses definiteness)', low=1, high=100000),
    ParamSpec('tuning_window', 10.0, 's', 'step 5: length of the most active window of the '
              'bag the noise is tuned on', low=1.0, high=1e5),
    ParamSpec('tuning_max_steps', 80000, '-', 'step 5: most filter steps per pass; at high '
              'rates the window is shortened to this many steps (80000: 10 s up to 8 kHz, '
              '3.1 s at 25.6 kHz)', low=1000, high=10**9),
    ParamSpec('tuning_max_evals', 60, '-', 'step 5: bound on estimator passes per '
              'configuration', low=2, high=100000),
    ParamSpec('tuning_min_evals', 10, '-', 'step 5: passes per configuration even when '
              'they exceed the time budget', low=2, high=100000),
    ParamSpec('tuning_time_budget', 25.0, 's', 'step 5: wall time aimed at per configuration',
              low=0.1, high=1e5),
    ParamSpec('widening_tolerance', WIDEN_TOLERANCE, '-', 'step 6: relative increase of the '
              'calibration alpha RMS error accepted when the velocity process noise is '
              'widened (0: no widening, the noise as tuned)', low=0.0, high=1.0),
    ParamSpec('min_duration', 8.0, 's', 'shortest bag accepted', low=0.01, high=1e5),
    ParamSpec('min_frames', 200, '-', 'fewest camera frames accepted', low=10, high=10**8),
    ParamSpec('min_drive_span', 500.0, 'V', 'smallest drive range per actuator accepted',
              low=0.0, high=3000.0),
    ParamSpec('min_alpha_span', 1.0, 'deg', 'smallest camera alpha range accepted', low=0.0,
              high=90.0),
))

_BAG_KEYS = ('min_duration', 'min_frames', 'min_drive_span', 'min_alpha_span')
_SETTINGS_OF = {
    'length_map': (),
    'kinematics': ('start_file',),
    'dynamics': ('start_file', 'simulation_step', 'screen_points', 'starts', 'max_nfev', 'seed'),
    'reduced': ('simulation_step', 'tau_y_target', 'tau_y_half_width', 'fit_reduced_d_y',
                'reduced_d_y'),
    'noise': ('rk45_max_substeps', 'tuning_window', 'tuning_max_steps', 'tuning_max_evals',
              'tuning_min_evals', 'tuning_time_budget'),
    'estimator_noise': ('rk45_max_substeps', 'tuning_max_steps', 'widening_tolerance'),
}


class CalibrationError(RuntimeError):
    """A step that cannot run (missing upstream result, unusable fit); the message says why."""


def resolve_start_file(name: str) -> Path:
    """Path of the start platform file; refuses the simulator's plant file."""
    if Path(name).name == FORBIDDEN_START:
        raise CalibrationError(f"start_file '{name}' is the simulator's plant file: the "
                               'estimator\'s model must come from data, start from the '
                               'paper\'s appendix (paper_appendix.yaml)')
    return resolve_platform_file(name)


def _digest_text(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec='seconds')


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, (np.floating, float)):
        return float(x) if math.isfinite(float(x)) else None
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


@dataclass
class StepOutcome:
    name: str
    computed: bool
    seconds: float
    record: Path


@dataclass
class PipelineResult:
    """What :func:`run_pipeline` did: per step computed or loaded, wall times, files."""

    out_dir: Path
    bag: str
    steps: list[StepOutcome] = field(default_factory=list)
    seconds: float = 0.0
    files: list[Path] = field(default_factory=list)
    platform: PlatformParams | None = None
    noise: list[NoiseTuning] = field(default_factory=list)


class CalibrationRun:
    """State of one run: the bag's data, settings and the results of the steps so far."""

    def __init__(self, bag: str | Path, out_dir: str | Path, values: dict | None = None,
                 rls_values: dict | None = None,
                 configs: Sequence[tuple[str, str, float]] = TABLE_TUNING_SET,
                 log: Callable[[str], None] = print, progress: bool = True) -> None:
        self.values = CALIBRATE_PARAMS.validate(dict(values or {}))
        self.out = Path(out_dir)
        self.rls_values = dict(rls_values or {})
        self.configs = tuple((str(m), str(i), float(r)) for m, i, r in configs)
        self.log = log
        self.progress = progress
        self.start_path = resolve_start_file(str(self.values['start_file']))
        self.start = load_platform(self.start_path)
        self.data: CalibrationData = load_calibration_bag(
            bag, {k: self.values[k] for k in _BAG_KEYS})
        self.signals: ActuatorSignals | None = None
        self.length_map: LengthMap | None = None
        self.map_residual_rms: np.ndarray | None = None
        self.kinematic_fit: KinematicFit | None = None
        self.dynamic_params: PlatformParams | None = None
        self.identified: PlatformParams | None = None
        self.reduced_d_y: float = float(self.values['reduced_d_y'])
        self.noise: list[NoiseTuning] = []
        self.estimator_noise: list[dict] = []

    # -- records ---------------------------------------------------------------------------
    def record_path(self, step: str) -> Path:
        return self.out / RECORD_FILES[step]

    def _settings(self, step: str) -> dict[str, Any]:
        s = {k: self.values[k] for k in _SETTINGS_OF[step]}
        if step == 'length_map':
            s['rls'] = self.rls_values
        if step == 'noise':
            s['configurations'] = [config_key(*c) for c in self.configs]
        return _jsonable(s)

    def _upstream(self, step: str) -> dict[str, str]:
        out = {}
        for up in UPSTREAM[step]:
            path = self.record_path(up)
            out[up] = _digest_text(path.read_text()) if path.is_file() else ''
        return out

    def valid_record(self, step: str) -> dict | None:
        """The record of ``step`` if it belongs to this bag, settings and upstream records."""
        path = self.record_path(step)
        if not path.is_file():
            return None
        try:
            doc = yaml.safe_load(path.read_text())
            rec = doc['calibration_step']
        except (yaml.YAMLError, KeyError, TypeError):
            return None
        if rec.get('bag_sha256') != self.data.digest:
            return None
        if rec.get('settings') != self._settings(step):
            return None
        if rec.get('upstream', {}) != self._upstream(step):
            return None
        return rec

    def write_record(self, step: str, result: dict, fit: dict, seconds: float,
                     header: str) -> Path:
        rec = {'calibration_step': {
            'step': STEP_NAMES.index(step) + 1, 'name': step, 'date': _now(),
            'bag': self.data.name, 'bag_path': str(self.data.path),
            'bag_sha256': self.data.digest, 'bag_duration_s': round(self.data.duration, 4),
            'start_file': str(self.start_path.name), 'settings': self._settings(step),
            'upstream': self._upstream(step), 'seconds': round(seconds, 2),
            'result': _jsonable(result), 'fit': _jsonable(fit)}}
        path = self.record_path(step)
        self.out.mkdir(parents=True, exist_ok=True)
        text = ''.join(f'# {line}\n' for line in header.strip().split('\n'))
        path.write_text(text + yaml.safe_dump(rec, sort_keys=False, default_flow_style=None))
        return path

    # -- steps -----------------------------------------------------------------------------
    def step_length_map(self) -> tuple[dict, dict, str]:
        res = fit_length_map_step(self.data, self.rls_values)
        self.length_map = res.length_map
        self.signals = res.signals
        self.map_residual_rms = res.residual_rms
        res.length_map.save(self.out / LENGTH_MAP_FILE)
        self.log(f'step 1: length map residual RMS {res.residual_rms[0] * 1e6:.1f} / '
                 f'{res.residual_rms[1] * 1e6:.1f} um (actuator 1 / 2)')
        return ({'length_map_file': LENGTH_MAP_FILE}, res.report(),
                'Step 1: length map (25) from the RLS capacitance and the camera lengths.\n'
                'The map itself is in length_map.yaml (read by capacitance_estimator).')

    def load_length_map(self, rec: dict) -> None:
        self.length_map = LengthMap.load(self.out / LENGTH_MAP_FILE)
        self.map_residual_rms = np.asarray(rec['fit']['residual_rms_m'], dtype=float)

    def ensure_signals(self) -> ActuatorSignals:
        if self.signals is None or np.all(np.isnan(self.signals.length)):
            self.signals = actuator_signals(self.data, self.length_map, self.rls_values)
        return self.signals

    def step_kinematics(self) -> tuple[dict, dict, str]:
        fit = fit_kinematics(self.data.q_camera, self.data.l_camera, self.start)
        self.kinematic_fit = fit
        self.log(f'step 2: kinematic residual RMS {fit.residual_rms[0] * 1e6:.1f} / '
                 f'{fit.residual_rms[1] * 1e6:.1f} um')
        rep = fit.report()
        result = {k: rep[k] for k in ('a', 'b', 'v', 'w', 'l_cr_assumed', 'b_top_assumed')}
        quality = {k: v for k, v in rep.items() if k not in result}
        return (result, quality, 'Step 2: kinematic parameters a_j, b_j, v_j, w_j [m] of (2) '
                'from the camera q and lengths,\nleast squares with l_cr = 0 (not visible '
                'to the camera). Residuals in m.')

    def load_kinematics(self, rec: dict) -> None:
        r, f = rec['result'], rec['fit']
        theta = np.array([[r[k][j] for k in ('a', 'b', 'v', 'w')] for j in range(2)])
        se = np.array([[f[f'{k}_std_error'][j] for k in ('a', 'b', 'v', 'w')] for j in range(2)])
        self.kinematic_fit = KinematicFit(theta, tuple(r['l_cr_assumed']), r['b_top_assumed'],
                                          np.asarray(f['residual_rms_m']),
                                          np.asarray(f['max_abs_residual_m']), se,
                                          int(f['frames']))

    def step_dynamics(self) -> tuple[dict, dict, str]:
        assert self.kinematic_fit is not None
        base = self.kinematic_fit.apply(self.start).replace(l_cr=self.start.l_cr,
                                                            b_top=self.start.b_top)
        kin = KinematicsOfLcr(self.data.q_camera, self.data.l_camera, base, self.kinematic_fit)
        t_u, u = self.data.block_u()
        problem = ResponseProblem(t_u, u, self.data.t_camera, self.data.q_camera, base, kin,
                                  h=float(self.values['simulation_step']))
        fit = fit_dynamics(problem, screen=int(self.values['screen_points']),
                           starts=int(self.values['starts']),
                           max_nfev=int(self.values['max_nfev']), seed=int(self.values['seed']),
                           progress=self.log)
        self.dynamic_params = fit.params
        rep = fit.report()
        self.log('step 3: q RMS error {:.3f} mm, {:.3f} mm, {:.3f} deg (start {:.2f} mm, {:.2f} '
                 'mm, {:.2f} deg)'.format(*fit.rms, *fit.rms_start))
        result = {'platform': _params_mapping(fit.params)}
        return (result, rep, 'Step 3: b_top, l_crj, C_jh, eta_j, d_x, d_y, d_alpha from the '
                'full model (12) response to the bag\'s\ninput fitted to the camera q '
                '(mean squared error in mm, mm, deg); the kinematic parameters\nfollow l_cr '
                '(refit of step 2 at each l_cr). result.platform is the full parameter set.')

    def load_dynamics(self, rec: dict) -> None:
        self.dynamic_params = params_from_mapping(rec['result']['platform'],
                                                  source=str(self.record_path('dynamics')))

    def step_reduced(self) -> tuple[dict, dict, str]:
        assert self.dynamic_params is not None
        t_u, u = self.data.block_u()
        fit = fit_tau_y(self.dynamic_params, t_u, u, self.data.t_camera, self.data.q_camera,
                        h=float(self.values['simulation_step']),
                        reduced_d_y=float(self.values['reduced_d_y']),
                        half_width=float(self.values['tau_y_half_width']),
                        fit_d_y=bool(self.values['fit_reduced_d_y']),
                        target=str(self.values['tau_y_target']))
        self.reduced_d_y = fit.reduced_d_y
        self._assemble(fit.tau_y, _now())
        self.log(f'step 4: tau_y = {fit.tau_y:.4f} N ({fit.target}), reduced d_y = '
                 f'{fit.reduced_d_y:.4g} N s/m; constraint (14) q_y to camera RMS '
                 f'{fit.constraint_rms * 1e3:.3f} mm; reduced - full RMS '
                 '{:.3f} mm, {:.3f} mm, {:.3f} deg'.format(*fit.rms_to_full))
        if fit.target == 'camera':
            header = ('Step 4: tau_y [N] of the reduced model (17): the constraint (14) fitted '
                      'to the camera\'s poses\n(least squares in q_y), the reduced model\'s '
                      'd_y (ekf2_d_y) as set.')
        else:
            header = ('Step 4: tau_y [N] of the reduced model (17) so that it matches '
                      'the identified full model (12)\n(mean squared q difference in mm, mm, '
                      'deg), with the reduced model\'s own d_y (ekf2_d_y).')
        return ({'tau_y': fit.tau_y, 'ekf2_d_y': fit.reduced_d_y, 'platform_file': PLATFORM_FILE},
                fit.report(), header)

    def load_reduced(self, rec: dict) -> None:
        self.reduced_d_y = float(rec['result']['ekf2_d_y'])
        self._assemble(float(rec['result']['tau_y']), str(rec.get('date', '')))

    def _assemble(self, tau_y: float, date: str) -> None:
        assert self.dynamic_params is not None
        notes = ('Identified by the calibrate pipeline (paper Section V-B) from bag '
                 f'{self.data.name}.\nd_y is the full model\'s (EKF3); EKF2 uses ekf2_d_y = '
                 f'{self.reduced_d_y!r} N s/m (step4_reduced.yaml, pose_estimator_EKF2_*.yaml).')
        prov = (f'calibrate {date}: start {self.start_path.name}; bag {self.data.name} '
                f'sha256 {self.data.digest}; steps 2-4 (step2_kinematics.yaml, '
                'step3_dynamics.yaml, step4_reduced.yaml); fixed as in the start: l_b, E, I, A, '
                'm_H, J_H, g, epsilon_0, epsilon_r, R_i, R_o, alpha_e, L_1, L_3.')
        self.identified = self.dynamic_params.replace(tau_y=float(tau_y), notes=notes,
                                                      provenance=prov)
        (self.out / PLATFORM_FILE).write_text(self.identified.to_yaml())

    def tuning_data(self, rate: float | None = None) -> TuningData:
        sig = self.ensure_signals()
        z = sig.length.T.copy()
        valid = sig.valid.T & np.isfinite(z)
        # u as the pose node builds it from ActuatorState: drive voltage squared (eq. (8))
        u = (sig.drive_voltage.T) ** 2
        full = TuningData(sig.t, z, np.ascontiguousarray(u), valid, self.data.t_camera,
                          self.data.q_camera)
        length = float(self.values['tuning_window'])
        if rate is not None:
            length = min(length, float(self.values['tuning_max_steps']) / rate)
        t0, t1 = most_active_window(full, length)
        return full.window(t0, t1)

    def step_noise(self) -> tuple[dict, dict, str]:
        assert self.identified is not None and self.map_residual_rms is not None
        windows: dict[float, TuningData] = {}
        models = {name: estimator_model(self.identified, name, self.reduced_d_y)
                  for name in {c[0] for c in self.configs}}
        sh_1k = float(np.mean(self.map_residual_rms ** 2))
        # rk45 before rosenbrock, each by rate: what a tuning starts from is done before it
        order = sorted(self.configs, key=lambda c: (c[0], c[1], c[2]))
        bar = _bar(len(order), 'step 5 noise', self.progress)
        self.noise = []

        def tune(model_name: str, integ: str, rate: float) -> None:
            base = self.base_config(model_name, integ, rate)
            prev = tuning_start(model_name, integ, rate, self.noise)
            if prev is not None:
                sf0 = prev.S_f
                sh0 = tuple(x * rate / prev.update_rate for x in prev.S_h)
                step = 0.5
            else:
                sf0, sh0, step = None, (sh_1k * rate / 1000.0,) * 2, 1.0
            if rate not in windows:
                windows[rate] = self.tuning_data(rate)
            res = tune_noise_on(base, windows[rate], model=models[model_name], S_f0=sf0,
                                S_h0=sh0,
                                max_evals=int(self.values['tuning_max_evals']),
                                min_evals=int(self.values['tuning_min_evals']),
                                time_budget=float(self.values['tuning_time_budget']),
                                log_step=step)
            self.noise.append(res)
            text = (f'{res.key}: {res.status}, alpha RMS {res.rms[2]:.3f} deg, '
                    f'{res.evaluations} passes, {res.seconds:.0f} s')
            if bar is not None:
                bar.set_postfix_str(text)
                bar.update(1)
            self.log('step 5: ' + text)

        for config in order:
            # a start that the configuration lacks (its own integrator failed below) is
            # tuned first, on demand
            while (start := missing_start(*config, self.noise)) is not None:
                if bar is not None:
                    bar.total += 1
                tune(*start)
            tune(*config)
        if bar is not None:
            bar.close()
        self.write_noise_file()
        spans = {config_key('', '', r).strip('_'): [float(d.t[0]), float(d.t[-1])]
                 for r, d in windows.items()}
        return ({'noise_file': NOISE_FILE, 'tuning_windows_s': spans,
                 'configurations': [r.to_dict() for r in self.noise]},
                {'diverged': [r.key for r in self.noise if r.status != 'ok'],
                 'ok': [r.key for r in self.noise if r.status == 'ok']},
                'Step 5: S_f and S_h per estimator configuration, tuned by Nelder-Mead on the '
                'log10 of\nthe diagonals, minimising the mean squared q error (mm, mm, deg) '
                'against the camera\non the most active window of the calibration bag.')

    def load_noise(self, rec: dict) -> None:
        self.noise = [_tuning_from_dict(d) for d in rec['result']['configurations']]
        if not (self.out / NOISE_FILE).is_file():
            self.write_noise_file()      # output deleted: rewrite it from the record

    def base_config(self, model: str, integrator: str, rate: float) -> PoseEstimatorConfig:
        return PoseEstimatorConfig.from_values({
            'model': model, 'integrator': integrator, 'update_rate': float(rate),
            'platform_file': str((self.out / PLATFORM_FILE).resolve()),
            'ekf2_d_y': float(self.reduced_d_y),
            'rk45_max_substeps': int(self.values['rk45_max_substeps'])})

    def _entry_base(self, r: NoiseTuning) -> dict[str, Any]:
        e: dict[str, Any] = {'model': r.model, 'integrator': r.integrator,
                             'update_rate': r.update_rate, 'diverged': r.status != 'ok'}
        if r.model == 'EKF2':
            e['ekf2_d_y'] = float(self.reduced_d_y)
        if r.integrator == 'rk45':
            e['rk45_max_substeps'] = int(self.values['rk45_max_substeps'])
        return e

    def write_noise_file(self) -> Path:
        """noise_tuning.yaml: the tuned S_f, S_h of every configuration (step 5)."""
        entries = []
        for r in self.noise:
            e = self._entry_base(r)
            e.update({'S_f_ekf2' if r.model == 'EKF2' else 'S_f_ekf3': list(r.S_f),
                      'S_h': list(r.S_h), 'rms_error': r.to_dict()['rms_error'],
                      'evaluations': r.evaluations, 'message': r.message})
            entries.append(_jsonable(e))
        doc = {'calibration': {'bag': self.data.name, 'bag_sha256': self.data.digest,
                               'date': _now(), 'platform_file': PLATFORM_FILE},
               'configurations': entries}
        head = ('# Tuned estimator noise per configuration (calibrate step 5). S_f: diagonal of '
                'the\n# process noise of the model\'s states [SI^2/s]; S_h: measurement noise '
                '[m^2];\n# rms_error on the calibration window (mm, mm, deg). diverged: no '
                'usable tuning.\n# The estimators run estimator_noise.yaml (step 6).\n')
        path = self.out / NOISE_FILE
        path.write_text(head + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None))
        return path

    def widening_data(self, rate: float) -> TuningData:
        """The whole calibration run, shortened to its most active tuning_max_steps filter
        steps at high rates (as step 5's windows)."""
        length = min(float(self.data.duration) + 1.0,
                     float(self.values['tuning_max_steps']) / rate)
        sig = self.ensure_signals()
        z = sig.length.T.copy()
        full = TuningData(sig.t, z, np.ascontiguousarray(sig.drive_voltage.T ** 2),
                          sig.valid.T & np.isfinite(z), self.data.t_camera, self.data.q_camera)
        return full.window(*most_active_window(full, length))

    def step_estimator_noise(self) -> tuple[dict, dict, str]:
        assert self.identified is not None
        models = {name: estimator_model(self.identified, name, self.reduced_d_y)
                  for name in {r.model for r in self.noise}}
        tolerance = float(self.values['widening_tolerance'])
        bar = _bar(len(self.noise), 'step 6 estimator noise', self.progress)
        windows: dict[float, TuningData] = {}
        self.estimator_noise = []
        for r in self.noise:
            e = self._entry_base(r)
            key = 'S_f_ekf2' if r.model == 'EKF2' else 'S_f_ekf3'
            if r.status != 'ok':
                e['message'] = r.message or 'diverged in noise tuning (step 5)'
            else:
                if r.update_rate not in windows:
                    windows[r.update_rate] = self.widening_data(r.update_rate)
                base = self.base_config(r.model, r.integrator, r.update_rate)
                if tolerance > 0.0:
                    w = widen(base, models[r.model], windows[r.update_rate], r.S_f, r.S_h,
                              tolerance=tolerance)
                    e['origin'] = (f'tuned, velocity noise widened x{w.factors[0]:g} (q_x_dot), '
                                   f'x{w.factors[1]:g} (alpha_dot)')
                    e['widening'] = w.as_dict()
                    sf = w.S_f
                    text = (f'{r.key}: widened x{w.factors[0]:g}, x{w.factors[1]:g}; calibration '
                            f'alpha {w.alpha_tuned:.3f} -> {w.alpha_widened:.3f} deg')
                else:
                    e['origin'] = 'tuned (widening_tolerance 0)'
                    sf, text = r.S_f, f'{r.key}: as tuned'
                e.update({key: list(sf), 'S_h': list(r.S_h)})
                d = windows[r.update_rate]
                # the configuration as the node runs it: widened S_f, tuned S_h
                running = base.replace(**{key: tuple(sf), 'S_h': tuple(r.S_h)})
                fit = fit_covariance_scale(running, d.t, d.z, d.u, d.valid, d.t_camera, d.q_camera)
                e.update(fit.parameters())
                e['covariance_fit'] = fit.report
                scale = ', '.join(f'{x:.3g}' for x in fit.covariance_scale[:3])
                text += f'; covariance scale (q) {scale}'
                self.log('step 6: ' + text)
            self.estimator_noise.append(_jsonable(e))
            if bar is not None:
                bar.update(1)
        if bar is not None:
            bar.close()
        path = self.write_estimator_noise()
        return ({'estimator_noise_file': path.name,
                 'configurations': self.estimator_noise},
                {'widened': [config_key(e['model'], e['integrator'], e['update_rate'])
                             for e in self.estimator_noise if 'widening' in e]},
                'Step 6: what the estimators run, per configuration: the tuned noise of step 5 '
                'with\nthe velocity process noise widened as far as the calibration alpha RMS '
                'allows\n(widening_tolerance), and the numbers of the published covariance '
                'fitted on the\ncalibration run (covariance_fit); written to '
                'estimator_noise.yaml.')

    def load_estimator_noise(self, rec: dict) -> None:
        self.estimator_noise = list(rec['result']['configurations'])
        if not (self.out / ESTIMATOR_NOISE_FILE).is_file():
            self.write_estimator_noise()

    def write_estimator_noise(self) -> Path:
        """estimator_noise.yaml: what the pose estimators run (ekf.calibrated reads it)."""
        tuned = self.out / NOISE_FILE
        doc = {'calibration': {'bag': self.data.name, 'bag_sha256': self.data.digest,
                               'date': _now(), 'platform_file': PLATFORM_FILE,
                               'noise_tuning_sha256': file_digest(tuned) if tuned.is_file()
                               else None},
               'configurations': self.estimator_noise}
        head = ('# The noise the pose estimators run, per configuration (calibrate step 6), read '
                'by the\n# pose_estimator node and by evaluate. S_f [SI^2/s], S_h [m^2]; origin '
                'says how it was made.\n# diverged: refused by the node unless allow_unstable.\n')
        path = self.out / ESTIMATOR_NOISE_FILE
        path.write_text(head + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None))
        return path


def _params_mapping(params: PlatformParams) -> dict[str, Any]:
    d = params.as_dict()
    d.pop('notes', None)
    d.pop('provenance', None)
    return _jsonable(d)


def _tuning_from_dict(d: dict) -> NoiseTuning:
    rms = d.get('rms_error', {})
    return NoiseTuning(model=d['model'], integrator=d['integrator'],
                       update_rate=float(d['update_rate']), status=d['status'],
                       S_f=tuple(d['S_f']), S_h=tuple(d['S_h']),
                       cost=math.inf if d.get('cost') is None else float(d['cost']),
                       rms=np.array([rms.get('q_x_mm') or np.nan, rms.get('q_y_mm') or np.nan,
                                     rms.get('alpha_deg') or np.nan], dtype=float),
                       recoveries=int(d.get('recoveries', 0)),
                       evaluations=int(d.get('evaluations', 0)),
                       seconds=float(d.get('seconds', 0.0)), message=d.get('message', ''))


def _bar(total: int, desc: str, enabled: bool):
    if not enabled:
        return None
    return tqdm(total=total, desc=desc, unit='step', leave=False)


def parse_steps(steps: Sequence[str] | None) -> list[str]:
    """Step names from names or numbers ('1', 'kinematics', ...); None: all."""
    if not steps:
        return list(STEP_NAMES)
    out = []
    for s in steps:
        s = str(s).strip()
        name = STEP_NAMES[int(s) - 1] if s.isdigit() and 1 <= int(s) <= len(STEP_NAMES) else s
        if name not in STEP_NAMES:
            raise CalibrationError(f"unknown step '{s}' (known: 1-5 or "
                                   f"{', '.join(STEP_NAMES)})")
        if name not in out:
            out.append(name)
    return sorted(out, key=STEP_NAMES.index)


def run_pipeline(bag: str | Path, out_dir: str | Path = 'config/calibration', *,
                 steps: Sequence[str] | None = None, resume: bool = False,
                 values: dict | None = None, rls_values: dict | None = None,
                 configs: Sequence[tuple[str, str, float]] = TABLE_TUNING_SET,
                 log: Callable[[str], None] = print, progress: bool = True) -> PipelineResult:
    """Run the calibration steps on ``bag`` and write their results to ``out_dir``.

    ``steps``: names or numbers of the steps to compute (default all); steps not selected
    are loaded from their records, which must belong to this bag. ``resume``: skip a
    selected step whose record is still valid. ``values``: :data:`CALIBRATE_PARAMS`;
    ``rls_values``: capacitance_estimator parameters for step 1; ``configs``: the
    (model, integrator, update rate [Hz]) set of steps 5 and 6 (default Table I's, as
    ``calibrate``; :data:`~.tuning.STANDARD_SET` for Fig. 8's sweep).
    Raises :class:`~tplatform_estimation.calibration.bagdata.BadBagError` for a bag that
    cannot calibrate, :class:`CalibrationError` for a step that cannot run.
    """
    t_all = time.perf_counter()
    pipe = CalibrationRun(bag, out_dir, values, rls_values, configs, log, progress)
    selected = parse_steps(steps)
    needed = set(selected)
    for name in reversed(STEP_NAMES):
        if name in needed:
            needed.update(UPSTREAM[name])
    result = PipelineResult(Path(out_dir), pipe.data.name)
    bar = _bar(len(needed), 'calibrate', progress)
    for name in STEP_NAMES:
        if name not in needed:
            continue
        t0 = time.perf_counter()
        rec = pipe.valid_record(name)
        compute = name in selected and not (resume and rec is not None)
        if compute:
            if bar is not None:
                bar.set_description(f'calibrate: step {STEP_NAMES.index(name) + 1} {name}')
            res, fit, header = getattr(pipe, f'step_{name}')()
            seconds = time.perf_counter() - t0
            path = pipe.write_record(name, res, fit, seconds, header)
        else:
            if rec is None:
                raise CalibrationError(
                    f'step {STEP_NAMES.index(name) + 1} ({name}) is needed by the selected '
                    f'steps but has no valid record for bag {pipe.data.name} in {pipe.out} '
                    '(missing, made from another bag or settings, or its upstream steps '
                    'changed): select it too')
            getattr(pipe, f'load_{name}')(rec)
            log(f'step {STEP_NAMES.index(name) + 1} ({name}): loaded from {RECORD_FILES[name]}')
            seconds = time.perf_counter() - t0
            path = pipe.record_path(name)
        result.steps.append(StepOutcome(name, compute, seconds, path))
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    result.seconds = time.perf_counter() - t_all
    result.platform = pipe.identified
    result.noise = pipe.noise
    result.files = sorted(p for p in pipe.out.glob('*.yaml'))
    log(f'calibrate: done in {result.seconds:.0f} s; files in {pipe.out}')
    return result


def calibrated_config(model: str, integrator: str, update_rate: float,
                      calibration_dir: str | Path = 'config/calibration'
                      ) -> PoseEstimatorConfig:
    """The pose-estimator configuration (model, integrator, rate [Hz]) that a node runs with
    the calibration in ``calibration_dir`` (:func:`~tplatform_estimation.ekf.calibrated.resolve_config`).

    Raises :class:`CalibrationError` if that configuration has no usable calibrated noise.
    """
    try:
        cal = load_calibration(calibration_dir)
        entry = cal.entry(model, integrator, update_rate)
        if entry is None or entry.diverged:
            why = 'diverged in tuning: ' + entry.message if entry else 'not calibrated'
            raise CalibrationError(f'{calibration_dir}: {config_key(model, integrator, update_rate)} '
                                   f'{why}')
        return resolve_config({'model': model, 'integrator': integrator,
                               'update_rate': float(update_rate)}, (), cal).config
    except (CalibrationFileError, ConfigurationRefused) as exc:
        raise CalibrationError(str(exc)) from None


__all__ = ['BadBagError', 'CALIBRATE_PARAMS', 'CalibrationError', 'PipelineResult',
           'calibrated_config', 'parse_steps', 'run_pipeline']

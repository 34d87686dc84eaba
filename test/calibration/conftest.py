"""Synthetic calibration data with known parameters, for the calibration tests.

The platform is simulated at 10 kHz (ten times the fits' simulation rate), driven
by alternating unipolar sines much faster than the paper's 0.1 Hz so that a few seconds
excite the dynamics; the camera adds the simulator's noise levels (20 um, 1.5 mrad, 30 um).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from tplatform_core.model import full_h, load_platform
from tplatform_core.model.platform_params import PlatformParams

ROOT = Path(__file__).resolve().parents[2]
APPENDIX = ROOT / 'config' / 'platform' / 'paper_appendix.yaml'
TS = 1e-4
FRAME_RATE = 120.0
CAMERA_SIGMA = np.array([20e-6, 20e-6, 1.5e-3])
LENGTH_SIGMA = 30e-6
EXCITATION_MS = 0.5 * 100.0 ** 2     # mean square of the 100 V sensing sine [V^2]


@dataclass
class Experiment:
    """A simulated run: true states, inputs and camera frames (SI, times in s)."""

    params: PlatformParams
    t: np.ndarray            # (N,) sample times
    drive: np.ndarray        # (N, 2) drive voltage [V]
    u: np.ndarray            # (N, 2) [V^2] (drive^2 + excitation mean square)
    x: np.ndarray            # (N, 6) true state
    length: np.ndarray       # (N, 2) true l_DE
    t_camera: np.ndarray
    q_camera: np.ndarray        # noisy
    l_cam: np.ndarray        # noisy

    def block_u(self, n: int = 10) -> tuple[np.ndarray, np.ndarray]:
        nb = self.t.size // n
        tb = self.t[: nb * n].reshape(nb, n).mean(axis=1)
        ub = self.u[: nb * n].reshape(nb, n, 2).mean(axis=1)
        return tb, ub


def alternating_sine(t: np.ndarray, frequency: float, peak: float = 2900.0,
                     bias: float = 120.0) -> np.ndarray:
    """DEA 2 in the first half period, DEA 1 in the second, unipolar sines [V]."""
    period = 1.0 / frequency
    phase = np.mod(t, period)
    wave = peak * 0.5 * (1.0 - np.cos(2.0 * np.pi * 2.0 * frequency * phase))
    v = np.zeros((t.size, 2))
    v[:, 1] = np.where(phase < 0.5 * period, wave, 0.0)
    v[:, 0] = np.where(phase >= 0.5 * period, wave, 0.0)
    return np.maximum(v, bias)


def simulate_experiment(params: PlatformParams, duration: float, frequency: float = 1.0,
                        seed: int = 0, guess=(0.0, 0.0, 0.5)) -> Experiment:
    """Simulate ``params`` for ``duration`` [s] under :func:`alternating_sine` at 10 kHz
    (compiled ROS2 at T_s = 100 us, ten times finer than the fits' 1 ms; its accuracy is
    checked against Radau in test_simulate.py), camera frames with noise."""
    from tplatform_estimation.calibration.simulate import simulate_full
    from tplatform_core.model.statics import minimum_from
    rng = np.random.default_rng(seed)
    p = params.to_array()
    n = int(round(duration / TS))
    t = np.arange(n + 1) * TS
    drive = alternating_sine(t, frequency)
    u = drive ** 2 + EXCITATION_MS
    x0 = np.zeros(6)
    x0[:3] = minimum_from(np.asarray(guess, dtype=float), u[0], p)
    q = np.empty((n + 1, 3))
    U = np.ascontiguousarray(0.5 * (u[:-1] + u[1:]))
    reached = simulate_full(x0, U, p, TS, q)
    assert reached == n + 1, 'synthetic experiment left the workspace'
    xs = np.zeros((n + 1, 6))
    xs[:, :3] = q
    ls = np.empty((n + 1, 2))
    out = np.empty(2)
    for k in range(n + 1):
        full_h(xs[k], p, out)
        ls[k] = out
    t_camera = np.arange(0.0, t[-1], 1.0 / FRAME_RATE)
    q_camera = np.stack([np.interp(t_camera, t, xs[:, c]) for c in range(3)], axis=1)
    l_cam = np.stack([np.interp(t_camera, t, ls[:, j]) for j in range(2)], axis=1)
    q_camera = q_camera + CAMERA_SIGMA * rng.standard_normal(q_camera.shape)
    l_cam = l_cam + LENGTH_SIGMA * rng.standard_normal(l_cam.shape)
    return Experiment(params, t, drive, u, xs, ls, t_camera, q_camera, l_cam)


@pytest.fixture(scope='session')
def appendix() -> PlatformParams:
    return load_platform(APPENDIX)


@pytest.fixture(scope='session')
def truth(appendix: PlatformParams) -> PlatformParams:
    """A platform that is not the appendix: the 'unknown' prototype of the tests."""
    c1, c2 = appendix.C
    return appendix.replace(C=((c1[0] * 1.05, c1[1], c1[2]), (c2[0] * 0.95, c2[1], c2[2])),
                            b_top=5.3e-3, eta=(22e3, 17e3), l_cr=(2.6e-3, 2.2e-3),
                            a=(5.4e-3, 5.1e-3), w=(9.5e-3, 9.8e-3))


@pytest.fixture(scope='session')
def experiment(truth: PlatformParams) -> Experiment:
    return simulate_experiment(truth, 3.0, frequency=1.0, seed=3)


@pytest.fixture(scope='session')
def sim():
    return simulate_experiment


def rms(x: np.ndarray, axis=0) -> np.ndarray:
    return np.sqrt(np.mean(np.asarray(x) ** 2, axis=axis))


@pytest.fixture(scope='session')
def degrees():
    return math.degrees


# -- synthetic bags -------------------------------------------------------------------------
def electrical_samples(experiment: Experiment, *, excitation: bool = True, seed: int = 0):
    """10 kHz monitor samples (2, N) of both DEAs for an experiment: series RC with the
    simulator's C = 2 gamma_e l_DE (coreless roll), drive + 100 V / 1 kHz excitation."""
    from tplatform_estimation.rls import synthetic
    p = experiment.params
    gamma = [math.pi * (p.R_o[j] ** 2 - p.R_i[j] ** 2) * p.alpha_e[j] * p.epsilon_0
             * p.epsilon_r[j] / (2.0 * p.L_3[j] ** 2) for j in range(2)]
    t, l, v = experiment.t, experiment.length, experiment.drive

    def chan(j):
        return synthetic.ChannelSpec(
            capacitance=lambda tt, j=j: 2.0 * gamma[j] * np.interp(tt, t, l[:, j]),
            drive=lambda tt, j=j: np.interp(tt, t, v[:, j]),
            excitation_on=synthetic.constant(1.0 if excitation else 0.0))

    rec = synthetic.simulate(t[-1], (chan(0), chan(1)), seed=seed, substeps=10)
    return rec.t, rec.voltage, rec.current, rec.drive


def write_bag(path: Path, t: np.ndarray, v: np.ndarray, i: np.ndarray, drive: np.ndarray,
              t_camera: np.ndarray | None, q_camera: np.ndarray | None, l_cam: np.ndarray | None,
              block: int = 10) -> Path:
    """A rosbag2 with the simulator's topics from arrays (t [s] from 0, SI values)."""
    from tplatform_core.topics import APPLIED_VOLTAGE_TOPIC, ELECTRICAL_TOPIC, GROUND_TRUTH_TOPIC
    from tplatform_core.bagio import (CAMERA_MEASUREMENT, ELECTRICAL_SAMPLES, VOLTAGE_COMMAND,
                                      BagWriter, header_msg)
    nb = t.size // block
    with BagWriter(path) as bag:
        st = bag.store
        bag.add_topic(ELECTRICAL_TOPIC, ELECTRICAL_SAMPLES, sensor_data=True)
        bag.add_topic(APPLIED_VOLTAGE_TOPIC, VOLTAGE_COMMAND, sensor_data=True)
        if t_camera is not None:
            bag.add_topic(GROUND_TRUTH_TOPIC, CAMERA_MEASUREMENT, sensor_data=True)
        es, vc, cm = st.types[ELECTRICAL_SAMPLES], st.types[VOLTAGE_COMMAND], \
            st.types[CAMERA_MEASUREMENT]
        frame = 0
        for k in range(nb):
            s = slice(k * block, (k + 1) * block)
            stamp = int(round(t[k * block] * 1e9))
            ready = stamp + int(round(block * TS * 1e9))
            while t_camera is not None and frame < t_camera.size and t_camera[frame] * 1e9 <= stamp:
                fs = int(round(t_camera[frame] * 1e9))
                bag.write(GROUND_TRUTH_TOPIC, cm(header=header_msg(fs, 'tplatform_base', st),
                                                 q=np.ascontiguousarray(q_camera[frame], float),
                                                 length=np.ascontiguousarray(l_cam[frame], float)), fs)
                frame += 1
            bag.write(ELECTRICAL_TOPIC, es(header=header_msg(stamp, '', st), sample_period=TS,
                                           first_sequence=np.uint64(k * block),
                                           voltage_1=v[0, s].copy(), current_1=i[0, s].copy(),
                                           voltage_2=v[1, s].copy(), current_2=i[1, s].copy()),
                      ready)
            bag.write(APPLIED_VOLTAGE_TOPIC, vc(header=header_msg(stamp, '', st),
                                                voltage=np.ascontiguousarray(drive[:, k * block], float)),
                      ready)
    return path


def write_experiment_bag(path: Path, experiment: Experiment, *, camera: bool = True,
                         excitation: bool = True) -> Path:
    t, v, i, drive = electrical_samples(experiment, excitation=excitation)
    return write_bag(path, t, v, i, drive, experiment.t_camera if camera else None,
                     experiment.q_camera, experiment.l_cam)


@pytest.fixture(scope='session')
def experiment_bag(experiment: Experiment, tmp_path_factory) -> Path:
    return write_experiment_bag(tmp_path_factory.mktemp('bags') / 'synthetic_sine', experiment)


#: Bag checks for the short synthetic recordings of these tests (3 s, alpha range ~2 deg).
SHORT_BAG_CHECKS = {'min_duration': 2.0, 'min_frames': 100, 'min_alpha_span': 0.5}


@pytest.fixture(scope='session')
def short_checks() -> dict:
    return dict(SHORT_BAG_CHECKS)


@pytest.fixture(scope='session')
def synth():
    """The synthetic-data helpers of this folder (test modules cannot import conftest by
    name in importlib mode)."""
    from types import SimpleNamespace
    return SimpleNamespace(TS=TS, electrical_samples=electrical_samples, write_bag=write_bag,
                           write_experiment_bag=write_experiment_bag,
                           simulate_experiment=simulate_experiment)

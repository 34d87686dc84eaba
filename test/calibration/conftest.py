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

from tplatform_estimation.model import full_h, load_platform
from tplatform_estimation.model.platform_params import PlatformParams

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
    t_cam: np.ndarray
    q_cam: np.ndarray        # noisy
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
    from tplatform_estimation.model.statics import minimum_from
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
    t_cam = np.arange(0.0, t[-1], 1.0 / FRAME_RATE)
    q_cam = np.stack([np.interp(t_cam, t, xs[:, c]) for c in range(3)], axis=1)
    l_cam = np.stack([np.interp(t_cam, t, ls[:, j]) for j in range(2)], axis=1)
    q_cam = q_cam + CAMERA_SIGMA * rng.standard_normal(q_cam.shape)
    l_cam = l_cam + LENGTH_SIGMA * rng.standard_normal(l_cam.shape)
    return Experiment(params, t, drive, u, xs, ls, t_cam, q_cam, l_cam)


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

"""Built-in drive and push profiles, shaped like the paper's experiments (Fig. 5, Fig. 7 (a)-(d)).

Each scenario gives, at sample times t [s] from its start, the drive set-point of
both amplifiers [V] (the sensing excitation is added by the driver) and the
external generalized force on the top plate w = [F_x [N], F_y [N], tau [N m]].
Voltage transitions are smooth (raised cosine), and no profile is faster than the
driver's slew limit, so the built-in profiles are never rate limited.

Actuator 1 sits at x < 0 (left), actuator 2 at x > 0 (right), eq. (2). The
platform starts right-deflected (the paper's calibration run, Section V-B);
elongating the right-hand DEA 2 pushes it over to the left, so every profile
begins with DEA 2.

No rclpy; all functions are vectorised over ``t`` (numpy).
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tplatform_hw_sim.parameters import SCENARIOS

#: Duration of one pass of each profile [s]; external runs forever.
DURATIONS: dict[str, float] = {
    'sine': 40.0,            # two alternating cycles of 0.1 Hz (Fig. 5)
    'modulated_sine': 40.0,  # 0.2 Hz alternating half-waves, amplitude modulated (Fig. 7 (a))
    'steps': 34.0,           # 2 s rest + 8 holds of 4 s (Fig. 7 (b))
    'stairs': 34.0,          # 2 s rest + 2 x (4 stairs up, 4 down) of 2 s (Fig. 7 (c))
    'manual_pushing': 30.0,  # no drive, seven pushes by hand (Fig. 7 (d))
    'external': float('inf'),
}

#: Rise time of a smooth voltage transition [s]: 2.9 kV in 50 ms peaks at 91 kV/s (< 100 kV/s).
TRANSITION_TIME = 0.05


@dataclass(frozen=True)
class ScenarioShape:
    """The scalars a profile needs: peak drive [V], push peak [N] and push lever [m]."""

    peak_voltage: float = 2900.0
    push_force_peak: float = 0.1
    push_lever: float = 0.01


def _smooth_levels(t: np.ndarray, start: float, hold: float, levels: Sequence[float],
                   rise: float = TRANSITION_TIME) -> np.ndarray:
    """Piecewise-constant ``levels`` (one per ``hold`` s from ``start``), joined by raised cosines."""
    out = np.zeros_like(t)
    previous = 0.0
    for n, level in enumerate(levels):
        t0 = start + n * hold
        tau = np.clip((t - t0) / rise, 0.0, 1.0)
        out += (level - previous) * 0.5 * (1.0 - np.cos(np.pi * tau))
        previous = level
    return out


def _sine(t: np.ndarray, shape: ScenarioShape) -> np.ndarray:
    # Unipolar 0.1 Hz sines, alternating: DEA 2 in [0, 10) s, DEA 1 in [10, 20) s, repeated.
    phase = np.mod(t, 20.0)
    wave = shape.peak_voltage * 0.5 * (1.0 - np.cos(2.0 * np.pi * 0.1 * phase))
    drive = np.zeros((t.size, 2))
    drive[:, 1] = np.where(phase < 10.0, wave, 0.0)
    drive[:, 0] = np.where(phase >= 10.0, wave, 0.0)
    return drive


def _modulated_sine(t: np.ndarray, shape: ScenarioShape) -> np.ndarray:
    # Alternating unipolar half-waves at 0.2 Hz whose amplitude is modulated by a 0.025 Hz
    # cosine between 100 % and 40 % of the peak: the snap-through threshold is crossed in
    # some cycles and not in others.
    phase = np.mod(t, 10.0)
    envelope = 0.7 + 0.3 * np.cos(2.0 * np.pi * t / 40.0)
    wave = shape.peak_voltage * envelope * 0.5 * (1.0 - np.cos(2.0 * np.pi * 0.2 * phase))
    drive = np.zeros((t.size, 2))
    drive[:, 1] = np.where(phase < 5.0, wave, 0.0)
    drive[:, 0] = np.where(phase >= 5.0, wave, 0.0)
    return drive


def _steps(t: np.ndarray, shape: ScenarioShape) -> np.ndarray:
    v = shape.peak_voltage
    drive = np.zeros((t.size, 2))
    # holds of 4 s after 2 s rest: DEA2 full, off, DEA1 full, off, DEA2 75 %, off, DEA1 75 %, off
    drive[:, 1] = _smooth_levels(t, 2.0, 4.0, [v, 0, 0, 0, 0.75 * v, 0, 0, 0])
    drive[:, 0] = _smooth_levels(t, 2.0, 4.0, [0, 0, v, 0, 0, 0, 0.75 * v, 0])
    return drive


def _stairs(t: np.ndarray, shape: ScenarioShape) -> np.ndarray:
    v = shape.peak_voltage
    up_down = [0.25 * v, 0.5 * v, 0.75 * v, v, 0.75 * v, 0.5 * v, 0.25 * v, 0.0]
    drive = np.zeros((t.size, 2))
    drive[:, 1] = _smooth_levels(t, 2.0, 2.0, up_down + [0.0] * 8)
    drive[:, 0] = _smooth_levels(t, 2.0, 2.0, [0.0] * 8 + up_down)
    return drive


#: Pushes of manual_pushing: (start [s], duration [s], signed fraction of the peak force).
PUSHES: tuple[tuple[float, float, float], ...] = (
    (2.0, 2.0, 1.0), (6.0, 2.0, -1.0), (10.0, 1.5, 0.6), (13.0, 3.0, -0.8),
    (18.0, 1.0, 1.0), (21.0, 2.5, -0.5), (25.0, 2.0, 0.8))


def push_force(t: np.ndarray, shape: ScenarioShape) -> np.ndarray:
    """w(t) of manual_pushing: sin^2 force pulses F_x, torque -lever F_x, F_y = 0 (N, N, N m)."""
    fx = np.zeros_like(t)
    for start, duration, fraction in PUSHES:
        tau = np.clip((t - start) / duration, 0.0, 1.0)
        fx += fraction * shape.push_force_peak * np.sin(np.pi * tau) ** 2
    w = np.zeros((t.size, 3))
    w[:, 0] = fx
    w[:, 2] = -shape.push_lever * fx
    return w


def scenario_inputs(name: str, t: np.ndarray, shape: ScenarioShape, *, repeat: bool = False
                    ) -> tuple[np.ndarray, np.ndarray]:
    """(drive (n, 2) [V], w (n, 3) [N, N, N m]) of scenario ``name`` at times ``t`` [s] from its start.

    ``repeat`` wraps ``t`` into one pass; otherwise the profile holds its end values
    (all zero). ``external`` gives zeros: its drive comes from voltage_command.
    """
    if name not in SCENARIOS:
        raise ValueError(f"unknown scenario {name!r} (known: {', '.join(SCENARIOS)})")
    t = np.asarray(t, dtype=np.float64)
    duration = DURATIONS[name]
    if np.isfinite(duration):
        t = np.mod(t, duration) if repeat else np.minimum(t, duration)
    w = np.zeros((t.size, 3))
    if name == 'sine':
        drive = _sine(t, shape)
    elif name == 'modulated_sine':
        drive = _modulated_sine(t, shape)
    elif name == 'steps':
        drive = _steps(t, shape)
    elif name == 'stairs':
        drive = _stairs(t, shape)
    elif name == 'manual_pushing':
        drive = np.zeros((t.size, 2))
        w = push_force(t, shape)
    else:
        drive = np.zeros((t.size, 2))
    if np.isfinite(duration) and not repeat:
        drive[t >= duration] = 0.0
        w[t >= duration] = 0.0
    return drive, w

"""Synthetic electrical data for testing and benchmarking the RLS estimator.

Each actuator is a series RC circuit (the model behind eq. (18)) with known, time-varying
C(t) and R(t), driven by a low-frequency drive voltage plus the sensing excitation
(f_e = 1 kHz, +-100 V, Section V-B). The charge q obeys dq/dt = (v(t) - q/C(t)) / R(t);
it is integrated exactly over each sub-step (``substeps`` per sample period) for R and C
frozen over the sub-step, a drive linear over it and the excitation sinusoid itself
(closed-form particular solutions), so with constant R and C the current is the analytic
RC response to rounding. The capacitor voltage is q/C, so a changing capacitance produces
the physical current v dC/dt as well (C frozen per sub-step: that part within ~0.5 % at
20 sub-steps; it is ~1e-2 of the excitation current). The excitation switches (``excitation_on``) at
sub-step boundaries. The monitors add white noise and round to their ADC
step (quantisation).

Typical values, from the paper's appendix geometry: a rolled DEA of outer radius
R_o = 1.58 mm, inner radius 0, axial length L_1 = 25.61 mm, membrane thickness
L_3 = 50 um (two stacked layers wound together: all membrane between opposite
electrodes), eps_r = 2.8, active-area ratio alpha_e = 0.58 has

    C_0 = alpha_e eps_0 eps_r pi (R_o^2 - R_i^2) L_1 / L_3^2 = 1.155 nF   (= 2 gamma_e L_1, eq. (11))

undeformed; stretched axially by lambda at constant volume with thickness and
circumference contracting alike (t = L_3 / sqrt(lambda)), C = C_0 lambda, i.e. about
1.71 nF at the working length l_DE ~ 37.9 mm. With R = 15 kOhm, tau = RC ~ 26 us.

No rclpy here.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numba import njit

EPSILON_0 = 8.854187817e-12  # vacuum permittivity [F/m]

TimeFunction = Callable[[np.ndarray], np.ndarray]


def rolled_dea_capacitance(stretch: float | np.ndarray = 1.0, *, outer_radius: float = 1.58e-3,
                           inner_radius: float = 0.0, length: float = 25.61e-3,
                           thickness: float = 50.0e-6, epsilon_r: float = 2.8,
                           electrode_ratio: float = 0.58) -> float | np.ndarray:
    """Capacitance [F] of a rolled DEA at axial stretch ``stretch`` [-] (geometry in m).

    C = alpha_e eps_0 eps_r Omega / L_3^2 * lambda with Omega = pi (R_o^2 - R_i^2) L_1.
    Defaults: the paper's appendix (1.155 nF at lambda = 1)."""
    volume = math.pi * (outer_radius ** 2 - inner_radius ** 2) * length
    return electrode_ratio * EPSILON_0 * epsilon_r * volume / thickness ** 2 * np.asarray(stretch)


#: Working-point capacitance of a paper-geometry actuator at l_DE = 37.88 mm [F].
NOMINAL_CAPACITANCE = float(rolled_dea_capacitance(37.884e-3 / 25.61e-3))
#: A series electrode resistance in the range of carbon-powder electrodes [Ohm].
NOMINAL_RESISTANCE = 15.0e3


def constant(value: float) -> TimeFunction:
    """A time function that is ``value`` everywhere."""
    return lambda t: np.full_like(t, value, dtype=float)


def sinusoid(mean: float, amplitude: float, frequency: float, phase: float = 0.0) -> TimeFunction:
    """mean + amplitude sin(2 pi frequency t + phase)."""
    return lambda t: mean + amplitude * np.sin(2.0 * math.pi * frequency * t + phase)


def step(before: float, after: float, at: float) -> TimeFunction:
    """``before`` for t < at, ``after`` from then on."""
    return lambda t: np.where(t < at, before, after).astype(float)


@dataclass
class ChannelSpec:
    """True circuit and drive of one actuator; functions of time t [s] (arrays)."""

    capacitance: TimeFunction = field(default_factory=lambda: constant(NOMINAL_CAPACITANCE))  # [F]
    resistance: TimeFunction = field(default_factory=lambda: constant(NOMINAL_RESISTANCE))    # [Ohm]
    drive: TimeFunction = field(default_factory=lambda: constant(1500.0))                      # [V]
    # 1 where the excitation is on, 0 where off (values in between scale it).
    excitation_on: TimeFunction = field(default_factory=lambda: constant(1.0))
    excitation_phase: float = 0.0   # [rad]


@dataclass
class MonitorSpec:
    """Voltage and current monitors: white noise (RMS) and ADC step. Defaults: 16-bit ADCs
    over 0..4 kV and +-5 mA, noise of a few LSB."""

    voltage_noise: float = 0.3       # [V RMS]
    current_noise: float = 2.0e-6    # [A RMS]
    voltage_lsb: float = 4000.0 / 65536   # [V]
    current_lsb: float = 10.0e-3 / 65536  # [A]


@dataclass
class SyntheticRecording:
    """Sampled data: t (n,) [s]; voltage, current (2, n) measured [V], [A]; the truth
    capacitance, resistance (2, n) [F], [Ohm], drive (2, n) [V], excitation_on (2, n)."""

    sample_period: float
    t: np.ndarray
    voltage: np.ndarray
    current: np.ndarray
    capacitance: np.ndarray
    resistance: np.ndarray
    drive: np.ndarray
    excitation_on: np.ndarray
    true_voltage: np.ndarray
    true_current: np.ndarray


@njit(cache=True)
def _integrate_rc(drive: np.ndarray, amp: np.ndarray, sin_t: np.ndarray, cos_t: np.ndarray,
                  c_fine: np.ndarray, r_fine: np.ndarray, h: float, omega: float,
                  substeps: int, i_out: np.ndarray) -> None:
    """Exact steps of dq/dt = (v - q/C)/R on the fine grid for
    v(t) = drive(t) + amp * sin(omega t + phase), drive linear and amp, R, C constant over
    each sub-step; the current at every ``substeps``-th point is written to i_out [A].
    sin_t, cos_t: sin/cos(omega t + phase) at the grid points."""
    n_fine = drive.shape[0]
    v0 = drive[0] + amp[0] * sin_t[0]
    q = c_fine[0] * v0          # starts without current (the RC transient dies in ~tau)
    i_out[0] = 0.0
    for m in range(n_fine - 1):
        c = 0.5 * (c_fine[m] + c_fine[m + 1])
        r = 0.5 * (r_fine[m] + r_fine[m + 1])
        tau = r * c
        wt = omega * tau
        a = amp[m]
        slope = (drive[m + 1] - drive[m]) / h
        decay = math.exp(-h / tau)
        # Particular solutions: C (d + s t - s tau) for the linear drive, and
        # C a (sin - omega tau cos) / (1 + (omega tau)^2) for the sinusoid.
        gain = c * a / (1.0 + wt * wt)
        qp0 = c * (drive[m] - slope * tau) + gain * (sin_t[m] - wt * cos_t[m])
        qp1 = c * (drive[m + 1] - slope * tau) + gain * (sin_t[m + 1] - wt * cos_t[m + 1])
        q = qp1 + (q - qp0) * decay
        if (m + 1) % substeps == 0:
            k = (m + 1) // substeps
            v_end = drive[m + 1] + amp[m + 1] * sin_t[m + 1]
            i_out[k] = (v_end - q / c_fine[m + 1]) / r_fine[m + 1]


def simulate(duration: float, channels: tuple[ChannelSpec, ChannelSpec] | None = None, *,
             sample_period: float = 1.0e-4, excitation_frequency: float = 1000.0,
             excitation_amplitude: float = 100.0, monitor: MonitorSpec | None = None,
             substeps: int = 20, seed: int = 0) -> SyntheticRecording:
    """Simulate both actuators for ``duration`` [s] at ``sample_period`` [s].

    The circuit starts with q = C v(0) (no current); the RC transient dies within a few
    tau (tens of microseconds). Deterministic for a given ``seed``."""
    if channels is None:
        channels = (ChannelSpec(), ChannelSpec())
    monitor = monitor or MonitorSpec()
    rng = np.random.default_rng(seed)
    n = int(round(duration / sample_period))
    t = np.arange(n) * sample_period
    h = sample_period / substeps
    t_fine = np.arange((n - 1) * substeps + 1) * h
    shape = (2, n)
    out = {name: np.empty(shape) for name in ('voltage', 'current', 'capacitance', 'resistance',
                                              'drive', 'excitation_on', 'true_voltage',
                                              'true_current')}
    for j, ch in enumerate(channels):
        exc_fine = np.asarray(ch.excitation_on(t_fine), dtype=float)
        theta = 2.0 * math.pi * excitation_frequency * t_fine + ch.excitation_phase
        sin_t, cos_t = np.sin(theta), np.cos(theta)
        drive_fine = np.asarray(ch.drive(t_fine), dtype=float)
        amp_fine = excitation_amplitude * exc_fine
        c_fine = np.asarray(ch.capacitance(t_fine), dtype=float)
        r_fine = np.asarray(ch.resistance(t_fine), dtype=float)
        i_true = np.empty(n)
        _integrate_rc(drive_fine, amp_fine, sin_t, cos_t, c_fine, r_fine, h,
                      2.0 * math.pi * excitation_frequency, substeps, i_true)
        v_true = (drive_fine + amp_fine * sin_t)[::substeps]
        v_meas = v_true + monitor.voltage_noise * rng.standard_normal(n)
        i_meas = i_true + monitor.current_noise * rng.standard_normal(n)
        if monitor.voltage_lsb > 0:
            v_meas = np.round(v_meas / monitor.voltage_lsb) * monitor.voltage_lsb
        if monitor.current_lsb > 0:
            i_meas = np.round(i_meas / monitor.current_lsb) * monitor.current_lsb
        out['voltage'][j] = v_meas
        out['current'][j] = i_meas
        out['capacitance'][j] = c_fine[::substeps]
        out['resistance'][j] = r_fine[::substeps]
        out['drive'][j] = ch.drive(t)
        out['excitation_on'][j] = exc_fine[::substeps]
        out['true_voltage'][j] = v_true
        out['true_current'][j] = i_true
    return SyntheticRecording(sample_period=sample_period, t=t, **out)

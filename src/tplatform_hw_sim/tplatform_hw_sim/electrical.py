"""Electrical side of one amplifier channel: HV amplifier, cable, DEA as a series RC, monitors, ADC.

Circuit of channel j (paper Section IV-A models the DEA as a series RC)::

    amplifier v_a --+-- R_s(l) --+-- C(l, v) --+
                    |            |             |
                  C_cab        R_p = tau_p / C |
                    |            |             |
    ground ---------+------------+-------------+

The current monitor measures the amplifier's output current (cable + DEA), the
voltage monitor its output voltage v_a; both pass a first-order filter and a
16-bit ADC with noise and offset.

Capacitance of a rolled, incompressible DEA
-------------------------------------------
A membrane of thickness t and electrode area A_el has C = eps_0 eps_r A_el / t.
The electrode covers the fraction alpha_e of the membrane area A, and the
membrane volume Omega = A t = pi (R_o^2 - R_i^2) L_1 is conserved
(incompressible), so ``C = eps_0 eps_r alpha_e Omega / t^2``. (In a roll both
faces of every electrode face membrane, so the whole membrane area counts.)
Under an axial stretch lambda = l_DE / L_1 the thickness follows from how the roll
cross-section deforms:

* coreless roll (R_i = 0, as here): the spiral contracts self-similarly, turn
  spacing and turn length shrink by the same factor, so the winding-direction
  stretch equals the thickness stretch, lambda_2 = lambda_3 = lambda^(-1/2)
  (incompressibility lambda lambda_2 lambda_3 = 1). Then t = L_3 lambda^(-1/2),
  A = A_0 lambda^(1/2) and ``C = eps_0 eps_r alpha_e Omega lambda / L_3^2``, i.e.
  **C is proportional to l_DE**: C = 2 gamma_e l_DE with gamma_e of (11). The
  electrostatic force 1/2 v^2 dC/dl = gamma_e v^2 is then exactly the actuation
  term of the model (8), so the simulated circuit and the simulated mechanics are
  energy-consistent;
* winding direction held (a stiff core or a locking circumferential prestretch):
  lambda_2 = 1, t = L_3 / lambda, A = A_0 lambda and C is proportional to l_DE^2.

The simulator uses ``C_geo = s_j 2 gamma_ej L_1j (l_DE / L_1j)^n`` with n = 1 by
default (parameter ``capacitance_stretch_exponent``, 2 for the held case) and a
manufacturing factor s_j. The small, repeatable dependence on the applied
(low-frequency) voltage that the paper reports and compensates with (25) is
modelled as ``C = C_geo (1 + k_v (v_drive / 3 kV)^2)`` (field-dependent
permittivity / electrode contact; phenomenological, k_v = -3 % by default).

Electrode resistance R_s = R_0 (l_DE / L_1)^beta, beta = 2 for a conductor of
fixed volume stretched along its current path. Leakage R_p = tau_p / C: the
dielectric relaxation time tau_p = rho eps_0 eps_r of the membrane does not
depend on geometry, so the leakage scales with the capacitance.

Integration
-----------
Between substeps (h = T_s / electrical_substeps) the circuit is linear with
constant R_s, C, R_p; v_a is a first-order hold (linear in time), and the RC is
stepped exactly for that input (no truncation error for a piecewise-linear v_a).
The state is the charge Q on C, so a change of C between substeps (motion,
voltage dependence) conserves charge and produces the physical v dC/dt current.
The amplifier per substep: first-order approach to its reference
(bandwidth), clipped to the slew rate, then to the current limit (the mean output
current over the substep is linear in the voltage increment, solved exactly),
then to the 0..rating output range.

All kernels are numba ``njit(cache=True)``, allocate nothing and are called once
per sample (by the block kernel of :mod:`tplatform_hw_sim.blocks`).
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from numba import njit

from tplatform_core.model.platform_params import P_INDEX

# -- per-channel parameter vector (row j of a (2, E_SIZE) float64 array) -------------------
E_C_REF = 0        # s_j 2 gamma_ej L_1j: geometric capacitance at l_DE = L_1 [F]
E_L1 = 1           # L_1j [m]
E_CAP_EXP = 2      # n [-]
E_KV = 3           # k_v [-]
E_V_REF = 4        # voltage of the k_v law, 3 kV [V]
E_R0 = 5           # R_0 [Ohm]
E_BETA = 6         # beta [-]
E_TAU_P = 7        # tau_p [s]
E_C_CAB = 8        # C_cab [F]
E_AMP_OMEGA = 9    # 2 pi f_bw of the amplifier [rad/s]
E_SLEW = 10        # slew rate [V/s]
E_I_MAX = 11       # current limit [A]
E_RATING = 12      # output rating [V]
E_EXC_AMP = 13     # excitation amplitude [V] (0 when disabled)
E_EXC_FREQ = 14    # excitation frequency [Hz]
E_VMON_OMEGA = 15  # 2 pi f of the voltage monitor [rad/s]
E_IMON_OMEGA = 16  # 2 pi f of the current monitor [rad/s]
E_VMON_NOISE = 17  # RMS [V]
E_IMON_NOISE = 18  # RMS [A]
E_VMON_OFF = 19    # offset [V]
E_IMON_OFF = 20    # offset [A]
E_V_LSB = 21       # ADC step of the voltage channel [V]
E_I_LSB = 22       # ADC step of the current channel [A]
E_ADC_HALF = 23    # 2^(bits-1) [-]
E_SIZE = 24

# -- per-channel state vector (row j of a (2, S_SIZE) float64 array) -----------------------
S_VA = 0           # amplifier output voltage v_a (= cable voltage) [V]
S_Q = 1            # charge on the DEA capacitance [C]
S_VMON = 2         # voltage monitor filter output [V]
S_IMON = 3         # current monitor filter output [A]
S_DRIVE = 4        # rate-limited drive set-point (before the excitation bias) [V]
S_VC = 5           # capacitor voltage after the last substep [V] (diagnostic)
S_SIZE = 6

# -- counters (int64 array) -----------------------------------------------------------------
K_CURRENT_LIMITED = 0   # substeps in which a channel hit its current limit
K_SLEW_LIMITED = 1      # substeps in which the amplifier slew rate limited
K_OUTPUT_CLIPPED = 2    # substeps whose reference was clipped to 0..rating
K_DRIVE_RATE_LIMITED = 3  # samples whose drive set-point was rate limited
K_ADC_SATURATED = 4     # samples at an ADC rail
K_PLANT_REFINED = 5     # samples whose plant step was refined (fast transient)
K_SIZE = 6


def electrical_params(values: Mapping[str, Any], p: np.ndarray) -> np.ndarray:
    """The (2, E_SIZE) parameter array of both channels from amplifier_sim values and plant ``p``.

    ``p`` is the platform p-vector (``PlatformParams.to_array()``), whose geometry gives
    gamma_e (11) and L_1. Units as in the E_* comments.
    """
    out = np.zeros((2, E_SIZE))
    half = 2.0 ** (int(values['adc_bits']) - 1)
    exc = float(values['excitation_amplitude']) if values['excitation_enabled'] else 0.0
    for j in range(2):
        s = str(j + 1)
        area = math.pi * (p[P_INDEX['R_o_' + s]] ** 2 - p[P_INDEX['R_i_' + s]] ** 2)
        gamma_e = (area * p[P_INDEX['alpha_e_' + s]] * p[P_INDEX['epsilon_0']]
                   * p[P_INDEX['epsilon_r_' + s]] / (2.0 * p[P_INDEX['L_3_' + s]] ** 2))
        l1 = p[P_INDEX['L_1_' + s]]
        row = out[j]
        row[E_C_REF] = values['capacitance_scale'][j] * 2.0 * gamma_e * l1
        row[E_L1] = l1
        row[E_CAP_EXP] = values['capacitance_stretch_exponent']
        row[E_KV] = values['capacitance_voltage_coefficient']
        row[E_V_REF] = 3000.0
        row[E_R0] = values['series_resistance'][j]
        row[E_BETA] = values['resistance_stretch_exponent']
        row[E_TAU_P] = values['leakage_time_constant']
        row[E_C_CAB] = values['cable_capacitance']
        row[E_AMP_OMEGA] = 2.0 * math.pi * values['amplifier_bandwidth']
        row[E_SLEW] = values['amplifier_slew_rate']
        row[E_I_MAX] = values['amplifier_current_limit']
        row[E_RATING] = values['amplifier_rating']
        row[E_EXC_AMP] = exc
        row[E_EXC_FREQ] = values['excitation_frequency']
        row[E_VMON_OMEGA] = 2.0 * math.pi * values['voltage_monitor_bandwidth']
        row[E_IMON_OMEGA] = 2.0 * math.pi * values['current_monitor_bandwidth']
        row[E_VMON_NOISE] = values['voltage_monitor_noise']
        row[E_IMON_NOISE] = values['current_monitor_noise']
        row[E_VMON_OFF] = values['voltage_monitor_offset'][j]
        row[E_IMON_OFF] = values['current_monitor_offset'][j]
        row[E_V_LSB] = values['voltage_adc_full_scale'] / half
        row[E_I_LSB] = values['current_adc_full_scale'] / half
        row[E_ADC_HALF] = half
    return out


@njit(cache=True)
def dea_capacitance(l_de: float, v_drive: float, e: np.ndarray) -> float:
    """C [F] of a DEA of length ``l_de`` [m] under low-frequency voltage ``v_drive`` [V]."""
    lam = l_de / e[E_L1]
    ratio = v_drive / e[E_V_REF]
    return e[E_C_REF] * lam ** e[E_CAP_EXP] * (1.0 + e[E_KV] * ratio * ratio)


@njit(cache=True)
def dea_resistance(l_de: float, e: np.ndarray) -> float:
    """Series electrode resistance R_s [Ohm] at length ``l_de`` [m]."""
    return e[E_R0] * (l_de / e[E_L1]) ** e[E_BETA]


@njit(cache=True)
def foh_weights(x: float) -> tuple[float, float]:
    """(phi_0 / h, phi_1 / h) for x = a h: the exact first-order-hold weights of dv/dt = -a v + b u.

    phi_0 = int_0^h e^{-a(h-s)} ds, phi_1 = int_0^h e^{-a(h-s)} s/h ds; so over one step
    with u linear from u_0 to u_0 + du: v(h) = e^{-x} v(0) + b (u_0 phi_0 + du phi_1).
    A series is used for small x, where the closed forms cancel.
    """
    if x < 1e-4:
        return 1.0 - x / 2.0 + x * x / 6.0, 0.5 - x / 6.0 + x * x / 24.0
    em = math.exp(-x)
    return (1.0 - em) / x, (x - 1.0 + em) / (x * x)


@njit(cache=True)
def rc_coefficients(h: float, c: float, rs: float, rp: float
                    ) -> tuple[float, float, float, float, float, float]:
    """Constants of the exact DEA-branch step over ``h`` [s] (C [F], R_s, R_p [Ohm] held).

    Returns (e^{-a h}, b h phi_0/h, b h phi_1/h, a, b, g) for dv_c/dt = -a v_c + b v_a with
    a = (1/R_s + 1/R_p)/C, b = 1/(R_s C); g = d(mean series current)/d(dv) [A/V].
    """
    a = (1.0 / rs + 1.0 / rp) / c
    b = 1.0 / (rs * c)
    x = a * h
    w0, w1 = foh_weights(x)
    g = (0.5 * h - (0.5 * b * h - b * h * w1) / a) / (rs * h)
    return math.exp(-x), b * h * w0, b * h * w1, a, b, g


@njit(cache=True)
def rc_step(vc0: float, v0: float, dv: float, h: float, rs: float, em: float, k0: float,
            k1: float, a: float, b: float) -> tuple[float, float]:
    """Exact step of the DEA branch for v_a linear from ``v0`` to ``v0 + dv`` [V] over ``h`` [s],
    with the constants of :func:`rc_coefficients`. Returns (v_c at the end [V], mean series
    current over the step [A])."""
    vc1 = em * vc0 + k0 * v0 + k1 * dv
    # int v_c dt from the ODE: a int v_c = b int v_a - (v_c1 - v_c0)
    int_va = h * (v0 + 0.5 * dv)
    int_vc = (b * int_va - (vc1 - vc0)) / a
    return vc1, (int_va - int_vc) / (rs * h)


@njit(cache=True)
def excitation(k_sub: float, h: float, e: np.ndarray) -> float:
    """Sensing excitation [V] at substep index ``k_sub`` (time k_sub h [s]); phase from the integer count."""
    cycles = k_sub * (e[E_EXC_FREQ] * h)
    return e[E_EXC_AMP] * math.sin(2.0 * math.pi * (cycles - math.floor(cycles)))


@njit(cache=True)
def channel_interval(state: np.ndarray, e: np.ndarray, l_de: float, v_applied: float,
                     k_sub0: float, n_sub: int, h: float, counters: np.ndarray) -> float:
    """Advance one channel over one sample interval (``n_sub`` substeps of ``h`` [s]).

    ``v_applied`` [V] is the low-frequency output for the interval (drive with bias), to
    which the excitation is added; ``l_de`` [m] the DEA length (held over the interval);
    ``k_sub0`` the global index of the first substep (excitation phase). Updates ``state``
    (S_* layout) and ``counters`` in place. Returns the mean of v_c^2 over the interval
    [V^2]: the input u_j of the mechanical model (8).
    """
    c = dea_capacitance(l_de, v_applied, e)
    rs = dea_resistance(l_de, e)
    rp = e[E_TAU_P] / c
    em, k0, k1, a, b, g_rc = rc_coefficients(h, c, rs, rp)   # constant over the interval
    c_cab = e[E_C_CAB]
    rating = e[E_RATING]
    i_max = e[E_I_MAX]
    slew_step = e[E_SLEW] * h
    amp_gain = 1.0 - math.exp(-e[E_AMP_OMEGA] * h)
    vmon_gain = 1.0 - math.exp(-e[E_VMON_OMEGA] * h)
    imon_gain = 1.0 - math.exp(-e[E_IMON_OMEGA] * h)
    va = state[S_VA]
    vc = state[S_Q] / c            # charge is conserved when C changes
    vmon = state[S_VMON]
    imon = state[S_IMON]
    u_acc = 0.0
    for m in range(n_sub):
        ref = v_applied + excitation(k_sub0 + m + 1.0, h, e)
        if ref < 0.0:
            ref = 0.0
            counters[K_OUTPUT_CLIPPED] += 1
        elif ref > rating:
            ref = rating
            counters[K_OUTPUT_CLIPPED] += 1
        dv = (ref - va) * amp_gain
        if dv > slew_step:
            dv = slew_step
            counters[K_SLEW_LIMITED] += 1
        elif dv < -slew_step:
            dv = -slew_step
            counters[K_SLEW_LIMITED] += 1
        vc1, i_rc = rc_step(vc, va, dv, h, rs, em, k0, k1, a, b)
        i_out = i_rc + c_cab * dv / h
        if i_out > i_max or i_out < -i_max:
            # mean output current is linear in dv: i(dv') = i(dv) + (g_rc + C_cab/h)(dv' - dv)
            target = i_max if i_out > 0.0 else -i_max
            dv += (target - i_out) / (g_rc + c_cab / h)
            vc1, i_rc = rc_step(vc, va, dv, h, rs, em, k0, k1, a, b)
            i_out = i_rc + c_cab * dv / h
            counters[K_CURRENT_LIMITED] += 1
        va_mean = va + 0.5 * dv
        u_acc += 0.5 * (vc * vc + vc1 * vc1)
        va += dv
        vc = vc1
        vmon += vmon_gain * (va_mean - vmon)
        imon += imon_gain * (i_out - imon)
    state[S_VA] = va
    state[S_Q] = vc * c
    state[S_VC] = vc
    state[S_VMON] = vmon
    state[S_IMON] = imon
    return u_acc / n_sub


@njit(cache=True)
def adc_read(value: float, noise: float, offset: float, lsb: float, half: float,
             counters: np.ndarray) -> float:
    """ADC reading [unit of ``value``]: value + noise + offset, rounded to ``lsb``, clipped to the rails."""
    code = math.floor((value + noise + offset) / lsb + 0.5)
    if code > half - 1.0:
        code = half - 1.0
        counters[K_ADC_SATURATED] += 1
    elif code < -half:
        code = -half
        counters[K_ADC_SATURATED] += 1
    return code * lsb


@njit(cache=True)
def initial_channel_state(state: np.ndarray, e: np.ndarray, l_de: float, v_applied: float) -> None:
    """DC steady state of a channel at low-frequency output ``v_applied`` [V] and length [m]."""
    c = dea_capacitance(l_de, v_applied, e)
    rs = dea_resistance(l_de, e)
    rp = e[E_TAU_P] / c
    vc = v_applied * rp / (rs + rp)
    state[S_VA] = v_applied
    state[S_Q] = vc * c
    state[S_VC] = vc
    state[S_VMON] = v_applied
    state[S_IMON] = v_applied / (rs + rp)
    state[S_DRIVE] = 0.0

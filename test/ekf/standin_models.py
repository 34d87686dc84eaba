"""Small njit stand-in models with the EKF kernel signatures (tests only).

* ``oscillator``: two coupled damped masses, linear, so the continuous-discrete
  Kalman filter is known exactly (Van Loan discretisation).
* ``pendulum``: a damped driven pendulum observed through the tip position, nonlinear.

Both have the signatures ``f(x, u, w, p, out)``, ``A(x, u, w, p, out)``,
``h(x, p, out)``, ``C(x, p, out)`` with u of length 2 and two outputs.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

# oscillator parameters p = [k1, k2, k12, d1, d2, b1, b2]
OSC_P = np.array([40.0, 25.0, 10.0, 0.8, 0.5, 1.0, 0.7])


@njit(cache=True)
def osc_f(x, u, w, p, out):
    k1, k2, k12, d1, d2, b1, b2 = p[0], p[1], p[2], p[3], p[4], p[5], p[6]
    out[0] = x[2]
    out[1] = x[3]
    out[2] = -k1 * x[0] - k12 * (x[0] - x[1]) - d1 * x[2] + b1 * u[0] + w[0]
    out[3] = -k2 * x[1] - k12 * (x[1] - x[0]) - d2 * x[3] + b2 * u[1] + w[1]


@njit(cache=True)
def osc_A(x, u, w, p, out):
    k1, k2, k12, d1, d2 = p[0], p[1], p[2], p[3], p[4]
    out[:, :] = 0.0
    out[0, 2] = 1.0
    out[1, 3] = 1.0
    out[2, 0] = -k1 - k12
    out[2, 1] = k12
    out[2, 2] = -d1
    out[3, 0] = k12
    out[3, 1] = -k2 - k12
    out[3, 3] = -d2


@njit(cache=True)
def osc_h(x, p, out):
    out[0] = x[0]
    out[1] = x[0] + x[1]


@njit(cache=True)
def osc_C(x, p, out):
    out[:, :] = 0.0
    out[0, 0] = 1.0
    out[1, 0] = 1.0
    out[1, 1] = 1.0


def osc_matrices(p=OSC_P):
    """(A, B, Cm) of the oscillator as numpy arrays."""
    A = np.zeros((4, 4))
    osc_A(np.zeros(4), np.zeros(2), np.zeros(3), p, A)
    B = np.zeros((4, 2))
    B[2, 0] = p[5]
    B[3, 1] = p[6]
    Cm = np.zeros((2, 4))
    osc_C(np.zeros(4), p, Cm)
    return A, B, Cm


# pendulum parameters p = [g/L, damping, gain, L]
PEND_P = np.array([9.81 / 0.5, 0.3, 2.0, 0.5])


@njit(cache=True)
def pend_f(x, u, w, p, out):
    out[0] = x[1]
    out[1] = -p[0] * math.sin(x[0]) - p[1] * x[1] + p[2] * (u[0] - u[1]) + w[2]


@njit(cache=True)
def pend_A(x, u, w, p, out):
    out[0, 0] = 0.0
    out[0, 1] = 1.0
    out[1, 0] = -p[0] * math.cos(x[0])
    out[1, 1] = -p[1]


@njit(cache=True)
def pend_h(x, p, out):
    out[0] = p[3] * math.sin(x[0])
    out[1] = -p[3] * math.cos(x[0])


@njit(cache=True)
def pend_C(x, p, out):
    out[0, 0] = p[3] * math.cos(x[0])
    out[0, 1] = 0.0
    out[1, 0] = p[3] * math.sin(x[0])
    out[1, 1] = 0.0


@njit(cache=True)
def pend_f_fragile(x, u, w, p, out):
    """The pendulum, but dividing by zero (Python error model: raises) for |theta| > 3 rad,
    like a generated model kernel evaluated at a diverged state."""
    if abs(x[0]) > 3.0:
        raise ZeroDivisionError('division by zero')
    pend_f(x, u, w, p, out)


def pend_kinematic(z, guess=None):
    """Purely kinematic inversion of the pendulum output: theta = atan2(z0, -z1), rate 0."""
    if not np.all(np.isfinite(z)):
        return None
    return np.array([math.atan2(z[0], -z[1]), 0.0])


def pend_truth(t, theta_amp=0.8, freq=0.7):
    """A smooth reference trajectory (theta, theta_dot) and its outputs."""
    w = 2 * np.pi * freq
    theta = theta_amp * np.sin(w * t)
    theta_dot = theta_amp * w * np.cos(w * t)
    z = np.stack([PEND_P[3] * np.sin(theta), -PEND_P[3] * np.cos(theta)], 1)
    return theta, theta_dot, z

"""The reference values of shared/notes/model-check-values.md (two independent implementations)
reproduced by the generated kernels, appendix values as printed, SI units."""
import math

import numpy as np
import pytest

from tplatform_core import model
from tplatform_core.model import statics


def test_actuator_lengths_at_zero(appendix):
    p = appendix.to_array()
    out = np.empty(2)
    model.l_DE(np.zeros(3), p, out)
    assert out == pytest.approx([37.884e-3, 39.264e-3], abs=1e-6)
    # 43.364 mm each before subtracting 2 l_cr
    assert out + 2 * np.array(appendix.l_cr) == pytest.approx([43.364e-3] * 2, abs=1e-6)


def test_electrostatic_gain(appendix):
    out = np.empty(2)
    model.electrostatic_gain(appendix.to_array(), out)
    assert out == pytest.approx([2.2544e-8] * 2, rel=1e-4)
    assert out * 2900.0 ** 2 == pytest.approx([0.190] * 2, abs=1e-3)      # N at 2.9 kV


def test_actuator_tensions_and_moment_at_zero(appendix):
    p = appendix.to_array()
    q = np.zeros(3)
    J = np.empty((2, 3))
    model.actuation_jacobian(q, p, J)
    grad_de = np.empty(3)
    h = 1e-7
    tensions = []
    # Tension = dV_DE/dl_DEj: vary l_DEj alone through l_cr_j (l_DE = |p - d| - 2 l_cr),
    # by +-h, i.e. l_cr_j by -+h/2.
    for j in range(2):
        lo, hi = list(appendix.l_cr), list(appendix.l_cr)
        lo[j] += h / 2
        hi[j] -= h / 2
        parts_lo, parts_hi = np.empty(3), np.empty(3)
        model.potential_parts(q, appendix.replace(l_cr=tuple(lo)).to_array(), parts_lo)
        model.potential_parts(q, appendix.replace(l_cr=tuple(hi)).to_array(), parts_hi)
        tensions.append((parts_hi[2] - parts_lo[2]) / (2 * h))
    assert tensions == pytest.approx([6.83, 6.28], abs=0.01)
    model.potential_grad(q, p, grad_de)
    assert grad_de == pytest.approx([-5.594e-2, 13.163, -5.609e-3], rel=1e-3)
    # net moment of the DEA forces about the plate: -dV/dalpha minus the beam part is +5.6 N mm
    moment = -(tensions[0] * J[0, 2] + tensions[1] * J[1, 2])
    assert moment == pytest.approx(5.6e-3, abs=0.05e-3)


@pytest.mark.parametrize('u, expected', [
    ([0.0, 0.0], (-11.961, -2.953, 29.82)),
    ([2900.0 ** 2, 0.0], (-11.087, -2.400, 26.35)),
    ([0.0, 2900.0 ** 2], (-12.153, -3.079, 30.70)),
])
def test_single_stable_equilibrium_as_printed(appendix, u, expected):
    eqs = statics.find_equilibria(u, appendix.to_array())
    assert len(eqs) == 1 and eqs[0].stable            # no other equilibrium in [-75, 75] deg
    qx, qy, alpha = eqs[0].q
    assert (qx * 1e3, qy * 1e3, math.degrees(alpha)) == pytest.approx(expected, abs=2e-3)


def test_vertical_beam_force_at_equilibrium(appendix):
    p = appendix.to_array()
    q = statics.find_equilibria([0.0, 0.0], p)[0].q
    assert model.beam_vertical_force(q, p) == pytest.approx(-11.8, abs=0.05)


@pytest.mark.parametrize('donor, alpha_deg', [(0, 29.5), (1, 7.9)])
def test_sensitivity_to_actuator_parameters(appendix, donor, alpha_deg):
    """Both actuators given actuator `donor`'s parameters: bistable at +-alpha."""
    row = appendix.C[donor]
    sym = appendix.replace(l_cr=(appendix.l_cr[donor],) * 2, C=(row, row))
    stable = [e for e in statics.find_equilibria([0.0, 0.0], sym.to_array()) if e.stable]
    assert [math.degrees(e.q[2]) for e in stable] == pytest.approx([-alpha_deg, alpha_deg], abs=0.05)


def test_normalised_beam_load_at_equilibrium(appendix):
    p = appendix.to_array()
    q = statics.find_equilibria([0.0, 0.0], p)[0].q
    tau = model.beam_vertical_force(q, p)
    assert tau * appendix.l_b ** 2 / (appendix.E * appendix.I) == pytest.approx(-45, abs=1.5)

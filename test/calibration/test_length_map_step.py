"""Step 1: the RLS over the bag and the fit of (25) recover a known length map."""
from __future__ import annotations

import numpy as np

from tplatform_estimation.calibration.bagdata import CalibrationData
from tplatform_estimation.calibration.length_map_step import fit_length_map_step
from tplatform_estimation.rls import synthetic

#: The known map (25), scaled: l = sum_mn P[m, n] (C / 1 nF)^m (v / 1 kV)^n [m]
P_TRUE = np.array([[[2.0e-3, 1.0e-4, -2.0e-5, 3.0e-6], [2.1e-2, 0.0, -4.0e-4, 5.0e-5]],
                   [[1.5e-3, -2.0e-4, 0.0, 1.0e-6], [2.2e-2, 1.0e-4, -3.0e-4, 0.0]]])


def _map(j, c, u):
    p = P_TRUE[j]
    return sum(p[m, n] * c ** m * u ** n for m in range(2) for n in range(4))


def _data(duration=3.0, seed=0):
    """l(t), v(t) per actuator; C(t) inverted from the known map; RC samples by the RLS
    package's synthetic generator; camera lengths at 120 fps with 30 um noise."""
    rng = np.random.default_rng(seed)

    def length(j):
        return lambda t: 0.038 + 0.002 * np.sin(2 * np.pi * 0.7 * t + j)

    def drive(j):
        return lambda t: 1500.0 + 1300.0 * np.sin(2 * np.pi * 0.5 * t + j * np.pi / 2)

    def cap(j):
        def c(t):
            u = drive(j)(t) / 1e3
            a = sum(P_TRUE[j, 0, n] * u ** n for n in range(4))
            b = sum(P_TRUE[j, 1, n] * u ** n for n in range(4))
            return 1e-9 * (length(j)(t) - a) / b
        return c

    chans = tuple(synthetic.ChannelSpec(capacitance=cap(j), drive=drive(j)) for j in range(2))
    rec = synthetic.simulate(duration, chans, seed=seed, substeps=10)
    n = 10
    nb = rec.t.size // n
    t_camera = np.arange(0.0, rec.t[nb * n - 1], 1.0 / 120.0)
    l_cam = np.stack([length(j)(t_camera) for j in range(2)], axis=1)
    l_cam += 30e-6 * rng.standard_normal(l_cam.shape)
    data = CalibrationData(
        name='synthetic', path=None, digest='0' * 64, t0_ns=0, sample_period=1e-4,
        block_size=n, t_block=rec.t[: nb * n: n], first_sequence=np.arange(nb) * n,
        t_sample=rec.t[: nb * n], v=rec.voltage[:, : nb * n], i=rec.current[:, : nb * n],
        t_applied=rec.t[: nb * n: n], v_applied=rec.drive[:, : nb * n: n].T,
        t_camera=t_camera, q_camera=np.zeros((t_camera.size, 3)), l_camera=l_cam)
    return data, length, drive


def test_length_map_is_recovered():
    """Over the range of the data the fitted map is within 20 um RMS of the known one, and
    the residual against the camera is the camera's noise plus the RLS's (< 60 um)."""
    data, length, drive = _data()
    res = fit_length_map_step(data)
    assert np.all(res.signals.valid_fraction > 0.99)
    assert np.all(res.residual_rms < 60e-6), res.residual_rms
    t = np.linspace(0.5, 2.9, 200)
    for j in range(2):
        u = drive(j)(t)
        c_true = 1e-9 * (length(j)(t) - sum(P_TRUE[j, 0, n] * (u / 1e3) ** n
                                           for n in range(4))) / sum(
            P_TRUE[j, 1, n] * (u / 1e3) ** n for n in range(4))
        err = res.length_map.evaluate(j, c_true, u) - length(j)(t)
        assert np.sqrt(np.mean(err ** 2)) < 20e-6, (j, np.sqrt(np.mean(err ** 2)))
    # the 1 kHz lengths the later steps use follow the truth, within the per-block noise of
    # the RLS capacitance (~0.1 % of C, i.e. ~40 um) and without bias
    k = (res.signals.t > 0.5) & (res.signals.t < 2.9)
    for j in range(2):
        e = res.signals.length[j, k] - length(j)(res.signals.t[k])
        assert np.sqrt(np.nanmean(e ** 2)) < 60e-6
        assert abs(np.nanmean(e)) < 5e-6
    rep = res.report()
    assert set(rep) >= {'residual_rms_m', 'condition_number', 'samples', 'rls_valid_fraction'}

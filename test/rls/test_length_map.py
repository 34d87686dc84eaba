"""Length map (25): evaluation, least-squares calibration, time alignment, YAML round trip."""
from __future__ import annotations

import numpy as np
import pytest
import yaml

from tplatform_estimation.rls import (CapacitanceEstimator, LengthMap, LengthMapError,
                                      align_to_stamps, fit_length_map, length_map_eval, synthetic)


def true_map() -> LengthMap:
    rng = np.random.default_rng(0)
    coeffs = np.zeros((2, 2, 4))
    for j in range(2):
        # l ~ 38 mm at 1.7 nF, growing with C, small voltage dependence (scaled units)
        coeffs[j, 0] = [0.002 + 0.001 * j, 1e-4, -2e-5, 3e-6]
        coeffs[j, 1] = [0.021, -3e-5, 4e-6, -5e-7]
        coeffs[j] += rng.normal(0, 1e-7, (2, 4))
    return LengthMap(coeffs)


def test_vectorised_and_compiled_forms_agree_with_the_sum():
    lmap = true_map()
    c = np.linspace(1.5e-9, 1.9e-9, 7)
    v = np.linspace(0.0, 2900.0, 7)
    p_si = lmap.coefficients_si()
    for j in range(2):
        direct = sum(p_si[j, m, n] * c ** m * v ** n for m in range(2) for n in range(4))  # (25)
        np.testing.assert_allclose(lmap.evaluate(j, c, v), direct, rtol=1e-12)
        flat = np.ascontiguousarray(lmap.coefficients[j].ravel())
        for ck, vk, dk in zip(c, v, direct):
            assert length_map_eval(flat, lmap.capacitance_scale, lmap.voltage_scale, ck, vk) == \
                pytest.approx(dk, rel=1e-12)
    both = lmap.evaluate_both(np.stack([c, c]), np.stack([v, v]))
    assert both.shape == (2, 7)


def calibration_data(noise=2e-5, n=3000, seed=1):
    """Lengths from a known map, at 'camera' samples, with camera noise [m]."""
    rng = np.random.default_rng(seed)
    lmap = true_map()
    v = np.stack([1450 + 1450 * np.sin(np.linspace(0, 6, n)), 1450 - 1450 * np.sin(np.linspace(0, 6, n))])
    c = 1.7e-9 + 0.05e-9 * np.sin(np.linspace(0, 17, n))[None] + 1e-11 * v / 1000
    length = lmap.evaluate_both(c, v) + noise * rng.standard_normal((2, n))
    return lmap, c, v, length


def test_fit_recovers_coefficients_and_reports_residuals():
    lmap, c, v, length = calibration_data(noise=0.0)
    fit = fit_length_map(c, v, length, source='synthetic', date='2026-12-14T00:00:00+00:00')
    np.testing.assert_allclose(fit.length_map.evaluate_both(c, v), length, atol=1e-12)
    assert np.all(fit.length_map.residual_rms < 1e-12)
    assert np.all(fit.rank == 8)
    lmap, c, v, length = calibration_data(noise=2e-5)
    fit = fit_length_map(c, v, length)
    assert fit.length_map.residual_rms == pytest.approx([2e-5, 2e-5], rel=0.1)
    assert np.nanstd(fit.residuals, axis=1) == pytest.approx(fit.length_map.residual_rms, rel=1e-3)
    # Predictions (not raw coefficients) are what is identifiable: compare those.
    err = fit.length_map.evaluate_both(c, v) - lmap.evaluate_both(c, v)
    assert np.sqrt(np.mean(err ** 2)) < 5e-6
    assert np.all(fit.condition_number < 1e6)     # scaled regressors keep it well conditioned


def test_fit_excludes_masked_and_nonfinite():
    lmap, c, v, length = calibration_data(noise=0.0)
    length[0, 10] = np.nan
    length[1, 20] = 1.0            # a gross outlier, masked out
    mask = np.ones_like(length, dtype=bool)
    mask[1, 20] = False
    fit = fit_length_map(c, v, length, mask)
    assert fit.length_map.samples.tolist() == [c.shape[1] - 1, c.shape[1] - 1]
    assert np.isnan(fit.residuals[0, 10]) and np.isnan(fit.residuals[1, 20])
    assert np.all(fit.length_map.residual_rms < 1e-12)


def test_fit_refuses_unusable_data():
    lmap, c, v, length = calibration_data()
    with pytest.raises(LengthMapError, match='actuator 1 has 5 usable samples'):
        fit_length_map(c[:, :5], v[:, :5], length[:, :5])
    with pytest.raises(LengthMapError, match='rank'):
        fit_length_map(c, np.full_like(v, 1000.0), length)      # constant voltage
    with pytest.raises(LengthMapError, match='shape'):
        fit_length_map(c[0], v[0], length[0])


def test_yaml_round_trip(tmp_path):
    lmap, c, v, length = calibration_data()
    fit = fit_length_map(c, v, length, source='bags/calibration_sine', date='2026-12-14')
    path = fit.length_map.save(tmp_path / 'calibration' / 'length_map.yaml')
    text = path.read_text()
    assert text.startswith('# Length map, eq. (25)')
    doc = yaml.safe_load(text)['length_map']
    assert doc['source'] == 'bags/calibration_sine' and doc['date'] == '2026-12-14'
    assert doc['actuators'][1]['residual_rms'] == pytest.approx(fit.length_map.residual_rms[1])
    back = LengthMap.load(path)
    np.testing.assert_array_equal(back.coefficients, fit.length_map.coefficients)
    np.testing.assert_array_equal(back.residual_rms, fit.length_map.residual_rms)
    np.testing.assert_array_equal(back.voltage_range, fit.length_map.voltage_range)
    assert back.samples.tolist() == fit.length_map.samples.tolist()


@pytest.mark.parametrize('content, match', [
    ('[1, 2', 'not valid YAML'),
    ('foo: 1', "top-level 'length_map'"),
    ('length_map: {actuators: []}', 'exactly 2'),
    ('length_map: {actuators: [{coefficients: [[1, 2]]}, {}]}', r'actuators\[0\].coefficients must be 2 rows'),
    ('length_map: {actuators: [{coefficients: [[1,2,3,4],[1,2,3,4]]}, {}]}', r'actuators\[1\].coefficients is missing'),
    ('length_map: {format: other, actuators: []}', "'format'"),
])
def test_bad_files_name_the_problem(tmp_path, content, match):
    path = tmp_path / 'lm.yaml'
    path.write_text(content)
    with pytest.raises(LengthMapError, match=match):
        LengthMap.load(path)
    with pytest.raises(LengthMapError, match='cannot read'):
        LengthMap.load(tmp_path / 'missing.yaml')


def test_align_to_stamps_interpolates_and_masks_gaps():
    t = np.arange(0, 1.0, 1e-3)
    vals = np.stack([t * 2.0, 1.0 - t])
    valid = np.ones((2, t.size), dtype=bool)
    valid[0, 400:450] = False                       # 50 ms invalid on actuator 1
    cam = np.arange(0.004, 1.2, 1 / 120)
    out, ok = align_to_stamps(t, vals, cam, valid, max_gap=5e-3)
    inside = cam <= t[-1]
    assert not ok[:, ~inside].any()                  # beyond the data: no extrapolation
    hole = (cam > 0.399) & (cam < 0.450)
    assert not ok[0, hole].any() and ok[1, hole & inside].all()
    good = ok[0]
    np.testing.assert_allclose(out[0, good], 2.0 * cam[good], rtol=1e-12)
    np.testing.assert_allclose(out[1, ok[1]], 1.0 - cam[ok[1]], rtol=1e-12)
    assert np.all(np.isnan(out[0, ~ok[0]]))
    stacked, ok2 = align_to_stamps(t, np.stack([vals, vals]), cam, valid)
    assert stacked.shape == (2, 2, cam.size)
    np.testing.assert_array_equal(ok2, ok)


def test_end_to_end_calibration_from_rls_estimates():
    """Camera at 120 fps vs RLS C and drive voltage at 1 kHz: align, fit, reconstruct.

    Lengths follow C (C = C_0 l / L_1 for the rolled actuator) with a small voltage
    dependence; the fitted map reproduces them to well under 0.1 mm."""
    dur = 4.0
    l_of_t = [lambda t: 0.0379 + 0.0012 * np.sin(2 * np.pi * 0.5 * t),
              lambda t: 0.0393 - 0.0010 * np.sin(2 * np.pi * 0.5 * t + 0.3)]
    drives = [synthetic.sinusoid(1450, 1400, 0.25), synthetic.sinusoid(1450, -1400, 0.25)]
    gamma = 2e-12         # capacitance dependence on voltage [F/kV] ("non-ideal" rolled DEA)

    def cap(j):
        return lambda t: synthetic.rolled_dea_capacitance(l_of_t[j](t) / 25.61e-3) \
            + gamma * drives[j](t) / 1000.0
    chs = tuple(synthetic.ChannelSpec(capacitance=cap(j), drive=drives[j]) for j in range(2))
    rec = synthetic.simulate(dur, chs, seed=9)
    est = CapacitanceEstimator()
    n = 10
    t_blk, c_blk, v_blk, ok_blk = [], [], [], []
    for s in range(0, rec.t.size, n):
        r = est.process_block(rec.voltage[0, s:s + n], rec.current[0, s:s + n],
                              rec.voltage[1, s:s + n], rec.current[1, s:s + n], s,
                              round(s * 1e5), 1e-4)
        t_blk.append(r.stamp_ns * 1e-9)
        c_blk.append(r.capacitance)
        v_blk.append(r.drive_voltage)
        ok_blk.append(r.valid)
    t_blk = np.array(t_blk)
    est_vals = np.stack([np.array(c_blk).T, np.array(v_blk).T])
    t_camera = np.arange(0.05, dur - 0.01, 1 / 120)
    rng = np.random.default_rng(3)
    l_cam = np.stack([l_of_t[j](t_camera) for j in range(2)]) + 1e-5 * rng.standard_normal((2, t_camera.size))
    aligned, ok = align_to_stamps(t_blk, est_vals, t_camera, np.array(ok_blk).T)
    assert ok.mean() > 0.99
    fit = fit_length_map(aligned[0], aligned[1], l_cam, ok)
    l_true = np.stack([l_of_t[j](t_camera) for j in range(2)])
    recon = fit.length_map.evaluate_both(aligned[0], aligned[1])
    err = np.sqrt(np.nanmean((recon - l_true) ** 2, axis=1))
    print("reconstruction RMS error [mm]:", err * 1e3, "fit residual RMS [mm]:",
          fit.length_map.residual_rms * 1e3)
    assert np.all(err < 1e-4)                     # target: at most 0.1 mm RMS
    assert np.all(fit.length_map.residual_rms < 1e-4)

"""Acceptance of issue 8 on the five committed (simulated) bags: Table I's targets.

alpha RMS <= 0.5 deg (EKF3) / 0.6 deg (EKF2) on sine, modulated sine, steps, stairs and
<= 0.8 / 0.9 deg under manual pushing; q_x <= 0.6 mm and q_y <= 0.3 mm on the undisturbed
runs; the open-loop model at least 5x worse than EKF2 (alpha) under manual pushing. The
estimators are configured from the calibration folder and the calibration bag only."""
from __future__ import annotations

from tplatform_estimation.evaluation.report import check_targets
from tplatform_estimation.evaluation.run import evaluate_recording


def test_table1_meets_the_targets(committed_recordings, prepared):
    inputs, lmap, noise = prepared
    estimators = {label: c.config for label, c in noise.items()}
    records = []
    for rec in committed_recordings:
        ev = evaluate_recording(rec, inputs, lmap, estimators=estimators)
        assert all(not est.recoveries for est in ev.estimates.values()), rec.name
        records += ev.records()
    checks = check_targets(records)
    assert len(checks) == 4 * 6 + 3            # every target of every scenario was checked
    missed = [text for text, ok in checks if not ok]
    assert not missed, missed

"""The EKF after an input gap, in the live configuration, without ROS: the simulator's sine
scenario, the RLS chain restarted as a killed and restarted RLS node is (a fresh estimator),
the EKF hearing nothing for the outage and then either the restarted node's first outputs
(invalid while it settles) or nothing for 1.6 s more (a loaded EKF node that matches the
new publisher late), then the estimates against the true pose.

From the inversion (3) with (14), where the plant_default EKF2 with the calibrated noise
restarted before, it swung about an error of 2-3 deg and 5 mm for 4-9 s at these gap times;
from the rest state the lengths pick it is correct within a second."""
from __future__ import annotations

import numpy as np
import pytest

from live_pipeline.processes import CONFIG
from reliability_support import ALPHA_TOL_RAD, EKF_PARAMS, QX_TOL_M, REACQUIRE_HOLD_S

#: Start of the outage [s of the scenario], its length and the EKF's late re-matches [s].
GAP_STARTS = (23.4, 25.1)
OUTAGE_S = 4.0
LATE_MATCHES_S = (0.0, 1.6)
#: Seconds after the EKF's first input within which it must be correct.
BOUND_S = 1.0


@pytest.fixture(scope='module')
def sine_run():
    """Electrical blocks, true pose and block times [s] of 33 s of the sine scenario."""
    from tplatform_hw_sim.parameters import load_values
    from tplatform_hw_sim.simulator import HardwareSimulator
    sim = HardwareSimulator(load_values(CONFIG / 'hw_sim' / 'amplifier_sim.yaml',
                                        {'scenario': 'sine', 'seed': 1}))
    n = int((max(GAP_STARTS) + OUTAGE_S + max(LATE_MATCHES_S) + 2.0) * 1000)
    blocks, q, t = [], np.empty((n, 3)), np.empty(n)
    for k in range(n):
        out = sim.next_block()
        blocks.append(out.electrical)
        q[k] = out.x[-2, :3]
        t[k] = out.electrical.stamp_ns * 1e-9
    return blocks, q, t - t[0]


def _live_pose_config():
    """The pose estimator as the live tests run it: its YAML, the platform file of
    EKF_PARAMS, the rest (noise) from the installed calibration."""
    from tplatform_estimation.ekf.calibrated import (find_calibration, load_calibration,
                                                     resolve_config)
    from tplatform_estimation.ekf.config import POSE_ESTIMATOR_PARAMS
    values = POSE_ESTIMATOR_PARAMS.load_yaml(CONFIG / 'estimation' / 'pose_estimator.yaml')
    values.update(EKF_PARAMS['pose_estimator'])
    return resolve_config(values, explicit=set(EKF_PARAMS['pose_estimator']),
                          calibration=load_calibration(find_calibration('auto'))).config


@pytest.mark.parametrize('late_match', LATE_MATCHES_S)
@pytest.mark.parametrize('gap_start', GAP_STARTS)
def test_after_an_rls_restart_the_ekf_is_correct_within_a_second(sine_run, length_map_file,
                                                                 gap_start, late_match):
    from tplatform_estimation.ekf.estimator import EstimatorStatus, PoseEstimator
    from tplatform_estimation.rls import (CAPACITANCE_ESTIMATOR_PARAMS, CapacitanceEstimator,
                                          CapacitanceEstimatorConfig)
    from tplatform_estimation.rls.length_map import LengthMap

    blocks, q_true, t = sine_run
    rls_config = CapacitanceEstimatorConfig.from_params(CAPACITANCE_ESTIMATOR_PARAMS.load_yaml(
        CONFIG / 'estimation' / 'capacitance_estimator.yaml'))
    length_map = LengthMap.load(length_map_file)
    k_kill, k_back = np.searchsorted(t, [gap_start, gap_start + OUTAGE_S])
    k_heard = np.searchsorted(t, gap_start + OUTAGE_S + late_match)
    est = PoseEstimator(_live_pose_config())
    rls = None
    ok, recovered, restarted = [], None, None
    for k, b in enumerate(blocks):
        if k_kill <= k < k_back:                  # the RLS node is down
            continue
        if k in (0, k_back):                      # start, and the restarted node
            rls = CapacitanceEstimator(rls_config)
            rls.set_length_map(length_map)
        res = rls.process_block(b.voltage_1, b.current_1, b.voltage_2, b.current_2,
                                b.first_sequence, b.stamp_ns, b.sample_period)
        if k_kill <= k < k_heard:
            continue
        rep = est.step(float(t[k]), res.length, np.square(res.drive_voltage),
                       [bool(v) for v in res.valid])
        if k >= k_heard:
            if recovered is None:
                recovered = rep
            if restarted is None and 'rest state' in rep.text:
                restarted = k
            q = est.estimate().q
            ok.append(abs(q[2] - q_true[k, 2]) < ALPHA_TOL_RAD
                      and abs(q[0] - q_true[k, 0]) < QX_TOL_M)
    assert recovered.status is EstimatorStatus.RECOVERED and 'input gap' in recovered.text
    # at once, or at the restarted RLS's first valid output
    assert restarted is not None, recovered.text
    ok = np.array(ok)
    hold = int(REACQUIRE_HOLD_S * 1000)
    first = next((i for i in range(ok.size - hold) if ok[i:i + hold].all()), None)
    assert first is not None and first * 1e-3 <= BOUND_S, \
        (f'correct {first} ms after the first input (bound {BOUND_S} s); fraction within '
         f'tolerance over the rest: {ok.mean():.2f}')

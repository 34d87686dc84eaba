"""EstimateTrace keeps the published pose covariance of every estimate, as the node publishes
it (Estimate.covariance[:3, :3]), positive definite for EKF2 and EKF3."""
from __future__ import annotations

import numpy as np
import pytest

from tplatform_testing import ROOT
from tplatform_estimation.ekf.estimator import EstimatorStatus, PoseEstimator
from tplatform_estimation.evaluation.chain import SelfSensingChain
from tplatform_estimation.evaluation.inputs import load_inputs
from tplatform_estimation.evaluation.metrics import pose_consistency
from tplatform_estimation.evaluation.recording import load_recording, slice_bag
from tplatform_estimation.evaluation.run import fit_length_map_on
from tplatform_estimation.rls import CapacitanceEstimator

BAGS = ROOT / 'bags'


@pytest.fixture(scope='module')
def traced(tmp_path_factory):
    inputs = load_inputs()
    lmap = inputs.length_map or fit_length_map_on(load_recording(BAGS / 'sine'), inputs)
    path = tmp_path_factory.mktemp('slice') / 'steps_slice'
    slice_bag(BAGS / 'steps', path, 1.5)
    rec = load_recording(path)
    configs = inputs.table_estimators()
    chain = SelfSensingChain(inputs.rls, lmap, configs)
    chain.feed(rec)
    return inputs, lmap, rec, configs, chain


def test_trace_keeps_a_positive_definite_pose_covariance_per_estimate(traced):
    _, _, rec, configs, chain = traced
    for label in configs:
        tr = chain.estimate_trace(label)
        assert tr.pose_covariance.shape == (tr.stamp.shape[0], 3, 3)
        np.linalg.cholesky(tr.pose_covariance)      # every row: raises if one is not PD
        c = pose_consistency(rec.t_camera, rec.q_camera, tr.stamp, tr.q, tr.pose_covariance,
                             valid=tr.valid, camera_noise=None)
        assert c.samples > 100 and c.not_positive_definite == 0


def test_trace_covariance_is_what_the_node_publishes(traced):
    inputs, lmap, rec, configs, chain = traced
    cfg = configs['EKF2']
    rls = CapacitanceEstimator(inputs.rls, lmap)
    pose = PoseEstimator(cfg)
    origin = None
    covs = []
    for b in range(rec.blocks):
        v, i = rec.voltage[b], rec.current[b]
        res = rls.process_block(v[0], i[0], v[1], i[1], int(rec.first_sequence[b]),
                                int(rec.stamp_ns[b]), float(rec.sample_period[b]))
        if not res.accepted:
            continue
        origin = res.stamp_ns if origin is None else origin
        d = np.asarray(res.drive_voltage)
        rep = pose.step((res.stamp_ns - origin) * 1e-9, np.asarray(res.length), d * d,
                        [bool(x) for x in res.valid])
        if rep.steps > 0 or rep.status in (EstimatorStatus.INITIALISED, EstimatorStatus.RECOVERED):
            covs.append(pose.estimate().covariance[:3, :3])
    np.testing.assert_array_equal(chain.estimate_trace('EKF2').pose_covariance, np.array(covs))

"""EstimateTrace keeps the published pose covariance of every estimate, as the node publishes
it (Estimate.covariance[:3, :3]), positive definite for EKF2 and EKF3."""
from __future__ import annotations

import numpy as np
import pytest

from tplatform_testing import ROOT
from tplatform_estimation.evaluation.chain import SelfSensingChain
from tplatform_estimation.evaluation.inputs import load_inputs
from tplatform_estimation.evaluation.metrics import pose_consistency
from tplatform_estimation.evaluation.recording import load_recording, slice_bag
from tplatform_estimation.evaluation.run import fit_length_map_on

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

"""Shared, expensive preparation of the evaluation tests: the committed bags read once, the
length map and the Table I estimator configurations of the committed calibration (as
``evaluate`` and the nodes use them), for the whole session."""
from __future__ import annotations

import pytest

from tplatform_testing import ROOT
from tplatform_estimation.evaluation.inputs import load_inputs
from tplatform_estimation.evaluation.recording import SCENARIO_ORDER, load_recording
from tplatform_estimation.evaluation.run import prepare

BAGS = ROOT / 'bags'


@pytest.fixture(scope='session')
def committed_recordings():
    return [load_recording(BAGS / name) for name in SCENARIO_ORDER]


@pytest.fixture(scope='session')
def prepared():
    """(inputs, length map, {label: NoiseChoice}) exactly as ``evaluate bags/*`` derives them."""
    inputs = load_inputs()
    lmap, _, noise = prepare(inputs, log=lambda s: None)
    return inputs, lmap, noise

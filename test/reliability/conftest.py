"""Fixtures of the reliability tests: a length map fitted once per session on the simulator."""
from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope='session')
def length_map_file(tmp_path_factory) -> Path:
    """Eq. (25) fitted on 20 s of the simulator's sine scenario (true l_DE), ~5 s to make."""
    from live_pipeline.length_map import fit_simulated_length_map
    return fit_simulated_length_map(tmp_path_factory.mktemp('length_map') / 'length_map.yaml')

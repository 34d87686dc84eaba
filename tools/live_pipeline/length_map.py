"""A length map (25) fitted on an offline run of the simulator, for the RLS node of a live run."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from live_pipeline.processes import CONFIG
from tplatform_estimation.rls import (CAPACITANCE_ESTIMATOR_PARAMS, CapacitanceEstimator,
                                      CapacitanceEstimatorConfig, fit_length_map)
from tplatform_hw_sim.parameters import load_values
from tplatform_hw_sim.simulator import HardwareSimulator


def fit_simulated_length_map(path: Path, seconds: float = 20.0, seed: int = 0) -> Path:
    """Fit eq. (25) on an offline run of the simulator (sine scenario) and save it to ``path``.

    The RLS node runs on the same settings (config/estimation/capacitance_estimator.yaml);
    the lengths are the simulator's true l_DE at each block's last sample [m].
    """
    values = load_values(CONFIG / 'hw_sim' / 'amplifier_sim.yaml', {'scenario': 'sine', 'seed': seed})
    sim = HardwareSimulator(values)
    rls_values = CAPACITANCE_ESTIMATOR_PARAMS.load_yaml(
        CONFIG / 'estimation' / 'capacitance_estimator.yaml')
    est = CapacitanceEstimator(CapacitanceEstimatorConfig.from_params(rls_values))
    blocks = int(round(seconds / (sim.n * sim.ts)))
    cap = np.empty((2, blocks))
    volt = np.empty((2, blocks))
    length = np.empty((2, blocks))
    valid = np.empty((2, blocks), dtype=bool)
    for k in range(blocks):
        out = sim.next_block()
        b = out.electrical
        res = est.process_block(b.voltage_1, b.current_1, b.voltage_2, b.current_2,
                                b.first_sequence, b.stamp_ns, b.sample_period)
        cap[:, k] = res.capacitance
        volt[:, k] = res.drive_voltage
        length[:, k] = out.length[-2]
        valid[:, k] = res.valid
    fit = fit_length_map(cap, volt, length, valid, source=f'live_pipeline.length_map: {seconds:g} s of '
                         'simulated sine scenario, true l_DE')
    return fit.length_map.save(path)

"""Actuator-level self-sensing (Section IV-A): RLS estimation of the DEA capacitance and
resistance, eqs. (18)-(19), and the capacitance-and-voltage-to-length map, eq. (25).

Public API:
    CapacitanceEstimator, BlockResult, SampleTrace, FaultCounters  (estimator)
    CapacitanceEstimatorConfig, CAPACITANCE_ESTIMATOR_PARAMS                   (parameters)
    InputFault, ChannelStatus                                       (status)
    LengthMap, LengthMapFit, fit_length_map, align_to_stamps, length_map_eval  (length_map)
Synthetic RC data for tests and benchmarks: ``tplatform_estimation.rls.synthetic``.

No rclpy in this package.
"""
from tplatform_estimation.rls.estimator import (BlockResult, CapacitanceEstimator, FaultCounters,
                                                SampleTrace)
from tplatform_estimation.rls.length_map import (LengthMap, LengthMapError, LengthMapFit,
                                                 align_to_stamps, fit_length_map, length_map_eval)
from tplatform_estimation.rls.parameters import (CAPACITANCE_ESTIMATOR_PARAMS,
                                                 CapacitanceEstimatorConfig)
from tplatform_estimation.rls.status import ChannelStatus, InputFault

__all__ = [
    'BlockResult', 'CapacitanceEstimator', 'FaultCounters', 'SampleTrace',
    'LengthMap', 'LengthMapError', 'LengthMapFit', 'align_to_stamps', 'fit_length_map',
    'length_map_eval', 'CAPACITANCE_ESTIMATOR_PARAMS', 'CapacitanceEstimatorConfig', 'ChannelStatus',
    'InputFault',
]

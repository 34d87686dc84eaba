"""The self-sensing chain over a whole recording in compiled loops: the numbers of
:class:`~.chain.SelfSensingChain`, bit for bit, at the speed of the kernels.

:class:`~.chain.SelfSensingChain` makes the nodes' calls one message at a time (one
``process_block``, one ``PoseEstimator.step`` per estimator per message): it is the
reference, and what ``test/evaluation/test_bag_replay.py`` compares with the live nodes.
:func:`run_chain` gives the same traces from whole arrays: the RLS over every block in
one call (:meth:`CapacitanceEstimator.process_stream`), then each pose estimator over
the RLS's measurements in one call (:func:`tplatform_estimation.ekf.stream.run_stream`),
which hands the few measurements that the online step handles in Python (the first, bad
input, gaps, recoveries) to ``PoseEstimator.step`` itself. A recording these loops cannot
take (blocks of different lengths) goes through the reference chain, and the result says
so (``path``).

Plain functions of arrays and parameters (no file, no global state), so that a study can
call them per unit in a worker process. No rclpy.
"""
from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.ekf.stream import published, run_stream
from tplatform_estimation.evaluation.chain import (ActuatorTrace, EstimateTrace,
                                                   SelfSensingChain, estimate_stamps_ns)
from tplatform_estimation.evaluation.recording import Recording
from tplatform_estimation.rls import CapacitanceEstimator, CapacitanceEstimatorConfig, LengthMap

#: ChainResult.path values.
COMPILED = 'compiled'
REFERENCE = 'reference'


@dataclass
class ChainResult:
    """The chain's traces of one recording and how they were computed."""

    actuator: ActuatorTrace
    estimates: dict[str, EstimateTrace]
    path: str                    # COMPILED or REFERENCE
    reason: str = ''             # why the reference chain ran ('' for COMPILED)
    python_steps: dict[str, int] | None = None   # per estimator: measurements stepped in Python
    rls_s: float = 0.0           # time of the RLS pass [s]
    #: (B,) per block its sequence decision (rls.kernels.SEQ_*; COMPILED only)
    actuator_actions: np.ndarray | None = None


def stacked_blocks(rec: Recording) -> tuple[np.ndarray, np.ndarray] | None:
    """(voltage, current) as (B, 2, N) arrays when every block has the same N >= 1 samples
    per channel, else None (the recording's own arrays when it holds them so)."""
    if rec.blocks == 0:
        return None
    if isinstance(rec.voltage, np.ndarray) and isinstance(rec.current, np.ndarray):
        ok = rec.voltage.ndim == 3 and rec.voltage.shape[1:2] == (2,) \
            and rec.voltage.shape[2] >= 1 and rec.current.shape == rec.voltage.shape
        return (rec.voltage, rec.current) if ok else None
    shape = rec.voltage[0].shape
    if len(shape) != 2 or shape[0] != 2 or shape[1] < 1:
        return None
    if any(v.shape != shape for v in rec.voltage) or any(i.shape != shape for i in rec.current):
        return None
    return np.stack(rec.voltage), np.stack(rec.current)


def rls_stream(rec: Recording, rls_config: CapacitanceEstimatorConfig,
               length_map: LengthMap | None, blocks: tuple[np.ndarray, np.ndarray]
               ) -> tuple[ActuatorTrace, np.ndarray]:
    """The capacitance_estimator's output over ``rec`` (blocks from :func:`stacked_blocks`)
    and each block's sequence decision (rls.kernels.SEQ_*)."""
    res = CapacitanceEstimator(rls_config, length_map).process_stream(
        blocks[0], blocks[1], rec.first_sequence, rec.stamp_ns, rec.sample_period)
    return ActuatorTrace(stamp_ns=res.stamp_ns, capacitance=res.capacitance,
                         resistance=res.resistance, length=res.length,
                         drive_voltage=res.drive_voltage, valid=res.valid,
                         rejected_blocks=res.rejected_blocks), res.action


def pose_stream(act: ActuatorTrace, config: PoseEstimatorConfig) -> tuple[EstimateTrace, int]:
    """What one pose_estimator publishes for the actuator states ``act``, and the number of
    measurements it stepped in Python."""
    est = PoseEstimator(config)
    if act.stamp_ns.shape[0] == 0:
        return _trace(est, np.zeros(0, dtype=np.int64), np.zeros((0, 6)), np.zeros((0, 6, 6)),
                      np.zeros(0, dtype=bool), [], 0.0), 0
    origin = int(act.stamp_ns[0])
    # the pose node's message translation (chain.actuator_measurement), for all rows at once
    t = (act.stamp_ns - origin).astype(np.float64) * 1e-9
    u = act.drive_voltage * act.drive_voltage
    t0 = time.perf_counter()
    rows = run_stream(est, t, act.length, u, act.valid)
    x6, cov = published(est, rows)
    compute = time.perf_counter() - t0
    stamps = estimate_stamps_ns(rows.t, origin)
    return _trace(est, stamps, x6, cov, rows.valid, rows.status_values(), compute), \
        rows.python_steps


def _trace(est: PoseEstimator, stamp_ns, x6, cov, valid, status, compute) -> EstimateTrace:
    return EstimateTrace(model=est.model.name, stamp_ns=stamp_ns,
                         stamp=stamp_ns.astype(np.float64) * 1e-9, q=x6[:, 0:3].copy(),
                         q_dot=x6[:, 3:6].copy(), valid=np.asarray(valid, dtype=bool),
                         pose_covariance=np.ascontiguousarray(cov[:, :3, :3]),
                         status=list(status), recoveries=list(est.recoveries),
                         compute_s=compute)


def rls_stream_or_chain(rec: Recording, rls_config: CapacitanceEstimatorConfig,
                        length_map: LengthMap | None) -> ActuatorTrace:
    """The capacitance_estimator's output over ``rec``: :func:`rls_stream`, or the reference
    chain for blocks of different lengths."""
    blocks = stacked_blocks(rec)
    if blocks is not None:
        return rls_stream(rec, rls_config, length_map, blocks)[0]
    chain = SelfSensingChain(rls_config, length_map, {})
    chain.feed(rec)
    return chain.actuator_trace()


def run_chain(rec: Recording, rls_config: CapacitanceEstimatorConfig,
              length_map: LengthMap | None, estimators: dict[str, PoseEstimatorConfig], *,
              progress: Callable[[int], object] | None = None) -> ChainResult:
    """capacitance_estimator -> pose_estimator(s) over ``rec``: the traces of
    ``SelfSensingChain(rls_config, length_map, estimators).feed(rec)``, computed by the
    compiled loops when the recording allows (module docstring). ``progress(1)`` after the
    RLS pass and after each estimator."""
    blocks = stacked_blocks(rec)
    if blocks is None:
        chain = SelfSensingChain(rls_config, length_map, estimators)
        chain.feed(rec)
        return ChainResult(actuator=chain.actuator_trace(),
                           estimates={k: chain.estimate_trace(k) for k in estimators},
                           path=REFERENCE, reason='blocks of different lengths')
    t0 = time.perf_counter()
    act, actions = rls_stream(rec, rls_config, length_map, blocks)
    rls_s = time.perf_counter() - t0
    if progress is not None:
        progress(1)
    estimates, python_steps = {}, {}
    for label, cfg in estimators.items():
        estimates[label], python_steps[label] = pose_stream(act, cfg)
        if progress is not None:
            progress(1)
    return ChainResult(actuator=act, estimates=estimates, path=COMPILED,
                       python_steps=python_steps, rls_s=rls_s, actuator_actions=actions)

"""A bag reduced to what the pose estimator sees (the RLS output of the node chain) plus the
camera, for the offline filter runs of Fig. 8 and of the noise selection. No rclpy."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tplatform_estimation.evaluation.chain import ActuatorTrace
from tplatform_estimation.evaluation.stream_chain import rls_stream_or_chain
from tplatform_estimation.evaluation.inputs import EvaluationInputs
from tplatform_estimation.evaluation.recording import Recording
from tplatform_estimation.rls import LengthMap


def estimator_inputs(act: ActuatorTrace) -> tuple[np.ndarray, np.ndarray]:
    """(t [s], u [V^2]) as the pose estimator receives them, but with t absolute (stamps):
    u = v_DE^2 (8) of every row, as :func:`~.chain.actuator_measurement` computes it."""
    v = np.asarray(act.drive_voltage, dtype=np.float64)
    return act.t, v * v


@dataclass
class BagSignals:
    """A bag reduced to what the pose estimator sees, plus the camera for scoring."""

    name: str
    t: np.ndarray          # (K,) [s]
    z: np.ndarray          # (K, 2) l_DE [m]
    u: np.ndarray          # (K, 2) [V^2]
    valid: np.ndarray      # (K, 2)
    t_camera: np.ndarray
    q_camera: np.ndarray

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0])


def bag_signals(rec: Recording, inputs: EvaluationInputs, length_map: LengthMap) -> BagSignals:
    """The node chain's RLS output for ``rec`` (no pose estimator)."""
    act: ActuatorTrace = rls_stream_or_chain(rec, inputs.rls, length_map)
    t, u = estimator_inputs(act)
    return BagSignals(rec.name, t, act.length.copy(), u, act.valid.copy(), rec.t_camera,
                      rec.q_camera)


def window(b: BagSignals, t0: float, t1: float) -> BagSignals:
    """The part of ``b`` in [t0, t1] [s]."""
    k = (b.t >= t0) & (b.t <= t1)
    c = (b.t_camera >= t0) & (b.t_camera <= t1)
    return BagSignals(b.name, b.t[k], b.z[k], b.u[k], b.valid[k], b.t_camera[c], b.q_camera[c])

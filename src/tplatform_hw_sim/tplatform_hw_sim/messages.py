"""Simulator output as rosbags message objects (for bags written without ROS transport).

The live node builds the same fields into rclpy messages (``nodes/amplifier_sim.py``);
stamps are the simulator's: an ElectricalSamples block is stamped with its first
sample, VoltageCommand with the sample it applies to, CameraMeasurement with the
exposure time. The log time of a message in an offline bag is the time the live
node would publish it: block complete (last sample + T_s) for the 1 kHz topics,
exposure + latency for the camera.

No rclpy.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from tplatform_core.topics import APPLIED_VOLTAGE_TOPIC, ELECTRICAL_TOPIC, GROUND_TRUTH_TOPIC
from tplatform_core.bagio import (CAMERA_MEASUREMENT, ELECTRICAL_SAMPLES, VOLTAGE_COMMAND,
                                  header_msg)
from tplatform_hw_sim.camera import CameraFrame
from tplatform_hw_sim.simulator import AppliedVoltage, ElectricalBlock

#: (topic, message type, sensor-data QoS) of everything the simulator publishes.
PUBLISHED_TOPICS: tuple[tuple[str, str, bool], ...] = (
    (ELECTRICAL_TOPIC, ELECTRICAL_SAMPLES, True),
    (APPLIED_VOLTAGE_TOPIC, VOLTAGE_COMMAND, True),
    (GROUND_TRUTH_TOPIC, CAMERA_MEASUREMENT, True),
)

#: frame_id of the camera's pose data (docs: tplatform_base).
BASE_FRAME = 'tplatform_base'


def electrical_msg(block: ElectricalBlock, store: Any) -> Any:
    """tplatform_interfaces/ElectricalSamples of one block."""
    cls = store.types[ELECTRICAL_SAMPLES]
    return cls(header=header_msg(block.stamp_ns, '', store), sample_period=block.sample_period,
               first_sequence=np.uint64(block.first_sequence),
               voltage_1=block.voltage_1, current_1=block.current_1,
               voltage_2=block.voltage_2, current_2=block.current_2)


def applied_msg(applied: AppliedVoltage, store: Any) -> Any:
    """tplatform_interfaces/VoltageCommand with the drive actually applied."""
    cls = store.types[VOLTAGE_COMMAND]
    return cls(header=header_msg(applied.stamp_ns, '', store),
               voltage=np.asarray(applied.voltage, dtype=np.float64))


def camera_msg(frame: CameraFrame, store: Any) -> Any:
    """tplatform_interfaces/CameraMeasurement of one frame."""
    cls = store.types[CAMERA_MEASUREMENT]
    return cls(header=header_msg(frame.stamp_ns, BASE_FRAME, store),
               q=np.asarray(frame.q, dtype=np.float64),
               length=np.asarray(frame.length, dtype=np.float64))

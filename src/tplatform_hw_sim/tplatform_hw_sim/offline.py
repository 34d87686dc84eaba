"""Run the simulator without ROS transport and write what the node would publish to a rosbag2.

Messages are written in publish order (the camera's latency delays its frames
behind the electrical blocks, as on the live topics). No rclpy.
"""
from __future__ import annotations

import collections
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from tqdm import tqdm

from tplatform_core.topics import APPLIED_VOLTAGE_TOPIC, ELECTRICAL_TOPIC, GROUND_TRUTH_TOPIC
from tplatform_core.bagio import BagWriter
from tplatform_core.model.platform_params import PlatformParams
from tplatform_core.params import Value
from tplatform_hw_sim.camera import CameraFrame
from tplatform_hw_sim.messages import (PUBLISHED_TOPICS, applied_msg, camera_msg,
                                       electrical_msg)
from tplatform_hw_sim.simulator import HardwareSimulator, blocks_for


@dataclass(frozen=True)
class BagSummary:
    path: Path
    blocks: int
    frames: int
    messages: int
    duration_s: float
    counters: dict[str, int]


def simulate_to_bag(values: Mapping[str, Value], out: str | Path, duration_s: float, *,
                    start_ns: int = 0, platform: PlatformParams | None = None,
                    progress: bool = False) -> BagSummary:
    """Simulate ``duration_s`` [s] (whole blocks) from ``start_ns`` and write the bag ``out``."""
    sim = HardwareSimulator(values, platform, start_ns=start_ns)
    n_blocks = blocks_for(duration_s, values)
    pending: collections.deque[CameraFrame] = collections.deque()
    frames = 0
    bar = None
    if progress:
        bar = tqdm(total=round(n_blocks * sim.n * sim.ts, 3), unit='s', unit_scale=False,
                   desc=f"simulate {values['scenario']}", bar_format=(
                       '{desc}: {percentage:3.0f}%|{bar}| {n:.1f}/{total:.1f} s '
                       '[{elapsed}<{remaining}, {rate_fmt}]'))
    with BagWriter(out) as bag:
        store = bag.store
        for topic, msgtype, sensor in PUBLISHED_TOPICS:
            bag.add_topic(topic, msgtype, sensor_data=sensor)
        for k in range(n_blocks):
            block = sim.next_block()
            ready = block.electrical.ready_ns
            while pending and pending[0].publish_ns <= ready:
                frame = pending.popleft()
                bag.write(GROUND_TRUTH_TOPIC, camera_msg(frame, store), frame.publish_ns)
                frames += 1
            bag.write(ELECTRICAL_TOPIC, electrical_msg(block.electrical, store), ready)
            bag.write(APPLIED_VOLTAGE_TOPIC, applied_msg(block.applied, store), ready)
            pending.extend(block.frames)
            if bar is not None and k % 100 == 99:
                bar.update(100 * sim.n * sim.ts)
        # frames exposed before the end but not yet published are lost, as when a
        # recording stops: the bag ends with the last electrical block
        messages = bag.count
    if bar is not None:
        bar.update(bar.total - bar.n)
        bar.close()
    return BagSummary(Path(out), n_blocks, frames, messages, n_blocks * sim.n * sim.ts,
                      sim.counters.as_dict())

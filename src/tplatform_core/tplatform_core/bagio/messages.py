"""The project's message types in a rosbags typestore, and small message helpers."""
from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

from tplatform_core.bagio.report import BagError

INTERFACES_PACKAGE = 'tplatform_interfaces'
ELECTRICAL_SAMPLES = 'tplatform_interfaces/msg/ElectricalSamples'
ACTUATOR_STATE = 'tplatform_interfaces/msg/ActuatorState'
PLATFORM_STATE = 'tplatform_interfaces/msg/PlatformState'
VOLTAGE_COMMAND = 'tplatform_interfaces/msg/VoltageCommand'
CAMERA_MEASUREMENT = 'tplatform_interfaces/msg/CameraMeasurement'
CUSTOM_TYPES = (ELECTRICAL_SAMPLES, ACTUATOR_STATE, PLATFORM_STATE, VOLTAGE_COMMAND,
                CAMERA_MEASUREMENT)


@dataclass(frozen=True)
class BagMessage:
    """One message of a bag: ``msg`` is a rosbags message object (or CDR bytes for the raw reader)."""

    topic: str
    msgtype: str
    log_time_ns: int     # receive time the recorder stored [ns]
    msg: Any


def message_definitions_dir() -> Path:
    """Folder with tplatform_interfaces' ``msg/`` (the installed share folder, else the source tree)."""
    for prefix in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep):
        if prefix:
            share = Path(prefix) / 'share' / INTERFACES_PACKAGE
            if (share / 'msg').is_dir():
                return share
    source = Path(__file__).resolve().parents[3] / INTERFACES_PACKAGE
    if (source / 'msg').is_dir():
        return source
    raise BagError(f'cannot find the {INTERFACES_PACKAGE} message definitions: source the '
                   'workspace (install/setup.bash) or run from the repository')


@lru_cache(maxsize=1)
def typestore() -> Typestore:
    """ROS 2 Jazzy typestore with the project's message types registered from their .msg files."""
    return new_typestore()


def new_typestore() -> Typestore:
    """A fresh (unshared) :func:`typestore`, for registering the types a bag brings along."""
    store = get_typestore(Stores.ROS2_JAZZY)
    share = message_definitions_dir()
    types: dict = {}
    for name in CUSTOM_TYPES:
        text = (share / 'msg' / (name.rsplit('/', 1)[1] + '.msg')).read_text()
        types.update(get_types_from_msg(text, name))
    store.register(types)
    return store


def time_msg(stamp_ns: int, store: Typestore | None = None) -> Any:
    """builtin_interfaces/Time for a stamp in integer nanoseconds."""
    store = store or typestore()
    sec, nanosec = divmod(int(stamp_ns), 1_000_000_000)
    return store.types['builtin_interfaces/msg/Time'](sec=sec, nanosec=nanosec)


def header_msg(stamp_ns: int, frame_id: str = '', store: Typestore | None = None) -> Any:
    """std_msgs/Header stamped ``stamp_ns`` [ns]."""
    store = store or typestore()
    return store.types['std_msgs/msg/Header'](stamp=time_msg(stamp_ns, store), frame_id=frame_id)


def stamp_ns(stamp: Any) -> int:
    """Integer nanoseconds of a builtin_interfaces/Time (rosbags or rclpy object)."""
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)

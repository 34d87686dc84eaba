"""rosbag2 reading and writing with the project's message types.

No rclpy: offline tools (simulate, calibrate, evaluate) and tests use this on
machines without ``ros2 bag``. Bags are written as MCAP (Jazzy's default
storage) with zstd chunk compression, and carry the full message definitions,
so any rosbag2 reader decodes them without this workspace.

    ts = typestore()
    with BagWriter(path) as bag:
        bag.add_topic(ELECTRICAL_TOPIC, ELECTRICAL_SAMPLES, sensor_data=True)
        bag.write(ELECTRICAL_TOPIC, msg, stamp_ns)
    for rec in read_messages(path, topics=[ELECTRICAL_TOPIC]):
        rec.topic, rec.msgtype, rec.log_time_ns, rec.msg

Modules: ``messages`` (type names, typestore, message helpers), ``writer`` (BagWriter,
rosbags), ``reader`` (read_messages, rosbags), ``salvage`` (the readable prefix of a
damaged MCAP file, ``mcap`` library), ``report`` (BagError, BagWarning, problem reports).
"""
from tplatform_core.bagio.messages import (ACTUATOR_STATE, CAMERA_MEASUREMENT, CUSTOM_TYPES,
                                           ELECTRICAL_SAMPLES, INTERFACES_PACKAGE,
                                           PLATFORM_STATE, VOLTAGE_COMMAND, BagMessage,
                                           header_msg, message_definitions_dir, stamp_ns,
                                           time_msg, typestore)
from tplatform_core.bagio.reader import read_messages
from tplatform_core.bagio.report import BagError, BagWarning
from tplatform_core.bagio.salvage import mcap_file, raw_channel_qos, read_raw_mcap
from tplatform_core.bagio.writer import RELIABLE_QOS, SENSOR_DATA_QOS, BagWriter

_mcap_file = mcap_file   # the name nodes/bag_player.py uses

__all__ = ['ACTUATOR_STATE', 'CAMERA_MEASUREMENT', 'CUSTOM_TYPES', 'ELECTRICAL_SAMPLES',
           'INTERFACES_PACKAGE', 'PLATFORM_STATE', 'RELIABLE_QOS', 'SENSOR_DATA_QOS',
           'VOLTAGE_COMMAND', 'BagError', 'BagMessage', 'BagWarning', 'BagWriter', 'header_msg',
           'mcap_file', 'message_definitions_dir', 'raw_channel_qos', 'read_messages',
           'read_raw_mcap', 'stamp_ns', 'time_msg', 'typestore']

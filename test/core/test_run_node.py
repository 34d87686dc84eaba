"""The nodes' shared entry point: a callback that the shutdown interrupts ends the node
cleanly (exit code 0); any other exception in a callback still surfaces. Each case runs
in its own process (rclpy.init once per process, and the session may hold a context)."""
from __future__ import annotations

import subprocess
import sys

import pytest

NODE = '''
import sys
import rclpy
from rclpy.node import Node
from std_msgs.msg import Empty
from tplatform_core.ros.cli import run_node

SHUTDOWN_FIRST = {shutdown_first}


def factory():
    node = Node('run_node_test')
    pub = node.create_publisher(Empty, 'run_node_test', 1)

    def tick():
        if SHUTDOWN_FIRST:
            rclpy.shutdown()          # what the SIGINT handler does
            pub.publish(Empty())      # fails on the invalidated context
        raise ValueError('a real failure in a callback')

    node.create_timer(0.01, tick)
    return node


sys.exit(run_node(factory, 'doc', [], name='run_node_test'))
'''


@pytest.mark.parametrize('shutdown_first, code, text', [
    (True, 0, ''), (False, 1, 'a real failure in a callback')],
    ids=['interrupted by the shutdown', 'a real error'])
def test_callback_failures_at_shutdown_and_otherwise(shutdown_first, code, text):
    proc = subprocess.run([sys.executable, '-c', NODE.format(shutdown_first=shutdown_first)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == code, proc.stderr
    assert text in proc.stderr
    if code == 0:
        assert 'Traceback' not in proc.stderr, proc.stderr


TEARDOWN = '''
import sys
import threading
import time
import rclpy
from rclpy.node import Node
from tplatform_core.ros import cli

cli.TEARDOWN_TIMEOUT = 1.0
never = threading.Event()


def factory():
    node = Node('run_node_teardown')
    node.create_timer(0.01, rclpy.shutdown)      # the node is asked to stop at once
    if {stuck}:
        node.destroy_node = stuck_in_teardown     # a join in the DDS teardown that never returns
    return node


def slow_stop(node):
    time.sleep(2.0)           # a stop callback (a bag closing) may take longer than the timeout


def stuck_in_teardown():
    never.wait()


sys.exit(cli.run_node(factory, 'doc', [], name='run_node_teardown', on_stop=slow_stop))
'''


def test_a_teardown_that_blocks_dumps_the_stacks_and_exits_with_an_error():
    proc = subprocess.run([sys.executable, '-c', TEARDOWN.format(stuck=True)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 1, proc.stderr
    # faulthandler's dump names the frame where the teardown waits
    assert 'Timeout' in proc.stderr and 'stuck_in_teardown' in proc.stderr, proc.stderr


def test_the_nodes_stop_callbacks_are_not_cut_short_by_the_teardown_timeout():
    proc = subprocess.run([sys.executable, '-c', TEARDOWN.format(stuck=False)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert 'Timeout' not in proc.stderr, proc.stderr


STARTUP_SIGNAL = '''
import os
import signal
import sys
import time
import rclpy
from rclpy.node import Node
from tplatform_core.ros.cli import run_nodes


def built():
    return Node('run_node_built')


def interrupted():
    node = Node('run_node_interrupted')
    os.kill(os.getpid(), signal.SIGINT)      # Ctrl-C while the start-up runs
    deadline = time.monotonic() + 60.0
    while rclpy.ok() and time.monotonic() < deadline:
        time.sleep(0.01)                      # rclpy's handler shuts the context down
    return node


sys.exit(run_nodes((built, interrupted), 'doc', [], name='run_node_startup',
                   on_stop=(lambda node: print('stopped', node.get_name(), flush=True),) * 2))
'''


def test_ctrl_c_during_the_start_up_stops_the_nodes_built_and_exits_cleanly():
    """The executor is made on a context the signal has shut down: no traceback, exit 0, and
    every node built runs its stop callback (a recorder closes its bag)."""
    proc = subprocess.run([sys.executable, '-c', STARTUP_SIGNAL], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert 'Traceback' not in proc.stderr and 'Exception ignored' not in proc.stderr, proc.stderr
    assert proc.stdout.split() == ['stopped', 'run_node_built', 'stopped', 'run_node_interrupted']


FROZEN = '''
import gc
import sys
import rclpy
from rclpy.node import Node
from tplatform_core.ros.cli import run_node


def factory():
    node = Node('run_node_frozen')

    def tick():
        # the start-up's objects (the node among them) are out of the collector's reach ...
        frozen = gc.get_freeze_count()
        tracked = any(o is node for o in gc.get_objects())
        # ... and garbage made while spinning is still collected
        cycle = []
        cycle.append(cycle)
        del cycle
        print(frozen, tracked, gc.collect(), flush=True)
        rclpy.shutdown()

    node.create_timer(0.01, tick)
    return node


sys.exit(run_node(factory, 'doc', [], name='run_node_frozen'))
'''


def test_the_start_up_objects_are_frozen_out_of_the_garbage_collector():
    proc = subprocess.run([sys.executable, '-c', FROZEN], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    frozen, tracked, collected = proc.stdout.split()[:3]
    assert int(frozen) > 10_000 and tracked == 'False' and int(collected) >= 1

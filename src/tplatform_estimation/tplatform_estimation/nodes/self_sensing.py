"""self_sensing: capacitance_estimator and pose_estimator composed in one process.

The same two nodes as the executables capacitance_estimator and pose_estimator (same names,
topics, parameters, services and /diagnostics), built in one process and spun by one
executor (rclpy's way of composing nodes, as ros2/examples' composed executors). The pair
then costs one process's executor and DDS participant instead of two, and the actuator
states go from the RLS to the EKF in process (tplatform_core.ros.intra_process): the EKF's
callback runs with the bytes the RLS publishes, at the publish, with no DDS reader, queue or
wake-up between them. They are still published on tplatform/actuator_state for everyone
else (a recorder, a listener); the composed EKF takes only its own RLS's states, not those
of another process (run the two nodes apart for that). Estimates are the same as with two
processes (same bytes, same code), so a bag replay and the offline evaluation agree either
way. What is lost is isolation: the two nodes stop together, and a node killed cannot be
restarted alone. The CPU figures on /diagnostics (cpu_share,
cpu_time_total [s]) are the process's: both nodes report the pair's cost; numerics_time_total
[s] stays each node's own.

Parameters go to each node by its name: the node-name sections of a --params-file (the
installed config/estimation/*.yaml have them), or ``-p NODE:KEY:=VALUE``; a bare
``-p KEY:=VALUE`` goes to both nodes (use_sim_time). Remappings and ``-r __ns:=`` apply to
both. A configuration error of either node stops the process with exit code 2.

Examples (this machine; ``ros2 run`` on a robot PC):
    ./tplatform run tplatform_estimation self_sensing
    ./tplatform run tplatform_estimation self_sensing --ros-args -p pose_estimator:model:=EKF3 \
        -p capacitance_estimator:forgetting_factor:=0.95
The launch file starts it by default (composed:=true; composed:=false: two processes).
"""
from __future__ import annotations

import sys
from functools import partial

from tplatform_core.params import ParameterError
from tplatform_core.ros.cli import run_nodes
from tplatform_core.ros.intra_process import IntraProcess
from tplatform_estimation.nodes.capacitance_estimator import CapacitanceEstimatorNode
from tplatform_estimation.nodes.pose_estimator import PoseEstimatorNode

#: its nodes, in the order built: tplatform_estimation.nodes.COMPOSED_NODES[EXECUTABLE]
EXECUTABLE = 'self_sensing'


def main(argv: list[str] | None = None) -> int:
    # the RLS first: the EKF's input subscription finds its publisher in the bus
    bus = IntraProcess()
    return run_nodes((partial(CapacitanceEstimatorNode, intra_process=bus),
                      partial(PoseEstimatorNode, intra_process=bus)), __doc__, argv,
                     name=EXECUTABLE, startup_errors=(ParameterError,))


if __name__ == '__main__':
    sys.exit(main())

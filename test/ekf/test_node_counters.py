"""pose_estimator's /diagnostics counters are since the node started: recoveries_total counts
every re-initialisation and last_recovery names the last one, also across a reconfiguration
that rebuilt the model (the estimator's own list of recoveries restarts then).

The node runs in this process; its handler is called with ActuatorState messages and its
report is read from what it publishes on /diagnostics (publishers replaced by recorders).
"""
from __future__ import annotations


import numpy as np
import pytest

from rclpy.serialization import serialize_message
from tplatform_testing import Capture
from tplatform_estimation.ekf.estimator import EstimatorStatus
from tplatform_estimation.ekf.models import platform_p
from tplatform_estimation.ekf.simulation import synthetic_run

STAMP0 = 1_765_000_000_000_000_000
MS = 1_000_000
GAP_NS = 1_000_000_000          # an input gap far beyond staleness_timeout: a re-initialisation


@pytest.fixture(scope='module')
def sim():
    return synthetic_run(platform_p('paper_appendix.yaml', 'EKF2'), duration=0.3,
                         frequency=1.0, noise_std=1e-5, seed=3)


@pytest.fixture
def node(rclpy_context):
    from tplatform_estimation.nodes.pose_estimator import PoseEstimatorNode
    node = PoseEstimatorNode()
    from geometry_msgs.msg import PoseWithCovarianceStamped, TwistWithCovarianceStamped
    from tplatform_interfaces.msg import PlatformState
    for name, msg_type in (('_state_pub', PlatformState), ('_pose_pub', PoseWithCovarianceStamped),
                           ('_twist_pub', TwistWithCovarianceStamped)):
        setattr(node, name, Capture(msg_type))
    node._diagnostics.publisher = Capture()
    yield node
    node.destroy_node()


def actuator_state(sim, k: int, stamp_ns: int):
    from tplatform_interfaces.msg import ActuatorState
    msg = ActuatorState()
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp_ns, 10**9)
    msg.last_sequence = 0
    msg.length = sim.z[k].tolist()
    msg.drive_voltage = np.sqrt(sim.u[k]).tolist()
    msg.valid = [True, True]
    return msg


def filter_report(node) -> dict[str, str]:
    """The values of the node's next periodic /diagnostics report."""
    node._diagnostics.publish()
    arr = node._diagnostics.publisher.messages[-1]
    status = next(s for s in arr.status if s.name == 'pose_estimator: filter')
    keys = [kv.key for kv in status.values]
    assert len(keys) == len(set(keys)), f'a key published twice: {keys}'
    return {kv.key: kv.value for kv in status.values}


def test_recoveries_total_counts_recoveries_across_a_reconfiguration(node, sim):
    est = node._estimator
    step = est.step
    recovered = []          # the oracle: every step that re-initialised the filter

    def counting_step(*args, **kwargs):
        rep = step(*args, **kwargs)
        if rep.status is EstimatorStatus.RECOVERED:
            recovered.append(rep.text)
        return rep

    est.step = counting_step
    stamp = STAMP0

    def feed(ks):
        nonlocal stamp
        for k in ks:
            node._on_actuator_state(serialize_message(actuator_state(sim, k, stamp)))
            stamp += MS

    feed(range(0, 50))
    stamp += GAP_NS
    feed(range(50, 100))
    before = filter_report(node)
    assert len(recovered) >= 1 and 'input gap' in recovered[-1], recovered
    assert int(before['recoveries_total']) == len(recovered)

    from rclpy.parameter import Parameter
    result = node.set_parameters([Parameter('model', value='EKF3')])[0]
    assert result.successful, result.reason
    assert est.model.name == 'EKF3' and len(est.recoveries) == 0    # the list restarted
    rebuilt = filter_report(node)
    assert rebuilt['recoveries_total'] == before['recoveries_total']
    assert rebuilt['last_recovery'] == before['last_recovery'] != 'none'
    stamp += GAP_NS
    feed(range(100, 150))
    after = filter_report(node)
    assert len(recovered) >= 2
    # all of them, not only those since the model was rebuilt
    assert int(after['recoveries_total']) == len(recovered) > len(est.recoveries)
    assert after['last_recovery'].startswith('input gap'), after['last_recovery']
    assert after['model'] == 'EKF3'

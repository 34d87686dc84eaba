"""tplatform_core.ros.node_time and StaleWatch on it: staleness on the steady clock without
sim time and on the ROS clock (in /clock steps) with it; latencies refused when the stamps
are on another timeline (a bag replayed without use_sim_time)."""
from __future__ import annotations

import math

import pytest

from tplatform_core.ros.diagnostics import NodeDiagnostics, StaleWatch
from tplatform_core.ros.node_time import LATENCY_LIMIT, NodeTime, offset_text

NS = 1_000_000_000
BAG_T0_NS = 1_700_000_000 * NS          # a recorded bag's stamps (2023)
US = 1e-6


class Clocks:
    """A settable ROS clock [ns], use_sim_time flag and steady clock [s]."""

    def __init__(self, sim: bool) -> None:
        self.ros_ns = 0 if sim else 1_780_000_000 * NS
        self.is_sim = sim
        self.steady = 50.0
        self.warnings: list[str] = []

    def node_time(self) -> NodeTime:
        return NodeTime(lambda: self.ros_ns, lambda: self.is_sim, steady=lambda: self.steady,
                        warn=self.warnings.append)


def test_without_sim_time_staleness_is_steady_and_latency_is_system_time():
    c = Clocks(sim=False)
    t = c.node_time()
    w = StaleWatch(t.now, t.age_slack)
    w.arrived()
    c.ros_ns += 10 * NS                     # a step of the system clock: no effect on age
    c.steady += 0.004
    assert w.age() == pytest.approx(0.004) and t.resolution() == 0.0 == t.age_slack()
    assert t.latency(c.ros_ns - 2_000_000) == pytest.approx(0.002)
    assert t.values()['clock'].startswith('system')


def test_a_replayed_bag_without_sim_time_reports_no_latency_of_years():
    c = Clocks(sim=False)
    t = c.node_time()
    diag = NodeDiagnostics()
    for k in range(3):
        t.sample_latency(diag, BAG_T0_NS + k * 1_000_000)
    assert 'latency' not in diag.summary().spreads
    assert t.off_clock == 3 and t.last_offset == pytest.approx(80e6, rel=0.01)
    assert len(c.warnings) == 1, c.warnings                     # logged once
    assert 'years' in c.warnings[0] and 'use_sim_time:=true' in c.warnings[0]
    assert t.values()['latency_off_clock_total'] == 3


def test_with_sim_time_staleness_follows_clock_in_its_steps():
    # seconds of ROS time near 1.7e9 s carry 0.24 us of rounding: hence US
    c = Clocks(sim=True)
    t = c.node_time()
    w = StaleWatch(t.now, t.age_slack)
    assert math.isnan(t.now()) and t.latency(BAG_T0_NS) is None      # no /clock yet
    w.arrived()
    assert math.isnan(w.age()) and not w.age() > 0.0                 # unknown: never stale
    c.ros_ns = BAG_T0_NS                                              # first /clock
    w.arrived()
    c.steady += 30.0                        # a paused replay: wall time passes, ROS time not
    assert w.age() == pytest.approx(0.0, abs=US)
    c.ros_ns += 25_000_000                  # /clock at 40 Hz: one step of 25 ms
    # the arrival may have been just before this step: the smallest age consistent is 0
    assert w.age() == pytest.approx(0.0, abs=US)
    assert t.resolution() == pytest.approx(0.025, abs=US)     # learnt from the readings
    # and this step's input may still be on its way: two steps read as no age
    c.ros_ns += 25_000_000
    assert w.age() == pytest.approx(0.0, abs=US) and t.age_slack() == pytest.approx(0.05)
    c.ros_ns += 25_000_000
    assert w.age() == pytest.approx(0.025, abs=US)
    c.ros_ns += 10 * 25_000_000             # steps missed between readings: still 25 ms
    assert w.age() == pytest.approx(0.275, abs=US)
    assert t.resolution() == pytest.approx(0.025, abs=US)
    w.mark_stale()
    assert w.arrived() == pytest.approx(0.275, abs=US)
    assert t.values()['clock'].startswith('ros /clock')


def test_with_sim_time_latency_is_on_the_bag_timeline():
    c = Clocks(sim=True)
    t = c.node_time()
    c.ros_ns = BAG_T0_NS + 5_000_000
    assert t.latency(BAG_T0_NS) == pytest.approx(0.005)
    # a /clock from elsewhere (wall time) while the input is a replay: refused, with a hint
    c.ros_ns = BAG_T0_NS + int(2 * LATENCY_LIMIT * NS)
    assert t.latency(BAG_T0_NS) is None and 'same' in c.warnings[0]


def test_offset_text_uses_years_only_when_it_is_that_large():
    assert offset_text(2.5) == '2.5 s'
    assert '56.0 years' in offset_text(56.0 * 365.25 * 86400)


def test_of_a_node_follows_a_change_of_use_sim_time(rclpy_context):
    from rclpy.parameter import Parameter
    node = rclpy_context.create_node('node_time_probe')
    try:
        t = NodeTime.of(node)
        # without /clock the latency is on the node's ROS clock, which is the system clock
        before = node.get_clock().now().nanoseconds
        latency = t.latency(before)
        after = node.get_clock().now().nanoseconds
        assert not t.sim and latency is not None and 0.0 <= latency <= (after - before) * 1e-9
        assert node.set_parameters([Parameter('use_sim_time', value=True)])[0].successful
        assert t.sim and math.isnan(t.now()) and t.latency(BAG_T0_NS) is None   # no /clock
        assert node.set_parameters([Parameter('use_sim_time', value=False)])[0].successful
        assert not t.sim
    finally:
        node.destroy_node()

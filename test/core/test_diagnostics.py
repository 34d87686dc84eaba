"""tplatform_core.ros.diagnostics: counters, event throttle, per-period statistics, input
period and staleness (pure, no rclpy), and the thin reporter and one-shot timer against a
stand-in node."""
from __future__ import annotations

import math
import threading

import pytest

from tplatform_core.ros.diagnostics import (EVENT_MIN_INTERVAL, DiagnosticsReporter,
                                            InputPeriod, NodeDiagnostics, OneShotTimer, Spread,
                                            StaleWatch, key_values, value_text)


class FakeClock:
    """A settable clock [s]."""

    def __init__(self, t: float = 100.0) -> None:
        self.t = t

    def __call__(self) -> float:
        return self.t


def diagnostics(counters=('a', 'b'), **kwargs) -> tuple[NodeDiagnostics, FakeClock, FakeClock]:
    clock, cpu = FakeClock(), FakeClock(5.0)
    return NodeDiagnostics(counters, clock=clock, cpu_clock=cpu, **kwargs), clock, cpu


# --------------------------------------------------------------------------- pure part

def test_spread_of_samples_and_of_none():
    s = Spread.of([float(k) for k in range(1, 101)])
    assert s.p50 == pytest.approx(50.5) and s.p99 == pytest.approx(99.01) and s.max == 100.0
    empty = Spread.of([])
    assert math.isnan(empty.p50) and math.isnan(empty.p99) and math.isnan(empty.max)


def test_values_are_texts_in_order():
    kv = key_values({'x [s]': 1.0 / 3.0, 'n_total': 3, 'stale': False, 'nan': math.nan})
    assert [(k.key, k.value) for k in kv] == [('x [s]', '0.333333'), ('n_total', '3'),
                                              ('stale', 'False'), ('nan', 'nan')]
    assert value_text(2.5e-7) == '2.5e-07'


def test_counters_one_dict_published_as_name_total_in_declared_order():
    d, _, _ = diagnostics(('messages', 'recoveries'))
    assert d.summary().total_values() == {'messages_total': 0, 'recoveries_total': 0}
    assert d.count('recoveries') == 1
    assert d.count('messages', 3) == 3
    d.tick('blocks')                             # per period only: no total
    s = d.summary()
    assert s.total_values() == {'messages_total': 3, 'recoveries_total': 1}
    assert s.counts == {'recoveries': 1, 'messages': 3, 'blocks': 1}
    d.close_period()
    s = d.summary()
    assert s.counts == {} and s.total_values() == {'messages_total': 3, 'recoveries_total': 1}


def test_events_are_throttled_and_kept_for_the_period():
    d, clock, _ = diagnostics(keep=3)
    assert d.event('first')                              # the first event is due at once
    clock.t += 0.5 * EVENT_MIN_INTERVAL
    assert not d.event('second')                         # too soon: carried by a later report
    assert not d.report_due()
    clock.t += 0.6 * EVENT_MIN_INTERVAL
    assert d.report_due()                                # a state change without a text
    assert not d.event('third')
    clock.t += 1.1 * EVENT_MIN_INTERVAL
    assert d.event('fourth')
    s = d.summary()
    assert s.events == ('second', 'third', 'fourth')     # the newest `keep`
    assert s.event_count == 4 and s.event_text() == 'second | third | fourth'
    assert d.summary().events == s.events                # an event report keeps them
    assert d.close_period().events == s.events           # the periodic one carries them ...
    assert d.summary().events == () and d.summary().event_count == 0    # ... and ends them


def test_period_rate_cpu_share_and_samples():
    d, clock, cpu = diagnostics()
    for k in range(10):
        d.count('a')
        d.sample('latency', 1e-3 * (k + 1))
    clock.t += 2.0
    cpu.t += 0.5
    s = d.summary()
    assert s.event                                        # summary(): an event report
    assert s.elapsed == pytest.approx(2.0)
    assert s.rate('a') == pytest.approx(5.0) and s.rate('unknown') == 0.0
    assert s.cpu_share == pytest.approx(0.25)
    assert s.spread('latency').max == pytest.approx(10e-3)
    assert math.isnan(s.spread('processing_time').p50)   # a series without samples
    closed = d.close_period()
    assert not closed.event and closed.spread('latency').p50 == pytest.approx(5.5e-3)
    clock.t += 1.0
    cpu.t += 0.1
    s = d.summary()
    assert s.elapsed == pytest.approx(1.0) and s.cpu_share == pytest.approx(0.1)
    assert s.spreads == {} and s.rate('a') == 0.0


def test_a_sample_from_another_thread_lands_in_exactly_one_period():
    d = NodeDiagnostics()
    n = 20000
    per_period: list[int] = []

    def produce():
        for _ in range(n):
            d.tick('samples')
            d.sample('lag', 1.0)

    thread = threading.Thread(target=produce)
    thread.start()
    while thread.is_alive():          # periodic reports racing the producer
        per_period.append(d.close_period().counts.get('samples', 0))
    thread.join()
    per_period.append(d.close_period().counts.get('samples', 0))
    assert sum(per_period) == n


def test_input_period_is_the_lower_envelope_of_the_stamp_steps():
    p = InputPeriod(10e-3)
    ms = 1_000_000
    t = 0
    assert p.update(t) == pytest.approx(10e-3)           # one stamp: nothing learnt
    for _ in range(5):
        t += ms
        p.update(t)
    assert p.period == pytest.approx(1e-3)
    t += 2 * ms                                           # a lost message is not a period ...
    p.update(t)
    assert p.period == pytest.approx(1e-3, rel=2e-3)      # ... it creeps by 1e-3 of the step
    p.update(t)                                           # duplicate / backwards: ignored
    p.update(t - 5 * ms)
    t += 3 * ms                                           # after the backwards stamp: ignored
    p.update(t)
    assert p.period == pytest.approx(1e-3, rel=1e-2)
    t += 10 * ms                                          # a pause: ignored
    before = p.period
    p.update(t)
    assert p.period == before


def test_stale_watch_marks_once_and_measures_the_silence():
    clock = FakeClock()
    w = StaleWatch(clock)
    assert not w.seen and w.age() == math.inf and math.isnan(w.last_silence)
    assert w.arrived() is None and math.isnan(w.resume_age())
    clock.t += 0.25
    assert w.age() == pytest.approx(0.25)
    assert w.mark_stale() and not w.mark_stale()          # one stale event per silence
    assert w.stale
    clock.t += 1.0
    assert w.arrived() == pytest.approx(1.25)
    assert not w.stale and w.last_silence == pytest.approx(1.25)
    clock.t += 0.5
    assert w.arrived() is None and w.last_silence == pytest.approx(1.25)
    assert w.resume_age() == pytest.approx(0.5)          # the silence ended 0.5 s ago
    # a shorter silence after it is the last one, and the longest stays
    clock.t += 0.004
    w.mark_stale()
    assert w.arrived() == pytest.approx(0.004)
    assert w.last_silence == pytest.approx(0.004) and w.longest_silence == pytest.approx(1.25)
    assert w.resume_age() == 0.0


# --------------------------------------------------------------------------- rclpy part

class FakeTimer:
    def __init__(self, period: float, callback, autostart: bool = True) -> None:
        self.timer_period_ns = int(round(period * 1e9))
        self.callback = callback
        self.running = autostart
        self.resets = 0

    def cancel(self) -> None:
        self.running = False

    def reset(self) -> None:
        self.running = True
        self.resets += 1


class FakePublisher:
    def __init__(self) -> None:
        self.messages: list = []

    def publish(self, msg) -> None:
        self.messages.append(msg)


class FakeNode:
    """What the reporter and the timer use of an rclpy Node."""

    def __init__(self) -> None:
        self.timers: list[FakeTimer] = []
        self.destroyed: list[FakeTimer] = []
        self.publishers: list[tuple[str, FakePublisher]] = []

    def create_timer(self, period, callback, autostart=True):
        timer = FakeTimer(period, callback, autostart)
        self.timers.append(timer)
        return timer

    def destroy_timer(self, timer) -> None:
        self.destroyed.append(timer)

    def create_publisher(self, msg_type, topic, depth):
        pub = FakePublisher()
        self.publishers.append((topic, pub))
        return pub

    def get_clock(self):
        from rclpy.clock import Clock, ClockType     # message conversion only; no rclpy.init
        return Clock(clock_type=ClockType.SYSTEM_TIME)


def test_reporter_publishes_the_nodes_statuses_periodically_and_on_due_events():
    from diagnostic_msgs.msg import DiagnosticStatus

    node = FakeNode()
    clock = FakeClock()
    built = []

    def build(period):
        built.append(period)
        return [DiagnosticStatus(name='n: s', message=period.event_text(),
                                 values=key_values(period.total_values()))]

    rep = DiagnosticsReporter(node, build, 0.5, NodeDiagnostics(('faults',), clock=clock))
    topic, pub = node.publishers[0]
    assert topic == '/diagnostics' and node.timers[0].timer_period_ns == 500_000_000
    rep.state.count('faults')
    rep.event('fault one')                                # due: published at once
    rep.event('fault two')                                # throttled
    assert len(pub.messages) == 1 and built[-1].event
    assert pub.messages[0].status[0].message == 'fault one'
    node.timers[0].callback()                             # the periodic report
    assert len(pub.messages) == 2 and not built[-1].event
    status = pub.messages[1].status[0]
    assert status.message == 'fault one | fault two'
    assert [(kv.key, kv.value) for kv in status.values] == [('faults_total', '1')]
    node.timers[0].callback()                             # a new period: no events
    assert pub.messages[2].status[0].message == ''
    assert rep.counters == {'faults': 1}
    rep.set_period(0.2)
    assert node.destroyed == [node.timers[0]] and node.timers[-1].timer_period_ns == 200_000_000


def test_one_shot_timer_resets_rebuilds_on_a_new_timeout_and_disarms_when_fired():
    node = FakeNode()
    fired = []
    timer = OneShotTimer(node, lambda: fired.append(True), 3e-3)
    first = node.timers[0]
    assert not first.running                              # armed by the first input
    timer.arm(3e-3)
    assert first.running and first.resets == 1 and len(node.timers) == 1
    timer.arm(3.3e-3, tolerance=0.2)                      # within tolerance: a reset
    assert len(node.timers) == 1 and first.resets == 2
    timer.arm(3.3e-3)                                     # exact: rebuilt
    assert len(node.timers) == 2 and node.destroyed == [first]
    assert timer.timeout == pytest.approx(3.3e-3)
    node.timers[-1].callback()
    assert fired == [True] and not node.timers[-1].running

"""bag_player's pacing and /clock (nodes.bag_clock.Pacer) on a fake wall clock: ticks carry
exact bag times, come through gaps between messages, precede the messages they are due
before, and the last one is the bag's end."""
from __future__ import annotations

import pytest

from tplatform_estimation.nodes.bag_clock import NS_PER_S, Pacer

T0 = 1_700_000_000 * NS_PER_S
MS = 1_000_000


class Wall:
    """A fake monotonic clock [s] that sleep() advances; logs what was sent when."""

    def __init__(self) -> None:
        self.t = 10.0
        self.sent: list[tuple[str, int, float]] = []

    def sleep(self, dt: float) -> None:
        assert dt > 0.0
        self.t += dt

    def clock(self, t_ns: int) -> None:
        self.sent.append(('clock', t_ns, self.t))

    def message(self, t_ns: int) -> None:
        self.sent.append(('msg', t_ns, self.t))


def replay(log_times_ns, rate, hz):
    wall = Wall()
    pacer = Pacer(rate, hz, wall.clock, sleep=wall.sleep, monotonic=lambda: wall.t)
    for t in log_times_ns:
        pacer.before(t)
        wall.message(t)
    pacer.finish(log_times_ns[-1] if log_times_ns else None)
    return wall.sent, pacer


def test_ticks_follow_the_bag_at_the_rate_and_through_a_gap():
    # 1 kHz for 100 ms, a 200 ms gap, 1 kHz for 100 ms; 2x speed, 50 ticks per wall second
    logs = [T0 + k * MS for k in range(100)] + [T0 + (300 + k) * MS for k in range(100)]
    sent, pacer = replay(logs, rate=2.0, hz=50.0)
    clocks = [(t, w) for kind, t, w in sent if kind == 'clock']
    step = 40 * MS                               # rate / hz of bag time per tick
    assert [t for t, _ in clocks[:-1]] == [T0 + k * step for k in range(len(clocks) - 1)]
    assert clocks[-1][0] == logs[-1]             # the final clock: the bag's end
    # ticks in the gap (100..300 ms of bag time) keep the clock moving
    assert sum(1 for t, _ in clocks if T0 + 100 * MS < t < T0 + 300 * MS) == 5
    for t, w in clocks[:-1]:                     # each at its wall time: 1 / hz apart
        assert w == pytest.approx(10.0 + (t - T0) / NS_PER_S / 2.0)
    for kind, t, w in sent:                      # messages at their wall time too
        if kind == 'msg':
            assert w == pytest.approx(10.0 + (t - T0) / NS_PER_S / 2.0)
    # a tick due at or before a message goes out before it: the clock never lags by more
    last_clock = None
    for kind, t, _ in sent:
        if kind == 'clock':
            last_clock = t
        else:
            assert last_clock is not None and 0 <= t - last_clock < step
    assert pacer.ticks_sent == len(clocks)


def test_as_fast_as_possible_ticks_per_bag_second_without_sleeping():
    logs = [T0 + k * MS for k in range(1000)]
    wall = Wall()
    pacer = Pacer(0.0, 100.0, wall.clock, sleep=lambda dt: pytest.fail('slept'),
                  monotonic=lambda: wall.t)
    for t in logs:
        pacer.before(t)
    pacer.finish(logs[-1])
    assert [t for _, t, _ in wall.sent] == [T0 + k * 10 * MS for k in range(100)] + [logs[-1]]


def test_no_clock_only_paces():
    wall = Wall()
    pacer = Pacer(1.0, None, None, sleep=wall.sleep, monotonic=lambda: wall.t)
    pacer.before(T0)
    pacer.before(T0 + 500 * MS)
    pacer.finish(T0 + 500 * MS)
    assert wall.t == pytest.approx(10.5) and pacer.ticks_sent == 0
    with pytest.raises(ValueError):
        Pacer(1.0, 0.0, wall.clock)

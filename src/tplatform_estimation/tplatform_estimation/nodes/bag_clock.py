"""Pacing of a replay and the /clock it publishes (bag_player; no rclpy here).

The replay follows the bag's log times (the recorder's receive times, as ``ros2 bag play``
does): the message logged at bag time t is due at wall time ``t_wall0 + (t - t_bag0) / rate``.
With a clock rate ``hz``, /clock ticks at bag times ``t_bag0 + k rate / hz`` (k = 0, 1, ...),
each due at wall time ``t_wall0 + k / hz``: ``hz`` ticks per wall second, each carrying the
exact bag time of its tick, also through gaps between messages (so that a node under
use_sim_time sees the time of a silence pass and reports it stale). A tick due at or
before a message is sent before it: a subscriber's clock never lags a message by more than
one tick. With ``rate`` 0 (as fast as possible) nothing sleeps, and ticks are every
``1 / hz`` of bag time, sent before the first message past each. The first tick (bag time
of the first message) goes out before the first message, and :meth:`Pacer.finish` sends
the last message's log time.
"""
from __future__ import annotations

import time
from typing import Callable

#: ros2 bag play --clock's default rate [Hz of wall time].
DEFAULT_CLOCK_HZ = 40.0

NS_PER_S = 1_000_000_000


class Pacer:
    """Sleeps until each message is due and sends the /clock ticks due before it.

    ``rate``: playback speed factor (0: no pacing); ``clock_hz``: /clock ticks per second
    (None: no /clock); ``publish_clock(t_ns)``: sends one /clock of bag time ``t_ns``;
    ``sleep`` and ``monotonic`` [s] are injectable for tests.
    """

    def __init__(self, rate: float, clock_hz: float | None = None,
                 publish_clock: Callable[[int], None] | None = None, *,
                 sleep: Callable[[float], None] = time.sleep,
                 monotonic: Callable[[], float] = time.monotonic) -> None:
        if rate < 0.0 or (clock_hz is not None and not clock_hz > 0.0):
            raise ValueError('rate must be >= 0 and the clock rate > 0')
        self.rate = rate
        self.clock_hz = clock_hz
        self._publish_clock = publish_clock if clock_hz is not None else None
        self._sleep = sleep
        self._monotonic = monotonic
        self._t_bag0: int | None = None
        self._t_wall0 = 0.0
        self._tick = 0                 # index of the next tick
        self.ticks_sent = 0
        self.last_clock_ns: int | None = None
        # bag time between ticks [ns]: rate / hz of bag time per tick (rate 0: 1 / hz)
        self._tick_ns = 0.0 if clock_hz is None else (rate or 1.0) * NS_PER_S / clock_hz

    def _wait_until(self, wall: float) -> None:
        delay = wall - self._monotonic()
        if delay > 0.0:
            self._sleep(delay)

    def _send(self, t_ns: int) -> None:
        assert self._publish_clock is not None
        self._publish_clock(t_ns)
        self.last_clock_ns = t_ns
        self.ticks_sent += 1

    def before(self, log_time_ns: int) -> None:
        """Return when the message logged at ``log_time_ns`` [ns] is due, having sent every
        /clock tick due at or before it."""
        if self._t_bag0 is None:
            self._t_bag0 = log_time_ns
            self._t_wall0 = self._monotonic()
        if self._publish_clock is not None:
            while True:
                tick_ns = self._t_bag0 + int(round(self._tick * self._tick_ns))
                if tick_ns > log_time_ns:
                    break
                if self.rate > 0.0:
                    self._wait_until(self._t_wall0 + self._tick / self.clock_hz)
                self._send(tick_ns)
                self._tick += 1
        if self.rate > 0.0:
            self._wait_until(self._t_wall0 + (log_time_ns - self._t_bag0) / NS_PER_S / self.rate)

    def finish(self, last_log_time_ns: int | None) -> None:
        """After the last message: one /clock with its log time, so that the clock ends at
        the end of the bag (unless a tick already carried it)."""
        if (self._publish_clock is not None and last_log_time_ns is not None
                and self.last_clock_ns != last_log_time_ns):
            self._send(last_log_time_ns)


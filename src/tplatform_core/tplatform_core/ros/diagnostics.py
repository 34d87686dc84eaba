"""/diagnostics scaffolding shared by the nodes: counters, throttled events, per-period
statistics, the periodic report and input staleness.

The pure part (no rclpy, testable on its own):

* ``NodeDiagnostics``: totals since the node started (one dict, one name per counter, published
  as ``<name>_total``), per-period counts and samples (``Spread``: p50/p99/max), the CPU share
  of the period and the event log (recent texts for the status message; a report is due at
  most every ``EVENT_MIN_INTERVAL``);
* ``InputPeriod``: the input period learnt from the message stamps;
* ``StaleWatch``: arrival times, the stale flag, stale events and the silence on resume, on
  a clock of the node's choice (``ros.node_time``: the ROS clock under use_sim_time);
* ``status_name`` / ``hardware_id``: the names that keep the statuses of two namespaces apart.

The rclpy-facing part is thin: ``DiagnosticsReporter`` publishes a DiagnosticArray built by
the node's callback from a ``PeriodSummary``, on a timer and on events; ``OneShotTimer`` is
a timer re-armed by every input message (the staleness timeout).
"""
from __future__ import annotations

import math
import threading
import time
from collections import deque
from dataclasses import dataclass
from typing import Any, Callable, Iterable, Mapping, Sequence

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

from tplatform_core.topics import DIAGNOSTICS_TOPIC, normalise_namespace, qualified

# Event-driven reports go out at most this often [s]: a flapping input must not flood
# /diagnostics; what happened in between is carried by the next report.
EVENT_MIN_INTERVAL = 0.1
# Event texts kept for the status message of the period (the newest).
RECENT_EVENTS = 5
# Default depth of the /diagnostics publisher (reliable): reports are small and rare.
DIAGNOSTICS_QUEUE_DEPTH = 10

Clock = Callable[[], float]


# --------------------------------------------------------------------------- pure part

@dataclass(frozen=True)
class Spread:
    """Median, 99th percentile and maximum of a period's samples (NaN without samples),
    in the samples' unit."""

    p50: float = math.nan
    p99: float = math.nan
    max: float = math.nan

    @classmethod
    def of(cls, samples: Sequence[float]) -> Spread:
        if len(samples) == 0:
            return cls()
        a = np.asarray(samples, dtype=np.float64)
        return cls(float(np.median(a)), float(np.percentile(a, 99)), float(np.max(a)))


def qualified_node_name(namespace: str, name: str) -> str:
    """A node's fully qualified name without its leading '/': 'robot_a/pose_estimator', and
    'pose_estimator' in the root namespace."""
    ns = normalise_namespace(namespace).strip('/')
    return f'{ns}/{name}' if ns else name


def status_name(namespace: str, node_name: str, task: str) -> str:
    """'<node>: <task>' with the node's fully qualified name (without the leading '/').

    /diagnostics is one absolute topic for the whole robot, so two platforms in two
    namespaces must differ in the status names. In the root namespace this is
    diagnostic_updater's own '<node name>: <task>', so dashboards and aggregator
    configurations written for a single platform keep matching."""
    return f'{qualified_node_name(namespace, node_name)}: {task}'


def hardware_id(namespace: str, hardware: str) -> str:
    """The hardware_id of a status: ``hardware`` (a namespace-relative name such as
    'tplatform/dea1') under the node's namespace, without the leading '/' ('tplatform/dea1' in
    the root namespace, 'robot_a/tplatform/dea1' in /robot_a)."""
    return qualified(hardware, namespace).lstrip('/')


def value_text(value: Any) -> str:
    """The KeyValue text of a value: floats with 6 significant digits, the rest as str."""
    if isinstance(value, (float, np.floating)):
        return f'{float(value):.6g}'
    return str(value)


def key_values(values: Mapping[str, Any]) -> list[KeyValue]:
    """KeyValues of ``values`` in their order (``value_text`` of each)."""
    return [KeyValue(key=k, value=value_text(v)) for k, v in values.items()]


@dataclass(frozen=True)
class PeriodSummary:
    """What the node's status callback reports from: the period since the last periodic
    report (``event``: an event report inside that period, which goes on)."""

    elapsed: float                          # length of the period so far [s]
    cpu_share: float                        # process CPU time / elapsed [-] (1.0 = one core)
    counts: Mapping[str, int]               # per-period counts (count() and tick())
    spreads: Mapping[str, Spread]           # per-period samples by series
    events: tuple[str, ...]                 # recent event texts of the period, oldest first
    event_count: int                        # events of the period (also those not kept)
    totals: Mapping[str, int]               # counters since the node started
    event: bool = False
    now: float = 0.0                        # clock time of the summary [s]

    def rate(self, name: str) -> float:
        """Per-period count ``name`` per second [1/s]."""
        return self.counts.get(name, 0) / self.elapsed

    def spread(self, series: str) -> Spread:
        return self.spreads.get(series, Spread())

    def total_values(self) -> dict[str, int]:
        """``{'<name>_total': count}`` of every counter, in declaration order."""
        return {f'{name}_total': n for name, n in self.totals.items()}

    def event_text(self, separator: str = ' | ') -> str:
        return separator.join(self.events)


class NodeDiagnostics:
    """Counters, event log and per-period statistics of one node (thread-safe: a node may
    count from a pacing thread and report from the executor).

    ``counters``: the names of the totals, declared up front so that every report carries
    them (zero included) in a fixed order. ``clock`` [s] and ``cpu_clock`` [s] are
    injectable for tests.
    """

    def __init__(self, counters: Iterable[str] = (), *,
                 min_event_interval: float = EVENT_MIN_INTERVAL, keep: int = RECENT_EVENTS,
                 clock: Clock = time.monotonic, cpu_clock: Clock = time.process_time) -> None:
        self._lock = threading.Lock()
        self._clock = clock
        self._cpu_clock = cpu_clock
        self.min_event_interval = min_event_interval
        self.counters: dict[str, int] = {name: 0 for name in counters}
        self._recent: deque[str] = deque(maxlen=keep)
        self._event_count = 0
        # -inf: the first event is reported at once, whatever the clock's origin
        self._last_event = -math.inf
        self._counts: dict[str, int] = {}
        self._samples: dict[str, list[float]] = {}
        self._period_start = clock()
        self._cpu_start = cpu_clock()

    # -- counting
    def count(self, name: str, n: int = 1) -> int:
        """Add ``n`` to total ``name`` and to its per-period count; returns the total."""
        with self._lock:
            total = self.counters.get(name, 0) + n
            self.counters[name] = total
            self._counts[name] = self._counts.get(name, 0) + n
            return total

    def tick(self, name: str, n: int = 1) -> None:
        """Add ``n`` to the per-period count ``name`` only (no total is published)."""
        with self._lock:
            self._counts[name] = self._counts.get(name, 0) + n

    def sample(self, series: str, value: float) -> None:
        """One sample of ``series`` (its unit is the caller's: seconds by convention)."""
        with self._lock:
            self._samples.setdefault(series, []).append(value)

    # -- events
    def event(self, text: str) -> bool:
        """Log an event; True when a report is due now (the last event report is at least
        min_event_interval old), which the caller then publishes."""
        with self._lock:
            self._recent.append(text)
            self._event_count += 1
        return self.report_due()

    def report_due(self) -> bool:
        """True (and the throttle restarted) when an event report may go out now."""
        now = self._clock()
        with self._lock:
            if now - self._last_event < self.min_event_interval:
                return False
            self._last_event = now
            return True

    # -- periods
    def summary(self, event: bool = True) -> PeriodSummary:
        """The period so far, which goes on (an event report)."""
        with self._lock:
            return self._summary(self._clock(), event)

    def close_period(self) -> PeriodSummary:
        """The whole period (for the periodic report), and a new one started: per-period
        counts, samples and events cleared, totals kept. One step under the lock, so that a
        sample taken meanwhile by another thread lands in one period or the other."""
        now = self._clock()
        with self._lock:
            summary = self._summary(now, event=False)
            self._period_start = now
            self._cpu_start = self._cpu_clock()
            self._counts = {}
            self._samples = {}
            self._recent.clear()
            self._event_count = 0
            return summary

    def _summary(self, now: float, event: bool) -> PeriodSummary:
        elapsed = max(now - self._period_start, 1e-9)
        return PeriodSummary(
            elapsed=elapsed, cpu_share=(self._cpu_clock() - self._cpu_start) / elapsed,
            counts=dict(self._counts), spreads={k: Spread.of(v) for k, v in self._samples.items()},
            events=tuple(self._recent), event_count=self._event_count,
            totals=dict(self.counters), event=event, now=now)


class InputPeriod:
    """The input period [s] learnt from message stamps [ns]: the lower envelope of the stamp
    steps, since a lost message (two periods) or a pause is not a period; it creeps up
    slowly (``creep`` of each step below ``max_ratio`` periods) if the rate really drops."""

    def __init__(self, initial: float, *, floor: float = 1e-5, creep: float = 1e-3,
                 max_ratio: float = 5.0) -> None:
        self.period = initial
        self._floor = floor
        self._creep = creep
        self._max_ratio = max_ratio
        self._last_ns: int | None = None

    def update(self, stamp_ns: int) -> float:
        """Learn from one stamp [ns]; returns the period [s]."""
        last, self._last_ns = self._last_ns, stamp_ns
        if last is not None and stamp_ns > last:
            dt = (stamp_ns - last) * 1e-9
            if dt < self.period:
                self.period = max(dt, self._floor)
            elif dt < self._max_ratio * self.period:
                self.period += self._creep * (dt - self.period)
        return self.period


class StaleWatch:
    """Input arrivals and staleness: ``stale`` once marked, until the next arrival; measures
    the silence [s] that an arrival ends. It counts nothing: the node counts stale events
    and resumes in its NodeDiagnostics, the one source of its totals.

    ``clock`` [s] is the time the input is judged by: monotonic by default; a node passes
    ``NodeTime.now`` (ros.node_time), which is its ROS clock under use_sim_time, so that a
    paused replay is not stale. ``slack`` [s] is how much older than it is an arrival may
    read on that clock (``NodeTime.age_slack``: /clock steps), so ages and silences are the
    smallest consistent with the readings, ``now - arrival - slack`` (at least 0). A clock
    that cannot tell the time yet (NaN: no /clock received) gives NaN ages, which are never
    stale.
    """

    def __init__(self, clock: Clock = time.monotonic, slack: Clock | None = None) -> None:
        self._clock = clock
        self._slack = slack
        self.last_arrival = math.nan        # clock [s]; NaN before the first input
        self.seen = False                   # an input has arrived
        self.stale = False
        self.last_silence = math.nan        # [s]
        self.longest_silence = math.nan     # [s], over the watch's life
        self._last_resume = math.nan        # clock [s] of the arrival that ended last_silence

    def _since(self, t: float, now: float) -> float:
        age = now - t
        if self._slack is not None and age > 0.0:
            age = max(0.0, age - self._slack())
        return age

    def arrived(self) -> float | None:
        """An input arrived now; returns the silence [s] it ends if the input was stale."""
        now = self._clock()
        silence = None
        if self.stale:
            self.stale = False
            silence = self.last_silence = self._since(self.last_arrival, now)
            if not silence <= self.longest_silence:     # NaN before the first
                self.longest_silence = silence
            self._last_resume = now
        self.last_arrival = now
        self.seen = True
        return silence

    def age(self) -> float:
        """Time since the last input [s] (inf before the first, NaN while the clock cannot
        tell)."""
        return self._since(self.last_arrival, self._clock()) if self.seen else math.inf

    def resume_age(self) -> float:
        """Time since the arrival that ended ``last_silence`` [s] (NaN before one): with the
        report's stamp it tells which silence ``last_silence`` is."""
        return self._clock() - self._last_resume

    def mark_stale(self) -> bool:
        """Mark the input stale; True if it was not already (a new stale event)."""
        if self.stale:
            return False
        self.stale = True
        return True


# --------------------------------------------------------------------------- rclpy part

StatusBuilder = Callable[[PeriodSummary], Sequence[DiagnosticStatus]]


class NumericsTimer:
    """Time [s] the calling thread spent inside measured sections (a node's numerics: the
    core calls), since the timer was made; reported beside the process's CPU time, their
    ratio is the numerics' share of the node's cost.

    Wall time (perf_counter), not thread CPU time: the CPU clocks are system calls, on this
    kind of virtual machine tens of microseconds each, which at four calls a message would
    cost more than the numerics they measure. A section is short (microseconds), so its wall
    time is its CPU time unless the thread is preempted inside it.
    """

    __slots__ = ('total', '_start')

    def __init__(self) -> None:
        self.total = 0.0
        self._start = 0.0

    def start(self) -> None:
        self._start = time.perf_counter()

    def stop(self) -> None:
        self.total += time.perf_counter() - self._start

    def values(self) -> dict[str, float]:
        """The /diagnostics keys: process CPU time and the measured part [s], since start."""
        return {'cpu_time_total [s]': time.process_time(),
                'numerics_time_total [s]': self.total}


class DiagnosticsReporter:
    """Publishes the node's DiagnosticArray every ``period`` [s] and on due events.

    ``build`` turns a PeriodSummary into the node's statuses (level, message and values are
    the node's; names from :meth:`status_name`, hardware ids from :meth:`hardware_id`). The
    periodic report closes the period; event reports do not.
    """

    def __init__(self, node: Any, build: StatusBuilder, period: float,
                 diagnostics: NodeDiagnostics | None = None, *,
                 topic: str = DIAGNOSTICS_TOPIC) -> None:
        self._node = node
        self._build = build
        self.state = diagnostics if diagnostics is not None else NodeDiagnostics()
        self.publisher = node.create_publisher(DiagnosticArray, topic, DIAGNOSTICS_QUEUE_DEPTH)
        self._timer = node.create_timer(period, self.publish)

    @property
    def counters(self) -> dict[str, int]:
        return self.state.counters

    def status_name(self, task: str) -> str:
        """The status name of ``task`` for this node (:func:`status_name`)."""
        return status_name(self._node.get_namespace(), self._node.get_name(), task)

    def hardware_id(self, hardware: str) -> str:
        """``hardware`` under this node's namespace (:func:`hardware_id`)."""
        return hardware_id(self._node.get_namespace(), hardware)

    def set_period(self, period: float) -> None:
        """A new report period [s] (the diagnostics_period parameter changed)."""
        self._timer.cancel()
        self._node.destroy_timer(self._timer)
        self._timer = self._node.create_timer(period, self.publish)

    def publish(self, event: bool = False) -> None:
        """Build and publish a report now; a periodic one (not ``event``) closes the period."""
        summary = self.state.summary() if event else self.state.close_period()
        arr = DiagnosticArray()
        arr.header.stamp = self._node.get_clock().now().to_msg()
        arr.status = list(self._build(summary))
        self.publisher.publish(arr)

    def event(self, text: str) -> None:
        """Log an event and publish an event report if one is due."""
        if self.state.event(text):
            self.publish(event=True)

    def report_if_due(self) -> None:
        """Publish an event report if one is due (a change of state without a text)."""
        if self.state.report_due():
            self.publish(event=True)


#: The attribute of a node that lists its OneShotTimers, for an executor that fires them
#: itself (tplatform_core.ros.executor.LeanExecutor).
STEADY_DEADLINES = '_steady_deadlines'


class OneShotTimer:
    """A timer that fires once ``timeout`` [s] after it was last armed (re-armed by every
    input message); firing disarms it until the next ``arm``.

    It is an rcl timer on the node's clock, unless an executor that fires deadlines itself
    :meth:`claim`\ s it: then arming is an assignment of ``due`` on the steady clock
    (time.monotonic) and the executor bounds its wait by it. Resetting an rcl timer wakes
    every wait set that holds it (rcl triggers the timer's guard condition), so an input that
    re-arms the timer would cost a second wake-up per message.
    """

    def __init__(self, node: Any, callback: Callable[[], None], timeout: float) -> None:
        self._node = node
        self._callback = callback
        self._timer = node.create_timer(timeout, self._fire, autostart=False)
        self._timeout = math.nan            # [s], kept here once claimed
        #: [s] on time.monotonic when claimed and armed, else inf
        self.due = math.inf
        self.claimed = False
        node.__dict__.setdefault(STEADY_DEADLINES, []).append(self)

    @property
    def timeout(self) -> float:
        """The armed timeout [s]."""
        return self._timeout if self.claimed else self._timer.timer_period_ns * 1e-9

    def claim(self) -> bool:
        """For an executor that fires :attr:`due` itself (it then calls :meth:`fire`): True,
        and the rcl timer is cancelled for good, unless the node's clock is a ROS clock that
        /clock drives (use_sim_time): the timer must then follow that clock, and stays."""
        if getattr(self._node.get_clock(), 'ros_time_is_active', False):
            return False
        if not self.claimed:
            self.claimed = True
            self._timeout = self._timer.timer_period_ns * 1e-9
            if not self._timer.is_canceled():          # armed: the countdown carries over
                left = self._timer.time_until_next_call()
                self.due = time.monotonic() + (left or 0) * 1e-9
            self._timer.cancel()
        return True

    def arm(self, timeout: float, tolerance: float = 0.0) -> None:
        """Restart the countdown of ``timeout`` [s]. As an rcl timer, it is rebuilt only if
        ``timeout`` differs from the current one by more than ``tolerance`` (relative),
        since a rebuild costs more than a reset on the 1 kHz path."""
        if self.claimed:
            self._timeout = float(timeout)
            self.due = time.monotonic() + self._timeout
        elif abs(self._timer.timer_period_ns - timeout * 1e9) > max(tolerance * timeout * 1e9, 1.0):
            self._node.destroy_timer(self._timer)
            self._timer = self._node.create_timer(timeout, self._fire)
        else:
            self._timer.reset()

    def cancel(self) -> None:
        self.due = math.inf
        self._timer.cancel()

    def fire(self) -> None:
        """Disarm and run the callback (the claiming executor's call when ``due`` passed)."""
        self.due = math.inf
        self._callback()

    def _fire(self) -> None:
        self._timer.cancel()
        self._callback()

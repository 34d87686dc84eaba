"""The time a node judges its input by: staleness and latency, with and without use_sim_time.

* ``use_sim_time`` false (a robot PC): staleness is measured on ``time.monotonic``, which no
  step of the system clock (NTP, a manual set) moves; latency is the node's ROS clock (system
  time) minus the header stamp, which the driver took from the same system clock.
* ``use_sim_time`` true (a bag replayed with ``bag_player --clock`` or ``ros2 bag play
  --clock``, a simulator): the node's ROS clock follows /clock, and the header stamps are on
  that timeline. Staleness and latency are both measured on the ROS clock then, so a paused
  replay is not stale and a replayed bag's latency is that of the replay, not the decades
  between its recording and now.

A ROS clock driven by /clock holds its value between two /clock messages (rclpy sets it on
each), so it advances in steps: 25 ms at ``ros2 bag play``'s default 40 Hz. ``resolution``
is that step, learnt from the readings (the lower envelope of their forward steps, as
``InputPeriod`` learns an input period). An arrival can read older than it is by up to two
steps (``age_slack``): one because the clock holds, and one because the input and /clock
come on different topics: a player sends a step's messages after the step's /clock, the
node may take them before that /clock, and at the instant /clock jumps to the next step the
messages of that step are still on their way. ``StaleWatch`` subtracts the slack and
reports the smallest age consistent with the readings. A latency is resolved to one step.

Before the first /clock message the ROS time of a node under use_sim_time is 0 ("not set"):
``now()`` is NaN then, and no latency is measured.

A latency beyond ``LATENCY_LIMIT`` is no latency of this pipeline (its queues hold 100 ms,
and staleness_timeout is at most 60 s): the stamps come from another timeline, as with a bag
replayed without use_sim_time (stamps years old) or a driver clock that is not synchronised
with the PC's. Such a sample is not taken; it is counted, the offset is reported, and the
first one is logged once with the likely cause.
"""
from __future__ import annotations

import math
import time
from typing import Any, Callable

from tplatform_core.ros.diagnostics import InputPeriod

#: |ROS now - stamp| above which the stamp is taken to be on another timeline [s].
LATENCY_LIMIT = 60.0
#: /clock steps by which an arrival may read older than it is (module docstring).
AGE_SLACK_STEPS = 2
SECONDS_PER_YEAR = 365.25 * 86400.0


def offset_text(seconds: float) -> str:
    """A clock offset [s] for a log line: seconds, or years when it is that large."""
    if abs(seconds) >= SECONDS_PER_YEAR:
        return f'{seconds:.4g} s ({seconds / SECONDS_PER_YEAR:.1f} years)'
    return f'{seconds:.4g} s'


class NodeTime:
    """Seconds for staleness, the /clock resolution and latencies of one node.

    ``ros_ns()``: the node's ROS clock [ns]; ``sim()``: whether it follows /clock
    (use_sim_time; a run-time change takes effect, and the arrival before it is then on the
    other timeline, so the age of the input is wrong until the next arrival); ``steady()``:
    the clock for staleness without sim time [s]; ``warn(text)``: where the one warning
    about stamps off the clock goes. All injectable for tests; :meth:`of` takes them from
    an rclpy node.
    """

    def __init__(self, ros_ns: Callable[[], int], sim: Callable[[], bool], *,
                 steady: Callable[[], float] = time.monotonic,
                 warn: Callable[[str], Any] | None = None,
                 latency_limit: float = LATENCY_LIMIT) -> None:
        self._ros_ns = ros_ns
        self._sim = sim
        self._steady = steady
        self._warn = warn
        self.latency_limit = latency_limit
        # /clock step [s]: inf until two distinct readings, so that the first step sets it
        self._step = InputPeriod(math.inf, floor=1e-9)
        self.off_clock = 0                  # latency samples refused (stamps off the clock)
        self.last_offset = math.nan         # ROS now - stamp of the last refused one [s]

    @classmethod
    def of(cls, node: Any) -> 'NodeTime':
        """The NodeTime of an rclpy node (its ROS clock, its logger for the warning).

        Whether the clock follows /clock is read once and again after every change of
        use_sim_time (rclpy's TimeSource switches the clock in its set-parameters callback,
        before the post-set callbacks run), not on every message: reading it costs 1.5 us,
        the 1 kHz callbacks read the time twice."""
        clock = node.get_clock()
        logger = node.get_logger()
        sim = [clock.ros_time_is_active]

        def refresh(params: list[Any]) -> None:
            if any(p.name == 'use_sim_time' for p in params):
                sim[0] = clock.ros_time_is_active
        node.add_post_set_parameters_callback(refresh)

        def ros_ns() -> int:
            # without /clock the ROS clock is the system clock (rcutils reads CLOCK_REALTIME),
            # as time.time_ns is, which costs no rclpy Time object on the 1 kHz path
            return clock.now().nanoseconds if sim[0] else time.time_ns()
        return cls(ros_ns, lambda: sim[0], warn=lambda text: logger.warning(text))

    def ros_ns(self) -> int:
        """The node's ROS clock now [ns] (the system clock while /clock does not drive it)."""
        return self._ros_ns()

    @property
    def sim(self) -> bool:
        """True while the ROS clock follows /clock (use_sim_time)."""
        return bool(self._sim())

    def _sim_reading(self) -> int:
        """ROS time [ns] under sim time, learning the /clock step (0: no /clock yet)."""
        ns = self._ros_ns()
        if ns > 0:
            self._step.update(ns)
        return ns

    def now(self) -> float:
        """The time staleness is judged by [s]: ROS time under use_sim_time (NaN before the
        first /clock), else ``steady()``."""
        if not self._sim():
            return self._steady()
        ns = self._sim_reading()
        return ns * 1e-9 if ns > 0 else math.nan

    def resolution(self) -> float:
        """Step of the clock of :meth:`now` [s]: the learnt /clock step under use_sim_time
        (0 until two distinct readings), 0 otherwise (the steady clock is continuous)."""
        if not self.sim:
            return 0.0
        step = self._step.period
        return step if math.isfinite(step) else 0.0

    def age_slack(self) -> float:
        """How much older than it is an input may read on :meth:`now` [s]: two /clock steps
        under use_sim_time (module docstring), 0 otherwise."""
        return AGE_SLACK_STEPS * self.resolution()

    def latency(self, stamp_ns: int) -> float | None:
        """ROS now - ``stamp_ns`` [s], or None when it is no latency: under use_sim_time
        before the first /clock, or a stamp off the clock's timeline (module docstring;
        counted, the first one logged)."""
        sim = self._sim()
        now_ns = self._sim_reading() if sim else self._ros_ns()
        if sim and now_ns <= 0:
            return None
        latency = (now_ns - stamp_ns) * 1e-9
        if abs(latency) <= self.latency_limit:
            return latency
        self.off_clock += 1
        self.last_offset = latency
        if self.off_clock == 1 and self._warn is not None:
            hint = ('a bag replayed without use_sim_time? run the node with '
                    '-p use_sim_time:=true and the player with --clock' if not self.sim else
                    'stamps not on the /clock timeline: does /clock come from the same '
                    'replay or simulator as the input?')
            self._warn(f'header stamps are {offset_text(latency)} from the node clock, more '
                       f'than {self.latency_limit:g} s: latency not measured ({hint})')
        return None

    def sample_latency(self, diagnostics: Any, stamp_ns: int, series: str = 'latency') -> None:
        """``diagnostics.sample(series, latency)`` when :meth:`latency` gives one."""
        latency = self.latency(stamp_ns)
        if latency is not None:
            diagnostics.sample(series, latency)

    def values(self) -> dict[str, Any]:
        """Key values for /diagnostics: the clock in use, its resolution, refused latencies."""
        return {
            'clock': ('ros /clock (use_sim_time)' if self.sim
                      else 'system (staleness on the steady clock)'),
            'clock_resolution [s]': self.resolution(),
            'latency_off_clock_total': self.off_clock,
            'latency_off_clock_offset [s]': self.last_offset,
        }

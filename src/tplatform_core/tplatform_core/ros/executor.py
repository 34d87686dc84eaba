"""A single-threaded executor whose cost per wake-up is a wait, not a rebuild.

rclpy's SingleThreadedExecutor rebuilds, in Python, the wait set of every entity of every
node for each message, then takes one message and runs its callback as a Task: about
300 us a wake-up on this machine, against a few tens of microseconds for a wait and a take.
At the 1 kHz of the sample streams that overhead is most of a node's CPU.

:class:`LeanExecutor` keeps one ``rcl`` wait set, rebuilt only when a node's entities change
(rclpy wakes the executor, :meth:`~LeanExecutor.wake`, at every creation and destruction of
one, and at add_node and remove_node), and refills it for each wait (``rcl_wait`` clears
what was not ready). Subscriptions and timers with plain (non-async) callbacks are
dispatched directly: a ready subscription is drained, its queued messages handled oldest
first, up to ``batch_limit`` per wake-up so that timers and services still run. Everything
else (services, clients, guard conditions of the nodes, waitables such as QoS event
handlers, async callbacks, tasks) goes through rclpy's own machinery, unchanged. Waitables are not in the lean wait set (each costs a Python call per
wake-up): they are polled every ``waitable_poll_period`` seconds, so a QoS-incompatibility
event is reported at most that late.

Steady deadlines: a node's :class:`~tplatform_core.ros.diagnostics.OneShotTimer`\ s (the
staleness timeouts that every input message re-arms) are claimed by the executor, which
bounds each wait by the earliest and fires those due after the wait's messages are handled.
Re-arming one is then an assignment; re-arming an rcl timer would wake the wait at once, a
second wake-up for every message.

Single-threaded semantics are rclpy's: one callback at a time, in this thread.
"""
from __future__ import annotations

import inspect
import time
from typing import Any, Callable

from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.executors import (ExternalShutdownException, ShutdownException,
                             SingleThreadedExecutor, TimeoutException)
from rclpy.subscription import Subscription

from tplatform_core.ros.diagnostics import STEADY_DEADLINES

#: Messages a ready subscription hands its callback per wake-up at most (20 ms of a 1 kHz
#: stream): a node behind pays one wait per batch, and its timers still run between batches.
DEFAULT_BATCH_LIMIT = 20
#: How often waitables (QoS event handlers) are polled [s].
DEFAULT_WAITABLE_POLL_PERIOD = 0.1
#: Standard dispatches per wake-up at most (a flood of service calls cannot starve the streams).
STANDARD_DISPATCH_LIMIT = 10


def _is_plain(callback: Callable[..., Any] | None) -> bool:
    return callback is not None and not inspect.iscoroutinefunction(callback)


class _Plan:
    """The lean wait set for one set of node entities, and what each ready entity runs."""

    def __init__(self, executor: 'LeanExecutor', nodes: list[Any]) -> None:
        self.nodes = nodes
        subs, timers, services, clients, guards = [], [], [], [], []
        for node in nodes:
            subs += node._subscriptions          # noqa: SLF001 - the lists rclpy's executor reads
            timers += node._timers               # noqa: SLF001
            services += node._services           # noqa: SLF001
            clients += node._clients             # noqa: SLF001
            guards += node._guards               # noqa: SLF001
        own_guards = [executor._guard, executor._sigint_gc]   # noqa: SLF001
        self.wait_set = _rclpy.WaitSet(len(subs), len(guards) + len(own_guards), len(timers),
                                       len(clients), len(services), 0,
                                       executor._context.handle)   # noqa: SLF001
        ws = self.wait_set
        # (add method, handle) pairs, refilled before every wait
        self.fill = ([(ws.add_subscription, s.handle) for s in subs]
                     + [(ws.add_timer, t.handle) for t in timers]
                     + [(ws.add_service, s.handle) for s in services]
                     + [(ws.add_client, c.handle) for c in clients]
                     + [(ws.add_guard_condition, g.handle) for g in guards + own_guards])
        # direct dispatch: handle pointer -> entity
        self.subscriptions = {s.handle.pointer: s for s in subs if _is_plain(s.callback)}
        self.timers = {t.handle.pointer: t for t in timers if _is_plain(t.callback)}
        # steady deadlines of the nodes (OneShotTimer.claim: not under use_sim_time)
        self.deadlines = [d for node in nodes for d in node.__dict__.get(STEADY_DEADLINES, ())
                          if d.claim()]
        # anything else ready means rclpy's machinery has work
        self.standard_subscriptions = {s.handle.pointer for s in subs} - set(self.subscriptions)
        self.node_guards = {g.handle.pointer: g for g in guards}


class LeanExecutor(SingleThreadedExecutor):
    """SingleThreadedExecutor with a reused wait set and direct dispatch of plain
    subscription and timer callbacks (see the module docstring)."""

    def __init__(self, *, context: Any = None, batch_limit: int = DEFAULT_BATCH_LIMIT,
                 waitable_poll_period: float = DEFAULT_WAITABLE_POLL_PERIOD,
                 min_wake_interval: float = 0.0) -> None:
        """``min_wake_interval`` [s]: wait at least this long between two wake-ups, so that
        each handles a batch (for a node whose latency does not matter, e.g. a recorder:
        the queues must hold that much stream)."""
        # rclpy's __del__ reads it: on a context already shut down (a signal during start-up)
        # the construction fails, and would add an AttributeError at collection to that error
        self._sigint_gc = None
        super().__init__(context=context)
        self.batch_limit = int(batch_limit)
        self.waitable_poll_period = float(waitable_poll_period)
        self.min_wake_interval = float(min_wake_interval)
        self._last_wake = -float('inf')
        self._plan: _Plan | None = None
        #: set by every entity change (rclpy calls wake, add_node, remove_node): the plan is
        #: rebuilt before the next wait, which then holds no destroyed handle
        self._entities_changed = True
        self._next_poll = 0.0
        #: wake-ups and messages dispatched directly, for tests and benchmarks
        self.wakeups = 0
        self.messages = 0

    def wake(self) -> None:
        """rclpy's wake (a node created or destroyed an entity): also rebuild the wait set."""
        self._entities_changed = True
        super().wake()

    def add_node(self, node: Any) -> bool:
        self._entities_changed = True
        return super().add_node(node)

    def remove_node(self, node: Any) -> None:
        self._entities_changed = True
        super().remove_node(node)

    def shutdown(self, timeout_sec: float | None = None) -> bool:
        """rclpy's shutdown, after the lean wait set is destroyed: it refers to the executor's
        guard conditions and the context, and must not outlive them into the interpreter's
        teardown, where the order of destruction is arbitrary."""
        plan, self._plan = self._plan, None
        if plan is not None:
            plan.wait_set.clear_entities()
            plan.wait_set.destroy_when_not_in_use()
        return super().shutdown(timeout_sec)

    def spin_once(self, timeout_sec: float | None = None) -> None:
        try:
            self._lean_once(timeout_sec)
        except ShutdownException:
            pass

    def _lean_once(self, timeout_sec: float | None) -> None:
        if self._tasks and self._pending_tasks():   # async callbacks, create_task
            self._standard_dispatch()
            return
        plan = self._plan
        if plan is None or self._entities_changed:
            # cleared first: a change while the plan is built makes the next wait rebuild it
            self._entities_changed = False
            plan = self._plan = _Plan(self, self.get_nodes())
        now = time.monotonic()
        if self.min_wake_interval > 0.0:
            pause = self._last_wake + self.min_wake_interval - now
            if pause > 0.0:
                time.sleep(pause)
                now = time.monotonic()
        if now >= self._next_poll:
            self._next_poll = now + self.waitable_poll_period
            # waitables are not in the plan (a publisher made later adds its QoS event
            # handlers): looked for at each poll
            if plan.standard_subscriptions or any(True for n in plan.nodes for _ in n.waitables):
                self._standard_dispatch()
        if self._is_shutdown:
            raise ShutdownException()
        if not self._context.ok():
            raise ExternalShutdownException()
        # the wait ends at the next poll of the waitables at the latest
        wait_s = self._next_poll - now
        if timeout_sec is not None and 0.0 <= timeout_sec < wait_s:
            wait_s = timeout_sec
        for deadline in plan.deadlines:
            if deadline.due - now < wait_s:
                wait_s = deadline.due - now
        ws = plan.wait_set
        ws.clear_entities()
        for add, handle in plan.fill:
            add(handle)
        ws.wait(max(0, int(wait_s * 1e9)))
        self._last_wake = time.monotonic()
        self.wakeups += 1
        if self._is_shutdown:
            raise ShutdownException()
        if not self._context.ok():
            raise ExternalShutdownException()
        standard = False
        for pointer in ws.get_ready_entities('timer'):
            timer = plan.timers.get(pointer)
            if timer is None:
                standard = True
            elif timer.handle.is_timer_ready():   # rcl reports cancelled timers as ready
                timer.handle.call_timer()
                timer.callback()
        for pointer in ws.get_ready_entities('subscription'):
            sub = plan.subscriptions.get(pointer)
            if sub is None:
                standard = True
            else:
                self._drain(sub)
        for pointer in ws.get_ready_entities('guard_condition'):
            guard = plan.node_guards.get(pointer)
            if guard is not None:           # the executor's own guards only wake the wait
                guard._executor_triggered = True   # noqa: SLF001 - rclpy's retrigger flag
                standard = True
        if standard or ws.get_ready_entities('service') or ws.get_ready_entities('client'):
            self._standard_dispatch()
        if plan.deadlines:
            # after the messages of this wake-up: one that came in time has re-armed its own
            now = time.monotonic()
            for deadline in plan.deadlines:
                if deadline.due <= now:
                    deadline.fire()

    def _pending_tasks(self) -> bool:
        """True when a task is still to run; drops the finished ones (rclpy's generator
        does that only when it runs)."""
        with self._tasks_lock:
            self._tasks = [t for t in self._tasks if not (t[0].done() or t[0].cancelled())]
            return bool(self._tasks)

    def _drain(self, sub: Subscription) -> None:
        """Take and handle up to batch_limit queued messages of ``sub``, oldest first."""
        handle, msg_type, raw = sub.handle, sub.msg_type, sub.raw
        with_info = sub._callback_type is Subscription.CallbackType.WithMessageInfo  # noqa: SLF001
        callback = sub.callback
        for _ in range(self.batch_limit):
            with handle:
                info = handle.take_message(msg_type, raw)
            if info is None:
                return
            self.messages += 1
            if with_info:
                callback(*info)
            else:
                callback(info[0])

    def _standard_dispatch(self) -> None:
        """Run what rclpy's machinery finds ready now (services, guards, waitables, tasks)."""
        for _ in range(STANDARD_DISPATCH_LIMIT):
            try:
                handler, _, _ = self.wait_for_ready_callbacks(timeout_sec=0.0)
            except (TimeoutException, ShutdownException):
                break
            handler()
            if handler.exception() is not None:
                raise handler.exception()
        # its generator holds the entities of one wait: the next lean wait sees what is left
        self._cb_iter = None


"""Small helpers shared by node entry points."""
from __future__ import annotations

import faulthandler
import gc
import signal
import sys

#: Seconds the teardown after the spin (the executor, then, after the nodes' stop callbacks,
#: destroying the nodes and the context) may take before the process dumps its stacks and
#: exits with code 1.
#: ros2 launch escalates to SIGTERM after 5 s and SIGKILL after 10 s more: this is within.
TEARDOWN_TIMEOUT = 10.0


def print_help_if_asked(doc: str, argv: list[str] | None = None) -> bool:
    """Nodes take ROS arguments only; ``--help`` before ``--ros-args`` prints the node's doc."""
    args = sys.argv[1:] if argv is None else argv
    own = args[:args.index('--ros-args')] if '--ros-args' in args else args
    if '-h' in own or '--help' in own:
        print(doc.strip())
        print('\nParameters are ROS parameters: --ros-args --params-file FILE, or -p name:=value.')
        return True
    return False


def run_node(factory, doc: str, argv: list[str] | None = None, *, name: str,
             startup_errors: tuple[type[BaseException], ...] = (),
             on_stop=None, executor_options: dict | None = None) -> int:
    """The entry point every node shares: ``--help``, rclpy.init, build the node, spin until
    Ctrl-C or shutdown, clean up (:func:`run_nodes` with one node).

    A node that cannot start because of its configuration (one of ``startup_errors``, e.g. a
    ParameterError naming the key) prints the reason without a traceback and returns 2.
    ``on_stop(node)`` runs before the node is destroyed (stop threads, close files).
    The node spins on a :class:`~tplatform_core.ros.executor.LeanExecutor` (same semantics as
    rclpy's single-threaded executor, a fraction of its cost per message), made with
    ``executor_options``.
    """
    stops = None if on_stop is None else (on_stop,)
    return run_nodes((factory,), doc, argv, name=name, startup_errors=startup_errors,
                     on_stop=stops, executor_options=executor_options)


def run_nodes(factories, doc: str, argv: list[str] | None = None, *, name: str,
              startup_errors: tuple[type[BaseException], ...] = (),
              on_stop=None, executor_options: dict | None = None) -> int:
    """Several nodes in one process, on one executor (rclpy's way of composing nodes, as
    ros2/examples' composed executors): ``factories`` are built in order, each reads its own
    parameters (node-name sections of a --params-file, ``-p node_name:key:=value``).
    ``on_stop``: one callable (or None) per factory, run before its node is destroyed.
    Otherwise as :func:`run_node`; a node that cannot start stops the others already built.
    """
    # rclpy is imported here so that a node's --help works (and is fast) without ROS set up
    import rclpy  # noqa: PLC0415
    from rclpy.executors import ExternalShutdownException  # noqa: PLC0415

    from tplatform_core.ros.executor import LeanExecutor  # noqa: PLC0415

    if print_help_if_asked(doc, argv):
        return 0
    stops = tuple(on_stop) if on_stop is not None else (None,) * len(factories)
    # a crash in native code (rmw, rcl) prints the Python stack of every thread to stderr
    faulthandler.enable()
    # SIGINT ends the node through rclpy's handler alone (it shuts the context down and the
    # spin loop returns); Python's default handler, which rclpy's calls after its own, would
    # raise KeyboardInterrupt in whatever code runs at that moment (an import, a callback)
    signal.signal(signal.SIGINT, _ignore_signal)
    rclpy.init(args=argv if argv is not None else sys.argv)
    nodes = []
    try:
        for factory in factories:
            nodes.append(factory())
        executor = LeanExecutor(context=nodes[0].context, **(executor_options or {}))
    except startup_errors as exc:
        print(f'{name}: cannot start: {exc}', file=sys.stderr, flush=True)
        _stop(rclpy, nodes, stops)
        return 2
    except Exception:  # noqa: BLE001 - re-raised unless the user stopped the start-up
        # Ctrl-C or SIGTERM during the start-up shuts the context down under the code that
        # creates entities ('the given context is not valid'): the stop asked for, not an
        # error; the nodes already built stop as they would after a spin
        if rclpy.ok():
            raise
        _stop(rclpy, nodes, stops)
        return 0
    for node in nodes:
        executor.add_node(node)
    _freeze_startup_objects()
    try:
        # rclpy.spin's loop, for every node
        while executor.context.ok():
            executor.spin_once()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception:  # noqa: BLE001 - only the shutdown's own failures are swallowed
        # SIGINT/SIGTERM shut the context down while a callback was running: its publish or
        # take on the invalidated handles fails ('context is invalid', 'Unable to convert
        # call argument'). That is the shutdown the user asked for, not an error; with the
        # context still up the exception is a real one.
        if rclpy.ok():
            raise
    finally:
        _arm_teardown_watchdog()
        for node in nodes:
            executor.remove_node(node)
        executor.shutdown(timeout_sec=0.0)
        faulthandler.cancel_dump_traceback_later()
        _stop(rclpy, nodes, stops)
    return 0


def _freeze_startup_objects() -> None:
    """Move every object made so far (modules, compiled kernels, the nodes: 160 000 in the
    composed estimators, alive as long as the process) out of the cyclic garbage collector's
    reach (gc.freeze). Its collections of the older generations would otherwise traverse them
    again and again as the messages' short-lived objects add up: measured with perf, a sixth
    of the composed estimators' CPU, and a full collection of them takes 0.1 s here, a pause
    of the 1 kHz path. Objects made later are collected as usual."""
    gc.collect()
    gc.freeze()


def _arm_teardown_watchdog() -> None:
    """A teardown that blocks (in native code: the DDS participant's end, a join) must not
    leave a process that never exits: after TEARDOWN_TIMEOUT every thread's Python stack goes
    to stderr and the process exits with code 1. Not armed while the nodes' own stop
    callbacks run (a recorder closing its bag takes the time it needs)."""
    faulthandler.dump_traceback_later(TEARDOWN_TIMEOUT, exit=True)


def _ignore_signal(signum: int, frame) -> None:  # noqa: ARG001 - signal handler signature
    """SIGINT's Python-level handler: nothing to do, rclpy's handler has shut the context down."""


def _stop(rclpy, nodes: list, stops: tuple) -> None:
    for node, stop in zip(nodes, stops):
        if stop is not None:
            stop(node)
    _arm_teardown_watchdog()
    # shut down first, then destroy (the order of rclpy's own examples): on SIGINT or
    # SIGTERM rclpy's signal handling shuts the context down from its own thread, and a
    # node destroyed while that runs crashed (SIGSEGV in destroy_node, seen about once in
    # 20 shutdowns); try_shutdown waits for that shutdown to finish
    try:
        rclpy.try_shutdown()
    except Exception:  # noqa: BLE001 - rcl: 'rcl_shutdown already called' (the signal handler won)
        if rclpy.ok():
            raise
    # rclpy's signal thread and the DDS participant are ended here, while the interpreter
    # is whole, not left to its teardown at exit (where a native crash has no Python frame)
    rclpy.uninstall_signal_handlers()
    for node in reversed(nodes):
        node.destroy_node()
    if nodes:
        nodes[0].context.destroy()
    faulthandler.cancel_dump_traceback_later()

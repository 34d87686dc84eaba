"""self_sensing: the RLS and the EKF composed in one process, as the launch file starts them
with composed:=true. An outside listener receives the pose, the actuator states (which the
EKF takes in process) and both nodes' diagnostics; each node took its own parameters (the EKF's model, the RLS's
default forgetting factor); SIGINT stops the process cleanly; a bad parameter of either node
stops it with the key named."""
from __future__ import annotations

import signal
import subprocess

from reliability_support import statuses
from live_pipeline.monitor import Monitor

START_DEADLINE = 120.0      # [s] up and publishing valid poses (loaded machine, cold start)


def _log(run) -> str:
    return run.log.read_text(errors='replace')


def test_composed_estimators_publish_report_and_stop_cleanly(rclpy_context, tmp_path):
    from tplatform_estimation.cli.demo import LAUNCH_FILE, start, stop
    from tplatform_estimation.launch_yaml import find_package_share, load_launch

    launch = load_launch(find_package_share('tplatform_estimation') / 'launch' / LAUNCH_FILE,
                         {'scenario': 'steps', 'composed': 'true', 'model': 'EKF3'})
    monitor = Monitor('composed_listener', topics=('actuator', 'pose', 'diagnostics'))
    runs = [start(action, tmp_path) for action in launch.nodes]
    composed = next(r for r in runs if r.action.executable == 'self_sensing')
    try:
        def up() -> bool:
            dead = [r.node for r in runs if r.proc.poll() is not None]
            assert not dead, f'died: {dead}: ' + ' | '.join(_log(r)[-2000:] for r in runs)
            snap = monitor.snapshot()
            return (len(snap.pose) >= 100 and len(snap.actuator) >= 100
                    and statuses(snap.diagnostics, 'capacitance_estimator: input')
                    and statuses(snap.diagnostics, 'pose_estimator: filter'))
        assert monitor.wait_for(up, START_DEADLINE), 'no poses and reports: ' + _log(composed)[-3000:]
        text = _log(composed)
        # each node read its own section and its own -p NODE:KEY arguments
        assert 'estimating [q; q_dot] with EKF3, rosenbrock' in text, text[-3000:]
        assert 'lambda = 0.92' in text, text[-3000:]
        # the EKF takes the RLS's states in process; they still reach DDS (this listener)
        assert 'input /tplatform/actuator_state (in process)' in text, text[-3000:]
        snap = monitor.snapshot()
        stamps = [p[1] for p in snap.pose]
        assert stamps == sorted(stamps) and len(set(stamps)) == len(stamps)
        composed.proc.send_signal(signal.SIGINT)
        code = composed.proc.wait(30.0)
    finally:
        stop(runs)
        monitor.close()
    assert code == 0, _log(composed)[-3000:]
    assert 'Traceback' not in _log(composed)


def test_a_bad_parameter_of_either_node_stops_the_process_naming_it():
    from tplatform_estimation.cli.demo import node_environment
    from tplatform_testing import installed_executable

    exe = str(installed_executable('tplatform_estimation', 'self_sensing'))
    for arg, key in (('capacitance_estimator:forgetting_factor:=2.0', 'forgetting_factor'),
                     ('pose_estimator:update_rate:=-5.0', 'update_rate')):
        proc = subprocess.run([exe, '--ros-args', '-p', arg], capture_output=True, text=True,
                              timeout=120, env=node_environment())
        assert proc.returncode == 2, (arg, proc.returncode, proc.stdout[-2000:], proc.stderr[-2000:])
        assert key in proc.stderr and 'Traceback' not in proc.stderr, proc.stderr[-2000:]

"""The pose_estimator node as its own process: ActuatorState in, PlatformState, pose,
twist and /diagnostics out; services and parameters (issue 6, 'Node')."""
from __future__ import annotations

import math
import subprocess
import threading
import time

import numpy as np
import pytest

from tplatform_estimation.ekf.models import platform_p
from tplatform_estimation.ekf.simulation import synthetic_run

STAMP0 = 1_765_000_000_000_000_000
DEG = math.pi / 180.0


@pytest.fixture(scope='module')
def sim():
    return synthetic_run(platform_p('paper_appendix.yaml', 'EKF3'), duration=1.0,
                         frequency=1.0, noise_std=1e-5, seed=5)


@pytest.fixture
def node_proc(repo_root, start_node):
    from tplatform_testing import installed_executable
    exe = installed_executable('tplatform_estimation', 'pose_estimator')
    if not exe.exists():
        pytest.fail(f'{exe} is missing: build the workspace (./tplatform exec ...)')
    return start_node('tplatform_estimation', 'pose_estimator', '--ros-args', '--params-file',
                      str(repo_root / 'config/estimation/pose_estimator.yaml'),
                      # the synthetic run is of the appendix platform, not the calibrated one
                      '-p', 'calibration:=none',
                      '-p', 'diagnostics_period:=0.2', '-p', 'staleness_timeout:=0.1')


def actuator_message(sim, k, valid=(True, True)):
    from tplatform_interfaces.msg import ActuatorState
    msg = ActuatorState()
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(STAMP0 + k * 1_000_000, 10**9)
    msg.last_sequence = 10 * k + 9
    msg.length = sim.z[k].tolist()
    msg.drive_voltage = np.sqrt(sim.u[k]).tolist()
    msg.capacitance = [1e-9, 1e-9]
    msg.resistance = [1e3, 1e3]
    msg.excitation_amplitude = [70.0, 70.0]
    msg.valid = list(valid)
    return msg


def stamp_ns(header):
    return header.stamp.sec * 10**9 + header.stamp.nanosec


def test_node_estimates_publishes_and_serves(rclpy_context, node_proc, sim):
    rclpy = rclpy_context
    import rclpy.executors
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import PoseWithCovarianceStamped, TwistWithCovarianceStamped
    from rclpy.qos import qos_profile_sensor_data
    from std_srvs.srv import Trigger
    from tplatform_interfaces.msg import ActuatorState, PlatformState
    from tplatform_interfaces.srv import SetState

    from tplatform_testing import spin_until

    node = rclpy.create_node('pose_estimator_test')
    states, poses, twists, diags = [], [], [], []
    arrivals: dict[int, float] = {}

    def on_pose(msg):
        arrivals[stamp_ns(msg.header)] = time.perf_counter()
        poses.append(msg)

    try:
        pub = node.create_publisher(ActuatorState, '/tplatform/actuator_state',
                                    qos_profile_sensor_data)
        node.create_subscription(PlatformState, '/tplatform/state', states.append, 10)
        node.create_subscription(PoseWithCovarianceStamped, '/tplatform/pose', on_pose, 10)
        node.create_subscription(TwistWithCovarianceStamped, '/tplatform/twist', twists.append,
                                 10)
        node.create_subscription(DiagnosticArray, '/diagnostics', diags.append, 10)
        assert spin_until(node, lambda: pub.get_subscription_count() > 0 and diags,
                          timeout=60.0), 'node did not come up: ' + (
            node_proc.stop() if node_proc.proc.poll() is not None else '')
        executor = rclpy.executors.SingleThreadedExecutor()
        executor.add_node(node)
        spinner = threading.Thread(target=executor.spin, daemon=True)
        spinner.start()
        sent: dict[int, float] = {}
        try:
            next_time = time.monotonic()
            for k in range(sim.t.shape[0]):               # 1 kHz, as the RLS node would
                msg = actuator_message(sim, k)
                sent[stamp_ns(msg.header)] = time.perf_counter()
                pub.publish(msg)
                next_time += 1e-3
                time.sleep(max(0.0, next_time - time.monotonic()))
            last_stamp = STAMP0 + (sim.t.shape[0] - 1) * 1_000_000
            deadline = time.monotonic() + 5.0
            while time.monotonic() < deadline and not (
                    states and stamp_ns(states[-1].header) == last_stamp):
                time.sleep(0.05)
            # no input for longer than staleness_timeout: reported on /diagnostics
            diags.clear()
            time.sleep(0.5)
        finally:
            executor.shutdown()
            spinner.join(timeout=5.0)
            executor.remove_node(node)

        print(f'received {len(states)} states, {len(poses)} poses of {len(sent)} inputs')
        lat = np.array([arrivals[s] - sent[s] for s in arrivals if s in sent])
        print(f'actuator_state -> pose latency: p50 {np.median(lat) * 1e3:.3f} ms, '
              f'p99 {np.percentile(lat, 99) * 1e3:.3f} ms ({lat.size} samples)')
        # best effort: sensor-data QoS drops messages when the shared machine is loaded
        assert len(states) > 0.25 * len(sent)
        assert len(poses) > 0.25 * len(sent) and len(twists) > 0.25 * len(sent)
        # an invalid estimate (here the initialisation) is on /tplatform/state only
        invalid = {stamp_ns(st.header) for st in states if not st.valid}
        assert invalid and not invalid & {stamp_ns(p.header) for p in poses}
        for st in states:                             # stamped at measurement times
            assert stamp_ns(st.header) in sent
            assert st.header.frame_id == 'tplatform_base'
            assert st.model == 'EKF2'
        last = states[-1]
        k = (stamp_ns(last.header) - STAMP0) // 1_000_000
        assert last.valid
        assert abs(last.q[2] - sim.x[k, 2]) < 1.0 * DEG
        assert abs(last.q[0] - sim.x[k, 0]) < 0.5e-3
        cov = np.array(last.covariance).reshape(6, 6)
        np.testing.assert_allclose(cov, cov.T, rtol=0, atol=1e-20)
        pose = next(p for p in poses if stamp_ns(p.header) == stamp_ns(last.header))
        assert pose.pose.pose.position.x == last.q[0] and pose.pose.pose.position.y == last.q[1]
        assert 2 * math.atan2(pose.pose.pose.orientation.z, pose.pose.pose.orientation.w) \
            == pytest.approx(last.q[2], abs=1e-12)
        pc = np.array(pose.pose.covariance).reshape(6, 6)
        assert pc[0, 0] == cov[0, 0] and pc[5, 5] == cov[2, 2] and pc[0, 5] == cov[0, 2]
        twist = next(t for t in twists if stamp_ns(t.header) == stamp_ns(last.header))
        assert twist.twist.twist.angular.z == last.q_dot[2]
        assert np.array(twist.twist.covariance).reshape(6, 6)[5, 5] == cov[5, 5]
        messages = [s.message for arr in diags for s in arr.status]
        assert any('input stale' in m for m in messages), messages
        kv = {v.key: v.value for v in diags[-1].status[0].values}
        assert {'input_rate [1/s]', 'staleness [s]', 'nis_consistency',
                'nis_window_mean'} <= set(kv)
        print('diagnostics:', kv)

        # services
        set_cli = node.create_client(SetState, '/pose_estimator/set_state')
        reset_cli = node.create_client(Trigger, '/pose_estimator/reset')
        assert set_cli.wait_for_service(timeout_sec=10.0)
        assert reset_cli.wait_for_service(timeout_sec=10.0)

        def call(cli, req):
            fut = cli.call_async(req)
            assert spin_until(node, fut.done, timeout=10.0)
            return fut.result()

        states.clear()
        ok = call(set_cli, SetState.Request(q=[-0.011, -0.0025, 0.5], q_dot=[0.0, 0.0, 0.0],
                                            variance=[0.0] * 6))
        assert ok.success, ok.message
        assert spin_until(node, lambda: bool(states), timeout=5.0)
        assert states[-1].q[0] == pytest.approx(-0.011) and states[-1].q[2] == 0.5
        bad = call(set_cli, SetState.Request(q=[math.nan, 0.0, 0.0], q_dot=[0.0] * 3,
                                             variance=[0.0] * 6))
        assert not bad.success and 'finite' in bad.message
        far = call(set_cli, SetState.Request(q=[0.5, 0.0, 0.0], q_dot=[0.0] * 3,
                                             variance=[0.0] * 6))
        assert not far.success and 'workspace' in far.message
        res = call(reset_cli, Trigger.Request())
        assert res.success and 'reset' in res.message

        # parameters: a bad value and a missing file are refused, a model switch accepted
        from rcl_interfaces.srv import SetParameters
        from rclpy.parameter import Parameter
        par = node.create_client(SetParameters, '/pose_estimator/set_parameters')
        assert par.wait_for_service(timeout_sec=10.0)

        def set_param(name, value):
            req = SetParameters.Request(parameters=[Parameter(name, value=value)
                                                    .to_parameter_msg()])
            return call(par, req).results[0]
        r = set_param('integrator', 'euler')
        assert not r.successful and 'integrator' in r.reason
        r = set_param('platform_file', 'no_such_platform.yaml')
        assert not r.successful and 'platform_file' in r.reason
        assert set_param('model', 'EKF3').successful      # integrator auto: rosenbrock
        r = set_param('integrator', 'rk4')
        assert not r.successful and 'diverges below 25.6 kHz' in r.reason, r.reason
        # after the reset the first message initialises (kinematic inversion, which is
        # ill-conditioned, Fig. 6), then EKF3 converges
        states.clear()
        for k in range(700, sim.t.shape[0]):
            pub.publish(actuator_message(sim, k))
            spin_until(node, lambda: False, timeout=0.001)
        assert spin_until(node, lambda: bool(states) and stamp_ns(states[-1].header)
                          == STAMP0 + (sim.t.shape[0] - 1) * 1_000_000, timeout=10.0)
        assert states[-1].model == 'EKF3'
        assert abs(states[-1].q[2] - sim.x[-1, 2]) < 1.0 * DEG
        diags.clear()
        assert spin_until(node, lambda: any(s.name == 'pose_estimator: filter'
                                            for arr in diags for s in arr.status), timeout=10.0)
        kv = {v.key: v.value for arr in diags for s in arr.status for v in s.values}
        assert kv['model'] == 'EKF3' and kv['integrator'] == 'rosenbrock', kv
        assert kv['calibration'] == 'none' and 'uncalibrated' in kv['configuration_warnings']
    finally:
        node.destroy_node()
    out = node_proc.stop()
    assert 'Traceback' not in out, out


def test_repeated_reinitialisations_are_an_error_on_diagnostics(rclpy_context, node_proc, sim):
    """Three input gaps longer than staleness_timeout within recovery_alarm_window (default
    3 in 10 s of measurement time) re-initialise the filter three times: the filter's
    /diagnostics status turns ERROR and says why, judged by the node's own report."""
    rclpy = rclpy_context
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
    from rclpy.qos import qos_profile_sensor_data
    from tplatform_interfaces.msg import ActuatorState

    from tplatform_testing import spin_until

    node = rclpy.create_node('pose_estimator_alarm_test')
    diags = []
    try:
        pub = node.create_publisher(ActuatorState, '/tplatform/actuator_state',
                                    qos_profile_sensor_data)
        node.create_subscription(DiagnosticArray, '/diagnostics', diags.append, 10)
        assert spin_until(node, lambda: pub.get_subscription_count() > 0 and diags,
                          timeout=60.0), 'node did not come up'

        def error_status():
            for arr in diags:
                for st in arr.status:
                    if st.level == DiagnosticStatus.ERROR and 're-initialised' in st.message:
                        return st
            return None

        gap_ns = 0
        for k in range(sim.t.shape[0]):
            if k in (250, 500, 750):
                gap_ns += 200_000_000            # 0.2 s of stamps missing: > staleness_timeout
            msg = actuator_message(sim, k)
            stamp = STAMP0 + k * 1_000_000 + gap_ns
            msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp, 10**9)
            pub.publish(msg)
            rclpy.spin_once(node, timeout_sec=0.001)
        assert spin_until(node, lambda: error_status() is not None, timeout=30.0), \
            [s.message for arr in diags for s in arr.status][-5:]
        st = error_status()
        kv = {v.key: v.value for v in st.values}
        assert 're-initialised 3 times in 10 s' in st.message and 'input gap' in st.message
        assert int(kv['recoveries_in_alarm_window']) >= 3
    finally:
        node.destroy_node()


def test_node_refuses_a_bad_start_parameter(repo_root):
    from tplatform_testing import installed_executable
    exe = installed_executable('tplatform_estimation', 'pose_estimator')
    proc = subprocess.run([str(exe), '--ros-args', '-p', 'platform_file:=missing.yaml'],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert 'platform_file' in proc.stderr


def test_node_help_has_example(repo_root):
    from tplatform_testing import installed_executable
    exe = installed_executable('tplatform_estimation', 'pose_estimator')
    proc = subprocess.run([str(exe), '--help'], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0
    assert 'Example:' in proc.stdout and '--params-file' in proc.stdout


def _start_log(exe, *args: str, until: str, timeout: float = 180.0) -> tuple[str, int | None]:
    """Start the node, read its output until a line contains ``until`` (or it exits), stop
    it with SIGINT; (output, exit code if it exited by itself)."""
    import os
    import queue
    import signal
    proc = subprocess.Popen([str(exe), *args], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, env=dict(os.environ))
    lines: queue.Queue[str | None] = queue.Queue()
    threading.Thread(target=lambda: ([lines.put(ln) for ln in proc.stdout], lines.put(None)),
                     daemon=True).start()
    out: list[str] = []
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            line = lines.get(timeout=1.0)
        except queue.Empty:
            continue
        if line is None:
            break
        out.append(line)
        if until in line:
            break
    exited = proc.poll()
    if exited is None:
        proc.send_signal(signal.SIGINT)
        proc.wait(30)
    return ''.join(out), exited


@pytest.mark.parametrize('args, expected', [
    ((), ('EKF2, rk4 at 1000 Hz; noise: calibration EKF2_rk4_1000Hz (tuned, velocity',
          'estimator_noise.yaml', 'platform_identified.yaml')),
    (('--ros-args', '--params-file', 'config/estimation/pose_estimator.yaml', '-p',
      'model:=EKF3'), ('EKF3, rosenbrock at 1000 Hz; noise: calibration EKF3_rosenbrock_1000Hz',
                       'estimator_noise.yaml')),
], ids=['no parameter file', 'node file, model EKF3'])
def test_node_runs_the_installed_calibration_by_default(repo_root, args, expected):
    """With no parameter file or with only its own, the node runs the installed calibration
    (the launch file loads the same node file), and its first line names the files."""
    from tplatform_testing import installed_executable
    exe = installed_executable('tplatform_estimation', 'pose_estimator')
    args = tuple(str(repo_root / a) if a.endswith('.yaml') else a for a in args)
    out, exited = _start_log(exe, *args, until='estimating [q; q_dot] with')
    assert exited is None, out
    line = next(ln for ln in out.splitlines() if 'estimating [q; q_dot] with' in ln)
    for text in expected:
        assert text in line, line
    assert 'uncalibrated' not in out and 'WARN' not in out, out


def test_node_warns_when_uncalibrated_and_refuses_a_diverging_choice(repo_root):
    from tplatform_testing import installed_executable
    exe = installed_executable('tplatform_estimation', 'pose_estimator')
    out, exited = _start_log(exe, '--ros-args', '-p', 'calibration:=none',
                             until='uncalibrated paper appendix')
    assert exited is None and 'WARN' in out and 'uncalibrated paper appendix platform' in out, out
    proc = subprocess.run([str(exe), '--ros-args', '-p', 'model:=EKF3', '-p', 'integrator:=rk4'],
                          capture_output=True, text=True, timeout=180)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    err = proc.stderr
    assert 'EKF3_rk4_1000Hz refused: the calibration marks EKF3_rk4_1000Hz diverged' in err, err
    assert 'RK4 on the stiff full model (12) diverges below 25.6 kHz' in err, err
    assert 'allow_unstable' in err, err

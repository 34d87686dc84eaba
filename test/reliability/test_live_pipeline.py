"""Faults and parameter updates on the running pipeline (driver, RLS, EKF, recorder: separate
processes, one start shared by the module):

* every parameter of every node: an out-of-range, wrong-typed or wrong-length value through
  the node's set_parameters service is rejected with a reason naming the key (and the range
  where there is one), the node keeps running and keeps its old values;
* the RLS node killed (SIGKILL) and restarted: the EKF marks its output stale, and after the
  RLS is back the EKF re-acquires a correct pose (against /tplatform/ground_truth) within
  REACQUIRE_BOUND_S;
* the EKF node killed and restarted: it re-acquires a correct pose within REACQUIRE_BOUND_S;
* the electrical stream stops (driver frozen by SIGSTOP for STOP_S = 2 s, then SIGCONT): the RLS
  and the EKF mark their outputs STALE on /diagnostics, their stale timeouts are three input
  periods, and both resume cleanly (RLS valid again, EKF correct again).

Each fault test prints one row of the fault table (detection, recovery time, data lost).
Timings are printed; only the stated recovery bound is asserted (generous: shared machines).
"""
from __future__ import annotations

import math
import os
import re
import signal
import time

import pytest

from reliability_support import (DIAG_STALE, EKF_PARAMS, REACQUIRE_BOUND_S, bad_values,
                                 get_parameters, param_client, pose_check, set_parameter, statuses)
from live_pipeline.monitor import Monitor
from live_pipeline.processes import LiveSystem



def _tables():
    from tplatform_estimation.ekf.config import POSE_ESTIMATOR_PARAMS
    from tplatform_estimation.nodes.recorder import RECORDER_PARAMS
    from tplatform_estimation.rls import CAPACITANCE_ESTIMATOR_PARAMS
    from tplatform_hw_sim.parameters import AMPLIFIER_SIM_PARAMS
    return {'amplifier_sim': AMPLIFIER_SIM_PARAMS, 'capacitance_estimator': CAPACITANCE_ESTIMATOR_PARAMS,
            'pose_estimator': POSE_ESTIMATOR_PARAMS, 'recorder': RECORDER_PARAMS}


@pytest.fixture(scope='module')
def live(rclpy_context, length_map_file, tmp_path_factory):
    work = tmp_path_factory.mktemp('live_pipeline')
    # UDP only: Fast DDS's shared-memory transport can leave a subscriber that was killed
    # and restarted deaf to publishers that outlived it (README, "A node restarted after a
    # crash"); the nodes' own recovery is what these tests judge
    env = {**os.environ, 'FASTDDS_BUILTIN_TRANSPORTS': 'UDPv4'}
    pipe = LiveSystem(work, length_map_file, params=EKF_PARAMS, ekf=True, env=env)
    monitor = Monitor(topics=('actuator', 'state', 'ground_truth', 'diagnostics'))
    pipe.start()
    try:
        up = monitor.wait_for(lambda: len(monitor.all.state) > 500 and len(monitor.all.ground_truth) > 100,
                              timeout=180.0)
        assert up, f'pipeline did not come up; dead: {pipe.dead()}\n' + '\n'.join(
            r.log()[-2000:] for r in pipe.nodes.values())
        yield pipe, monitor
    finally:
        pipe.stop()
        monitor.close()


def _alive(pipe, names=None):
    dead = [n for n in (names or pipe.nodes) if not pipe.nodes[n].alive()]
    assert not dead, f'{dead} died:\n' + '\n'.join(pipe.nodes[n].log()[-3000:] for n in dead)


def _now_ns() -> int:
    return time.time_ns()


def _stamp_of_first_after(rows, t_recv_ns: int, stamp_index: int = 1):
    for r in rows:
        if r[0] >= t_recv_ns:
            return r[stamp_index], r[0]
    return None, None


#: A restarted node's stream resumes after a gap of at least this in its stamps [ns]: the kill
#: pause (0.5 s or more) plus a process start; by stamps, since on a loaded machine this
#: process can receive the killed node's last messages after the restart.
RESTART_GAP_NS = 400_000_000


def _first_after_restart(rows, after_stamp_ns: int) -> tuple[int | None, int | None]:
    """(stamp, receipt) [ns] of the first row (recv, stamp, ...) stamped after a gap of
    RESTART_GAP_NS that follows ``after_stamp_ns``: the restarted node's first message."""
    stamps = sorted((r[1], r[0]) for r in rows if r[1] >= after_stamp_ns)
    for (s0, _), (s1, r1) in zip(stamps, stamps[1:]):
        if s1 - s0 >= RESTART_GAP_NS:
            return s1, r1
    return None, None


def _wait_reacquired(monitor, after_stamp_ns: int, bound_s: float):
    deadline = time.monotonic() + bound_s + 15.0        # + the driver's lag behind the wall clock
    check = None
    while time.monotonic() < deadline:
        snap = monitor.snapshot()
        check = pose_check(snap.state, snap.ground_truth)
        t = check.reacquired_at(after_stamp_ns)
        if t is not None:
            return (t - after_stamp_ns) * 1e-9, check
        time.sleep(0.5)
    return None, check


def _why_not_reacquired(monitor, check, after_stamp_ns: int) -> str:
    """What the estimates after ``after_stamp_ns`` looked like, for a failed re-acquisition:
    per second of camera stamps, frames compared, alpha and q_x RMS, and the EKF's statuses."""
    lines = []
    if check is None or check.t_ns.size == 0:
        lines.append('no camera frame with an estimate around it')
    else:
        t0 = after_stamp_ns
        while t0 < check.t_ns[-1]:
            sel = (check.t_ns >= t0) & (check.t_ns < t0 + 1_000_000_000)
            if sel.any():
                a, q = check.rms_deg_mm(t0, t0 + 999_999_999)
                lines.append(f'+{(t0 - after_stamp_ns) * 1e-9:.0f} s: {int(sel.sum())} frames, '
                             f'alpha RMS {a:.2f} deg, q_x RMS {q:.2f} mm')
            t0 += 1_000_000_000
    snap = monitor.snapshot()
    valid = [s for s in snap.state if s[1] >= after_stamp_ns]
    lines.append(f'{len(valid)} states after it, {sum(1 for s in valid if s[5])} valid; '
                 f'{len(snap.ground_truth)} camera frames in all')
    seen = []
    for d in statuses(snap.diagnostics, 'pose_estimator: filter'):
        if d[5] >= after_stamp_ns - 1_000_000_000 and d[3] not in seen:
            seen.append(d[3])
    lines += [f'EKF: {m}' for m in seen[:10]]
    return '\n'.join(lines)


def _stale_reports(monitor, name_part: str, sent_from_ns: int, sent_to_ns: int,
                   timeout: float = 15.0) -> list:
    """STALE statuses of ``name_part`` that the node sent (its header stamp, this host's
    clock) between the two times; waits for them, since this test process can receive
    /diagnostics late on a loaded machine (it also takes two 1 kHz topics)."""
    def found():
        return [d for d in statuses(monitor.all.diagnostics, name_part)
                if d[2] == DIAG_STALE and sent_from_ns <= d[5] <= sent_to_ns]
    monitor.wait_for(lambda: bool(found()), timeout=timeout)
    return found()


def _row(fault, detection, recovery, lost):
    print(f'\nFAULT | {fault} | {detection} | {recovery} | {lost}')


# --------------------------------------------------------------------------- parameters

@pytest.mark.parametrize('node_name', ['amplifier_sim', 'capacitance_estimator', 'pose_estimator',
                                       'recorder'])
def test_rejected_parameter_updates_name_the_key_and_leave_the_node_unchanged(live, node_name):
    pipe, monitor = live
    table = _tables()[node_name]
    set_cli, get_cli = param_client(monitor.node, node_name)
    assert set_cli.wait_for_service(timeout_sec=20.0) and get_cli.wait_for_service(timeout_sec=20.0)
    before = get_parameters(get_cli, table.names())
    cases = 0
    for spec in table.specs:
        for value in bad_values(spec):
            result = set_parameter(set_cli, spec.name, value)
            cases += 1
            assert not result.successful, f'{node_name}: {spec.name} = {value!r} was accepted'
            assert spec.name in result.reason, (spec.name, value, result.reason)
            # the allowed range is named (rclpy's own type check names the type instead)
            if 'type' not in result.reason.lower() and not spec.read_only:
                assert spec.range_text() in result.reason or 'Min:' in result.reason \
                    or 'rating' in result.reason, (spec.name, value, result.reason)
    after = get_parameters(get_cli, table.names())
    assert after == before
    _alive(pipe, [node_name])
    print(f'{node_name}: {cases} bad updates rejected, values unchanged')


def test_bad_start_values_refuse_to_start_naming_key_and_range(live, length_map_file, tmp_path,
                                                               spare_domain_id):
    """One bad value per node on the command line (the params files are checked key by key
    in test_parameter_files.py): the process exits with code 2 and names key and range."""
    import subprocess

    from live_pipeline.processes import CONFIG, installed_executable, workspace_env
    cases = {
        ('tplatform_hw_sim', 'amplifier_sim', CONFIG / 'hw_sim' / 'amplifier_sim.yaml'):
            ('drive_voltage_limit', '3500.0', '[0, 3000]'),
        ('tplatform_estimation', 'capacitance_estimator',
         CONFIG / 'estimation' / 'capacitance_estimator.yaml'): ('forgetting_factor', '1.5', '[0.5, 1]'),
        ('tplatform_estimation', 'pose_estimator', CONFIG / 'estimation' / 'pose_estimator.yaml'):
            ('update_rate', '-5.0', 'allowed'),
        ('tplatform_estimation', 'recorder', None): ('discovery_period', '100.0', '[0.05, 10]'),
    }
    procs = []
    env = workspace_env()
    env['ROS_DOMAIN_ID'] = str(spare_domain_id)   # not the live one
    for (pkg, exe, params_file), (key, value, range_text) in cases.items():
        argv = [str(installed_executable(pkg, exe)), '--ros-args']
        if params_file is not None:
            argv += ['--params-file', str(params_file)]
        argv += ['-p', f'{key}:={value}', '-p', f'output:={tmp_path / "bag"}'] if exe == 'recorder' \
            else ['-p', f'{key}:={value}']
        procs.append((exe, key, range_text, subprocess.Popen(argv, stdout=subprocess.PIPE,
                                                             stderr=subprocess.STDOUT, text=True,
                                                             env=env)))
    # a misspelt key is not ignored either
    argv = [str(installed_executable('tplatform_estimation', 'capacitance_estimator')), '--ros-args',
            '--params-file', str(CONFIG / 'estimation' / 'capacitance_estimator.yaml'),
            '-p', 'forgeting_factor:=0.9']
    procs.append(('capacitance_estimator', 'forgeting_factor', 'unknown parameter',
                  subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   text=True, env=env)))
    for exe, key, range_text, proc in procs:
        out, _ = proc.communicate(timeout=120)
        assert proc.returncode in (1, 2), (exe, proc.returncode, out[-2000:])
        assert key in out and range_text in out, (exe, out[-2000:])
        assert 'Traceback' not in out, out


# --------------------------------------------------------------------------- faults

def test_rls_killed_and_restarted_ekf_stale_then_reacquires(live):
    pipe, monitor = live
    rls = pipe.nodes['capacitance_estimator']
    t_kill = _now_ns()
    last_state = monitor.snapshot().actuator[-1]
    rls.kill()
    try:
        # the RLS stays down for 1 s and until the EKF has sent a STALE report (by the
        # report's own stamp): on a loaded host the report can come later than 1 s
        def stale_since_kill():
            return [d for d in statuses(monitor.all.diagnostics, 'pose_estimator: filter')
                    if d[2] == DIAG_STALE and d[5] >= t_kill]
        monitor.wait_for(lambda: _now_ns() - t_kill >= 1_000_000_000 and bool(stale_since_kill()),
                         timeout=30.0)
        t_down = _now_ns()
        stale = _stale_reports(monitor, 'pose_estimator: filter', t_kill, t_down)
    finally:
        t_restart = _now_ns()
        rls.start()         # whatever happened: the later tests need the RLS
    assert stale, 'the EKF did not mark its output stale while its input was gone'
    detect_ms = (stale[0][5] - t_kill) * 1e-6
    assert monitor.wait_for(lambda: _first_after_restart(monitor.all.actuator, last_state[1])[0],
                            timeout=120.0), 'the restarted RLS publishes nothing:\n' + rls.log()[-3000:]
    snap = monitor.snapshot()
    back_stamp, back_recv = _first_after_restart(snap.actuator, last_state[1])
    reacq_s, check = _wait_reacquired(monitor, back_stamp, REACQUIRE_BOUND_S)
    _alive(pipe)
    lost_blocks = (back_stamp - last_state[1]) / 1e6 - 1
    _row('RLS node SIGKILL, restarted 1 s later',
         f'EKF STALE on /diagnostics {detect_ms:.0f} ms after the kill (node clock)',
         f'RLS publishing {(back_recv - t_restart) * 1e-9:.1f} s after restart (process start); '
         f'EKF correct {reacq_s if reacq_s is None else round(reacq_s, 2)} s (stamp time) after '
         'its input returned',
         f'{lost_blocks:.0f} actuator states (the outage); electrical stream and bag unaffected')
    assert reacq_s is not None and reacq_s <= REACQUIRE_BOUND_S, \
        f'EKF not correct within {REACQUIRE_BOUND_S} s after its input returned:\n' \
        + _why_not_reacquired(monitor, check, back_stamp)


def test_ekf_killed_and_restarted_reacquires(live):
    pipe, monitor = live
    ekf = pipe.nodes['pose_estimator']
    last_pose = monitor.snapshot().state[-1]
    ekf.kill()
    time.sleep(0.5)
    t_restart = _now_ns()
    ekf.start()
    assert monitor.wait_for(lambda: _first_after_restart(monitor.all.state, last_pose[1])[0],
                            timeout=120.0), 'the restarted EKF publishes nothing:\n' + ekf.log()[-3000:]
    snap = monitor.snapshot()
    first_stamp, first_recv = _first_after_restart(snap.state, last_pose[1])
    reacq_s, check = _wait_reacquired(monitor, first_stamp, REACQUIRE_BOUND_S)
    _alive(pipe)
    _row('EKF node SIGKILL, restarted 0.5 s later',
         'no /tplatform/state (a supervisor sees the process exit)',
         f'EKF publishing {(first_recv - t_restart) * 1e-9:.1f} s after restart; correct '
         f'{reacq_s if reacq_s is None else round(reacq_s, 2)} s (stamp time) after its first estimate',
         f'{(first_stamp - last_pose[1]) / 1e6:.0f} ms of estimates (the outage); RLS unaffected')
    assert reacq_s is not None and reacq_s <= REACQUIRE_BOUND_S, \
        _why_not_reacquired(monitor, check, first_stamp)


#: How long the driver is stopped, and how far behind its input a node may be on a loaded
#: machine (queue and transport) when that happens [s].
STOP_S = 2.0
LAG_S = 1.0


def test_electrical_stream_stops_stale_within_three_periods_and_resumes(live):
    pipe, monitor = live
    sim = pipe.nodes['amplifier_sim']
    snap = monitor.snapshot()
    rls_reports = statuses(snap.diagnostics, 'capacitance_estimator: input')
    resumes_before = int(rls_reports[-1][4].get('resumes_total', 0)) if rls_reports else 0
    longest_before = float(rls_reports[-1][4]['longest_silence [s]']) if rls_reports else math.nan
    t_stop = _now_ns()
    os.kill(sim.pid, signal.SIGSTOP)
    try:
        time.sleep(STOP_S)
    finally:
        os.kill(sim.pid, signal.SIGCONT)
    t_cont = _now_ns()
    # a node that lags its input (a loaded machine) sees the silence begin only when its
    # queue (up to 100 ms of stream, and what DDS still holds) is drained, and may send its
    # report after the driver is back: the reports count from the stop to LAG_S after it
    rls_stale = _stale_reports(monitor, 'capacitance_estimator: input', t_stop,
                               t_cont + int(LAG_S * 1e9))
    ekf_stale = _stale_reports(monitor, 'pose_estimator: filter', t_stop,
                               t_cont + int(LAG_S * 1e9))
    snap = monitor.snapshot()
    assert rls_stale, 'RLS did not mark its output stale'
    assert ekf_stale, 'EKF did not mark its output stale'
    rls_values, ekf_values = rls_stale[0][4], ekf_stale[0][4]
    # the stale timeouts are three input periods (1 ms blocks / 1 kHz actuator states)
    assert float(rls_values['stale_timeout [s]']) == pytest.approx(3e-3)
    assert float(ekf_values['stale_timeout [s]']) == pytest.approx(3e-3, rel=0.2)
    rls_detect_ms = (rls_stale[0][5] - t_stop) * 1e-6
    ekf_detect_ms = (ekf_stale[0][5] - t_stop) * 1e-6
    # resume: RLS valid again and 'resumed' reported; EKF correct again
    assert monitor.wait_for(lambda: any(a[0] > t_cont and a[3] and a[4] for a in monitor.all.actuator),
                            timeout=30.0), 'RLS estimates not valid again'
    # the report of the resume follows the first state after it: wait for it (a periodic report
    # carries it too, and the counters outlive a lost report)
    def resume_reports(diags):
        return [d for d in statuses(diags, 'capacitance_estimator: input', t_cont)
                if 'resumed' in d[3] or int(d[4].get('resumes_total', 0)) > resumes_before]
    monitor.wait_for(lambda: resume_reports(monitor.all.diagnostics), timeout=10.0)
    snap = monitor.snapshot()
    resumed = resume_reports(snap.diagnostics)
    back_stamp, back_recv = _stamp_of_first_after(snap.actuator, t_cont)
    valid_stamp = next(a[1] for a in snap.actuator if a[0] > t_cont and a[3] and a[4])
    reacq_s, check = _wait_reacquired(monitor, back_stamp, REACQUIRE_BOUND_S)
    rls_lost = [d[4].get('lost_samples_total') for d in statuses(snap.diagnostics,
                                                                 'capacitance_estimator: input')]
    _alive(pipe)
    own = [re.search(r'no block for ([0-9.]+) ms', rls_stale[0][3]),
           re.search(r'for ([0-9.]+) ms \(3 input', ' '.join(d[3] for d in ekf_stale))]
    own_text = ', '.join(f'{who} {m.group(1)} ms' for who, m in zip(('RLS', 'EKF'), own) if m)
    _row(f'electrical stream stops {STOP_S:g} s (driver SIGSTOP/SIGCONT)',
         f'STALE on /diagnostics: RLS {rls_detect_ms:.0f} ms, EKF {ekf_detect_ms:.0f} ms after '
         f'the stop (node clock); silence measured by the nodes: {own_text} '
         '(timeouts 3 input periods = 3 ms)',
         f'RLS valid {(valid_stamp - back_stamp) * 1e-6:.0f} ms after the stream returned, '
         f'EKF correct {reacq_s if reacq_s is None else round(reacq_s, 2)} s after',
         f'none while stopped (the driver resumes where it stopped); RLS lost_samples_total '
         f'{rls_lost[-1] if rls_lost else "?"} (catch-up burst past the queue)')
    assert resumed, 'the RLS did not report that its input resumed'
    # The stop's silence, by the node's reports: a report's last silence ended
    # last_resume_age before its stamp, so the silences that ended after the stop are the
    # stop's and those of the catch-up (a loaded node may see short ones after the long one).
    # The longest silence since the start is the stop's too, if none as long came before it
    # (on a loaded machine one can: the RLS restart of an earlier test, a stalled process).
    silences = [float(d[4]['last_silence [s]']) for d in resumed
                if d[5] - float(d[4]['last_resume_age [s]']) * 1e9 >= t_stop]
    if not longest_before >= STOP_S - LAG_S:
        silences += [float(d[4]['longest_silence [s]']) for d in resumed]
    assert silences, f'no report of a silence that ended after the stop: {resumed}'
    silence = max(silences)
    # its own clock: the stop, less what it still had queued when the driver stopped
    assert STOP_S - LAG_S <= silence < 60.0, \
        f'RLS reported a longest silence of {silence} s for a {STOP_S} s stop'
    assert reacq_s is not None and reacq_s <= REACQUIRE_BOUND_S, \
        _why_not_reacquired(monitor, check, back_stamp)
    assert not math.isnan(float(rls_values['input_age [s]']))

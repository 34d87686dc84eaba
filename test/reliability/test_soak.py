"""The live pipeline (driver, RLS, EKF, recorder as separate processes) for 60 s: no sequence gap,
RSS growth within a bound, every process alive and every stream flowing in every interval.
Latency and lag are printed per 10 s, never asserted (machines are shared). The streams into
the estimators run with reliable deep queues (RELIABLE_STREAM_PARAMS): on a CPU-starved machine
best-effort transport drops messages by design, which would make this a test of the machine's
speed; with reliable transport a gap can only be a loss inside the pipeline, so zero gaps is
asserted on any machine. The 10-minute soak is the same code:
./tplatform exec python tools/soak.py --duration 600 --transport reliable."""
from __future__ import annotations

import math

from reliability_support import EKF_PARAMS
from live_pipeline.processes import RELIABLE_STREAM_PARAMS, merge_params
from live_pipeline.soak_run import run_soak, summary

DURATION_S = 60.0
WARMUP_S = 20.0
#: RSS growth allowed per process from the end of the warm-up to the end of the 60 s [MB].
#: (The 10-minute soak states its own bound: 30 MB.)
RSS_BOUND_MB = 20.0
#: Driver publishing lag (p99 per interval) beyond which the run is reported as CPU-starved [ms].
LAG_LIMIT_MS = 50.0


def test_soak_60s_no_gaps_bounded_memory_all_alive(rclpy_context, length_map_file, tmp_path):
    result = run_soak(DURATION_S, tmp_path, length_map_file, report_every_s=10.0,
                      warmup_s=WARMUP_S,
                      params=merge_params(RELIABLE_STREAM_PARAMS, EKF_PARAMS))
    print(summary(result, RSS_BOUND_MB, WARMUP_S))
    logs = '\n'.join(f'--- {n}\n' + '\n'.join(t.splitlines()[-8:]) for n, t in result.logs.items())
    lags = [iv.driver_lag_p99_ms for iv in result.intervals if not math.isnan(iv.driver_lag_p99_ms)]
    load_note = (f' (the driver published up to {max(lags):.0f} ms late, p99: a CPU-starved machine '
                 'bursts blocks past the queues)' if lags else '')
    assert result.has_ekf, 'pose_estimator is not installed: the pipeline is incomplete'
    assert not result.dead, f'processes died: {result.dead}\n{logs}'
    assert all(code == 0 for code in result.exit_codes.values()), f'{result.exit_codes}\n{logs}'
    assert len(result.intervals) >= int(DURATION_S / 10.0)
    for iv in result.intervals:
        assert iv.actuator_states > 0 and iv.poses > 0, f'a stream stopped in interval {iv.index}'
        assert all(not math.isnan(v) for v in iv.rss.values())
    assert result.bag_blocks > 0.5 * DURATION_S * 1000
    if lags and max(lags) > LAG_LIMIT_MS:
        print(f'soak: driver lag p99 up to {max(lags):.0f} ms > {LAG_LIMIT_MS:g} ms: a CPU-starved '
              'run; the reliable queues must absorb it')
    assert result.rls_lost_total == 0, f'RLS lost {result.rls_lost_total} samples{load_note}'
    assert result.bag_gaps == 0, f'bag: {result.bag_gaps} gaps, {result.bag_missing} samples'
    assert result.actuator_gaps == 0, f'the EKF missed {result.actuator_gaps} actuator states'
    for name, growth in result.rss_growth.items():
        assert growth <= RSS_BOUND_MB, f'{name}: RSS grew {growth:.1f} MB after the warm-up'

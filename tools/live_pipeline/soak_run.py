"""The soak run: the live system watched per interval from /diagnostics, and its verdict."""
from __future__ import annotations

import math
import os
import sys
import time
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from live_pipeline.figures import (bag_gaps, cpu_seconds, latest_diag_value, reported_latency_ms,
                                   rss_mb)
from live_pipeline.monitor import Monitor
from live_pipeline.processes import LiveSystem

#: RSS growth allowed per process between the end of the warm-up and the end of the run [MB].
DEFAULT_RSS_BOUND_MB = 30.0
#: Seconds at the start that count as warm-up for the RSS baseline.
DEFAULT_WARMUP_S = 30.0


@dataclass
class Interval:
    """Figures of one reporting interval."""

    index: int
    t_end_s: float
    rls_block_rate: float
    driver_lag_p99_ms: float
    rls_lost_total: int | None
    actuator_states: int
    actuator_gaps: int
    poses: int
    rls_latency: tuple[float, float, float]
    ekf_latency: tuple[float, float, float]
    rss: dict[str, float]
    cpu: dict[str, float]          # CPU share of each process over the interval [cores]
    stale_events: int
    errors: int

    def line(self, names: list[str]) -> str:
        def lat(x):
            return '/'.join('  nan' if math.isnan(v) else f'{v:5.2f}' for v in x)
        rss = ' '.join(f'{self.rss.get(n, math.nan):6.1f}' for n in names)
        cpu = ' '.join(f'{self.cpu.get(n, math.nan):4.2f}' for n in names + ['monitor'])
        lost = '-' if self.rls_lost_total is None else str(self.rls_lost_total)
        return (f'{self.index:3d} {self.t_end_s:7.0f} {self.rls_block_rate:7.0f} '
                f'{self.driver_lag_p99_ms:7.1f} {lost:>7} {self.actuator_states:7d} {self.actuator_gaps:5d} {self.poses:7d}  '
                f'{lat(self.rls_latency)}  {lat(self.ekf_latency)}  {rss}  {cpu}  '
                f'{self.stale_events:4d} {self.errors:4d}')


def header_line(names: list[str]) -> str:
    short = {'amplifier_sim': 'sim', 'capacitance_estimator': 'rls', 'pose_estimator': 'ekf',
             'recorder': 'rec'}
    rss = ' '.join(f'{short.get(n, n)[:6]:>6}' for n in names)
    cpu = ' '.join(f'{short.get(n, n)[:4]:>4}' for n in names + ['mon'])
    return ('  # t_end_s rls_blk/s lag99ms rlslost  states sgaps   poses  '
            'RLS lat p50/p99/max ms  EKF lat p50/p99/max ms  RSS MB: ' + rss
            + '  CPU cores: ' + cpu + ' stale errs')


class SoakRecorder:
    """Turns monitor intervals into :class:`Interval` figures and keeps the running totals."""

    def __init__(self, pipeline: LiveSystem, monitor: Monitor, sample_period_ns: int = 100_000) -> None:
        self.pipeline = pipeline
        self.monitor = monitor
        self.ts_ns = sample_period_ns
        self.intervals: list[Interval] = []
        self.rss_samples: list[tuple[float, dict[str, float]]] = []
        self._totals: dict[str, int] = {}
        self.t0 = time.monotonic()
        self._cpu_last = (time.monotonic(), self._cpu_now())

    def _cpu_now(self) -> dict[str, float]:
        pids = {n: r.pid for n, r in self.pipeline.nodes.items() if r.alive()}
        pids['monitor'] = os.getpid()
        return cpu_seconds(pids)

    def cpu_share(self) -> dict[str, float]:
        t0, c0 = self._cpu_last
        t1, c1 = time.monotonic(), self._cpu_now()
        self._cpu_last = (t1, c1)
        return {n: (c1[n] - c0.get(n, math.nan)) / max(t1 - t0, 1e-9) for n in c1}

    def sample_rss(self) -> dict[str, float]:
        pids = {n: r.pid for n, r in self.pipeline.nodes.items() if r.alive()}
        rss = rss_mb(pids)
        self.rss_samples.append((time.monotonic() - self.t0, rss))
        return rss

    def interval(self, index: int) -> Interval:
        """Figures of the interval from the nodes' own /diagnostics (counters, latency
        percentiles per report): the monitor subscribes to nothing at 1 kHz, so that it
        takes no CPU from the pipeline and its own queueing is not measured as latency."""
        rx = self.monitor.take()
        rls = [d[4] for d in rx.diagnostics if 'capacitance_estimator: input' in d[1]]
        ekf = [d[4] for d in rx.diagnostics if 'pose_estimator: filter' in d[1]]
        lost = latest_diag_value(rx.diagnostics, 'capacitance_estimator: input', 'lost_samples_total')
        stale = sum(1 for d in rx.diagnostics if d[2] == 3)
        errors = sum(1 for d in rx.diagnostics if d[2] == 2)
        rates = [float(v['block_rate [1/s]']) for v in rls if 'block_rate [1/s]' in v]
        lags = [float(d[4]['lag_p99_ms']) for d in rx.diagnostics
                if 'amplifier_sim' in d[1] and d[4].get('lag_p99_ms', 'nan') != 'nan']
        states = self._delta('states', rls, 'states_published_total')
        poses = self._delta('poses', ekf, 'estimates_published_total')
        missing = self._delta('missing', ekf, 'input_missing_total')
        iv = Interval(index=index, t_end_s=time.monotonic() - self.t0,
                      rls_block_rate=float(np.median(rates)) if rates else math.nan,
                      driver_lag_p99_ms=max(lags) if lags else math.nan,
                      rls_lost_total=None if lost is None else int(lost),
                      actuator_states=states, actuator_gaps=missing, poses=poses,
                      rls_latency=reported_latency_ms(rls), ekf_latency=reported_latency_ms(ekf),
                      rss=self.sample_rss(), cpu=self.cpu_share(), stale_events=stale,
                      errors=errors)
        self.intervals.append(iv)
        return iv

    def _delta(self, name: str, reports: list[dict], key: str) -> int:
        """Growth of a node's running total over the interval (0 without a report)."""
        values = [int(v[key]) for v in reports if key in v]
        if not values:
            return 0
        last = self._totals.get(name)
        self._totals[name] = values[-1]
        # a restarted node counts from zero again
        return values[-1] - (last if last is not None and last <= values[-1] else 0)

    def rss_growth(self, warmup_s: float) -> dict[str, float]:
        """Per process: RSS at the end minus the largest RSS seen during the warm-up [MB]."""
        base: dict[str, float] = defaultdict(lambda: math.nan)
        for t, rss in self.rss_samples:
            if t <= warmup_s:
                for n, v in rss.items():
                    base[n] = v if math.isnan(base[n]) else max(base[n], v)
        if not self.rss_samples:
            return {}
        last = self.rss_samples[-1][1]
        if not any(t <= warmup_s for t, _ in self.rss_samples):
            first = self.rss_samples[0][1]
            return {n: last[n] - first.get(n, math.nan) for n in last}
        return {n: last[n] - base[n] for n in last}


@dataclass
class SoakResult:
    intervals: list[Interval]
    rss_growth: dict[str, float]
    rss_first: dict[str, float]
    rss_last: dict[str, float]
    dead: list[str]
    exit_codes: dict[str, int | None]
    rls_lost_total: int | None
    bag_blocks: int
    bag_gaps: int
    bag_missing: int
    actuator_gaps: int
    has_ekf: bool
    logs: dict[str, str]

    def problems(self, rss_bound_mb: float) -> list[str]:
        out = []
        if self.dead:
            out.append(f'processes died during the run: {self.dead}')
        if self.rls_lost_total:
            out.append(f'the RLS node lost {self.rls_lost_total} samples (sequence gaps)')
        if self.rls_lost_total is None:
            out.append('the RLS node never reported lost_samples_total on /diagnostics')
        if self.bag_gaps:
            out.append(f'the bag has {self.bag_gaps} electrical gaps ({self.bag_missing} samples)')
        if self.actuator_gaps:
            out.append(f'the EKF missed {self.actuator_gaps} actuator states')
        if self.bag_blocks == 0:
            out.append('the bag has no electrical blocks')
        for name, growth in self.rss_growth.items():
            if not growth <= rss_bound_mb:
                out.append(f'{name}: RSS grew by {growth:.1f} MB (bound {rss_bound_mb:g} MB)')
        for iv in self.intervals:
            if iv.actuator_states == 0 or (self.has_ekf and iv.poses == 0):
                out.append(f'interval {iv.index}: a stream stopped (actuator states '
                           f'{iv.actuator_states}, poses {iv.poses})')
        return out


def run_soak(duration_s: float, workdir: Path, length_map: Path, *, report_every_s: float = 60.0,
             warmup_s: float = DEFAULT_WARMUP_S, scenario: str = 'sine', seed: int = 1,
             ekf: bool | None = None, rss_every_s: float = 5.0, start_timeout_s: float = 180.0,
             params: dict[str, dict[str, str]] | None = None,
             out=sys.stdout) -> SoakResult:
    """Start the pipeline, watch it for ``duration_s``, stop it; the caller runs rclpy.init."""
    pipe = LiveSystem(workdir, length_map, scenario=scenario, seed=seed, ekf=ekf, params=params)
    monitor = Monitor(keep_all=False, topics=('diagnostics',))
    names = list(pipe.nodes)
    try:
        pipe.start()
        # wait until the whole chain delivers before the clock starts
        def published(name_part: str, key: str) -> bool:
            return any(name_part in d[1] and int(d[4].get(key, 0)) > 0 for d in monitor._rx.diagnostics)

        def ready() -> bool:
            return published('capacitance_estimator: input', 'states_published_total') and (
                not pipe.has_ekf or published('pose_estimator: filter', 'estimates_published_total'))
        if not monitor.wait_for(ready, timeout=start_timeout_s):
            raise RuntimeError(f'the pipeline did not deliver within {start_timeout_s:g} s; logs in '
                               f'{workdir / "logs"}: {pipe.dead()} died')
        monitor.take()
        rec = SoakRecorder(pipe, monitor)
        print(f'soak: {", ".join(names)}; {duration_s:g} s, figures every {report_every_s:g} s; '
              f'work dir {workdir}', file=out, flush=True)
        print(header_line(names), file=out, flush=True)
        rec.sample_rss()
        index = 0
        t_next_report = report_every_s
        t_next_rss = rss_every_s
        t_end = duration_s
        while True:
            now = time.monotonic() - rec.t0
            if now >= t_next_rss and now < t_end:
                rec.sample_rss()
                t_next_rss += rss_every_s
            if now >= t_next_report or now >= t_end:
                index += 1
                print(rec.interval(index).line(names), file=out, flush=True)
                t_next_report += report_every_s
                if now >= t_end:
                    break
            if pipe.dead():
                index += 1
                print(rec.interval(index).line(names), file=out, flush=True)
                break
            time.sleep(0.2)
        dead = pipe.dead()
        first = rec.rss_samples[0][1]
        last = rec.rss_samples[-1][1]
        growth = rec.rss_growth(warmup_s)
        lost = None
        for iv in rec.intervals:
            if iv.rls_lost_total is not None:
                lost = iv.rls_lost_total
    finally:
        codes = pipe.stop()
        monitor.close()
    blocks, gaps, missing = bag_gaps(pipe.bag) if pipe.bag.exists() else (0, 0, 0)
    return SoakResult(intervals=rec.intervals, rss_growth=growth, rss_first=first, rss_last=last,
                      dead=dead, exit_codes=codes, rls_lost_total=lost, bag_blocks=blocks,
                      bag_gaps=gaps, bag_missing=missing,
                      actuator_gaps=sum(iv.actuator_gaps for iv in rec.intervals),
                      has_ekf=pipe.has_ekf, logs={n: r.log() for n, r in pipe.nodes.items()})


def summary(result: SoakResult, rss_bound_mb: float, warmup_s: float) -> str:
    lines = ['', '=== soak summary ===']
    lines.append(f'sequence gaps: RLS node lost {result.rls_lost_total} samples; bag '
                 f'{result.bag_blocks} blocks, {result.bag_gaps} gaps ({result.bag_missing} samples); '
                 f'actuator_state missing at the EKF input (its input_missing_total) '
                 f'{result.actuator_gaps} states')
    for name in result.rss_last:
        lines.append(f'RSS {name:22s} start {result.rss_first.get(name, math.nan):7.1f} MB, end '
                     f'{result.rss_last[name]:7.1f} MB, growth after the {warmup_s:g} s warm-up '
                     f'{result.rss_growth.get(name, math.nan):+6.1f} MB (bound {rss_bound_mb:g} MB)')
    rls = np.array([iv.rls_latency for iv in result.intervals])
    ekf = np.array([iv.ekf_latency for iv in result.intervals])
    if len(rls):
        lines.append('RLS latency p50 per interval: min %.2f max %.2f ms; p99 min %.2f max %.2f ms'
                     % (np.nanmin(rls[:, 0]), np.nanmax(rls[:, 0]), np.nanmin(rls[:, 1]),
                        np.nanmax(rls[:, 1])))
    if result.has_ekf and len(ekf) and np.isfinite(ekf).any():
        lines.append('EKF latency p50 per interval: min %.2f max %.2f ms; p99 min %.2f max %.2f ms'
                     % (np.nanmin(ekf[:, 0]), np.nanmax(ekf[:, 0]), np.nanmin(ekf[:, 1]),
                        np.nanmax(ekf[:, 1])))
    elif not result.has_ekf:
        lines.append('EKF: pose_estimator is not installed; ran without it')
    lines.append(f'exit codes: {result.exit_codes}')
    problems = result.problems(rss_bound_mb)
    lines.append('verdict: ' + ('PASS' if not problems else 'FAIL: ' + '; '.join(problems)))
    return '\n'.join(lines)

"""Figures of a live run: sequence gaps, latency percentiles, CPU time and RSS of processes."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import psutil

from tplatform_core import bagio, topics


def sequence_gaps(firsts: list[int], lengths: list[int]) -> tuple[int, int]:
    """(gaps, samples missing) in a stream of blocks (first sequence, length), in arrival order."""
    gaps = missing = 0
    expected = None
    for first, n in zip(firsts, lengths):
        if expected is not None and first > expected:
            gaps += 1
            missing += first - expected
        if expected is None or first + n > expected:
            expected = first + n
    return gaps, missing


def reported_latency_ms(reports: list[dict]) -> tuple[float, float, float]:
    """(p50, p99, max) [ms] of an interval from a node's per-report latency percentiles:
    the median of the p50s, the largest p99 and the largest maximum."""
    def values(key: str) -> np.ndarray:
        a = np.array([float(v.get(key, 'nan')) for v in reports], dtype=np.float64)
        return a[np.isfinite(a)] * 1e3
    p50, p99, mx = values('latency_p50 [s]'), values('latency_p99 [s]'), values('latency_max [s]')
    if not p50.size:
        return (math.nan, math.nan, math.nan)
    return (float(np.median(p50)), float(p99.max()) if p99.size else math.nan,
            float(mx.max()) if mx.size else math.nan)


def cpu_seconds(pids: dict[str, int]) -> dict[str, float]:
    """User + system CPU time of each process so far [s]."""
    out = {}
    for name, pid in pids.items():
        try:
            t = psutil.Process(pid).cpu_times()
            out[name] = t.user + t.system
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            out[name] = math.nan
    return out


def rss_mb(pids: dict[str, int]) -> dict[str, float]:
    out = {}
    for name, pid in pids.items():
        try:
            out[name] = psutil.Process(pid).memory_info().rss / 2**20
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            out[name] = math.nan
    return out


def latest_diag_value(diags: list, name_part: str, key: str) -> str | None:
    for rec in reversed(diags):
        if name_part in rec[1] and key in rec[4]:
            return rec[4][key]
    return None


def bag_gaps(bag: Path) -> tuple[int, int, int]:
    """(electrical blocks, gaps, samples missing) in the recorder's bag."""
    firsts, lengths = [], []
    for rec in bagio.read_messages(bag, topics=[topics.ELECTRICAL_TOPIC]):
        firsts.append(int(rec.msg.first_sequence))
        lengths.append(len(rec.msg.voltage_1))
    order = np.argsort(firsts, kind='stable')
    f = [firsts[i] for i in order]
    n = [lengths[i] for i in order]
    gaps, missing = sequence_gaps(f, n)
    return len(firsts), gaps, missing

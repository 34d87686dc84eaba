"""Tables and figures of a study: accuracy against each kind and size of parameter error.

* ``robustness.csv``: one row per drift case, estimator and scenario class (undisturbed:
  every scenario but manual pushing; pushed: manual pushing), with the median, 90th
  percentile and largest alpha and q_x RMS error over units and scenarios, and the share of
  runs above :data:`BREAKDOWN_DEG` (where an estimator has broken down).
* ``robustness.md``: the same as a table, and the sensitivity of each estimator to each
  kind of change (the rise of the median alpha RMS per percent of change, per K of a
  warming, fitted through the unchanged case), which is the dynamic vs kinematic comparison
  of the paper's claim.
* ``robustness_drift.png``: alpha RMS against the size of the change, one panel per kind.
* ``robustness_units.png``: each unit's error in the unchanged case against the size of
  its manufacturing spread.

No rclpy.
"""
from __future__ import annotations

import csv
import math
from collections import Counter, defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tplatform_study.spec import level_in_display_units, level_scale
from tplatform_study.unit_run import ESTIMATORS

#: An alpha RMS error [deg] above which a run counts as a breakdown of its estimator.
BREAKDOWN_DEG = 2.0
PUSHED_SCENARIOS = ('manual_pushing',)


def scenario_class(scenario: str) -> str:
    return 'pushed' if scenario in PUSHED_SCENARIOS else 'undisturbed'


def _collect(results: Sequence[dict[str, Any]]) -> dict[tuple, dict[str, list[float]]]:
    """{(case, kind, level, estimator, class): {'alpha': [...], 'q_x': [...]}}. A filter that
    the unit's calibration refused (it diverged in the noise tuning) is an infinite error on
    every scenario of the unit: a breakdown of that filter on that unit."""
    out: dict[tuple, dict[str, list[float]]] = defaultdict(lambda: {'alpha': [], 'q_x': []})
    for result in results:
        for case in result.get('cases', ()):
            rows = list(case['errors'])
            scenarios = dict.fromkeys(row['scenario'] for row in rows)
            rows += [{'scenario': s, 'estimator': label, 'alpha_deg': math.inf,
                      'q_x_mm': math.inf}
                     for label in result.get('refused', {}) for s in scenarios]
            for row in rows:
                key = (case['case'], case['kind'], float(case['level']), row['estimator'],
                       scenario_class(row['scenario']))
                out[key]['alpha'].append(float(row['alpha_deg']))
                out[key]['q_x'].append(float(row['q_x_mm']))
    return out


def _stat(values: list[float], q: float) -> float:
    """Quantile ``q`` (numpy's linear interpolation) of errors, a diverged run (not finite)
    being an infinite error: the quantile is infinite when it interpolates towards one."""
    arr = np.asarray(values, float)
    if not arr.size:
        return float('nan')
    finite = np.isfinite(arr)
    if finite.all():
        return float(np.quantile(arr, q))
    ordered = np.sort(np.where(finite, arr, np.inf))
    pos = q * (arr.size - 1)
    lo = int(math.floor(pos))
    if not np.isfinite(ordered[lo]) or (pos > lo and not np.isfinite(ordered[lo + 1])):
        return math.inf
    # only finite neighbours: the same quantile with the infinite runs at the finite maximum
    return float(np.quantile(np.where(finite, arr, arr[finite].max()), q))


def summary_rows(results: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """The rows of robustness.csv (see the module docstring), unchanged case first."""
    rows = []
    for (case, kind, level, est, cls), v in _collect(results).items():
        alpha = np.asarray(v['alpha'], float)
        rows.append({'case': case, 'kind': kind, 'level': level, 'estimator': est,
                     'scenarios': cls, 'runs': int(alpha.size),
                     'alpha_median_deg': _stat(v['alpha'], 0.5),
                     'alpha_p90_deg': _stat(v['alpha'], 0.9),
                     'alpha_max_deg': _stat(v['alpha'], 1.0),
                     'q_x_median_mm': _stat(v['q_x'], 0.5),
                     'q_x_p90_mm': _stat(v['q_x'], 0.9),
                     'breakdown_share': float(np.mean(~(alpha <= BREAKDOWN_DEG)))})
    order = {e: i for i, e in enumerate(ESTIMATORS)}
    rows.sort(key=lambda r: (r['kind'] != 'none', r['kind'], r['level'], r['scenarios'],
                             order.get(r['estimator'], 99)))
    return rows


def sensitivities(rows: Sequence[dict[str, Any]], scenarios: str = 'undisturbed'
                  ) -> dict[tuple[str, str], float]:
    """{(kind, estimator): rise of the median alpha RMS [deg] per percent of change (per K
    of a warming)}: the least-squares slope through the unchanged case's median."""
    base = {r['estimator']: r['alpha_median_deg'] for r in rows
            if r['kind'] == 'none' and r['scenarios'] == scenarios}
    pts: dict[tuple[str, str], list[tuple[float, float]]] = defaultdict(list)
    for r in rows:
        if r['kind'] != 'none' and r['scenarios'] == scenarios and r['estimator'] in base:
            pts[(r['kind'], r['estimator'])].append(
                (level_in_display_units(r['kind'], r['level']),
                 r['alpha_median_deg'] - base[r['estimator']]))
    out = {}
    for key, xy in pts.items():
        x = np.array([p[0] for p in xy])
        y = np.array([p[1] for p in xy])
        out[key] = float(np.dot(x, y) / np.dot(x, x)) if np.all(np.isfinite(y)) else math.inf
    return out


def write_tables(results: Sequence[dict[str, Any]], out: Path) -> list[Path]:
    rows = summary_rows(results)
    csv_path = out / 'robustness.csv'
    with open(csv_path, 'w', newline='') as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]) if rows else ['case'])
        writer.writeheader()
        writer.writerows(rows)
    md_path = out / 'robustness.md'
    md_path.write_text(markdown(results, rows))
    return [csv_path, md_path]


def markdown(results: Sequence[dict[str, Any]], rows: Sequence[dict[str, Any]]) -> str:
    ok = [r for r in results if 'error' not in r]
    bistable = sum(1 for r in ok if r.get('stable_equilibria_0V') == 2)
    refused = Counter(label for r in ok for label in r.get('refused', {}))
    lines = [f'Robustness study: {len(ok)} units evaluated'
             + (f', {len(results) - len(ok)} failed' if len(ok) < len(results) else '')
             + f'; {bistable} of them bistable at 0 V.'
             + (' Refused by their own calibration (diverged in its noise tuning; counted as '
                'breakdowns on every scenario): '
                + ', '.join(f'{e} on {refused[e]} units' for e in ESTIMATORS if refused[e])
                + '.' if refused else ''), '',
             'alpha RMS error [deg] over units and scenarios: median (90th percentile); '
             f'runs above {BREAKDOWN_DEG:g} deg in brackets when any.', '']
    for cls in ('undisturbed', 'pushed'):
        sub = [r for r in rows if r['scenarios'] == cls]
        if not sub:
            continue
        lines += [f'### {cls.capitalize()} scenarios', '',
                  '| case | ' + ' | '.join(ESTIMATORS) + ' |',
                  '|---|' + '---|' * len(ESTIMATORS)]
        by_case: dict[str, dict[str, dict]] = defaultdict(dict)
        for r in sub:
            by_case[r['case']][r['estimator']] = r
        for case, ests in by_case.items():
            cells = []
            for e in ESTIMATORS:
                r = ests.get(e)
                if r is None:
                    cells.append('-')
                    continue
                cell = f"{r['alpha_median_deg']:.2f} ({r['alpha_p90_deg']:.2f})"
                if r['breakdown_share'] > 0:
                    cell += f" [{100 * r['breakdown_share']:.0f} %]"
                cells.append(cell)
            lines.append(f'| {case} | ' + ' | '.join(cells) + ' |')
        lines.append('')
    sens = sensitivities(rows)
    if sens:
        kinds = sorted({k for k, _ in sens})
        lines += ['### Sensitivity (undisturbed scenarios)', '',
                  'Rise of the median alpha RMS error per percent of parameter change '
                  '[deg/%], per K of a warming [deg/K]:', '',
                  '| kind | ' + ' | '.join(ESTIMATORS) + ' |',
                  '|---|' + '---|' * len(ESTIMATORS)]
        for kind in kinds:
            lines.append(f'| {kind} | ' + ' | '.join(
                f'{sens[(kind, e)]:.3f}' if (kind, e) in sens else '-' for e in ESTIMATORS)
                + ' |')
        lines.append('')
    return '\n'.join(lines)


def write_figures(results: Sequence[dict[str, Any]], out: Path) -> list[Path]:
    import matplotlib  # noqa: PLC0415 - plotting only when figures are written
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt  # noqa: PLC0415
    rows = [r for r in summary_rows(results) if r['scenarios'] == 'undisturbed']
    kinds = sorted({r['kind'] for r in rows if r['kind'] != 'none'})
    data = _collect(results)
    paths = []
    if kinds:
        fig, axes = plt.subplots(1, len(kinds), figsize=(3.6 * len(kinds), 3.4), squeeze=False,
                                 sharey=True)
        for ax, kind in zip(axes[0], kinds):
            for est, color in zip(ESTIMATORS, ('tab:gray', 'tab:blue', 'tab:orange')):
                levels = [0.0] + sorted({k[2] for k in data if k[1] == kind})
                med, lo, hi = [], [], []
                for level in levels:
                    key = next((k for k in data if k[1] == ('none' if level == 0 else kind)
                                and k[2] == level and k[3] == est and k[4] == 'undisturbed'),
                               None)
                    vals = data[key]['alpha'] if key else []
                    med.append(_stat(vals, 0.5))
                    lo.append(_stat(vals, 0.1))
                    hi.append(_stat(vals, 0.9))
                x = np.array([level_in_display_units(kind, v) for v in levels])
                ax.plot(x, med, 'o-', color=color, label=est)
                ax.fill_between(x, np.minimum(lo, 1e3), np.minimum(hi, 1e3), color=color,
                                alpha=0.2)
            ax.set_yscale('log')
            ax.set_title(kind)
            ax.set_xlabel(level_scale(kind).axis_label)
            ax.grid(True, which='both', alpha=0.3)
        axes[0][0].set_ylabel('alpha RMS [deg] (median, 10-90 %)')
        axes[0][0].legend(fontsize=8)
        fig.tight_layout()
        path = out / 'robustness_drift.png'
        fig.savefig(path, dpi=120)
        plt.close(fig)
        paths.append(path)
    fig, ax = plt.subplots(figsize=(5, 3.4))
    for est, color in zip(ESTIMATORS, ('tab:gray', 'tab:blue', 'tab:orange')):
        xs, ys = [], []
        for r in results:
            case = next((c for c in r.get('cases', ()) if c['kind'] == 'none'), None)
            if case is None:
                continue
            errs = [e['alpha_deg'] for e in case['errors'] if e['estimator'] == est
                    and scenario_class(e['scenario']) == 'undisturbed']
            if errs:
                logs = np.log(np.asarray(list(r['spread'].values()) or [1.0]))
                xs.append(100.0 * float(np.sqrt(np.mean(logs ** 2))))
                ys.append(float(np.mean(errs)))
        ax.plot(xs, ys, 'o', color=color, label=est, alpha=0.7)
    ax.set_yscale('log')
    ax.set_xlabel('unit\'s manufacturing spread (RMS of log factors) [%]')
    ax.set_ylabel('alpha RMS, unchanged case [deg]')
    ax.grid(True, which='both', alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = out / 'robustness_units.png'
    fig.savefig(path, dpi=120)
    plt.close(fig)
    paths.append(path)
    return paths

"""Table I (RMS prediction errors) as Markdown and CSV, and the records as JSON. No rclpy.

Layout as in the paper: per scenario three rows (q_x [mm], q_y [mm], alpha [deg]),
columns Model (open loop), EKF3, EKF2. The targets of Table I
are checked by :func:`check_targets`.

Records that carry the consistency of the published covariance
(:meth:`~tplatform_estimation.evaluation.metrics.PoseConsistency.as_dict`: 2-sigma
coverage per DoF, mean NEES over (q_x, q_y, alpha)) get a second table
(:func:`consistency_markdown`, ``consistency.csv``) and its checks against
:data:`COVERAGE_BAND` and :data:`NEES_BAND` (:func:`check_consistency`).
"""
from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from tplatform_estimation.evaluation.recording import SCENARIO_ORDER, SCENARIO_TITLES

COLUMNS = ('Model', 'EKF3', 'EKF2')
DOFS = (('q_x_mm', 'q_x (mm)'), ('q_y_mm', 'q_y (mm)'), ('alpha_deg', 'alpha (deg)'))
#: The paper's hardware results (Table I), for side-by-side reading.
PAPER_TABLE_I = {
    'sine': {'Model': (0.74, 0.15, 1.82), 'EKF3': (0.50, 0.22, 0.44), 'EKF2': (0.48, 0.20, 0.63)},
    'modulated_sine': {'Model': (4.49, 0.44, 9.12), 'EKF3': (0.60, 0.25, 0.47),
                       'EKF2': (0.55, 0.23, 0.59)},
    'steps': {'Model': (1.16, 0.20, 2.31), 'EKF3': (0.65, 0.28, 0.50), 'EKF2': (0.61, 0.26, 0.60)},
    'stairs': {'Model': (1.19, 0.23, 2.24), 'EKF3': (0.65, 0.27, 0.47), 'EKF2': (0.63, 0.25, 0.58)},
    'manual_pushing': {'Model': (8.13, 0.69, 16.39), 'EKF3': (0.98, 0.24, 0.79),
                       'EKF2': (0.97, 0.22, 0.91)},
}


def _sorted_scenarios(records: Sequence[dict]) -> list[str]:
    seen = []
    for r in records:
        if r['scenario'] not in seen:
            seen.append(r['scenario'])
    rank = {s: i for i, s in enumerate(SCENARIO_ORDER)}
    return sorted(seen, key=lambda s: (rank.get(s, len(rank)), s))


def _lookup(records: Sequence[dict]) -> dict[tuple[str, str], dict]:
    return {(r['scenario'], r['estimator']): r for r in records}


def _fmt(x: float) -> str:
    return 'n/a' if x is None or not math.isfinite(x) else f'{x:.2f}'


def table_markdown(records: Sequence[dict], *, with_paper: bool = True) -> str:
    """Table I in Markdown; with ``with_paper``, the paper's hardware numbers in brackets."""
    head = '| Scenario | DoF | ' + ' | '.join(COLUMNS) + ' |'
    lines = ['Prediction errors (RMS) on simulated runs' + (
        '; [paper, hardware]' if with_paper else ''), '', head,
        '|' + '---|' * (2 + len(COLUMNS))]
    look = _lookup(records)
    for scen in _sorted_scenarios(records):
        for i, (key, name) in enumerate(DOFS):
            cells = []
            for c in COLUMNS:
                val = _fmt(look[(scen, c)][key]) if (scen, c) in look else 'n/a'
                paper = PAPER_TABLE_I.get(scen, {}).get(c)
                if with_paper and paper is not None:
                    val += f' [{paper[i]:.2f}]'
                cells.append(val)
            title = SCENARIO_TITLES.get(scen, scen) if i == 0 else ''
            lines.append(f'| {title} | {name} | ' + ' | '.join(cells) + ' |')
    return '\n'.join(lines) + '\n'


def table_csv(records: Sequence[dict]) -> str:
    """Table I as CSV: scenario, dof, unit, Model, EKF3, EKF2 (numbers, empty when missing)."""
    look = _lookup(records)
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(['scenario', 'dof', 'unit', *COLUMNS])
    for scen in _sorted_scenarios(records):
        for key, name in DOFS:
            dof, unit = name.split(' ')
            w.writerow([scen, dof, unit.strip('()')] + [
                '' if (scen, c) not in look or not math.isfinite(look[(scen, c)][key])
                else f'{look[(scen, c)][key]:.4f}' for c in COLUMNS])
    return buf.getvalue()


def jsonable(x):
    """``x`` with NaN/inf as None and numpy scalars as Python numbers (strict JSON)."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if hasattr(x, 'item'):
        return jsonable(x.item())
    return x


def records_json(records: Sequence[dict], meta: dict | None = None) -> str:
    """``{"meta": ..., "records": [...]}``: one record per bag and estimator (NaN -> null)."""
    return json.dumps(jsonable({'meta': meta or {}, 'records': list(records)}), indent=2) + '\n'


@dataclass(frozen=True)
class Target:
    scenario_group: str   # 'undisturbed' or 'manual_pushing'
    estimator: str
    dof: str
    limit: float


#: Table I targets: alpha EKF3 <= 0.5 / EKF2 <= 0.6 deg undisturbed, 0.8 / 0.9 deg
#: under manual pushing; q_x <= 0.6 mm and q_y <= 0.3 mm for both filters on the undisturbed
#: runs (the paper's own q_x under pushing is ~1 mm, so the q limits are read as undisturbed).
TARGETS = (
    Target('undisturbed', 'EKF3', 'alpha_deg', 0.5), Target('undisturbed', 'EKF2', 'alpha_deg', 0.6),
    Target('manual_pushing', 'EKF3', 'alpha_deg', 0.8),
    Target('manual_pushing', 'EKF2', 'alpha_deg', 0.9),
    Target('undisturbed', 'EKF3', 'q_x_mm', 0.6), Target('undisturbed', 'EKF2', 'q_x_mm', 0.6),
    Target('undisturbed', 'EKF3', 'q_y_mm', 0.3), Target('undisturbed', 'EKF2', 'q_y_mm', 0.3),
)
#: The open-loop model must be at least this many times worse than EKF2 under pushing (alpha).
OPEN_LOOP_FACTOR = 5.0


def check_targets(records: Sequence[dict]) -> list[tuple[str, bool]]:
    """(description, met) for each target and scenario present in ``records``."""
    look = _lookup(records)
    out = []
    for scen in _sorted_scenarios(records):
        group = 'manual_pushing' if scen == 'manual_pushing' else 'undisturbed'
        for t in TARGETS:
            if t.scenario_group != group or (scen, t.estimator) not in look:
                continue
            v = look[(scen, t.estimator)][t.dof]
            ok = v is not None and math.isfinite(v) and v <= t.limit
            out.append((f'{scen} {t.estimator} {t.dof} = {_fmt(v)} <= {t.limit}', ok))
        if scen == 'manual_pushing' and (scen, 'Model') in look and (scen, 'EKF2') in look:
            m, e = look[(scen, 'Model')]['alpha_deg'], look[(scen, 'EKF2')]['alpha_deg']
            ok = math.isfinite(m) and math.isfinite(e) and m >= OPEN_LOOP_FACTOR * e
            ratio = m / e if e else float('inf')
            out.append((f'{scen} Model alpha / EKF2 alpha = {ratio:.1f} >= {OPEN_LOOP_FACTOR:g}', ok))
    return out


# -- consistency of the published covariance ---------------------------------------------------
#: Record fields of the consistency table: (key, column title).
CONSISTENCY_COLUMNS = (('coverage_q_x', '2-sigma q_x (%)'), ('coverage_q_y', '2-sigma q_y (%)'),
                       ('coverage_alpha', '2-sigma alpha (%)'), ('nees_mean', 'mean NEES'))
#: Accepted 2-sigma coverage per DoF [-] (a consistent Gaussian covariance gives 95.4 %).
COVERAGE_BAND = (0.93, 0.98)
#: Accepted mean NEES over (q_x, q_y, alpha) [-] (consistent: 3, the chi-square mean).
NEES_BAND = (2.0, 4.0)


def _consistency_records(records: Sequence[dict]) -> list[dict]:
    rank = {c: i for i, c in enumerate(COLUMNS)}
    order = {s: i for i, s in enumerate(_sorted_scenarios(records))}
    rows = [r for r in records if all(k in r for k, _ in CONSISTENCY_COLUMNS)]
    return sorted(rows, key=lambda r: (order[r['scenario']],
                                       rank.get(r['estimator'], len(rank)), r['estimator']))


def _cell(key: str, value) -> str:
    if value is None or not math.isfinite(value):
        return 'n/a'
    return f'{100.0 * value:.1f}' if key.startswith('coverage') else f'{value:.2f}'


def consistency_markdown(records: Sequence[dict]) -> str:
    """The consistency table (one row per scenario and estimator that has the fields), or ''."""
    rows = _consistency_records(records)
    if not rows:
        return ''
    lines = ['Consistency of the published covariance against the camera (2-sigma coverage '
             f'per DoF, target {100 * COVERAGE_BAND[0]:.0f}-{100 * COVERAGE_BAND[1]:.0f} %; '
             f'mean NEES over (q_x, q_y, alpha), target {NEES_BAND[0]:g}-{NEES_BAND[1]:g}; '
             "the camera's noise added to the predicted variance)", '',
             '| Scenario | Estimator | ' + ' | '.join(t for _, t in CONSISTENCY_COLUMNS) + ' |',
             '|' + '---|' * (2 + len(CONSISTENCY_COLUMNS))]
    last = None
    for r in rows:
        title = SCENARIO_TITLES.get(r['scenario'], r['scenario']) if r['scenario'] != last else ''
        last = r['scenario']
        lines.append(f'| {title} | {r["estimator"]} | '
                     + ' | '.join(_cell(k, r[k]) for k, _ in CONSISTENCY_COLUMNS) + ' |')
    return '\n'.join(lines) + '\n'


def consistency_csv(records: Sequence[dict]) -> str:
    """The consistency table as CSV: scenario, estimator, coverage_q_x, coverage_q_y,
    coverage_alpha (fractions), nees_mean (empty when missing)."""
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(['scenario', 'estimator'] + [k for k, _ in CONSISTENCY_COLUMNS])
    for r in _consistency_records(records):
        w.writerow([r['scenario'], r['estimator']] + [
            '' if r[k] is None or not math.isfinite(r[k]) else f'{r[k]:.4f}'
            for k, _ in CONSISTENCY_COLUMNS])
    return buf.getvalue()


def check_consistency(records: Sequence[dict]) -> list[tuple[str, bool]]:
    """(description, met) per record with consistency fields: each coverage within
    :data:`COVERAGE_BAND`, the mean NEES within :data:`NEES_BAND` (NaN never counts as met)."""
    out = []
    for r in _consistency_records(records):
        for key, _ in CONSISTENCY_COLUMNS:
            lo, hi = NEES_BAND if key == 'nees_mean' else COVERAGE_BAND
            v = r[key]
            ok = v is not None and math.isfinite(v) and lo <= v <= hi
            text = (f'{_cell(key, v)} in [{lo:g}, {hi:g}]' if key == 'nees_mean'
                    else f'{_cell(key, v)} % in [{100 * lo:.0f}, {100 * hi:.0f}] %')
            out.append((f'{r["scenario"]} {r["estimator"]} {key} = {text}', ok))
    return out


def write_tables(records: Sequence[dict], out: Path, meta: dict | None = None) -> dict[str, Path]:
    """table1.md, table1.csv, results.json in ``out`` (and consistency.csv when the records
    carry the consistency of the covariance); returns their paths."""
    out.mkdir(parents=True, exist_ok=True)
    paths = {'markdown': out / 'table1.md', 'csv': out / 'table1.csv', 'json': out / 'results.json'}
    checks = check_targets(records)
    md = table_markdown(records)
    if checks:
        md += '\nTargets:\n\n' + '\n'.join(f'- [{"x" if ok else " "}] {text}'
                                           for text, ok in checks) + '\n'
    consistency = consistency_markdown(records)
    if consistency:
        md += '\n' + consistency + '\nConsistency targets:\n\n' + '\n'.join(
            f'- [{"x" if ok else " "}] {text}' for text, ok in check_consistency(records)) + '\n'
        paths['consistency_csv'] = out / 'consistency.csv'
        paths['consistency_csv'].write_text(consistency_csv(records))
    paths['markdown'].write_text(md)
    paths['csv'].write_text(table_csv(records))
    paths['json'].write_text(records_json(records, meta))
    return paths

"""Table I output (Markdown, CSV, strict JSON) and the target checks of issue 8."""
from __future__ import annotations

import csv
import io
import json
import math

from tplatform_estimation.evaluation.report import (check_targets, records_json, table_csv,
                                                    table_markdown, write_tables)


def _records(pushing_model_alpha=16.0, steps_ekf3_alpha=0.45):
    out = []
    values = {
        ('steps', 'Model'): (1.2, 0.2, 2.3), ('steps', 'EKF3'): (0.5, 0.2, steps_ekf3_alpha),
        ('steps', 'EKF2'): (0.55, 0.25, 0.58),
        ('manual_pushing', 'Model'): (8.0, 0.7, pushing_model_alpha),
        ('manual_pushing', 'EKF3'): (0.9, 0.2, 0.75), ('manual_pushing', 'EKF2'): (0.9, 0.2, 0.85),
        ('sine', 'EKF2'): (0.4, float('nan'), 0.6),
    }
    for (scen, est), (qx, qy, a) in values.items():
        out.append({'bag': f'bags/{scen}', 'scenario': scen, 'estimator': est, 'q_x_mm': qx,
                    'q_y_mm': qy, 'alpha_deg': a, 'samples': 100})
    return out


def test_markdown_has_paper_layout_and_order():
    md = table_markdown(_records())
    lines = [ln for ln in md.splitlines() if ln.startswith('|')]
    assert lines[0] == '| Scenario | DoF | Model | EKF3 | EKF2 |'
    titles = [ln.split('|')[1].strip() for ln in lines[2:] if ln.split('|')[1].strip()]
    assert titles == ['Sine', 'Steps', 'Manual Pushing']      # Table I order, not input order
    steps_alpha = next(ln for ln in lines if 'alpha' in ln and lines.index(ln) > 4)
    assert '0.45 [0.50]' in steps_alpha and '2.30 [2.31]' in steps_alpha
    assert 'n/a' in md   # the sine row has no Model / EKF3 entries and a NaN


def test_csv_numbers_and_missing_cells():
    rows = list(csv.reader(io.StringIO(table_csv(_records()))))
    assert rows[0] == ['scenario', 'dof', 'unit', 'Model', 'EKF3', 'EKF2']
    by = {(r[0], r[1]): r for r in rows[1:]}
    assert by[('steps', 'alpha')][2:] == ['deg', '2.3000', '0.4500', '0.5800']
    assert by[('sine', 'q_y')][3:] == ['', '', '']   # missing estimators and a NaN: empty


def test_json_is_strict_and_keeps_every_record():
    text = records_json(_records(), {'simulated': True})
    doc = json.loads(text, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
    assert doc['meta']['simulated'] is True
    assert len(doc['records']) == 7
    sine = next(r for r in doc['records'] if r['scenario'] == 'sine')
    assert sine['q_y_mm'] is None and math.isclose(sine['alpha_deg'], 0.6)


def test_targets_met_and_missed():
    checks = dict(check_targets(_records()))
    # a missing number (NaN) never counts as met; everything else here is within the targets
    assert [k for k, ok in checks.items() if not ok] == ['sine EKF2 q_y_mm = n/a <= 0.3']
    missed = dict(check_targets(_records(pushing_model_alpha=3.0, steps_ekf3_alpha=0.7)))
    assert not missed['steps EKF3 alpha_deg = 0.70 <= 0.5']
    ratio = next(k for k in missed if 'Model alpha / EKF2' in k)
    assert not missed[ratio] and '3.5' in ratio


def test_write_tables_lists_targets(tmp_path):
    paths = write_tables(_records(), tmp_path / 'out', {'x': 1})
    assert {p.name for p in paths.values()} == {'table1.md', 'table1.csv', 'results.json'}
    assert '- [x] manual_pushing EKF2 alpha_deg = 0.85 <= 0.9' in paths['markdown'].read_text()

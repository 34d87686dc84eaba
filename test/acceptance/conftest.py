"""Fixtures of the acceptance tests: the live-accuracy table, written at the end of the run."""
from __future__ import annotations

import pytest

_MEASUREMENTS: list = []


@pytest.fixture(scope='session')
def live_table() -> list:
    """Measurements (live_accuracy.Measurement) of the session's runs, in run order."""
    return _MEASUREMENTS


def pytest_terminal_summary(terminalreporter) -> None:
    if not _MEASUREMENTS:
        return
    from live_accuracy import TABLE_HEADER
    terminalreporter.section('live accuracy (tools/live_accuracy.py)')
    for line in [TABLE_HEADER] + [m.row() for m in _MEASUREMENTS]:
        terminalreporter.write_line(line)
    logs = sorted({str(m.log_dir.parent.parent) for m in _MEASUREMENTS if m.log_dir})
    terminalreporter.write_line(f'logs: {", ".join(logs)}')

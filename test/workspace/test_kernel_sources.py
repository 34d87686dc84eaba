"""Which source changes drop the numba caches (tools/tplatform.py): the kernels' files and
every project module they import, since a compiled kernel keeps the globals it read."""
from __future__ import annotations

import importlib.util

from tplatform_testing import ROOT


def _tool():
    spec = importlib.util.spec_from_file_location('tplatform_tool', ROOT / 'tools' / 'tplatform.py')
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_kernel_sources_follow_the_kernels_imports():
    sources = {p.relative_to(ROOT / 'src').as_posix() for p in _tool().kernel_sources()}
    # defines kernels
    assert 'tplatform_estimation/tplatform_estimation/ekf/_filter_body.py' in sources
    # no numba in it, but its CFG_* indices are frozen into the filter kernels
    assert 'tplatform_estimation/tplatform_estimation/ekf/constants.py' in sources
    # nothing compiled reads the bag reader or the nodes
    assert 'tplatform_core/tplatform_core/bagio/reader.py' not in sources
    assert 'tplatform_estimation/tplatform_estimation/nodes/pose_estimator.py' not in sources


def test_relative_and_absolute_imports_resolve_to_project_modules(tmp_path):
    tool = _tool()
    pkg = tmp_path / 'pkg' / 'sub'
    pkg.mkdir(parents=True)
    for name in ('pkg/__init__.py', 'pkg/sub/__init__.py', 'pkg/sub/b.py', 'pkg/c.py',
                 'pkg/d.py'):
        (tmp_path / name).write_text('')
    source = pkg / 'a.py'
    source.write_text('import numpy\nfrom .b import X\nfrom .. import c\nimport pkg.d as dd\n'
                      'def f():\n    from ..sub import b\n')
    modules = {'pkg': tmp_path / 'pkg/__init__.py', 'pkg.sub': pkg / '__init__.py',
               'pkg.sub.a': source, 'pkg.sub.b': pkg / 'b.py', 'pkg.c': tmp_path / 'pkg/c.py',
               'pkg.d': tmp_path / 'pkg/d.py'}
    assert tool.imported_project_modules(source, 'pkg.sub.a', modules) == {
        'pkg', 'pkg.sub', 'pkg.sub.b', 'pkg.c', 'pkg.d'}

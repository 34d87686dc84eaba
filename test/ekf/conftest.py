"""Make the stand-in models importable and keep plots headless."""
import os

os.environ.setdefault('MPLBACKEND', 'Agg')
# test/ekf is on the pytest pythonpath (pytest.ini), so standin_models imports by name.


import pytest  # noqa: E402


@pytest.fixture(scope='session')
def osc():
    """The compiled filter on the linear stand-in oscillator (compiled once a session)."""
    from standin_models import osc_A, osc_C, osc_f, osc_h
    from tplatform_estimation.ekf import kernels as kn
    return kn.build_filter_kernels(osc_f, osc_A, osc_h, osc_C, 4, 2)


@pytest.fixture(scope='session')
def pend():
    """The compiled filter on the nonlinear stand-in pendulum."""
    from standin_models import pend_A, pend_C, pend_f, pend_h
    from tplatform_estimation.ekf import kernels as kn
    return kn.build_filter_kernels(pend_f, pend_A, pend_h, pend_C, 2, 2)

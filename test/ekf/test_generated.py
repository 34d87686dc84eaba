"""The committed, numba-cached kernel modules are the filter body with the model bound."""
from __future__ import annotations

import numpy as np

from standin_models import OSC_P, osc_A, osc_C, osc_f, osc_h
from tplatform_estimation.ekf import generate_kernels, kernels as kn


def test_generated_modules_are_up_to_date():
    for name in generate_kernels.BINDINGS:
        text = (generate_kernels.HERE / name).read_text()
        assert text == generate_kernels.render(name), (
            f'{name} is stale: run python -m tplatform_estimation.ekf.generate_kernels')
    assert generate_kernels.main(['--check']) == 0


def test_platform_kernels_and_runtime_build_run_the_same_body():
    # the same body, bound at run time to a stand-in, and bound in the generated modules
    osc = kn.build_filter_kernels(osc_f, osc_A, osc_h, osc_C, 4, 2)
    ekf2 = kn.platform_kernels('EKF2')
    ekf3 = kn.platform_kernels('EKF3')
    assert (ekf2.n, ekf2.m, ekf3.n, ekf3.m) == (4, 2, 6, 2)
    x, P = np.array([0.1, 0.0, 0.0, 0.0]), np.eye(4) * 1e-2
    ws = kn.FilterWorkspace.allocate(4, 2, 5)
    flags = osc.step(x, P, 1e-3, np.zeros(2), np.zeros(2), np.zeros(3), np.array([0.1, 0.1]),
                     np.ones(2), np.ones(4) * 1e-4, np.ones(2) * 1e-4, OSC_P, kn.make_cfg('rk4'),
                     *ws.arrays())
    assert flags == 0 and np.all(np.isfinite(x))


def test_unknown_platform_model_is_refused():
    import pytest
    with pytest.raises(ValueError, match='EKF4'):
        kn.platform_kernels('EKF4')


def test_platform_models_are_second_order_as_the_kernels_assume():
    """SECOND_ORDER = True in the generated modules: A's upper half must be [0 I]."""
    import importlib
    from tplatform_estimation.ekf.models import platform_p
    rng = np.random.default_rng(0)
    for model, n in (('EKF2', 4), ('EKF3', 6)):
        mod = importlib.import_module(kn.PLATFORM_KERNEL_MODULES[model])
        assert mod.SECOND_ORDER
        p = platform_p('paper_appendix.yaml', model)
        half = n // 2
        for _ in range(5):
            q = np.array([-0.012, -0.003, 0.5]) + rng.normal(0, [1e-3, 1e-4, 0.05])
            x6 = np.concatenate([q, rng.normal(0, 0.05, 3)])
            x = x6 if n == 6 else x6[[0, 2, 3, 5]]
            A = np.full((n, n), np.nan)
            mod.model_A(np.ascontiguousarray(x), np.array([4e6, 1e6]), np.zeros(3), p, A)
            np.testing.assert_array_equal(A[:half], np.hstack([np.zeros((half, half)),
                                                               np.eye(half)]))

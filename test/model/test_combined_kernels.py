"""The combined kernels full_fA / reduced_fA / full_hC / reduced_hC (one CSE over f and A,
h and C) give the same f, A, h, C as the separate kernels to rounding (relative 1e-12),
and their Jacobians match central finite differences (relative 1e-6 per column)."""
import numpy as np

from derivative_support import (XI_SCALE, X_SCALE, assert_columns_close, central_difference,
                                random_states)
from tplatform_core import model

REL = 1e-12


def assert_rounding_close(combined, separate, what):
    scale = np.abs(separate).max()
    assert scale > 0.0, f'{what}: all zero, the comparison would prove nothing'
    err = np.abs(combined - separate).max() / scale
    assert err <= REL, f'{what}: relative difference {err:.2e} > {REL:g}'
    # entries that are structurally zero stay exactly zero
    assert np.array_equal(combined == 0.0, separate == 0.0) or err == 0.0, what


def test_full_fA_equals_full_f_and_full_A(p):
    xs, us, ws = random_states(11)
    for x, u, w in zip(xs, us, ws):
        f_sep, A_sep = np.empty(6), np.empty((6, 6))
        model.full_f(x, u, w, p, f_sep)
        model.full_A(x, u, w, p, A_sep)
        f_comb, A_comb = np.full(6, np.nan), np.full((6, 6), np.nan)
        model.full_fA(x, u, w, p, f_comb, A_comb)
        assert_rounding_close(f_comb, f_sep, 'full_fA f')
        assert_rounding_close(A_comb, A_sep, 'full_fA A')
        assert_rounding_close(f_comb[3:], f_sep[3:], 'full_fA accelerations')


def test_reduced_fA_equals_reduced_f_and_reduced_A(p):
    xs, us, _ = random_states(12)
    for x, u in zip(xs, us):
        xi = x[[0, 2, 3, 5]].copy()
        f_sep, A_sep = np.empty(4), np.empty((4, 4))
        model.reduced_f(xi, u, p, f_sep)
        model.reduced_A(xi, u, p, A_sep)
        f_comb, A_comb = np.full(4, np.nan), np.full((4, 4), np.nan)
        model.reduced_fA(xi, u, p, f_comb, A_comb)
        assert_rounding_close(f_comb, f_sep, 'reduced_fA f')
        assert_rounding_close(f_comb[2:], f_sep[2:], 'reduced_fA accelerations')
        assert_rounding_close(A_comb, A_sep, 'reduced_fA A')


def test_hC_equals_h_and_C(p):
    xs, _, _ = random_states(13)
    for x in xs:
        h_sep, C_sep = np.empty(2), np.empty((2, 6))
        model.full_h(x, p, h_sep)
        model.full_C(x, p, C_sep)
        h_comb, C_comb = np.full(2, np.nan), np.full((2, 6), np.nan)
        model.full_hC(x, p, h_comb, C_comb)
        assert_rounding_close(h_comb, h_sep, 'full_hC h')
        assert_rounding_close(C_comb, C_sep, 'full_hC C')
        xi = x[[0, 2, 3, 5]].copy()
        h_sep, C_sep = np.empty(2), np.empty((2, 4))
        model.reduced_h(xi, p, h_sep)
        model.reduced_C(xi, p, C_sep)
        h_comb, C_comb = np.full(2, np.nan), np.full((2, 4), np.nan)
        model.reduced_hC(xi, p, h_comb, C_comb)
        assert_rounding_close(h_comb, h_sep, 'reduced_hC h')
        assert_rounding_close(C_comb, C_sep, 'reduced_hC C')


def test_combined_jacobians_against_finite_differences(p):
    xs, us, ws = random_states(14)
    for x, u, w in zip(xs, us, ws):
        f, A = np.empty(6), np.empty((6, 6))
        model.full_fA(x, u, w, p, f, A)
        scratch = np.empty((6, 6))
        assert_columns_close(A, central_difference(
            lambda z, o: model.full_fA(z, u, w, p, o, scratch), x, 6, X_SCALE))
        h, C = np.empty(2), np.empty((2, 6))
        model.full_hC(x, p, h, C)
        cs = np.empty((2, 6))
        assert_columns_close(C, central_difference(
            lambda z, o: model.full_hC(z, p, o, cs), x, 2, X_SCALE))
        xi = x[[0, 2, 3, 5]].copy()
        f, A = np.empty(4), np.empty((4, 4))
        model.reduced_fA(xi, u, p, f, A)
        scratch = np.empty((4, 4))
        assert_columns_close(A, central_difference(
            lambda z, o: model.reduced_fA(z, u, p, o, scratch), xi, 4, XI_SCALE))
        h, C = np.empty(2), np.empty((2, 4))
        model.reduced_hC(xi, p, h, C)
        cs = np.empty((2, 4))
        assert_columns_close(C, central_difference(
            lambda z, o: model.reduced_hC(z, p, o, cs), xi, 2, XI_SCALE))

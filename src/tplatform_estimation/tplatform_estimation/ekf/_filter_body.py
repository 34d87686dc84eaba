"""Body of the compiled continuous-discrete EKF (paper Section IV-B, eqs. (20)-(24)).

Not imported directly: :mod:`tplatform_estimation.ekf.kernels` executes this
text for a model given at run time (uncached), and ``generate_kernels`` writes
it, with the model binding in place of the section between the BINDING
markers, into the cached modules ``_compiled_ekf2.py`` / ``_compiled_ekf3.py``.
The model functions are ``model_f(x, u, w, p, out[n])``, ``model_A(x, u, w, p,
out[n, n])``, ``model_h(x, p, out[m])``, ``model_C(x, p, out[m, n])`` and the
combined ``model_fA(x, u, w, p, f_out[n], A_out[n, n])`` and ``model_hC(x, p,
h_out[m], C_out[m, n])`` that the filter calls (f and A are always needed at the
same point, so a combined kernel computes their shared subexpressions once).
"""
import math

import numpy as np
from numba import njit

from tplatform_estimation.ekf.constants import (
    _DP_A, _DP_C, _DP_E, AUX_GRID_K, AUX_GRID_T0, AUX_H45, AUX_NIS_COUNT, AUX_NIS_MEAN,
    AUX_NIS_POS, AUX_NIS_RUN, AUX_NIS_SUM, AUX_PROGRESS, CFG_ATOL_P, CFG_ATOL_X, CFG_CORRECT,
    CFG_COVARIANCE, CFG_MAX_SUB, CFG_METHOD, CFG_NIS_LEVEL, CFG_NIS_STEPS, CFG_RTOL,
    CFG_SUBSTEPS,
    FLAG_NO_MEASUREMENT, FLAG_NONFINITE, FLAG_NIS_ALARM, FLAG_P_NOT_PD,
    FLAG_PARTIAL_MEASUREMENT, FLAG_RK45_LIMIT, FLAG_S_NOT_PD, FLAGS_FATAL, INFO_FLAGS, INFO_NIS,
    INFO_NIS_MEAN, INFO_ROWS, INFO_SUBSTEPS, METHOD_FWE, METHOD_RK45, METHOD_ROSENBROCK,
    ROS2_GAMMA, ROSENBROCK_MAX_HALVINGS, RUN_BEFORE, RUN_DONE,
    RUN_FATAL, STATE_CAND_T, STATE_HAS_CAND, STATE_HAS_GOOD, STATE_ROWS, STATE_STATUS,
    STATE_T, STATE_T_PREV, STATUS_INITIALISED, STATUS_NO_VALID_INPUT, STATUS_OK,
    STATUS_PARTIAL_INPUT, STATUS_RECOVERED, STATUS_RK45_LIMIT)
from tplatform_estimation.ekf.linalg import (all_finite, all_finite_2d, cholesky_lower,
                                             cholesky_solve_inplace)

# BINDING-START: replaced by the model binding (n, m, CACHE, SECOND_ORDER,
# model_f/A/h/C, model_fA/hC)
CACHE = False
n = 1
m = 1
# True when x = [q; q_dot] and f = [q_dot; ...]: the upper half of A is [0 I]
SECOND_ORDER = False


def model_f(x, u, w, p, out):
    raise NotImplementedError('template: bind a model first')


model_A = model_h = model_C = model_fA = model_hC = model_f
# BINDING-END


# The helpers of one step are inlined into their callers (numba IR inlining,
# inline='always'): a call of a compiled function with a dozen array arguments costs
# more than the few hundred flops inside (EKF2-RK4 step about 20 % faster), and the
# results are bit-identical. rk45 stays a call (large; its cost is the model).
@njit(cache=CACHE, error_model='numpy', inline='always')
def set_u(ubuf, u0, u1, frac):
    for i in range(2):
        ubuf[i] = u0[i] + (u1[i] - u0[i]) * frac

@njit(cache=CACHE, error_model='numpy', inline='always')
def deriv(x, P, u, w, Sf, p, fx, Ab, kx, kP, st, cov):
    # (21a) f(x, u) and, if cov, (21b) A P + P A^T + S_f, with A = df/dx (22), into stage st.
    # Whole arrays and indices only: array views would cost reference counting.
    if not cov:
        model_f(x, u, w, p, fx)
        for i in range(n):
            kx[st, i] = fx[i]
        return
    model_fA(x, u, w, p, fx, Ab)
    for i in range(n):
        kx[st, i] = fx[i]
    if SECOND_ORDER:
        # x = [q; q_dot]: the upper half of A is [0 I], so (A P)[i] = P[half + i]
        half = n // 2
        for i in range(half):
            for j in range(n):
                kP[st, i, j] = P[half + i, j]
        for i in range(half, n):
            for j in range(n):
                s = 0.0
                for k in range(n):
                    s += Ab[i, k] * P[k, j]
                kP[st, i, j] = s
    else:
        for i in range(n):
            for j in range(n):
                s = 0.0
                for k in range(n):
                    s += Ab[i, k] * P[k, j]
                kP[st, i, j] = s
    # A P + (A P)^T + S_f, symmetric by construction
    for i in range(n):
        for j in range(i + 1, n):
            s = kP[st, i, j] + kP[st, j, i]
            kP[st, i, j] = s
            kP[st, j, i] = s
        kP[st, i, i] = 2.0 * kP[st, i, i] + Sf[i]


@njit(cache=CACHE, error_model='numpy', inline='always')
def invert_slot(kP, src, dst):
    # kP[dst] = kP[src]^-1 by Gauss-Jordan with partial pivoting; kP[src] is destroyed.
    # A singular matrix gives inf/NaN, which the step's finiteness check reports.
    for i in range(n):
        for j in range(n):
            kP[dst, i, j] = 1.0 if i == j else 0.0
    for c in range(n):
        piv = c
        best = abs(kP[src, c, c])
        for r in range(c + 1, n):
            if abs(kP[src, r, c]) > best:
                best = abs(kP[src, r, c])
                piv = r
        if piv != c:
            for j in range(n):
                t = kP[src, c, j]
                kP[src, c, j] = kP[src, piv, j]
                kP[src, piv, j] = t
                t = kP[dst, c, j]
                kP[dst, c, j] = kP[dst, piv, j]
                kP[dst, piv, j] = t
        d = 1.0 / kP[src, c, c]
        for j in range(n):
            kP[src, c, j] *= d
            kP[dst, c, j] *= d
        for r in range(n):
            if r == c:
                continue
            fct = kP[src, r, c]
            if fct != 0.0:
                for j in range(n):
                    kP[src, r, j] -= fct * kP[src, c, j]
                    kP[dst, r, j] -= fct * kP[dst, c, j]

@njit(cache=CACHE, error_model='numpy', inline='always')
def tri_index(i, j):
    # position of entry (i, j), i <= j, in the row-wise upper triangle of an n x n matrix
    return i * n - (i * (i - 1)) // 2 + (j - i)

@njit(cache=CACHE, error_model='numpy', inline='always')
def lyapunov_rhs(A, P, Sf, flat, dst):
    # flat[dst + r] = (A P + P A^T + S_f) (21b) at upper-triangle position r
    for i in range(n):
        for j in range(i, n):
            s = 0.0
            for q in range(n):
                s += A[i, q] * P[q, j] + P[i, q] * A[j, q]
            if i == j:
                s += Sf[i]
            flat[dst + tri_index(i, j)] = s

@njit(cache=CACHE, error_model='numpy', inline='always')
def lu_solve_flat(flat, lu, piv, rhs, N):
    # solve L U x = flat[rhs:rhs+N] in place, with the row-pivoted LU that
    # rosenbrock_step factors into flat[lu:], its pivots at flat[piv:]
    for r in range(N):
        k = int(flat[piv + r])
        if k != r:
            t = flat[rhs + r]
            flat[rhs + r] = flat[rhs + k]
            flat[rhs + k] = t
    for r in range(N):
        s = flat[rhs + r]
        for c in range(r):
            s -= flat[lu + r * N + c] * flat[rhs + c]
        flat[rhs + r] = s
    for r in range(N - 1, -1, -1):
        s = flat[rhs + r]
        for c in range(r + 1, N):
            s -= flat[lu + r * N + c] * flat[rhs + c]
        flat[rhs + r] = s / flat[lu + r * N + r]

# A call, not inlined (as rk45): inlined into rosenbrock_interval it would
# double the compile time of the kernels.
@njit(cache=CACHE, error_model='numpy')
def rosenbrock_step(x, P, tau, hh, hfull, u0, u1, w, Sf, p, kx, kP, xs, Ps, fx, Ab, ubuf,
                    cov):
    # ROS2 on (21a)-(21b), L-stable, so one step may span the beam's compression mode
    # (Section III-C) that bounds the explicit schemes' step. With y = (x, P) and
    # F = ((21a), (21b)):
    #   (I - g h W) k1 = F(y),  (I - g h W) k2 = F(y + h k1) - 2 k1,  y+ = y + h (3/2 k1 + 1/2 k2),
    # W = [A 0; 0 L], A = df/dx (22) at x, L(K) = A K + K A^T. W drops d(A P)/dx, which
    # a W-method may (order 2 for any W). L keeps the stiff modes of (21b) (rates
    # lambda_i + lambda_j of A) stable and a stationary P exact. kP slots 0-1: I - g h A
    # and its inverse; from slot 8 on, flat: the LU of I - g h L on P's upper triangle
    # (N = n(n+1)/2 unknowns), its pivots and P's two stages.
    g = ROS2_GAMMA
    set_u(ubuf, u0, u1, tau / hfull)
    model_fA(x, ubuf, w, p, fx, Ab)
    for i in range(n):
        kx[0, i] = fx[i]
        for j in range(n):
            kP[0, i, j] = (1.0 if i == j else 0.0) - g * hh * Ab[i, j]
    invert_slot(kP, 0, 1)
    for i in range(n):
        s = 0.0
        for k in range(n):
            s += kP[1, i, k] * kx[0, k]
        kx[1, i] = s
        xs[i] = x[i] + hh * s
    N = n * (n + 1) // 2
    flat = kP.reshape(kP.size)
    lu = 8 * n * n
    piv = lu + N * N
    k1 = piv + N
    k2 = k1 + N
    if cov:
        # I - g h L as an N x N matrix on the upper triangle (K symmetric), LU-factored
        for r in range(N * N):
            flat[lu + r] = 0.0
        for i in range(n):
            for j in range(i, n):
                row = lu + tri_index(i, j) * N
                flat[row + tri_index(i, j)] += 1.0
                for q in range(n):
                    c = tri_index(q, j) if q <= j else tri_index(j, q)
                    flat[row + c] -= g * hh * Ab[i, q]
                    c = tri_index(q, i) if q <= i else tri_index(i, q)
                    flat[row + c] -= g * hh * Ab[j, q]
        for c in range(N):
            best = abs(flat[lu + c * N + c])
            k = c
            for r in range(c + 1, N):
                if abs(flat[lu + r * N + c]) > best:
                    best = abs(flat[lu + r * N + c])
                    k = r
            flat[piv + c] = k
            if k != c:
                for j in range(N):
                    t = flat[lu + c * N + j]
                    flat[lu + c * N + j] = flat[lu + k * N + j]
                    flat[lu + k * N + j] = t
            d = flat[lu + c * N + c]
            for r in range(c + 1, N):
                fct = flat[lu + r * N + c] / d
                flat[lu + r * N + c] = fct
                if fct != 0.0:
                    for j in range(c + 1, N):
                        flat[lu + r * N + j] -= fct * flat[lu + c * N + j]
        lyapunov_rhs(Ab, P, Sf, flat, k1)
        lu_solve_flat(flat, lu, piv, k1, N)
        for i in range(n):
            for j in range(i, n):
                v = P[i, j] + hh * flat[k1 + tri_index(i, j)]
                Ps[i, j] = v
                Ps[j, i] = v
    set_u(ubuf, u0, u1, (tau + hh) / hfull)
    model_fA(xs, ubuf, w, p, fx, Ab)
    for i in range(n):
        kx[2, i] = fx[i] - 2.0 * kx[1, i]
    for i in range(n):
        s = 0.0
        for k in range(n):
            s += kP[1, i, k] * kx[2, k]
        x[i] += hh * (1.5 * kx[1, i] + 0.5 * s)
    if not cov:
        return
    lyapunov_rhs(Ab, Ps, Sf, flat, k2)
    for r in range(N):
        flat[k2 + r] -= 2.0 * flat[k1 + r]
    lu_solve_flat(flat, lu, piv, k2, N)
    for i in range(n):
        for j in range(i, n):
            r = tri_index(i, j)
            v = P[i, j] + hh * (1.5 * flat[k1 + r] + 0.5 * flat[k2 + r])
            P[i, j] = v
            P[j, i] = v

@njit(cache=CACHE, error_model='numpy', inline='always')
def fixed_step(x, P, tau, hh, hfull, method, u0, u1, w, Sf, p, kx, kP, xs, Ps, fx, Ab,
               ubuf, cov):
    # FWE or RK4 (the Rosenbrock method: rosenbrock_interval)
    set_u(ubuf, u0, u1, tau / hfull)
    deriv(x, P, ubuf, w, Sf, p, fx, Ab, kx, kP, 0, cov)
    if method == METHOD_FWE:
        for i in range(n):
            x[i] += hh * kx[0, i]
            if cov:
                for j in range(n):
                    P[i, j] += hh * kP[0, i, j]
        return
    half = 0.5 * hh
    for i in range(n):
        xs[i] = x[i] + half * kx[0, i]
        if cov:
            for j in range(n):
                Ps[i, j] = P[i, j] + half * kP[0, i, j]
    set_u(ubuf, u0, u1, (tau + half) / hfull)
    deriv(xs, Ps, ubuf, w, Sf, p, fx, Ab, kx, kP, 1, cov)
    for i in range(n):
        xs[i] = x[i] + half * kx[1, i]
        if cov:
            for j in range(n):
                Ps[i, j] = P[i, j] + half * kP[1, i, j]
    deriv(xs, Ps, ubuf, w, Sf, p, fx, Ab, kx, kP, 2, cov)
    for i in range(n):
        xs[i] = x[i] + hh * kx[2, i]
        if cov:
            for j in range(n):
                Ps[i, j] = P[i, j] + hh * kP[2, i, j]
    set_u(ubuf, u0, u1, (tau + hh) / hfull)
    deriv(xs, Ps, ubuf, w, Sf, p, fx, Ab, kx, kP, 3, cov)
    sixth = hh / 6.0
    for i in range(n):
        x[i] += sixth * (kx[0, i] + 2.0 * kx[1, i] + 2.0 * kx[2, i] + kx[3, i])
        if cov:
            for j in range(n):
                P[i, j] += sixth * (kP[0, i, j] + 2.0 * kP[1, i, j] + 2.0 * kP[2, i, j]
                                    + kP[3, i, j])

@njit(cache=CACHE, error_model='numpy')
def rosenbrock_interval(x, P, hfull, nsub, u0, u1, w, Sf, p, kx, kP, xs, Ps, fx, Ab, ubuf,
                        cov):
    # nsub Rosenbrock steps over hfull; returns (0, steps taken). The W-method's P step
    # keeps P symmetric but not always positive definite: across a violent transient (a
    # filter started far from the plant, velocities of tens of rad/s) one step of P may
    # leave the cone. The interval is then redone from its start with twice the steps,
    # up to ROSENBROCK_MAX_HALVINGS times, as RK45 subdivides; an interval that passes at
    # once is the plain fixed-step method. x, P at the start are kept in kx[7], kP[7];
    # kP[6] holds the trial Cholesky factor.
    for i in range(n):
        kx[7, i] = x[i]
        for j in range(n):
            kP[7, i, j] = P[i, j]
    steps = nsub
    for attempt in range(ROSENBROCK_MAX_HALVINGS + 1):
        hh = hfull / steps
        for s in range(steps):
            rosenbrock_step(x, P, s * hh, hh, hfull, u0, u1, w, Sf, p, kx, kP, xs, Ps, fx, Ab,
                            ubuf, cov)
        ok = all_finite(x)
        if ok and cov:
            ok = all_finite_2d(P) and cholesky_lower(P, n, kP[6])
        if ok or attempt == ROSENBROCK_MAX_HALVINGS:
            break
        for i in range(n):
            x[i] = kx[7, i]
            for j in range(n):
                P[i, j] = kP[7, i, j]
        steps *= 2
    return 0, steps


@njit(cache=CACHE, error_model='numpy')
def rk45(x, P, hfull, u0, u1, w, Sf, p, cfg, kx, kP, xs, Ps, fx, Ab, ubuf, aux, cov):
    """Adaptive Dormand-Prince over [0, hfull]; returns (flags, attempts). Without cov the
    error control is on x alone (P is neither integrated nor part of the norm)."""
    rtol = cfg[CFG_RTOL]
    atol_x = cfg[CFG_ATOL_X]
    atol_p = cfg[CFG_ATOL_P]
    max_sub = max(1, int(cfg[CFG_MAX_SUB]))
    hs = aux[AUX_H45]
    if not (hs > 0.0) or hs > hfull:
        hs = hfull
    tau = 0.0
    attempts = 0
    flags = 0
    have_k0 = False
    end = hfull * (1.0 - 1e-12)
    while tau < end:
        forced = attempts >= max_sub - 1
        if forced:
            hs = hfull - tau
            flags |= FLAG_RK45_LIMIT
        h_try = min(hs, hfull - tau)
        if not have_k0:
            set_u(ubuf, u0, u1, tau / hfull)
            deriv(x, P, ubuf, w, Sf, p, fx, Ab, kx, kP, 0, cov)
            have_k0 = True
        for s in range(1, 7):
            for i in range(n):
                acc = 0.0
                for j in range(s):
                    acc += _DP_A[s, j] * kx[j, i]
                xs[i] = x[i] + h_try * acc
                if not cov:
                    continue
                # P and every stage of (21b) are symmetric: the upper triangle, mirrored
                for q in range(i, n):
                    acc = 0.0
                    for j in range(s):
                        acc += _DP_A[s, j] * kP[j, i, q]
                    Ps[i, q] = P[i, q] + h_try * acc
                    Ps[q, i] = Ps[i, q]
            set_u(ubuf, u0, u1, (tau + _DP_C[s] * h_try) / hfull)
            deriv(xs, Ps, ubuf, w, Sf, p, fx, Ab, kx, kP, s, cov)
        # xs, Ps now hold the 5th-order solution (last stage point, FSAL)
        err2 = 0.0
        for i in range(n):
            e = 0.0
            for j in range(7):
                e += _DP_E[j] * kx[j, i]
            sc = atol_x + rtol * max(abs(x[i]), abs(xs[i]))
            err2 += (h_try * e / sc) ** 2
            if not cov:
                continue
            # every entry of P in the norm: the off-diagonal ones twice
            for q in range(i, n):
                e = 0.0
                for j in range(7):
                    e += _DP_E[j] * kP[j, i, q]
                sc = atol_p + rtol * max(abs(P[i, q]), abs(Ps[i, q]))
                e2 = (h_try * e / sc) ** 2
                err2 += e2 if q == i else 2.0 * e2
        err = math.sqrt(err2 / (n + n * n)) if cov else math.sqrt(err2 / n)
        attempts += 1
        if err <= 1.0 or forced:
            for i in range(n):
                x[i] = xs[i]
                kx[0, i] = kx[6, i]
                if cov:
                    for q in range(n):
                        P[i, q] = Ps[i, q]
                        kP[0, i, q] = kP[6, i, q]
            tau += h_try
            if forced:
                break
            fac = 5.0 if err == 0.0 else min(5.0, max(0.2, 0.9 * err ** -0.2))
            hs = h_try * fac
            aux[AUX_H45] = hs
        else:
            if math.isfinite(err):
                fac = max(0.2, 0.9 * err ** -0.2)
            else:
                fac = 0.2
            hs = h_try * fac
    return flags, attempts

@njit(cache=CACHE, error_model='numpy', inline='always')
def predict(x, P, hfull, u0, u1, w, Sf, p, cfg, kx, kP, xs, Ps, fx, Ab, ubuf, aux):
    """Integrate (21a)-(21b) over one interval hfull [s]; returns (flags, substeps).
    With cfg[CFG_COVARIANCE] off, (21a) alone: P is left as it is."""
    method = int(cfg[CFG_METHOD])
    cov = cfg[CFG_COVARIANCE] > 0.5
    if method == METHOD_RK45:
        return rk45(x, P, hfull, u0, u1, w, Sf, p, cfg, kx, kP, xs, Ps, fx, Ab, ubuf, aux, cov)
    nsub = max(1, int(cfg[CFG_SUBSTEPS]))
    if method == METHOD_ROSENBROCK:
        return rosenbrock_interval(x, P, hfull, nsub, u0, u1, w, Sf, p, kx, kP, xs, Ps, fx,
                                   Ab, ubuf, cov)
    hh = hfull / nsub
    for s in range(nsub):
        fixed_step(x, P, s * hh, hh, hfull, method, u0, u1, w, Sf, p, kx, kP, xs, Ps, fx, Ab,
                   ubuf, cov)
    return 0, nsub

@njit(cache=CACHE, error_model='numpy', inline='always')
def update(x, P, z, zmask, Sh, p, Cbuf, hbuf, Kbuf, PCt, T, TCt, S, L, nu, sol, shv, innov):
    """Update (23) with the valid rows of z, Joseph form (23c); returns (flags, nis, rows)."""
    model_hC(x, p, hbuf, Cbuf)
    rows = 0
    for r in range(m):
        innov[r] = np.nan
        if zmask[r] > 0.5 and math.isfinite(z[r]):
            # compact the valid rows to the top: row r -> row `rows` (rows <= r)
            innov[r] = z[r] - hbuf[r]
            nu[rows] = innov[r]
            shv[rows] = Sh[r]
            for j in range(n):
                Cbuf[rows, j] = Cbuf[r, j]
            rows += 1
    if rows == 0:
        return FLAG_NO_MEASUREMENT, np.nan, 0
    flags = FLAG_PARTIAL_MEASUREMENT if rows < m else 0
    # PCt: n x rows, in the first columns
    for i in range(n):
        for r in range(rows):
            s = 0.0
            for k in range(n):
                s += P[i, k] * Cbuf[r, k]
            PCt[i, r] = s
    # S = C P C^T + S_h: the lower triangle (all that the solves read), mirrored
    for a in range(rows):
        for b in range(a + 1):
            s = 0.0
            for k in range(n):
                s += Cbuf[a, k] * PCt[k, b]
            S[a, b] = s
            S[b, a] = s
        S[a, a] += shv[a]
    if rows == 1:
        # one valid row: S is a positive scalar
        s00 = S[0, 0]
        if not (s00 > 0.0) or not math.isfinite(s00):
            return flags | FLAG_S_NOT_PD, np.nan, rows
        for i in range(n):
            Kbuf[i, 0] = PCt[i, 0] / s00          # (23a)
        nis = nu[0] * nu[0] / s00
    elif rows == 2:
        # two rows (the platform's l_DE): closed-form 2x2 solve. S is positive definite
        # exactly when S_00 > 0 and det S > 0 (the conditions of its Cholesky factor).
        s00, s10, s11 = S[0, 0], S[1, 0], S[1, 1]
        det = s00 * s11 - s10 * s10
        if not (s00 > 0.0) or not (det > 0.0) or not math.isfinite(det):
            return flags | FLAG_S_NOT_PD, np.nan, rows
        i00, i10, i11 = s11 / det, -s10 / det, s00 / det
        for i in range(n):                        # K = P C^T S^-1 (23a)
            a0, a1 = PCt[i, 0], PCt[i, 1]
            Kbuf[i, 0] = a0 * i00 + a1 * i10
            Kbuf[i, 1] = a0 * i10 + a1 * i11
        n0, n1 = nu[0], nu[1]
        nis = n0 * (i00 * n0 + i10 * n1) + n1 * (i10 * n0 + i11 * n1)
    else:
        if not cholesky_lower(S, rows, L):
            return flags | FLAG_S_NOT_PD, np.nan, rows
        # K^T = S^-1 (C P) column by column of (C P) = PCt^T  (23a), no inverse
        for i in range(n):
            for r in range(rows):
                sol[r] = PCt[i, r]
            cholesky_solve_inplace(L, rows, sol)
            for r in range(rows):
                Kbuf[i, r] = sol[r]
        # NIS = nu^T S^-1 nu
        for r in range(rows):
            sol[r] = nu[r]
        cholesky_solve_inplace(L, rows, sol)
        nis = 0.0
        for r in range(rows):
            nis += nu[r] * sol[r]
    # (23b)
    for i in range(n):
        s = 0.0
        for r in range(rows):
            s += Kbuf[i, r] * nu[r]
        x[i] += s
    # (23c) Joseph form (I - K C) P (I - K C)^T + K S_h K^T, multiplied out through the
    # rows-wide factors (n^2 rows products instead of two n^3 matrix products):
    # T = (I - K C) P = P - K (P C^T)^T  (P symmetric), then
    # T (I - K C)^T = T - (T C^T) K^T, with T C^T in the first columns of TCt.
    for i in range(n):
        for j in range(n):
            s = P[i, j]
            for r in range(rows):
                s -= Kbuf[i, r] * PCt[j, r]
            T[i, j] = s
    for i in range(n):
        for r in range(rows):
            s = 0.0
            for k in range(n):
                s += T[i, k] * Cbuf[r, k]
            TCt[i, r] = s
    for i in range(n):
        for j in range(i, n):
            s = T[i, j]
            for r in range(rows):
                s += Kbuf[j, r] * (Kbuf[i, r] * shv[r] - TCt[i, r])
            P[i, j] = s
            P[j, i] = s
    return flags, nis, rows

@njit(cache=CACHE, error_model='numpy', inline='always')
def monitor(nis, rows, cfg, ring, aux):
    """Windowed mean of NIS/dof; returns FLAG_NIS_ALARM when sustained above the level."""
    wlen = ring.shape[0]
    val = min(nis / rows, 1e6)
    pos = int(aux[AUX_NIS_POS])
    count = int(aux[AUX_NIS_COUNT])
    if count >= wlen:
        aux[AUX_NIS_SUM] -= ring[pos]
    ring[pos] = val
    aux[AUX_NIS_SUM] += val
    pos += 1
    if pos >= wlen:
        pos = 0
        total = 0.0  # exact re-sum once per window against drift
        for k in range(wlen):
            total += ring[k]
        aux[AUX_NIS_SUM] = total
    count = min(count + 1, wlen)
    aux[AUX_NIS_POS] = pos
    aux[AUX_NIS_COUNT] = count
    mean = aux[AUX_NIS_SUM] / count
    aux[AUX_NIS_MEAN] = mean
    level = cfg[CFG_NIS_LEVEL]
    if level > 0.0 and count >= wlen and mean > level:
        aux[AUX_NIS_RUN] += 1.0
    else:
        aux[AUX_NIS_RUN] = 0.0
    if level > 0.0 and aux[AUX_NIS_RUN] >= max(1.0, cfg[CFG_NIS_STEPS]):
        return FLAG_NIS_ALARM
    return 0

@njit(cache=CACHE, error_model='numpy', inline='always')
def step_inline(x, P, hfull, u0, u1, w, z, zmask, Sf, Sh, p, cfg, ws, ring, aux, info, innov):
    """:func:`step` with the scratch arrays kx..shv in one tuple ``ws`` (their order in step), inlined
    into the loops of :func:`run` and :func:`advance`. Numba passes each array argument
    of a real call as a struct and reference-counts it (about 25 ns an array here): the
    35 arrays of ``step`` cost more than its update. The tuple keeps the call under
    CPython's 30 positional arguments, above which it compiles to f(*args), which numba
    cannot inline."""
    kx, kP, xs, Ps, fx, Ab, ubuf, Cbuf, hbuf, Kbuf, PCt, T, TCt, Lp, S, LS, nu, sol, shv = ws
    flags, nsub = predict(x, P, hfull, u0, u1, w, Sf, p, cfg, kx, kP, xs, Ps, fx, Ab, ubuf, aux)
    info[INFO_SUBSTEPS] = nsub
    info[INFO_NIS] = np.nan
    info[INFO_ROWS] = 0
    # keep P symmetric: products and stage sums leave round-off asymmetry
    if cfg[CFG_COVARIANCE] > 0.5:
        for i in range(n):
            for j in range(i + 1, n):
                s = 0.5 * (P[i, j] + P[j, i])
                P[i, j] = s
                P[j, i] = s
    if not (all_finite(x) and all_finite_2d(P)):
        flags |= FLAG_NONFINITE
        info[INFO_FLAGS] = flags
        info[INFO_NIS_MEAN] = aux[AUX_NIS_MEAN]
        return flags
    if cfg[CFG_CORRECT] > 0.5:
        uflags, nis, rows = update(x, P, z, zmask, Sh, p, Cbuf, hbuf, Kbuf, PCt, T, TCt, S, LS,
                                   nu, sol, shv, innov)
        flags |= uflags
        info[INFO_NIS] = nis
        info[INFO_ROWS] = rows
        if rows > 0 and (uflags & FLAG_S_NOT_PD) == 0:
            flags |= monitor(nis, rows, cfg, ring, aux)
    else:
        flags |= FLAG_NO_MEASUREMENT
    if not (all_finite(x) and all_finite_2d(P)):
        flags |= FLAG_NONFINITE
    elif not cholesky_lower(P, n, Lp):
        flags |= FLAG_P_NOT_PD
    info[INFO_FLAGS] = flags
    info[INFO_NIS_MEAN] = aux[AUX_NIS_MEAN]
    return flags

@njit(cache=CACHE, error_model='numpy')
def step(x, P, hfull, u0, u1, w, z, zmask, Sf, Sh, p, cfg,
         kx, kP, xs, Ps, fx, Ab, ubuf, Cbuf, hbuf, Kbuf, PCt, T, TCt, Lp, S, LS, nu, sol, shv,
         ring, aux, info, innov):
    """One filter step: predict over hfull [s] with u from u0 to u1, update with z [m].

    Returns the FLAG_* mask (also in info[INFO_FLAGS])."""
    return step_inline(x, P, hfull, u0, u1, w, z, zmask, Sf, Sh, p, cfg,
                       (kx, kP, xs, Ps, fx, Ab, ubuf, Cbuf, hbuf, Kbuf, PCt, T, TCt, Lp, S, LS,
                        nu, sol, shv), ring, aux, info, innov)

@njit(cache=CACHE, error_model='numpy')
def run(x, P, hfull, U, Z, M, w, Sf, Sh, p, cfg, start, stop_mask,
        kx, kP, xs, Ps, fx, Ab, ubuf, Cbuf, hbuf, Kbuf, PCt, T, TCt, Lp, S, LS, nu, sol, shv,
        ring, aux, info, innov, X_out, P_out, info_out, innov_out):
    """Offline loop over an update grid with constant step hfull [s].

    Row k of U [V^2], Z [m], M (1 valid / 0 invalid) belongs to grid time t_0 + k hfull.
    Steps k = start..N-1 (predict from row k-1 to row k, update with Z[k]); writes
    X_out[k], info_out[k], innov_out[k] and, if P_out has N rows, P_out[k].
    Stops after the first step whose flags intersect stop_mask and returns its
    index; returns N when the grid is done.
    """
    N = U.shape[0]
    keep_p = P_out.shape[0] == N
    # row copies (allocated once per call): row views would cost reference counting
    u0 = np.empty(2)
    u1 = np.empty(2)
    zk = np.empty(m)
    mk = np.empty(m)
    ws = (kx, kP, xs, Ps, fx, Ab, ubuf, Cbuf, hbuf, Kbuf, PCt, T, TCt, Lp, S, LS, nu, sol, shv)
    for k in range(start, N):
        for i in range(2):
            u0[i] = U[k - 1, i]
            u1[i] = U[k, i]
        for r in range(m):
            zk[r] = Z[k, r]
            mk[r] = M[k, r]
        flags = step_inline(x, P, hfull, u0, u1, w, zk, mk, Sf, Sh, p, cfg, ws, ring, aux,
                            info, innov)
        for i in range(n):
            X_out[k, i] = x[i]
        if keep_p:
            for i in range(n):
                for j in range(n):
                    P_out[k, i, j] = P[i, j]
        for i in range(info.shape[0]):
            info_out[k, i] = info[i]
        for r in range(m):
            innov_out[k, r] = innov[r]
        aux[AUX_PROGRESS] = k
        if (flags & stop_mask) != 0:
            return k
    return N

@njit(cache=CACHE, error_model='numpy', inline='always')
def advance_inline(x, P, hgrid, t_prev, t_new, meas, w, Sf, Sh, p, cfg, stop_mask, ws, ring,
                   aux, info, innov):
    """:func:`advance` with the measurements (u_prev, z_prev, m_prev, u_new, z_new, m_new,
    u_last, zi, mi, ui) in one tuple ``meas`` and the scratch arrays kx..shv in ``ws``,
    inlined into :func:`advance` and :func:`run_measurements`."""
    u_prev, z_prev, m_prev, u_new, z_new, m_new, u_last, zi, mi, ui = meas
    span = t_new - t_prev
    tol = 1e-6 * hgrid  # stamps carry ~ns rounding
    steps = 0
    flags_all = 0
    t_last = np.nan
    t0 = aux[AUX_GRID_T0]
    while True:
        k = aux[AUX_GRID_K]
        tg = t0 + k * hgrid
        if tg > t_new + tol:
            break
        frac = 1.0 if span <= 0.0 else (tg - t_prev) / span
        frac = min(1.0, max(0.0, frac))
        for r in range(m):
            zi[r] = z_prev[r] + (z_new[r] - z_prev[r]) * frac
            # valid where the interpolation only uses valid ends
            ok_new = m_new[r] > 0.5 or frac < 1e-9
            ok_prev = m_prev[r] > 0.5 or frac > 1.0 - 1e-9
            mi[r] = 1.0 if (ok_new and ok_prev) else 0.0
        for i in range(2):
            ui[i] = u_prev[i] + (u_new[i] - u_prev[i]) * frac
        flags = step_inline(x, P, hgrid, u_last, ui, w, zi, mi, Sf, Sh, p, cfg, ws, ring, aux,
                            info, innov)
        for i in range(2):
            u_last[i] = ui[i]
        aux[AUX_GRID_K] = k + 1.0
        steps += 1
        flags_all |= flags
        t_last = tg
        if (flags & stop_mask) != 0:
            break
    return steps, flags_all, t_last

@njit(cache=CACHE, error_model='numpy')
def advance(x, P, hgrid, t_prev, u_prev, z_prev, m_prev, t_new, u_new, z_new, m_new,
            u_last, w, Sf, Sh, p, cfg, stop_mask,
            kx, kP, xs, Ps, fx, Ab, ubuf, Cbuf, hbuf, Kbuf, PCt, T, TCt, Lp, S, LS, nu, sol,
            shv, ring, aux, info, innov, zi, mi, ui):
    """Online: take every update-grid step with grid time in (t_prev, t_new] [s].

    z and u at a grid time are interpolated linearly between the previous
    measurement (t_prev, z_prev, u_prev) and the new one; a row is valid when
    every end it is interpolated from is valid. ``u_last`` holds u at the last
    grid time and is updated. Returns (steps taken, OR of their flags, grid time of the last
    step); stops early after a step whose flags intersect stop_mask.
    """
    ws = (kx, kP, xs, Ps, fx, Ab, ubuf, Cbuf, hbuf, Kbuf, PCt, T, TCt, Lp, S, LS, nu, sol, shv)
    meas = (u_prev, z_prev, m_prev, u_new, z_new, m_new, u_last, zi, mi, ui)
    return advance_inline(x, P, hgrid, t_prev, t_new, meas, w, Sf, Sh, p, cfg, stop_mask, ws,
                          ring, aux, info, innov)

@njit(cache=CACHE, error_model='numpy')
def run_measurements(x, P, hgrid, T, Z, U, V, start, limits, w, Sf, Sh, p, cfg,
                     kx, kP, xs, Ps, fx, Ab, ubuf, Cbuf, hbuf, Kbuf, PCt, T_, TCt, Lp, S, LS, nu,
                     sol, shv, ring, aux, info, innov,
                     u_prev, z_prev, m_prev, u_new, z_new, m_new, u_last, zi, mi, ui,
                     cand_x, cand_P, good_x, good_P, state,
                     t_out, X_out, P_out, nis_out, status_out):
    """Online path over a whole recorded measurement stream, one call: for each measurement k
    = start..K-1 (T [s] (K,), Z = l_DE [m] (K, m), U = v_DE^2 [V^2] (K, 2), V 1 valid / 0
    invalid (K, m)) what ``PoseEstimator.step`` does on its usual path (input check,
    :func:`advance`, commit, last-good tracking, status), and for every step that the pose
    node publishes, row r of t_out (estimate time [s]), X_out (x), P_out (P), nis_out
    (windowed NIS/dof) and status_out (STATUS_* code).

    limits: [z_low, z_high [m], staleness_timeout [s], last_good_interval [s]]. state
    (STATE_SIZE,): the estimator's scalars (layout STATE_*), read and written back.
    Returns (k, RUN_* code, steps, flags, t_last): RUN_DONE with k = K; RUN_BEFORE: the
    measurement k needs the Python step (bad input u, time not after the previous one,
    input gap), nothing of it was done; RUN_FATAL: measurement k advanced the filter into a
    fatal state (steps, flags, t_last as :func:`advance` returned them, the measurement
    committed); the recovery is Python's.
    """
    ws = (kx, kP, xs, Ps, fx, Ab, ubuf, Cbuf, hbuf, Kbuf, PCt, T_, TCt, Lp, S, LS, nu, sol, shv)
    meas = (u_prev, z_prev, m_prev, u_new, z_new, m_new, u_last, zi, mi, ui)
    z_low = limits[0]
    z_high = limits[1]
    staleness = limits[2]
    interval = limits[3]
    t_prev = state[STATE_T_PREV]
    t_est = state[STATE_T]
    status = int(state[STATE_STATUS])
    row = int(state[STATE_ROWS])
    K = T.shape[0]
    code = RUN_DONE
    k_stop = K
    steps = 0
    flags = 0
    t_last = np.nan
    for k in range(start, K):
        t = T[k]
        u0 = U[k, 0]
        u1 = U[k, 1]
        dt = t - t_prev
        if not (math.isfinite(u0) and u0 >= 0.0 and math.isfinite(u1) and u1 >= 0.0) \
                or not dt > 0.0 or dt > staleness:
            code = RUN_BEFORE
            k_stop = k
            break
        for r in range(m):
            zr = Z[k, r]
            ok = V[k, r] > 0.5 and (z_low < zr < z_high)
            z_new[r] = zr if math.isfinite(zr) else 0.0
            m_new[r] = 1.0 if ok else 0.0
        u_new[0] = u0
        u_new[1] = u1
        steps, flags, t_last = advance_inline(x, P, hgrid, t_prev, t, meas, w, Sf, Sh, p, cfg,
                                              FLAGS_FATAL, ws, ring, aux, info, innov)
        # commit the measurement: it becomes the previous one
        t_prev = t
        for r in range(m):
            z_prev[r] = z_new[r]
            m_prev[r] = m_new[r]
        for i in range(2):
            u_prev[i] = u_new[i]
        if steps == 0:
            # decimated: published only right after an initialisation or a recovery
            if status != STATUS_INITIALISED and status != STATUS_RECOVERED:
                continue
        else:
            t_est = t_last
            if (flags & FLAGS_FATAL) != 0:
                code = RUN_FATAL
                k_stop = k
                break
            # the last good state (ekf.recovery.LastGoodTracker.observe)
            if not aux[AUX_NIS_RUN] > 0.0 and t_last - state[STATE_CAND_T] >= interval:
                if state[STATE_HAS_CAND] > 0.5:
                    for i in range(n):
                        good_x[i] = cand_x[i]
                        for j in range(n):
                            good_P[i, j] = cand_P[i, j]
                    state[STATE_HAS_GOOD] = 1.0
                for i in range(n):
                    cand_x[i] = x[i]
                    for j in range(n):
                        cand_P[i, j] = P[i, j]
                state[STATE_CAND_T] = t_last
                state[STATE_HAS_CAND] = 1.0
            if flags & FLAG_NO_MEASUREMENT:
                status = STATUS_NO_VALID_INPUT
            elif flags & FLAG_PARTIAL_MEASUREMENT:
                status = STATUS_PARTIAL_INPUT
            elif flags & FLAG_RK45_LIMIT:
                status = STATUS_RK45_LIMIT
            else:
                status = STATUS_OK
        t_out[row] = t_est
        for i in range(n):
            X_out[row, i] = x[i]
            for j in range(n):
                P_out[row, i, j] = P[i, j]
        nis_out[row] = aux[AUX_NIS_MEAN]
        status_out[row] = status
        row += 1
    state[STATE_T_PREV] = t_prev
    state[STATE_T] = t_est
    state[STATE_STATUS] = status
    state[STATE_ROWS] = row
    return k_stop, code, steps, flags, t_last

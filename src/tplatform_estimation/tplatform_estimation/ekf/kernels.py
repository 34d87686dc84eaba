"""Compiled continuous-discrete EKF, paper Section IV-B, eqs. (20)-(24).

The algorithm is in ``_filter_body.py``; for the model kernels

``f(x, u, w, p, out[n])``, ``A(x, u, w, p, out[n, n])``, ``h(x, p, out[m])``,
``C(x, p, out[m, n])``

it provides njit functions in which the model calls are resolved at compile
time, so one filter step is one call into machine code:

* ``step``: prediction (21a)-(21b) over one interval by forward Euler, RK4 or
  adaptive Dormand-Prince RK45, then the update (23) in Joseph form, then the
  NIS monitor;
* ``run``: the whole offline trajectory loop (one call for a whole run);
* ``advance``: the online loop for one new measurement: every update-grid time
  up to the measurement time, with ``z`` and ``u`` interpolated linearly between
  the previous and the new measurement (update rate above the measurement rate)
  or decimated (below it).
* ``run_measurements``: ``advance`` over a whole recorded measurement stream with the
  rest of the online step around it (input check, commit, last-good tracking, status,
  published rows), in one call; it hands back to Python where the online step needs it
  (first measurement, bad input, gap, recovery)

:func:`platform_kernels` returns the numba-cached kernels of EKF2 / EKF3 from
the generated modules ``_compiled_ekf2`` / ``_compiled_ekf3`` (written by
``python -m tplatform_estimation.ekf.generate_kernels``);
:func:`build_filter_kernels` compiles the same body for any other model
(stand-ins in tests; not cached, since numba cannot cache closures over
run-time dispatchers).

Every array is preallocated by the caller (:class:`FilterWorkspace`); nothing
allocates per step. Units are those of the model (SI); time in seconds.
"""
from __future__ import annotations

import functools
import hashlib
import importlib
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, NamedTuple

import numpy as np
from numba.core.config import CACHE_DIR

from tplatform_core import model as platform_model

from tplatform_estimation.ekf.constants import *  # noqa: F401,F403 (re-exported names)
from tplatform_estimation.ekf.constants import (AUX_H45, AUX_NIS_COUNT, AUX_NIS_MEAN,
                                                AUX_NIS_POS, AUX_NIS_RUN, AUX_NIS_SUM,
                                                AUX_SIZE, CFG_ATOL_P, CFG_ATOL_X, CFG_CORRECT,
                                                CFG_COVARIANCE,
                                                CFG_MAX_SUB, CFG_METHOD, CFG_NIS_LEVEL,
                                                CFG_NIS_STEPS, CFG_RTOL, CFG_SIZE,
                                                CFG_SUBSTEPS, INFO_SIZE, METHOD_CODES)

BODY_FILE = Path(__file__).with_name('_filter_body.py')
BINDING_START = '# BINDING-START'
BINDING_END = '# BINDING-END'


class FilterKernels(NamedTuple):
    """The compiled functions of one model (see the module docstring)."""

    n: int
    m: int
    step: Callable
    run: Callable
    advance: Callable
    predict: Callable
    update: Callable
    run_measurements: Callable


def stage_slots(n: int) -> int:
    """First dimension of FilterWorkspace.kP: 8 stage matrices, then the Rosenbrock
    integrator's flat scratch (an N x N LU, its N pivots and two N-vectors, N = n(n+1)/2)."""
    N = n * (n + 1) // 2
    return 8 + -(-(N * N + 3 * N) // (n * n))


@dataclass
class FilterWorkspace:
    """Preallocated scratch arrays of one filter instance (shapes fixed by n, m, NIS window).

    Separate whole arrays rather than slices of a few big ones: the compiled code
    passes them without creating array views (each view costs reference counting).
    """

    kx: np.ndarray      # (8, n): integrator stages of x
    kP: np.ndarray      # (stage_slots(n), n, n): integrator stages of P
    xs: np.ndarray      # (n,): stage state x
    Ps: np.ndarray      # (n, n): stage state P
    fx: np.ndarray      # (n,): model f output
    Ab: np.ndarray      # (n, n): model A output
    ubuf: np.ndarray    # (2,): interpolated input u
    Cbuf: np.ndarray    # (m, n): output Jacobian, compacted to the valid rows
    hbuf: np.ndarray    # (m,): predicted output
    Kbuf: np.ndarray    # (n, m): Kalman gain
    PCt: np.ndarray     # (n, n): P C^T in the first columns
    T: np.ndarray       # (n, n): (I - K C) P
    TCt: np.ndarray     # (n, n): T C^T in the first columns (Joseph form)
    Lp: np.ndarray      # (n, n): Cholesky factor of P (positive-definiteness check)
    S: np.ndarray       # (m, m): innovation covariance
    LS: np.ndarray      # (m, m): its Cholesky factor
    nu: np.ndarray      # (m,): innovation of the valid rows
    sol: np.ndarray     # (m,): solves
    shv: np.ndarray     # (m,): S_h of the valid rows
    ring: np.ndarray    # (W,): NIS/dof history
    aux: np.ndarray     # (AUX_SIZE,): persistent scalars
    info: np.ndarray    # (INFO_SIZE,): last step report
    innov: np.ndarray   # (m,): last innovation z - h(x^-) (valid rows; NaN for masked ones)

    @classmethod
    def allocate(cls, n: int, m: int, nis_window: int) -> 'FilterWorkspace':
        return cls(kx=np.zeros((8, n)), kP=np.zeros((stage_slots(n), n, n)), xs=np.zeros(n),
                   Ps=np.zeros((n, n)), fx=np.zeros(n), Ab=np.zeros((n, n)), ubuf=np.zeros(2),
                   Cbuf=np.zeros((m, n)), hbuf=np.zeros(m), Kbuf=np.zeros((n, m)),
                   PCt=np.zeros((n, n)), T=np.zeros((n, n)), TCt=np.zeros((n, n)),
                   Lp=np.zeros((n, n)), S=np.zeros((m, m)), LS=np.zeros((m, m)),
                   nu=np.zeros(m), sol=np.zeros(m), shv=np.zeros(m),
                   ring=np.zeros(max(1, int(nis_window))), aux=np.zeros(AUX_SIZE),
                   info=np.zeros(INFO_SIZE), innov=np.full(m, np.nan))

    def arrays(self) -> tuple:
        """The workspace in the argument order of step / run / advance."""
        return (self.kx, self.kP, self.xs, self.Ps, self.fx, self.Ab, self.ubuf, self.Cbuf,
                self.hbuf, self.Kbuf, self.PCt, self.T, self.TCt, self.Lp, self.S, self.LS,
                self.nu, self.sol, self.shv, self.ring, self.aux, self.info, self.innov)

    def predict_arrays(self) -> tuple:
        """The workspace in the argument order of predict (after cfg)."""
        return (self.kx, self.kP, self.xs, self.Ps, self.fx, self.Ab, self.ubuf, self.aux)

    def reset_monitor(self) -> None:
        """Forget the NIS history and the RK45 step proposal (after a re-initialisation)."""
        self.ring[:] = 0.0
        for k in (AUX_NIS_SUM, AUX_NIS_POS, AUX_NIS_COUNT, AUX_NIS_RUN, AUX_H45, AUX_NIS_MEAN):
            self.aux[k] = 0.0


def body_source(binding: str) -> str:
    """The filter body with its binding section replaced by ``binding`` (Python text)."""
    text = BODY_FILE.read_text()
    start = text.index(BINDING_START)
    end = text.index(BINDING_END) + len(BINDING_END)
    return text[:start] + binding.rstrip('\n') + text[end:]


def _collect(namespace: dict, n: int, m: int) -> FilterKernels:
    return FilterKernels(n=n, m=m, step=namespace['step'], run=namespace['run'],
                         advance=namespace['advance'], predict=namespace['predict'],
                         update=namespace['update'],
                         run_measurements=namespace['run_measurements'])


# The body calls model_fA / model_hC; for a model given as four separate kernels they
# are the pairs of calls.
_PAIRED_BINDING = '''

@njit(cache=CACHE, error_model='numpy')
def model_fA(x, u, w, p, f_out, A_out):
    model_f(x, u, w, p, f_out)
    model_A(x, u, w, p, A_out)


@njit(cache=CACHE, error_model='numpy')
def model_hC(x, p, h_out, C_out):
    model_h(x, p, h_out)
    model_C(x, p, C_out)
'''


def build_filter_kernels(f: Callable, A: Callable, h: Callable, C: Callable,
                         n: int, m: int, *, second_order: bool = False) -> FilterKernels:
    """Compile the EKF body for the njit model kernels ``f, A, h, C`` (n states, m outputs).

    ``second_order``: the state is [q; q_dot] with f = [q_dot; ...], so the upper
    half of A is [0 I] and (21b) is evaluated with half the products. Requires
    m <= n. Compiled at first call in each process (not cached on disk); the same
    arguments in one process give the same kernels, compiled once.
    """
    return _build_filter_kernels(f, A, h, C, int(n), int(m), bool(second_order))


@functools.cache
def _build_filter_kernels(f: Callable, A: Callable, h: Callable, C: Callable,
                          n: int, m: int, second_order: bool) -> FilterKernels:
    if not 1 <= m <= n:
        raise ValueError(f'need 1 <= m <= n (got n={n}, m={m})')
    if second_order and n % 2:
        raise ValueError(f'second_order needs an even number of states (got n={n})')
    namespace = {'__name__': f'tplatform_estimation.ekf._dynamic_{id(f):x}',
                 'CACHE': False, 'n': n, 'm': m, 'SECOND_ORDER': second_order,
                 'model_f': f, 'model_A': A, 'model_h': h, 'model_C': C}
    binding = '# model bound at run time by build_filter_kernels\n' + _PAIRED_BINDING
    code = compile(body_source(binding), f'<ekf kernels for {getattr(f, "__name__", f)}>',
                   'exec')
    exec(code, namespace)  # noqa: S102 - our own file, the model functions injected
    return _collect(namespace, n, m)


#: Generated, numba-cached kernel modules of the platform models.
PLATFORM_KERNEL_MODULES = {'EKF2': 'tplatform_estimation.ekf._compiled_ekf2',
                           'EKF3': 'tplatform_estimation.ekf._compiled_ekf3'}


def platform_kernels(model: str) -> FilterKernels:
    """Cached compiled kernels of 'EKF2' (reduced model (17)) or 'EKF3' (full model (12))."""
    if model not in PLATFORM_KERNEL_MODULES:
        raise ValueError(f"model {model!r} unknown (known: {', '.join(PLATFORM_KERNEL_MODULES)})")
    name = PLATFORM_KERNEL_MODULES[model]
    if name not in sys.modules:
        _drop_stale_cache(name)
    mod = importlib.import_module(name)
    return _collect(vars(mod), mod.n, mod.m)


def model_sources() -> list[Path]:
    """The Python sources of the platform model package (tplatform_core.model), whose kernels
    are compiled into the filter modules."""
    return sorted(Path(platform_model.__file__).resolve().parent.glob('*.py'))


def _drop_stale_cache(module_name: str) -> None:
    """Delete numba's cache of a generated kernel module when the model source changed.

    Numba keys a cached function by its own file only, while the model kernels
    are compiled into it; a changed model would otherwise be served stale. The
    stamp is a hash of the model package's Python sources.
    """
    digest = hashlib.sha256()
    for src in model_sources():
        digest.update(src.name.encode())
        digest.update(src.read_bytes())
    stamp_text = digest.hexdigest()
    stem = module_name.rsplit('.', 1)[-1]
    folders = [Path(__file__).resolve().parent / '__pycache__']
    if CACHE_DIR:
        folders += [Path(CACHE_DIR)]
    for folder in folders:
        stamp = folder / f'{stem}.model-stamp'
        try:
            if stamp.exists() and stamp.read_text() == stamp_text:
                continue
            files = list(folder.rglob(f'{stem}.*.nbi')) + list(folder.rglob(f'{stem}.*.nbc'))
            for cached in files:
                cached.unlink(missing_ok=True)
            folder.mkdir(parents=True, exist_ok=True)
            stamp.write_text(stamp_text)
        except OSError:  # read-only install: numba then caches elsewhere or not at all
            continue


def make_cfg(method: str, *, substeps: int = 1, rtol: float = 1e-6, atol_x: float = 1e-9,
             atol_P: float = 1e-12, max_substeps: int = 64, nis_level: float = 0.0,
             nis_steps: int = 1, correct: bool = True, covariance: bool = True) -> np.ndarray:
    """The float64 cfg vector of the compiled functions (layout CFG_*). ``covariance=False``
    integrates the state alone (the open-loop model); the update needs the covariance."""
    if method not in METHOD_CODES:
        raise ValueError(f"integrator {method!r} unknown (known: {', '.join(METHOD_CODES)})")
    if correct and not covariance:
        raise ValueError('the measurement update needs the covariance (covariance=True)')
    cfg = np.zeros(CFG_SIZE)
    cfg[CFG_METHOD] = METHOD_CODES[method]
    cfg[CFG_SUBSTEPS] = max(1, int(substeps))
    cfg[CFG_RTOL] = rtol
    cfg[CFG_ATOL_X] = atol_x
    cfg[CFG_ATOL_P] = atol_P
    cfg[CFG_MAX_SUB] = max(1, int(max_substeps))
    cfg[CFG_NIS_LEVEL] = nis_level
    cfg[CFG_NIS_STEPS] = max(1, int(nis_steps))
    cfg[CFG_CORRECT] = 1.0 if correct else 0.0
    cfg[CFG_COVARIANCE] = 1.0 if covariance else 0.0
    return cfg

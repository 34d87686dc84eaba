"""Codes and vector layouts shared by the compiled EKF and its Python callers.

Step flags are a bit mask reported per filter step; ``cfg``, ``aux`` and
``info`` are float64 vectors whose entries are named here (see
:mod:`tplatform_estimation.ekf.kernels`).
"""
from __future__ import annotations

import numpy as np

# -- step flags (bit mask, reported per step) ---------------------------------------------
FLAG_RK45_LIMIT = 1          # RK45 hit its substep bound; the remainder was taken in one step
FLAG_NONFINITE = 2           # state or covariance not finite after the step
FLAG_P_NOT_PD = 4            # covariance lost positive definiteness
FLAG_S_NOT_PD = 8            # innovation covariance not PD: update skipped
FLAG_NO_MEASUREMENT = 16     # no valid output row: prediction only
FLAG_PARTIAL_MEASUREMENT = 32  # only some output rows were valid and used
FLAG_NIS_ALARM = 64          # windowed NIS above the alarm level for the alarm duration
#: Flags after which the filter state must not be trusted (recovery needed).
FLAGS_FATAL = FLAG_NONFINITE | FLAG_P_NOT_PD | FLAG_NIS_ALARM

# -- integrator codes (cfg[CFG_METHOD]) ---------------------------------------------------
METHOD_FWE = 0
METHOD_RK4 = 1
METHOD_RK45 = 2
METHOD_ROSENBROCK = 3
METHOD_CODES = {'fwe': METHOD_FWE, 'rk4': METHOD_RK4, 'rk45': METHOD_RK45,
                'rosenbrock': METHOD_ROSENBROCK}
#: Halvings of the Rosenbrock step that an interval may take to keep P positive
#: definite and x, P finite (at most 2**6 = 64 steps of the configured ones)
ROSENBROCK_MAX_HALVINGS = 6

# -- cfg vector layout (float64) ----------------------------------------------------------
CFG_METHOD = 0        # METHOD_* code
CFG_SUBSTEPS = 1      # fixed substeps per interval (fwe, rk4, rosenbrock) [-]
CFG_RTOL = 2          # RK45 relative tolerance [-]
CFG_ATOL_X = 3        # RK45 absolute tolerance on x [SI]
CFG_ATOL_P = 4        # RK45 absolute tolerance on P entries [SI^2]
CFG_MAX_SUB = 5       # RK45 maximum attempted substeps per interval [-]
CFG_NIS_LEVEL = 6     # alarm level of the windowed mean of NIS/dof [-] (<= 0: off)
CFG_NIS_STEPS = 7     # consecutive steps above the level that raise the alarm [-]
CFG_CORRECT = 8       # 1: apply the update (EKF), 0: prediction only (open-loop model)
CFG_COVARIANCE = 9    # 1: integrate (21b) with (21a), 0: (21a) alone (open-loop model)
CFG_SIZE = 10

# -- aux vector layout (filter-internal scalars that persist between steps) --------------
AUX_NIS_SUM = 0       # running sum of the NIS ring
AUX_NIS_POS = 1       # next ring index
AUX_NIS_COUNT = 2     # filled ring entries
AUX_NIS_RUN = 3       # consecutive steps with windowed mean above the level
AUX_H45 = 4           # last proposed RK45 substep [s] (0: none yet)
AUX_NIS_MEAN = 5      # windowed mean of NIS/dof [-]
AUX_GRID_K = 6        # online: index of the next update-grid time
AUX_GRID_T0 = 7       # online: anchor time of the update grid [s]
AUX_PROGRESS = 8      # offline: last grid index completed by run (to resume after an exception)
AUX_SIZE = 9

# -- info vector layout (per-step report) -------------------------------------------------
INFO_FLAGS = 0        # FLAG_* bit mask
INFO_NIS = 1          # NIS nu^T S^-1 nu of the update (NaN without update) [-]
INFO_SUBSTEPS = 2     # integrator substeps taken (RK45: accepted + rejected attempts)
INFO_ROWS = 3         # output rows used in the update
INFO_NIS_MEAN = 4     # windowed mean of NIS/dof after this step [-]
INFO_SIZE = 5

# Dormand-Prince 5(4) tableau (Dormand & Prince 1980), FSAL.
_DP_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
_DP_A = np.array([
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [1 / 5, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3 / 40, 9 / 40, 0.0, 0.0, 0.0, 0.0],
    [44 / 45, -56 / 15, 32 / 9, 0.0, 0.0, 0.0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0.0, 0.0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0.0],
    [35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
])
# 5th-order minus embedded 4th-order weights: the local error estimate.
_DP_E = np.array([71 / 57600, 0.0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40])

# ROS2 (Verwer, Spee, Blom & Hundsdorfer 1999, SIAM J. Sci. Comput. 20(4)): gamma of the
# L-stable two-stage Rosenbrock-W method, second order for any W matrix.
ROS2_GAMMA = 1.0 + 1.0 / np.sqrt(2.0)

# -- whole-run online loop (run_measurements): return codes, state vector, status codes ----
RUN_DONE = 0          # every measurement handled
RUN_BEFORE = 1        # the measurement needs the Python step; nothing of it was done
RUN_FATAL = 2         # the measurement advanced into a fatal state; recovery is Python's
STATE_T_PREV = 0      # time of the previous measurement [s]
STATE_T = 1           # time of the current estimate [s]
STATE_STATUS = 2      # STATUS_* code of the last step
STATE_ROWS = 3        # published rows written so far
STATE_HAS_CAND = 4    # last-good tracker: 1 when a candidate is held
STATE_HAS_GOOD = 5    # last-good tracker: 1 when a last good state is held
STATE_CAND_T = 6      # last-good tracker: time of the candidate [s]
STATE_SIZE = 7
#: EstimatorStatus values in the order of their STATUS_* codes.
STATUS_VALUES = ('waiting', 'initialised', 'ok', 'partial_input', 'no_valid_input',
                 'invalid_input', 'rk45_limit', 'bad_timestamp', 'recovered')
STATUS_INITIALISED = 1
STATUS_OK = 2
STATUS_PARTIAL_INPUT = 3
STATUS_NO_VALID_INPUT = 4
STATUS_RK45_LIMIT = 6
STATUS_RECOVERED = 8

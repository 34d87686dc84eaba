"""Helpers of the reliability tests (importable as ``reliability_support``): pose error against
the simulated camera, parameter service calls from this (separate) process, diagnostics lookup,
and bad values generated from a node's ParamTable."""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from tplatform_core.params import ParamSpec, ParamTable

#: The simulator plays config/platform/plant_default.yaml; the EKF is given the same plant
#: (config/estimation/pose_estimator.yaml names paper_appendix.yaml, which the simulated robot
#: does not play: that mismatch is the calibration issue's to close, not a fault under test).
EKF_PARAMS = {'pose_estimator': {'platform_file': 'plant_default.yaml'}}

#: A pose is "correct" when |alpha - alpha_camera| and |q_x - q_x_camera| stay below these for
#: REACQUIRE_HOLD_S (the undisturbed live run on this plant has alpha RMS ~1.4 deg, q_x ~1.2 mm).
ALPHA_TOL_RAD = math.radians(4.0)
QX_TOL_M = 4.0e-3
REACQUIRE_HOLD_S = 0.5
#: Stated bound: the EKF re-acquires within this time after its input returns [s].
REACQUIRE_BOUND_S = 10.0

DIAG_OK, DIAG_WARN, DIAG_ERROR, DIAG_STALE = 0, 1, 2, 3


@dataclass
class PoseCheck:
    """Pose error of /tplatform/state against /tplatform/ground_truth at the camera's stamps."""

    t_ns: np.ndarray         # camera stamps that have an estimate around them
    alpha_err: np.ndarray    # [rad]
    qx_err: np.ndarray       # [m]

    def reacquired_at(self, after_ns: int) -> int | None:
        """First camera stamp >= after_ns from which the error stays within tolerance for
        REACQUIRE_HOLD_S (None: never)."""
        ok = (np.abs(self.alpha_err) < ALPHA_TOL_RAD) & (np.abs(self.qx_err) < QX_TOL_M)
        hold_ns = int(REACQUIRE_HOLD_S * 1e9)
        idx = np.flatnonzero(self.t_ns >= after_ns)
        for i in idx:
            j = np.searchsorted(self.t_ns, self.t_ns[i] + hold_ns)
            if j >= self.t_ns.size:
                return None
            if ok[i:j + 1].all():
                return int(self.t_ns[i])
        return None

    def rms_deg_mm(self, t0_ns: int, t1_ns: int) -> tuple[float, float]:
        sel = (self.t_ns >= t0_ns) & (self.t_ns <= t1_ns)
        if not sel.any():
            return math.nan, math.nan
        return (math.degrees(float(np.sqrt(np.mean(self.alpha_err[sel] ** 2)))),
                1e3 * float(np.sqrt(np.mean(self.qx_err[sel] ** 2))))


def pose_check(state: list, ground_truth: list, max_gap_ns: int = 20_000_000) -> PoseCheck:
    """Interpolate valid estimates (state rows: recv, stamp, q_x, q_y, alpha, valid) to camera
    stamps (rows: stamp, q_x, q_y, alpha); frames farther than max_gap_ns from an estimate
    on either side are left out."""
    st = np.array([(s[1], s[2], s[4]) for s in state if s[5]], dtype=np.float64).reshape(-1, 3)
    gt = np.array(ground_truth, dtype=np.float64).reshape(-1, 4)
    if st.shape[0] < 2 or gt.shape[0] == 0:
        return PoseCheck(np.zeros(0, dtype=np.int64), np.zeros(0), np.zeros(0))
    st = st[np.argsort(st[:, 0], kind='stable')]
    gt = gt[np.argsort(gt[:, 0], kind='stable')]
    k = np.searchsorted(st[:, 0], gt[:, 0])
    inside = (k > 0) & (k < st.shape[0])
    kk = np.clip(k, 1, st.shape[0] - 1)
    near = inside & (gt[:, 0] - st[kk - 1, 0] <= max_gap_ns) & (st[kk, 0] - gt[:, 0] <= max_gap_ns)
    gt = gt[near]
    qx = np.interp(gt[:, 0], st[:, 0], st[:, 1])
    al = np.interp(gt[:, 0], st[:, 0], st[:, 2])
    return PoseCheck(gt[:, 0].astype(np.int64), al - gt[:, 3], qx - gt[:, 1])


def statuses(diags: list, name_part: str, since_ns: int = 0) -> list:
    """Diagnostics rows (recv, name, level, message, values) of statuses whose name has name_part."""
    return [d for d in diags if name_part in d[1] and d[0] >= since_ns]


# --------------------------------------------------------------------------- parameters

def param_client(node, target: str):
    from rcl_interfaces.srv import GetParameters, SetParameters
    set_cli = node.create_client(SetParameters, f'/{target}/set_parameters')
    get_cli = node.create_client(GetParameters, f'/{target}/get_parameters')
    return set_cli, get_cli


def _wait(future, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while not future.done() and time.monotonic() < deadline:
        time.sleep(0.01)
    if not future.done():
        raise TimeoutError('service call timed out')


def set_parameter(set_cli, name: str, value, timeout: float = 10.0):
    """One parameter through the node's set_parameters service; returns SetParametersResult."""
    from rcl_interfaces.srv import SetParameters
    req = SetParameters.Request(parameters=[parameter_msg(name, value)])
    fut = set_cli.call_async(req)
    _wait(fut, timeout)
    return fut.result().results[0]


def get_parameters(get_cli, names: list[str], timeout: float = 10.0) -> dict:
    from rcl_interfaces.srv import GetParameters
    from rclpy.parameter import parameter_value_to_python
    fut = get_cli.call_async(GetParameters.Request(names=names))
    _wait(fut, timeout)
    return {n: _plain(parameter_value_to_python(v)) for n, v in zip(names, fut.result().values)}


def parameter_msg(name: str, value):
    """rcl_interfaces/Parameter for a Python value (lists of floats/strings as arrays)."""
    from rclpy.parameter import Parameter
    if isinstance(value, (list, tuple)):
        if value and all(isinstance(v, str) for v in value):
            return Parameter(name, Parameter.Type.STRING_ARRAY, list(value)).to_parameter_msg()
        if value and all(isinstance(v, bool) for v in value):
            return Parameter(name, Parameter.Type.BOOL_ARRAY, list(value)).to_parameter_msg()
        return Parameter(name, Parameter.Type.DOUBLE_ARRAY, [float(v) for v in value]).to_parameter_msg()
    return Parameter(name, value=value).to_parameter_msg()


def _plain(value):
    if hasattr(value, 'tolist'):
        value = value.tolist()
    if isinstance(value, list):
        return tuple(value)
    return value


def bad_values(spec: ParamSpec) -> list:
    """Values that spec.validate refuses: out of range each side, wrong type, wrong length,
    not an allowed choice, non-finite."""
    kind = spec.kind
    out: list = []
    if kind is bool:
        return ['yes', 1.5]
    if kind is str:
        out.append(3.0)
        if spec.choices:
            out.append('no_such_choice')
        return out
    if kind is tuple:
        if spec.item is str:
            return [[1.0, 2.0]]
        n = spec.length or 1
        if spec.high is not None:
            out.append([float(spec.high) * 10.0 + 1.0] * n)
        if spec.low is not None:
            out.append([float(spec.low) - abs(float(spec.low)) - 1.0] * n)
        if spec.length is not None:
            ok = float(spec.default[0])
            out.append([ok] * (spec.length + 1))
        out.append(['a'] * n)
        return out
    # int / float
    if spec.high is not None:
        out.append(float(spec.high) * 10.0 + 1.0 if kind is float else int(spec.high) * 10 + 1)
    if spec.low is not None:
        out.append(float(spec.low) - abs(float(spec.low)) - 1.0 if kind is float
                   else int(spec.low) - abs(int(spec.low)) - 1)
    if kind is float:
        out.append(math.nan)
    else:
        out.append(2.5)
    out.append('text')
    return out


def table_bad_cases(table: ParamTable) -> list[tuple[str, object]]:
    return [(spec.name, v) for spec in table.specs for v in bad_values(spec)]

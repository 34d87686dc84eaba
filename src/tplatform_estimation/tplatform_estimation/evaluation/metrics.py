"""Error metrics of pose estimates against the camera, as in the paper's Table I."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PoseErrors:
    """RMS errors over the compared samples: q_x and q_y in mm, alpha in deg (Table I's units)."""

    q_x_mm: float
    q_y_mm: float
    alpha_deg: float
    samples: int

    def as_dict(self) -> dict[str, float]:
        return {'q_x_mm': self.q_x_mm, 'q_y_mm': self.q_y_mm, 'alpha_deg': self.alpha_deg,
                'samples': self.samples}


def align_to(t_ref: np.ndarray, t: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Linearly interpolate ``values`` (rows at times ``t`` [s]) to ``t_ref`` [s]; NaN outside ``t``."""
    t = np.asarray(t, float)
    values = np.asarray(values, float)
    out = np.full((len(t_ref), values.shape[1]), np.nan)
    if len(t) < 2:
        return out
    inside = (t_ref >= t[0]) & (t_ref <= t[-1])
    for j in range(values.shape[1]):
        out[inside, j] = np.interp(t_ref[inside], t, values[:, j])
    return out


def pose_rms_errors(t_truth: np.ndarray, q_truth: np.ndarray, t_est: np.ndarray, q_est: np.ndarray,
                    *, skip_s: float = 0.0) -> PoseErrors:
    """RMS of (estimate - truth) at the truth times [s], q rows [m, m, rad].

    The estimate is interpolated to the camera stamps; truth samples outside
    the estimate's time span, or in the first ``skip_s`` seconds of it, are left out.
    """
    t_truth = np.asarray(t_truth, float)
    est = align_to(t_truth, t_est, q_est)
    keep = np.all(np.isfinite(est), axis=1)
    if len(t_est):
        keep &= t_truth >= np.asarray(t_est, float)[0] + skip_s
    err = est[keep] - np.asarray(q_truth, float)[keep]
    if not len(err):
        return PoseErrors(float('nan'), float('nan'), float('nan'), 0)
    rms = np.sqrt(np.mean(err ** 2, axis=0))
    return PoseErrors(rms[0] * 1e3, rms[1] * 1e3, float(np.degrees(rms[2])), int(keep.sum()))

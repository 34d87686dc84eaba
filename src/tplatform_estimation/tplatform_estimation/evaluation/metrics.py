"""Error metrics of pose estimates against the camera, as in the paper's Table I."""
from __future__ import annotations

import math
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


# -- consistency of the published covariance ------------------------------------------------
#: Two-sided probability of |e| <= 2 sigma for a Gaussian error [-] (the coverage a
#: consistent covariance gives per DoF).
GAUSS_2SIGMA = 0.9544997361036416


@dataclass(frozen=True)
class CameraNoise:
    """Standard deviations of the camera's pose measurement, an evaluation setting.

    Coverage and NEES compare the estimate with the camera, so the predicted variance of
    (estimate - camera) is the published one plus the camera's own (independent white
    noise per frame): without it an estimate that is better than the camera would look
    inconsistent. Defaults: the simulated camera of ``config/hw_sim/amplifier_sim.yaml``
    (``camera_position_noise``, ``camera_angle_noise``) that recorded ``bags/``.
    """

    position: float = 2.0e-5   # q_x and q_y [m]
    angle: float = 0.0015      # alpha [rad]

    @property
    def variance(self) -> np.ndarray:
        """(3,) variances of the camera's q_x, q_y, alpha [m^2, m^2, rad^2]."""
        return np.array([self.position ** 2, self.position ** 2, self.angle ** 2])

    def as_dict(self) -> dict[str, float]:
        return {'position_m': self.position, 'angle_rad': self.angle}


@dataclass(frozen=True)
class PoseConsistency:
    """How well the published covariance predicts the errors against the camera.

    ``coverage_*``: fraction of compared frames with |e_i| <= 2 sigma_i per DoF (a
    consistent Gaussian covariance gives :data:`GAUSS_2SIGMA`, 95.4 %); ``nees_mean``: mean
    over the frames of e^T (C + C_cam)^-1 e over (q_x, q_y, alpha) (consistent: 3, the chi-square
    mean for 3 DoF); ``normalised_variance``: per DoF, the mean of e_i^2 / (C_ii + C_cam,ii)
    (consistent: 1); ``not_positive_definite``: frames at which C + C_cam could not be
    factorised (their NEES counts as inf).
    """

    coverage_q_x: float
    coverage_q_y: float
    coverage_alpha: float
    nees_mean: float
    nees_median: float
    samples: int
    not_positive_definite: int = 0
    normalised_variance: tuple[float, float, float] = (math.nan, math.nan, math.nan)

    def as_dict(self) -> dict[str, float]:
        return {'coverage_q_x': self.coverage_q_x, 'coverage_q_y': self.coverage_q_y,
                'coverage_alpha': self.coverage_alpha, 'nees_mean': self.nees_mean,
                'nees_median': self.nees_median,
                'normalised_variance': list(self.normalised_variance),
                'consistency_samples': self.samples,
                'covariance_not_pd': self.not_positive_definite}


def coverage_2sigma(err: np.ndarray, var: np.ndarray) -> np.ndarray:
    """Per column, the fraction of rows with |err| <= 2 sqrt(var) [-]; err and var (N, d)
    in matching units (e.g. m and m^2). NaN for no rows."""
    err = np.asarray(err, float)
    var = np.asarray(var, float)
    if not err.shape[0]:
        return np.full(err.shape[1], np.nan)
    with np.errstate(invalid='ignore'):
        return np.mean(np.abs(err) <= 2.0 * np.sqrt(var), axis=0)


def nees(err: np.ndarray, cov: np.ndarray) -> tuple[np.ndarray, int]:
    """(e^T C^-1 e per row (N,) [-], rows whose C is not positive definite): err (N, d), cov
    (N, d, d) in matching units. A row that cannot be Cholesky-factorised gets inf."""
    err = np.asarray(err, float)
    cov = np.asarray(cov, float)
    if not err.shape[0]:
        return np.zeros(0), 0
    try:   # all rows at once; row by row only when some row fails
        L = np.linalg.cholesky(cov)
        y = np.linalg.solve(L, err[..., None])[..., 0]
        return np.einsum('ki,ki->k', y, y), 0
    except np.linalg.LinAlgError:
        pass
    out = np.empty(err.shape[0])
    bad = 0
    for k in range(err.shape[0]):
        try:
            L = np.linalg.cholesky(cov[k])
        except np.linalg.LinAlgError:
            out[k] = np.inf
            bad += 1
            continue
        y = np.linalg.solve(L, err[k])
        out[k] = float(y @ y)
    return out, bad


def pose_consistency(t_truth: np.ndarray, q_truth: np.ndarray, t_est: np.ndarray,
                     q_est: np.ndarray, cov_est: np.ndarray, *,
                     valid: np.ndarray | None = None,
                     camera_noise: CameraNoise | None = CameraNoise(),
                     skip_s: float = 0.0) -> PoseConsistency:
    """2-sigma coverage per DoF and mean NEES of estimates against the camera.

    t_truth [s] (F,), q_truth (F, 3) [m, m, rad]; t_est [s] (K,), q_est (K, 3), cov_est
    (K, 3, 3) [m^2, m rad, rad^2] the published covariance of q; ``valid`` (K,) keeps only
    the estimates the node publishes as a pose. The estimate and its covariance are
    interpolated linearly to the camera stamps (a convex combination of covariances is
    one); frames outside the estimates' span or in its first ``skip_s`` seconds are left
    out. ``camera_noise`` (None: none) is added to the predicted variance of
    (estimate - camera), see :class:`CameraNoise`.
    """
    t_est = np.asarray(t_est, float)
    q_est = np.asarray(q_est, float)
    cov_est = np.asarray(cov_est, float).reshape(-1, 3, 3)
    if valid is not None:
        keep_est = np.asarray(valid, bool)
        t_est, q_est, cov_est = t_est[keep_est], q_est[keep_est], cov_est[keep_est]
    t_truth = np.asarray(t_truth, float)
    q = align_to(t_truth, t_est, q_est)
    C = align_to(t_truth, t_est, cov_est.reshape(-1, 9)).reshape(-1, 3, 3)
    keep = np.all(np.isfinite(q), axis=1) & np.all(np.isfinite(C.reshape(-1, 9)), axis=1)
    if len(t_est):
        keep &= t_truth >= t_est[0] + skip_s
    err = q[keep] - np.asarray(q_truth, float)[keep]
    C = C[keep]
    if camera_noise is not None:
        C = C + np.diag(camera_noise.variance)
    if not err.shape[0]:
        nan = float('nan')
        return PoseConsistency(nan, nan, nan, nan, nan, 0, 0)
    var = np.einsum('kii->ki', C)
    cover = coverage_2sigma(err, var)
    values, bad = nees(err, C)
    with np.errstate(divide='ignore', invalid='ignore'):
        nv = np.mean(err * err / var, axis=0)
    return PoseConsistency(float(cover[0]), float(cover[1]), float(cover[2]),
                           float(np.mean(values)), float(np.median(values)),
                           int(err.shape[0]), bad, tuple(float(v) for v in nv))

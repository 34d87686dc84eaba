"""PNG figures like the paper's Figs. 5, 6 and 7, from :class:`~.run.BagEvaluation` (Agg backend).

* Fig. 5: calibration run: (a) drive voltages, RLS capacitances, actuator lengths
  (camera); (b) camera pose against the open-loop model (12); (c) lengths from the
  actuator-level self-sensing (25) against the camera.
* Fig. 6: the purely kinematic inversion on the calibration run, started from the
  truth (a) and from the previous estimate (b), against the camera.
* Fig. 7: per evaluation scenario: drive voltages; camera against the open-loop
  model; camera against EKF3 and EKF2 (q_x, q_y, alpha).

No rclpy.
"""
from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from tplatform_estimation.evaluation.run import MODEL_LABEL, BagEvaluation

COLORS = {'EKF3': 'tab:red', 'EKF2': 'tab:blue', MODEL_LABEL: 'tab:green',
          'truth': 'black'}
DOF_LABELS = (('q_x [mm]', 1e3), ('q_y [mm]', 1e3), ('alpha [deg]', np.degrees(1.0)))


def _plt():
    import matplotlib  # noqa: PLC0415
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt  # noqa: PLC0415
    return plt


def _thin(t: np.ndarray, *ys: np.ndarray, points: int = 4000):
    """Every k-th sample so that a line has at most ``points`` points (file size, speed)."""
    k = max(1, int(np.ceil(len(t) / points)))
    return (t[::k], *[y[::k] for y in ys])


def _t_rel(ev: BagEvaluation, t: np.ndarray) -> np.ndarray:
    return np.asarray(t) - ev.recording.t0


def figure5(ev: BagEvaluation, path: Path) -> Path:
    plt = _plt()
    rec, act = ev.recording, ev.actuator
    fig, ax = plt.subplots(3, 3, figsize=(14, 8.5), sharex=True)
    ta = _t_rel(ev, act.t)
    tc = _t_rel(ev, rec.t_camera)
    for j, ls in ((0, '-'), (1, '--')):
        ax[0, 0].plot(*_thin(ta, act.drive_voltage[:, j] / 1e3), ls, label=f'v_DE{j + 1}')
        ax[1, 0].plot(*_thin(ta, act.capacitance[:, j] * 1e9), ls, label=f'C_DE{j + 1}')
        ax[2, 0].plot(*_thin(tc, rec.truth_length[:, j] * 1e3), ls, label=f'l_DE{j + 1} camera')
    ax[0, 0].set_ylabel('drive voltage [kV]')
    ax[1, 0].set_ylabel('capacitance [nF]')
    ax[2, 0].set_ylabel('length [mm]')
    ax[0, 0].set_title('(a) inputs, capacitances, lengths')
    for i, (label, scale) in enumerate(DOF_LABELS):
        ax[i, 1].plot(*_thin(tc, rec.q_camera[:, i] * scale), 'k--', label='camera')
        if ev.open_loop_t.size:
            ax[i, 1].plot(*_thin(_t_rel(ev, ev.open_loop_t), ev.open_loop_q[:, i] * scale),
                          color=COLORS[MODEL_LABEL], label='model (12)')
        ax[i, 1].set_ylabel(label)
    ax[0, 1].set_title('(b) configuration: camera vs open-loop model')
    for j in range(2):
        ax[j, 2].plot(*_thin(tc, rec.truth_length[:, j] * 1e3), 'k--', label='camera')
        ax[j, 2].plot(*_thin(ta, act.length[:, j] * 1e3), color='tab:orange',
                      label=f'self-sensing (25), RMS {ev.length_rms[j] * 1e6:.0f} um')
        ax[j, 2].set_ylabel(f'l_DE{j + 1} [mm]')
    ax[0, 2].set_title('(c) actuator-level self-sensing')
    ax[2, 2].axis('off')
    for a in ax.ravel():
        if a.has_data():
            a.legend(fontsize=7, loc='best')
            a.grid(alpha=0.3)
    for a in ax[-1]:
        a.set_xlabel('t [s]')
    ax[1, 2].set_xlabel('t [s]')
    fig.suptitle(f'Fig. 5 (simulated): identification run "{rec.title}" ({rec.path.name})')
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def figure6(ev: BagEvaluation, path: Path) -> Path:
    plt = _plt()
    rec, k = ev.recording, ev.kinematic
    if k is None:
        raise ValueError('figure6 needs the kinematic inversion (run on the calibration bag)')
    fig, ax = plt.subplots(3, 2, figsize=(12, 8), sharex=True)
    tc = _t_rel(ev, rec.t_camera)
    tk = _t_rel(ev, k.t)
    for col, (q, ok, title) in enumerate((
            (k.from_truth, k.success_truth, '(a) initial guess: camera pose'),
            (k.from_previous, k.success_previous, '(b) initial guess: previous estimate'))):
        for i, (label, scale) in enumerate(DOF_LABELS):
            ax[i, col].plot(*_thin(tc, rec.q_camera[:, i] * scale), 'k--', label='camera')
            ax[i, col].plot(tk, q[:, i] * scale, '.', ms=1.5, color='tab:purple',
                            label='kinematic inversion (3), (14)')
            ax[i, col].set_ylabel(label)
            ax[i, col].grid(alpha=0.3)
        ax[0, col].set_title(f'{title}; solver success {100 * ok.mean():.0f} %')
        ax[0, col].legend(fontsize=7)
        ax[-1, col].set_xlabel('t [s]')
    fig.suptitle(f'Fig. 6 (simulated): purely kinematic estimation on "{rec.title}"')
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def figure7(evs: Sequence[BagEvaluation], path: Path) -> Path:
    """One block of rows per scenario: columns inputs | open-loop model | EKF3 and EKF2."""
    plt = _plt()
    n = len(evs)
    fig, ax = plt.subplots(3 * n, 3, figsize=(15, 2.2 * 3 * n), squeeze=False)
    for s, ev in enumerate(evs):
        rec, act = ev.recording, ev.actuator
        ta = _t_rel(ev, act.t)
        tc = _t_rel(ev, rec.t_camera)
        r0 = 3 * s
        for j, ls in ((0, '-'), (1, '--')):
            ax[r0, 0].plot(*_thin(ta, act.drive_voltage[:, j] / 1e3), ls, label=f'v_DE{j + 1}')
        ax[r0, 0].set_ylabel('drive [kV]')
        ax[r0, 0].set_title(f'({chr(97 + s)}) {rec.title}: input voltages')
        ax[r0, 0].legend(fontsize=7)
        for j in range(2):
            ax[r0 + 1, 0].plot(*_thin(tc, rec.truth_length[:, j] * 1e3), 'k--', lw=0.8)
            ax[r0 + 1, 0].plot(*_thin(ta, act.length[:, j] * 1e3), lw=0.8,
                               label=f'l_DE{j + 1} self-sensing')
        ax[r0 + 1, 0].set_ylabel('l_DE [mm]')
        ax[r0 + 1, 0].legend(fontsize=7)
        ax[r0 + 2, 0].axis('off')
        errs = ev.errors
        for i, (label, scale) in enumerate(DOF_LABELS):
            r = r0 + i
            for col in (1, 2):
                ax[r, col].plot(*_thin(tc, rec.q_camera[:, i] * scale), 'k--', lw=1.0,
                                label='camera')
                ax[r, col].set_ylabel(label)
                ax[r, col].grid(alpha=0.3)
            if ev.open_loop_t.size:
                e = errs.get(MODEL_LABEL)
                ax[r, 1].plot(*_thin(_t_rel(ev, ev.open_loop_t), ev.open_loop_q[:, i] * scale),
                              color=COLORS[MODEL_LABEL], lw=1.0,
                              label=f'model, RMS {_err(e, i)}')
            for lab, est in ev.estimates.items():
                ax[r, 2].plot(*_thin(_t_rel(ev, est.stamp), est.q[:, i] * scale),
                              color=COLORS.get(lab), lw=1.0,
                              label=f'{lab}, RMS {_err(errs.get(lab), i)}')
            ax[r, 1].legend(fontsize=6, loc='best')
            ax[r, 2].legend(fontsize=6, loc='best')
        ax[r0, 1].set_title('camera vs open-loop model (12)')
        ax[r0, 2].set_title('camera vs self-sensing (EKF3, EKF2)')
    for a in ax[-1]:
        a.set_xlabel('t [s]')
    fig.suptitle('Fig. 7 (simulated): self-sensing vs open-loop model')
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def _err(e, i: int) -> str:
    if e is None:
        return 'n/a'
    v = (e.q_x_mm, e.q_y_mm, e.alpha_deg)[i]
    unit = ('mm', 'mm', 'deg')[i]
    return f'{v:.2f} {unit}'


def write_figures(evs: Sequence[BagEvaluation], out: Path) -> dict[str, Path]:
    """fig5_<calibration>.png, fig6_kinematic.png, fig7.png (evaluation scenarios; every bag
    if there is no other) in ``out``; returns their paths."""
    out.mkdir(parents=True, exist_ok=True)
    paths: dict[str, Path] = {}
    for ev in evs:
        if ev.kinematic is not None:
            paths['fig5'] = figure5(ev, out / f'fig5_{ev.recording.name}.png')
            paths['fig6'] = figure6(ev, out / 'fig6_kinematic.png')
            break
    others = [ev for ev in evs if ev.kinematic is None] or list(evs)
    paths['fig7'] = figure7(others, out / 'fig7.png')
    return paths

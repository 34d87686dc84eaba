#!/usr/bin/env python3
"""Where the filters' constant pose offset comes from: lengths, kinematics or statics, per bag.

At the camera frames where the platform is at rest (the drive held for ``--settle`` seconds,
from 2 s on; bags with holds: steps, stairs; manual_pushing's held drive includes its
pushes), the mean error against the camera of:

* ``EKF3`` / ``EKF2``: the filters, as ``evaluate`` runs them (the calibration's Table I
  estimators);
* ``equilibrium``: the identified full model's stable equilibrium for the input (of the
  two branches, the one whose lengths are nearest the RLS lengths): where the dynamic
  model alone puts the platform at rest;
* ``inv RLS``: the lengths inverted with the identified kinematics and q_y in static
  balance (``ekf.kinematic.QuasiStaticInverter``), from the RLS lengths;
* ``inv optical``: the same from the optical (true) lengths of the bag: what the
  identified kinematics and statics leave with perfect length measurements;
* ``inv (14) RLS``: the RLS lengths inverted with (14) (EKF2's inversion).

and, in length space, the mean of RLS lengths - optical lengths and of the identified
l_DE(q_camera) - optical lengths [um], per actuator. An offset that ``inv optical`` shares
is the identified model's; one that only ``inv RLS`` has is the length measurement's.

Then the candidates for EKF3's start at the first RLS measurement valid in both lengths
(``initial_state: kinematic``), against the camera there: the rest state it starts from,
the inversion with q_y in balance guessed there, and (3) with (14) guessed there.

Example:
    ./tplatform exec python benchmarks/offset_sources.py bags/steps bags/stairs
    ./tplatform exec python benchmarks/offset_sources.py out/b/steps --calibration out/cal
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from tplatform_core.model import l_DE
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.ekf.kinematic import KinematicInverter, QuasiStaticInverter
from tplatform_estimation.ekf.models import EstimatorModel
from tplatform_estimation.ekf.recovery import rest_state
from tplatform_estimation.evaluation.inputs import load_inputs
from tplatform_estimation.evaluation.recording import Recording, load_recording
from tplatform_estimation.evaluation.run import evaluate_recording

SKIP_S = 2.0


def rest_frames(t: np.ndarray, t_drive: np.ndarray, v_drive: np.ndarray, settle: float,
                tol: float = 5.0) -> np.ndarray:
    """Mask of the times t [s] at which the drive v_drive [V] (at t_drive [s]) has stayed
    within tol [V] of its value for the last ``settle`` [s]."""
    keep = np.zeros(t.size, dtype=bool)
    for i, ti in enumerate(t):
        window = (t_drive > ti - settle) & (t_drive <= ti)
        if ti - settle < t_drive[0] or not window.any():
            continue
        v = v_drive[window]
        keep[i] = bool(np.all(np.abs(v - v[-1]) <= tol))
    return keep


def mean_error(q: np.ndarray, q_cam: np.ndarray) -> tuple[float, float, float, int]:
    """(mean q_x, q_y error [mm], mean alpha error [deg], frames used) over finite rows."""
    ok = np.all(np.isfinite(q), axis=1)
    if not ok.any():
        return float('nan'), float('nan'), float('nan'), 0
    d = q[ok] - q_cam[ok]
    return (1e3 * float(d[:, 0].mean()), 1e3 * float(d[:, 1].mean()),
            float(np.degrees(d[:, 2].mean())), int(ok.sum()))


def print_start(rec: Recording, t0: float, z: np.ndarray, u: np.ndarray, model: EstimatorModel,
                qs_inv: QuasiStaticInverter, inv14: KinematicInverter) -> None:
    """Print the start candidates' errors against the camera pose at t0 [s] for the first
    complete lengths z [m] and input u [V^2]."""
    q_cam = np.array([np.interp(t0, rec.t_camera, rec.q_camera[:, i]) for i in range(3)])
    rest = rest_state(model, z, u)
    guess = q_cam if rest is None else rest[:3]
    q_qs, good, _ = qs_inv.solve(z, u, guess)
    g6 = np.zeros(6)
    g6[:3] = guess
    x14 = inv14.full_state(z, g6)
    print(f'  start at t = {t0:.4f} s (first complete measurement), error against the camera:')
    for label, q in (('rest state', None if rest is None else rest[:3]),
                     ('inv q_y bal.', q_qs if good else None),
                     ('inv (14)', None if x14 is None else x14[:3])):
        if q is None:
            print(f'    {label:12} failed')
            continue
        d = q - q_cam
        print(f'    {label:12} q_x {1e3 * d[0]:+7.2f} mm  q_y {1e3 * d[1]:+6.3f} mm  '
              f'alpha {np.degrees(d[2]):+6.2f} deg')


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0],
                                 epilog='\n\n'.join(__doc__.split('\n\n')[1:]),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('bags', nargs='+', type=Path, help='rosbag2 folders')
    ap.add_argument('--calibration', type=Path, default=None,
                    help='calibration folder (default: config/calibration)')
    ap.add_argument('--settle', type=float, default=1.5,
                    help='seconds the drive must have been held (default 1.5)')
    args = ap.parse_args(argv)
    inputs = load_inputs(args.calibration)
    configs = inputs.table_estimators()
    ekf3 = PoseEstimator(configs['EKF3']).model
    qs_inv = QuasiStaticInverter(ekf3.p)
    inv14 = KinematicInverter(ekf3.p)
    for bag in args.bags:
        rec = load_recording(bag)
        ev = evaluate_recording(rec, inputs, inputs.length_map, open_loop=False)
        act = ev.actuator
        t_act = act.t
        t, q_cam, l_opt = rec.t_camera, rec.q_camera, rec.truth_length
        at_rest = (t > t[0] + SKIP_S) & np.all(np.isfinite(l_opt), axis=1)
        for j in range(2):
            at_rest &= rest_frames(t, t_act, act.drive_voltage[:, j], args.settle)
        t, q_cam, l_opt = t[at_rest], q_cam[at_rest], l_opt[at_rest]
        ok = np.all(act.valid, axis=1)
        z = np.column_stack([np.interp(t, t_act[ok], act.length[ok, j]) for j in range(2)])
        u = np.column_stack([np.interp(t, t_act[ok], act.drive_voltage[ok, j]) ** 2
                             for j in range(2)])
        rows: dict[str, np.ndarray] = {}
        for label, trace in ev.estimates.items():
            good = trace.valid
            rows[label] = np.column_stack([np.interp(t, trace.stamp[good], trace.q[good, i])
                                           for i in range(3)])
        n = t.size
        eq, inv_rls, inv_opt, inv_14 = (np.full((n, 3), np.nan) for _ in range(4))
        l_id = np.empty((n, 2))
        out = np.empty(2)
        for i in range(n):
            rest = rest_state(ekf3, z[i], u[i])
            if rest is not None:
                eq[i] = rest[:3]
            guess = q_cam[i] if rest is None else rest[:3]
            for target, lengths in ((inv_rls, z[i]), (inv_opt, l_opt[i])):
                q, good, _ = qs_inv.solve(lengths, u[i], guess)
                if good:
                    target[i] = q
            g6 = np.zeros(6)
            g6[:3] = guess
            x14 = inv14.full_state(z[i], g6)
            if x14 is not None:
                inv_14[i] = x14[:3]
            l_DE(q_cam[i], ekf3.p, out)
            l_id[i] = out
        rows.update({'equilibrium': eq, 'inv RLS': inv_rls, 'inv optical': inv_opt,
                     'inv (14) RLS': inv_14})
        print(f'{rec.name}: {n} camera frames at rest (drive held {args.settle:g} s, from '
              f'{SKIP_S:g} s)')
        if n:
            print(f'  {"source":14} {"q_x mean [mm]":>14} {"q_y mean [mm]":>14} '
                  f'{"alpha mean [deg]":>17} {"frames":>7}')
            for label, q in rows.items():
                x, y, a, used = mean_error(q, q_cam)
                print(f'  {label:14} {x:+14.3f} {y:+14.4f} {a:+17.3f} {used:7d}')
        first = int(np.argmax(ok))
        print_start(rec, act.t[first], act.length[first], act.drive_voltage[first] ** 2,
                    ekf3, qs_inv, inv14)
        if not n:
            continue
        d_rls = 1e6 * (z - l_opt).mean(axis=0)
        d_kin = 1e6 * (l_id - l_opt).mean(axis=0)
        print(f'  lengths: RLS - optical {d_rls[0]:+.1f} / {d_rls[1]:+.1f} um, identified '
              f'l_DE(q_camera) - optical {d_kin[0]:+.1f} / {d_kin[1]:+.1f} um (DEA 1 / 2)',
              flush=True)
    return 0


if __name__ == '__main__':
    raise SystemExit(main())

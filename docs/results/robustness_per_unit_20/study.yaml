# The per-unit robustness study (docs/results/robustness_per_unit/study.yaml) on its first
# 20 units, rerun with Table I's EKF3 on the Rosenbrock integrator (same seeds, so the
# same units, calibration runs and scenarios). Every other setting: config/study/robustness.yaml.
/**/robustness:
  ros__parameters:
    units: 20
    calibration: per_unit
    scenarios: [steps, manual_pushing]
    duration: 15.0
    drift_levels: [0.05, 0.1]

# The robustness study with every unit calibrated from its own simulated sine run
# (calibrate's Table I configurations, tuning_evals passes each), otherwise as
# docs/results/robustness/study.yaml, and with the DEAs warming by 5 and 10 K within each use
# run. Every other setting: config/study/robustness.yaml.
/**/robustness:
  ros__parameters:
    units: 50
    calibration: per_unit
    scenarios: [steps, manual_pushing]
    duration: 15.0
    drift_kinds: [kinematic, dynamic, elastic, dielectric, warming]
    drift_levels: [0.05, 0.1]
    warming_rises: [5.0, 10.0]

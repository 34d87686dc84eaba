# 50 units on the realistic plant with the default manufacturing spread, the installed
# calibration shared (no recalibration per unit), two scenarios of 15 s, parameter drifts of 5
# and 10 % (the four parameter groups: this study ran before the warming cases existed).
/**/robustness:
  ros__parameters:
    units: 50
    calibration: shared
    scenarios: [steps, manual_pushing]
    duration: 15.0
    drift_kinds: [kinematic, dynamic, elastic, dielectric]
    drift_levels: [0.05, 0.1]

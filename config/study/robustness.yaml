# A robustness study: robustness config/study/robustness.yaml --out results/robustness
/**/robustness:
  ros__parameters:
    # number of simulated units
    # default: 50; allowed: [1, 100000]
    units: 50
    # study seed: unit k draws from the seed sequence (seed, k), so a unit does not depend on how many units there are or where it runs
    # default: 1; allowed: [0, 2.14748e+09]
    seed: 1
    # nominal plant (a relative name is looked up in config/platform); each unit is this plant with its spread
    # default: plant_default.yaml; allowed: any str
    plant_file: plant_default.yaml
    # manufacturing spread of the attachment offsets a_j, b_j, v_j, w_j of each actuator: relative standard deviation
    # default: 0.01; allowed: [0, 0.5]
    spread_geometry: 0.01
    # manufacturing spread of each actuator's Yeoh row (C_1j, C_2j, C_3j scaled together): relative standard deviation
    # default: 0.03; allowed: [0, 0.5]
    spread_C: 0.03
    # manufacturing spread of eta_j: relative standard deviation
    # default: 0.1; allowed: [0, 0.9]
    spread_eta: 0.1
    # manufacturing spread of l_cr,j: relative standard deviation
    # default: 0.03; allowed: [0, 0.9]
    spread_l_cr: 0.03
    # per_unit: each unit is calibrated from its own simulated sine run (calibrate's six steps); shared: every unit runs the calibration in calibration_dir (a drift or spread study without recalibration)
    # default: per_unit; allowed: one of 'per_unit', 'shared'
    calibration: per_unit
    # calibration folder of calibration:=shared; empty: the installed one (as the pose_estimator node finds it)
    # default: ''; allowed: any str
    calibration_dir: ''
    # noise seed of the simulated calibration run (unit k uses calibration_seed + 1000 k)
    # default: 1; allowed: [0, 2.14748e+09]
    calibration_seed: 1
    # calibration step 5: estimator passes per configuration, a fixed number so that a unit's result does not depend on the speed of the machine it ran on
    # default: 20; allowed: [2, 10000]
    tuning_evals: 20
    # scenarios evaluated on every unit and drift case
    # default: [modulated_sine, steps, manual_pushing]; allowed: a list of strings, each one of 'modulated_sine', 'steps', 'stairs', 'manual_pushing'
    scenarios: [modulated_sine, steps, manual_pushing]
    # simulated time of each evaluation scenario (0: one pass of the scenario) [s]
    # default: 0.0; allowed: [0, 3600]
    duration: 0.0
    # drifts, one case per kind and level: parameter groups changed between calibration and use (kinematic, the parameters of l_DE(q) (3): a_j, b_j, v_j, w_j, b_top, l_cr,j; dynamic, those of (8)-(12) only: C_hj, eta_j, d_x, d_y, d_alpha; elastic: C_hj; dielectric: epsilon_r,j; levels: drift_levels), and warming: the DEAs warm up during each use run, moving epsilon_r,j and C_hj by the plant's temperature coefficients (levels: warming_rises); the unchanged case is always evaluated
    # default: [kinematic, dynamic, elastic, dielectric, warming]; allowed: a list of strings, each one of 'kinematic', 'dynamic', 'elastic', 'dielectric', 'warming'
    drift_kinds: [kinematic, dynamic, elastic, dielectric, warming]
    # sizes of the parameter changes: each parameter of the group is scaled by 1 +- level, the sign drawn per parameter and unit
    # default: [0.05, 0.1]; allowed: numbers, each in [0, 0.5]
    drift_levels: [0.05, 0.1]
    # warming cases: the temperature rise of the DEAs during a use run, Delta T (t) = rise (1 - e^{-t/tau}) from the calibration's temperature (the plant's temperature effect; the calibration run keeps the plant file's own) [K]
    # default: [5.0, 10.0]; allowed: numbers, each in [0, 30]
    warming_rises: [5.0, 10.0]
    # warming cases: tau of the rise (short against a scenario, so that the rise happens within the run) [s]
    # default: 5.0; allowed: [1, 100000]
    warming_time_constant: 5.0
    # also write every simulated run as a bag into the unit's folder (about 6 MB each; the evaluation reads the simulation from memory either way); false: only the calibration run is a bag, deleted once calibrated
    # default: false; allowed: any bool
    keep_bags: false

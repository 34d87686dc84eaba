/**/capacitance_estimator:
  ros__parameters:
    # RLS exponential forgetting factor lambda; memory ~ T_s/(1-lambda) (0.92: 1.25 ms, lag ~1.2 ms, C noise ~0.1 %)
    # default: 0.92; allowed: [0.5, 1]
    forgetting_factor: 0.92
    # frequency f_e of the sensing excitation superimposed on the drive; sets the prewarping of (18) and C = tan(pi f_e T_s) / (2 pi f_e theta_2), eq. (19) [Hz]
    # default: 1000.0; allowed: [1, 100000]
    excitation_frequency: 1000.0
    # nominal sample period T_s of the electrical samples (10 kHz); blocks whose sample_period differs by more than sample_period_tolerance are rejected [s]
    # default: 0.0001; allowed: [1e-07, 1]
    sample_period: 0.0001
    # accepted relative deviation of a block's sample_period from sample_period
    # default: 0.001; allowed: [0, 0.5]
    sample_period_tolerance: 0.001
    # capacitance C_DE the regression starts from after a reset [F]
    # default: 1.5e-09; allowed: [1e-13, 1e-05]
    initial_capacitance: 1.5e-09
    # series resistance R_DE the regression starts from after a reset [Ohm]
    # default: 10000.0; allowed: [0, 1e+08]
    initial_resistance: 10000.0
    # RLS covariance P (isotropic) after a reset; large = trust the first samples [A^-2]
    # default: 1000000000.0; allowed: [1, 1e+14]
    initial_covariance: 1000000000.0
    # largest eigenvalue allowed for P (bounded-covariance windup protection); must exceed the working level (1-lambda) / E[phi phi^T] of the smallest expected excitation current (~4e5 A^-2 for 1.7 nF, 100 V, lambda 0.92) [A^-2]
    # default: 1000000000.0; allowed: [1, 1e+14]
    covariance_bound: 1000000000.0
    # smallest eigenvalue allowed for P; keeps the estimator alert (lower bound of the bounded-covariance scheme) [A^-2]
    # default: 100.0; allowed: [0, 1e+12]
    covariance_floor: 100.0
    # Huber clipping of the RLS a-priori error at this many robust standard deviations (running median of |e|): bounds the effect of transients that (18) does not model, such as the excitation switching on or off; 0 disables [sigma]
    # default: 3.0; allowed: [0, 100]
    residual_clip: 3.0
    # an a-priori error beyond this many standard deviations restarts settling (the estimate is invalid for settle_samples); 0 disables [sigma]
    # default: 8.0; allowed: [0, 1000]
    outlier_threshold: 8.0
    # step (in log units per update) of the running-median tracker of |e| that sets the error scale; ~1/rate updates to follow a change
    # default: 0.02; allowed: [0.0001, 0.5]
    noise_tracking_rate: 0.02
    # minimum RMS of the excitation (from the voltage increments over one excitation period) for the regression to update and the estimate to be valid; the nominal +-100 V excitation has 70.7 V RMS [V]
    # default: 20.0; allowed: [0, 10000]
    excitation_threshold: 20.0
    # minimum RMS of the excitation current (from the current increments over one excitation period) for the regression to update; nominal ~0.75 mA RMS for 1.7 nF at 1 kHz, 100 V; catches an open circuit or a dead current monitor [A]
    # default: 5.0e-05; allowed: [0, 1]
    current_threshold: 5.0e-05
    # consecutive updates needed after a reset, a hold (no excitation) or an input fault before an estimate is reported valid again [samples]
    # default: 20; allowed: [0, 100000]
    settle_samples: 20
    # plausible capacitance [min, max]; an estimate outside is reported invalid [F]
    # default: [1.0e-11, 1.0e-07]; allowed: 2 numbers, each in [0, 1]
    capacitance_range: [1.0e-11, 1.0e-07]
    # plausible series resistance [min, max]; an estimate outside is reported invalid [Ohm]
    # default: [0.0, 1000000.0]; allowed: 2 numbers, each in [-1e+09, 1e+09]
    resistance_range: [0.0, 1000000.0]
    # expected samples per ElectricalSamples block (0: any length); another length is processed but reported [samples]
    # default: 10; allowed: [0, 1e+06]
    block_length: 10
    # largest accepted difference between a block's stamp and the previous block's stamp advanced by (sequence difference) * T_s; more is reported as a clock jump [s]
    # default: 0.001; allowed: [0, 3600]
    clock_jump_tolerance: 0.001
    # consecutive blocks older than the stream after which the stream is taken as restarted (driver restart) and followed again [blocks]
    # default: 10; allowed: [1, 100000]
    resync_after_blocks: 10
    # length-map calibration YAML, eq. (25) (written by LengthMap.save / the calibrate tool); a relative path is tried against the working directory, then the package share folder; empty, missing or unreadable: lengths are published as NaN and /diagnostics says why
    # default: config/calibration/length_map.yaml; allowed: any str
    length_map_file: config/calibration/length_map.yaml
    # period of the /diagnostics summary (faults are also reported when they occur) [s]
    # default: 1.0; allowed: [0.05, 60]
    diagnostics_period: 1.0

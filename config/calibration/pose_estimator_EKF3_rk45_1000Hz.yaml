# Pose estimator EKF3_rk45_1000Hz calibrated by calibrate from bag sine (2026-12-14T02:08:43+00:00).
# ros2 run tplatform_estimation pose_estimator --ros-args --params-file config/calibration/pose_estimator_EKF3_rk45_1000Hz.yaml
pose_estimator:
  ros__parameters:
    # Estimator model: EKF3 = full model (12), 6 states; EKF2 = reduced model (17), 4 states
    # default: EKF2; allowed: one of 'EKF2', 'EKF3'
    model: EKF3
    # Integration of the prediction (21a)-(21b): forward Euler, classic RK4, or adaptive Dormand-Prince RK45
    # default: rk4; allowed: one of 'fwe', 'rk4', 'rk45'
    integrator: rk45
    # Filter update frequency; l_DE and u are interpolated linearly between measurements (above the measurement rate) or decimated (below it) [Hz]
    # default: 1000.0; allowed: [1, 1e+06]
    update_rate: 1000.0
    # Fixed integrator substeps per update interval (fwe, rk4)
    # default: 1; allowed: [1, 1000]
    substeps: 1
    # RK45 relative tolerance on x and P
    # default: 1.0e-06; allowed: [1e-14, 1]
    rk45_rtol: 1.0e-06
    # RK45 absolute tolerance on the state entries [SI]
    # default: 1.0e-09; allowed: [1e-18, 1]
    rk45_atol_x: 1.0e-09
    # RK45 absolute tolerance on the covariance entries [SI^2]
    # default: 1.0e-14; allowed: [1e-30, 1]
    rk45_atol_P: 1.0e-14
    # RK45 bound on attempted substeps per update interval; at the bound the rest is taken in one step and flagged
    # default: 64; allowed: [1, 100000]
    rk45_max_substeps: 512
    # Diagonal of the process noise S_f (20)-(21b) for EKF2, order [q_x, alpha, q_x_dot, alpha_dot] [SI^2/s]
    # default: [1.0e-10, 1.0e-08, 0.0001, 1000.0]; allowed: 4 numbers, each in [0, 1e+06]
    S_f_ekf2: [1.0e-10, 1.0e-08, 0.0001, 1000.0]
    # Diagonal of the process noise S_f for EKF3, order [q; q_dot] [SI^2/s]
    # default: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]; allowed: 6 numbers, each in [0, 1e+06]
    S_f_ekf3: [1.9209156763526226e-09, 5.355756219248851e-11, 6.074468730397131e-08, 7.250226302712226e-05, 0.006074468730397131, 0.025615822237947294]
    # Diagonal of the measurement noise S_h (20), (23) of [l_DE1, l_DE2] [m^2]
    # default: [1.0e-08, 1.0e-08]; allowed: 2 numbers, each in [1e-20, 1]
    S_h: [1.305046771165813e-08, 2.6115335392961053e-09]
    # Start (and reset) state: 'x0' = the x0 parameter; 'kinematic' = purely kinematic inversion of the first valid measurement, (3) with (14), velocity zero; falls back to x0 if it fails
    # default: kinematic; allowed: one of 'x0', 'kinematic'
    initial_state: kinematic
    # Initial state [q_x, q_y, alpha, q_x_dot, q_y_dot, alpha_dot], also the first guess of the kinematic inversion; EKF2 uses q_x, alpha and their rates (default: zero-voltage equilibrium of paper_appendix.yaml) [m, m, rad, m/s, m/s, rad/s]
    # default: [-0.01196, -0.002953, 0.5205, 0.0, 0.0, 0.0]; allowed: 6 numbers, each in [-10, 10]
    x0: [-0.01196, -0.002953, 0.5205, 0.0, 0.0, 0.0]
    # Diagonal of the initial covariance of [q; q_dot] (EKF2: the q_x, alpha entries) [SI^2]
    # default: [1.0e-06, 1.0e-08, 0.001, 0.0001, 1.0e-06, 0.1]; allowed: 6 numbers, each in [1e-24, 1000]
    P0: [1.0e-06, 1.0e-08, 0.001, 0.0001, 1.0e-06, 0.1]
    # Platform parameter file; a relative name is looked up in config/platform (source tree or installed share folder)
    # default: paper_appendix.yaml; allowed: any str
    platform_file: ../calibration/platform_identified.yaml
    # Viscous damping d_y used by EKF2 (the appendix gives d_y = 0 for EKF2); negative keeps the value of the platform file [N s/m]
    # default: 0.0; allowed: [-1, 10000]
    ekf2_d_y: 0.0
    # Input older than this is stale: the estimate is marked invalid, and a gap longer than this re-initialises the filter [s]
    # default: 0.05; allowed: [0.0001, 60]
    staleness_timeout: 0.05
    # Length of the moving window of NIS/dof [steps]
    # default: 200; allowed: [1, 1e+06]
    nis_window: 200
    # Divergence alarm when the windowed mean of NIS/dof (expected 1) stays above this level; 0 disables the alarm
    # default: 50.0; allowed: [0, 1e+09]
    nis_alarm_level: 50.0
    # How long the windowed NIS must stay above the alarm level before the filter is re-initialised [s]
    # default: 0.2; allowed: [0, 60]
    nis_alarm_duration: 0.2
    # Two-sided probability of the chi-square band (2 dof, window averaged) reported as NIS consistency
    # default: 0.95; allowed: [0.5, 0.999999]
    nis_band_probability: 0.95
    # Re-initialisation after divergence: 'kinematic' (inversion of the current measurement, falls back to the last good state) or 'last_good' (the last state that passed the checks)
    # default: kinematic; allowed: one of 'kinematic', 'last_good'
    recovery: kinematic
    # Age of the saved last good state: a healthy state is kept as candidate for this long before it becomes the last good state [s]
    # default: 0.1; allowed: [0.001, 60]
    last_good_interval: 0.1
    # frame_id of the published messages
    # default: tplatform_base; allowed: any str
    frame_id: tplatform_base
    # Period of /diagnostics messages [s]
    # default: 1.0; allowed: [0.05, 60]
    diagnostics_period: 1.0

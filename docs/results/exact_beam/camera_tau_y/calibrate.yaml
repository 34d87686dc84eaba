# Settings of the calibration behind docs/results/exact_beam/camera_tau_y (plant_exact_beam.yaml): the
# defaults of config/calibration/calibrate.yaml but step 4's tau_y_target: camera.
#   calibrate out/exact_beam/bags/sine --out out/exact_beam/calibration_camera --params docs/results/exact_beam/camera_tau_y/calibrate.yaml
calibrate:
  ros__parameters:
    # platform file the identification starts from (and whose fixed parameters l_b, E, I, A, m_H, J_H, eps, g, R, alpha_e, L_1, L_3 it keeps); a relative name is looked up in config/platform. The simulator's plant file is refused
    # default: paper_appendix.yaml; allowed: any str
    start_file: paper_appendix.yaml
    # step of the compiled L-stable Rosenbrock simulation of (12) and (17) in steps 3 and 4 [s]
    # default: 0.001; allowed: [1e-05, 0.01]
    simulation_step: 0.001
    # step 3: quasi-random points screened for start values of the multi-start
    # default: 24; allowed: [0, 10000]
    screen_points: 24
    # step 3: local least-squares fits (the start values and the best screened points)
    # default: 3; allowed: [1, 100]
    starts: 3
    # step 3: residual evaluations per local fit (each also costs one finite-difference Jacobian)
    # default: 20; allowed: [1, 100000]
    max_nfev: 20
    # seed of the quasi-random screen
    # default: 0; allowed: [0, 2.14748e+09]
    seed: 0
    # step 4: what tau_y is fitted to: "full_model", the paper's (17) matching the response of (12); or "camera", the constraint (14) through the camera's poses (least squares in q_y), for a platform whose beam (12) does not follow in q_y. The record gives the constraint's q_y residual to the camera in both cases
    # default: full_model; allowed: one of 'full_model', 'camera'
    tau_y_target: camera
    # step 4: half width of the tau_y interval around the static beam force [N]
    # default: 15.0; allowed: [0.1, 1000]
    tau_y_half_width: 15.0
    # step 4: also fit the reduced model's d_y (pose_estimator.ekf2_d_y). Off by default, as in the appendix (d_y = 0 for EKF2): the fitted d_y (~ the full model's) matches (12) better open loop but makes (17) stiff, so that RK4 at 400 Hz and FWE below 25.6 kHz diverge
    # default: false; allowed: any bool
    fit_reduced_d_y: false
    # step 4: d_y of the reduced model when not fitted (the appendix gives 0 for EKF2) [N s/m]
    # default: 0.0; allowed: [0, 10000]
    reduced_d_y: 0.0
    # step 5 and the written pose-estimator files: RK45 substep bound; the default 64 is too few for the stiff EKF3 at 1 kHz (the bound is hit and the covariance loses definiteness)
    # default: 512; allowed: [1, 100000]
    rk45_max_substeps: 512
    # step 5: length of the most active window of the bag the noise is tuned on [s]
    # default: 10.0; allowed: [1, 100000]
    tuning_window: 10.0
    # step 5: most filter steps per pass; at high rates the window is shortened to this many steps (80000: 10 s up to 8 kHz, 3.1 s at 25.6 kHz)
    # default: 80000; allowed: [1000, 1e+09]
    tuning_max_steps: 80000
    # step 5: bound on estimator passes per configuration
    # default: 60; allowed: [2, 100000]
    tuning_max_evals: 60
    # step 5: passes per configuration even when they exceed the time budget
    # default: 10; allowed: [2, 100000]
    tuning_min_evals: 10
    # step 5: wall time aimed at per configuration [s]
    # default: 25.0; allowed: [0.1, 100000]
    tuning_time_budget: 25.0
    # step 6: relative increase of the calibration alpha RMS error accepted when the velocity process noise is widened (0: no widening, the noise as tuned)
    # default: 0.05; allowed: [0, 1]
    widening_tolerance: 0.05
    # shortest bag accepted [s]
    # default: 8.0; allowed: [0.01, 100000]
    min_duration: 8.0
    # fewest camera frames accepted
    # default: 200; allowed: [10, 1e+08]
    min_frames: 200
    # smallest drive range per actuator accepted [V]
    # default: 500.0; allowed: [0, 3000]
    min_drive_span: 500.0
    # smallest camera alpha range accepted [deg]
    # default: 1.0; allowed: [0, 90]
    min_alpha_span: 1.0

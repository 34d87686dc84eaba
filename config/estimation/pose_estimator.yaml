/**/pose_estimator:
  ros__parameters:
    # Estimator model: EKF3 = full model (12), 6 states; EKF2 = reduced model (17), 4 states
    # default: EKF2; allowed: one of 'EKF2', 'EKF3'
    model: EKF2
    # Integration of the prediction (21a)-(21b): forward Euler, classic RK4, adaptive Dormand-Prince RK45 (the paper's three), the L-stable Rosenbrock method ROS2 (fixed step, stable over the stiff beam compression of EKF3; an interval whose P would not stay positive definite is redone with up to 64 times the steps), or 'auto': the integrator of Table I for the model (EKF2: rk4, EKF3: rosenbrock)
    # default: auto; allowed: one of 'auto', 'fwe', 'rk4', 'rk45', 'rosenbrock'
    integrator: auto
    # Accept a model, integrator and rate that is known to diverge (the calibration marks it diverged, or Fig. 8: EKF3 with fwe at any rate or rk4 below 25.6 kHz, EKF2 with fwe below 3.2 kHz); false refuses it
    # default: false; allowed: any bool
    allow_unstable: false
    # Calibration folder (written by calibrate) that supplies the identified platform, the noise and the covariance scale of the running configuration: 'auto' = the installed config/calibration (share/tplatform_estimation, else the source tree), a folder path, or 'none' = run the parameters as given (uncalibrated appendix values unless set). A parameter given explicitly overrides the calibration
    # default: auto; allowed: any str
    calibration: auto
    # Filter update frequency; l_DE and u are interpolated linearly between measurements (above the measurement rate) or decimated (below it) [Hz]
    # default: 1000.0; allowed: [1, 1e+06]
    update_rate: 1000.0
    # Fixed integrator substeps per update interval (fwe, rk4, rosenbrock)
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
    # default: 512; allowed: [1, 100000]
    # normally from the calibration; uncomment to override it
    # rk45_max_substeps: 512
    # Diagonal of the process noise S_f (20)-(21b) for EKF2, order [q_x, alpha, q_x_dot, alpha_dot] [SI^2/s]
    # default: [1.0e-10, 1.0e-08, 0.0001, 1000.0]; allowed: 4 numbers, each in [0, 1e+06]
    # normally from the calibration; uncomment to override it
    # S_f_ekf2: [1.0e-10, 1.0e-08, 0.0001, 1000.0]
    # Diagonal of the process noise S_f for EKF3, order [q; q_dot] [SI^2/s]
    # default: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]; allowed: 6 numbers, each in [0, 1e+06]
    # normally from the calibration; uncomment to override it
    # S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
    # Diagonal of the measurement noise S_h (20), (23) of [l_DE1, l_DE2] [m^2]
    # default: [1.0e-08, 1.0e-08]; allowed: 2 numbers, each in [1e-20, 1]
    # normally from the calibration; uncomment to override it
    # S_h: [1.0e-08, 1.0e-08]
    # Start (and reset) state: 'x0' = the x0 parameter; 'kinematic' = at the first measurement valid in both lengths, the stable rest state of the statics for its input whose lengths are nearest (EKF3), or the kinematic inversion (3) with (14) started there (EKF2; falls back to that rest state, then x0), velocity zero; until that measurement the filter runs from x0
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
    # normally from the calibration; uncomment to override it
    # platform_file: paper_appendix.yaml
    # Viscous damping d_y used by EKF2 (the appendix gives d_y = 0 for EKF2); negative keeps the value of the platform file [N s/m]
    # default: 0.0; allowed: [-1, 10000]
    # normally from the calibration; uncomment to override it
    # ekf2_d_y: 0.0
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
    # Re-initialisations within recovery_alarm_window that make the filter's diagnostic an ERROR: each one succeeded, yet the model keeps failing the measurements, so the estimate is not to be trusted (a model or calibration that does not fit); 0 disables it
    # default: 3; allowed: [0, 1e+06]
    recovery_alarm_count: 3
    # Time span (of measurement time) over which re-initialisations are counted for recovery_alarm_count [s]
    # default: 10.0; allowed: [0.1, 3600]
    recovery_alarm_window: 10.0
    # Factors on the variances of [q; q_dot] in the published covariance (the filter's P scaled so that its errors are consistent with it; fitted by calibrate)
    # default: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]; allowed: 6 numbers, each in [1e-06, 1e+06]
    # normally from the calibration; uncomment to override it
    # covariance_scale: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    # Level of the windowed mean of NIS/dof at which the published covariance is consistent (that of the calibration run; 1 = a consistent filter): beyond the upper edge of its chi-square band the published covariance is inflated by 1 + excess / covariance_nis_state_share (covariance matching, ekf/covariance.py; fitted by calibrate); 0 switches the inflation off
    # default: 1.0; allowed: [0, 1e+06]
    # normally from the calibration; uncomment to override it
    # covariance_nis_reference: 1.0
    # Part of covariance_nis_reference that the state error makes, tr(S^-1 C P^- C^T)/m with the published P (the rest is measurement noise): the NIS/dof rise per unit of covariance inflation (fitted by calibrate)
    # default: 1.0; allowed: [1e-09, 1e+06]
    # normally from the calibration; uncomment to override it
    # covariance_nis_state_share: 1.0
    # EKF2: variance of the error of the constraint (14), q_y - q_y(q_x, alpha), and of its rate, added to the published q_y, q_y_dot variances (the reduced model holds tau_y constant and cannot represent it; it makes the published covariance full rank). Fitted by calibrate on the identified full model; default (10 um)^2, (10 um/s)^2, the order measured on the calibration run [m^2, m^2/s^2]
    # default: [1.0e-10, 1.0e-10]; allowed: 2 numbers, each in [1e-20, 0.0001]
    # normally from the calibration; uncomment to override it
    # ekf2_constraint_variance: [1.0e-10, 1.0e-10]
    # frame_id of the published messages: the fixed frame of q (x horizontal towards DEA 2, y up against gravity, z out of the plane; origin at the plate centre of mass with the beam straight)
    # default: tplatform_base; allowed: any str
    frame_id: tplatform_base
    # The moving plate's frame (origin at its centre of mass, axes turned by alpha about z): child frame of the /tf transform and of the odometry; must differ from frame_id
    # default: tplatform_plate; allowed: any str
    child_frame_id: tplatform_plate
    # Publish the transform frame_id -> child_frame_id (translation q_x, q_y, 0; rotation alpha about z) on /tf with every valid pose. Needs tf2_msgs (in every apt ROS 2 install; no PyPI wheel): without it /tf is off, and the node says so once
    # default: true; allowed: any bool
    publish_tf: true
    # Also publish nav_msgs/Odometry on /tplatform/odom with every valid pose: pose and its covariance in frame_id, twist and its covariance in child_frame_id (REP 105; ekf/odometry.py)
    # default: false; allowed: any bool
    publish_odom: false
    # Period of /diagnostics messages [s]
    # default: 1.0; allowed: [0.05, 60]
    diagnostics_period: 1.0

# Calibrated pose-estimator values (calibrate, bag sine, 2026-12-14T02:08:43+00:00),
# an overlay on config/estimation/pose_estimator.yaml (the launch file loads both).
# S_f_ekf2, S_h: EKF2 rk4 1 kHz; S_f_ekf3: EKF3 rk45 1 kHz (noise_tuning.yaml has every configuration).
pose_estimator:
  ros__parameters:
    platform_file: ../calibration/platform_identified.yaml
    ekf2_d_y: 0.0
    rk45_max_substeps: 512
    S_f_ekf3: [1.9209156763526226e-09, 5.355756219248851e-11, 6.074468730397131e-08,
      7.250226302712226e-05, 0.006074468730397131, 0.025615822237947294]
    S_h: [4.022243245213764e-09, 5.496400640141255e-09]
    S_f_ekf2: [2.404500527199749e-10, 1.8969103498564882e-08, 0.0007313134973763891,
      177.0708318936576]

# Step 4: tau_y [N] of the reduced model (17) so that it matches the identified full model (12)
# (mean squared q difference in mm, mm, deg), with the reduced model's own d_y (ekf2_d_y).
calibration_step:
  step: 4
  name: reduced
  date: '2026-12-14T01:57:01+00:00'
  bag: sine
  bag_path: bags/sine
  bag_sha256: ab3b37704e7b61959aa628064ac8ffd95ede664d0702cb0427879068f35dc7f8
  bag_duration_s: 39.9999
  start_file: paper_appendix.yaml
  settings: {simulation_step: 0.001, tau_y_half_width: 15.0, fit_reduced_d_y: false,
    reduced_d_y: 0.0}
  upstream: {dynamics: d85b09b39e6e11a416ec6f9890e60535c1894b64d813021af5da4f5882bfb494}
  seconds: 3.49
  result: {tau_y: -12.294812547565892, ekf2_d_y: 0.0, platform_file: platform_identified.yaml}
  fit:
    tau_y: -12.294812547565892
    tau_y_static_at_rest: -12.146431322651772
    reduced_model_d_y: 0.0
    rms_reduced_minus_full: {q_x_mm: 1.557505392871247, q_y_mm: 0.15355423622070777,
      alpha_deg: 3.01518567456083}
    rms_reduced_minus_full_at_static_tau_y_and_start_d_y: {q_x_mm: 1.5618356183697732,
      q_y_mm: 0.15386771470079622, alpha_deg: 3.0243091037780485}
    rms_reduced_to_camera: {q_x_mm: 1.562725674189294, q_y_mm: 0.15419164462227586,
      alpha_deg: 3.004190016248654}
    rms_full_to_camera: {q_x_mm: 0.047045406496453133, q_y_mm: 0.021058956598411976,
      alpha_deg: 0.12477598630530744}
    simulations: 71
    seconds: 3.5

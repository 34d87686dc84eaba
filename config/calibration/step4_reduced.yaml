# Step 4: tau_y [N] of the reduced model (17) so that it matches the identified full model (12)
# (mean squared q difference in mm, mm, deg), with the reduced model's own d_y (ekf2_d_y).
calibration_step:
  step: 4
  name: reduced
  date: '2026-12-23T21:58:37+00:00'
  bag: sine
  bag_path: bags/sine
  bag_sha256: 5f7b9e8e2bbde3c9583669de3e4ee4d5049102b1d25ab295402b600cf89b2622
  bag_duration_s: 39.9999
  start_file: paper_appendix.yaml
  settings: {simulation_step: 0.001, tau_y_target: full_model, tau_y_half_width: 15.0,
    fit_reduced_d_y: false, reduced_d_y: 0.0}
  upstream: {dynamics: 5c9409dceb8f037e50b29ea063afae13f0fc84e3b6a4aab9f753c37566089873}
  seconds: 3.17
  result: {tau_y: -8.955284220107167, ekf2_d_y: 0.0, platform_file: platform_identified.yaml}
  fit:
    tau_y: -8.955284220107167
    target: full_model
    constraint_q_y_rms_to_camera_mm: 0.05313191038019973
    tau_y_static_at_rest: -7.800004249075905
    reduced_model_d_y: 0.0
    rms_reduced_minus_full: {q_x_mm: 6.30367056899031, q_y_mm: 0.7139023817408526,
      alpha_deg: 14.37932421564932}
    rms_reduced_minus_full_at_static_tau_y_and_start_d_y: {q_x_mm: 6.5175472981874325,
      q_y_mm: 0.7308601336521188, alpha_deg: 14.886505795603336}
    rms_reduced_to_camera: {q_x_mm: 6.410649588561439, q_y_mm: 0.6881064736544648,
      alpha_deg: 14.606388910718126}
    rms_full_to_camera: {q_x_mm: 1.5802482447838806, q_y_mm: 0.2297110422289921, alpha_deg: 3.4569859327184704}
    simulations: 70
    seconds: 3.2

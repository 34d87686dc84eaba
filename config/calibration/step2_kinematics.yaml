# Step 2: kinematic parameters a_j, b_j, v_j, w_j [m] of (2) from the camera q and lengths,
# least squares with l_cr = 0 (not visible to the camera). Residuals in m.
calibration_step:
  step: 2
  name: kinematics
  date: '2026-12-14T01:56:15+00:00'
  bag: sine
  bag_path: bags/sine
  bag_sha256: ab3b37704e7b61959aa628064ac8ffd95ede664d0702cb0427879068f35dc7f8
  bag_duration_s: 39.9999
  start_file: paper_appendix.yaml
  settings: {start_file: paper_appendix.yaml}
  upstream: {}
  seconds: 0.07
  result:
    a: [0.00563353814858572, 0.006054613925208471]
    b: [0.009063609069935257, 0.00890233186853252]
    v: [0.011652762029306143, 0.011329535315169224]
    w: [0.00918975243718777, 0.00852217249150549]
    l_cr_assumed: [0.0, 0.0]
    b_top_assumed: 0.005
  fit:
    a_std_error: [0.00014434368129688738, 6.537968472937612e-05]
    b_std_error: [0.0009319357000406764, 0.0009611797330532708]
    v_std_error: [0.0009390513140095902, 0.0009544055897141076]
    w_std_error: [7.648998299260586e-05, 0.00012521827212939285]
    residual_rms_m: [4.078558207981176e-05, 4.106016832435564e-05]
    max_abs_residual_m: [0.00014627092154468474, 0.00015145314837453766]
    frames: 4798

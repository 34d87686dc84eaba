# Length map, eq. (25): l_DEj = sum_{m=0..1} sum_{n=0..3} coefficients[m][n]
#   * (C / capacitance_scale)^m * (v / voltage_scale)^n   [m]
# C: RLS capacitance [F]; v: drive voltage, excitation removed [V].
# residual_rms / max_abs_residual: fit residuals against the camera lengths [m];
# capacitance_range [F] / voltage_range [V]: span of the calibration data.
# Written by tplatform_estimation.rls.length_map.LengthMap.save.
length_map:
  format: tplatform_length_map_eq25
  date: '2026-12-14T01:56:15+00:00'
  source: 'calibrate: bag sine (sha256 ab3b37704e7b)'
  capacitance_scale: 1.0e-09
  voltage_scale: 1000.0
  length_unit: m
  actuators:
  - actuator: 1
    coefficients:
    - [-0.002587922501045936, 0.0005408436667821365, -0.0013107819145955911, 0.0005132890018008631]
    - [0.022426554117325435, -0.0002853010136422625, 0.0007836946959304896, -0.0002801204664631886]
    residual_rms: 4.643139946449192e-05
    max_abs_residual: 0.00015369165281112207
    samples: 4797
    capacitance_range: [1.6742919145729984e-09, 1.849531908599834e-09]
    voltage_range: [120.22888183593746, 2900.6353760192874]
  - actuator: 2
    coefficients:
    - [-0.0027193682010836166, 0.0009700514121356273, -0.0026035930628286338, 0.0013701855786946602]
    - [0.02249680530822819, -0.0005475424176960438, 0.0015025377504286905, -0.0007450437199287833]
    residual_rms: 4.62704137038477e-05
    max_abs_residual: 0.00017040584843056733
    samples: 4797
    capacitance_range: [1.7228710184145238e-09, 1.8897766479668743e-09]
    voltage_range: [119.31060791015612, 2899.69482421875]

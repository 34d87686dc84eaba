# Step 3: b_top, l_crj, C_jh, eta_j, d_x, d_y, d_alpha from the full model (12) response to the bag's
# input fitted to the camera q (mean squared error in mm, mm, deg); the kinematic parameters
# follow l_cr (refit of step 2 at each l_cr). result.platform is the full parameter set.
calibration_step:
  step: 3
  name: dynamics
  date: '2026-12-14T01:56:58+00:00'
  bag: sine
  bag_path: bags/sine
  bag_sha256: ab3b37704e7b61959aa628064ac8ffd95ede664d0702cb0427879068f35dc7f8
  bag_duration_s: 39.9999
  start_file: paper_appendix.yaml
  settings: {start_file: paper_appendix.yaml, simulation_step: 0.001, screen_points: 24,
    starts: 3, max_nfev: 20, seed: 0}
  upstream: {kinematics: a25546bf8a17cdc72f7c6dc37f36bdd26217f54eb7a4c02da7ebcabc87aa3c0b}
  seconds: 42.55
  result:
    platform:
      a: [0.00582251101109642, 0.005648579226438713]
      b: [0.007963989022180326, 0.005257654642748723]
      v: [0.007698758261362128, 0.010854326894238852]
      w: [0.009070483600602723, 0.008800818838411151]
      l_cr: [0.0026928628015217833, 0.0022675530085911233]
      L_1: [0.02561, 0.02561]
      L_3: [5.0e-05, 5.0e-05]
      R_i: [0.0, 0.0]
      R_o: [0.00158, 0.00158]
      alpha_e: [0.58, 0.58]
      epsilon_r: [2.8, 2.8]
      eta: [19230.0, 19230.0]
      C:
      - [337007.27414999565, 85107.82741396004, -47921.92150290786]
      - [264675.506379357, 123023.96195392046, -27608.61836106088]
      b_top: 0.005405466267121458
      l_b: 0.05332
      E: 210000000000.0
      I: 3.52e-15
      A: 1.88e-06
      m_H: 0.012
      J_H: 2.37e-06
      g: 9.81
      epsilon_0: 8.85e-12
      d_x: 0.0001
      d_y: 99.13998837922571
      d_alpha: 0.0001
      tau_y: -13.37
  fit:
    parameters:
      b_top: {value: 0.005405466267121458, start: 0.005, optimised: true, sensitivity: 0.015760388636500394,
        std_error: 5.499185610002979e-06}
      l_cr_1: {value: 0.0026928628015217833, start: 0.00274, optimised: true, sensitivity: 0.039151776968789756,
        std_error: 1.3719494117827477e-06}
      l_cr_2: {value: 0.0022675530085911233, start: 0.00205, optimised: true, sensitivity: 0.05118110052663805,
        std_error: 1.4135989486086341e-06}
      C_11: {value: 337007.27414999565, start: 380430.0, optimised: true, sensitivity: 1.0,
        std_error: 3.9344151973089247}
      C_21: {value: 85107.82741396004, start: 84160.0, optimised: true, sensitivity: 0.08694951722868413,
        std_error: 37.06725083431508}
      C_31: {value: -47921.92150290786, start: -51700.0, optimised: true, sensitivity: 0.01584770739137599,
        std_error: 44.03074242368237}
      C_12: {value: 264675.506379357, start: 248080.0, optimised: true, sensitivity: 0.3759269669416505,
        std_error: 8.343101018499167}
      C_22: {value: 123023.96195392046, start: 111030.0, optimised: true, sensitivity: 0.27331272752214475,
        std_error: 24.8429774820401}
      C_32: {value: -27608.61836106088, start: -24890.0, optimised: true, sensitivity: 0.07469537161987508,
        std_error: 30.323248933666164}
      eta_1: {value: 19230.0, start: 19230.0, optimised: false, sensitivity: 0.000125844893234602,
        std_error: null}
      eta_2: {value: 19230.0, start: 19230.0, optimised: false, sensitivity: 1.0038300349093943e-05,
        std_error: null}
      d_x: {value: 0.0001, start: 0.0001, optimised: false, sensitivity: 8.417810736048267e-09,
        std_error: null}
      d_y: {value: 99.13998837922571, start: 100.0, optimised: true, sensitivity: 0.0021101318667976245,
        std_error: 0.10182981269316552}
      d_alpha: {value: 0.0001, start: 0.0001, optimised: false, sensitivity: 2.0466298825021477e-05,
        std_error: null}
    kinematics_following_l_cr:
      a: [0.00582251101109642, 0.005648579226438713]
      b: [0.007963989022180326, 0.005257654642748723]
      v: [0.007698758261362128, 0.010854326894238852]
      w: [0.009070483600602723, 0.008800818838411151]
    rms_error_start: {q_x_mm: 12.002463181397854, q_y_mm: 2.2738926695173203, alpha_deg: 29.228719512900568}
    rms_error: {q_x_mm: 0.047045406496453133, q_y_mm: 0.021058956598411976, alpha_deg: 0.12477598630530744}
    cost_start: 1003.5477546571085
    cost: 0.018225796683892632
    starts:
    - {cost_start: 1003.5477546571085, cost: 0.018225796683892632, evaluations: 20,
      status: The maximum number of function evaluations is exceeded.}
    - {cost_start: 139.20467211784052, cost: 2.9675375134078443, evaluations: 20,
      status: The maximum number of function evaluations is exceeded.}
    - {cost_start: 510.2897604066528, cost: 0.4766134173273193, evaluations: 20, status: The
        maximum number of function evaluations is exceeded.}
    simulations: 647
    seconds: 42.1

notes: |
  Identified by the calibrate pipeline (paper Section V-B) from bag sine.
  d_y is the full model's (EKF3); EKF2 uses ekf2_d_y = 0.0 N s/m (step4_reduced.yaml, pose_estimator_EKF2_*.yaml).
provenance: |
  calibrate 2026-12-23T21:58:37+00:00: start paper_appendix.yaml; bag sine sha256 5f7b9e8e2bbde3c9583669de3e4ee4d5049102b1d25ab295402b600cf89b2622; steps 2-4 (step2_kinematics.yaml, step3_dynamics.yaml, step4_reduced.yaml); fixed as in the start: l_b, E, I, A, m_H, J_H, g, epsilon_0, epsilon_r, R_i, R_o, alpha_e, L_1, L_3.
a: [0.005476588881921905, 0.005440988949021214]
b: [0.00612051487199161, 0.008167180388424119]
v: [0.010367217242743618, 0.009735940792677965]
w: [0.009190636147132895, 0.009462844538428621]
l_cr: [0.0029734746144684395, 0.0018940796044298945]
L_1: [0.02561, 0.02561]
L_3: [5.0e-05, 5.0e-05]
R_i: [0.0, 0.0]
R_o: [0.00158, 0.00158]
alpha_e: [0.58, 0.58]
epsilon_r: [2.8, 2.8]
eta: [19230.0, 19230.0]
C: [[269467.5629963629, -1314.1863258633675, -16610.11367232591], [180521.02848309267, 53707.247001970194, -10241.519413282944]]
b_top: 0.00805883748165183
l_b: 0.05332
E: 210000000000.0
I: 3.52e-15
A: 1.88e-06
m_H: 0.012
J_H: 2.37e-06
g: 9.81
epsilon_0: 8.85e-12
d_x: 0.0001
d_y: 275.56032090065975
d_alpha: 0.0001
tau_y: -8.955284220107167

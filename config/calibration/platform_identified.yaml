notes: |
  Identified by the calibrate pipeline (paper Section V-B) from bag sine.
  d_y is the full model's (EKF3); EKF2 uses ekf2_d_y = 0.0 N s/m (step4_reduced.yaml, pose_estimator_EKF2_*.yaml).
provenance: |
  calibrate 2026-12-14T01:57:01+00:00: start paper_appendix.yaml; bag sine sha256 ab3b37704e7b61959aa628064ac8ffd95ede664d0702cb0427879068f35dc7f8; steps 2-4 (step2_kinematics.yaml, step3_dynamics.yaml, step4_reduced.yaml); fixed as in the start: l_b, E, I, A, m_H, J_H, g, epsilon_0, epsilon_r, R_i, R_o, alpha_e, L_1, L_3.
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
C: [[337007.27414999565, 85107.82741396004, -47921.92150290786], [264675.506379357, 123023.96195392046, -27608.61836106088]]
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
tau_y: -12.294812547565892

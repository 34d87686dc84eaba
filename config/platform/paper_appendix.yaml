notes: |
  T-Platform parameters exactly as printed in the appendix of the paper
  ("Sensorless Proprioception in Multi-DoF Dielectric Elastomer Soft Robots via
  System-Level Self-Sensing"), converted to SI units. Reading conventions:
  - l_b is the appendix's "b_b = 53.32 mm" (the undeformed beam length of eq. (2), (6),
    which the appendix otherwise omits).
  - The appendix's C_jh is read as C_{hj}: C_11, C_21, C_31 are Yeoh orders 1-3 of
    actuator 1 (row 0 of C), C_12, C_22, C_32 those of actuator 2 (row 1).
  - Eq. (9)'s "eta_2 Omega_1" is read as eta_2 Omega_2 (the two are equal here).
  - d_y = 100 N s/m is the EKF3 (full model) value; the appendix gives d_y = 0 for EKF2.
  - L_1 is the appendix's L_11 = L_12 (axial length), L_3 its L_31 = L_32 (thickness).
  Static analysis of this file (equilibria CLI / model.statics): alpha in [-75, +75] deg holds a single equilibrium at 0 V, stable, at
  q = (-11.961 mm, -2.953 mm, +29.82 deg); at 2.9 kV on DEA 1 it moves to +26.35 deg,
  on DEA 2 to +30.70 deg; the calibration cycle stays within +26.35 .. +30.70 deg
  (q_x range 1.07 mm) with no snap-through. The platform is not bistable as printed.
  Raising l_cr_1 alone by 20 % gives stable states at -10.66 and +16.10 deg (saddle at
  -5.65 deg). config/platform/plant_default.yaml is the fitted bistable plant.
provenance: |
  Transcribed by hand from the paper's appendix; no value changed.
a: [5.25e-3, 5.25e-3]
b: [7.02e-3, 7.02e-3]
v: [8.16e-3, 8.16e-3]
w: [9.65e-3, 9.65e-3]
l_cr: [2.74e-3, 2.05e-3]
L_1: [25.61e-3, 25.61e-3]
L_3: [50.0e-6, 50.0e-6]
R_i: [0.0, 0.0]
R_o: [1.58e-3, 1.58e-3]
alpha_e: [0.58, 0.58]
epsilon_r: [2.80, 2.80]
eta: [19.23e+3, 19.23e+3]
C: [[380.43e+3, 84.16e+3, -51.70e+3], [248.08e+3, 111.03e+3, -24.89e+3]]
b_top: 5.0e-3
l_b: 53.32e-3
E: 210.0e+9
I: 3.52e-15
A: 1.88e-6
m_H: 12.0e-3
J_H: 2.37e-6
g: 9.81
epsilon_0: 8.85e-12
d_x: 100.0e-6
d_y: 100.0
d_alpha: 100.0e-6
tau_y: -13.37

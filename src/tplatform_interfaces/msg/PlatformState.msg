# System-level self-sensing result (Section IV-B): the EKF estimate of the
# T-Platform state x = [q; q_dot], q = [q_x, q_y, alpha] (eq. (1)).

# stamp: time of the actuator measurement that this estimate is conditioned on.
# frame_id: tplatform_base.
std_msgs/Header header

# q = [q_x [m], q_y [m], alpha [rad]]: top-plate centre of mass pose, eq. (1).
float64[3] q
# q_dot = [q_x_dot [m/s], q_y_dot [m/s], alpha_dot [rad/s]].
float64[3] q_dot
# Covariance of [q; q_dot], 6x6 row-major, SI units squared. For EKF2 the q_y and
# q_y_dot rows/columns are mapped through J_qr, eq. (15).
float64[36] covariance

# Estimator model: "EKF3" (full model (12)) or "EKF2" (reduced model (17)).
string model
# Measurement innovation z - h(x^-) of the last update, eq. (23b) [m].
float64[2] innovation
# Normalised innovation squared nu^T S^-1 nu of the last update [-] (chi-square, 2 dof).
float64 nis
# False while the filter is (re)initialising, diverged or its input is stale.
bool valid

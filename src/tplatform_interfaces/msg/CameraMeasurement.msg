# Optical measurement of the T-Platform (camera at 120 fps, Section V-A).
# Only calibration and evaluation read it; the estimators never do.

# stamp: exposure time of the frame (not the time it was published).
# frame_id: tplatform_base.
std_msgs/Header header

# Measured q = [q_x [m], q_y [m], alpha [rad]].
float64[3] q
# Optically measured actuator lengths l_DEj between the attachment points,
# minus 2 l_crj as in eq. (3) [m].
float64[2] length

"""Topic names of the T-Platform system (docs/ARCHITECTURE.md lists types, rates and QoS)."""

ELECTRICAL_TOPIC = '/tplatform/electrical'
APPLIED_VOLTAGE_TOPIC = '/tplatform/applied_voltage'
GROUND_TRUTH_TOPIC = '/tplatform/ground_truth'
VOLTAGE_COMMAND_TOPIC = '/tplatform/voltage_command'
ACTUATOR_STATE_TOPIC = '/tplatform/actuator_state'
STATE_TOPIC = '/tplatform/state'
POSE_TOPIC = '/tplatform/pose'
TWIST_TOPIC = '/tplatform/twist'
DIAGNOSTICS_TOPIC = '/diagnostics'
# ROS-wide names, absolute by convention (tf2 and rclpy's TimeSource use them so).
TF_TOPIC = '/tf'
CLOCK_TOPIC = '/clock'
# The pose estimator's optional nav_msgs/Odometry (publish_odom).
ODOMETRY_TOPIC = '/tplatform/odom'

"""What the simulated hardware and the estimators share: parameters, topic names, the platform
model (eqs. (1)-(17)) with its code generation, bag I/O and the rclpy adapters of the nodes."""

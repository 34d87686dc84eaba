"""System-level self-sensing: the continuous-discrete EKF (paper Section IV-B).

Public API (no rclpy):

* :class:`~tplatform_estimation.ekf.config.PoseEstimatorConfig` and the
  parameter table :data:`~tplatform_estimation.ekf.config.POSE_ESTIMATOR_PARAMS`;
* :class:`~tplatform_estimation.ekf.estimator.PoseEstimator` (online ``step``,
  ``run_offline``, ``reset``, ``set_state``, ``reconfigure``, ``estimate``) and the
  evaluation entry point :func:`~tplatform_estimation.ekf.estimator.run_offline`;
  behind it :mod:`~tplatform_estimation.ekf.offline` (the offline run),
  :mod:`~tplatform_estimation.ekf.recovery` (initial and recovered states),
  :mod:`~tplatform_estimation.ekf.reports` (status, estimate and result types) and
  :mod:`~tplatform_estimation.ekf.kernel_args` (the kernels' arguments by name);
* models :func:`~tplatform_estimation.ekf.models.build_model` (EKF2 / EKF3);
* baselines in :mod:`tplatform_estimation.ekf.baselines`; the filterpy twin in
  :mod:`tplatform_estimation.ekf.filterpy_twin`.
"""

"""Calibration and identification (paper Section V-B): one calibration bag -> the estimator files.

Steps, one module each (no rclpy anywhere):

1. :mod:`.length_map_step` -- RLS over the bag, eq. (25) fitted to the camera lengths
   (:func:`fit_length_map_step`, :func:`actuator_signals`);
2. :mod:`.kinematics` -- a_j, b_j, v_j, w_j of (2)-(3) with l_cr = 0 (:func:`fit_kinematics`);
3. :mod:`.dynamics` -- b_top, l_crj, C_jh, eta_j, d_x, d_y, d_alpha from the response of (12)
   (:class:`ResponseProblem`, :func:`fit_dynamics`), simulated by :mod:`.simulate`;
4. :mod:`.reduced` -- tau_y so that (17) matches (12) (:func:`fit_tau_y`);
5. :mod:`.tuning` -- S_f, S_h per estimator configuration (:func:`tune_noise`, the function
   the benchmark calls; :data:`STANDARD_SET`).

:func:`run_pipeline` (:mod:`.pipeline`) runs them with records, resume and the output files;
:func:`calibrated_config` builds a PoseEstimatorConfig from them; :mod:`.holdout` checks a
calibration on bags it has not seen. Bags are read by :func:`load_calibration_bag`, which
refuses unusable ones with :class:`BadBagError`.
"""
from tplatform_estimation.calibration.bagdata import (BAG_CHECK_PARAMS, BadBagError,  # noqa: F401
                                                      CalibrationData, bag_digest,
                                                      load_calibration_bag)
from tplatform_estimation.calibration.dynamics import (DynamicFit, ResponseProblem,  # noqa: F401
                                                       default_parameters, fit_dynamics)
from tplatform_estimation.calibration.kinematics import (KinematicFit,  # noqa: F401
                                                         KinematicsOfLcr, fit_kinematics)
from tplatform_estimation.calibration.length_map_step import (ActuatorSignals,  # noqa: F401
                                                              actuator_signals,
                                                              fit_length_map_step)
from tplatform_estimation.calibration.pipeline import (CALIBRATE_PARAMS,  # noqa: F401
                                                       CalibrationError, PipelineResult,
                                                       calibrated_config, run_pipeline)
from tplatform_estimation.calibration.reduced import ReducedFit, fit_tau_y  # noqa: F401
from tplatform_estimation.calibration.tuning import (STANDARD_SET, NoiseTuning,  # noqa: F401
                                                     TuningData, estimator_model,
                                                     evaluate_noise, tune_noise, tune_noise_on)

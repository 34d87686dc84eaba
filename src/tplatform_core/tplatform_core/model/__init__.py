"""T-Platform model, paper Section III, eqs. (1)-(17). Pure Python + numba, no rclpy.

Parameters: :func:`load_platform` -> :class:`PlatformParams` (SI); ``params.to_array()``
is the p-vector every kernel takes (layout: ``P_NAMES`` / ``P_INDEX``).

Kernels (numba, write into preallocated ``out``; see docs/ARCHITECTURE.md):

* full model (12): ``full_f(x, u, w, p, out)``, ``full_A``, ``full_h(x, p, out)``, ``full_C``
* reduced model (17): ``reduced_f(xi, u, p, out)``, ``reduced_A``, ``reduced_h``, ``reduced_C``,
  ``q_of_r(r, p, out)`` (14), ``J_qr(r, p, out)`` (15)
* combined (f and A, h and C at one point, one CSE: what the EKF calls):
  ``full_fA(x, u, w, p, f_out, A_out)``, ``full_hC(x, p, h_out, C_out)``,
  ``reduced_fA(xi, u, p, f_out, A_out)``, ``reduced_hC(xi, p, h_out, C_out)``
* building blocks: ``attachment_points`` (2), ``l_DE`` (3), ``actuation_jacobian`` (10),
  ``potential``/``potential_parts``/``potential_grad``/``potential_hess`` (5)-(7),
  ``mass_matrix`` (4), ``damping_matrix`` (9), ``electrostatic_gain`` (11),
  ``beam_vertical_force`` (13), ``reduced_mass``/``reduced_coriolis``/``reduced_damping`` (16),
  ``static_potential``/``static_grad``/``static_hess`` (V - sum gamma u l_DE),
  ``full_energy``, ``reduced_energy``.

All kernels are generated from the one symbolic derivation in ``codegen.py``.
:class:`Platform` (``model.platform``) wraps them with a NumPy API for notebooks;
``model.statics`` finds equilibria, their stability and quasi-static sweeps.
"""
from tplatform_core.model._generated import (  # noqa: F401
    J_qr, actuation_jacobian, attachment_points, beam_vertical_force, damping_matrix,
    electrostatic_gain, full_A, full_C, full_energy, full_f, full_fA, full_h, full_hC, l_DE,
    mass_matrix, potential, potential_grad, potential_hess, potential_parts, q_of_r, reduced_A,
    reduced_C, reduced_coriolis, reduced_damping, reduced_energy, reduced_f, reduced_fA,
    reduced_h, reduced_hC, reduced_mass, static_grad, static_hess, static_potential)
from tplatform_core.model.platform_params import (  # noqa: F401
    P_INDEX, P_NAMES, P_SIZE, PlatformParams, PlatformParamsError, load_platform,
    params_from_mapping)
from tplatform_core.model.platform import Platform  # noqa: F401,E402

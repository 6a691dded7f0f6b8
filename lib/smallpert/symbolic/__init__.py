"""Symbolic derivation layer (sympy) behind chapters 16.2-16.7.

Nothing in the linearized equations of these chapters is typed in and trusted: every
form is derived from the nonlinear equations of motion and compared with the form the
source prints, which is written once as data in :mod:`~smallpert.symbolic.printed`.

- :mod:`~smallpert.symbolic.rigid_body`   nonlinear 12-state model 16.1a-d (gimbal and navigation)
- :mod:`~smallpert.symbolic.linearize`    small-perturbation substitution 16.14-16.19 and the
  first-order expansion about any reference condition (16.21-16.57)
- :mod:`~smallpert.symbolic.aero`         Taylor linearization 16.60-16.71, Bryan's Table 16.1
- :mod:`~smallpert.symbolic.thrust`       thrust model 16.74-16.81, engine laws 16.79a-d
- :mod:`~smallpert.symbolic.mass_matrix`  mass-matrix form 16.88-16.91 and the hybrid form 16.143-16.144
- :mod:`~smallpert.nonlinear.rigid_body_model`     12-state nonlinear model of a flight condition, Jacobians F, G (16.94-16.99)
- :mod:`~smallpert.symbolic.modes_algebra` modes and reduced-order models of 16.6-16.7 (16.109-16.137, 16.200-16.232)
- :mod:`~smallpert.symbolic.printed`      the source's printed forms (the independent facts)
- :mod:`~smallpert.symbolic.render`       LaTeX with the 16.xx tag, ``check_equal``
- :mod:`~smallpert.symbolic.cache`        on-disk derivation cache keyed by a hash of the code
"""

"""Numerical tools the nonlinear models share: central-difference Jacobians and the
integrator (``scipy.integrate.solve_ivp`` restarted at the commands' break points).

Its own module so that the 12-state rigid body (:mod:`smallpert.nonlinear.rigid_body_model`) and its
longitudinal view (:mod:`smallpert.nonlinear.longitudinal`) both use them without importing each other.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ModelError

__all__ = ["central_differences", "integrate"]


def central_differences(f, x, u, dx, du):
    """Central-difference Jacobians (df/dx, df/du) of ``f(x, u)`` at (x, u), with the
    steps ``dx`` (one per state) and ``du`` (one per input). The longitudinal view
    linearizes, and the 12-state model checks its symbolic Jacobians, with it."""
    x, u = np.asarray(x, dtype=float), np.asarray(u, dtype=float)

    def column(j, steps, of_x):
        e = np.zeros(len(steps))
        e[j] = steps[j]
        if of_x:
            return (f(x + e, u) - f(x - e, u)) / (2.0 * steps[j])
        return (f(x, u + e) - f(x, u - e)) / (2.0 * steps[j])

    A = np.column_stack([column(j, dx, True) for j in range(len(x))])
    B = np.column_stack([column(j, du, False) for j in range(len(u))])
    return A, B


def integrate(rates, t_eval, x0, u_of, *, breakpoints=(), scale=None, rtol: float = 1e-8,
              atol: float = 1e-10, method: str = "RK45", max_step: float = math.inf):
    """x(t) at ``t_eval`` of x-dot = ``rates(x, u_of(t))`` from ``x0``, by
    ``scipy.integrate.solve_ivp``; returns (states (n, len(t_eval)), number of evaluations).

    Integration restarts at each of the ``breakpoints`` (times where a command jumps or has
    a corner), so that no step straddles a discontinuity; the command is sampled inside
    each open segment, so that a jump at a break point belongs to the segment it starts
    (the solver evaluates at both ends). ``atol`` applies to the states divided by
    ``scale`` (default 1). A failed integration raises :class:`ModelError`."""
    from scipy.integrate import solve_ivp  # ~0.5 s: only the callers pay

    t_eval = np.asarray(t_eval, dtype=float)
    x0 = np.asarray(x0, dtype=float)
    scale = np.ones(len(x0)) if scale is None else np.asarray(scale, dtype=float)

    def segment_rhs(a, b):
        eps = 1e-9 * (b - a)

        def rhs(t, z):
            return rates(z * scale, u_of(min(max(t, a + eps), b - eps))) / scale
        return rhs

    t0, tf = float(t_eval[0]), float(t_eval[-1])
    cuts = [t0] + sorted(b for b in set(map(float, breakpoints)) if t0 < b < tf) + [tf]
    z = x0 / scale
    xs, nfev = [], 0
    for k, (a, b) in enumerate(zip(cuts[:-1], cuts[1:], strict=True)):
        last = k == len(cuts) - 2
        mask = (t_eval >= a) & ((t_eval <= b) if last else (t_eval < b))
        sol = solve_ivp(segment_rhs(a, b), (a, b), z, method=method, rtol=rtol, atol=atol,
                        dense_output=True, max_step=max_step)
        if not sol.success:
            raise ModelError(f"integration failed on [{a:g}, {b:g}] s: {sol.message}")
        nfev += sol.nfev
        if mask.any():
            xs.append(sol.sol(t_eval[mask]))
        z = sol.y[:, -1]  # the state at b: the next segment starts there
    return np.hstack(xs) * scale[:, None], nfev

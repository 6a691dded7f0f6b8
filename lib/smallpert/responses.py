"""Thin helpers over python-control's time responses.

python-control does the integration (``initial_response``, ``forced_response``,
``step_response``); these helpers only build the input signals the book uses and return
plain arrays with the states as columns' names.
"""

from __future__ import annotations

import numpy as np

from .errors import ModelError

__all__ = ["free_system", "free_response", "forced_response", "piecewise_linear", "pulse", "step"]


def free_system(A, name: str):
    """x-dot = A x as a python-control system for :func:`free_response`: every state an
    output (C = I) and one input column of zeros (python-control wants at least one)."""
    import control

    from .validate import square_matrix

    A = square_matrix("A", A)
    n = A.shape[0]
    return control.ss(A, np.zeros((n, 1)), np.eye(n), np.zeros((n, 1)), name=name)


def free_response(sys, x0, t):
    """State history of the free response x(t) = e^{At} x0 (16.104-16.105): (t, X) with X of
    shape (n_states, len(t))."""
    import control

    res = control.initial_response(sys, T=np.asarray(t, dtype=float), X0=np.asarray(x0, dtype=float),
                                   return_x=True)
    return res.time, res.states


def forced_response(sys, t, u, x0=None):
    """State history of the forced response 16.107-16.108 to the input array ``u``
    (shape (n_inputs, len(t)))."""
    import control

    res = control.forced_response(sys, T=np.asarray(t, dtype=float), U=np.asarray(u, dtype=float),
                                  X0=0.0 if x0 is None else np.asarray(x0, dtype=float), return_x=True)
    return res.time, res.states


def piecewise_linear(t, breakpoints, values):
    """A command law through break points, linearly interpolated (MATLAB's ``interp1``),
    e.g. the elevator doublet of Exercise 16.3."""
    bp = np.asarray(breakpoints, dtype=float)
    if np.any(np.diff(bp) < 0):
        raise ModelError("break points must be non-decreasing")
    return np.interp(np.asarray(t, dtype=float), bp, np.asarray(values, dtype=float))


def pulse(t, amplitude, start, duration):
    """A rectangular pulse of ``amplitude`` from ``start`` for ``duration`` seconds."""
    t = np.asarray(t, dtype=float)
    return np.where((t >= start) & (t < start + duration), float(amplitude), 0.0)


def step(t, amplitude, start=0.0):
    t = np.asarray(t, dtype=float)
    return np.where(t >= start, float(amplitude), 0.0)

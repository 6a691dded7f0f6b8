"""Thin helpers over python-control's time responses.

python-control does the integration (``initial_response``, ``forced_response``,
``step_response``); these helpers only build the input signals the book uses and return
plain arrays with the states as columns' names.
"""

from __future__ import annotations

import numpy as np

from ..errors import ModelError
from ..validate import instance, real_array, real_number, square_matrix

__all__ = ["free_system", "free_response", "forced_response", "piecewise_linear", "pulse", "step"]


def free_system(A, name: str):
    """x-dot = A x as a python-control system for :func:`free_response`: every state an
    output (C = I) and one input column of zeros (python-control wants at least one)."""
    import control  # ~2 s: only the callers pay

    A = square_matrix("A", A)
    n = A.shape[0]
    return control.ss(A, np.zeros((n, 1)), np.eye(n), np.zeros((n, 1)), name=name)


def _system(sys, control) -> None:
    instance("sys", sys, control.StateSpace, "a python-control StateSpace (e.g. Analysis.system())")


def free_response(sys, x0, t):
    """State history of the free response x(t) = e^{At} x0 (16.104-16.105).

    Parameters
    ----------
    sys : control.StateSpace
        E.g. ``Analysis.system()`` or :func:`free_system`.
    x0 : array_like
        Initial state.
    t : array_like
        Times (1-D, increasing).

    Returns
    -------
    (t, X)
        Times and states, X of shape (n_states, len(t)) as python-control's.

    Examples
    --------
    x-dot = -x from x0 = 1 is e^{-t} (16.105 with A = -1):

    >>> import numpy as np, smallpert as sp
    >>> t, X = sp.free_response(free_system([[-1.0]], name="decay"), [1.0], [0.0, 1.0, 2.0])
    >>> X.shape, np.allclose(X[0], np.exp(-t), atol=1e-4)
    ((1, 3), True)
    """
    import control  # ~2 s: only the callers pay

    _system(sys, control)
    res = control.initial_response(sys, T=real_array("t", t, 1), X0=real_array("x0", x0), return_x=True)
    return res.time, res.states


def forced_response(sys, t, u, x0=None):
    """State history of the forced response 16.107-16.108 to the input array ``u``.

    Parameters
    ----------
    sys : control.StateSpace
        E.g. ``Analysis.system()``.
    t : array_like
        Times (1-D, evenly spaced, as python-control's ``forced_response`` wants).
    u : array_like
        Inputs, shape (n_inputs, len(t)).
    x0 : array_like, optional
        Initial state (default zero).

    Returns
    -------
    (t, X)
        Times and states, X of shape (n_states, len(t)).

    Examples
    --------
    The B747's elevator step of -1 deg (condition 2): speed, incidence, pitch rate and
    attitude, one row each (state by time):

    >>> import numpy as np, smallpert as sp
    >>> an = sp.longitudinal_analysis(sp.load_aircraft("b747").condition("2"))
    >>> t = np.linspace(0.0, 10.0, 101)
    >>> u = np.vstack([np.zeros_like(t), sp.step(t, np.radians(-1.0))])
    >>> t, X = sp.forced_response(an.system(), t, u)
    >>> X.shape, bool(X[an.states.index("q"), 5] > 0)  # nose up first (M_delta_e < 0)
    ((4, 101), True)
    """
    import control  # ~2 s: only the callers pay

    _system(sys, control)
    res = control.forced_response(sys, T=real_array("t", t, 1), U=real_array("u", u),
                                  X0=0.0 if x0 is None else real_array("x0", x0), return_x=True)
    return res.time, res.states


def piecewise_linear(t, breakpoints, values):
    """A command law through break points, linearly interpolated (MATLAB's ``interp1``),
    e.g. the elevator doublet of Exercise 16.3.

    Parameters
    ----------
    t : array_like
        Times.
    breakpoints, values : array_like
        The law's corners (non-decreasing times) and its values there.

    Returns
    -------
    numpy.ndarray

    Examples
    --------
    >>> piecewise_linear([0.0, 0.5, 1.0, 2.0], [0.0, 1.0, 1.0], [0.0, -2.0, -2.0]).tolist()
    [0.0, -1.0, -2.0, -2.0]
    """
    bp = real_array("breakpoints", breakpoints, 1)
    if np.any(np.diff(bp) < 0):
        raise ModelError("break points must be non-decreasing")
    values = real_array("values", values, 1)
    if values.shape != bp.shape:
        raise ModelError(f"values must have one entry per break point ({bp.size}), got {values.size}")
    return np.interp(real_array("t", t), bp, values)


def pulse(t, amplitude, start, duration):
    """A rectangular pulse of ``amplitude`` from ``start`` for ``duration`` seconds.

    Parameters
    ----------
    t : array_like
        Times (s).
    amplitude, start, duration : float
        Height, start time (s) and length (s) of the pulse.

    Returns
    -------
    numpy.ndarray
        ``amplitude`` on [start, start + duration), 0 elsewhere.

    Examples
    --------
    >>> pulse([0.0, 1.0, 2.0, 3.0], 5.0, 1.0, 2.0).tolist()
    [0.0, 5.0, 5.0, 0.0]
    """
    t = real_array("t", t)
    amplitude, start, duration = (real_number(k, v) for k, v in
                                  (("amplitude", amplitude), ("start", start), ("duration", duration)))
    return np.where((t >= start) & (t < start + duration), amplitude, 0.0)


def step(t, amplitude, start=0.0):
    """A step of ``amplitude`` at ``start`` (held after it).

    Parameters
    ----------
    t : array_like
        Times (s).
    amplitude : float
        Height of the step.
    start : float
        Time of the step (s).

    Returns
    -------
    numpy.ndarray
        0 before ``start``, ``amplitude`` from it on.

    Examples
    --------
    >>> step([0.0, 1.0, 2.0], -1.0, start=1.0).tolist()
    [0.0, -1.0, -1.0]
    """
    t = real_array("t", t)
    amplitude, start = real_number("amplitude", amplitude), real_number("start", start)
    return np.where(t >= start, amplitude, 0.0)

"""Feedback designs that change the flying qualities of the linear model (Section 16.9).

All designs act on the 4-state models of :mod:`smallpert.linear.models` (``x_dot = A x + B u``):
longitudinal state (u, w, q, theta), inputs (delta_T, delta_e); lateral-directional state
(r, beta, p, phi), inputs (delta_a, delta_r).

- **single loops**: ``u_i = k x_j`` (:func:`single_loop`), a rate loop through a washout
  filter s/(s + 1/tau) (:func:`washout_loop`), and the gain that gives a mode a required
  damping ratio found by ``scipy.optimize.brentq`` (:func:`gain_for_damping`);
- **modal state feedback** through one control (:func:`modal_feedback`): a full-state gain
  that moves one oscillatory pair to a new damping ratio at the same natural frequency and
  leaves every other eigenvalue where it was (python-control ``place``);
- **linear-quadratic regulator** (:func:`lqr`): python-control's ``lqr`` (no slycot needed),
  J = integral of (x^T Q x + u^T R u) dt, with :func:`lqr_locus` for the closed-loop roots
  as the control weighting c scales R;
- **phugoid cancellation** (the source's Figure 16.44): the spectral projector of a mode
  (:func:`spectral_projector`), the initial state that removes the phugoid from a step
  response (:func:`mode_cancelling_state`) and the elevator impulse that removes as much of
  it as one impulse at t = 0 can (:func:`best_impulse`), or all of it with an impulse timed
  to the mode's phase (:func:`cancelling_impulse`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ModelError
from .modes import characteristics
from .sweeps import affine_stack, batch_eigvals

__all__ = [
    "single_loop", "single_loop_stack", "washout_loop", "oscillatory_pair", "pair_damping",
    "dutch_roll_share", "GainDesign", "gain_for_damping", "modal_feedback", "lqr", "lqr_locus", "quadratic_costs",
    "spectral_projector", "mode_cancelling_state", "best_impulse", "cancelling_impulse", "impulse_term", "closed_loop_system",
]


def single_loop(A, B, input_index: int, state_index: int, gain: float) -> np.ndarray:
    """Closed-loop matrix of the loop ``u_i = gain * x_j``: A + gain * B[:, i] e_j^T."""
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    e = np.zeros(A.shape[0])
    e[state_index] = 1.0
    return A + float(gain) * np.outer(B[:, input_index], e)


def single_loop_stack(A, B, input_index: int, state_index: int, gains) -> np.ndarray:
    """The (N, n, n) stack of :func:`single_loop` matrices for N gains (affine in the gain,
    built by :func:`smallpert.linear.sweeps.affine_stack`), ready for ``batch_eigvals``."""
    return affine_stack(lambda k: single_loop(A, B, input_index, state_index, k), gains)


def washout_loop(A, B, input_index: int, state_index: int, gain: float, tau: float) -> np.ndarray:
    """Closed loop of ``u_i = gain * x_w`` with x_w the washed-out x_j, W(s) = s / (s + 1/tau).

    Realisation: an extra state z with z_dot = (x_j - z)/tau and x_w = x_j - z, so the
    matrix is (n+1) x (n+1), the filter state last. A washout passes the oscillation and
    blocks the steady value (a yaw damper that does not oppose a steady turn)."""
    if not tau > 0:
        raise ModelError(f"the washout time constant must be positive, got {tau}")
    A = np.asarray(A, dtype=float)
    b = np.asarray(B, dtype=float)[:, input_index]
    n = A.shape[0]
    e = np.zeros(n)
    e[state_index] = 1.0
    M = np.zeros((n + 1, n + 1))
    M[:n, :n] = A + gain * np.outer(b, e)
    M[:n, n] = -gain * b
    M[n, :n] = e / tau
    M[n, n] = -1.0 / tau
    return M


def oscillatory_pair(A, selector, n_plant: int | None = None) -> complex:
    """The eigenvalue (upper half-plane) of the oscillatory pair of A whose eigenvector
    maximises ``selector(v)``, with v the eigenvector restricted to the first ``n_plant``
    states (the plant, without filter states). Raises ModelError if A has no complex pair."""
    A = np.asarray(A, dtype=float)
    w, V = np.linalg.eig(A)
    n = n_plant or A.shape[0]
    scale = max(1.0, float(np.max(np.abs(w))))
    idx = [i for i in range(len(w)) if w[i].imag > 1e-9 * scale]
    if not idx:
        raise ModelError("no oscillatory pair")
    best = max(idx, key=lambda i: selector(np.abs(V[:n, i])))
    return complex(w[best])


def dutch_roll_share(v) -> float:
    """Sideslip share |beta| / (|beta| + |phi|) of a lateral eigenvector (r, beta, p, phi)."""
    return float(v[1] / (v[1] + v[3])) if v[1] + v[3] > 0 else 0.0


def pair_damping(lam: complex) -> tuple[float, float]:
    """(zeta, omega_n) of the pair sigma +- j omega (16.116-16.117), by
    :func:`smallpert.linear.modes.characteristics`."""
    lam = complex(lam)
    c = characteristics((lam, lam.conjugate()))
    return c["zeta"], c["omega_n"]


@dataclass(frozen=True)
class GainDesign:
    """A gain found by root finding, and what it gives."""

    gain: float
    zeta: float
    omega_n: float
    target: float
    iterations: int


def gain_for_damping(zeta_of_gain, target: float, lo: float, hi: float, *, xtol: float = 1e-12,
                     omega_of_gain=None) -> GainDesign:
    """The gain k in [lo, hi] where ``zeta_of_gain(k) == target`` (scipy ``brentq``).

    ``zeta_of_gain`` returns the damping ratio of the mode being designed; the bracket must
    contain a sign change of zeta(k) - target (ModelError otherwise, with both values)."""
    from scipy.optimize import brentq  # ~0.5 s: only the callers pay

    f = lambda k: zeta_of_gain(k) - target  # noqa: E731
    fa, fb = f(lo), f(hi)
    if fa * fb > 0:
        raise ModelError(f"zeta - {target} has the same sign at k = {lo} ({fa:+.4g}) and k = {hi} ({fb:+.4g})")
    k, info = brentq(f, lo, hi, xtol=xtol, full_output=True)
    z = zeta_of_gain(k)
    wn = omega_of_gain(k) if omega_of_gain is not None else float("nan")
    return GainDesign(float(k), float(z), float(wn), float(target), int(info.iterations))


def modal_feedback(A, B, input_index: int, eigenvalue: complex, zeta: float):
    """Full-state gain row K (u_i = -K x) that moves the pair ``eigenvalue`` (and its
    conjugate) to damping ``zeta`` at the same natural frequency, every other eigenvalue of
    A unchanged. Single input, so the gain is unique (python-control ``place``).

    Returns (K, closed-loop matrix A - b K, the new eigenvalue)."""
    import control  # ~2 s: only the callers pay

    A = np.asarray(A, dtype=float)
    b = np.asarray(B, dtype=float)[:, [input_index]]
    w = np.linalg.eigvals(A)
    lam = complex(eigenvalue)
    wn = abs(lam)
    new = complex(-zeta * wn, wn * math.sqrt(1.0 - zeta**2))
    others = [complex(x) for x in w if abs(x - lam) > 1e-9 * wn and abs(x - lam.conjugate()) > 1e-9 * wn]
    if len(others) != len(w) - 2:
        raise ModelError(f"{lam} is not an eigenvalue pair of A")
    poles = np.array(others + [new, new.conjugate()])
    K = np.asarray(control.place(A, b, poles), dtype=float)
    return K, A - b @ K, new


def lqr(A, B, Q, R):
    """python-control ``lqr``: (K, S, E) with u = -K x minimising the integral of
    x^T Q x + u^T R u; S solves the algebraic Riccati equation, E the closed-loop poles."""
    import control  # ~2 s: only the callers pay

    K, S, E = control.lqr(np.asarray(A, float), np.asarray(B, float), np.asarray(Q, float), np.asarray(R, float))
    return np.asarray(K), np.asarray(S), np.asarray(E)


def lqr_locus(A, B, Q, R, weights):
    """Closed-loop eigenvalues (N, n) of the LQR with control weighting c R for each c of
    ``weights``: one ``lqr`` per c, then all spectra in one batched call, tracked into
    continuous branches (:func:`smallpert.linear.sweeps.batch_eigvals`)."""
    A = np.asarray(A, float)
    B = np.asarray(B, float)
    stack = np.array([A - B @ lqr(A, B, Q, c * np.asarray(R, float))[0] for c in weights])
    return batch_eigvals(stack)


def quadratic_costs(X, U, Q, R):
    """x^T Q x and u^T R u along a response: X (n, N), U (m, N) -> two arrays of length N."""
    X = np.asarray(X, float)
    U = np.asarray(U, float)
    return np.einsum("it,ij,jt->t", X, np.asarray(Q, float), X), np.einsum("it,ij,jt->t", U, np.asarray(R, float), U)


def closed_loop_system(A_cl, states, name: str, K=None, inputs=None):
    """A python-control system of the free closed loop (no external input), every state an
    output; with K and inputs, the control u = -K x is an extra output. Always named."""
    import control  # ~2 s: only the callers pay

    A_cl = np.asarray(A_cl, float)
    n = A_cl.shape[0]
    C = np.eye(n)
    outputs = list(states)
    if K is not None:
        K = np.atleast_2d(np.asarray(K, float))
        C = np.vstack([C, -K])
        outputs += list(inputs)
    return control.ss(A_cl, np.zeros((n, 1)), C, np.zeros((C.shape[0], 1)), name=name,
                      states=list(states), inputs=["none"], outputs=outputs)


# --- phugoid cancellation (Figure 16.44) -----------------------------------------------------

def spectral_projector(A, eigenvalues) -> np.ndarray:
    """P = sum over the given eigenvalues of v_k w_k^T (right and left eigenvectors, w_k^T
    v_l = delta_kl): the real projector onto the invariant subspace of a mode. The free
    response of that mode from x0 is e^{At} P x0."""
    A = np.asarray(A, float)
    w, V = np.linalg.eig(A)
    W = np.linalg.inv(V)
    idx = []
    for lam in eigenvalues:
        k = int(np.argmin(np.abs(w - complex(lam))))
        if abs(w[k] - complex(lam)) > 1e-8 * max(1.0, abs(complex(lam))) or k in idx:
            raise ModelError(f"{lam} is not a (distinct) eigenvalue of A")
        idx.append(k)
    P = V[:, idx] @ W[idx, :]
    if np.max(np.abs(P.imag)) > 1e-9 * max(1.0, np.max(np.abs(P))):
        raise ModelError("the eigenvalues do not form conjugate pairs: the projector is not real")
    return P.real


def mode_cancelling_state(A, B, u0, eigenvalues) -> np.ndarray:
    """The initial state x0 for which the step response to the constant input ``u0`` contains
    no component of the mode ``eigenvalues``.

    x(t) = x_ss + e^{At}(x0 - x_ss) with x_ss = -A^-1 B u0, so the mode is absent when
    P (x0 - x_ss) = 0: x0 = P x_ss, the mode's share of the final steady state."""
    A = np.asarray(A, float)
    x_ss = -np.linalg.solve(A, np.asarray(B, float) @ np.atleast_1d(np.asarray(u0, float)))
    return spectral_projector(A, eigenvalues) @ x_ss


def best_impulse(A, B, input_index: int, u0, eigenvalue: complex):
    """Area a (input units times seconds) of an impulse on input ``input_index`` at t = 0 that
    minimises the amplitude of the mode ``eigenvalue`` in the step response to ``u0``.

    The impulse makes the state jump to x0 = b a; the mode's (complex) modal coordinate of the
    transient is c(a) = w^T (b a - x_ss), with w the left eigenvector. One real a cannot
    cancel a complex c in general: a = Re(conj(w^T b) w^T x_ss) / |w^T b|^2, and the returned
    residual |c(a)| / |c(0)| says how much of the mode remains."""
    _, g, h = _modal_gains(A, B, input_index, u0, eigenvalue)
    a = (g.conjugate() * h).real / abs(g) ** 2
    return float(a), abs(g * a - h) / abs(h)


def _modal_gains(A, B, input_index, u0, eigenvalue):
    """(lambda, g, h) for the eigenvalue of A nearest ``eigenvalue``: g = w^T b and
    h = w^T x_ss, with w its left eigenvector (a row of V^-1), b the input column and
    x_ss = -A^-1 B u0 the steady state of the step response."""
    A = np.asarray(A, float)
    Bm = np.asarray(B, float)
    w, V = np.linalg.eig(A)
    k = int(np.argmin(np.abs(w - complex(eigenvalue))))
    wl = np.linalg.inv(V)[k, :]
    x_ss = -np.linalg.solve(A, Bm @ np.atleast_1d(np.asarray(u0, float)))
    return complex(w[k]), complex(wl @ Bm[:, input_index]), complex(wl @ x_ss)


def cancelling_impulse(A, B, input_index: int, u0, eigenvalue: complex):
    """Time t1 >= 0 and area a of one impulse on input ``input_index`` that removes the
    oscillatory mode ``eigenvalue`` = sigma + j omega from the step response to ``u0`` for
    every t > t1.

    The mode's modal coordinate of the step transient is -h e^{lambda t} (h = w^T x_ss); an
    impulse at t1 adds g a e^{lambda (t - t1)} (g = w^T b). They cancel when
    g a = h e^{lambda t1}, which has a real solution a once arg(h) + omega t1 = arg(g)
    (mod pi): the first such t1, and a = h e^{lambda t1} / g."""
    lam, g, h = _modal_gains(A, B, input_index, u0, eigenvalue)
    if lam.imag <= 0:
        raise ModelError("the mode must be oscillatory (pass the eigenvalue with omega > 0)")
    t1 = float(np.mod(np.angle(g) - np.angle(h), math.pi) / lam.imag)
    a = h * np.exp(lam * t1) / g
    return t1, float(a.real)


def impulse_term(A, b, area: float, t, t1: float = 0.0) -> np.ndarray:
    """State response (n, len(t)) to an impulse of ``area`` through the input column ``b`` at
    time ``t1``: H(t - t1) e^{A (t - t1)} b area (zero before t1). Added to any other response
    of the same linear system it gives the response with the impulse (superposition)."""
    A = np.asarray(A, float)
    t = np.asarray(t, float)
    w, V = np.linalg.eig(A)
    c = np.linalg.solve(V, np.asarray(b, float) * area)
    tau = np.clip(t - t1, 0.0, None)
    X = (V @ (c[:, None] * np.exp(np.outer(w, tau)))).real
    X[:, t < t1] = 0.0
    return X

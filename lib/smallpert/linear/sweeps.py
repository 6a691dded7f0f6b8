"""Parameter sweeps: root loci from stacked matrices, and stability thresholds.

:func:`coefficient_stack` builds the (N, n, n) stack of state matrices for N values of one
aerodynamic coefficient without N Python-level model builds: every model of this package
is affine in any single coefficient (derivatives are linear in the coefficients, primed
derivatives linear in the hatted ones), so A(c) = A(c0) + (c - c0) dA/dc, which is checked
at a third point before it is used.

:func:`batch_eigvals` computes all eigenvalues in one ``numpy.linalg.eigvals`` call and
orders them so that each column is a continuous branch (nearest-neighbour matching of
consecutive points, vectorised over the sweep).

:func:`find_threshold` locates where an identified mode changes stability: scipy's
``brentq`` on the real part of that mode's eigenvalue as a function of the parameter.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..errors import ModelError
from ..validate import choice
from .derivatives import lateral_derivatives, longitudinal_derivatives
from .lti import characteristic_polynomial
from .models import lateral_matrices, lateral_matrices_6, longitudinal_matrices
from .modes import lateral_modes, mode_real_part

__all__ = [
    "coefficient_stack", "affine_stack", "batch_eigvals", "track", "sort_rows",
    "find_threshold", "find_thresholds", "Threshold", "lateral_builder", "longitudinal_builder",
]


def affine_stack(A_of: Callable[[float], np.ndarray], values, *, check: bool = True) -> np.ndarray:
    """Stack A(v) for every v in ``values`` assuming A is affine in v; ``check`` verifies
    it at a third point (ModelError if not affine)."""
    v = np.asarray(values, dtype=float)
    if v.ndim != 1 or v.size == 0:
        raise ModelError("values must be a non-empty 1-D sequence")
    a, b = float(v.min()), float(v.max())
    if a == b:
        b = a + 1.0
    A0, A1 = np.asarray(A_of(a), dtype=float), np.asarray(A_of(b), dtype=float)
    slope = (A1 - A0) / (b - a)
    if check:
        m = a + 0.618 * (b - a)
        expected = A0 + (m - a) * slope
        got = np.asarray(A_of(m), dtype=float)
        scale = max(1.0, float(np.max(np.abs(A0))), float(np.max(np.abs(A1))))
        if not np.allclose(got, expected, rtol=1e-9, atol=1e-12 * scale):
            raise ModelError("the model is not affine in this parameter: build the stack point by point")
    return A0[None, :, :] + (v - a)[:, None, None] * slope[None, :, :]


def lateral_builder(fc, coefficient: str, order: str = "r,beta,p,phi"):
    """v -> A_LD of ``fc`` with ``coefficient`` set to v (16.244 or 16.243)."""
    def A_of(value):
        d = lateral_derivatives(fc.with_coefficients(**{coefficient: value}))
        return lateral_matrices_6(d)[0] if order == "6" else lateral_matrices(d, order)[0]

    return A_of


def longitudinal_builder(fc, coefficient: str, form: str = "exact"):
    """v -> A_LON of ``fc`` with ``coefficient`` set to v (16.147b)."""
    def A_of(value):
        return longitudinal_matrices(longitudinal_derivatives(fc.with_coefficients(**{coefficient: value})), form)[0]

    return A_of


def coefficient_stack(fc, coefficient: str, values, axis: str = "lat", **kw) -> np.ndarray:
    """The (N, n, n) stack of A for ``coefficient`` swept over ``values``."""
    choice("axis", axis, ("lat", "lon"))
    if axis == "lat":
        builder = lateral_builder(fc, coefficient, **kw)
    else:
        builder = longitudinal_builder(fc, coefficient, **kw)
    return affine_stack(builder, values)


def sort_rows(w: np.ndarray) -> np.ndarray:
    """Each row in a canonical order (imaginary part descending, then real part), as
    :func:`smallpert.linear.modes.eig_sorted` orders one spectrum."""
    w = np.asarray(w)
    key = np.lexsort((w.real, -np.round(w.imag, 12)), axis=-1)
    return np.take_along_axis(w, key, axis=-1)


def track(w: np.ndarray) -> np.ndarray:
    """Reorder the columns of each row of ``w`` (N, n) so that column j is a continuous
    branch: row k is matched to row k-1 by greedy nearest-neighbour assignment (computed
    for all k at once), and the permutations are composed along the sweep by a
    log2(N)-step prefix scan, so no Python loop runs over the N points."""
    w = np.asarray(w)
    N, n = w.shape
    if N < 2:
        return w.copy()
    # perm[k] maps the columns of row k to the columns of row k-1: row_k[perm[k][j]] ~ row_{k-1}[j]
    dist = np.abs(w[1:, None, :] - w[:-1, :, None])  # (N-1, j in row k-1, i in row k)
    perm = np.empty((N - 1, n), dtype=np.intp)
    big = np.inf
    rows = np.arange(N - 1)
    d = dist.copy()
    for _ in range(n):  # n greedy rounds, each vectorised over the sweep
        flat = d.reshape(N - 1, -1).argmin(axis=1)
        j, i = np.divmod(flat, n)
        perm[rows, j] = i
        d[rows, j, :] = big
        d[rows, :, i] = big
    # cumulative composition: P_k = P_{k-1}[perm_k], P_0 = identity (Hillis-Steele scan)
    P = np.concatenate([np.arange(n)[None, :], perm], axis=0)  # P[k] relative to k-1
    shift = 1
    while shift < N:
        P_new = P.copy()
        # compose: for k >= shift, P[k] <- P[k - shift][P[k]]  (apply the older one first)
        P_new[shift:] = np.take_along_axis(P[shift:], P[:-shift], axis=1)
        P = P_new
        shift *= 2
    return np.take_along_axis(w, P, axis=1)


def _aberth(c: np.ndarray, z: np.ndarray, *, iterations: int = 8, tol: float = 1e-14):
    """Polish the roots ``z`` (n, N) of the polynomials ``c`` (n + 1, N) by the Aberth-Ehrlich
    iteration, vectorised over N. Returns the roots and, per column, whether the last
    Newton correction was below ``tol`` relative to the root's size."""
    n = z.shape[0]
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n)]
    for _ in range(iterations + 1):
        p = np.empty_like(z)
        p[:] = c[0]
        dp = np.zeros_like(z)
        for k in range(1, n + 1):  # Horner for p and p'
            dp *= z
            dp += p
            p *= z
            p += c[k]
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = p / dp
        converged = np.all(np.abs(newton) <= tol * (1.0 + np.abs(z)), axis=0)
        if converged.all():
            break
        s = np.zeros_like(z)
        with np.errstate(divide="ignore", invalid="ignore"):
            for i, j in pairs:
                d = 1.0 / (z[i] - z[j])
                s[i] += d
                s[j] -= d
            z = z - newton / (1.0 - newton * s)
    return z, converged


def _fast_eigvals(stack: np.ndarray, step: int = 25) -> np.ndarray:
    """Eigenvalues of a long stack of small matrices along a sweep, faster than LAPACK.

    ``numpy.linalg.eigvals`` costs a few microseconds per 4x4 matrix, nearly all of it
    per-call overhead; python-control adds its own. Here LAPACK runs on every ``step``-th
    matrix only; its tracked branches, linearly interpolated, seed an Aberth-Ehrlich
    iteration on the characteristic polynomials (:func:`smallpert.linear.lti.characteristic_polynomial`),
    vectorised over the whole sweep (one or two iterations reach machine precision from
    such seeds); columns come out as continuous branches.

    What is guaranteed: every row is either LAPACK's ``eigvals`` of that matrix (the coarse
    rows, and every row where the iteration did not converge, e.g. near a double root, or
    met NaN or inf) or n numbers whose last Newton correction on the *computed*
    characteristic polynomial is below 1e-14 of their size, i.e. that polynomial's roots
    to working precision. They are the eigenvalues of A only as well as the polynomial
    determines its roots: to rounding for well-separated roots (the B747 loci agree with
    LAPACK to 1e-10 in tests/lib/test_sweeps.py), less well as two roots approach each
    other (a root of multiplicity m moves by about eps^(1/m) under the rounding of the
    coefficients), and a root is not certified to be distinct from the others."""
    N, n, _ = stack.shape
    idx = np.unique(np.r_[np.arange(0, N, step), N - 1])
    coarse = track(sort_rows(np.linalg.eigvals(stack[idx])))
    x = np.arange(N)
    z0 = np.array([np.interp(x, idx, coarse[:, j].real) + 1j * np.interp(x, idx, coarse[:, j].imag)
                   for j in range(n)])
    z, converged = _aberth(characteristic_polynomial(stack), z0)
    w = z.T.copy()
    bad = ~converged  # NaN or inf never pass the convergence test
    if bad.any():
        w[bad] = sort_rows(np.linalg.eigvals(stack[bad]))
        w = track(w)
    # a real polynomial's real roots: drop the rounding-level imaginary parts Aberth leaves
    w.imag[np.abs(w.imag) <= 1e-13 * (1.0 + np.abs(w.real))] = 0.0
    return w


def batch_eigvals(stack, *, tracked: bool = True, method: str = "auto") -> np.ndarray:
    """Eigenvalues of every matrix of an (N, n, n) stack, (N, n), ordered into continuous
    branches (``tracked``) or each row sorted.

    ``method="lapack"``: one ``numpy.linalg.eigvals`` call, then branch tracking.
    ``method="aberth"``: :func:`_fast_eigvals` (LAPACK on a coarse subset, polynomial
    roots polished for all points; tracked by construction). ``"auto"`` takes the second
    for long tracked sweeps of matrices up to 4x4, the first otherwise."""
    stack = np.asarray(stack, dtype=float)
    if stack.ndim != 3 or stack.shape[1] != stack.shape[2]:
        raise ModelError(f"expected an (N, n, n) stack, got shape {stack.shape}")
    choice("method", method, ("auto", "lapack", "aberth"))
    N, n, _ = stack.shape
    if method == "aberth" or (method == "auto" and tracked and n <= 4 and N >= 200):
        w = _fast_eigvals(stack)
        return w if tracked else sort_rows(w)
    w = sort_rows(np.linalg.eigvals(stack))
    return track(w) if tracked else w


@dataclass(frozen=True)
class Threshold:
    """Parameter value where ``mode``'s eigenvalue real part crosses zero."""

    mode: str
    value: float
    becomes: str  # "unstable" or "stable" when the parameter increases through value
    iterations: int


def _real_part(A_of, identify, mode):
    def f(v):
        return mode_real_part(identify(A_of(v)), mode)

    return f


def find_threshold(A_of, mode: str, a: float, b: float, *, identify=None, xtol: float = 1e-10) -> Threshold:
    """The parameter in [a, b] where Re(lambda_mode) = 0, by ``scipy.optimize.brentq``;
    ``identify`` maps A to named modes (default :func:`smallpert.linear.modes.lateral_modes`)."""
    from scipy.optimize import brentq  # ~0.5 s: only the callers pay

    f = _real_part(A_of, identify or lateral_modes, mode)
    fa, fb = f(a), f(b)
    if fa * fb > 0:
        raise ModelError(f"Re(lambda_{mode}) has the same sign at {a} ({fa:.3g}) and {b} ({fb:.3g})")
    root, info = brentq(f, a, b, xtol=xtol, full_output=True)
    becomes = "unstable" if (fb > fa) == (b > a) else "stable"
    return Threshold(mode=mode, value=float(root), becomes=becomes, iterations=info.iterations)


def find_thresholds(A_of, mode: str, grid, *, identify=None, xtol: float = 1e-10) -> list[Threshold]:
    """Every stability change of ``mode`` over ``grid``: sign changes of Re(lambda_mode) on
    the grid, each refined by :func:`find_threshold`."""
    identify = identify or lateral_modes
    grid = np.asarray(grid, dtype=float)
    f = _real_part(A_of, identify, mode)
    re = np.array([f(v) for v in grid])
    out = []
    for k in np.nonzero(np.sign(re[:-1]) * np.sign(re[1:]) <= 0)[0]:
        if re[k] == 0 and k > 0 and re[k - 1] * re[k + 1] > 0:
            continue
        if re[k] == re[k + 1] == 0:
            continue
        out.append(find_threshold(A_of, mode, grid[k], grid[k + 1], identify=identify, xtol=xtol))
    # a root exactly on a grid point is found from both neighbouring intervals
    uniq = []
    for t in out:
        if not uniq or abs(t.value - uniq[-1].value) > 10 * xtol:
            uniq.append(t)
    return uniq

"""Modes of the free response: eigen-analysis, identification by structure, characteristics.

Modes are named from the *shape* of their eigenvectors, never from the position in which
LAPACK returns the eigenvalues:

- longitudinal: in the scaled state (u/U0, w/U0, q cbar/2U0, theta) of 16.208 the phugoid
  is the speed-dominated mode and the short period the incidence-dominated one. A phugoid
  degenerated into two real roots is ``phugoid_real`` (as in Table 16.9), an aperiodic
  short period ``short_period_real``. With the 6-state model 16.144 the two zero roots whose
  eigenvectors lie in (x_E, z_E) are ``range`` and ``height``.

Characteristics follow 16.116-16.117 and 16.203-16.204: zeta, omega_n, period T,
t_1/2 (or t_2x for an unstable mode) and N_1/2. Signs follow python-control's ``damp``:
zeta < 0 for an unstable oscillation, zeta = -1 for an unstable real root.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .errors import ModeIdentificationError, ModelError
from .validate import choice, square_matrix

__all__ = [
    "Mode", "characteristics", "eig_sorted", "longitudinal_modes", "modes_by_name",
    "normalized_eigenvector", "real_block_form", "LN2", "lateral_modes", "mode_real_part",
]

LN2 = math.log(2.0)
_IMAG_TOL = 1e-9  # relative: |Im| below this times the spectral radius counts as real


@dataclass(frozen=True)
class Mode:
    """One mode: its eigenvalue(s), right eigenvector(s) (columns) and characteristics."""

    name: str
    eigenvalues: tuple  # complex pair: (sigma + j omega, sigma - j omega); real modes: real roots
    eigenvectors: np.ndarray = field(repr=False, compare=False)
    zeta: float | None
    omega_n: float | None
    period: float | None
    t_half: float | None
    t_double: float | None
    n_half: float | None
    n_double: float | None

    @property
    def oscillatory(self) -> bool:
        return any(abs(complex(ev).imag) > 0 for ev in self.eigenvalues)

    @property
    def stable(self) -> bool:
        return all(complex(ev).real < 0 for ev in self.eigenvalues)

    @property
    def eigenvalue(self) -> complex:
        """The eigenvalue with non-negative imaginary part (sigma + j omega)."""
        return complex(self.eigenvalues[0])

    @property
    def eigenvector(self) -> np.ndarray:
        """Right eigenvector chi of :attr:`eigenvalue`."""
        return self.eigenvectors[:, 0]

    def as_json(self) -> dict:
        """The CLI's JSON form (``null`` where a figure does not apply)."""
        def num(x):
            return None if x is None else float(x)

        return {
            "name": self.name,
            "eigenvalues": [[float(complex(ev).real), float(complex(ev).imag)] for ev in self.eigenvalues],
            "zeta": num(self.zeta), "omega_n": num(self.omega_n), "period_s": num(self.period),
            "t_half_s": num(self.t_half), "t_double_s": num(self.t_double), "n_half": num(self.n_half),
        }


def characteristics(eigenvalues) -> dict:
    """zeta, omega_n, period, t_half, t_double, n_half, n_double of a mode.

    - a complex pair sigma +- j omega: omega_n = |lambda|, zeta = -sigma/omega_n (16.116-16.117,
      16.203a-b), T = 2 pi / omega (16.203c), t_1/2 = ln 2 / (-sigma) (16.203d) or
      t_2x = ln 2 / sigma, N = t / T (16.203e);
    - one real root lambda: omega_n = |lambda|, zeta = -sign(lambda) (as python-control's
      ``damp``), t_1/2 = ln 2 / |lambda| or t_2x; no period;
    - two real roots (a degenerated oscillation): the quadratic factor
      s^2 - (l1 + l2) s + l1 l2 gives omega_n = sqrt(l1 l2), zeta = -(l1 + l2)/(2 omega_n)
      when l1 l2 > 0; t_1/2 or t_2x from the least stable root.
    """
    evs = [complex(e) for e in eigenvalues]
    out = dict(zeta=None, omega_n=None, period=None, t_half=None, t_double=None, n_half=None, n_double=None)
    sigma_max = max(e.real for e in evs)
    if sigma_max < 0:
        out["t_half"] = LN2 / -sigma_max
    elif sigma_max > 0:
        out["t_double"] = LN2 / sigma_max
    if len(evs) == 2 and abs(evs[0].imag) > 0:
        lam = evs[0]
        wn = abs(lam)
        out["omega_n"] = wn
        out["zeta"] = -lam.real / wn
        out["period"] = 2.0 * math.pi / abs(lam.imag)
        if out["t_half"] is not None:
            out["n_half"] = out["t_half"] / out["period"]
        if out["t_double"] is not None:
            out["n_double"] = out["t_double"] / out["period"]
    elif len(evs) == 1:
        lam = evs[0].real
        if lam != 0.0:
            out["omega_n"] = abs(lam)
            out["zeta"] = -math.copysign(1.0, lam)
    elif len(evs) == 2:
        l1, l2 = evs[0].real, evs[1].real
        if l1 * l2 > 0:
            wn = math.sqrt(l1 * l2)
            out["omega_n"] = wn
            out["zeta"] = -(l1 + l2) / (2.0 * wn)
    else:
        raise ModelError("a mode has one real root or two roots")
    return out


def eig_sorted(A):
    """Eigenvalues and right eigenvectors, in a deterministic order (by imaginary part
    descending, then real part) and with each eigenvector scaled so that its largest
    component is real positive. This removes LAPACK's arbitrary order and phase."""
    A = np.asarray(A, dtype=float)
    w, V = np.linalg.eig(A)
    scale = max(1.0, float(np.max(np.abs(w))))
    w = np.where(np.abs(w.imag) < _IMAG_TOL * scale, w.real + 0j, w)
    order = sorted(range(len(w)), key=lambda i: (-round(w[i].imag, 12), round(w[i].real, 12)))
    w, V = w[order], V[:, order]
    for k in range(V.shape[1]):
        j = int(np.argmax(np.abs(V[:, k])))
        V[:, k] = V[:, k] * (abs(V[j, k]) / V[j, k])
        if w[k].imag == 0:
            V[:, k] = V[:, k].real
    return w, V


def _group(w, V):
    """Split into complex pairs (upper eigenvalue first) and real roots: a list of
    (eigenvalues, eigenvector columns)."""
    groups, used = [], set()
    for i, lam in enumerate(w):
        if i in used:
            continue
        used.add(i)
        if lam.imag > 0:
            # its conjugate: the unused index closest to conj(lam)
            j = min((k for k in range(len(w)) if k not in used), key=lambda k: abs(w[k] - lam.conjugate()))
            used.add(j)
            groups.append(((complex(lam), complex(w[j])), V[:, [i, j]]))
        elif lam.imag < 0:
            raise ModeIdentificationError(f"eigenvalue {lam} has no conjugate partner")
        else:
            groups.append(((complex(lam.real),), V[:, [i]]))
    return groups


def _make_mode(name, eigenvalues, vectors) -> Mode:
    return Mode(name=name, eigenvalues=tuple(eigenvalues), eigenvectors=vectors, **characteristics(eigenvalues))


def _describe(w) -> str:
    return ", ".join(f"{complex(e).real:.4g}{complex(e).imag:+.4g}j" for e in w)


def longitudinal_modes(A, U0: float, cbar: float) -> list[Mode]:
    """Identify the longitudinal modes of A (4x4, state u, w, q, theta of 16.147a; or 6x6,
    state u, w, q, x_E, z_E, theta of 16.144).

    Returns the modes ordered short period, phugoid (then range, height). Raises
    :class:`ModeIdentificationError` for an eigenstructure it does not recognise (e.g. the
    'third oscillatory mode' of a statically unstable aircraft, Figure 16.20).
    """
    A = square_matrix("A", A, (4, 6), finite=False)
    if not np.all(np.isfinite(A)):
        raise ModeIdentificationError("A has non-finite entries")
    w, V = eig_sorted(A)
    extra = []
    if A.shape == (6, 6):
        # range and height (16.131-16.133): x_E and z_E never feed back, so their columns are
        # zero and e_4, e_5 are eigenvectors of the eigenvalue 0.
        if np.any(A[:, 3] != 0) or np.any(A[:, 4] != 0):
            raise ModeIdentificationError("6-state A with x_E or z_E feeding back: not the 16.144 structure")
        for name, k in (("range", 3), ("height", 4)):
            e = np.zeros((6, 1))
            e[k, 0] = 1.0
            extra.append(_make_mode(name, (0.0,), e))
        keep = [0, 1, 2, 5]
        w, V = eig_sorted(A[np.ix_(keep, keep)])
    T = np.array([1.0 / U0, 1.0 / U0, cbar / (2.0 * U0), 1.0])
    groups = _group(w, V)

    def speed_share(vectors):
        x = np.abs(T * vectors[:, 0])
        return x[0] / (x[0] + x[1]) if x[0] + x[1] > 0 else 0.0

    complex_groups = [g for g in groups if len(g[0]) == 2]
    real_groups = [g for g in groups if len(g[0]) == 1]
    d = {id(g): speed_share(g[1]) for g in groups}
    modes: list[Mode] = []
    if len(complex_groups) == 2:
        sp, ph = sorted(complex_groups, key=lambda g: d[id(g)])
        if d[id(ph)] - d[id(sp)] < 0.05:
            raise ModeIdentificationError(
                f"two oscillatory pairs with the same speed/incidence content ({_describe(w)}): "
                "cannot tell the phugoid from the short period")
        modes = [_make_mode("short_period", *sp), _make_mode("phugoid", *ph)]
    elif len(complex_groups) == 1 and len(real_groups) == 2:
        pair = complex_groups[0]
        reals = sorted(real_groups, key=lambda g: g[0][0].real)
        r_ev = tuple(g[0][0] for g in reals)
        r_vec = np.hstack([g[1] for g in reals])
        dp, dr = d[id(pair)], [d[id(g)] for g in reals]
        if dp < min(dr):
            modes = [_make_mode("short_period", *pair), _make_mode("phugoid_real", r_ev, r_vec)]
        elif dp > max(dr):
            modes = [_make_mode("short_period_real", r_ev, r_vec), _make_mode("phugoid", *pair)]
        else:
            raise ModeIdentificationError(
                f"an oscillatory pair between two real roots in speed/incidence content "
                f"({_describe(w)}): not a short-period/phugoid structure (a 'third oscillatory mode'?)")
    elif len(real_groups) == 4:
        reals = sorted(real_groups, key=lambda g: d[id(g)])
        sp, ph = reals[:2], reals[2:]
        for name, pair in (("short_period_real", sp), ("phugoid_real", ph)):
            pair = sorted(pair, key=lambda g: g[0][0].real)
            modes.append(_make_mode(name, tuple(g[0][0] for g in pair), np.hstack([g[1] for g in pair])))
    else:
        raise ModeIdentificationError(f"unrecognised longitudinal eigenstructure: {_describe(w)}")
    if extra:
        # re-embed the 4-state eigenvectors into the 6-state space (x_E, z_E rows from A)
        modes = [_embed6(A, m, [0, 1, 2, 5], (3, 4)) for m in modes] + extra
    return modes


def _embed6(A6, mode: Mode, keep, rest) -> Mode:
    """Eigenvectors of a 6-state matrix from those of its 4-state block ``keep``: the
    remaining states ``rest`` (navigation and heading, which never feed back) follow from
    lambda x_k = row_k . x, taken in the order given (16.144: x_E and z_E from the 4 states;
    16.242: psi first, then y_E, which psi drives). A zero root leaves them zero."""
    cols = []
    for k, lam in enumerate(mode.eigenvalues):
        v6 = np.zeros(6, dtype=complex)
        v6[keep] = mode.eigenvectors[:, k]
        lam = complex(lam)
        if abs(lam) > 1e-12:
            for j in rest:
                v6[j] = A6[j] @ v6 / lam
        cols.append(v6.real if lam.imag == 0 else v6)
    return Mode(**{**mode.__dict__, "eigenvectors": np.column_stack(cols)})


def modes_by_name(modes) -> dict[str, Mode]:
    return {m.name: m for m in modes}


def normalized_eigenvector(vector, T=None, reference: int = -1) -> np.ndarray:
    """The eigenvector scaled as in 16.208-16.211: first transformed by ``T`` (e.g.
    :func:`smallpert.models.scaling_matrix_lon`), then divided by its ``reference``
    component (theta, the last one, by default) so that this phasor is 1 + 0j."""
    v = np.asarray(vector, dtype=complex)
    if T is not None:
        v = np.asarray(T) @ v
    ref = v[reference]
    if abs(ref) == 0:
        raise ModelError("the reference component of the eigenvector is zero")
    return v / ref


def real_block_form(modes):
    """P and J of 16.124-16.127 (16.205): A = P J P^-1 with P = [Re chi_1 | Im chi_1 | ...]
    and J block-diagonal with [[sigma, omega], [-omega, sigma]] for each complex pair and
    the real root for each real one."""
    cols, blocks = [], []
    for mode in modes:
        if mode.oscillatory:
            lam, chi = mode.eigenvalue, mode.eigenvector
            cols += [chi.real, chi.imag]
            blocks.append(np.array([[lam.real, lam.imag], [-lam.imag, lam.real]]))
        else:
            for k, lam in enumerate(mode.eigenvalues):
                cols.append(mode.eigenvectors[:, k].real)
                blocks.append(np.array([[complex(lam).real]]))
    P = np.column_stack(cols)
    n = P.shape[1]
    J = np.zeros((n, n))
    i = 0
    for blk in blocks:
        k = blk.shape[0]
        J[i:i + k, i:i + k] = blk
        i += k
    return P, J


# --- lateral-directional modes (16.139-16.142, 16.8.4-16.8.5) ----------------------------

def _ratio(a: float, b: float) -> float:
    """a / (a + b) for non-negative a, b, with 0/0 taken as 0."""
    s = a + b
    return a / s if s > 0 else 0.0


def _lateral_shares(vec_rbpp) -> tuple[float, float]:
    """Structure measures of one eigenvector in the (r, beta, p, phi) state of 16.244a:

    - sideslip share |beta| / (|beta| + |phi|): large for the Dutch roll (a yaw/sideslip
      oscillation), small for the roll and spiral modes, whose motion is mostly bank;
    - roll-rate share |p| / (|p| + |r|): near 1 for the roll mode (almost pure rolling),
      small for the spiral mode (a slow turn in which the yaw rate dominates).
    """
    a = np.abs(np.asarray(vec_rbpp))
    return _ratio(a[1], a[3]), _ratio(a[2], a[0])


def _to_rbpp(order: str, U0):
    """T with x_(r,beta,p,phi) = T x_order."""
    from .models import LAT_ORDERS, lateral_transform

    choice("order", order, sorted(LAT_ORDERS))
    if order == "r,beta,p,phi":
        return np.eye(4)
    if U0 is None or not U0 > 0:
        raise ModelError(f"U0 (> 0) is needed to read the state order {order!r} (beta = v/U0)")
    return lateral_transform(U0, order, "r,beta,p,phi")


def lateral_modes(A, U0: float | None = None, order: str | None = None) -> list[Mode]:
    """Identify the lateral-directional modes of A by the structure of its eigenvectors.

    ``A`` is 4x4 in the state order ``order`` (``"r,beta,p,phi"`` of 16.244, the default,
    or ``"v,p,r,phi"`` of 16.243, which needs ``U0`` to turn v into beta), or 6x6 in the
    state (v, p, r, y_E, phi, psi) of 16.242 (needs ``U0``).

    Names, in the order returned:

    - one oscillatory pair and two real roots (the usual structure 16.139): ``roll`` (the
      real root with the larger roll-rate share), ``spiral`` (the other; stable or not),
      ``dutch_roll``;
    - two oscillatory pairs: ``roll_spiral`` (the coupled roll-spiral oscillation, the pair
      with the smaller sideslip share) and ``dutch_roll``;
    - one pair with less than half the sideslip share of both real roots: ``roll_spiral``
      and ``dutch_roll_real`` (a Dutch roll degenerated into two real roots);
    - four real roots: ``dutch_roll_real`` (the two with most sideslip), ``roll``,
      ``spiral``; two real non-Dutch-roll roots with indistinguishable eigenvectors (the
      coalescence of roll and spiral) are reported as one ``roll_spiral`` mode.
    - with the 6-state form, also ``crossrange`` (eigenvalue 0, eigenvector along y_E) and
      ``heading`` (eigenvalue 0, along psi). The two zero roots form a Jordan block when
      psi drives y_E (y_E-dot = U0 cos(Theta0) psi): the heading "eigenvector" returned is
      then the generalized one, e_psi.

    Eigenvectors are returned in the coordinates of ``A``. Raises
    :class:`ModeIdentificationError` for a structure it cannot name. Where the modes are
    strongly coupled (sideslip shares within a few percent of each other, far outside the
    usual aircraft), the names follow the eigenvector structure, which need not follow a
    root locus continuously.
    """
    A = square_matrix("A", A, (4, 6), finite=False)
    if not np.all(np.isfinite(A)):
        raise ModeIdentificationError("A has non-finite entries")
    extra: list[Mode] = []
    A6 = None
    if A.shape == (6, 6):
        if order not in (None, "6", "v,p,r,y_E,phi,psi"):
            raise ModelError("a 6x6 A is in the state (v, p, r, y_E, phi, psi) of 16.242")
        others = [0, 1, 2, 4, 5]
        if np.any(A[:, 3] != 0) or np.any(A[others, 5] != 0):
            raise ModeIdentificationError(
                "6-state A with y_E or psi feeding back into the dynamics: not the 16.242 structure")
        for name, k in (("crossrange", 3), ("heading", 5)):
            e = np.zeros((6, 1))
            e[k, 0] = 1.0
            extra.append(_make_mode(name, (0.0,), e))
        A6, A = A, A[np.ix_([0, 1, 2, 4], [0, 1, 2, 4])]
        order = "v,p,r,phi"
    order = order or "r,beta,p,phi"
    T = _to_rbpp(order, U0)
    w, V = eig_sorted(A)
    groups = _group(w, V)
    shares = [_lateral_shares(T @ vec[:, 0]) for _, vec in groups]
    pairs = [i for i, (ev, _) in enumerate(groups) if len(ev) == 2]
    reals = [i for i, (ev, _) in enumerate(groups) if len(ev) == 1]

    def mode(name, idx):
        if len(idx) == 1:
            return _make_mode(name, *groups[idx[0]])
        evs = tuple(groups[i][0][0] for i in idx)
        vec = np.hstack([groups[i][1] for i in idx])
        return _make_mode(name, evs, vec)

    def roll_and_spiral(idx):
        """Two real roots: roll (more roll rate) and spiral, or one roll_spiral mode when
        their eigenvectors cannot be told apart."""
        a, b = sorted(idx, key=lambda i: -shares[i][1])
        va = T @ groups[a][1][:, 0]
        vb = T @ groups[b][1][:, 0]
        cosang = abs(np.vdot(va, vb)) / (np.linalg.norm(va) * np.linalg.norm(vb))
        if shares[a][1] - shares[b][1] < 1e-3 or cosang > 1.0 - 1e-6:
            both = sorted(idx, key=lambda i: groups[i][0][0].real)
            return [mode("roll_spiral", both)]
        return [mode("roll", [a]), mode("spiral", [b])]

    if len(pairs) == 1 and len(reals) == 2:
        sb_pair = shares[pairs[0]][0]
        # the pair is a roll-spiral oscillation only if it has clearly less sideslip than both
        # real roots (half as much); in strongly coupled cases the Dutch-roll reading wins
        if sb_pair >= 0.5 * min(shares[i][0] for i in reals):
            modes = roll_and_spiral(reals) + [mode("dutch_roll", pairs)]
        else:
            reals_sorted = sorted(reals, key=lambda i: groups[i][0][0].real)
            modes = [mode("roll_spiral", pairs), mode("dutch_roll_real", reals_sorted)]
    elif len(pairs) == 2:
        rs, dr = sorted(pairs, key=lambda i: shares[i][0])
        if shares[dr][0] - shares[rs][0] < 1e-3:
            raise ModeIdentificationError(
                f"two oscillatory pairs with the same sideslip content ({_describe(w)}): cannot tell "
                "the Dutch roll from a roll-spiral oscillation")
        modes = [mode("roll_spiral", [rs]), mode("dutch_roll", [dr])]
    elif len(reals) == 4:
        by_sb = sorted(reals, key=lambda i: -shares[i][0])
        dr = sorted(by_sb[:2], key=lambda i: groups[i][0][0].real)
        if shares[by_sb[1]][0] - shares[by_sb[2]][0] < 1e-3:
            raise ModeIdentificationError(
                f"four real roots without a clear sideslip pair ({_describe(w)}): cannot find the "
                "degenerated Dutch roll")
        modes = roll_and_spiral(by_sb[2:]) + [mode("dutch_roll_real", dr)]
    else:
        raise ModeIdentificationError(f"unrecognised lateral eigenstructure: {_describe(w)}")
    if A6 is not None:
        modes = [_embed6(A6, m, [0, 1, 2, 4], (5, 3)) for m in modes] + extra
    return modes


def mode_real_part(modes, name: str) -> float:
    """The largest real part among the eigenvalues of mode ``name`` (``"dutch_roll"`` also
    matches ``"dutch_roll_real"``): the quantity whose sign decides the mode's stability."""
    for m in modes:
        if m.name == name or m.name == name + "_real":
            return max(complex(e).real for e in m.eigenvalues)
    raise ModeIdentificationError(f"no mode named {name!r} among {[m.name for m in modes]}")


"""Homework 16.1-16.8: variants, reference answers and the self-checks' messages.

Each exercise declares its answer variables (:data:`ANSWERS`). A student's parameters come
from a *variant*, chosen from the student id by :func:`variant_index` (documented there);
the empty id (or ``"default"``) gives variant 0, the source's own data. The references are
computed here, with the library, for the variant at hand; :class:`Checker` compares an
answer with its reference and, when it is wrong, says in words which quantity, what
tolerance, what was found and, for the classic mistakes, what probably went wrong. It never
prints the reference value itself.

The same checks run in the student's notebook (feedback) and in ``make grade`` (marks),
where they see only the answers exported as data (tools/grade.py).
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field

import numpy as np

__all__ = ["EXERCISES", "ANSWERS", "VARIANTS", "variant_index", "variant", "reference", "Checker"]

EXERCISES = tuple(f"ex16-{k}" for k in range(1, 9))

# Variant 0 of each exercise is the source's. Keys are the parameters a notebook reads.
VARIANTS: dict[str, list[dict]] = {
    "ex16-1": [dict(condition="2", static_margin=0.22, sigma=0.05, omega=0.30),
               dict(condition="2", static_margin=0.15, sigma=0.02, omega=0.25),
               dict(condition="2", static_margin=0.30, sigma=0.08, omega=0.40),
               dict(condition="2", static_margin=0.10, sigma=0.03, omega=0.20)],
    "ex16-2": [dict(condition="5"), dict(condition="9"), dict(condition="10"), dict(condition="7")],
    "ex16-3": [dict(condition="2", amplitude_deg=8.0, duration=1.0),
               dict(condition="2", amplitude_deg=6.0, duration=1.5),
               dict(condition="5", amplitude_deg=4.0, duration=1.0),
               dict(condition="2", amplitude_deg=10.0, duration=0.5)],
    "ex16-4": [dict(aircraft="navion", condition="1", cm_alpha_factor=1.0),
               dict(aircraft="navion", condition="1", cm_alpha_factor=0.8),
               dict(aircraft="navion", condition="1", cm_alpha_factor=1.25),
               dict(aircraft="navion", condition="1", cm_alpha_factor=0.9)],
    "ex16-5": [dict(condition="2", amplitude_deg=5.0), dict(condition="2", amplitude_deg=3.0),
               dict(condition="2", amplitude_deg=4.0), dict(condition="2", amplitude_deg=6.0)],
    "ex16-6": [dict(condition="2"), dict(condition="5"), dict(condition="9"), dict(condition="10")],
    "ex16-7": [dict(condition="2"), dict(condition="5"), dict(condition="9"), dict(condition="10")],
    "ex16-8": [dict(condition="2", aileron_deg=1.0, aileron_s=2.0, rudder_deg=1.0),
               dict(condition="2", aileron_deg=2.0, aileron_s=1.0, rudder_deg=0.5),
               dict(condition="2", aileron_deg=1.5, aileron_s=3.0, rudder_deg=2.0),
               dict(condition="2", aileron_deg=0.5, aileron_s=2.0, rudder_deg=1.5)],
}

# The time grids the exercises prescribe (the answers' arrays are sampled on them).
T_SP = np.linspace(0.0, 10.0, 201)
T_PH = np.linspace(0.0, 400.0, 201)
T_DOUBLET = np.round(np.arange(0.0, 60.0 + 1e-9, 0.025), 3)
T_LAT = np.round(np.arange(0.0, 60.0 + 1e-9, 0.1), 1)
T_RELEASE = 5.0


def variant_index(exercise: str, student_id: str) -> int:
    """The documented rule: variant 0 for an empty id or ``"default"``; otherwise
    1 + (first 8 hex digits of sha256("<exercise>:<id, stripped, lower case>") mod (n - 1)),
    so every student gets one of the non-default variants, reproducibly."""
    if exercise not in VARIANTS:
        raise KeyError(f"unknown exercise {exercise!r}; known: {', '.join(EXERCISES)}")
    sid = str(student_id).strip().lower()
    if sid in ("", "default"):
        return 0
    n = len(VARIANTS[exercise])
    h = int(hashlib.sha256(f"{exercise}:{sid}".encode()).hexdigest()[:8], 16)
    return 1 + h % (n - 1)


def variant(exercise: str, student_id: str = "") -> dict:
    """The parameters of the student's variant (a copy; ``index`` says which one)."""
    k = variant_index(exercise, student_id)
    return dict(VARIANTS[exercise][k], index=k)


# --- references ---------------------------------------------------------------------------

def _b747(cid):
    from ..data import load_aircraft

    return load_aircraft("b747").condition(cid)


def _lon(fc):
    from ..linear.analysis import longitudinal_analysis
    from ..linear.modes import modes_by_name

    d, A, B, modes = longitudinal_analysis(fc)
    return d, A, B, modes_by_name(modes)


def _char(lam):
    from ..linear.modes import characteristics

    return characteristics((complex(lam), complex(lam).conjugate()))


def _left_chi(A, lam, T):
    """Left eigenvector of A for lam (row of V^-1), put through the same scaling."""
    w, V = np.linalg.eig(A)
    k = int(np.argmin(np.abs(w - lam)))
    y = np.linalg.inv(V)[k]
    v = T @ y
    return v / v[-1]


def _ref_1(v):
    from ..linear.models import scaling_matrix_lon
    from ..linear.modes import normalized_eigenvector

    fc = _b747(v["condition"]).with_static_margin(v["static_margin"])
    d, A, B, mb = _lon(fc)
    T = scaling_matrix_lon(fc.U0, fc.cbar)
    r = dict(A_lon=A)
    wrong = {}
    for s, name in (("sp", "short_period"), ("ph", "phugoid")):
        m = mb[name]
        r.update({f"zeta_{s}": m.zeta, f"omega_n_{s}": m.omega_n, f"T_{s}": m.period, f"t_half_{s}": m.t_half})
        chi = normalized_eigenvector(m.eigenvector, T)
        r[f"chi_{s}"] = chi
        r[f"phase_{s}_deg"] = np.degrees(np.angle(chi))
        wrong[f"chi_{s}"] = {"left": _left_chi(A, m.eigenvalue, T), "conjugate": chi.conjugate()}
    for s, o in (("sp", "ph"), ("ph", "sp")):
        for q in ("zeta", "omega_n", "T", "t_half"):
            wrong[f"{q}_{s}"] = {"other_mode": r[f"{q}_{o}"]}
    c = _char(complex(v["sigma"], v["omega"]))
    r.update(zeta_unstable=c["zeta"], omega_n_unstable=c["omega_n"], t_double_unstable=c["t_double"])
    wrong["zeta_unstable"] = {"sign_lost": -c["zeta"]}
    wrong["omega_n_unstable"] = {"sign_lost": -c["omega_n"]}
    for s in ("sp", "ph"):
        wrong[f"phase_{s}_deg"] = {"radians": np.angle(r[f"chi_{s}"])}
    return r, wrong, dict(A=A)


def _ref_2(v):
    fc = _b747(v["condition"])
    _, A, _, mb = _lon(fc)  # mb: the modes, identified from A's eigenvectors
    w, V = np.linalg.eig(A)  # the eigenvalues, and the left eigenvectors the self-checks project on
    r = dict(eigenvalues=w)
    extra = dict(A=A, w=w, W=np.linalg.inv(V),
                 sp=np.array([complex(e) for e in mb["short_period"].eigenvalues]),
                 ph=np.array([complex(e) for e in (mb["phugoid"] if "phugoid" in mb else mb["phugoid_real"]).eigenvalues]))
    return r, {}, extra


def _doublet(v):
    a, dur = v["amplitude_deg"], v["duration"]
    return [0, 4.99, 5, 5 + dur, 5.01 + dur, 14.99, 15, 15 + dur, 15.01 + dur, 300], [0, 0, -a, -a, 0, 0, a, a, 0, 0]


def _ref_3(v):
    from ..linear import responses
    from ..linear.models import longitudinal_system

    fc = _b747(v["condition"])
    d, A, B, mb = _lon(fc)
    t = T_DOUBLET
    de = np.radians(responses.piecewise_linear(t, *_doublet(v)))
    _, x = responses.forced_response(longitudinal_system(d, name="hw_ex16_3"), t, np.vstack([np.zeros_like(t), de]))
    first = t <= 15.0
    alpha = np.degrees(x[1] / fc.U0)
    r = dict(delta_e=de, x=x, peak_alpha_deg=float(alpha[first].max()),
             peak_q_deg_s=float(np.degrees(x[2][first]).max()), theta_15_deg=float(np.degrees(x[3][t == 15.0][0])))
    wrong = dict(x={"degrees": x * (180 / math.pi)}, delta_e={"degrees": np.degrees(de)},
                 peak_alpha_deg={"degrees": r["peak_alpha_deg"] * 180 / math.pi,
                                 "radians": r["peak_alpha_deg"] * math.pi / 180},
                 peak_q_deg_s={"degrees": r["peak_q_deg_s"] * 180 / math.pi,
                               "radians": r["peak_q_deg_s"] * math.pi / 180},
                 theta_15_deg={"degrees": r["theta_15_deg"] * 180 / math.pi,
                               "radians": r["theta_15_deg"] * math.pi / 180})
    return r, wrong, {}


def _ref_4(v):
    from ..data import load_aircraft

    fc0 = load_aircraft(v["aircraft"]).condition(v["condition"])
    fc = fc0.with_coefficients(CM_alpha=fc0.coefficient("CM_alpha") * v["cm_alpha_factor"])
    d, A, B, mb = _lon(fc)
    r = dict(A_lon=A)
    for s, name in (("sp", "short_period"), ("ph", "phugoid")):
        m = mb[name]
        r.update({f"zeta_{s}": m.zeta, f"omega_n_{s}": m.omega_n, f"T_{s}": m.period, f"t_half_{s}": m.t_half})
    wrong = {}
    for s, o in (("sp", "ph"), ("ph", "sp")):
        for q in ("zeta", "omega_n", "T", "t_half"):
            wrong[f"{q}_{s}"] = {"other_mode": r[f"{q}_{o}"]}
    return r, wrong, {}


def _ref_5(v):
    from ..linear import responses
    from ..nonlinear.longitudinal import LongitudinalModel, to_linear_states

    fc = _b747(v["condition"])
    amp = math.radians(v["amplitude_deg"])
    law = ([0.0, 1.0, 1.0, 3.0, 3.0, 5.0, 5.0, 1e4], [0, 0, -amp, -amp, amp, amp, 0, 0])
    model = LongitudinalModel.from_condition(fc, density="constant")
    trim = model.trim()
    t = np.linspace(0.0, 120.0, 601)
    res = model.simulate(trim, t, elevator=lambda s: float(responses.piecewise_linear(s, *law)),
                         breakpoints=(1.0, 3.0, T_RELEASE))
    y0 = to_linear_states(trim, res.at(T_RELEASE))
    d, A, B, mb = _lon(fc)
    nl = res.perturbations(trim)
    r = dict(y_release=y0, dx_release=(res.at(T_RELEASE) - trim.x)[:4], trim_alpha_deg=math.degrees(trim.alpha),
             trim_delta_e_deg=math.degrees(trim.delta_e), nl_peak_dV=float(np.abs(nl[0]).max()))
    wrong = dict(dx_release={"degrees": (res.at(T_RELEASE) - trim.x)[:4] * np.array([1, 180 / math.pi, 180 / math.pi,
                                                                                    180 / math.pi])})
    return r, wrong, dict(A=A)


def _ref_6(v):
    from ..linear import approximations as approx

    fc = _b747(v["condition"])
    d, A, B, mb = _lon(fc)
    a, co = approx.short_period(d), approx.short_period_coarse(d)
    sp = mb["short_period"]
    r = dict(zeta_sp=sp.zeta, omega_n_sp=sp.omega_n, zeta_sp_217=a.zeta, omega_n_sp_217=a.omega_n,
             zeta_sp_218=co.zeta, omega_n_sp_218=co.omega_n)
    # the misprinted 16.217a (M_w U0 in place of M_wdot U0)
    wrong = dict(zeta_sp_217={"misprint": -(d.Zw + d.Mq + d.Mw * d.U0) / (2 * a.omega_n)})
    return r, wrong, {}


def _ref_7(v):
    from ..linear import approximations as approx

    fc = _b747(v["condition"])
    d, A, B, mb = _lon(fc)
    ph = mb["phugoid"]
    p, la = approx.phugoid(d), approx.lanchester(fc)
    r = dict(zeta_ph=ph.zeta, omega_n_ph=ph.omega_n, zeta_ph_222=p.zeta, omega_n_ph_222=p.omega_n,
             zeta_lanchester=la.zeta, omega_n_lanchester=la.omega_n)
    wrong = dict(zeta_ph={"other_mode": mb["short_period"].zeta}, omega_n_ph={"other_mode": mb["short_period"].omega_n})
    return r, wrong, {}


def _ref_8(v):
    import control

    from ..linear import responses
    from ..linear.analysis import lateral_analysis
    from ..linear.models import lateral_system
    from ..linear.modes import modes_by_name

    fc = _b747(v["condition"])
    d, A, B, modes = lateral_analysis(fc)
    ml = modes_by_name(modes)
    t = T_LAT
    sys = lateral_system(d, name="hw_ex16_8")
    u = np.vstack([responses.pulse(t, math.radians(v["aileron_deg"]), 0.0, v["aileron_s"]), np.zeros_like(t)])
    _, xa = responses.forced_response(sys, t, u)
    steady = control.dcgain(sys)[:, 1] * math.radians(v["rudder_deg"])
    dr = ml["dutch_roll"]
    r = dict(A_ld=A, B_ld=B, lambda_roll=ml["roll"].eigenvalue.real, lambda_spiral=ml["spiral"].eigenvalue.real,
             zeta_dr=dr.zeta, omega_n_dr=dr.omega_n, T_dr=dr.period, x_aileron=xa,
             phi_ss_rudder_deg=math.degrees(steady[3]), beta_ss_rudder_deg=math.degrees(steady[1]))
    wrong = dict(x_aileron={"degrees": xa * 180 / math.pi},
                 phi_ss_rudder_deg={"radians": steady[3], "degrees": math.degrees(steady[3]) * 180 / math.pi},
                 beta_ss_rudder_deg={"radians": steady[1], "degrees": math.degrees(steady[1]) * 180 / math.pi},
                 lambda_roll={"other_mode": ml["spiral"].eigenvalue.real},
                 lambda_spiral={"other_mode": ml["roll"].eigenvalue.real})
    return r, wrong, {}


_REFERENCES = {"ex16-1": _ref_1, "ex16-2": _ref_2, "ex16-3": _ref_3, "ex16-4": _ref_4, "ex16-5": _ref_5,
               "ex16-6": _ref_6, "ex16-7": _ref_7, "ex16-8": _ref_8}


def reference(exercise: str, student_id: str = ""):
    """(references, likely wrong answers by mistake, extra data) for the student's variant.

    For instructors and the grader; the exercises forbid calling it."""
    return _REFERENCES[exercise](variant(exercise, student_id))


# --- the checks ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Answer:
    """An answer variable: its shape ((), (4,), (4, 4), ...; None = any length), tolerances."""

    shape: tuple | None = ()
    rtol: float = 1e-3
    atol: float = 1e-9
    complex: bool = False
    unit: str = ""
    note: str = ""


def _a(shape=(), rtol=1e-3, atol=1e-9, unit="", complex=False, note=""):
    return Answer(shape, rtol, atol, complex, unit, note)


ANSWERS: dict[str, dict[str, Answer]] = {
    "ex16-1": {"A_lon": _a((4, 4), 1e-4, 1e-9), "zeta_sp": _a(), "omega_n_sp": _a(unit="1/s"), "T_sp": _a(unit="s"),
               "t_half_sp": _a(unit="s"), "zeta_ph": _a(), "omega_n_ph": _a(unit="1/s"), "T_ph": _a(unit="s"),
               "t_half_ph": _a(unit="s"), "chi_sp": _a((4,), 1e-3, 1e-6, complex=True),
               "chi_ph": _a((4,), 1e-3, 1e-6, complex=True), "phase_sp_deg": _a((4,), 1e-3, 0.05, "deg"),
               "phase_ph_deg": _a((4,), 1e-3, 0.05, "deg"), "zeta_unstable": _a(),
               "omega_n_unstable": _a(unit="1/s"), "t_double_unstable": _a(unit="s")},
    "ex16-2": {"eigenvalues": _a((4,), 1e-4, 1e-9, complex=True), "x0_sp": _a((4,)), "x0_ph": _a((4,)),
               "x_sp": _a((4, len(T_SP)), 1e-3, 1e-6), "x_ph": _a((4, len(T_PH)), 1e-3, 1e-6)},
    "ex16-3": {"delta_e": _a((len(T_DOUBLET),), 1e-6, 1e-9, "rad"), "x": _a((4, len(T_DOUBLET)), 1e-3, 1e-5),
               "peak_alpha_deg": _a(unit="deg"), "peak_q_deg_s": _a(unit="deg/s"), "theta_15_deg": _a(unit="deg")},
    "ex16-4": {"A_lon": _a((4, 4), 1e-4, 1e-9), "zeta_sp": _a(), "omega_n_sp": _a(unit="1/s"), "T_sp": _a(unit="s"),
               "t_half_sp": _a(unit="s"), "zeta_ph": _a(), "omega_n_ph": _a(unit="1/s"), "T_ph": _a(unit="s"),
               "t_half_ph": _a(unit="s")},
    "ex16-5": {"trim_alpha_deg": _a(rtol=1e-3, atol=1e-4, unit="deg"),
               "trim_delta_e_deg": _a(rtol=1e-3, atol=1e-4, unit="deg"),
               "dx_release": _a((4,), 1e-3, 1e-6), "y_release": _a((4,), 1e-3, 1e-6),
               "nl_peak_dV": _a(rtol=1e-3, unit="m/s")},
    "ex16-6": {k: _a(unit="1/s" if k.startswith("omega") else "") for k in
               ("zeta_sp", "omega_n_sp", "zeta_sp_217", "omega_n_sp_217", "zeta_sp_218", "omega_n_sp_218")},
    "ex16-7": {k: _a(unit="1/s" if k.startswith("omega") else "") for k in
               ("zeta_ph", "omega_n_ph", "zeta_ph_222", "omega_n_ph_222", "zeta_lanchester", "omega_n_lanchester")},
    "ex16-8": {"A_ld": _a((4, 4), 1e-4, 1e-9), "B_ld": _a((4, 2), 1e-4, 1e-9), "lambda_roll": _a(unit="1/s"),
               "lambda_spiral": _a(unit="1/s"), "zeta_dr": _a(), "omega_n_dr": _a(unit="1/s"), "T_dr": _a(unit="s"),
               "x_aileron": _a((4, len(T_LAT)), 1e-3, 1e-7), "phi_ss_rudder_deg": _a(unit="deg"),
               "beta_ss_rudder_deg": _a(unit="deg")},
}

HINTS = {
    "other_mode": "this is the value of the other mode: were the modes picked by the position in which "
                  "numpy/LAPACK returns the eigenvalues? That order is arbitrary; identify each mode by its "
                  "frequency or eigenvector (the short period is the fast, incidence-dominated pair).",
    "sign_lost": "the sign is lost: zeta = sqrt(1/(1+(omega/sigma)^2)) (the source's listing) is |sigma|/|lambda|; "
                 "for sigma > 0 zeta = -sigma/|lambda| is negative and omega_n = |lambda| stays positive.",
    "left": "this is the left eigenvector (a row of inv(V)); the phasors and modal responses use the right "
            "eigenvector, the column of V returned by numpy.linalg.eig.",
    "conjugate": "this is the eigenvector of the conjugate eigenvalue sigma - j omega; take the one with "
                 "positive imaginary part.",
    "degrees": "too large by 180/pi: a value in degrees was used where radians belong "
               "(numpy, control and the model work in radians; convert with numpy.radians).",
    "radians": "too small by 180/pi: the value is in radians where degrees were asked (numpy.degrees).",
    "misprint": "this is the misprinted 16.217a (M_w U0 in place of M_wdot U0); the trace of 16.215 needs M_wdot U0.",
}


def _fmt(x):
    x = np.asarray(x)
    if x.ndim == 0:
        return f"{complex(x):.6g}" if np.iscomplexobj(x) else f"{float(x):.6g}"
    with np.printoptions(precision=5, threshold=12, edgeitems=2, linewidth=100):
        return np.array2string(x, separator=", ")


class CheckFailure(AssertionError):
    """A self-check that failed; its message says what is wrong."""


@dataclass
class Checker:
    """Compares answers with the references of one exercise for one student's variant.

    ``check("zeta_sp", zeta_sp)`` raises :class:`CheckFailure` with a message, or returns a
    one-line confirmation. ``check.points`` is not used: the notebook's test cells carry them.
    """

    exercise: str
    student_id: str = ""
    _cache: tuple = field(default=None, repr=False)

    @property
    def variant(self) -> dict:
        return variant(self.exercise, self.student_id)

    def _refs(self):
        if self._cache is None:
            self._cache = reference(self.exercise, self.student_id)
        return self._cache

    def _value(self, name, value):
        spec = ANSWERS[self.exercise][name]
        if value is Ellipsis or value is None:
            raise CheckFailure(f"{name}: not answered yet (it is still `...`).")
        try:
            arr = np.asarray(value, dtype=complex if spec.complex else float)
        except (TypeError, ValueError):
            try:
                np.asarray(value, dtype=complex)
            except (TypeError, ValueError):
                raise CheckFailure(f"{name}: expected a number or an array of numbers, found {type(value).__name__}.") from None
            raise CheckFailure(f"{name}: expected a real value, found a complex one ({_fmt(value)}); "
                               "take .real or abs() as the statement asks.") from None
        if spec.shape is not None and arr.shape != spec.shape:
            raise CheckFailure(f"{name}: expected shape {spec.shape}, found {arr.shape}.")
        if not np.all(np.isfinite(arr)):
            raise CheckFailure(f"{name}: contains NaN or inf.")
        return spec, arr

    def __call__(self, name: str, value, *, reference=None) -> str:
        if name not in ANSWERS[self.exercise]:
            raise KeyError(f"{self.exercise} has no answer {name!r}")
        spec, arr = self._value(name, value)
        refs, wrong, _ = self._refs()
        ref = np.asarray(refs[name] if reference is None else reference)
        unit = f" {spec.unit}" if spec.unit else ""
        tol = f"relative tolerance {spec.rtol:g}" + (f" (absolute {spec.atol:g}{unit})" if spec.atol > 1e-9 else "")
        if np.allclose(arr, ref, rtol=spec.rtol, atol=spec.atol):
            return f"{name}: ok (within {tol})"
        for key, alt in wrong.get(name, {}).items():
            if np.allclose(arr, np.asarray(alt), rtol=spec.rtol, atol=spec.atol):
                raise CheckFailure(f"{name}: found {_fmt(arr)}{unit}, which is not within {tol} of the right "
                                   f"value. Hint: {HINTS[key]}")
        raise CheckFailure(f"{name}: found {_fmt(arr)}{unit}, which is not within {tol} of the right value."
                           + (f" {spec.note}" if spec.note else ""))

    # checks of relations rather than values (the deliverables behind the figures)

    def modal_start(self, name: str, x0, mode: str) -> str:
        """ex16-2: x0 lies in the real eigenspace of ``mode`` ("sp" or "ph") and nowhere else."""
        _, arr = self._value(name, x0)
        _, _, extra = self._refs()
        own = np.isin(np.round(extra["w"], 10), np.round(extra[mode], 10))
        proj = extra["W"] @ arr
        if np.abs(proj[own]).max() == 0:
            raise CheckFailure(f"{name}: found {_fmt(arr)}, which does not excite the mode at all.")
        share = float(np.abs(proj[~own]).max() / np.abs(proj[own]).max())
        if share > 1e-6:
            other = "sp" if mode == "ph" else "ph"
            own_o = np.isin(np.round(extra["w"], 10), np.round(extra[other], 10))
            hint = ""
            if np.abs(proj[~own_o]).max() <= 1e-6 * np.abs(proj[own_o]).max():
                hint = " Hint: " + HINTS["other_mode"]
            raise CheckFailure(f"{name}: found {_fmt(arr)}; its share of the other modes is {share:.2e}, "
                               f"above the tolerance 1e-6: it is not a pure modal start "
                               f"(take the real part of the mode's right eigenvector).{hint}")
        return f"{name}: ok (other modes' share {share:.1e} <= 1e-6)"

    def same_set(self, name: str, values) -> str:
        """ex16-2: the eigenvalues in any order (both sides sorted before comparing)."""
        _, arr = self._value(name, values)
        ref = np.sort_complex(np.asarray(self._refs()[0][name]))
        return self(name, np.sort_complex(arr), reference=ref)

    def free_response(self, name: str, x, x0, t) -> str:
        """ex16-2: x is e^{At} x0 on the grid t (the data behind the modal-response figure)."""
        _, x0a = self._value(name.replace("x_", "x0_"), x0)
        _, _, extra = self._refs()
        from scipy.linalg import expm

        A = extra["A"]
        ref = np.column_stack([expm(A * tk) @ x0a for tk in np.asarray(t, dtype=float)])
        return self(name, x, reference=ref)

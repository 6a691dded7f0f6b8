"""What-if variants of a flight condition: other coefficients, another CG, a bigger tail.

:class:`Variants` is mixed into :class:`smallpert.data.aircraft.FlightCondition`, so a chapter
writes ``fc.with_static_margin(0.10)`` or ``fc.with_tail_volume(1.3)``; every variant is a new
frozen condition, the loaded one is never changed.
"""

from __future__ import annotations

import numbers
from dataclasses import fields, replace
from types import MappingProxyType

from ..errors import DataError, ModelError, UnknownNameError
from .coefficients import COEFFICIENTS

__all__ = ["Variants"]


class Variants:
    """Methods that derive a modified copy of a flight condition (a frozen dataclass with
    ``coefficients``, ``coefficient()``, ``require()``, ``file`` and ``id``)."""

    def with_coefficients(self, **changes: float):
        """A copy with some coefficients replaced, e.g. for a parameter sweep."""
        unknown = sorted(set(changes) - set(COEFFICIENTS))
        if unknown:
            raise UnknownNameError(f"unknown coefficient(s) {unknown}; known: {', '.join(COEFFICIENTS)}")
        merged = dict(self.coefficients)
        for k, v in changes.items():
            if isinstance(v, bool) or not isinstance(v, numbers.Real):
                raise DataError(f"must be a number, got {v!r}", file=self.file, condition=self.id,
                                field=f"coefficients.{k}")
        merged.update({k: float(v) for k, v in changes.items()})
        return replace(self, coefficients=MappingProxyType(dict(sorted(merged.items()))))

    def with_static_margin(self, sm: float):
        """The same condition with the CG moved to static margin ``sm``: as the source's
        listing does (Exercise 16.1), C_M_alpha = C_M_alpha,0 * SM / SM_0 with the lift
        gradient unchanged (C_M_alpha = -SM C_L_alpha would hold exactly for a rigid
        aircraft whose moment reference is the CG)."""
        sm0 = self.require("static_margin")
        if sm0 == 0:
            raise DataError("reference static margin is zero: cannot scale C_M_alpha",
                            file=self.file, condition=self.id, field="static_margin")
        scaled = self.with_coefficients(CM_alpha=self.coefficient("CM_alpha") * sm / sm0)
        return replace(scaled, static_margin=float(sm))

    def with_tail_volume(self, factor: float, *, downwash_gradient: float = 0.4, K: float = 1.1):
        """The same condition with the horizontal tail area (so the tail volume V_H) scaled by
        ``factor`` at fixed tail arm, for Figure 16.23.

        The tail terms follow 16.184, 16.187 and 16.191: C_L_q, C_M_q, C_L_alphadot,
        C_M_alphadot, C_L_de and C_M_de are proportional to V_H. The static terms have a
        wing-body part that does not change and a tail part,
        dC_L_alpha,H = eta (S_H/S) C_L_alpha,H (1 - de/dalpha) and
        dC_M_alpha,H = -eta V_H C_L_alpha,H (1 - de/dalpha). The data do not split them, so
        we infer eta V_H C_L_alpha,H = C_L_q / 2 (16.187) and l_H/cbar = -C_M_q / (K C_L_q)
        from the data, and *assume* the downwash gradient (``downwash_gradient``) and K
        (the source's typical 1.1)."""
        if not factor >= 0:
            raise ModelError(f"the tail-volume factor must be >= 0, got {factor!r}")
        c = self.coefficient
        if c("CL_q") == 0 or c("CM_q") == 0:
            raise DataError("C_L_q and C_M_q must be nonzero to infer the tail's arm (16.187)",
                            file=self.file, condition=self.id, field="coefficients.CL_q")
        eta_VH_CLaH = c("CL_q") / 2.0
        lH_over_c = -c("CM_q") / (K * c("CL_q"))
        dCLa_tail = eta_VH_CLaH / lH_over_c * (1.0 - downwash_gradient)
        dCMa_tail = -eta_VH_CLaH * (1.0 - downwash_gradient)
        changes = {k: c(k) * factor for k in ("CL_q", "CM_q", "CL_alphadot", "CM_alphadot", "CL_de", "CM_de")}
        changes["CL_alpha"] = c("CL_alpha") + (factor - 1.0) * dCLa_tail
        changes["CM_alpha"] = c("CM_alpha") + (factor - 1.0) * dCMa_tail
        return self.with_coefficients(**changes)

    def with_values(self, **changes):
        """A copy with condition attributes replaced (``m``, ``Iyy``, ``static_margin``, ...),
        checked as a loaded condition is (``FlightCondition.__post_init__``)."""
        unknown = sorted(set(changes) - {f.name for f in fields(self)})
        if unknown:
            raise UnknownNameError(f"unknown condition attribute(s) {unknown}")
        return replace(self, **changes)

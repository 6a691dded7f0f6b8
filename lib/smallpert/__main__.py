"""Command line: ``python -m smallpert modes AIRCRAFT [--condition ID] [--axis lon|lat] [--json]``.

AIRCRAFT is a name under ``data/aircraft/`` or a path to a TOML file. Bad input (a bad
argument, a malformed file, a condition whose model cannot be formed or whose results are
not finite) prints one message on stderr naming the file, the condition and the field, and
exits with status 2, no traceback; with ``--json`` stdout then holds an error object,
``{"error": {"message": ..., "file": ..., "condition": ..., "field": ...}}``. A reader that
stops early (``... | head``) ends the output quietly, with status 141 as after SIGPIPE.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import warnings

BROKEN_PIPE = 128 + 13  # the status of a process ended by SIGPIPE, as shells report it


class _UsageError(Exception):
    """A bad command line (argparse would print usage and exit)."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        usage = " ".join(self.format_usage().split()).removeprefix("usage: ")
        raise _UsageError(f"{message} (usage: {usage})")


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="python -m smallpert", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    p = sub.add_parser("modes", help="eigenvalues and mode characteristics of one aircraft")
    p.add_argument("aircraft", help="name under data/aircraft/ or path to a TOML file")
    p.add_argument("--condition", help="condition id (default: every condition)")
    p.add_argument("--axis", choices=("lon", "lat"), default="lon")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    return parser


def _fmt(x, spec=".4f"):
    return "-" if x is None else format(x, spec)


def _human(aircraft, fc, axis, modes) -> str:
    lines = [f"{aircraft.name}, condition {fc.id} ({fc.label}), axis {axis}",
             f"{'mode':<18} {'eigenvalue(s) (1/s)':<34} {'zeta':>8} {'omega_n':>8} {'T (s)':>8} "
             f"{'t1/2 (s)':>9} {'t2x (s)':>9} {'N1/2':>7}"]
    for m in modes:
        if m.oscillatory:
            lam = m.eigenvalue
            evs = f"{lam.real:.4f} +- j{abs(lam.imag):.4f}"
        else:
            evs = ", ".join(f"{complex(e).real:.4f}" for e in m.eigenvalues)
        lines.append(f"{m.name:<18} {evs:<34} {_fmt(m.zeta):>8} {_fmt(m.omega_n):>8} {_fmt(m.period, '.2f'):>8} "
                     f"{_fmt(m.t_half, '.2f'):>9} {_fmt(m.t_double, '.2f'):>9} {_fmt(m.n_half, '.3f'):>7}")
    return "\n".join(lines)


def _not_finite(doc) -> str | None:
    """The first figure of a mode's JSON form that is NaN or infinite (its name), else None."""
    for key, value in doc.items():
        values = [x for pair in value for x in pair] if key == "eigenvalues" else [value]
        if any(isinstance(x, float) and not math.isfinite(x) for x in values):
            return key
    return None


def _analyse(fc, axis: str):
    """The modes of condition ``fc`` on ``axis``; every failure as a DataError naming the
    file and the condition."""
    from .errors import DataError, SmallpertError
    from .linear.analysis import (
        modes_of,  # the analysis pulls numpy, scipy (~1 s): `--help` and bad arguments answer without
    )

    try:
        modes = modes_of(fc, axis)
    except DataError as exc:
        if exc.condition is not None:
            raise
        raise DataError(f"axis {axis}: {exc.reason}", file=fc.file, condition=fc.id, field=exc.field) from None
    except (SmallpertError, ArithmeticError, RuntimeWarning) as exc:  # overflow warnings are errors here
        raise DataError(f"axis {axis}: the model of this condition cannot be analysed: {exc}",
                        file=fc.file, condition=fc.id) from None
    for m in modes:
        bad = _not_finite(m.as_json())
        if bad is not None:
            raise DataError(f"axis {axis}: the {m.name} mode has a non-finite {bad} (the data's magnitudes "
                            "are outside what the model can represent)", file=fc.file, condition=fc.id)
    return modes


def _fail(exc, as_json: bool) -> int:
    message = str(exc)
    try:
        print(f"smallpert: error: {message}", file=sys.stderr)
        sys.stderr.flush()
    except BrokenPipeError:  # nobody reads stderr any more: the exit status still says 2
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stderr.fileno())
    if as_json:
        where = {k: getattr(exc, k, None) for k in ("file", "condition", "field")}
        _emit(json.dumps({"error": {"message": message, **where}}, indent=2))  # still status 2
    return 2


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else [str(a) for a in argv]
    as_json = "--json" in argv
    try:
        args = _parser().parse_args(argv)
    except _UsageError as exc:
        return _fail(exc, as_json)

    from .data import load_aircraft  # pint (~0.3 s) only once the arguments parse
    from .errors import SmallpertError

    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)  # an overflow is refused, never printed as a warning
        try:
            aircraft = load_aircraft(args.aircraft)
            ids = [args.condition] if args.condition is not None else aircraft.condition_ids
            results = [(fc, _analyse(fc, args.axis)) for fc in map(aircraft.condition, ids)]
        except SmallpertError as exc:
            return _fail(exc, as_json)
    if args.json:
        docs = [{"aircraft": aircraft.name, "condition": fc.id, "axis": args.axis,
                 "modes": [m.as_json() for m in modes]} for fc, modes in results]
        return _emit(json.dumps(docs[0] if args.condition is not None else docs, indent=2, allow_nan=False))
    return _emit("\n\n".join(_human(aircraft, fc, args.axis, modes) for fc, modes in results))


def _emit(text: str) -> int:
    """Print ``text``; 0, or BROKEN_PIPE without a traceback if the reader has gone."""
    try:
        print(text)
        sys.stdout.flush()
    except BrokenPipeError:
        # Python's documented recipe (signal module, "Note on SIGPIPE"): stdout goes to
        # /dev/null, so that the interpreter's own flush at exit does not fail again
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return BROKEN_PIPE
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Bad input never crashes: every malformed file or argument gives exit status 2 and one line
on stderr naming the file, the condition and the field (an error object on stdout with
``--json``), never a traceback, a hang, NaN or inf.

The malformed files are generated from the real data files (a copy of data/aircraft/b747.toml
with one line changed, ...), so the cases follow the files' format. They run the command
line in-process (``main(argv)``), which keeps the 150-odd cases fast; two run as real
processes: the exit status of a quantity pint would take forever to evaluate, and a FIFO.
"""

import io
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import tomllib
import warnings
from contextlib import redirect_stderr, redirect_stdout

import pytest
from hypothesis import event, given
from hypothesis import strategies as st
from smallpert.__main__ import main
from smallpert.data import load_printed
from smallpert.errors import DataError
from smallpert.linear import flying_qualities as fq
from smallpert.paths import data_dir

AIRCRAFT = data_dir() / "aircraft"
B747 = (AIRCRAFT / "b747.toml").read_text(encoding="utf-8")
NAVION = (AIRCRAFT / "navion.toml").read_text(encoding="utf-8")
SPEC = (data_dir() / "specs" / "mil_f_8785c.toml").read_text(encoding="utf-8")
PRINTED = (data_dir() / "printed" / "b747.toml").read_text(encoding="utf-8")
C2 = "conditions.2"


def _lines_of(text, section):
    """Index range [start, end) of the lines of table ``[section]`` ("" is the top level)."""
    lines = text.splitlines()
    if not section:
        end = next((i for i, s in enumerate(lines) if s.startswith("[")), len(lines))
        return lines, 0, end
    start = lines.index(f"[{section}]") + 1  # ValueError if the file no longer has the table
    end = next((i for i in range(start, len(lines)) if lines[i].startswith("[")), len(lines))
    return lines, start, end


def set_value(text, section, key, value):
    """``text`` with ``key = value`` in table ``[section]``: the key's line replaced if the
    table has one, else added as the table's first line."""
    lines, start, end = _lines_of(text, section)
    pattern = re.compile(rf"{re.escape(key)}\s*=")
    at = next((i for i in range(start, end) if pattern.match(lines[i])), None)
    if at is None:
        lines.insert(start, f"{key} = {value}")
    else:
        lines[at] = f"{key} = {value}"
    return "\n".join(lines) + "\n"


def drop_key(text, section, key):
    lines, start, end = _lines_of(text, section)
    pattern = re.compile(rf"{re.escape(key)}\s*=")
    at = next(i for i in range(start, end) if pattern.match(lines[i]))  # StopIteration: key gone
    del lines[at]
    return "\n".join(lines) + "\n"


def drop_table(text, section):
    """``text`` without table ``[section]`` (its header and its lines)."""
    lines, start, end = _lines_of(text, section)
    return "\n".join(lines[:start - 1] + lines[end:]) + "\n"


def rename_condition(text, old, new):
    assert f"[conditions.{old}]" in text
    return re.sub(rf"^\[conditions\.{re.escape(old)}(\]|\.)", rf"[conditions.{new}\1", text, flags=re.M)


# --- the cases: (id, file contents or argv, field named, condition named, text in the message) ----

def _unit(value: str) -> str:
    return value.split(maxsplit=1)[1]


def _generated_field_cases():
    """Six corruptions of every dimensional field of condition 2, of the geometry and of gravity."""
    raw = tomllib.loads(B747)
    fields = [(C2, k, v) for k, v in raw["conditions"]["2"].items()
              if isinstance(v, str) and k not in ("label", "flight_phase", "notes")]
    fields += [("geometry", k, v) for k, v in raw["geometry"].items()]
    fields += [("", "gravity", raw["gravity"])]
    assert len(fields) >= 12, fields
    for section, key, value in fields:
        unit = _unit(value)
        name = f"{section}.{key}" if section and section != C2 else key
        cond = "2" if section == C2 else None
        for tag, bad, needle in [
            ("arithmetic", f'"2*3 {unit}"', "a number followed by a unit"),
            ("power-tower", f'"9**9**9 {unit}"', "no arithmetic"),
            ("wrong-dimension", '"1 s"', "cannot be converted"),
            ("overflow", f'"1.7e308 {unit}"', ""),
            ("array", "[1, 2]", "got list"),
            ("nan", "nan", ""),
        ]:
            yield f"{name}-{tag}", set_value(B747, section, key, bad), name, cond, needle


def _zwdot_one():
    """C_L_alphadot giving Z_wdot = 1 (16.181: Z_wdot = -C_L_alphadot / 2 mu0): 1 - Z_wdot = 0."""
    from smallpert.data import load_aircraft

    mu0 = load_aircraft("b747").condition("2").mu0
    return set_value(B747, f"{C2}.coefficients", "CL_alphadot", f'"{-2.0 * mu0!r} 1/rad"')


DEEP_ARRAYS = "deep = " + "[" * 50_000 + "]" * 50_000 + "\n"
DEEP_TABLES = "deep = " + "{a = " * 3000 + "1" + "}" * 3000 + "\n"

FILE_CASES = [
    # the list: tracebacks before
    ("thrust-string", set_value(B747, C2, "thrust", '"oops"'), "thrust", "2", "must be a table"),
    ("thrust-array", set_value(B747, C2, "thrust", "[1, 2]"), "thrust", "2", "must be a table"),
    ("alternatives-string", set_value(B747, "conditions.5", "alternatives", '"oops"'), "alternatives", "5",
     "table of strings"),
    ("thrust-law-array", set_value(B747, "", "thrust_law", '["constant_thrust"]'), "thrust_law", None,
     "must be a thrust law"),
    ("thrust-law-table", set_value(B747, "", "thrust_law", "{eta = -2}"), "thrust_law", None, "must be a thrust law"),
    ("thrust-law-unknown", set_value(B747, "", "thrust_law", '"jet"'), "thrust_law", None, "unknown thrust law 'jet'"),
    ("key-5000-characters", set_value(B747, C2, "k" * 5000, "1"), "k" * 40 + "...", "2", "unknown field"),
    ("deep-array-value", set_value(B747, C2, "Iyy", "[" * 100 + "]" * 100), "Iyy", "2", "got list"),
    ("deep-array-choice", set_value(B747, C2, "flight_phase", "[" * 100 + "]" * 100), "flight_phase", "2",
     "got a list"),
    ("condition-id-superscript", rename_condition(B747, "2", '"²"'), "conditions.²", None, "condition id"),
    ("mach-1e200", set_value(B747, C2, "mach", "1e200"), "mach", "2", "plausible range"),
    ("airspeed-1e155", drop_key(set_value(B747, C2, "airspeed", '"1e155 ft/s"'), C2, "mach"), "airspeed", "2", ""),
    ("Ixz-1e160", set_value(B747, C2, "Ixz", '"1e160 slug*ft**2"'), "Ixz", "2", "plausible range"),
    ("cbar-1.7e308", set_value(B747, "geometry", "cbar", '"1.7e308 ft"'), "geometry.cbar", None, ""),
    ("weight-9**9**5", set_value(B747, C2, "weight", '"9**9**5 lbf"'), "weight", "2", "no arithmetic"),
    ("Zwdot-one", _zwdot_one, "coefficients.CL_alphadot", "2", "mass matrix is singular"),
    ("weight-1e-200", set_value(B747, C2, "weight", '"1e-200 lbf"'), "weight", "2", "plausible range"),
    ("kV-nan", set_value(B747, C2, "thrust", "{kV = nan}"), "thrust.kV", "2", "has no unit"),
    ("kV-wrong-unit", set_value(B747, C2, "thrust", '{kV = "3 m/s"}'), "thrust.kV", "2", "cannot be converted"),
    ("thrust-unknown-key", set_value(B747, C2, "thrust", "{CT = 0.1}"), "thrust.CT", "2", "unknown field"),
    # refused as non-physical or outside the model
    ("mach-1", set_value(B747, C2, "mach", "1.0"), "mach", "2", "below 1"),
    ("mach-1.5", set_value(B747, C2, "mach", "1.5"), "mach", "2", "subsonic"),
    ("mach-negative", set_value(B747, C2, "mach", "-0.2"), "mach", "2", "positive"),
    ("navion-airspeed-supersonic", set_value(NAVION, "conditions.1", "airspeed", '"2000 ft/s"'), "airspeed", "1",
     "Mach"),
    ("navion-airspeed-negative", set_value(NAVION, "conditions.1", "airspeed", '"-176 ft/s"'), "airspeed", "1",
     "positive"),
    ("inertia-triangle", set_value(B747, C2, "Izz", '"50e6 slug*ft**2"'), "Izz", "2", "triangle inequality"),
    ("inertia-Ixz-too-big", set_value(B747, C2, "Ixz", '"-30e6 slug*ft**2"'), "Ixz", "2", "Ixx*Izz <= Ixz^2"),
    ("inertia-Ixz-missing", drop_key(B747, C2, "Ixz"), "Ixz", "2", "go together"),
    ("Iyy-negative", set_value(B747, C2, "Iyy", '"-32.3e6 slug*ft**2"'), "Iyy", "2", "positive"),
    ("gamma0-95deg", set_value(B747, C2, "gamma0", '"95 deg"'), "gamma0", "2", "90 deg"),
    ("altitude-200km", set_value(B747, C2, "altitude", '"200 km"'), "altitude", "2", "ISA range"),
    ("mode-identification", set_value(B747, f"{C2}.coefficients", "CM_q", '"100 1/rad"'), None, "2",
     "cannot be analysed"),
    # structure
    ("missing-altitude", drop_key(B747, C2, "altitude"), "altitude", "2", "missing field"),
    ("missing-Iyy", drop_key(B747, C2, "Iyy"), "Iyy", "2", "missing field"),
    ("missing-S", drop_key(B747, "geometry", "S"), "geometry.S", None, "missing field"),
    ("missing-name", drop_key(B747, "", "name"), "name", None, "missing field"),
    ("missing-thrust-law", drop_key(B747, "", "thrust_law"), "thrust_law", None, "missing field"),
    ("mach-and-airspeed", set_value(B747, C2, "airspeed", '"85 m/s"'), "mach", "2", "exactly one"),
    ("neither-mach-nor-airspeed", drop_key(B747, C2, "mach"), "mach", "2", "exactly one"),
    ("weight-and-mass", set_value(B747, C2, "mass", '"255753 kg"'), "weight", "2", "exactly one"),
    ("unknown-top-level-key", set_value(B747, "", "wingspan", '"3 m"'), "wingspan", None, "unknown field"),
    ("unknown-condition-key", set_value(B747, C2, "speed", '"85 m/s"'), "speed", "2", "unknown field"),
    ("unknown-coefficient", set_value(B747, f"{C2}.coefficients", "CX_u", "0.1"), "coefficients.CX_u", "2",
     "unknown coefficient"),
    ("coefficient-with-unit", set_value(B747, f"{C2}.coefficients", "CL", '"1.1 m"'), "coefficients.CL", "2",
     "cannot be converted"),
    ("coefficient-inf", set_value(B747, f"{C2}.coefficients", "CL_alpha", "inf"), "coefficients.CL_alpha", "2",
     "not a finite number"),
    ("coefficient-huge-integer", set_value(B747, f"{C2}.coefficients", "CL", "9" * 400), "coefficients.CL", "2",
     "too large"),
    ("coefficient-text", set_value(B747, f"{C2}.coefficients", "CD", '"oops"'), "coefficients.CD", "2",
     "a number followed by a unit"),
    ("coefficient-boolean", set_value(B747, f"{C2}.coefficients", "CD", "true"), "coefficients.CD", "2", "boolean"),
    ("coefficients-not-a-table", set_value(drop_table(B747, f"{C2}.coefficients"), C2, "coefficients", "3"),
     "coefficients", "2", "must be a table"),
    ("flight-phase-D", set_value(B747, C2, "flight_phase", '"D"'), "flight_phase", "2", "flight-phase category"),
    ("flight-phase-array", set_value(B747, C2, "flight_phase", '["C"]'), "flight_phase", "2",
     "must be a flight-phase category"),
    ("airplane-class-V", set_value(B747, "", "airplane_class", '"V"'), "airplane_class", None, "airplane class"),
    ("label-number", set_value(B747, C2, "label", "5"), "label", "2", "non-empty string"),
    ("name-empty", set_value(B747, "", "name", '""'), "name", None, "non-empty string"),
    ("geometry-not-a-table", set_value(drop_table(B747, "geometry"), "", "geometry", "3"), "geometry", None,
     "must be a table"),
    ("conditions-empty", set_value(re.sub(r"^\[conditions\..*?(?=\Z)", "", B747, flags=re.M | re.S), "",
                                   "conditions", "{}"), "conditions", None, "non-empty"),
    ("gravity-negative", set_value(B747, "", "gravity", '"-9.81 m/s**2"'), "gravity", None, "positive"),
    ("gravity-1e-308-lat", set_value(B747, "", "gravity", '"1e-308 ft/s**2"'), "gravity", None, "plausible range"),
    # the file itself
    ("invalid-toml", B747 + "\nname = [\n", None, None, "not valid TOML"),
    ("empty", "", "name", None, "missing field"),
    ("binary", b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR" + bytes(range(256)), None, None, "binary file"),
    ("utf-16", B747.encode("utf-16"), None, None, "UTF-16"),
    ("latin-1", set_value(B747, C2, "label", '"approche, pente 3°"').encode("latin-1"), None, None, "not UTF-8"),
    ("bom", b"\xef\xbb\xbf" + B747.encode("utf-8"), None, None, "byte-order mark"),
    ("deep-arrays", DEEP_ARRAYS + B747, None, None, "nested too deeply"),
    ("deep-inline-tables", DEEP_TABLES + B747, None, None, "nested too deeply"),
    ("too-large", B747 + "#" * 2_000_000, None, None, "too large"),
]

ARG_CASES = [
    (["modes", "b747", "--condition", "3"], None, "unknown condition id '3'"),
    (["modes", "b747", "--condition", "²"], None, "unknown condition id '²'"),
    (["modes", "b747", "--condition", "2" * 5000], None, "unknown condition id"),
    (["modes", "b747", "--axis", "yaw"], None, "argument --axis"),
    (["modes"], None, "aircraft"),
    (["modes", "b747", "--bogus"], None, "unrecognized arguments: --bogus"),
    (["wobble", "b747"], None, "invalid choice: 'wobble'"),
    (["modes", "b777"], None, "no such aircraft file"),
    (["modes", "a" * 5000], None, "not a valid aircraft name"),
    (["modes", "a" * 5000 + ".toml"], None, "cannot open"),
    (["modes", ""], None, "not a valid aircraft name"),
    (["modes", "b7\x0047"], None, "not a valid aircraft name"),
    (["modes", "../aircraft/b747"], None, "no such aircraft file"),
    (["modes", "/dev/null"], "/dev/null", "not a regular file"),
]

CASES = [*_generated_field_cases(), *FILE_CASES]


def check_refused(cli, argv, *, field=None, condition=None, file=None, needle=""):
    code, out, err = cli(*[*argv, "--json"])
    assert code == 2, (code, err, out[:300])
    assert err.startswith("smallpert: error: ") and err.count("\n") == 1, err
    assert "Traceback" not in err and needle in err, err
    error = json.loads(out)["error"]  # valid JSON: an error object
    assert error["message"] in err
    if field is not None:
        assert f"field {field!r}" in err and error["field"] == field, err
    if condition is not None:
        assert f"condition {condition!r}" in err and error["condition"] == condition, err
    if file is not None:
        assert str(file)[:200] in err, err
    return err


def test_enough_cases():
    assert len(CASES) + len(ARG_CASES) + len(LIBRARY_CASES) >= 60
    assert len({c[0] for c in CASES}) == len(CASES)


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_malformed_aircraft_file(tmp_path, cli, case):
    name, content, field, condition, needle = case
    if callable(content):  # a case whose file needs the library: made when it runs, not at collection
        content = content()
    path = tmp_path / "plane.toml"
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8")
    axis = ["--axis", "lat"] if name.endswith("-lat") else []
    check_refused(cli, ["modes", str(path), *axis], field=field, condition=condition, file=path, needle=needle)


@pytest.mark.parametrize("argv, file, needle", ARG_CASES, ids=[repr(a[1:])[:40] for a, _, _ in ARG_CASES])
def test_bad_arguments(cli, argv, file, needle):
    check_refused(cli, argv, file=file, needle=needle)


@pytest.mark.parametrize("kind", ["directory", "fifo"])
def test_not_a_regular_file(tmp_path, cli, kind):
    path = tmp_path / "plane.toml"
    path.mkdir() if kind == "directory" else os.mkfifo(path)
    check_refused(cli, ["modes", str(path)], file=path, needle="not a regular file")


def test_human_output_of_an_error(tmp_path, cli):
    path = tmp_path / "plane.toml"
    path.write_text(set_value(B747, C2, "weight", '"9**9**9 lbf"'), encoding="utf-8")
    code, out, err = cli(*["modes", str(path)])
    assert code == 2 and out == ""
    assert err == (f"smallpert: error: file {path}, condition '2', field 'weight': cannot read '9**9**9 lbf' "
                   "as a number followed by a unit (such as \"5500 ft**2\"; no arithmetic)\n")


# --- the same checks in the other loaders (specifications, printed values) ---------------------

def _file_corruptions(text):
    return {
        "binary": b"\x00\x01\x02" * 10,
        "utf-16": text.encode("utf-16"),
        "latin-1": (text + "\n# ° degrees\n").encode("latin-1"),
        "bom": b"\xef\xbb\xbf" + text.encode("utf-8"),
        "deep-arrays": (DEEP_ARRAYS + text).encode("utf-8"),
        "deep-inline-tables": (DEEP_TABLES + text).encode("utf-8"),
        "invalid-toml": (text + "\n= 3\n").encode("utf-8"),
    }


LIBRARY_CASES = (
    [("spec", k, v, None) for k, v in _file_corruptions(SPEC).items()]
    + [("printed", k, v, None) for k, v in _file_corruptions(PRINTED).items()]
    + [
        ("spec", "zeta-nan", SPEC.replace("zeta_min = 0.04", "zeta_min = nan", 1), "phugoid.limits[0].zeta_min"),
        ("spec", "power-tower", SPEC.replace('t_double_min = "55 s"', 't_double_min = "9**9**9 s"', 1),
         "phugoid.limits[2].t_double_min"),
        ("spec", "infinite-time", SPEC.replace('t_double_min = "55 s"', 't_double_min = "1e999 s"', 1),
         "phugoid.limits[2].t_double_min"),
        ("spec", "classes-string", SPEC.replace('classes = ["I", "IV"]', 'classes = "I"', 1), "dutch_roll.limits[0].classes"),
        ("spec", "level-array", SPEC.replace("level = 1", "level = [1]", 1), "phugoid.limits[0].level"),
        ("spec", "scope-string", SPEC.replace("[phugoid]\n", '[phugoid]\nscope_categories = "B"\n', 1),
         "phugoid.scope_categories"),
        ("spec", "unknown-top-level", "colour = 1\n" + SPEC, "colour"),
        ("printed", "number-not-string", PRINTED.replace('U0 = "85.07"', "U0 = 85.07", 1), "condition.U0"),
        ("printed", "table-in-array", PRINTED.replace('zeta = "0.6255"', "zeta = [{a = 1}]", 1), "short_period.zeta"),
    ]
)


@pytest.mark.parametrize("loader, name, content, field", LIBRARY_CASES,
                         ids=[f"{c[0]}-{c[1]}" for c in LIBRARY_CASES])
def test_other_loaders(tmp_path, loader, name, content, field):
    if loader == "spec":
        path = tmp_path / "spec.toml"
        load = fq.load_spec
    else:  # load_printed reads data/printed/<name>.toml: point SMALLPERT_DATA at a scratch copy
        path = tmp_path / "printed" / "b747.toml"
        path.parent.mkdir()
        load = lambda p: load_printed("b747")  # noqa: E731
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("SMALLPERT_DATA", str(tmp_path))
        with pytest.raises(DataError) as info:
            load(path)
    message = str(info.value)
    assert str(path) in message
    if field is not None:
        assert f"field {field!r}" in message, message


@pytest.mark.parametrize("name", ["../aircraft/b747", "b7\x0047", "x" * 5000])
def test_printed_and_spec_names(name):
    with pytest.raises(DataError):
        load_printed(name)
    with pytest.raises(fq.SpecError):
        fq.load_spec(name)


# --- real processes -----------------------------------------------------------------------------

def _process(*args, timeout=60):
    return subprocess.run([sys.executable, "-W", "default", "-m", "smallpert", *args],
                          capture_output=True, text=True, timeout=timeout)


def test_power_tower_does_not_hang(tmp_path):
    path = tmp_path / "plane.toml"
    path.write_text(set_value(B747, C2, "weight", '"9**9**9 lbf"'), encoding="utf-8")
    res = _process("modes", str(path), "--json")  # pint would evaluate 9**9**9 for ever
    assert res.returncode == 2 and "Traceback" not in res.stderr
    assert json.loads(res.stdout)["error"]["field"] == "weight"


def test_fifo_does_not_block(tmp_path):
    path = tmp_path / "plane.toml"
    os.mkfifo(path)  # opening it for reading would wait for a writer
    res = _process("modes", str(path))
    assert res.returncode == 2 and "not a regular file" in res.stderr


@pytest.mark.parametrize("aircraft", ["b747", "navion"])
@pytest.mark.parametrize("axis", ["lon", "lat"])
def test_success_leaves_stderr_clean(cli, aircraft, axis):
    with warnings.catch_warnings(record=True) as caught:  # the CLI turns a RuntimeWarning into an error
        warnings.simplefilter("always")
        code, out, err = cli(*["modes", aircraft, "--axis", axis, "--json"])
    assert code == 0 and err == "" and not caught, (err, [str(w.message) for w in caught])
    assert len(json.loads(out)) >= 1


# --- any value in any field: refused cleanly or analysed to finite numbers -------------------

def _fuzz_fields():
    """(section, key, unit or None) of every value of condition 2, its coefficients, the
    geometry and gravity: a unit where the file writes one, None for a bare number."""
    raw = tomllib.loads(B747)
    out = []
    for section, table in ((C2, raw["conditions"]["2"]), (f"{C2}.coefficients", raw["conditions"]["2"]["coefficients"]),
                           ("geometry", raw["geometry"]), ("", {"gravity": raw["gravity"]})):
        for key, value in table.items():
            if isinstance(value, str) and key not in ("label", "flight_phase", "notes"):
                out.append((section, key, _unit(value)))
            elif isinstance(value, (int, float)) and not isinstance(value, bool):
                out.append((section, key, None))
    return out


FUZZ_FIELDS = _fuzz_fields()
_NUMBERS = st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                     st.floats(-1e3, 1e3), st.integers(-10**30, 10**30))


def _toml_number(x) -> str:
    if isinstance(x, float) and math.isnan(x):
        return "nan"
    if isinstance(x, float) and math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return repr(x)


@given(field=st.sampled_from(FUZZ_FIELDS), number=_NUMBERS, as_text=st.booleans(), lateral=st.booleans())
def test_any_number_in_any_field_is_refused_or_finite(field, number, as_text, lateral):
    """A data file with one value of condition 2 replaced by any number (NaN, inf, huge, tiny,
    negative, zero; with the field's unit, or as a bare number): the command line either
    analyses it (exit 0, valid JSON, every number finite) or refuses it (exit 2, one line on
    stderr, an error object); never a traceback or an uncaught exception."""
    section, key, unit = field
    text = _toml_number(number)
    value = f'"{text} {unit}"' if unit is not None and as_text else text
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "plane.toml")
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(set_value(B747, section, key, value))
        out, err = io.StringIO(), io.StringIO()
        with redirect_stdout(out), redirect_stderr(err):
            code = main(["modes", path, "--condition", "2", "--json", *(["--axis", "lat"] if lateral else [])])
    doc = json.loads(out.getvalue(), parse_constant=lambda c: pytest.fail(f"{c} in the output"))
    event(f"exit status {code}")
    if code == 0:
        assert err.getvalue() == "" and doc["modes"], (value, err.getvalue())
        numbers = [v for m in doc["modes"] for v in _leaves(m) if isinstance(v, float)]
        assert numbers and all(math.isfinite(v) for v in numbers), value
    else:
        assert code == 2, (code, value, err.getvalue())
        assert err.getvalue().startswith("smallpert: error: ") and err.getvalue().count("\n") == 1, err.getvalue()
        assert "Traceback" not in err.getvalue() and doc["error"]["message"]


def _leaves(obj):
    if isinstance(obj, dict):
        for v in obj.values():
            yield from _leaves(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from _leaves(v)
    else:
        yield obj

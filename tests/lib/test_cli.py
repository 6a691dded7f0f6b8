"""The command line: ``python -m smallpert modes ...``."""

import json
import subprocess
import sys

import pytest


def test_modes_json_condition_2(cli, printed_b747):
    code, out, err = cli("modes", "b747", "--condition", "2", "--axis", "lon", "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["aircraft"] == "Boeing 747" and doc["condition"] == "2" and doc["axis"] == "lon"
    modes = {m["name"]: m for m in doc["modes"]}
    assert set(modes) == {"short_period", "phugoid"}
    sp = modes["short_period"]
    assert set(sp) == {"name", "eigenvalues", "zeta", "omega_n", "period_s", "t_half_s", "t_double_s", "n_half"}
    assert round(sp["eigenvalues"][0][0], 4) == -0.5515 and round(sp["eigenvalues"][0][1], 4) == 0.6879
    assert round(sp["zeta"], 4) == 0.6255 and round(sp["omega_n"], 4) == 0.8816
    assert round(sp["period_s"], 2) == 9.13 and round(sp["t_half_s"], 2) == 1.26
    assert sp["t_double_s"] is None
    ph = modes["phugoid"]
    assert round(ph["zeta"], 4) == 0.0132 and round(ph["t_half_s"], 2) == 391.13 and round(ph["n_half"], 3) == 8.339


def test_modes_human_output(cli):
    code, out, _ = cli("modes", "b747", "--condition", "2")
    assert code == 0
    assert "short_period" in out and "-0.5515 +- j0.6879" in out and "391.13" in out


def test_degenerated_phugoid_in_json(cli):
    code, out, _ = cli("modes", "b747", "--condition", "7", "--json")
    modes = {m["name"]: m for m in json.loads(out)["modes"]}
    ph = modes["phugoid_real"]
    assert ph["period_s"] is None and ph["t_half_s"] is None and ph["t_double_s"] > 0
    assert all(im == 0.0 for _, im in ph["eigenvalues"])


def test_all_conditions_json_is_a_list(cli):
    code, out, _ = cli("modes", "b747", "--json")
    docs = json.loads(out)
    assert [d["condition"] for d in docs] == ["2", "5", "7", "9", "10"]


@pytest.mark.parametrize("args,needle", [
    (["modes", "b777"], "no such aircraft file"),
    (["modes", "b747", "--condition", "3"], "unknown condition id '3'"),
])
def test_bad_input_exit_2_no_traceback(cli, args, needle):
    code, out, err = cli(*args)
    assert code == 2 and needle in err and "Traceback" not in err and out == ""


def test_bad_file_through_a_real_process(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\nsource = "y"\nthrust_law = "constant_thrust"\n[geometry]\nS = "1 m"\ncbar = "1 m"\n'
                   '[conditions.1]\naltitude = "0 m"\nmach = 0.2\nmass = "1 kg"\nIyy = "1 kg*m**2"\n[conditions.1.coefficients]\n')
    res = subprocess.run([sys.executable, "-m", "smallpert", "modes", str(bad)], capture_output=True, text=True)
    assert res.returncode == 2
    assert "geometry.S" in res.stderr and "Traceback" not in res.stderr


def test_reader_gone_ends_quietly():
    """`python -m smallpert modes b747 | head`: the reader closing its end of the pipe ends the
    output with SIGPIPE's status and no traceback (here the reader closes before any output,
    so the very first write fails); an error object on stdout (--json) keeps status 2."""
    for argv, status, stderr in ((["b747", "--axis", "lat"], 141, ""),
                                 (["b747", "--axis", "up", "--json"], 2, "smallpert: error: argument --axis")):
        proc = subprocess.Popen([sys.executable, "-m", "smallpert", "modes", *argv],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        proc.stdout.close()
        err = proc.stderr.read().decode()
        assert proc.wait(timeout=60) == status and err.startswith(stderr) and "Traceback" not in err, err
    # the reader of stderr gone too: still status 2, nothing raised
    proc = subprocess.Popen([sys.executable, "-m", "smallpert", "modes", "b747", "--axis", "up", "--json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close(), proc.stderr.close()
    assert proc.wait(timeout=60) == 2

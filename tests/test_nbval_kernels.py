"""nbval's warm kernels (tests/nbval_kernels.py): one kernel serves a worker's notebooks
in turn, and each notebook still finds a fresh kernel's state."""

import json
import os
import subprocess
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]


def notebook(path: Path, *cells) -> None:
    """A notebook of (source, printed text or None) cells, written with those outputs."""
    nb = nbformat.v4.new_notebook()
    for i, (source, text) in enumerate(cells):
        cell = nbformat.v4.new_code_cell(source, id=f"c{i}", execution_count=i + 1)
        if text is not None:
            cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text=text)]
        nb.cells.append(cell)
    nbformat.write(nb, path)


def test_one_kernel_per_worker_reset_between_notebooks(tmp_path):
    pids = tmp_path / "pids.jsonl"
    record = f"import os, json\nn = open({str(pids)!r}, 'a').write(json.dumps([os.getpid(), os.getcwd()]) + '\\n')"
    notebook(tmp_path / "a.ipynb", (record, None), ("leak = 1\nimport smallpert\nsmallpert.LEAK = 1", None))
    notebook(tmp_path / "b.ipynb", (record, None),
             ("import smallpert\nprint('leak' in globals(), hasattr(smallpert, 'LEAK'))", "False False\n"))
    res = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-p", "tests.nbval_kernels",
                          "--nbval", "--nbval-current-env", "--rootdir", str(tmp_path),
                          str(tmp_path / "a.ipynb"), str(tmp_path / "b.ipynb")],
                         cwd=ROOT, capture_output=True, text=True, timeout=300,
                         env=dict(os.environ, SMALLPERT_NBVAL_KERNELS="warm"))  # whatever mode the suite runs in
    assert res.returncode == 0, res.stdout + res.stderr
    (pid_a, cwd_a), (pid_b, cwd_b) = [json.loads(line) for line in pids.read_text().splitlines()]
    assert pid_a == pid_b  # the same kernel ran both notebooks
    assert cwd_a == cwd_b == str(tmp_path)  # each in its own folder, as nbval's fresh kernels are

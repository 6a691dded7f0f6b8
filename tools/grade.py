"""Grade homework submissions: each notebook runs in its own sandbox, the tests outside.

    python tools/grade.py SUBMISSIONS GRADES.csv [--feedback DIR] [--unsafe]

For every ``*.ipynb`` in SUBMISSIONS (the exercise is found from the notebook's checker
cell, the student id from its ``STUDENT_ID = "..."`` line):

1. an unmodified release scores zero without running;
2. otherwise the notebook is executed in a bubblewrap sandbox (no network, read-only view of
   the machine, the pack's hidden tests, solutions, git store, the submissions and the grades
   masked, a private /tmp, memory limit by prlimit, wall clock per cell and per notebook,
   output cap). At the end of the run its declared answer variables are exported as data
   (``.npz`` of numbers and strings, loaded here with ``allow_pickle=False``);
3. the tests of ``book/homework/autograder/ex16-N.json`` run here, in this clean process that
   never imports the student's code, on that data and references computed by
   ``smallpert.homework`` for the student's variant.

The CSV has one row per test: notebook, exercise, student_id, variant, test, points,
max_points, status; DIR gets one feedback text file per notebook. Without bubblewrap the
grader refuses to run unless ``--unsafe`` (``make grade UNSAFE=1``).
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from contextlib import redirect_stdout
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
AUTOGRADER = ROOT / "book" / "homework" / "autograder"
SECRET = [ROOT / "book" / "homework" / "autograder", ROOT / "book" / "homework" / "solutions",
          ROOT / "chapters" / "homework", ROOT / "tests"]
STUDENT_ID = re.compile(r"""^STUDENT_ID\s*=\s*(["'])([^"'\n]{0,64})\1""", re.M)
EXERCISE = re.compile(r"""Checker\(\s*["']((?:ex|hw)16-\d)["']""")
MAX_ANSWERS = 20_000_000  # bytes of exported answers accepted


class Limits:
    def __init__(self, cell=60.0, notebook=180.0, memory_mb=3072, output_mb=2.0):
        self.cell, self.notebook, self.memory_mb, self.output_mb = cell, notebook, memory_mb, output_mb


# --- inside the sandbox ---------------------------------------------------------------------

EXPORT = """
def __export(names, path):
    import numpy
    out, kinds = {}, {}
    g = globals()
    for n in names:
        if n not in g or g[n] is Ellipsis or g[n] is None:
            continue
        try:
            a = numpy.asarray(g[n])
        except Exception:
            continue
        if a.dtype.kind in "biufcU" and a.size <= 1_000_000:
            out[n] = a
    numpy.savez(path, **out)
__export(%r, %r)
"""


def execute_in_sandbox(nb_path: str, out_dir: str, names: list[str], cell_timeout: float, output_cap: int) -> int:
    """Run inside the sandbox: execute the notebook cell by cell (errors do not stop it),
    then export the answers. Writes out_dir/log.json and out_dir/answers.npz."""
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError, CellTimeoutError, DeadKernelError

    class Capped(NotebookClient):
        total = 0
        flooded = False

        def output(self, outs, msg, display_id, cell_index):
            content = msg.get("content", {})
            size = len(json.dumps(content.get("text", "") or content.get("data", "")))
            Capped.total += size
            if Capped.total > output_cap:
                Capped.flooded = True
                return None
            return super().output(outs, msg, display_id, cell_index)

    nb = nbformat.read(nb_path, as_version=4)
    log = {"cells": [], "events": []}
    nb.cells = [c for c in nb.cells if c.get("cell_type") == "code"]
    nb.cells.append(nbformat.v4.new_code_cell(EXPORT % (names, os.path.join(out_dir, "answers.npz"))))
    client = Capped(nb, timeout=cell_timeout, kernel_name="python3", allow_errors=True, record_timing=False,
                    interrupt_on_timeout=True, extra_arguments=["--IPKernelApp.log_level=CRITICAL"])

    def save():
        tmp = os.path.join(out_dir, "log.json.tmp")
        with open(tmp, "w") as fh:
            json.dump(log, fh)
        os.replace(tmp, os.path.join(out_dir, "log.json"))

    with client.setup_kernel():
        for i, cell in enumerate(nb.cells):
            t0 = time.monotonic()
            try:
                client.execute_cell(cell, i)
                status = "ok"
                if any(o.get("output_type") == "error" for o in cell.get("outputs", [])):
                    err = next(o for o in cell.outputs if o.get("output_type") == "error")
                    status = f"error: {err.get('ename')}: {str(err.get('evalue'))[:200]}"
            except CellTimeoutError:
                status = f"timeout: the cell ran longer than {cell_timeout:g} s and was interrupted"
            except DeadKernelError:
                log["events"].append(f"the kernel died (or exited) in code cell {i + 1}")
                log["cells"].append(dict(cell=i, status="kernel died"))
                save()
                return 0
            except CellExecutionError as exc:
                status = f"error: {str(exc)[:200]}"
            if Capped.flooded and not log.get("flooded"):
                log["events"].append(f"the output passed the cap of {output_cap} bytes in code cell {i + 1}; "
                                     "everything printed from there on was discarded")
                log["flooded"] = True
            log["cells"].append(dict(cell=i, status=status, seconds=round(time.monotonic() - t0, 2)))
            save()
    log["exported"] = os.path.exists(os.path.join(out_dir, "answers.npz"))
    save()
    return 0


# --- outside: the sandbox command ------------------------------------------------------------

def sandbox_available() -> str | None:
    bwrap = shutil.which("bwrap")
    if not bwrap:
        return None
    probe = subprocess.run([bwrap, "--unshare-all", "--ro-bind", "/", "/", "--dev", "/dev", "true"],
                           capture_output=True)
    return bwrap if probe.returncode == 0 else None


def git_dirs() -> list[Path]:
    out = []
    for arg in ("--git-common-dir", "--git-dir"):
        r = subprocess.run(["git", "-C", str(ROOT), "rev-parse", arg], capture_output=True, text=True)
        if r.returncode == 0:
            p = Path(r.stdout.strip())
            out.append(p if p.is_absolute() else (ROOT / p).resolve())
    return out


def warm_matplotlib() -> Path:
    """A matplotlib config folder with its font cache built (read-only in the sandbox):
    building it afresh in every sandbox would cost seconds per notebook."""
    d = ROOT / ".cache" / "grade-matplotlib"
    if not any(d.glob("fontlist-*.json")):
        d.mkdir(parents=True, exist_ok=True)
        subprocess.run([sys.executable, "-c", "import matplotlib.font_manager"], check=False,
                       env=dict(os.environ, MPLCONFIGDIR=str(d)), capture_output=True)
    return d


def sandbox_command(bwrap: str, work: Path, hide: list[Path], limits: Limits, inner: list[str]) -> list[str]:
    cmd = [bwrap, "--unshare-all", "--die-with-parent", "--new-session", "--ro-bind", "/", "/",
           "--dev", "/dev", "--proc", "/proc", "--tmpfs", "/tmp", "--tmpfs", "/run"]
    # The private /tmp and /run would also hide the pack and its environment when they live
    # there (a clone in /tmp, as CI may make): show those again, read-only, before hiding.
    for keep in sorted({ROOT.resolve(), Path(sys.prefix).resolve(), Path(sys.base_prefix).resolve()}):
        if keep.parts[1:2] in (("tmp",), ("run",)):
            cmd += ["--ro-bind", str(keep), str(keep)]
    for p in hide:
        if p.is_dir():
            cmd += ["--tmpfs", str(p)]
        elif p.is_file():
            cmd += ["--ro-bind", "/dev/null", str(p)]
    cmd += ["--bind", str(work), "/tmp/work", "--chdir", "/tmp/work", "--setenv", "HOME", "/tmp/work",
            "--setenv", "TMPDIR", "/tmp", "--setenv", "JUPYTER_RUNTIME_DIR", "/tmp/rt",
            "--setenv", "IPYTHONDIR", "/tmp/ipython", "--setenv", "MPLBACKEND", "agg"]
    mpl = warm_matplotlib()
    cmd += ["--ro-bind", str(mpl), "/tmp/mpl", "--setenv", "MPLCONFIGDIR", "/tmp/mpl"]
    mem = str(limits.memory_mb * 1024 * 1024)
    return cmd + ["prlimit", f"--as={mem}", "--"] + inner


def run_submission(nb_path: Path, names: list[str], limits: Limits, bwrap: str | None, hide: list[Path]) -> dict:
    """Execute one submission (sandboxed unless bwrap is None); returns its log and answers."""
    import numpy as np

    with tempfile.TemporaryDirectory(prefix="grade-") as tmp:
        work = Path(tmp)
        shutil.copy(nb_path, work / "submission.ipynb")
        inner_dir = "/tmp/work" if bwrap else str(work)
        inner = [sys.executable, str(Path(__file__).resolve()), "_execute", f"{inner_dir}/submission.ipynb", inner_dir,
                 json.dumps(names), str(limits.cell), str(int(limits.output_mb * 1e6))]
        cmd = sandbox_command(bwrap, work, hide, limits, inner) if bwrap else inner
        events = []
        try:
            with open(work / "stdout.txt", "wb") as out:
                proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                        start_new_session=True, cwd=work)
                try:
                    proc.wait(timeout=limits.notebook)
                except subprocess.TimeoutExpired:
                    os.killpg(proc.pid, 9)
                    proc.wait()
                    events.append(f"the notebook ran longer than {limits.notebook:g} s and was stopped")
        finally:
            pass
        log = {}
        try:
            log = json.loads((work / "log.json").read_text())
        except (OSError, ValueError):
            events.append("the notebook could not be executed (no execution log)")
        answers = {}
        f = work / "answers.npz"
        if f.is_file() and f.stat().st_size <= MAX_ANSWERS:
            try:
                with np.load(f, allow_pickle=False) as z:
                    answers = {k: z[k] for k in z.files if k in names}
            except Exception as exc:  # noqa: BLE001 - a corrupt file is the student's zero
                events.append(f"the exported answers could not be read ({type(exc).__name__})")
        elif f.exists():
            events.append("the exported answers were too large and were ignored")
        else:
            events.append("no answers were exported (the run did not reach its end)")
        return dict(log=log, events=events + log.get("events", []), answers=answers)


# --- the tests, in this process ----------------------------------------------------------------

def run_tests(spec: dict, student_id: str, answers: dict) -> list[dict]:
    import math

    import numpy as np

    from smallpert import homework
    from smallpert.homework import Checker

    def value(a):
        a = np.asarray(a)
        if a.dtype.kind == "U":
            return str(a) if a.ndim == 0 else a
        return a.item() if a.ndim == 0 else a

    check = Checker(spec["exercise"], student_id)
    rows = []
    for t in spec["tests"]:
        ns = {"check": check, "np": np, "math": math, "homework": homework, "__builtins__": __builtins__}
        ns.update({n: Ellipsis for n in spec["answers"]})
        ns.update({k: value(v) for k, v in answers.items()})
        buf = io.StringIO()
        try:
            with redirect_stdout(buf):
                exec(compile(t["code"], f"<test {t['test']}>", "exec"), ns)  # instructor's code, student's data
            rows.append(dict(test=t["test"], points=t["points"], max_points=t["points"], message=buf.getvalue().strip()))
        except Exception as exc:  # noqa: BLE001 - every failure is a message for the feedback
            rows.append(dict(test=t["test"], points=0.0, max_points=t["points"],
                             message=f"{type(exc).__name__}: {exc}" if not isinstance(exc, AssertionError) else str(exc)))
    return rows


def identify(nb_path: Path):
    import nbformat

    try:
        nb = nbformat.read(nb_path, as_version=4)
    except Exception as exc:  # noqa: BLE001
        return None, "", None, f"not a readable notebook ({type(exc).__name__})"
    code = "\n".join(c.get("source", "") for c in nb.cells if c.get("cell_type") == "code")
    m = EXERCISE.search(code)
    sid = STUDENT_ID.search(code)
    return (m[1] if m else None), (sid[2] if sid else ""), nb, None


def execute_one(nb_path: Path, limits: Limits, bwrap, hide):
    """The part that runs the student's code (in a sandbox); safe to run two at a time."""
    sys.path.insert(0, str(ROOT / "tools"))
    from homework import code_fingerprint

    ex, sid, nb, problem = identify(nb_path)
    if ex is not None and not (AUTOGRADER / f"{ex}.json").is_file():
        ex, problem = None, f"unknown exercise {ex!r} (no autograder file)"
    if ex is None:
        return ex, sid, problem, None
    spec = json.loads((AUTOGRADER / f"{ex}.json").read_text())
    if code_fingerprint(nb) == spec["release_fingerprint"]:
        return ex, sid, None, dict(events=["submitted unmodified: every test scores zero"], answers={}, log={})
    return ex, sid, None, run_submission(nb_path, spec["answers"], limits, bwrap, hide)


def safely(fn, nb_path, *args):
    try:
        return fn(nb_path, *args)
    except Exception as exc:  # noqa: BLE001 - one broken submission must not stop the others
        return None, "", f"could not be graded ({type(exc).__name__}: {exc})", None


def grade_one(nb_path: Path, executed) -> tuple[list[dict], str]:
    """Score one executed submission: tests in this process (one at a time: they capture stdout)."""
    ex, sid, problem, res = executed
    if ex is None:
        return [dict(notebook=nb_path.name, exercise="?", student_id=sid, variant="", test="(notebook)", points=0.0,
                     max_points=0.0, status=problem or "no exercise found (the Checker cell is missing)")], \
            f"{nb_path.name}: {problem or 'no exercise found'}\n"
    spec = json.loads((AUTOGRADER / f"{ex}.json").read_text())
    from smallpert.homework import variant_index

    vidx = variant_index(ex, sid)
    head = [f"{nb_path.name}: exercise {ex}, student id {sid!r}, variant {vidx}"]
    rows = run_tests(spec, sid, res["answers"])
    for e in res["events"]:
        head.append(f"note: {e}")
    for c in res.get("log", {}).get("cells", []):
        if c["status"] != "ok":
            head.append(f"code cell {c['cell'] + 1}: {c['status']}")
    lines = head + [f"[{r['points']:g}/{r['max_points']:g}] {r['test']}: {r['message']}" for r in rows]
    total = sum(r["points"] for r in rows)
    lines.append(f"total {total:g}/{sum(r['max_points'] for r in rows):g}")
    status = "; ".join(res["events"]) or "graded"
    out = [dict(notebook=nb_path.name, exercise=ex, student_id=sid, variant=vidx, test=r["test"], points=r["points"],
                max_points=r["max_points"], status=status) for r in rows]
    return out, "\n".join(lines) + "\n"


def main(argv=None) -> int:
    if argv is None:
        argv = sys.argv[1:]
    if argv and argv[0] == "_execute":
        _, nb, out, names, cell, cap = argv
        return execute_in_sandbox(nb, out, json.loads(names), float(cell), int(cap))
    ap = argparse.ArgumentParser(description="Grade homework notebooks in sandboxes.")
    ap.add_argument("submissions", type=Path)
    ap.add_argument("grades", type=Path)
    ap.add_argument("--feedback", type=Path, help="folder for one feedback file per notebook "
                    "(default: GRADES without .csv, plus -feedback)")
    ap.add_argument("--unsafe", action="store_true", help="grade even where no sandbox can be made (trusted "
                    "notebooks only); the sandbox is still used where it works")
    ap.add_argument("--no-sandbox", action="store_true", help="never use the sandbox (trusted notebooks only; "
                    "the tests use it to show what the sandbox prevents)")
    ap.add_argument("--cell-timeout", type=float, default=60.0)
    ap.add_argument("--notebook-timeout", type=float, default=180.0)
    ap.add_argument("--memory-mb", type=int, default=3072)
    ap.add_argument("--output-mb", type=float, default=2.0)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args(argv)
    if not args.submissions.is_dir():
        print(f"grade: SUBMISSIONS {args.submissions} is not a folder", file=sys.stderr)
        return 2
    bwrap = None if args.no_sandbox else sandbox_available()
    if bwrap is None and not (args.unsafe or args.no_sandbox):
        print("grade: refusing to grade: bubblewrap (bwrap) is missing or cannot create a sandbox here, and the "
              "submissions' code would run with your rights and could change its own grade. Install it "
              "(apt-get install bubblewrap) or, for trusted notebooks only, run with UNSAFE=1 (--unsafe).",
              file=sys.stderr)
        return 2
    if bwrap is None:
        print("grade: WARNING: no sandbox: submissions run unconfined", file=sys.stderr)
    feedback = args.feedback or args.grades.with_name(args.grades.stem + "-feedback")
    notebooks = sorted(p for p in args.submissions.glob("*.ipynb"))
    hide = SECRET + git_dirs() + [args.submissions.resolve(), args.grades.resolve(), feedback.resolve()]
    limits = Limits(args.cell_timeout, args.notebook_timeout, args.memory_mb, args.output_mb)
    t0 = time.perf_counter()
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        executed = list(pool.map(lambda p: safely(execute_one, p, limits, bwrap, hide), notebooks))
    results = [grade_one(p, e) for p, e in zip(notebooks, executed, strict=True)]
    feedback.mkdir(parents=True, exist_ok=True)
    args.grades.parent.mkdir(parents=True, exist_ok=True)
    fields = ["notebook", "exercise", "student_id", "variant", "test", "points", "max_points", "status"]
    with open(args.grades, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields, lineterminator="\n")
        w.writeheader()
        for nb, (rows, text) in zip(notebooks, results, strict=True):
            w.writerows(rows)
            (feedback / f"{nb.stem}.txt").write_text(text)
    total = sum(r["points"] for rows, _ in results for r in rows)
    full = sum(r["max_points"] for rows, _ in results for r in rows)
    print(f"grade: {len(notebooks)} notebook(s), {total:g}/{full:g} points, {time.perf_counter() - t0:.1f} s; "
          f"{args.grades}, feedback in {feedback}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())

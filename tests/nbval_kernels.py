"""nbval on warm kernels: each test worker keeps one kernel for all the notebooks it checks.

nbval (0.11) starts a fresh kernel for every notebook, and has no option to reuse one; a
start and the imports of numpy, scipy, python-control, sympy and matplotlib cost about 2.5 s
a notebook, a third of what the checks cost. This plugin (``-p tests.nbval_kernels``, given
by ``make test-suite``) swaps nbval's ``RunningKernel`` for one that, like the build's
workers, warms one kernel up and before each notebook resets it to a fresh kernel's state
with the build's own reset (tools/kernel_state.py). nbval still executes every cell and
compares every output. The notebooks meet in other groupings and orders here than in the
build, and CI rebuilds them with one fresh kernel each (``--fresh-kernels``) and requires
every committed file back byte for byte, so state that leaked past the reset shows up.
``SMALLPERT_NBVAL_KERNELS=fresh`` keeps nbval's own fresh kernels.
"""

import logging
import os
import tempfile
from pathlib import Path

import nbval.kernel
import nbval.plugin
from nbval.kernel import RunningKernel

ROOT = Path(__file__).resolve().parents[1]
from tools.kernel_state import WARMUP, kernel_env, reset_code

STARTUP_TIMEOUT = 60


class WarmKernel(RunningKernel):
    """nbval's kernel, started and warmed once per worker, reset before each notebook."""

    idle = None  # this worker's kernel while no notebook holds it

    def __init__(self, kernel_name, cwd=None, startup_timeout=STARTUP_TIMEOUT):
        kept, WarmKernel.idle = WarmKernel.idle, None
        reuse = kept is not None and kept.is_alive()
        if reuse:
            self.km, self.kc = kept.km, kept.kc
        else:
            if kept is not None:  # died between notebooks
                kept.stop()
            super().__init__(kernel_name, cwd=cwd, startup_timeout=startup_timeout)
        try:
            if not reuse:
                self.run_setup(WARMUP, "warm-up")
            self.run_setup(reset_code(cwd, os.environ["SMALLPERT_BOOK_DIR"]), "reset")
        except BaseException:  # nbval never sees this kernel, so nbval's teardown cannot stop it
            self.stop()
            raise

    def run_setup(self, code: str, what: str) -> None:
        """Run one of the build's own cells; its messages never reach nbval's comparisons."""
        reply = self.kc.execute_interactive(code, store_history=False, allow_stdin=False,
                                            timeout=STARTUP_TIMEOUT, output_hook=lambda msg: None)
        if reply["content"]["status"] != "ok":
            content = reply["content"]
            raise RuntimeError(f"the kernel's {what} cell failed: {content.get('ename')}: {content.get('evalue')}")


def release(kernel: WarmKernel) -> None:
    """A notebook is done with ``kernel``: keep it for the next one, or stop it if it died."""
    if kernel.is_alive():
        WarmKernel.idle = kernel
    else:
        kernel.stop()


def _teardown(self):
    """After a notebook: keep its kernel for the next one, unless a cell timed out or the
    kernel died (nbval's own teardown, which stops it, then runs)."""
    kernel = self.kernel
    if isinstance(kernel, WarmKernel) and kernel.is_alive() and not self.timed_out:
        release(kernel)
        self.kernel = None
    else:
        _nbval_teardown(self)


_nbval_teardown = nbval.plugin.IPyNbFile.teardown
# nbval pretty-prints every kernel message for a debug log line, logged or not: about 1.5 s
# over the book's notebooks (their explorables are megabytes of HTML). Only while the log is
# off, decided at each message (pytest sets log levels after plugins are imported).
_pformat = nbval.kernel.pformat
nbval.kernel.pformat = lambda msg: _pformat(msg) if nbval.kernel.logger.isEnabledFor(logging.DEBUG) else "(message)"
# nbval's kernels inherit this environment: make it the build's kernel environment, with
# the chapters' files going to a scratch folder unless one is given
_SCRATCH = None if os.environ.get("SMALLPERT_BOOK_DIR") else tempfile.TemporaryDirectory(prefix="nbval-book-")
os.environ.update(kernel_env(ROOT, os.environ.get("SMALLPERT_BOOK_DIR") or _SCRATCH.name))
MODE = "fresh" if os.environ.get("SMALLPERT_NBVAL_KERNELS") == "fresh" else "warm"
if MODE == "warm":
    nbval.plugin.RunningKernel = WarmKernel
    nbval.plugin.IPyNbFile.teardown = _teardown


def pytest_sessionfinish(session):
    kernel, WarmKernel.idle = WarmKernel.idle, None
    if kernel is not None and kernel.is_alive():
        kernel.stop()

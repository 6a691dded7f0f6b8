"""nbval's warm kernels (tests/nbval_kernels.py): one kernel serves a worker's notebooks
in turn, and each notebook still finds a fresh kernel's state.

The test drives the plugin's own kernel class in this worker, as nbval does for two
notebooks in a row: it takes the kernel the worker's notebooks left idle (or starts one,
which the notebooks after it then reuse), so it costs a few cells, not a kernel start. It
runs where the plugin is loaded (``make test-suite``: ``-p tests.nbval_kernels``); elsewhere
(``make unit``) it skips, since importing the plugin sets the kernels' environment for the
whole process."""

import pytest


@pytest.fixture
def plugin(request):
    if not request.config.pluginmanager.has_plugin("tests.nbval_kernels"):
        pytest.skip("needs the nbval-kernels plugin (-p tests.nbval_kernels, as make test-suite loads it)")
    from tests import nbval_kernels

    return nbval_kernels


def run(kernel, code: str) -> str:
    """Execute ``code`` in ``kernel``; its printed text (an error fails the test)."""
    printed = []

    def hook(msg):
        if msg["msg_type"] == "stream":
            printed.append(msg["content"]["text"])

    reply = kernel.kc.execute_interactive(code, timeout=60, output_hook=hook)
    assert reply["content"]["status"] == "ok", reply["content"]
    return "".join(printed)


def test_one_kernel_reset_between_notebooks(tmp_path, plugin):
    WarmKernel = plugin.WarmKernel
    first, second = tmp_path / "a", tmp_path / "b"
    first.mkdir(), second.mkdir()
    a = WarmKernel("python3", cwd=str(first))
    try:
        pid_a, cwd_a = run(a, "import os\nprint(os.getpid(), os.getcwd())").split()
        run(a, "leak = 1\nimport smallpert\nsmallpert.LEAK = 1\nimport numpy\nnumpy.set_printoptions(precision=2)")
    finally:
        plugin.release(a)  # what the plugin does after a notebook
    assert WarmKernel.idle is a  # kept for the next notebook
    b = WarmKernel("python3", cwd=str(second))
    try:
        assert WarmKernel.idle is None and b.km is a.km  # the next notebook took the same kernel
        text = run(b, "import os, numpy, smallpert\nprint(os.getpid(), os.getcwd(), 'leak' in globals(), "
                      "hasattr(smallpert, 'LEAK'), numpy.get_printoptions()['precision'])")
    finally:
        plugin.release(b)
    pid_b, cwd_b, *fresh = text.split()
    assert pid_a == pid_b  # one kernel ran both
    assert (cwd_a, cwd_b) == (str(first), str(second))  # each in its own folder, as nbval's fresh kernels are
    assert fresh == ["False", "False", "8"]  # no variable, no module attribute, no setting carried over

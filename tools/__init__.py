"""The project's own tools (build, homework, grading, benchmarks): a package, run from the
project's root as ``python -m tools.build``, ``python -m tools.homework``, ... (the Makefile
does), and imported by the tests as ``tools.build`` etc. Never part of the student's pack."""

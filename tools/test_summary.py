"""The closing lines of ``make test``: what every step counted, summed, from their JUnit files.

    python -m tools.test_summary REPORTS_DIR STEP ...

Each step of ``make test`` (test-suite, test-build, test-grading, test-browser, test-pdf)
runs pytest with ``--junitxml=REPORTS_DIR/<step>.xml``. A step that is missing its file did
not finish (it failed before pytest wrote it, or was interrupted) and counts as failed. The
last line has the plain form "N passed, N failed, N skipped", after a line naming the checks
skipped by name (SKIP=...) or saying that every check ran. Exit status 1 if anything failed.
"""

from __future__ import annotations

import os
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def counts(path: Path) -> dict[str, int]:
    """passed, failed, skipped of one JUnit file (pytest's: testsuites/testsuite/testcase)."""
    root = ET.parse(path).getroot()
    passed = failed = skipped = 0
    for case in root.iter("testcase"):
        kinds = {child.tag for child in case}
        if kinds & {"failure", "error"}:
            failed += 1
        elif "skipped" in kinds:
            skipped += 1
        else:
            passed += 1
    return {"passed": passed, "failed": failed, "skipped": skipped}


def main(argv: list[str]) -> int:
    if len(argv) < 2:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    reports, steps = Path(argv[0]), argv[1:]
    total = {"passed": 0, "failed": 0, "skipped": 0}
    for step in steps:
        path = reports / f"{step}.xml"
        try:
            c = counts(path)
        except (OSError, ET.ParseError):
            print(f"{step}: did not finish (no test report)")
            total["failed"] += 1
            continue
        print(f"{step}: {c['passed']} passed, {c['failed']} failed, {c['skipped']} skipped")
        for k in total:
            total[k] += c[k]
    skip = os.environ.get("SKIP", "").strip(",")
    if skip:
        print(f"not run, skipped by name (SKIP={skip}): {total['skipped']} checks; "
              "they count as skipped below")
    elif total["skipped"]:
        print(f"{total['skipped']} checks skipped")
    else:
        print("every check ran (nothing skipped)")
    print(f"total: {total['passed']} passed, {total['failed']} failed, {total['skipped']} skipped")
    return 1 if total["failed"] else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

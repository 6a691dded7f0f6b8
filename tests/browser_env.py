"""What the browser checks share: where the built site is, which Chromium, and how it is
launched (the launch flags of the project's environment notes: nothing in the background may
use the network either; Playwright gives every launch a fresh profile directory)."""

import os
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SITE = Path(os.environ.get("SMALLPERT_SITE", ROOT / "book/_build/site/_build/html"))
# the browser, its flags and what a page may load (nothing off the machine): those the PDF
# printer (tools/pdf.py) uses, so that the checks see the pages as the PDF is made from them
from tools.pdf import CHROMIUM, FLAGS, LOCAL  # noqa: F401

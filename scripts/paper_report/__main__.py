"""Runs the command line: python3 scripts/paper_report ARGS (the package's folder as a program)."""

import os
import sys

if not __package__:
    # Run as a folder, whose path Python puts first on sys.path: import the package from its
    # parent instead, so that its modules import each other as paper_report.*.
    sys.path[0] = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

from paper_report.cli import main  # noqa: E402 (after the path is set)

sys.exit(main())

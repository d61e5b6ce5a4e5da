"""The command line: paper.md by default, or the frames to render, or the summary."""

import argparse
import os
import time

from . import __doc__ as package_doc
from .document import write_report
from .reports import load
from .sections.frames import pick_frames
from .summary import summary


def parse(argv):
    parser = argparse.ArgumentParser(prog="paper_report", description=package_doc.splitlines()[0])
    parser.add_argument("--reports", default="reports", help="the reports' directory")
    parser.add_argument("--wall-time", type=int,
                        help="seconds the main job took so far (default: since "
                             "$STRAD_WORKFLOW_START, when set)")
    parser.add_argument("--profile", help="the workflow's profile of sweeps that made the "
                        "reports (workflow/config.yaml), named in paper.md")
    parser.add_argument("--pick-frames", metavar="BENCH_REPORT",
                        help="print the frames to render for this bench report and exit")
    parser.add_argument("--summary", nargs="+", metavar="REPORT",
                        help="print these sweep, bench and lifetimes reports beside the paper "
                             "and exit")
    return parser.parse_args(argv)


def wall_time(given):
    """The seconds the workflow has run: given, or since $STRAD_WORKFLOW_START, or None."""
    if given is None and os.environ.get("STRAD_WORKFLOW_START"):
        return int(time.time()) - int(os.environ["STRAD_WORKFLOW_START"])
    return given


def main(argv=None):
    args = parse(argv)
    if args.pick_frames:
        print(",".join(str(k) for k in pick_frames(load(args.pick_frames))))
    elif args.summary:
        print(summary(args.summary))
    else:
        print(write_report(args.reports, wall_time(args.wall_time), args.profile))
    return 0

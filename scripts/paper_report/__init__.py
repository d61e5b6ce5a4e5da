"""Writes reports/paper.md: strad's reproduction of Damez & Sillion 1999 beside the paper's figures.

Reads the JSON reports that the workflow (workflow/Snakefile, run by scripts/reproduce.sh) writes
under REPORTS (the sweeps of ACTOR and LIGHT against their references, bench and lifetimes of
both, the space-time solve of ACTOR-150, the direct-only solves) and the side-by-side frames it
renders, draws the plots under REPORTS/figures with matplotlib, and writes REPORTS/paper.md. It
leads with the speed/accuracy trade. A missing report leaves its section saying so instead of
failing.

  python3 scripts/paper_report [--reports DIR] [--wall-time SECONDS]
  python3 scripts/paper_report --pick-frames BENCH_REPORT   # the two frames to render: "k1,k2"
  python3 scripts/paper_report --summary REPORT...   # sweep, bench and lifetimes beside the paper

The modules: cli (the command line), document (paper.md, section after section), sections/
(one module a section of it), figures/ (the plots), summary (--summary), reports (where the
reports are, reading them), paper (the paper's figures), fronts (the sweeps' Pareto fronts),
shares (Table 1's shares against the energy threshold), text (numbers and tables as Markdown).
"""

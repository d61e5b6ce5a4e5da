#!/usr/bin/env bash
# Regression tracking on the figures that do not depend on the machine: each run's error
# against a converged reference, and the work done at each setting (form factors, shadow rays,
# links). A tiny sweep of blocker-crossing (a blocker crossing a lamp's light, 40 frames) at
# each mode's default eps and the steps either side, both time bases, is compared with the
# committed one by `strad compare --machine-independent`: times stay in the benchmarks, since
# CI machines are noisy.
#
#   regression.sh check STRAD      the sweep again, against tests/data/regression/ (ctest, so CI)
#   regression.sh baseline STRAD   after a change meant to move those figures: rewrites the
#                                  committed reference and sweep; commit them with the reason
set -euo pipefail
readonly what=${1:-} strad=${2:-}
readonly repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
readonly scene=$repo/scenes/analytic/blocker-crossing.json
readonly data=$repo/tests/data/regression
readonly reference=$data/blocker-crossing-reference.json baseline=$data/blocker-crossing-sweep.json

# The sweep both modes use: writes it to $1.
sweep() {
  "$strad" sweep "$scene" --reference "$reference" --eps 0.002,0.001,0.0005 \
    --time-basis constant,linear --threads 2 --report "$1"
}

case $what in
  check)
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
    sweep "$work/sweep.json"
    status=0
    "$strad" compare "$baseline" "$work/sweep.json" --machine-independent >"$work/compare.txt" ||
      status=$?
    if [ "$status" -ne 0 ]; then
      cat "$work/compare.txt"
      echo
      echo "regression against $baseline:"
      grep "REGRESSION" "$work/compare.txt" | awk '{print "  " $0}' || true
      echo "If the change is meant to move these figures: bash scripts/regression.sh baseline" \
        "build/strad, and commit tests/data/regression/ with the reason."
      exit "$status"
    fi
    echo "regression: within limits ($(grep -c ':' "$work/compare.txt") figures compared)"
    ;;
  baseline)
    # Several times finer than the runs (min area 1e-5 m^2 against their 5e-5; eps 5e-5):
    # self-error 0.7 % against the runs' 3 to 4 %.
    "$strad" reference "$scene" --stride 5 --eps 0.00005 --min-area 0.00001 --threads 2 \
      --report "$reference"
    sweep "$baseline"
    ;;
  *)
    echo "usage: regression.sh check|baseline STRAD" >&2
    exit 2
    ;;
esac

#!/usr/bin/env bash
# Reproduces strad's reference results: builds strad (scripts/setup.sh, which also installs
# Snakemake and matplotlib), then runs the workflow (workflow/Snakefile, settings in
# workflow/config.yaml) on 2 cores: on ACTOR and LIGHT the sweeps against converged references
# (the speed/accuracy trade), `strad bench`, `strad lifetimes` at several energy thresholds, the
# doubling experiment on ACTOR-150, the direct-only solves and the side-by-side renders, writing
# reports under reports/, and reports/paper.md (scripts/paper_report). A rerun redoes only
# the jobs whose inputs changed (the strad binary, a scene); references are recomputed only when
# their scene or settings change (they are committed under reports/references/). Arguments are
# passed on to snakemake (e.g. -n for a dry run, --cores 8, --profile workflow/profiles/slurm).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

readonly REPORTS=reports

step() {
  echo "==> [$(date +%H:%M:%S)] $*"
}

main() {
  local start=$SECONDS
  # scripts/paper_report times the run from it, the build included.
  STRAD_WORKFLOW_START=$(date +%s)
  export STRAD_WORKFLOW_START
  step "setup: installing missing packages and building strad (Release) into build/"
  bash scripts/setup.sh strad
  step "workflow: snakemake --snakefile workflow/Snakefile --cores 2 $*"
  snakemake --snakefile workflow/Snakefile --cores 2 --printshellcmds "$@"
  step "done in $((SECONDS - start)) s"
  echo
  /usr/bin/python3 scripts/paper_report --summary "$REPORTS"/{actor,light}-bench.json \
    "$REPORTS"/{actor,light}-lifetimes.json "$REPORTS"/sweeps/{actor,light}-sweep.json
  echo
  echo "The comparison with the paper: $REPORTS/paper.md"
}

main "$@"

#!/usr/bin/env bash
# The Snakemake workflow (workflow/Snakefile) from the outside, in a temporary directory:
#   workflow_test.sh dry-run REPO STRAD   the main job's dry run lists the expected jobs, with
#                                         the default profile and the full one
#   workflow_test.sh sweep REPO STRAD     a tiny sweep (blocker-passing, 4 frames, a reference at
#                                         modest settings, 2 runs per mode) runs through it, and
#                                         a second run redoes nothing
set -euo pipefail
readonly what=$1 repo=$2 strad=$3
command -v snakemake >/dev/null || { echo "snakemake is missing (scripts/setup.sh installs it)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
snakemake_in() {
  snakemake --snakefile "$repo/workflow/Snakefile" --directory "$work" "$@"
}

# Counts of each rule in the "Job stats" table of a dry run: "rule count" lines.
job_counts() {
  awk '/^Job stats:/ {table = 1; next} table && /^total/ {exit}
       table && $2 ~ /^[0-9]+$/ {print $1, $2}' "$1"
}

expect_counts() {
  local got=$1 expected=$2
  if ! diff <(sort "$got") <(sort <<<"$expected"); then
    echo "unexpected jobs (< got, > expected)"
    exit 1
  fi
}

case $what in
  dry-run)
    # The repository's own config, every job forced: what the main job runs.
    ln -s "$repo/scenes" "$work/scenes"
    sed "s|^strad: .*|strad: $strad|" "$repo/workflow/config.yaml" >"$work/config.yaml"
    main_job_counts() {
      echo "all 1
bench 2
doubling 6
length 4
lifetimes 2
long_actor 3
movie 2
paper 1
reference 8
render 2
sweep 4
sweep_run $1
sweep_run_saved 4
windows_run 2"
    }
    dry_run() {
      snakemake_in --configfile "$work/config.yaml" -n -F --quiet "$@" >"$work/dry-run.txt" 2>&1 ||
        { cat "$work/dry-run.txt"; exit 1; }
      job_counts "$work/dry-run.txt" >"$work/counts.txt"
    }
    # Each scene's two references: the sweeps' (path-traced) and the solved one it is
    # cross-checked against.
    # The default profile: 4 scenes x (2 static + space-time: 2 eps of bf under 2 time bases and
    # of bf-uniform under the linear one) sweep solves, of which ACTOR's and LIGHT's two that the
    # renders show save their solutions; 2 x 3 doubling runs; ACTOR at 3 lengths, solved whole at
    # 2 and in windows at 2; 2 scenes in windows against the reference.
    dry_run
    expect_counts "$work/counts.txt" "$(main_job_counts 28)"
    # The full profile: 4 scenes x (3 static + space-time: 3 eps of bf, bf-uniform and
    # bf-overlay under 2 time bases, 2 of volumes and bounded) sweep solves, and 2 of
    # bf-receiver on the 2 small scenes.
    dry_run --config profile=full
    expect_counts "$work/counts.txt" "$(main_job_counts 100)"
    # Renders of a run the sweeps do not solve are refused, naming it.
    sed "s|rendered_variants: .*|rendered_variants: {static: bf-receiver, spacetime: bf+linear}|" \
      "$work/config.yaml" >"$work/unswept.yaml"
    if snakemake_in --configfile "$work/unswept.yaml" -n >"$work/unswept.txt" 2>&1 ||
      ! grep -q "show the sweep runs static-eps0.001-areadefault-bf-receiver" "$work/unswept.txt"; then
      cat "$work/unswept.txt"
      exit 1
    fi
    # An unknown profile is refused, with the known ones.
    if snakemake_in --configfile "$work/config.yaml" -n --config profile=wide >"$work/wide.txt" 2>&1 ||
      ! grep -q "profile 'wide' is not one of sweeps.profiles: default, full" "$work/wide.txt"; then
      cat "$work/wide.txt"
      exit 1
    fi
    ;;
  sweep)
    # A copy of the binary, to make it newer below.
    cp "$strad" "$work/strad"
    cat >"$work/config.yaml" <<YAML
strad: $work/strad
reports: reports
reference: {generation: 1, stride: 1, eps: 0.004, min_area: 0.02, grid_spacing: 0.25,
            coarser_factor: 2}
sweeps:
  scenes: {blocker-passing: $repo/scenes/analytic/blocker-passing.json}
  threads: 1
  profiles:
    default:
      error_levels: [0.05, 0.1]
      modes:
        static: {eps: [0.04, 0.02], min_area: [0.02], oracle: [bf]}
        spacetime: {eps: [0.04, 0.02], min_area: [default], oracle: [bf],
                    time_basis: [constant, linear]}
main_job: {enabled: false}
YAML
    snakemake_in --configfile "$work/config.yaml" -n --quiet >"$work/dry-run.txt" 2>&1 ||
      { cat "$work/dry-run.txt"; exit 1; }
    job_counts "$work/dry-run.txt" >"$work/counts.txt"
    expect_counts "$work/counts.txt" "all 1
reference 1
sweep 1
sweep_run 6"
    snakemake_in --configfile "$work/config.yaml" --cores 2 --quiet >"$work/run.txt" 2>&1 ||
      { cat "$work/run.txt"; exit 1; }
    /usr/bin/python3 - "$work/reports/sweeps/blocker-passing-sweep.json" <<'PY'
import json, sys
sweep = json.load(open(sys.argv[1]))
assert sweep["format"] == "strad-sweep/1", sweep["format"]
assert sorted(r["mode"] for r in sweep["runs"]) == ["spacetime"] * 4 + ["static"] * 2
# Each time basis is a variant of its own, with its own front.
bases = sorted(r["settings"]["time_basis"] for r in sweep["runs"] if r["mode"] == "spacetime")
assert bases == ["constant"] * 2 + ["linear"] * 2, bases
assert sorted(sweep["equal_error_speedup_by_oracle"]) == ["bf", "bf+linear"]
assert all("temporal_jump" in r for r in sweep["runs"])
assert all(r["error"]["max_rel_rms"] >= 0 for r in sweep["runs"])
assert [f["mode"] for f in sweep["fronts"]] == ["static"] + ["spacetime"] * 3
assert [e["error"] for e in sweep["equal_error_speedup"]] == [0.05, 0.1]
# `default` solves at the scene-relative default min area.
areas = {r["mode"]: r["settings"]["min_area"] for r in sweep["runs"]}
assert areas["static"] == 0.02 and areas["spacetime"] < 0.02, areas
PY
    # Nothing changed: nothing to do.
    snakemake_in --configfile "$work/config.yaml" -n >"$work/again.txt" 2>&1
    grep -q "Nothing to be done" "$work/again.txt" || { cat "$work/again.txt"; exit 1; }
    # A newer binary redoes the solves and the sweep, not the reference.
    touch "$work/strad"
    snakemake_in --configfile "$work/config.yaml" -n --quiet >"$work/rerun.txt" 2>&1
    job_counts "$work/rerun.txt" >"$work/counts.txt"
    expect_counts "$work/counts.txt" "all 1
sweep 1
sweep_run 6"
    ;;
  *)
    echo "usage: workflow_test.sh dry-run|sweep REPO STRAD" >&2
    exit 2
    ;;
esac
echo "workflow $what: ok"

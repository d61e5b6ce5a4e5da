// compareSweeps (comparison.h): `strad compare` of two strad-sweep/1 reports.
#include <map>

#include "solver/report/comparison.h"
#include "solver/report/sweep_report.h"
#include "solver/util/format.h"

namespace strad {

namespace {

// `what` names the levels' cost: "speedup" (in time) or "work speedup" (in modelled work).
std::string levelLabel(const SweepLevel& level, const std::string& what) {
  return level.level == "static default" ? what + " at static default"
                                         : what + " at " + formatNumber(level.speedup.error);
}

// Returns how many of BASE's runs NEW has.
size_t compareRuns(const SweepReport& base, const SweepReport& current,
                   const ComparisonLimits& limits, Comparison& comparison) {
  size_t matched = 0;
  std::map<std::string, const SweepRun*> currentRuns;
  for (const SweepRun& run : current.runs) currentRuns[runKey(run.solution)] = &run;
  for (const SweepRun& run : base.runs) {
    const auto found = currentRuns.find(runKey(run.solution));
    if (found == currentRuns.end()) {
      comparison.notes.push_back("NEW has no run " + runLabel(run.solution));
      continue;
    }
    const SweepRun& now = *found->second;
    ++matched;
    const double b = run.accuracy.error.max, c = now.accuracy.error.max;
    comparison.rows.push_back(
        {runLabel(run.solution) + ": error.max_rel_rms", b, c,
         "<= " + formatNumber(limits.maxRunErrorGrowth) + "x",
         c > b * limits.maxRunErrorGrowth && c - b > ComparisonLimits::kErrorFloor});
    comparison.rows.push_back({runLabel(run.solution) + ": timing.total_s",
                               run.solution.timing.total_s, now.solution.timing.total_s, "",
                               false});
    comparison.rows.push_back({runLabel(run.solution) + ": flicker", run.accuracy.flicker,
                               now.accuracy.flicker, "", false});
    addCountRows(comparison, runLabel(run.solution) + ": ", run.solution.counts,
                 now.solution.counts, limits);
  }
  return matched;
}

// The levels of `what` ("speedup" in time, "work speedup" in modelled work): a drop beyond
// the limit regresses, for `timed` levels only where the machines compare (a modelled work is
// the same on any machine).
void compareLevels(const std::vector<SweepLevel>& base, const std::vector<SweepLevel>& current,
                   const std::string& what, bool timed, const ComparisonLimits& limits,
                   Comparison& comparison) {
  const bool judged = !timed || !limits.machineIndependent;
  for (const SweepLevel& level : base) {
    const SweepLevel* now = nullptr;
    for (const SweepLevel& candidate : current)
      if (levelLabel(candidate, what) == levelLabel(level, what)) now = &candidate;
    const auto b = level.speedup.speedup();
    if (!now) {
      comparison.notes.push_back("NEW has no " + levelLabel(level, what));
      continue;
    }
    const auto c = now->speedup.speedup();
    if (b && !c) {
      comparison.notes.push_back(levelLabel(level, what) + ": NEW's fronts do not both reach " +
                                 formatNumber(now->speedup.error));
      continue;
    }
    ComparisonRow row{levelLabel(level, what), b, c, "", false};
    if (b && c && judged) {
      row.limit = ">= base / " + formatNumber(limits.maxSpeedupDrop);
      row.regressed = *c < *b / limits.maxSpeedupDrop;
    }
    comparison.rows.push_back(std::move(row));
  }
}

// The verdict holds only as far as the reference is the converged answer: an unconverged one
// is still one fixed solution both sweeps are judged against, so it is a note, not a refusal.
void noteReferenceConvergence(const std::string& which, const SweepReport& sweep,
                              Comparison& comparison) {
  if (!sweep.referenceConverged)
    comparison.notes.push_back(which +
                               "'s sweep does not say whether its reference converged (written "
                               "before reference.converged)");
  else if (!*sweep.referenceConverged)
    comparison.notes.push_back(which +
                               "'s reference did not converge: errors against it are not errors "
                               "against the converged answer");
}

}  // namespace

Comparison compareSweeps(const JsonDocument& base, const JsonDocument& current,
                         const ComparisonLimits& limits) {
  const SweepReport b = readSweepReport(base), c = readSweepReport(current);
  const JsonCursor at = current.root();
  if (b.sceneHash != c.sceneHash)
    at["scene_hash"].fail("differs from BASE's: the sweeps are not of the same scene file");
  if (b.referenceKey != c.referenceKey || b.referenceSelfError != c.referenceSelfError)
    at["reference"].fail(
        "differs from BASE's: errors against different references do not "
        "compare");
  Comparison comparison;
  noteReferenceConvergence("BASE", b, comparison);
  noteReferenceConvergence("NEW", c, comparison);
  compareLevels(b.levels, c.levels, "speedup", true, limits, comparison);
  compareLevels(b.workLevels, c.workLevels, "work speedup", false, limits, comparison);
  if (compareRuns(b, c, limits, comparison) == 0)
    at["runs"].fail("has none of BASE's runs (mode and settings): nothing to compare");
  return comparison;
}

}  // namespace strad

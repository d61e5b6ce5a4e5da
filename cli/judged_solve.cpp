#include "cli/judged_solve.h"

#include <iostream>

#include "baseline/solve.h"
#include "cli/progress_bar.h"
#include "solver/analysis/temporal_jump.h"
#include "solver/report/resource_usage.h"
#include "solver/report/sweep_report.h"
#include "solver/util/format.h"
#include "solver/util/timer.h"

namespace strad {

Solution solveInMode(const SolveSetup& setup, Mode mode, const SolutionObserver& observer) {
  Solution solution;
  {
    ProgressBar bar;
    solution = solve(setup, mode, bar.callback(), observer);
  }
  recordPeakRss(solution);
  warnIfNotConverged(solution, setup.scene().name);
  return solution;
}

namespace {

// The grid of `reference`, once it is known to fit the cap with the leaf and smooth radiosity
// of the reference and of a solution at each of its frames.
EvaluationGrid gridOf(const Reference& reference, const Scene& scene, uint64_t maxMemoryBytes) {
  EvaluationGrid::checkMemoryCap(scene, reference.gridSpacing,
                                 4.0 * double(reference.samples.frames.size()), maxMemoryBytes);
  return EvaluationGrid::withSpacing(scene, reference.gridSpacing);
}

}  // namespace

LoadedReference::LoadedReference(const std::string& path, const Scene& scene,
                                 const SolverSettings& settings)
    : file(path),
      reference(
          readReference(JsonDocument(path, kReferenceFormat, settings.maxMemoryBytes), scene)),
      grid(gridOf(reference, scene, settings.maxMemoryBytes)),
      summary(referenceSummaryToJson(reference, path)) {
  // Still a fixed solution to measure against, but not the converged answer errors are meant
  // to be measured against: the reports say "converged": false under "reference".
  if (!reference.converged)
    std::cerr << "warning: " << path
              << ": the reference did not converge (a frame of it or of its self-error's solves "
                 "stopped before converging): errors against it are not errors against the "
                 "converged answer, and its self-error does not bound its own error; the report "
                 "says \"converged\": false under \"reference\"\n";
}

JudgedSolution solveJudged(const SolveSetup& setup, Mode mode, const LoadedReference& reference,
                           const SolutionObserver& also) {
  GridFrameSampler sampler(reference.grid, reference.reference.samples.frames);
  TemporalJumps jumps(reference.grid, reference.reference.samples.frames);
  double jumpSeconds = 0;
  JudgedSolution judged;
  judged.solution =
      solveInMode(setup, mode, [&](const HierarchicalSolver& solver, FrameWindow window) {
        sampler.observe(solver.hierarchy(), window);
        const auto start = Clock::now();
        jumps.observe(solver.hierarchy(), window);
        jumpSeconds += secondsSince(start);
        if (also) also(solver, window);
      });
  judged.accuracy =
      errorAgainstReference(reference.grid, reference.reference.samples, sampler.finish());
  judged.accuracy.temporalJump = jumps.relativeTo(reference.reference.samples.radiosity);
  judged.evaluationSeconds = sampler.seconds() + jumpSeconds;
  warnIfReferenceTooCoarse(judged.accuracy.error.max, reference, runLabel(judged.solution));
  return judged;
}

void warnIfReferenceTooCoarse(double error, const LoadedReference& reference,
                              const std::string& run) {
  // The self-error bounds the reference's own error from above (its difference from the same
  // frames solved twice as coarse), so within 2x of it a run's error may be the reference's.
  const double selfError = reference.reference.selfErrorMax();
  if (!(error <= kReferenceMargin * selfError)) return;
  std::cerr << "warning: " << reference.file << ": the run " << run << " is "
            << formatNumber(100 * error) << " % from the reference, within "
            << formatNumber(kReferenceMargin) << "x of the reference's self-error ("
            << formatNumber(100 * selfError)
            << " %): the reference is too coarse to judge it; make a finer one\n";
}

}  // namespace strad

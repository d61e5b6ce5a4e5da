// Solving in either mode, and judging the solution against a reference as it is solved: what
// `strad solve --reference` and `strad sweep` share.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "solver/analysis/reference_error.h"
#include "solver/hr/solve_setup.h"
#include "solver/report/reference_report.h"

namespace strad {

// The solve sequence every solving command runs: solves in `mode` with a progress bar on a
// terminal (the observer hears each converged hierarchy), records the peak RSS and warns when
// the solve did not converge.
Solution solveInMode(const SolveSetup& setup, Mode mode, const SolutionObserver& observer = {});

// A reference file read for `scene` (InputError naming the file when it is not one of it),
// with the grid it was sampled on and the summary reports carry. ResourceError, before the
// grid is built, when the grid and the samples of the reference and of a solution judged
// against it would reach the cap of `settings` (maxMemoryBytes).
struct LoadedReference {
  LoadedReference(const std::string& file, const Scene& scene, const SolverSettings& settings);

  std::string file;
  Reference reference;
  EvaluationGrid grid;
  nlohmann::json summary;  // referenceSummaryToJson
};

struct JudgedSolution {
  Solution solution;
  ReferenceError accuracy;
  // Spent sampling the grid at the reference frames; inside total_s in static mode (the
  // observer runs in the frame loop), outside it in space-time mode.
  double evaluationSeconds = 0;
};

// A reference judges runs whose error is more than this many times its self-error.
inline constexpr double kReferenceMargin = 2;

// Warns on stderr, naming the reference file and `run`, when `error` (a run's max_rel_rms
// against the reference) is within kReferenceMargin of the reference's self-error.
void warnIfReferenceTooCoarse(double error, const LoadedReference& reference,
                              const std::string& run);

// `also` hears each converged hierarchy after the judging has.
JudgedSolution solveJudged(const SolveSetup& setup, Mode mode, const LoadedReference& reference,
                           const SolutionObserver& also = {});

inline Solution& solutionOf(Solution& run) {
  return run;
}
inline Solution& solutionOf(JudgedSolution& run) {
  return run.solution;
}

// Runs solve() `repeats` times and returns the run of median total_s (the lower middle one for
// an even count), every run's total_s in its repeatTotals_s when there were several. The
// numbers are the same at every run (solves are deterministic); only the times differ, and one
// time is noisy on a shared machine.
template <typename Solve>
auto medianRun(int repeats, Solve solve) {
  std::vector<decltype(solve())> runs;
  std::vector<double> totals;
  for (int i = 0; i < repeats; ++i) {
    runs.push_back(solve());
    totals.push_back(solutionOf(runs.back()).timing.total_s);
  }
  std::vector<size_t> order(runs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return totals[a] < totals[b]; });
  auto median = std::move(runs[order[(order.size() - 1) / 2]]);
  if (repeats > 1) solutionOf(median).repeatTotals_s = totals;
  return median;
}

}  // namespace strad

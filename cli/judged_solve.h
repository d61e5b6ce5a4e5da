// Solving in either mode, and judging the solution against a reference as it is solved: what
// `strad solve --reference` and `strad sweep` share.
#pragma once

#include <string>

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

JudgedSolution solveJudged(const SolveSetup& setup, Mode mode, const LoadedReference& reference);

}  // namespace strad

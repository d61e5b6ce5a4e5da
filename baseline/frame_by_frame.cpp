#include "baseline/frame_by_frame.h"

namespace strad {

std::unique_ptr<HierarchicalSolver> solveOneFrame(const SolveSetup& setup, int frame,
                                                  const Progress& progress) {
  auto solver = std::make_unique<HierarchicalSolver>(
      setup.placement(), setup.oracle(), withDefaultEps(setup.settings(), kFrameByFrameEps),
      FrameWindow{frame, frame + 1});
  solver->solve(progress);
  return solver;
}

Solution solveFrameByFrame(const SolveSetup& setup, const Progress& progress,
                           const SolutionObserver& observer) {
  const auto start = Clock::now();
  Solution solution = emptySolution("static", setup.placement(),
                                    withDefaultEps(setup.settings(), kFrameByFrameEps));
  const int frames = setup.frames();
  for (int k = 0; k < frames; ++k) {
    const auto solver = solveOneFrame(setup, k, [&](const ProgressReport& inFrame) {
      if (!progress) return;
      ProgressReport report = inFrame;
      report.frameBegin = k;
      report.frameEnd = k + 1;
      report.frames = frames;
      progress(report);
    });
    solution.timing += solver->timing();
    solution.counts += solver->counts();
    solution.hierarchyBytes = std::max(solution.hierarchyBytes, solver->peakBytes());
    solution.addFrame(solver->objectRadiosity(k));
    solution.converged = solution.converged && solver->converged();
    solution.lastChange = std::max(solution.lastChange, solver->lastChange());
    if (observer) observer(*solver, FrameWindow{k, k + 1});
  }
  // One visibility structure answers every frame: building it is part of the cost.
  solution.timing.total_s = setup.buildSeconds() + secondsSince(start);
  return solution;
}

}  // namespace strad

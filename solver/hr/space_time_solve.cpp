// The space-time driver: one HierarchicalSolver over the whole animation.
#include "solver/hr/space_time_solve.h"

namespace strad {

Solution solveSpaceTime(const SolveSetup& setup, const Progress& progress,
                        const SolutionObserver& observer) {
  const auto start = Clock::now();
  const FrameWindow all{0, setup.frames()};
  const SolverSettings settings =
      withDefaultEps(setup.settings(), spaceTimeDefaultEps(setup.placement()));
  HierarchicalSolver solver(setup.placement(), setup.oracle(), settings, all);
  solver.solve([&](const ProgressReport& inWindow) {
    if (!progress) return;
    ProgressReport report = inWindow;
    report.frameBegin = all.begin;
    report.frameEnd = all.end;
    report.frames = all.end;
    progress(report);
  });

  Solution solution = emptySolution("spacetime", setup.placement(), settings);
  solution.timing = solver.timing();
  solution.counts = solver.counts();
  solution.hierarchyBytes = solver.peakBytes();
  solution.sampleMemoBytes = solver.peakSampleMemoBytes();
  solution.converged = solver.converged();
  solution.lastChange = solver.lastChange();
  // Each frame from the leaves whose time range holds it.
  for (int k = 0; k < all.end; ++k) solution.addFrame(solver.objectRadiosity(k));
  solution.timing.total_s = setup.buildSeconds() + secondsSince(start);
  if (observer) observer(solver, all);
  return solution;
}

}  // namespace strad

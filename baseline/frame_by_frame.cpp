#include "baseline/frame_by_frame.h"

#include "baseline/solve_window.h"

namespace strad {

std::unique_ptr<HierarchicalSolver> solveOneFrame(const SolveSetup& setup, int frame,
                                                  const Progress& progress) {
  auto solver = std::make_unique<HierarchicalSolver>(setup.placement(), setup.oracle(),
                                                     setup.settings(Mode::FrameByFrame),
                                                     FrameWindow{frame, frame + 1});
  solver->solve(progress);
  return solver;
}

Solution solveFrameByFrame(const SolveSetup& setup, const Progress& progress,
                           const SolutionObserver& observer) {
  // One visibility structure answers every frame: building it is part of the cost.
  const double setupSeconds = setup.buildSeconds();
  const auto start = Clock::now();
  Solution solution = startSolution(setup, Mode::FrameByFrame);
  solution.visibilityBytes = setup.wholeAnimation().bytes();
  for (int k = 0; k < setup.frames(); ++k) {
    const FrameWindow frame{k, k + 1};
    const auto solver = solveOneFrame(setup, k, progressOfWindow(progress, frame, setup.frames()));
    addWindow(solution, *solver, frame);
    if (observer) observer(*solver, frame);
  }
  solution.timing.total_s = setupSeconds + secondsSince(start);
  solution.timing.direct_s += setupSeconds;
  return solution;
}

}  // namespace strad

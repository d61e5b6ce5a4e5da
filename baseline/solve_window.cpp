#include "baseline/solve_window.h"

#include <algorithm>

namespace strad {

Progress progressOfWindow(const Progress& progress, FrameWindow window, int frames) {
  if (!progress) return {};
  return [progress, window, frames](const ProgressReport& inWindow) {
    ProgressReport report = inWindow;
    report.frameBegin = window.begin;
    report.frameEnd = window.end;
    report.frames = frames;
    progress(report);
  };
}

Solution startSolution(const SolveSetup& setup, Mode mode) {
  return emptySolution(mode, setup.placement(), setup.settings(mode));
}

void addWindow(Solution& solution, const HierarchicalSolver& solver, FrameWindow window) {
  solution.timing += solver.timing();
  solution.counts += solver.counts();
  if (solver.peakBytes() > solution.hierarchyBytes) {
    solution.hierarchyBytes = solver.peakBytes();
    solution.hierarchyByKind = solver.peakBytesByKind();
  }
  solution.sampleMemoBytes = std::max(solution.sampleMemoBytes, solver.peakSampleMemoBytes());
  solution.converged = solution.converged && solver.converged();
  solution.precisionLimited = solution.precisionLimited || solver.precisionLimited();
  solution.lastChange = std::max(solution.lastChange, solver.lastChange());
  // Each frame from the leaves whose time range holds it.
  for (int k = window.begin; k < window.end; ++k) solution.addFrame(solver.objectRadiosity(k));
}

}  // namespace strad

// strad bench SCENE [--report FILE] [settings]: both modes on the same scene, each at its
// default eps unless --eps gives one for both, one report with both solutions and their
// comparison (SPEC sections 2 and 3).

#include "cli/commands.h"
#include "cli/judged_solve.h"
#include "cli/solver_options.h"
#include "solver/analysis/evaluation_grid.h"

namespace strad {

namespace {

// Grid points per face side where the two modes' radiosities are compared.
constexpr int kGridPointsPerSide = 4;

// Solves in both modes, static first: peak RSS only grows within a process, so the smaller
// static peak is read before the space-time solve can raise it.
nlohmann::json benchBothModes(const Scene& scene, const SolverSettings& settings,
                              const ReportContext& context) {
  const EvaluationGrid grid(scene, kGridPointsPerSide);
  const SolveSetup setup(scene, settings);
  std::vector<std::vector<Rgb>> staticGrid, spacetimeGrid;
  const Solution staticSolution = solveInMode(setup, Mode::FrameByFrame, grid.sampler(&staticGrid));
  const Solution spacetimeSolution =
      solveInMode(setup, Mode::SpaceTime, grid.sampler(&spacetimeGrid));
  return makeBenchReport(staticSolution, spacetimeSolution,
                         grid.relativeRms(staticGrid, spacetimeGrid),
                         grid.relativeRms(staticGrid, spacetimeGrid, false), scene, context);
}

}  // namespace

int runBenchCommand(const Arguments& arguments) {
  std::string scenePath, destination = "-";
  SolverSettings settings;
  CommandLine commandLine(
      "bench SCENE [--report FILE] [options]",
      "Solves SCENE in both modes (static and spacetime) and writes one strad-report/1 report\n"
      "holding both solutions and their comparison: speedup, memory ratio and the relative RMS\n"
      "radiosity difference per frame. Each mode runs at its own default eps unless --eps\n"
      "gives one for both (comparison.same_settings says which); every other setting is\n"
      "shared.");
  commandLine.addPositional("SCENE", "the scene file (strad-scene/1 JSON)", &scenePath);
  addReportOption(commandLine, &destination);
  addSolverOptions(commandLine, &settings);
  if (!commandLine.parse(arguments)) return 0;
  solveAndReport(scenePath, settings, destination, 2,
                 [&settings](const Scene& scene, const ReportContext& context) {
                   return benchBothModes(scene, settings, context);
                 });
  return 0;
}

}  // namespace strad

// strad solve SCENE --mode static|spacetime [--report FILE] [--reference FILE] [settings]

#include "cli/commands.h"
#include "cli/judged_solve.h"
#include "cli/solver_options.h"
#include "solver/report/solution_file.h"
#include "solver/report/sweep_report.h"
#include "solver/util/error.h"

namespace strad {

namespace {

// More would be a typo: a solve is timed well enough by its median of a few.
constexpr int kMaxRepeats = 100;

}  // namespace

int runSolveCommand(const Arguments& arguments) {
  std::string scenePath, destination = "-", referencePath, solutionPath;
  std::optional<Mode> mode;
  int repeats = 1;
  SolverSettings settings;
  CommandLine commandLine(
      "solve SCENE --mode static|spacetime [--report FILE] [--reference FILE] [options]",
      "Solves the whole animation of SCENE (a strad-scene/1 file) and writes a strad-report/1\n"
      "report. static: an independent hierarchical radiosity solution at every frame time;\n"
      "spacetime: one space-time hierarchy over the whole animation. With --reference, the\n"
      "report also holds \"accuracy\": the solution's error against that reference (what\n"
      "`strad sweep --collect` assembles into a sweep).");
  commandLine.addPositional("SCENE", "the scene file (strad-scene/1 JSON)", &scenePath);
  addModeOption(commandLine, &mode);
  addReportOption(commandLine, &destination);
  addReferenceOption(commandLine, &referencePath,
                     "a strad-reference/1 file of SCENE (strad reference): judge the solution "
                     "against it at its frames and add \"accuracy\" to the report");
  commandLine.addOption(
      "--repeat", "N",
      "solve N times and report the run of median total time, with every "
      "run's in timing.repeat_total_s: the numbers are the same at each run, "
      "the times are not (1 to 100; default 1)",
      [&repeats](const std::string& v) { repeats = parseInteger("--repeat", v, 1, kMaxRepeats); });
  commandLine.addOption("--save-solution", "FILE",
                        "also write the solution itself, every hierarchy it converged to, as a "
                        "strad-solution/1 file that `strad render --solution FILE` renders "
                        "without solving again (whole or not at all; with --repeat, the first "
                        "run's, as every run's is the same)",
                        [&solutionPath](const std::string& v) {
                          if (v.empty() || v == "-")
                            throw InputError("--save-solution", "needs a file name");
                          solutionPath = v;
                        });
  addSolverOptions(commandLine, &settings);
  if (!commandLine.parse(arguments)) return 0;
  if (!mode) throw InputError("--mode", "missing (static or spacetime)");
  if (!referencePath.empty()) refuseInputAsReport(destination, {referencePath});
  if (!solutionPath.empty()) {
    checkReportDestination(solutionPath);
    if (destination == solutionPath)
      throw InputError("--save-solution", "is the report's file: give each its own");
    if (!referencePath.empty()) refuseInputAsReport(solutionPath, {referencePath});
  }
  solveAndReport(
      scenePath, settings, destination, 1, [&](const Scene& scene, const ReportContext& context) {
        if (!solutionPath.empty()) checkNotAnInput(solutionPath, scene.sourceFiles);
        // Read before solving: a bad reference must not cost a solve.
        std::optional<LoadedReference> reference;
        if (!referencePath.empty()) reference.emplace(referencePath, scene, settings);
        const SolveSetup setup(scene, settings);
        std::optional<SolutionWriter> saved;
        if (!solutionPath.empty()) saved.emplace(solutionPath, scene, *mode, setup.settings(*mode));
        // Only the first run saves its hierarchies.
        SolutionObserver save;
        if (saved)
          save = [&](const HierarchicalSolver& solver, FrameWindow) {
            saved->add(solver.hierarchy());
          };
        const auto run = [&] {
          const SolutionObserver observer = std::exchange(save, {});
          return reference ? solveJudged(setup, *mode, *reference, observer)
                           : JudgedSolution{solveInMode(setup, *mode, observer), {}, 0};
        };
        const JudgedSolution judged = medianRun(repeats, run);
        if (saved) saved->commit();
        nlohmann::json report = makeSolveReport(judged.solution, scene, context);
        if (reference)
          report["accuracy"] =
              accuracyToJson(judged.accuracy, reference->summary, judged.evaluationSeconds);
        return report;
      });
  return 0;
}

}  // namespace strad

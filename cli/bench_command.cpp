// strad bench SCENE [--report FILE] [settings]: both modes on the same scene, each at its
// default eps unless --eps gives one for both, one report with both solutions and their
// comparison (SPEC sections 2 and 3).

#include <cstring>

#include "cli/commands.h"
#include "cli/judged_solve.h"
#include "cli/solver_options.h"
#include "solver/analysis/evaluation_grid.h"
#include "solver/report/report.h"
#include "solver/util/child_process.h"

namespace strad {

namespace {

// Grid points per face side where the two modes' radiosities are compared.
constexpr int kGridPointsPerSide = 4;

// One mode's solve and its radiosity sampled on the grid at every frame.
struct ModeRun {
  Solution solution;
  std::vector<std::vector<Rgb>> grid;
};

// Solves `mode` and samples it on the grid, and returns both in CBOR: the solution as a
// report's keys, the samples as raw floats (parsed into JSON numbers they would take some 30
// times the room).
std::string solveAndSample(const Scene& scene, const SolverSettings& settings,
                           const EvaluationGrid& grid, Mode mode) {
  const SolveSetup setup(scene, settings);
  std::vector<std::vector<Rgb>> samples;
  const Solution solution = solveInMode(setup, mode, grid.sampler(&samples));
  nlohmann::json frames = nlohmann::json::array();
  for (const std::vector<Rgb>& frame : samples) {
    const auto* first = reinterpret_cast<const uint8_t*>(frame.data());
    frames.push_back(nlohmann::json::binary({first, first + frame.size() * sizeof(Rgb)}));
  }
  const nlohmann::json run = {{"solution", solutionToJson(solution, scene)}, {"grid", frames}};
  const std::vector<uint8_t> cbor = nlohmann::json::to_cbor(run);
  return std::string(cbor.begin(), cbor.end());
}

ModeRun readModeRun(const std::string& bytes, Mode mode) {
  const nlohmann::json run = nlohmann::json::from_cbor(bytes);
  const std::string where = "the " + std::string(modeName(mode)) + " solve's result";
  ModeRun out{readSolution(JsonCursor(run["solution"], where, "/solution")), {}};
  for (const nlohmann::json& frame : run["grid"]) {
    const std::vector<uint8_t>& values = frame.get_binary();
    std::vector<Rgb>& rgb = out.grid.emplace_back(values.size() / sizeof(Rgb));
    std::memcpy(rgb.data(), values.data(), rgb.size() * sizeof(Rgb));
  }
  return out;
}

nlohmann::json benchBothModes(const Scene& scene, const SolverSettings& settings,
                              const ReportContext& context) {
  const EvaluationGrid grid(scene, kGridPointsPerSide);
  // Each mode in a process of its own, both forked from here, so that each peak RSS is the
  // mode's: in one process the space-time peak would sit on the heap frame by frame left.
  std::vector<std::function<std::string()>> modes;
  for (Mode mode : {Mode::FrameByFrame, Mode::SpaceTime})
    modes.push_back([&, mode] { return solveAndSample(scene, settings, grid, mode); });
  const std::vector<std::string> results = runInChildProcesses(modes);
  const ModeRun frameByFrame = readModeRun(results[0], Mode::FrameByFrame);
  const ModeRun spaceTime = readModeRun(results[1], Mode::SpaceTime);
  return makeBenchReport(frameByFrame.solution, spaceTime.solution,
                         grid.relativeRms(frameByFrame.grid, spaceTime.grid),
                         grid.relativeRms(frameByFrame.grid, spaceTime.grid, false), scene,
                         context);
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

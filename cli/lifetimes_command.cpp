// strad lifetimes SCENE [--report FILE] [--energy-threshold X] [settings]: the paper's section
// 3.1 experiment on link lifetimes across frames (SPEC section 2). The analysis and its
// definitions are in solver/link_lifetimes.h.

#include <chrono>

#include "cli/commands.h"
#include "cli/judged_solve.h"
#include "cli/solver_options.h"
#include "solver/analysis/link_lifetimes.h"
#include "solver/report/lifetimes_report.h"
#include "solver/util/memory_cap.h"

namespace strad {

namespace {

// Throws ResourceError (enforceMemoryCap) before the analyses of `links` more links would take
// the solver's elements and links, the frame's links (in pair order, so no analysis copies
// them) and every threshold's runs to the cap.
void checkAnalysisMemory(const SolverSettings& settings, const HierarchicalSolver& solver,
                         const std::vector<LinkLifetimeAnalysis>& analyses, size_t links) {
  uint64_t bytes = solver.bytes() + links * sizeof(FrameLink);
  for (const LinkLifetimeAnalysis& analysis : analyses) bytes += analysis.runBytesForFrame(links);
  enforceMemoryCap(settings.maxMemoryBytes, bytes,
                   "the link lifetimes of " + std::to_string(links) + " links at " +
                       std::to_string(analyses.size()) + " energy thresholds (estimated)");
}

// Solves every frame, feeding each converged frame's links to one analysis per threshold before
// its hierarchy is freed (the links and their energies are computed once), and returns the
// whole report: the static solution's keys with "mode": "lifetimes", the first threshold's
// "table1", "histogram", "coherence_bound" and the rest of lifetimesToJson, and "sensitivity":
// every threshold's summary.
nlohmann::json measureLinkLifetimes(const Scene& scene, const SolverSettings& settings,
                                    const std::vector<double>& energyThresholds,
                                    const ReportContext& context) {
  std::vector<LinkLifetimeAnalysis> analyses;
  for (double threshold : energyThresholds)
    analyses.emplace_back(scene.animation.frames, threshold);
  std::chrono::steady_clock::duration analysisTime{};
  const SolveSetup setup(scene, settings);
  const Solution solution =
      solveInMode(setup, Mode::FrameByFrame, [&](const HierarchicalSolver& solver, FrameWindow) {
        const auto start = std::chrono::steady_clock::now();
        checkAnalysisMemory(settings, solver, analyses, solver.links().size());
        const std::vector<FrameLink> links = frameLinksOf(scene, solver);
        for (LinkLifetimeAnalysis& analysis : analyses) analysis.addFrame(links);
        analysisTime += std::chrono::steady_clock::now() - start;
      });
  std::vector<LinkLifetimes> lifetimes;
  for (LinkLifetimeAnalysis& analysis : analyses) lifetimes.push_back(analysis.finish());

  nlohmann::json report = makeSolveReport(solution, scene, context);
  report["mode"] = "lifetimes";
  // total_s includes the analysis, which runs inside the frame loop.
  report["timing"]["analysis_s"] = std::chrono::duration<double>(analysisTime).count();
  // Moved in, not copied as update() would: the table can be large.
  nlohmann::json table = lifetimesToJson(lifetimes.front());
  for (auto& [key, value] : table.items()) report[key] = std::move(value);
  report["sensitivity"] = sensitivityToJson(lifetimes);
  return report;
}

}  // namespace

int runLifetimesCommand(const Arguments& arguments) {
  std::string scenePath, destination = "-";
  SolverSettings settings;
  std::vector<double> energyThresholds = {0.01};
  CommandLine commandLine(
      "lifetimes SCENE [--report FILE] [--energy-threshold X[,X...]] [options]",
      "Solves every frame of SCENE independently, matches links across frames and reports how\n"
      "long links stay valid: table1 (share of direct and indirect energy carried by links\n"
      "valid over the whole animation), a histogram of energy against lifetime in frames, and\n"
      "the coherence bound. A link stays valid while it joins the same two elements and its\n"
      "power A_r F B_s stays within the energy threshold of its value at the run's first frame.");
  commandLine.addPositional("SCENE", "the scene file (strad-scene/1 JSON)", &scenePath);
  addReportOption(commandLine, &destination);
  commandLine.addOption(
      "--energy-threshold", "X[,X...]",
      "a link stays the same while its energy differs from the energy at the first frame of "
      "its run by at most X relative (>= 0). A list computes every threshold from the same "
      "frame solves: the report's table1 and histogram are the first one's, and "
      "\"sensitivity\" holds every threshold's table1 and coherence bound (default " +
          formatNumber(energyThresholds.front()) +
          ". The paper does not give its threshold. 1 % is far above the solver's own noise on an "
          "unchanged link (its shadow rays are the same in every frame; the radiosity converges "
          "to --tolerance of the brightest) and small enough that reusing the link would not "
          "visibly change the image; larger values count slowly changing indirect light as "
          "constant)",
      [&energyThresholds](const std::string& v) {
        energyThresholds = parseDistinctList(
            "--energy-threshold", v, parseNonNegativeNumber,
            [](double x) { return formatNumber(x); },
            "each threshold is computed once, and compare matches thresholds by value");
      });
  addSolverOptions(commandLine, &settings);
  if (!commandLine.parse(arguments)) return 0;
  solveAndReport(scenePath, settings, destination, 1,
                 [&](const Scene& scene, const ReportContext& context) {
                   return measureLinkLifetimes(scene, settings, energyThresholds, context);
                 });
  return 0;
}

}  // namespace strad

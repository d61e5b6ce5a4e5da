// strad sweep SCENE --reference FILE [--modes LIST] [--eps LIST] [--min-area LIST]
// [--oracle LIST] [--time-basis LIST] [--report FILE], or --collect RUN[,RUN...]: runs judged
// against a reference, with each mode's Pareto front and the equal-error speedups (SPEC section 5).

#include <algorithm>
#include <array>
#include <map>
#include <optional>

#include "cli/commands.h"
#include "cli/judged_solve.h"
#include "cli/solver_options.h"
#include "solver/hr/oracle.h"
#include "solver/report/schema.h"
#include "solver/report/sweep_report.h"
#include "solver/util/error.h"

namespace strad {

namespace {

struct SweepPlan {
  std::string referencePath;
  std::optional<std::vector<Mode>> modes;
  std::optional<std::vector<std::string>> oracles, timeBases, clusterings, collect;
  std::optional<std::vector<double>> eps, minAreas;
  std::vector<double> errorLevels = {0.05, 0.10};
  SolverSettings settings;  // the values of the flags that are not swept
};

// The swept time bases; without --time-basis, each mode's default.
std::vector<std::optional<TimeBasis>> timeBasesOf(const SweepPlan& plan) {
  if (!plan.timeBases) return {std::nullopt};
  std::vector<std::optional<TimeBasis>> bases;
  for (const std::string& name : *plan.timeBases) bases.push_back(timeBasisNamed(name));
  return bases;
}

std::vector<SweepRun> solveEveryCombination(const Scene& scene, const SweepPlan& plan,
                                            const LoadedReference& reference) {
  const SolverSettings defaults;
  // Without --eps, each mode at its own default.
  const std::vector<std::optional<double>> epsList =
      plan.eps ? std::vector<std::optional<double>>(plan.eps->begin(), plan.eps->end())
               : std::vector<std::optional<double>>{std::nullopt};
  std::vector<SweepRun> runs;
  for (Mode mode : plan.modes.value_or(std::vector<Mode>(kModes.begin(), kModes.end())))
    for (const std::optional<double>& eps : epsList)
      for (double minArea : plan.minAreas.value_or(std::vector<double>{defaults.minArea}))
        for (const std::string& oracle :
             plan.oracles.value_or(std::vector<std::string>{defaults.oracle}))
          for (const std::optional<TimeBasis>& basis : timeBasesOf(plan))
            for (const std::string& clustering : plan.clusterings.value_or(
                     std::vector<std::string>{clusteringName(defaults.clustering)})) {
              SolverSettings settings = plan.settings;
              settings.eps = eps;
              settings.minArea = minArea;
              settings.oracle = oracle;
              settings.timeBasis = basis;
              settings.clustering = *clusteringNamed(clustering);
              // A swept setting is given, a list or not.
              if (plan.eps) settings.given->insert("eps");
              if (plan.minAreas) settings.given->insert("min_area");
              if (plan.oracles) settings.given->insert("oracle");
              if (plan.timeBases) settings.given->insert("time_basis");
              if (plan.clusterings) settings.given->insert("clustering");
              const SolveSetup setup(scene, settings);
              JudgedSolution judged = solveJudged(setup, mode, reference);
              runs.push_back({std::move(judged.solution), judged.accuracy});
            }
  return runs;
}

// A solve report judged against the same reference (strad solve --reference) as a run.
SweepRun readJudgedReport(const std::string& path, const Scene& scene,
                          const LoadedReference& reference, uint64_t maxMemoryBytes) {
  const JsonDocument document(path, kReportFormat, maxMemoryBytes);
  const JsonCursor c = document.root();
  if (c["scene_hash"].string() != scene.contentHash)
    c["scene_hash"].fail("is not the scene's (" + scene.contentHash + "): a run of another scene");
  if (!modeNamed(c["mode"].string()))
    c["mode"].fail("is \"" + c["mode"].string() +
                   "\"; a sweep collects solve reports (static or spacetime)");
  const JsonCursor accuracy = c["accuracy"];
  const JsonCursor judgedBy = accuracy["reference"];
  const Reference& r = reference.reference;
  if (referenceKey(judgedBy) != referenceKey(r) ||
      judgedBy["frames"].value() != nlohmann::json(r.samples.frames) ||
      judgedBy["scene_hash"].string() != r.sceneHash)
    judgedBy.fail("judged against another reference than " + reference.file);
  // The same reference values sampled on another grid would be another reference.
  const JsonCursor spacing = judgedBy["grid_spacing_m"];
  if (spacing.number() != r.gridSpacing)
    spacing.fail("is " + spacing.value().dump() + " but " + reference.file + "'s grid is " +
                 formatNumber(r.gridSpacing) + " m: errors on another evaluation grid");
  return {readSolution(c), readAccuracy(accuracy, r.samples.frames.size())};
}

// Each run once: collecting a run twice, or two runs of the same mode and settings (all but
// threads), is refused naming the second file. Each report is read within the memory cap (the
// default: --collect takes no --max-memory).
std::vector<SweepRun> collectRuns(const std::vector<std::string>& paths, const Scene& scene,
                                  const LoadedReference& reference, uint64_t maxMemoryBytes) {
  std::vector<SweepRun> runs;
  std::map<std::string, std::string> fileOf;  // by runKey
  for (const std::string& path : paths) {
    SweepRun run = readJudgedReport(path, scene, reference, maxMemoryBytes);
    const auto [first, added] = fileOf.emplace(runKey(run.solution), path);
    if (!added)
      throw InputError(path + ":/settings", "the same mode and settings as " + first->second +
                                                "'s run: a sweep holds each run once");
    runs.push_back(std::move(run));
  }
  // Once every run is known to be collected: a refusal is then the only line on stderr.
  for (size_t i = 0; i < runs.size(); ++i)
    warnIfReferenceTooCoarse(runs[i].accuracy.error.max, reference, paths[i]);
  return runs;
}

// A list flag's items, each once (parseDistinctList): a sweep solves or collects each
// combination once.
template <typename Parse, typename Show>
auto parseSweptList(const std::string& flag, const std::string& text, Parse parseItem, Show show) {
  return parseDistinctList(flag, text, parseItem, show, "a sweep runs each item once");
}

// The flags --collect goes with; the others set how runs are solved, which it does not do.
constexpr std::array kCollectFlags = {"--reference", "--collect", "--error-levels", "--report"};

}  // namespace

int runSweepCommand(const Arguments& arguments) {
  std::string scenePath, destination = "-";
  SweepPlan plan;
  CommandLine commandLine(
      "sweep SCENE --reference FILE [--modes LIST] [--eps LIST] [--min-area LIST] "
      "[--oracle LIST] [--time-basis LIST] [--report FILE] [options]\n"
      "       strad sweep SCENE --reference FILE --collect RUN[,RUN...] [--report FILE]",
      "Solves SCENE at every combination of the listed modes and settings (comma-separated\n"
      "lists), judges each run against the reference (strad reference) and writes a\n"
      "strad-sweep/1 report: each run's time, memory, counts, error, smooth error and\n"
      "flicker; each mode's Pareto front of time against max error; and the equal-error\n"
      "speedups, static time over space-time time where both fronts reach an error,\n"
      "interpolated log-log, at the static default run's error and at --error-levels. The\n"
      "runs share one process, so peak_rss_bytes is the process's peak so far. --collect\n"
      "assembles the same report from solve reports made with `strad solve --reference FILE`\n"
      "(one process each, as the workflow runs them).");
  commandLine.addPositional("SCENE", "the scene file (strad-scene/1 JSON)", &scenePath);
  addReferenceOption(commandLine, &plan.referencePath,
                     "the strad-reference/1 file of SCENE (required)");
  const auto text = [](const std::string&, const std::string& item) { return item; };
  // An item that must be one of `names`.
  const auto among = [](std::vector<std::string> names) {
    return [names = std::move(names)](const std::string& flag, const std::string& item) {
      return parseChoice(flag, item, names);
    };
  };
  const auto name = [](Mode mode) { return std::string(modeName(mode)); };
  const auto number = [](double x) { return formatNumber(x); };
  const auto itself = [](const std::string& item) { return item; };
  commandLine.addOption(
      "--modes", "LIST", "static, spacetime or both (default static,spacetime)",
      [&](const std::string& v) { plan.modes = parseSweptList("--modes", v, parseMode, name); });
  commandLine.addOption(
      "--eps", "LIST",
      epsHelp() + "; the values to sweep, each >= 0, each once (default " + epsDefaultHelp() + ")",
      [&](const std::string& v) {
        plan.eps = parseSweptList("--eps", v, parseNonNegativeNumber, number);
      });
  commandLine.addOption("--min-area", "LIST",
                        "smallest element areas to sweep, m^2, each > 0, each once (default: the "
                        "default fraction of the scene's total area, --min-area-fraction's)",
                        [&](const std::string& v) {
                          plan.minAreas =
                              parseSweptList("--min-area", v, parsePositiveNumber, number);
                        });
  commandLine.addOption("--oracle", "LIST",
                        "oracles to sweep, among " + oracleNames() + ", each once (default " +
                            SolverSettings{}.oracle + ")",
                        [&](const std::string& v) {
                          plan.oracles =
                              parseSweptList("--oracle", v, among(knownOracleNames()), itself);
                        });
  commandLine.addOption(
      "--time-basis", "LIST",
      "time bases to sweep, among " + commaList(timeBasisNames()) +
          ", each once (default: each mode's, linear in space-time where something moves "
          "relative to something else, else constant)",
      [&](const std::string& v) {
        plan.timeBases = parseSweptList("--time-basis", v, among(timeBasisNames()), itself);
      });
  commandLine.addOption(
      "--clustering", "LIST",
      "clusterings to sweep, among " + commaList(clusteringNames()) + ", each once (default " +
          std::string(clusteringName(SolverSettings{}.clustering)) + ")",
      [&](const std::string& v) {
        plan.clusterings = parseSweptList("--clustering", v, among(clusteringNames()), itself);
      });
  commandLine.addOption("--error-levels", "LIST",
                        "errors (max_rel_rms, each > 0, each once) at which to give the "
                        "equal-error speedup, besides the static default run's (default 0.05,0.1)",
                        [&](const std::string& v) {
                          plan.errorLevels =
                              parseSweptList("--error-levels", v, parsePositiveNumber, number);
                        });
  commandLine.addOption(
      "--collect", "RUN[,RUN...]",
      "assemble the sweep from these solve reports (strad solve --reference FILE), each once, "
      "instead of solving; only with --reference, --error-levels and --report",
      [&](const std::string& v) { plan.collect = parseSweptList("--collect", v, text, itself); });
  addReportOption(commandLine, &destination);
  addConvergenceOptions(commandLine, &plan.settings);
  if (!commandLine.parse(arguments)) return 0;
  if (plan.referencePath.empty()) throw InputError("--reference", "missing (the reference file)");
  if (plan.collect)
    for (const std::string& flag : commandLine.givenFlags())
      if (std::find(kCollectFlags.begin(), kCollectFlags.end(), flag) == kCollectFlags.end())
        throw InputError(flag,
                         "not with --collect, which takes the runs' settings from their reports "
                         "and solves nothing");
  std::vector<std::string> inputs = plan.collect.value_or(std::vector<std::string>{});
  inputs.push_back(plan.referencePath);
  refuseInputAsReport(destination, inputs);
  solveAndReport(
      scenePath, plan.settings, destination, 0,
      [&plan](const Scene& scene, const ReportContext& context) {
        const LoadedReference reference(plan.referencePath, scene, plan.settings);
        std::vector<SweepRun> runs;
        if (plan.collect) {
          runs = collectRuns(*plan.collect, scene, reference, plan.settings.maxMemoryBytes);
        } else {
          runs = solveEveryCombination(scene, plan, reference);
        }
        return makeSweepReport(runs, reference.summary, plan.errorLevels, scene, context);
      });
  return 0;
}

}  // namespace strad

#include "solver/report/sweep_report.h"

#include <algorithm>
#include <set>

#include "solver/analysis/work_model.h"
#include "solver/report/schema.h"
#include "solver/scene/placement.h"
#include "solver/util/format.h"

namespace strad {

namespace {

using nlohmann::json;

constexpr const char* kStaticDefault = "static default";

std::vector<TradePoint> pointsOf(const std::vector<SweepRun>& runs, Mode mode,
                                 const std::string& oracle = "", TradeCost cost = TradeCost::Time) {
  std::vector<TradePoint> points;
  for (size_t i = 0; i < runs.size(); ++i) {
    const Solution& s = runs[i].solution;
    if (s.mode != mode || (!oracle.empty() && refinementVariant(s.settings) != oracle)) continue;
    const double seconds =
        cost == TradeCost::Time ? s.timing.total_s : modelledWork(s.counts, s.mode).total_s();
    points.push_back({seconds, runs[i].accuracy.error.max, i});
  }
  return points;
}

// The refinement variants (refinementVariant) the runs of `mode` used.
std::set<std::string> oraclesOf(const std::vector<SweepRun>& runs, Mode mode) {
  std::set<std::string> oracles;
  for (const SweepRun& r : runs)
    if (r.solution.mode == mode) oracles.insert(refinementVariant(r.solution.settings));
  return oracles;
}

json frontToJson(Mode mode, const std::vector<std::string>& oracles,
                 const std::vector<TradePoint>& front) {
  json indices = json::array();
  for (const TradePoint& p : front) indices.push_back(p.run);
  return {{"mode", modeName(mode)}, {"oracles", oracles}, {"runs", std::move(indices)}};
}

// Per mode, the front of all its runs; and per oracle too when the mode ran several.
json frontsToJson(const std::vector<SweepRun>& runs) {
  json fronts = json::array();
  for (Mode mode : kModes) {
    const std::set<std::string> oracles = oraclesOf(runs, mode);
    if (oracles.empty()) continue;
    const std::vector<std::string> all(oracles.begin(), oracles.end());
    fronts.push_back(frontToJson(mode, all, paretoFront(pointsOf(runs, mode))));
    if (oracles.size() > 1)
      for (const std::string& oracle : all)
        fronts.push_back(frontToJson(mode, {oracle}, paretoFront(pointsOf(runs, mode, oracle))));
  }
  return fronts;
}

// The run of `mode` at its default settings, as a solve of `scene` resolves them.
std::optional<size_t> defaultRun(const std::vector<SweepRun>& runs, Mode mode, const Scene& scene) {
  const std::string defaults =
      resultSettingsKey(resolveSettings(SolverSettings{}, mode, Placement(scene)));
  for (size_t i = 0; i < runs.size(); ++i)
    if (runs[i].solution.mode == mode && resultSettingsKey(runs[i].solution.settings) == defaults)
      return i;
  return std::nullopt;
}

json levelToJson(const SweepLevel& l) {
  json entry = {{"error", l.speedup.error}, {"level", l.level}};
  // Absent rather than null where a front does not bracket the error (SPEC section 4: no null
  // where a number belongs); "unreached" says which.
  json unreached = json::array();
  if (l.speedup.baselineSeconds)
    entry["static_s"] = *l.speedup.baselineSeconds;
  else
    unreached.push_back("static");
  if (l.speedup.candidateSeconds)
    entry["spacetime_s"] = *l.speedup.candidateSeconds;
  else
    unreached.push_back("spacetime");
  if (const auto speedup = l.speedup.speedup()) entry["speedup"] = *speedup;
  if (!unreached.empty()) entry["unreached"] = std::move(unreached);
  // A front wholly below the error reaches it at no more than its fastest run's time.
  if (l.speedup.baselineAtMost) entry["static_at_most_s"] = *l.speedup.baselineAtMost;
  if (l.speedup.candidateAtMost) entry["spacetime_at_most_s"] = *l.speedup.candidateAtMost;
  if (!l.oracle.empty()) entry["spacetime_oracle"] = l.oracle;
  if (const auto bound = l.speedup.speedupAtLeast()) entry["speedup_at_least"] = *bound;
  if (const auto bound = l.speedup.speedupAtMost()) entry["speedup_at_most"] = *bound;
  return entry;
}

json sweepRunToJson(const SweepRun& run) {
  const Solution& s = run.solution;
  json j = {{"mode", modeName(s.mode)},
            {"settings", s.settings},
            {"timing", timingToJson(s)},
            {"memory", memoryToJson(s)},
            {"counts", s.counts},
            {"work", workToJson(s.counts, s.mode)},
            {"error", run.accuracy.error},
            {"smooth_error", run.accuracy.smoothError},
            {"flicker", run.accuracy.flicker}};
  if (run.accuracy.temporalJump) j["temporal_jump"] = *run.accuracy.temporalJump;
  if (s.settings.given) j["default_settings"] = defaultSettingKeys(s.settings);
  return j;
}

double readNonNegative(const JsonCursor& c) {
  const double x = c.number();
  if (x < 0) c.fail("must not be negative");
  return x;
}

SweepRun readRun(const JsonCursor& c, size_t frames) {
  SweepRun run;
  run.solution.mode = readMode(c["mode"]);
  run.solution.settings = readSettings(c["settings"]);
  if (const auto defaults = c.find("default_settings"))
    run.solution.settings.given = givenSettingKeys(*defaults);
  readTiming(c["timing"], run.solution);
  readMemory(c["memory"], run.solution);
  run.solution.counts = readCounts(c["counts"]);
  run.accuracy.error = readDifference(c["error"], frames);
  run.accuracy.smoothError = readDifference(c["smooth_error"], frames);
  run.accuracy.flicker = readNonNegative(c["flicker"]);
  if (const auto jump = c.find("temporal_jump"))
    run.accuracy.temporalJump = readDifference(*jump, frames);
  return run;
}

std::optional<double> readOptional(const JsonCursor& c, std::string_view key) {
  if (const auto at = c.find(key)) return readNonNegative(*at);
  return std::nullopt;
}

std::vector<SweepLevel> readLevels(const JsonCursor& c) {
  std::vector<SweepLevel> levels;
  for (const JsonCursor& entry : c.elements()) {
    SweepLevel level;
    level.level = entry["level"].string();
    level.speedup.error = readNonNegative(entry["error"]);
    level.speedup.baselineSeconds = readOptional(entry, "static_s");
    level.speedup.candidateSeconds = readOptional(entry, "spacetime_s");
    level.speedup.baselineAtMost = readOptional(entry, "static_at_most_s");
    level.speedup.candidateAtMost = readOptional(entry, "spacetime_at_most_s");
    if (const auto oracle = entry.find("spacetime_oracle")) level.oracle = oracle->string();
    levels.push_back(std::move(level));
  }
  return levels;
}

}  // namespace

std::string resultSettingsKey(const SolverSettings& settings) {
  std::string key;
  for (const auto& [name, value] : namedSettings(settings))
    if (name != kThreadsKey) key += (key.empty() ? "" : " ") + name + "=" + value.dump();
  return key;
}

std::string runKey(const Solution& solution) {
  return std::string(modeName(solution.mode)) + " " + resultSettingsKey(solution.settings);
}

std::string refinementVariant(const SolverSettings& settings) {
  std::string variant = settings.oracle;
  if (settings.timeBasis.value() != TimeBasis::Constant)
    variant += "+" + std::string(timeBasisName(settings.timeBasis.value()));
  if (settings.clustering != Clustering::Off) variant += "+clusters";
  return variant;
}

std::string runLabel(const Solution& solution) {
  const SolverSettings& s = solution.settings;
  return std::string(modeName(solution.mode)) + " eps " + formatNumber(s.eps.value()) + " area " +
         formatNumber(s.minArea) + " " + refinementVariant(s);
}

std::vector<SweepLevel> equalErrorLevels(const std::vector<SweepRun>& runs,
                                         const std::vector<double>& givenLevels, const Scene& scene,
                                         const std::string& oracle, TradeCost cost) {
  const std::vector<TradePoint> staticFront =
      paretoFront(pointsOf(runs, Mode::FrameByFrame, "", cost));
  std::vector<std::string> oracles;
  if (!oracle.empty())
    oracles.push_back(oracle);
  else
    for (const std::string& each : oraclesOf(runs, Mode::SpaceTime)) oracles.push_back(each);
  std::vector<std::vector<TradePoint>> spacetimeFronts;
  for (const std::string& each : oracles)
    spacetimeFronts.push_back(paretoFront(pointsOf(runs, Mode::SpaceTime, each, cost)));
  const auto level = [&](const char* name, double error) {
    SweepLevel l{name, equalErrorSpeedup(staticFront, spacetimeFronts, error), ""};
    if (oracles.size() > 1 && l.speedup.candidate) l.oracle = oracles[*l.speedup.candidate];
    return l;
  };
  std::vector<SweepLevel> levels;
  if (const auto i = defaultRun(runs, Mode::FrameByFrame, scene))
    levels.push_back(level(kStaticDefault, runs[*i].accuracy.error.max));
  for (double error : givenLevels) levels.push_back(level("given", error));
  return levels;
}

json accuracyToJson(const ReferenceError& accuracy, const json& reference,
                    double evaluationSeconds) {
  json j = {{"reference", reference},
            {"error", accuracy.error},
            {"smooth_error", accuracy.smoothError},
            {"flicker", accuracy.flicker},
            {"evaluation_s", evaluationSeconds}};
  if (accuracy.temporalJump) j["temporal_jump"] = *accuracy.temporalJump;
  return j;
}

ReferenceError readAccuracy(const JsonCursor& c, size_t frames) {
  ReferenceError accuracy;
  accuracy.error = readDifference(c["error"], frames);
  accuracy.smoothError = readDifference(c["smooth_error"], frames);
  accuracy.flicker = readNonNegative(c["flicker"]);
  // Reports before the jumps were measured have none.
  if (const auto jump = c.find("temporal_jump"))
    accuracy.temporalJump = readDifference(*jump, frames);
  return accuracy;
}

json makeSweepReport(const std::vector<SweepRun>& runs, const json& reference,
                     const std::vector<double>& givenLevels, const Scene& scene,
                     const ReportContext& context) {
  json runsJson = json::array();
  for (const SweepRun& run : runs) runsJson.push_back(sweepRunToJson(run));
  json defaults = json::object();
  for (Mode mode : kModes)
    if (const auto i = defaultRun(runs, mode, scene)) defaults[modeName(mode)] = *i;
  json levels = json::array(), workLevels = json::array();
  for (const SweepLevel& level : equalErrorLevels(runs, givenLevels, scene))
    levels.push_back(levelToJson(level));
  for (const SweepLevel& level : equalErrorLevels(runs, givenLevels, scene, "", TradeCost::Work))
    workLevels.push_back(levelToJson(level));
  // Each space-time oracle's own front against the static one, when the sweep ran several.
  json byOracle = json::object();
  const std::set<std::string> oracles = oraclesOf(runs, Mode::SpaceTime);
  if (oracles.size() > 1)
    for (const std::string& oracle : oracles)
      for (const SweepLevel& level : equalErrorLevels(runs, givenLevels, scene, oracle))
        byOracle[oracle].push_back(levelToJson(level));
  return {
      {"format", kSweepFormat},
      {"scene", scene.name},
      {"scene_hash", scene.contentHash},
      {"scene_path", context.scenePath},
      {"frames", scene.animation.frames},
      {"reference", reference},
      {"runs", std::move(runsJson)},
      {"fronts", frontsToJson(runs)},
      {"default_runs", std::move(defaults)},
      {"equal_error_speedup", std::move(levels)},
      {"equal_error_speedup_by_oracle", std::move(byOracle)},
      {"equal_work_speedup", std::move(workLevels)},
      {"definitions",
       {{"error",
         "per reference frame, relative RMS difference of the leaf radiosity against the "
         "reference's, area-weighted over the non-emitting faces on the reference's grid"},
        {"smooth_error", "the same between the smooth reconstructions (render --smooth)"},
        {"flicker",
         "RMS over consecutive reference frames of the change in the solution minus the "
         "change in the reference, relative to the reference's RMS at the two frames"},
        {"temporal_jump",
         "per reference frame, over the frame boundaries up to the next reference frame: "
         "the RMS over the non-emitting grid points of the largest jump of the "
         "reconstruction where a point's time leaf changes (frame by frame: the whole "
         "change between frames), relative to the reference's RMS at the frame"},
        {"fronts",
         "run indices of each Pareto front of timing.total_s against "
         "error.max_rel_rms, fastest first"},
        {"equal_error_speedup",
         "time each mode's front needs to reach the error, interpolated log-log between "
         "the runs that bracket it, and static_s / spacetime_s; spacetime_s is the least "
         "over the space-time oracles, each on its own front (spacetime_oracle names the "
         "fastest); a front that does not "
         "bracket the error is listed in unreached; one whose every run is below the "
         "error reaches it at no more than its fastest run's time (static_at_most_s, "
         "spacetime_at_most_s), which bounds the speedup (speedup_at_least, "
         "speedup_at_most)"},
        {"equal_error_speedup_by_oracle",
         "the same with each space-time oracle's own front, when the sweep ran several"},
        {"work",
         "a run's counts weighted by its mode's unit costs, measured once (seconds of one thread): "
         "rays_s, form_factors_s and gather_s (links gathered over, summed over the "
         "steps), adding up to modelled_s; the same input and settings give the same "
         "work on any machine at any load"},
        {"equal_work_speedup",
         "equal_error_speedup with each run's work.modelled_s in place of its "
         "timing.total_s (static_s and spacetime_s are modelled seconds), on fronts of "
         "modelled work against error"}}},
      {"run", runToJson(context.run)}};
}

std::string referenceKey(const Reference& reference) {
  return reference.method == ReferenceMethod::PathTracing ? pathTracingKey(reference.pathTracing)
                                                          : resultSettingsKey(reference.settings);
}

std::string referenceKey(const JsonCursor& summary) {
  // A path-traced reference has no solver settings (summaries before it were all solved).
  if (const auto traced = summary.find("path_tracing"))
    return pathTracingKey(readPathTracing(*traced));
  return resultSettingsKey(readSettings(summary["settings"]));
}

SweepReport readSweepReport(const JsonDocument& document) {
  const JsonCursor c = document.root();
  SweepReport sweep;
  sweep.scene = c["scene"].string();
  sweep.sceneHash = c["scene_hash"].string();
  const JsonCursor reference = c["reference"];
  sweep.referenceKey = referenceKey(reference);
  sweep.referenceSelfError = readNonNegative(reference["self_error"]);
  if (const auto converged = reference.find("converged"))
    sweep.referenceConverged = converged->boolean();
  const size_t frames = reference["frames"].elements().size();
  if (frames == 0) reference["frames"].fail("no frame");
  for (const JsonCursor& run : c["runs"].elements()) sweep.runs.push_back(readRun(run, frames));
  // strad sweep solves or collects at least one run.
  if (sweep.runs.empty()) c["runs"].fail("no run: nothing to compare");
  sweep.levels = readLevels(c["equal_error_speedup"]);
  if (const auto work = c.find("equal_work_speedup")) sweep.workLevels = readLevels(*work);
  return sweep;
}

}  // namespace strad

// "strad-sweep/1" reports (SPEC section 5): runs of one scene at many settings, each judged
// against one reference, with each mode's Pareto front (time against max_rel_rms) and the
// equal-error speedups read off the fronts. Built by `strad sweep`, from its own solves or
// from solve reports that carry "accuracy" (`strad solve --reference`), and read back by
// `strad compare`.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "solver/analysis/pareto.h"
#include "solver/analysis/reference_error.h"
#include "solver/report/reference_report.h"

namespace strad {

inline constexpr const char* kSweepFormat = "strad-sweep/1";

// One solve judged against the reference (its objects are not kept).
struct SweepRun {
  Solution solution;
  ReferenceError accuracy;
};

// One entry of equal_error_speedup: static is the baseline, spacetime the candidate.
struct SweepLevel {
  std::string level;  // "static default" (the static run at the default settings) or "given"
  EqualErrorSpeedup speedup;
  // The space-time oracle whose front gave spacetime_s (or its bound), when several ran.
  std::string oracle;
};

// What the fronts trade against error: each run's measured timing.total_s, or its modelled
// work (solver/analysis/work_model.h), which the machine's load does not move.
enum class TradeCost { Time, Work };

// The error levels the sweep reads the fronts at: the static default run's max_rel_rms when
// the sweep has that run (at the defaults as `scene` resolves them), then `givenLevels`.
// The space-time side is `oracle`'s front, or when it is empty the fastest oracle at each
// level, each on its own front (equalErrorSpeedup over several fronts).
std::vector<SweepLevel> equalErrorLevels(const std::vector<SweepRun>& runs,
                                         const std::vector<double>& givenLevels, const Scene& scene,
                                         const std::string& oracle = "",
                                         TradeCost cost = TradeCost::Time);

// The "accuracy" object a solve report judged against a reference carries: "reference"
// (referenceSummaryToJson), "error", "smooth_error", "flicker", "evaluation_s".
nlohmann::json accuracyToJson(const ReferenceError& accuracy, const nlohmann::json& reference,
                              double evaluationSeconds);
// The errors hold one value at each of the reference's `frames` frames.
ReferenceError readAccuracy(const JsonCursor& c, size_t frames);

nlohmann::json makeSweepReport(const std::vector<SweepRun>& runs, const nlohmann::json& reference,
                               const std::vector<double>& givenLevels, const Scene& scene,
                               const ReportContext& context);

// A strad-sweep/1 document read back: its runs (at least one, with errors at each of the
// reference's frames) and equal-error entries, every key checked.
struct SweepReport {
  std::string scene, sceneHash;
  // What the reference's values depend on: pathTracingKey, or its settings' resultSettingsKey.
  std::string referenceKey;
  double referenceSelfError = 0;
  // reference.converged; none in sweeps written before it.
  std::optional<bool> referenceConverged;
  std::vector<SweepRun> runs;
  std::vector<SweepLevel> levels;
  std::vector<SweepLevel> workLevels;  // equal_work_speedup; none in sweeps written before it
};
SweepReport readSweepReport(const JsonDocument& document);

// The run's settings that change its result, as "eps=0.001 min_area=0.004 oracle=bf ...":
// threads only changes the time.
std::string resultSettingsKey(const SolverSettings& settings);

// What a reference's values depend on, as one line: the paths of a path-traced reference
// (pathTracingKey), the settings of a solved one (resultSettingsKey). Of a reference, or of its
// summary in a report (referenceSummaryToJson).
std::string referenceKey(const Reference& reference);
std::string referenceKey(const JsonCursor& summary);
// The mode and resultSettingsKey: a sweep holds one run of each; runs of two sweeps are matched
// by it.
std::string runKey(const Solution& solution);
// How a run refines and represents time: its oracle, "+linear" under the linear time basis and
// "+clusters" with clusters ("bf", "bf+linear", "bf+clusters", "bf+linear+clusters"). Fronts
// and equal-error speedups are kept per variant.
std::string refinementVariant(const SolverSettings& settings);
// A run for messages: its mode, eps, min area and variant ("static eps 0.001 area 0.004 bf").
std::string runLabel(const Solution& solution);

}  // namespace strad

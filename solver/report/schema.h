// The report objects that mirror the solver's structs (SPEC section 3): settings, timing,
// counts and per-object radiosity. Each key is named once, in the structs' forEachField lists
// (settings.h, solution.h), which nlohmann's to_json writes and the validating JsonCursor reads
// back.
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "solver/analysis/radiosity_difference.h"
#include "solver/hr/solution.h"
#include "solver/util/json_cursor.h"

namespace strad {

void to_json(nlohmann::json& j, const SolverSettings& settings);
void to_json(nlohmann::json& j, const PhaseTimes& timing);
void to_json(nlohmann::json& j, const Counts& counts);
void to_json(nlohmann::json& j, const ObjectRadiosity& object);
// {"mean_rel_rms", "max_rel_rms", "p95_rel_rms", "per_frame"}.
void to_json(nlohmann::json& j, const RadiosityDifference& difference);
// A solution's "memory": peak_rss_bytes, peak_rss_source, hierarchy_bytes.
nlohmann::json memoryToJson(const Solution& solution);
// A solution's "timing": its phase times and, for a repeated solve, repeat_total_s.
nlohmann::json timingToJson(const Solution& solution);
// A solution's "work": its counts' modelled work at `mode`'s unit costs
// (solver/analysis/work_model.h), modelled_s and its terms rays_s, form_factors_s and gather_s.
// Derived from the counts, never read back.
nlohmann::json workToJson(const Counts& counts, Mode mode);

// Readers: every key required, of the right type and range (times and counts >= 0, settings as
// the command line accepts them, a known oracle, areas > 0, radiosity >= 0 at each of `frames`
// frames); throw InputError naming the file and the JSON pointer.
// The settings' values; which of them were given is left unknown (given empty).
SolverSettings readSettings(const JsonCursor& c);
// The keys of the settings given, from a solution's "default_settings" (those not given).
std::set<std::string> givenSettingKeys(const JsonCursor& defaults);
// A solution's "mode": static or spacetime.
Mode readMode(const JsonCursor& c);
PhaseTimes readTiming(const JsonCursor& c);
Counts readCounts(const JsonCursor& c);
std::vector<ObjectRadiosity> readObjects(const JsonCursor& c, int frames);
// per_frame (one value >= 0 at each of `frames` reference frames), with mean, max and p95
// recomputed from it.
RadiosityDifference readDifference(const JsonCursor& c, size_t frames);
void readMemory(const JsonCursor& c, Solution& solution);
// A solution's "timing" (timingToJson).
void readTiming(const JsonCursor& c, Solution& solution);

// One field of a struct, by its report key, for tools that go through them key by key.
struct NamedValue {
  std::string key;
  double value;
};
std::vector<NamedValue> namedValues(const PhaseTimes& timing);
std::vector<NamedValue> namedValues(const Counts& counts);
// The settings as JSON values, by key; `threads` changes the time, not the result.
std::vector<std::pair<std::string, nlohmann::json>> namedSettings(const SolverSettings& settings);
inline constexpr const char* kThreadsKey = "threads";  // as forEachField names it

}  // namespace strad

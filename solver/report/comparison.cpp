#include "solver/report/comparison.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "solver/report/report.h"
#include "solver/report/schema.h"
#include "solver/util/error.h"
#include "solver/util/format.h"

namespace strad {

namespace {

using nlohmann::json;

std::string formatLimit(double limit) {
  return formatNumber(limit) + "x";
}

// Settings that change the result must match; threads only changes the time (and, above 1,
// nothing else: every thread count gives the same numbers), so it is a note.
void checkSameSettings(const SolverSettings& base, const SolverSettings& current,
                       const JsonCursor& currentAt, Comparison& comparison) {
  const auto baseSettings = namedSettings(base), newSettings = namedSettings(current);
  for (size_t i = 0; i < baseSettings.size(); ++i) {
    const auto& [key, b] = baseSettings[i];
    const json& c = newSettings[i].second;
    if (b == c) continue;
    if (key == kThreadsKey) {
      comparison.notes.push_back(currentAt.where() + ": threads " + c.dump() + ", BASE threads " +
                                 b.dump());
      continue;
    }
    throw InputError(currentAt["settings"].where() + "/" + key,
                     c.dump() + " but BASE has " + b.dump() +
                         ": compare needs reports made with the same settings");
  }
}

// A row checked against `limit`: regressed when current > base * limit and the difference
// exceeds `floor`.
void addCheckedRow(Comparison& comparison, std::string metric, double base, double current,
                   double limit, double floor) {
  ComparisonRow row{std::move(metric), base, current, "<= " + formatLimit(limit), false};
  row.regressed = current > base * limit && current - base > floor;
  comparison.rows.push_back(std::move(row));
}

void addRow(Comparison& comparison, std::string metric, std::optional<double> base,
            std::optional<double> current) {
  comparison.rows.push_back({std::move(metric), base, current, "", false});
}

void compareSolutions(const JsonCursor& baseAt, const JsonCursor& currentAt,
                      const std::string& prefix, const ComparisonLimits& limits,
                      Comparison& comparison) {
  const Solution base = readSolution(baseAt), current = readSolution(currentAt);
  if (base.frames != current.frames)
    currentAt["frames"].fail("differs from BASE's: not the same animation");
  checkSameSettings(base.settings, current.settings, currentAt, comparison);
  if (base.mode != current.mode)
    comparison.notes.push_back(prefix + "mode: BASE " + modeName(base.mode) + ", NEW " +
                               modeName(current.mode));

  addCheckedRow(comparison, prefix + "timing.total_s", base.timing.total_s, current.timing.total_s,
                limits.maxSlowdown, ComparisonLimits::kTimeFloor_s);
  const auto basePhases = namedValues(base.timing), newPhases = namedValues(current.timing);
  for (size_t i = 1; i < basePhases.size(); ++i)  // after total_s
    addRow(comparison, prefix + "timing." + basePhases[i].key, basePhases[i].value,
           newPhases[i].value);
  addCheckedRow(comparison, prefix + "memory.peak_rss_bytes", double(base.peakRssBytes),
                double(current.peakRssBytes), limits.maxMemoryGrowth,
                ComparisonLimits::kRssFloorBytes);
  addCheckedRow(comparison, prefix + "memory.hierarchy_bytes", double(base.hierarchyBytes),
                double(current.hierarchyBytes), limits.maxMemoryGrowth, 0);
  const auto baseCounts = namedValues(base.counts), newCounts = namedValues(current.counts);
  for (size_t i = 0; i < baseCounts.size(); ++i)
    addRow(comparison, prefix + "counts." + baseCounts[i].key, baseCounts[i].value,
           newCounts[i].value);

  RadiosityDifference difference;
  try {
    difference = objectDifference(base.objects, current.objects);
  } catch (const std::invalid_argument& e) {
    currentAt["objects"].fail(e.what());
  }
  const std::string metric = prefix + "radiosity.max_rel_rms_vs_base";
  if (limits.maxRadiosityChange) {
    comparison.rows.push_back({metric, std::nullopt, difference.max,
                               "<= " + formatNumber(*limits.maxRadiosityChange),
                               difference.max > *limits.maxRadiosityChange});
  } else {
    addRow(comparison, metric, std::nullopt, difference.max);
  }
}

void compareBenchSummaries(const JsonCursor& base, const JsonCursor& current,
                           const ComparisonLimits& limits, Comparison& comparison) {
  const JsonCursor b = base["comparison"], c = current["comparison"];
  addRow(comparison, "comparison.speedup", b["speedup"].nonNegativeNumber(),
         c["speedup"].nonNegativeNumber());
  addRow(comparison, "comparison.memory_ratio", b["memory_ratio"].nonNegativeNumber(),
         c["memory_ratio"].nonNegativeNumber());
  addRow(comparison, "comparison.error.mean_rel_rms",
         b["error"]["mean_rel_rms"].nonNegativeNumber(),
         c["error"]["mean_rel_rms"].nonNegativeNumber());
  addCheckedRow(comparison, "comparison.error.max_rel_rms",
                b["error"]["max_rel_rms"].nonNegativeNumber(),
                c["error"]["max_rel_rms"].nonNegativeNumber(), limits.maxErrorGrowth,
                ComparisonLimits::kErrorFloor);
}

// "commit 1a2b3c4d5e6f on host (cpu), 2024-05-01T12:00:00Z": timings from different machines
// or commits differ for reasons compare cannot see.
std::string provenance(const json& report) {
  const json none = json::object();
  const json& run = report.contains("run") && report["run"].is_object() ? report["run"] : none;
  const json& machine =
      run.contains("machine") && run["machine"].is_object() ? run["machine"] : none;
  return "commit " + run.value("git_commit", std::string("unknown")).substr(0, 12) + " on " +
         machine.value("hostname", std::string("unknown")) + " (" +
         machine.value("cpu_model", std::string("unknown")) + "), " +
         run.value("date", std::string("unknown date"));
}

std::string formatValue(const std::optional<double>& value) {
  if (!value) return "-";
  char buffer[32];
  if (std::abs(*value) >= 1e4 && *value == std::floor(*value))
    std::snprintf(buffer, sizeof buffer, "%.0f", *value);
  else
    std::snprintf(buffer, sizeof buffer, "%.6g", *value);
  return buffer;
}

std::string formatRatio(const ComparisonRow& row) {
  if (!row.base || !row.current) return "-";
  if (*row.base == 0) return *row.current == 0 ? "1.000x" : "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3fx", *row.current / *row.base);
  return buffer;
}

}  // namespace

bool Comparison::regressed() const {
  for (const ComparisonRow& row : rows)
    if (row.regressed) return true;
  return false;
}

namespace {

bool isBench(const JsonCursor& report) {
  return report["mode"].string() == "bench";
}

}  // namespace

Comparison compareReports(const JsonDocument& base, const JsonDocument& current,
                          const ComparisonLimits& limits) {
  const JsonCursor b = base.root(), c = current.root();
  if (isBench(b) != isBench(c))
    c["mode"].fail(std::string("is a ") + (isBench(c) ? "bench" : "solve") +
                   " report but BASE is a " + (isBench(b) ? "bench" : "solve") + " report");
  if (b["scene_hash"].string() != c["scene_hash"].string())
    c["scene_hash"].fail("differs from BASE's: the reports are not of the same scene file");
  Comparison comparison;
  comparison.notes.push_back("BASE " + provenance(base.json()));
  comparison.notes.push_back("NEW  " + provenance(current.json()));
  if (!isBench(c)) {
    compareSolutions(b, c, "", limits, comparison);
    return comparison;
  }
  for (Mode mode : kModes)
    compareSolutions(b[modeName(mode)], c[modeName(mode)], std::string(modeName(mode)) + ".",
                     limits, comparison);
  compareBenchSummaries(b, c, limits, comparison);
  return comparison;
}

std::string formatComparison(const Comparison& comparison) {
  std::ostringstream out;
  const auto printLine = [&out](const std::string& metric, const std::string& base,
                                const std::string& current, const std::string& ratio,
                                const std::string& limit, const char* verdict) {
    char line[256];
    std::snprintf(line, sizeof line, "%-34s %16s %16s %10s %10s%s", metric.c_str(), base.c_str(),
                  current.c_str(), ratio.c_str(), limit.c_str(), verdict);
    std::string text = line;
    text.erase(text.find_last_not_of(' ') + 1);
    out << text << "\n";
  };
  printLine("metric", "base", "new", "ratio", "limit", "");
  for (const ComparisonRow& row : comparison.rows)
    printLine(row.metric, formatValue(row.base), formatValue(row.current), formatRatio(row),
              row.limit, row.regressed ? "  REGRESSION" : "");
  for (const std::string& note : comparison.notes) out << "note: " << note << "\n";
  out << (comparison.regressed() ? "result: REGRESSION\n" : "result: within limits\n");
  return out.str();
}

}  // namespace strad

#include "solver/report/comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "solver/report/report.h"
#include "solver/report/schema.h"
#include "solver/report/sweep_report.h"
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

// A figure that depends on the machine (a time, a peak RSS): checked as addCheckedRow does,
// unless the comparison is machine-independent, which only shows it.
void addMachineRow(Comparison& comparison, std::string metric, double base, double current,
                   double limit, double floor, const ComparisonLimits& limits) {
  if (limits.machineIndependent)
    addRow(comparison, std::move(metric), base, current);
  else
    addCheckedRow(comparison, std::move(metric), base, current, limit, floor);
}

}  // namespace

void addCountRows(Comparison& comparison, const std::string& prefix, const Counts& base,
                  const Counts& current, const ComparisonLimits& limits) {
  const auto baseCounts = namedValues(base), newCounts = namedValues(current);
  for (size_t i = 0; i < baseCounts.size(); ++i) {
    const std::string& key = baseCounts[i].key;
    const std::string metric = prefix + "counts." + key;
    if (std::find(std::begin(kWorkCounts), std::end(kWorkCounts), key) != std::end(kWorkCounts))
      addCheckedRow(comparison, metric, baseCounts[i].value, newCounts[i].value,
                    limits.maxWorkGrowth, 0);
    else
      addRow(comparison, metric, baseCounts[i].value, newCounts[i].value);
  }
}

namespace {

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

  addMachineRow(comparison, prefix + "timing.total_s", base.timing.total_s, current.timing.total_s,
                limits.maxSlowdown, ComparisonLimits::kTimeFloor_s, limits);
  const auto basePhases = namedValues(base.timing), newPhases = namedValues(current.timing);
  for (size_t i = 1; i < basePhases.size(); ++i)  // after total_s
    addRow(comparison, prefix + "timing." + basePhases[i].key, basePhases[i].value,
           newPhases[i].value);
  addMachineRow(comparison, prefix + "memory.peak_rss_bytes", double(base.peakRssBytes),
                double(current.peakRssBytes), limits.maxMemoryGrowth,
                ComparisonLimits::kRssFloorBytes, limits);
  addCheckedRow(comparison, prefix + "memory.hierarchy_bytes", double(base.hierarchyBytes),
                double(current.hierarchyBytes), limits.maxMemoryGrowth, 0);
  addCountRows(comparison, prefix, base.counts, current.counts, limits);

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

// A share of table1 (lifetimes reports), in [0, 1].
double readShare(const JsonCursor& c) {
  const double share = c.number();
  if (share < 0 || share > 1) c.fail("must lie in [0, 1], found " + c.value().dump());
  return share;
}

// One energy threshold's figures of a lifetimes report.
struct LifetimesEntry {
  double threshold, direct, indirect, coherenceBound;
};

// The top level's threshold first, then the others of "sensitivity" (whose first entry is the
// top level's; reports before it have only the top level).
std::vector<LifetimesEntry> readLifetimesEntries(const JsonCursor& report) {
  const auto read = [](const JsonCursor& at, double threshold) {
    const JsonCursor table1 = at["table1"];
    return LifetimesEntry{threshold, readShare(table1["direct_constant_fraction"]),
                          readShare(table1["indirect_constant_fraction"]),
                          at["coherence_bound"].nonNegativeNumber()};
  };
  std::vector<LifetimesEntry> entries = {
      read(report, report["energy_threshold"].nonNegativeNumber())};
  if (const auto sensitivity = report.find("sensitivity"))
    for (const JsonCursor& entry : sensitivity->elements()) {
      const double threshold = entry["energy_threshold"].nonNegativeNumber();
      if (threshold != entries.front().threshold) entries.push_back(read(entry, threshold));
    }
  return entries;
}

// table1's shares at each threshold both reports have, regressed when one drops by more than
// the limit; the coherence bound beside them.
void compareLifetimes(const JsonCursor& base, const JsonCursor& current,
                      const ComparisonLimits& limits, Comparison& comparison) {
  const std::vector<LifetimesEntry> b = readLifetimesEntries(base),
                                    c = readLifetimesEntries(current);
  if (b.front().threshold != c.front().threshold)
    current["energy_threshold"].fail(formatNumber(c.front().threshold) + " but BASE has " +
                                     formatNumber(b.front().threshold) +
                                     ": table1 at different energy thresholds does not compare");
  const auto addShareRow = [&](const std::string& metric, double was, double now) {
    comparison.rows.push_back({metric, was, now, ">= base - " + formatNumber(limits.maxTable1Drop),
                               now < was - limits.maxTable1Drop});
  };
  for (const LifetimesEntry& entry : b) {
    const auto now = std::find_if(c.begin(), c.end(), [&entry](const LifetimesEntry& e) {
      return e.threshold == entry.threshold;
    });
    const std::string at = " at " + formatNumber(entry.threshold);
    if (now == c.end()) {
      comparison.notes.push_back("NEW has no energy threshold " + formatNumber(entry.threshold));
      continue;
    }
    addShareRow("table1.direct_constant_fraction" + at, entry.direct, now->direct);
    addShareRow("table1.indirect_constant_fraction" + at, entry.indirect, now->indirect);
    addRow(comparison, "coherence_bound" + at, entry.coherenceBound, now->coherenceBound);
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
// or commits differ for reasons compare cannot see. Each key may be missing (unknown), but is
// of its type when present.
std::string provenance(const JsonCursor& report) {
  const auto text = [](const std::optional<JsonCursor>& object, std::string_view key,
                       const std::string& missing) {
    const std::optional<JsonCursor> at = object ? object->find(key) : std::nullopt;
    return at ? at->string() : missing;
  };
  const std::optional<JsonCursor> run = report.find("run");
  const std::optional<JsonCursor> machine = run ? run->find("machine") : std::nullopt;
  // Not printed, but a report whose provenance holds the wrong type was not written by strad.
  if (const auto version = run ? run->find("strad_version") : std::nullopt) version->string();
  if (const auto cores = machine ? machine->find("cores") : std::nullopt) cores->count();
  return "commit " + text(run, "git_commit", "unknown").substr(0, 12) + " on " +
         text(machine, "hostname", "unknown") + " (" + text(machine, "cpu_model", "unknown") +
         "), " + text(run, "date", "unknown date");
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

ReportKind reportKind(const JsonDocument& document) {
  if (document.format() == kSweepFormat) return ReportKind::Sweep;
  const JsonCursor mode = document.root()["mode"];
  const std::string& name = mode.string();
  if (name == "bench") return ReportKind::Bench;
  if (name == "lifetimes") return ReportKind::Lifetimes;
  if (modeNamed(name)) return ReportKind::Solve;
  mode.fail("is \"" + name + "\"; expected static, spacetime, bench or lifetimes");
}

}  // namespace

const char* reportKindName(ReportKind kind) {
  switch (kind) {
    case ReportKind::Solve:
      return "solve";
    case ReportKind::Bench:
      return "bench";
    case ReportKind::Lifetimes:
      return "lifetimes";
    case ReportKind::Sweep:
      return "sweep";
  }
  return "unknown";
}

ReportKind sameKind(const JsonDocument& base, const JsonDocument& current) {
  const ReportKind b = reportKind(base), c = reportKind(current);
  if (b != c)
    current.root()[b == ReportKind::Sweep || c == ReportKind::Sweep ? "format" : "mode"].fail(
        std::string("is a ") + reportKindName(c) + " report but BASE is a " + reportKindName(b) +
        " report: compare reads two reports of one kind (solve, bench, lifetimes or sweep)");
  return b;
}

Comparison compareReports(const JsonDocument& base, const JsonDocument& current,
                          const ComparisonLimits& limits) {
  const ReportKind kind = sameKind(base, current);
  if (kind == ReportKind::Sweep) return compareSweeps(base, current, limits);
  const JsonCursor b = base.root(), c = current.root();
  if (b["scene_hash"].string() != c["scene_hash"].string())
    c["scene_hash"].fail("differs from BASE's: the reports are not of the same scene file");
  Comparison comparison;
  comparison.notes.push_back("BASE " + provenance(b));
  comparison.notes.push_back("NEW  " + provenance(c));
  if (kind != ReportKind::Bench) {
    compareSolutions(b, c, "", limits, comparison);
    if (kind == ReportKind::Lifetimes) compareLifetimes(b, c, limits, comparison);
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

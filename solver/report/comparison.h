// `strad compare`: the metrics of two reports of the same scene and settings side by side, and
// whether the new one regresses beyond the limits.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "solver/report/report.h"

namespace strad {

struct ComparisonLimits {
  // Shared machines make single timings noisy by 10-20 %, so the time limit is looser than the
  // deterministic ones.
  double maxSlowdown = 1.25;      // NEW total_s / BASE total_s
  double maxMemoryGrowth = 1.10;  // NEW / BASE, for peak_rss_bytes and hierarchy_bytes
  double maxErrorGrowth = 1.5;    // bench reports: NEW max_rel_rms / BASE max_rel_rms
  // Sweep reports. A run's error against the reference is deterministic (same settings, same
  // numbers), so its limit is tight; a speedup is a ratio of two noisy times.
  double maxRunErrorGrowth = 1.02;  // NEW run max_rel_rms / BASE's, runs matched by settings
  double maxSpeedupDrop = 1.25;     // BASE equal-error speedup / NEW's
  // Lifetimes reports: a table1 share, deterministic at the same settings, in [0, 1].
  double maxTable1Drop = 0.01;  // BASE share - NEW share
  // Every kind: the work a solve does (form factors, shadow rays, links), deterministic at the
  // same settings whatever the machine and thread count.
  double maxWorkGrowth = 1.10;  // NEW count / BASE count, for each of kWorkCounts
  // Checks only what does not depend on the machine: times and peak RSS are shown, unchecked
  // (CI machines are noisy; times are the benchmarks' to judge).
  bool machineIndependent = false;
  // Off by default: a better solver legitimately changes its radiosity.
  std::optional<double> maxRadiosityChange;  // rel RMS of NEW's radiosity against BASE's

  // Differences below these are noise, never a regression.
  static constexpr double kTimeFloor_s = 0.01;
  static constexpr double kRssFloorBytes = 1 << 20;
  static constexpr double kErrorFloor = 1e-3;
};

// The counts that --max-work-growth checks (their report keys).
inline constexpr const char* kWorkCounts[] = {"form_factors", "rays", "links"};

struct ComparisonRow {
  std::string metric;
  std::optional<double> base, current;
  std::string limit;  // "<= 1.25x" when the row is checked, empty otherwise
  bool regressed = false;
};

struct Comparison {
  std::vector<ComparisonRow> rows;
  std::vector<std::string> notes;  // differences worth knowing that are not errors
  bool regressed() const;
};

// The kinds of report `strad compare` reads.
enum class ReportKind { Solve, Bench, Lifetimes, Sweep };
const char* reportKindName(ReportKind kind);  // "solve", "bench", "lifetimes", "sweep"

// The kind of both reports: a strad-sweep/1 document is a sweep, a strad-report/1 one is
// named by its "mode" (static and spacetime are solve reports). Throws InputError naming NEW's
// file, at /format or /mode, and both kinds when they are not of one kind.
ReportKind sameKind(const JsonDocument& base, const JsonDocument& current);

// Compares two reports of one kind: solve reports (either mode), bench reports, lifetimes
// reports (their solve and their table1 at each energy threshold both have) or sweeps
// (compareSweeps). Throws InputError naming the file and a JSON pointer when they are malformed (a
// missing key, a negative time or count) or not comparable (another kind, scene_hash, frame count,
// result-affecting setting or energy threshold).
Comparison compareReports(const JsonDocument& base, const JsonDocument& current,
                          const ComparisonLimits& limits);

// Compares two strad-sweep/1 reports of the same scene and reference: each equal-error
// speedup (levels matched by their label and, for given levels, error) and each run's error
// (runs matched by mode and the settings that change the result). Throws InputError when they
// are malformed or not comparable (scene_hash, reference settings, no run of BASE in NEW).
Comparison compareSweeps(const JsonDocument& base, const JsonDocument& current,
                         const ComparisonLimits& limits);

// Rows of every count of two solutions under `prefix`, those of kWorkCounts checked against
// limits.maxWorkGrowth.
void addCountRows(Comparison& comparison, const std::string& prefix, const Counts& base,
                  const Counts& current, const ComparisonLimits& limits);

// The table printed by `strad compare`: metric, base, new, ratio, limit, then notes and verdict.
std::string formatComparison(const Comparison& comparison);

}  // namespace strad

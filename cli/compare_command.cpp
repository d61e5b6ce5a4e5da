// strad compare BASE NEW [limits]: exit 0 within the limits, 1 on a regression, 2 on bad input.

#include <set>
#include <type_traits>

#include "cli/command_line.h"
#include "cli/commands.h"
#include "solver/report/comparison.h"
#include "solver/report/sweep_report.h"
#include "solver/util/atomic_file.h"
#include "solver/util/memory_cap.h"

namespace strad {

int runCompareCommand(const Arguments& arguments) {
  std::string basePath, newPath;
  ComparisonLimits limits;
  CommandLine commandLine(
      "compare BASE NEW [options]",
      "Compares two reports of one kind and of the same scene (scene_hash) and settings: solve\n"
      "reports (of either mode), bench reports, lifetimes reports (also each table1 share, at\n"
      "the same energy threshold: --max-table1-drop), or strad-sweep/1 reports of the same\n"
      "reference (each equal-error speedup, --max-speedup-drop, and each run's error against\n"
      "the reference, --max-run-error-growth). Prints metric, base, new, ratio and limit for\n"
      "total and per-phase times, memory, counts and the relative RMS difference of NEW's\n"
      "per-object radiosity against BASE's. Exits 0 when NEW is within the limits, 1 when it\n"
      "regresses, 2 when the reports are unreadable or not comparable, or a limit is given\n"
      "that does not apply to their kind. Time differences under 10 ms and peak RSS\n"
      "differences under 1 MiB never count as regressions; neither do error differences under\n"
      "0.001. The work (form factors, shadow rays, links) is checked for every kind:\n"
      "--max-work-growth.");
  commandLine.addPositional("BASE", "the reference report", &basePath);
  commandLine.addPositional("NEW", "the report to check against BASE", &newPath);
  // The limits given: each flag, the kinds of report it applies to and their names.
  struct GivenLimit {
    std::string flag;
    std::set<ReportKind> kinds;
    std::string names;
  };
  std::vector<GivenLimit> givenLimits;
  // Adds FLAG X for the reports of `kinds`: `what` it checks, parse(FLAG, X) (in `range`) into
  // *limit, its default and `why`.
  const auto addLimit = [&](const std::string& flag, const std::set<ReportKind>& kinds,
                            const std::string& what, const std::string& range, auto parse,
                            auto* limit, const std::string& why = "") {
    std::string names;
    for (ReportKind kind : kinds)
      names += (names.empty() ? "" : ", ") + std::string(reportKindName(kind));
    std::string defaultValue = "default: not checked";
    if constexpr (std::is_same_v<decltype(*limit), double&>)
      defaultValue = "default " + formatNumber(*limit);
    commandLine.addOption(
        flag, "X", names + " reports: " + what + " (" + range + "; " + defaultValue + why + ")",
        [&givenLimits, flag, kinds, names, parse, limit](const std::string& v) {
          *limit = parse(flag, v);
          givenLimits.push_back({flag, kinds, names});
        });
  };
  const std::set<ReportKind> solves = {ReportKind::Solve, ReportKind::Bench, ReportKind::Lifetimes};
  addLimit("--max-slowdown", solves, "fail when NEW's total_s exceeds X times BASE's", "> 0",
           parsePositiveNumber, &limits.maxSlowdown);
  addLimit("--max-memory-growth", solves,
           "fail when NEW's peak_rss_bytes or hierarchy_bytes exceeds X times BASE's", "> 0",
           parsePositiveNumber, &limits.maxMemoryGrowth);
  addLimit("--max-error-growth", {ReportKind::Bench},
           "fail when NEW's comparison.error.max_rel_rms exceeds X times BASE's", "> 0",
           parsePositiveNumber, &limits.maxErrorGrowth);
  addLimit("--max-radiosity-change", solves,
           "fail when the relative RMS difference of NEW's radiosity against BASE's exceeds X at "
           "any frame",
           ">= 0", parseNonNegativeNumber, &limits.maxRadiosityChange);
  addLimit("--max-table1-drop", {ReportKind::Lifetimes},
           "fail when a table1 share of NEW is below BASE's minus X", ">= 0",
           parseNonNegativeNumber, &limits.maxTable1Drop, ": shares are deterministic");
  addLimit("--max-speedup-drop", {ReportKind::Sweep},
           "fail when an equal-error speedup of NEW is below BASE's divided by X", "> 0",
           parsePositiveNumber, &limits.maxSpeedupDrop, ": times are noisy");
  addLimit("--max-run-error-growth", {ReportKind::Sweep},
           "fail when a run's max_rel_rms against the reference exceeds X times BASE's run at the "
           "same settings",
           "> 0", parsePositiveNumber, &limits.maxRunErrorGrowth, ": errors are deterministic");
  addLimit("--max-work-growth",
           {ReportKind::Solve, ReportKind::Bench, ReportKind::Lifetimes, ReportKind::Sweep},
           "fail when NEW's form_factors, rays or links (of a solve, or of each sweep run) exceed "
           "X times BASE's",
           "> 0", parsePositiveNumber, &limits.maxWorkGrowth, ": counts are deterministic");
  commandLine.addSwitch("--machine-independent",
                        "check only what does not depend on the machine (errors, counts, "
                        "hierarchy_bytes, table1 shares): times, speedups and peak RSS are "
                        "printed, not checked, as on a CI machine",
                        &limits.machineIndependent);
  if (!commandLine.parse(arguments)) return 0;

  const std::vector<std::string> formats = {kReportFormat, kSweepFormat};
  // compare takes no --max-memory: the default cap keeps a huge report from exhausting memory.
  const JsonDocument base(basePath, formats, defaultMemoryCap()),
      current(newPath, formats, defaultMemoryCap());
  const ReportKind kind = sameKind(base, current);
  for (const GivenLimit& limit : givenLimits)
    if (!limit.kinds.count(kind))
      throw InputError(limit.flag, std::string("does not apply to ") + reportKindName(kind) +
                                       " reports (only to " + limit.names +
                                       "): compare would not check it");
  const Comparison comparison = compareReports(base, current, limits);
  writeStdout(formatComparison(comparison));
  return comparison.regressed() ? 1 : 0;
}

}  // namespace strad

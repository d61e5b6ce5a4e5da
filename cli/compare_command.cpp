// strad compare BASE NEW [limits]: exit 0 within the limits, 1 on a regression, 2 on bad input.

#include "cli/command_line.h"
#include "cli/commands.h"
#include "solver/report/comparison.h"
#include "solver/report/sweep_report.h"
#include "solver/util/atomic_file.h"

namespace strad {

int runCompareCommand(const Arguments& arguments) {
  std::string basePath, newPath;
  ComparisonLimits limits;
  CommandLine commandLine(
      "compare BASE NEW [options]",
      "Compares two strad-report/1 reports of the same scene (scene_hash) and settings: both\n"
      "solve reports (of either mode) or both bench reports; or two strad-sweep/1 reports of\n"
      "the same scene and reference, checking each equal-error speedup (--max-speedup-drop)\n"
      "and each run's error against the reference (--max-run-error-growth). Prints metric, base, "
      "new, ratio\n"
      "and limit for total and per-phase times, memory, counts and the relative RMS difference\n"
      "of NEW's per-object radiosity against BASE's. Exits 0 when NEW is within the limits, 1\n"
      "when it regresses, 2 when the reports are unreadable or not comparable. Time differences\n"
      "under 10 ms and peak RSS differences under 1 MiB never count as regressions; neither do\n"
      "error differences under 0.001.");
  commandLine.addPositional("BASE", "the reference report", &basePath);
  commandLine.addPositional("NEW", "the report to check against BASE", &newPath);
  commandLine.addOption("--max-slowdown", "X",
                        "fail when NEW's total_s exceeds X times BASE's (> 0; default " +
                            formatNumber(limits.maxSlowdown) + ")",
                        [&limits](const std::string& v) {
                          limits.maxSlowdown = parsePositiveNumber("--max-slowdown", v);
                        });
  commandLine.addOption(
      "--max-memory-growth", "X",
      "fail when NEW's peak_rss_bytes or hierarchy_bytes exceeds X times BASE's (> 0; default " +
          formatNumber(limits.maxMemoryGrowth) + ")",
      [&limits](const std::string& v) {
        limits.maxMemoryGrowth = parsePositiveNumber("--max-memory-growth", v);
      });
  commandLine.addOption(
      "--max-error-growth", "X",
      "bench reports: fail when NEW's comparison.error.max_rel_rms exceeds X times BASE's "
      "(> 0; default " +
          formatNumber(limits.maxErrorGrowth) + ")",
      [&limits](const std::string& v) {
        limits.maxErrorGrowth = parsePositiveNumber("--max-error-growth", v);
      });
  commandLine.addOption("--max-radiosity-change", "X",
                        "fail when the relative RMS difference of NEW's radiosity against "
                        "BASE's exceeds X at any frame (>= 0; default: not checked)",
                        [&limits](const std::string& v) {
                          limits.maxRadiosityChange =
                              parseNonNegativeNumber("--max-radiosity-change", v);
                        });
  commandLine.addOption("--max-speedup-drop", "X",
                        "sweep reports: fail when an equal-error speedup of NEW is below BASE's "
                        "divided by X (> 0; default " +
                            formatNumber(limits.maxSpeedupDrop) + ": times are noisy)",
                        [&limits](const std::string& v) {
                          limits.maxSpeedupDrop = parsePositiveNumber("--max-speedup-drop", v);
                        });
  commandLine.addOption("--max-run-error-growth", "X",
                        "sweep reports: fail when a run's max_rel_rms against the reference "
                        "exceeds X times BASE's run at the same settings (> 0; default " +
                            formatNumber(limits.maxRunErrorGrowth) + ": errors are deterministic)",
                        [&limits](const std::string& v) {
                          limits.maxRunErrorGrowth =
                              parsePositiveNumber("--max-run-error-growth", v);
                        });
  if (!commandLine.parse(arguments)) return 0;

  const std::vector<std::string> formats = {kReportFormat, kSweepFormat};
  const JsonDocument base(basePath, formats), current(newPath, formats);
  if (base.format() != current.format())
    current.root()["format"].fail("is \"" + current.format() + "\" but BASE is \"" + base.format() +
                                  "\"");
  const Comparison comparison = base.format() == kSweepFormat
                                    ? compareSweeps(base, current, limits)
                                    : compareReports(base, current, limits);
  writeStdout(formatComparison(comparison));
  return comparison.regressed() ? 1 : 0;
}

}  // namespace strad

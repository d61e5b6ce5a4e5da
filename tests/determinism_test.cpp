// The same solve gives the same report at any thread count, in both modes, on a scene whose
// blocker moves (SPEC section 4's reports): everything but the timings, the run's description,
// the peak resident set and the thread count itself.

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support.h"

namespace fs = std::filesystem;
using nlohmann::json;
using strad::test::Run;
using strad::test::runStrad;
using strad::test::TempDir;

namespace {

// The report of `flags` on blocker-crossing at `threads` threads, without what may differ
// between runs.
json comparableReport(const std::string& flags, int threads, const TempDir& dir) {
  const fs::path path = dir / ("report-" + std::to_string(threads) + ".json");
  const Run run =
      runStrad("solve '" + strad::test::sceneFile("analytic/blocker-crossing.json") + "' " + flags +
                   " --threads " + std::to_string(threads) + " --report '" + path.string() + "'",
               dir);
  INFO(flags << " at " << threads << " threads: " << run.err);
  REQUIRE(run.exitCode == 0);
  json report = json::parse(strad::test::readFile(path));
  CHECK(report["settings"]["threads"] == threads);
  for (const char* key : {"timing", "run"}) REQUIRE(report.erase(key) == 1);
  REQUIRE(report["memory"].erase("peak_rss_bytes") == 1);
  REQUIRE(report["settings"].erase("threads") == 1);
  return report;
}

// The one-thread report, once checked against 2 and 8 threads and against itself again.
json checkSameAtAnyThreadCount(const std::string& flags) {
  TempDir dir;
  const json one = comparableReport(flags, 1, dir);
  for (int threads : {2, 8}) {
    const json other = comparableReport(flags, threads, dir);
    INFO(flags << ": 1 thread against " << threads << ", differences " << json::diff(one, other));
    CHECK(one == other);
  }
  // Again at one thread: the same run twice gives the same report too.
  CHECK(comparableReport(flags, 1, dir) == one);
  return one;
}

}  // namespace

TEST_CASE("frame by frame, a moving blocker's report is the same at 1, 2 and 8 threads",
          "[determinism][cli]") {
  checkSameAtAnyThreadCount("--mode static");
}

TEST_CASE("space-time, a moving blocker's report is the same at 1, 2 and 8 threads",
          "[determinism][cli]") {
  const json one = checkSameAtAnyThreadCount("--mode spacetime");
  // The frame sample memo is in use here: its figures are compared, not zeros.
  CHECK(one["counts"]["reused_samples"].get<double>() > 0);
  CHECK(one["memory"]["sample_memo_bytes"].get<double>() > 0);
}

TEST_CASE("space-time under the linear time basis, the report is the same at 1, 2 and 8 threads",
          "[determinism][cli]") {
  const json one = checkSameAtAnyThreadCount("--mode spacetime --time-basis linear");
  CHECK(one["settings"]["time_basis"] == "linear");
  CHECK(one["counts"]["time_splits"].get<double>() > 0);
}

TEST_CASE("space-time in windows under a memo budget, the report is the same at 1, 2 and 8 threads",
          "[determinism][cli]") {
  // Windows of 7 frames (a seam in the shadow) and a budget smaller than the memo's unbounded
  // peak here: which samples are kept does not depend on the threads either.
  const json one = checkSameAtAnyThreadCount("--mode spacetime --window-frames 7 --memo-budget 8K");
  CHECK(one["settings"]["window_frames"] == 7);
  CHECK(one["settings"]["memo_budget"] == 8192);
  CHECK(one["counts"]["reused_samples"].get<double>() > 0);
  CHECK(one["memory"]["sample_memo_bytes"].get<double>() <= 8192);
}

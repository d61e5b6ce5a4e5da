// Resource limits (SPEC section 4): a solve that reaches the memory cap (--max-memory) is exit 3
// with one line on stderr naming what reached it, and writes no report. The cap is the robust
// way in: under ulimit -v, where Embree or TBB fail to start (or abort) depends on the machine.

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "tests/support.h"

namespace fs = std::filesystem;
using strad::test::Run;
using strad::test::runStrad;
using strad::test::TempDir;

TEST_CASE("a solve that reaches --max-memory exits 3 naming what reached it, with no report",
          "[cli][resources]") {
  // --eps 0 and a subnormal --min-area refine without end: only the cap stops them. The
  // process holds several MiB before it solves, so 1 MiB stops it at the placement and
  // visibility; 20 MiB lets it refine until the hierarchy, by its own bytes or through the
  // resident set, reaches the cap.
  const struct {
    const char* scene;
    const char* mode;
  } solves[] = {{"analytic/parallel-squares.json", "static"},
                {"analytic/blocker-crossing.json", "spacetime"}};
  const struct {
    const char* flag;
    const char* cap;   // as the message writes it
    const char* what;  // what reached it
  } caps[] = {
      {"1M", "1 MiB", "the placement and visibility structures of "},
      {"20M", "20 MiB", "the hierarchy's elements and links after this refinement round: "}};
  for (const auto& [scene, mode] : solves)
    for (const auto& [flag, cap, what] : caps) {
      TempDir dir;
      const fs::path report = dir / "report.json";
      const Run run = runStrad("solve '" + strad::test::sceneFile(scene) + "' --mode " + mode +
                                   " --eps 0 --min-area 1e-320 --max-memory " + flag +
                                   " --threads 2 --report '" + report.string() + "'",
                               dir);
      INFO(scene << " in " << mode << " mode under --max-memory " << flag << ": " << run.err);
      CHECK(run.exitCode == 3);
      CHECK(run.errLines() == 1);
      CHECK(run.err.rfind("error: resource limit: ", 0) == 0);
      CHECK(run.err.find(std::string("reaching the memory cap of ") + cap + " (--max-memory)") !=
            std::string::npos);
      CHECK(run.err.find(what) != std::string::npos);
      CHECK_FALSE(fs::exists(report));
      for (const auto& entry : fs::directory_iterator(dir.path()))
        CHECK(entry.path().filename().string().find("report") == std::string::npos);
    }
}

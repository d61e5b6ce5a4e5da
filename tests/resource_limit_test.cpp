// Resource limits (SPEC section 4): a solve that reaches the memory cap (--max-memory) is exit 3
// with one line on stderr naming what reached it, and writes no report. The cap is the robust
// way in: under ulimit -v, where Embree or TBB fail to start (or abort) depends on the machine.

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/hr/solve_setup.h"
#include "solver/scene/scene_loader.h"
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

TEST_CASE("a space-time window that reaches --max-memory is solved again in halves",
          "[cli][resources][windows]") {
  // ACTOR at space-time's defaults peaks near 80 MB whole and under 30 MB a frame: under a cap
  // of 40 MiB the whole animation, then its halves, reach it, and shorter windows fit. Which
  // windows fit depends on the resident set, so the test reads them from the report.
  TempDir dir;
  const fs::path report = dir / "report.json";
  const std::string scene = strad::test::sceneFile("actor.json");
  const Run run = runStrad("solve '" + scene + "' --mode spacetime --max-memory 40M --threads 2" +
                               " --report '" + report.string() + "'",
                           dir);
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  const nlohmann::json written = nlohmann::json::parse(strad::test::readFile(report));
  REQUIRE(written.contains("windows"));
  const nlohmann::json& windows = written["windows"];
  CHECK(windows.size() >= 2);
  CHECK(written["converged"] == true);
  // The report is the solve of those windows, each on its own, without the cap: every object at
  // every frame the same to the bit.
  const strad::Scene loaded = strad::loadScene(scene);
  const strad::SolveSetup setup(loaded, strad::SolverSettings{});
  int next = 0, compared = 0;
  for (const nlohmann::json& w : windows) {
    const strad::FrameWindow window{w[0].get<int>(), w[1].get<int>()};
    INFO("window [" << window.begin << ", " << window.end << ")");
    REQUIRE(window.begin == next);
    REQUIRE(window.end > window.begin);
    next = window.end;
    const auto structures = setup.structuresFor(window);
    strad::HierarchicalSolver solver(setup.placement(), structures->oracle(),
                                     setup.settings(strad::Mode::SpaceTime), window);
    solver.solve();
    for (int k = window.begin; k < window.end; ++k) {
      const std::vector<strad::Rgb> expected = solver.objectRadiosity(k);
      for (size_t o = 0; o < expected.size(); ++o, ++compared)
        for (int c = 0; c < 3; ++c)
          REQUIRE(written["objects"][o]["radiosity"][k][c].get<float>() == expected[o][c]);
    }
  }
  CHECK(next == loaded.animation.frames);
  CHECK(compared == int(loaded.objects.size()) * loaded.animation.frames);
}

// The readers of references, solve, lifetimes and sweep reports, and compare's verdicts, on
// input made to break them (SPEC sections 3 to 5): bad input is exit 2 naming the file and the
// field (or the flag), never exit 1, and a verdict is never a pass where nothing was compared.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "tests/cli_checks.h"
#include "tests/sample_report.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace strad;
using namespace strad::test;

namespace {

const std::string kBlocker = test::sceneFile("analytic/blocker-passing.json");
// Coarse settings: each solve of blocker-passing's 4 frames takes milliseconds.
const std::string kCoarse = " --eps 0.01 --min-area 0.02 --threads 1";

// A reference of blocker-passing at every frame, at coarse settings and `flags`.
fs::path makeReference(const TempDir& dir, const std::string& name, const std::string& flags = "") {
  const fs::path path = dir / name;
  requireSuccess(
      "reference '" + kBlocker + "' --stride 1" + kCoarse + flags + " --report " + quoted(path),
      dir);
  return path;
}

// `path` with its JSON changed by `edit`, written to `dir / name`.
fs::path edited(const fs::path& path, const TempDir& dir, const std::string& name, auto edit) {
  json j = readJson(path);
  edit(j);
  const fs::path out = dir / name;
  test::writeFile(out, j.dump());
  return out;
}

std::string sweepAgainst(const fs::path& reference) {
  return "sweep '" + kBlocker + "' --reference " + quoted(reference);
}

}  // namespace

TEST_CASE("against a black reference flicker is finite: 1 where the solution changes",
          "[reference][hostile]") {
  TempDir dir;
  const fs::path black =
      edited(makeReference(dir, "reference.json"), dir, "black.json", [](json& j) {
        for (json& frame : j["radiosity"])
          for (json& x : frame) x = 0.0;
      });
  const fs::path sweep = dir / "sweep.json";
  requireSuccess(sweepAgainst(black) + " --modes static" + kCoarse + " --report " + quoted(sweep),
                 dir);
  const json run = readJson(sweep)["runs"][0];
  CHECK(run["error"]["max_rel_rms"] == 1.0);
  // The blocker moves in from frame 0 to 1 and out from 2 to 3, and stands still between:
  // f = 1, 0, 1.
  CHECK(run["flicker"].get<double>() == Approx(std::sqrt(2.0 / 3)));
  const fs::path solve = dir / "solve.json";
  requireSuccess("solve '" + kBlocker + "' --mode spacetime --reference " + quoted(black) +
                     kCoarse + " --report " + quoted(solve),
                 dir);
  const double flicker = readJson(solve)["accuracy"]["flicker"];
  CHECK(flicker > 0);
  CHECK(flicker <= 1);
}

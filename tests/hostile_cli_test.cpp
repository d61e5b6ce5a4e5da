// The `strad` program against hostile inputs (SPEC section 4): cameras far beyond the scene,
// grids and images larger than the memory cap, inputs that are devices or FIFOs, OBJ files
// edited under a scene, the file size limit, stale and long temporary names, out-of-range and
// hexadecimal numbers, and outputs that cannot be written. Each refused with its exit code and
// one line naming the file or flag, none crashing.

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/util/atomic_file.h"
#include "solver/util/content_hash.h"
#include "tests/sample_report.h"
#include "tests/support.h"

namespace fs = std::filesystem;
using nlohmann::json;
using strad::test::readFile;
using strad::test::Run;
using strad::test::runStrad;
using strad::test::TempDir;
using strad::test::writeFile;

namespace {

const std::string kSquares = strad::test::sceneFile("analytic/parallel-squares.json");
// Coarse settings: each solve of the squares takes milliseconds.
const std::string kCoarse = " --min-area 0.05 --eps 0.01 --threads 1";

// A path as one shell word.
std::string shellArgument(const fs::path& path) {
  return "'" + path.string() + "'";
}

void requireOneErrorLine(const Run& run, int exitCode, const std::string& start) {
  INFO("stderr: " << run.err);
  REQUIRE(run.exitCode == exitCode);
  REQUIRE(run.errLines() == 1);
  CHECK(run.err.rfind("error: " + start, 0) == 0);
}

json squares() {
  return json::parse(readFile(kSquares));
}

// The squares with an OBJ object of `path` (relative to the scene) added.
json squaresWithObj(const std::string& path) {
  json scene = squares();
  scene["objects"].push_back(
      {{"name", "mesh"}, {"material", "receiver"}, {"shape", {{"type", "obj"}, {"path", path}}}});
  return scene;
}

fs::path writeScene(const TempDir& dir, const std::string& name, const json& scene) {
  const fs::path path = dir / name;
  writeFile(path, scene.dump(2));
  return path;
}

std::string renderOf(const fs::path& scene, const TempDir& dir) {
  return "render " + shellArgument(scene) + " --mode static --frame 0 --width 8 --height 6 --out " +
         shellArgument(dir / "out.png") + kCoarse;
}

}  // namespace

TEST_CASE("integers beyond int, too many threads and hexadecimal numbers say what is allowed",
          "[cli][hostile]") {
  const TempDir dir;
  const std::string squares = shellArgument(kSquares);
  const std::string render = "render " + squares + " --mode static --frame 0 --out " +
                             shellArgument(dir / "out.png") + " ";
  const std::pair<std::string, std::string> cases[] = {
      {"reference " + squares + " --stride 99999999999",
       "error: --stride: must lie in [1, 2147483647], got 99999999999"},
      {render + "--width 2147483648", "error: --width: must lie in [1, 16384], got 2147483648"},
      {render + "--height 0", "error: --height: must lie in [1, 16384], got 0"},
      {"solve " + squares + " --mode static --threads 2147483647",
       "error: --threads: must lie in [0, 1024], got 2147483647"},
      {"solve " + squares + " --mode static --max-iterations 0",
       "error: --max-iterations: must be >= 1, got 0"},
      {"solve " + squares + " --mode static --eps 0x10", "error: --eps: \"0x10\" is not a number"},
      {"solve " + squares + " --mode static --eps ' 0.1'",
       "error: --eps: \" 0.1\" is not a number"},
      {"solve " + squares + " --mode static --eps 0x1p9999",
       "error: --eps: \"0x1p9999\" is not a number"},
      {"solve " + squares + " --mode static --rays 0x10",
       "error: --rays: \"0x10\" is not an integer"},
      {"solve " + squares + " --mode static --max-memory 0x10M",
       "error: --max-memory: \"0x10\" is not a number"},
  };
  for (const auto& [arguments, message] : cases) {
    INFO("strad " << arguments);
    const Run run = runStrad(arguments, dir);
    CHECK(run.exitCode == 2);
    CHECK(run.err == message + "\n");
  }
  const Run hundred = runStrad(
      "solve " + squares + " --mode static --threads 1024 --eps 1e-3" + " --min-area 0.05", dir);
  INFO(hundred.err);
  CHECK(hundred.exitCode == 0);
}

TEST_CASE("{frame} is replaced wherever it stands in render's --out", "[render][hostile]") {
  const TempDir dir, logs;
  fs::create_directory(dir / "0");
  REQUIRE(runStrad("render " + shellArgument(kSquares) +
                       " --mode static --frame 0 --width 8 --height 6 --out " +
                       shellArgument(dir / "{frame}" / "f{frame}-{frame}.png") + kCoarse,
                   logs)
              .exitCode == 0);
  CHECK(fs::exists(dir / "0" / "f0-0.png"));
}

TEST_CASE("compare names a differing setting at its JSON pointer", "[cli][hostile]") {
  const TempDir dir;
  json report = strad::makeSolveReport(strad::test::sampleSolution(), strad::test::sampleScene(),
                                       strad::test::sampleContext());
  const fs::path base = dir / "base.json", other = dir / "k-st.json";
  writeFile(base, report.dump());
  report["settings"]["eps"] = 0.02;
  writeFile(other, report.dump());
  requireOneErrorLine(runStrad("compare " + shellArgument(base) + " " + shellArgument(other), dir),
                      2, other.string() + ":/settings/eps: 0.02 but BASE has 0.05");
}

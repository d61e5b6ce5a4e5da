// The memory cap (--max-memory, SPEC section 4's exit 3): what it measures and when it stops a
// run.

#include "solver/util/memory_cap.h"

#include <malloc.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "solver/accel/visibility.h"
#include "solver/hr/solve_setup.h"
#include "solver/scene/scene_builder.h"
#include "solver/util/error.h"
#include "solver/util/json_cursor.h"
#include "tests/support.h"

using namespace strad;
namespace fs = std::filesystem;

TEST_CASE("the resident set grows by what the process touches", "[memory]") {
  const int64_t before = int64_t(residentSetBytes());
  REQUIRE(before > 0);
  constexpr int64_t kBytes = 64 << 20;
  std::unique_ptr<char[]> block(new char[kBytes]);
  std::memset(block.get(), 1, kBytes);
  CHECK(int64_t(residentSetBytes()) - before >= kBytes - (1 << 20));
  CHECK(block[kBytes - 1] == 1);
  CHECK(defaultMemoryCap() == physicalMemoryBytes() / 5 * 4);
  CHECK(physicalMemoryBytes() > residentSetBytes());
}

TEST_CASE("bytes are written in binary units", "[memory]") {
  CHECK(formatBytes(512) == "512 bytes");
  CHECK(formatBytes(12 << 10) == "12 KiB");
  CHECK(formatBytes(300 << 20) == "300 MiB");
  CHECK(formatBytes(uint64_t(3) << 29) == "1.5 GiB");
}

TEST_CASE("the cap stops on accounted bytes or on the resident set, and 0 is no cap", "[memory]") {
  CHECK_NOTHROW(enforceMemoryCap(0, uint64_t(1) << 62, "links"));
  CHECK_NOTHROW(enforceMemoryCap(uint64_t(1) << 62, 1000, "links"));
  CHECK_THROWS_WITH(enforceMemoryCap(1000, 1000, "links"),
                    "links: 1000 bytes, reaching the memory cap of 1000 bytes (--max-memory)");
  // The process holds more than 1 MiB: the resident set reaches the cap first.
  CHECK_THROWS_AS(enforceMemoryCap(1 << 20, 0, "links"), ResourceError);
  CHECK_THROWS_WITH(enforceMemoryCap(1 << 20, 0, "links"),
                    Catch::StartsWith("the process's resident set is "));
}

TEST_CASE("a JSON document is counted as it is parsed and stops at the cap", "[memory]") {
  // 2 million numbers: 4 MB of text and 32 bytes a value, 68 MB in all, passing 50 MiB
  // partway (the resident set, which holds less, may reach it too: the message names both).
  std::string text = "[0";
  for (int i = 1; i < 2000000; ++i) text += ",0";
  text += "]";
  CHECK_THROWS_AS(parseJson(text, "t.json", 50 << 20), ResourceError);
  CHECK_THROWS_WITH(parseJson(text, "t.json", 50 << 20),
                    Catch::Contains("the JSON of t.json, parsed so far (estimated): "));
  CHECK(parseJson(text, "t.json", 0).size() == 2000000);
  CHECK(parseJson(text, "t.json", uint64_t(1) << 30).size() == 2000000);
  // A string's characters count once they no longer fit inline (15).
  CHECK(jsonStringBytes(16) - jsonStringBytes(15) == 17 + 16);
  CHECK(jsonStringBytes(15) == jsonStringBytes(0));
}

TEST_CASE("visibility over many frames is refused before it is built when it cannot fit",
          "[memory]") {
  // 65,535 frames of 2,000 moving quads: each quad's vertices at every frame, about 30 GiB.
  SceneBuilder builder("many", kMaxFrames, 1.0);
  const uint32_t m = builder.material("m", 0.5, 1.0);
  builder.object("moving", Motion({{0.0, Pose{}}, {1.0, Pose{glm::dquat(1, 0, 0, 0), Vec3(1)}}}));
  for (int i = 0; i < 2000; ++i) builder.square(m, Vec3(0, 0, i), 2, 1.0);
  const Scene scene = builder.build();
  CHECK(Visibility::estimatedBytes(scene) > uint64_t(30) << 30);
  SolverSettings settings;
  settings.maxMemoryBytes = uint64_t(16) << 30;
  // Space-time solves so long an animation in windows of 150 frames, whose structures fit;
  // every frame's, which frame by frame needs, are refused before they are built.
  const SolveSetup setup(scene, settings);
  CHECK(Visibility::estimatedBytes(scene, 150) < settings.maxMemoryBytes);
  CHECK_THROWS_WITH(setup.wholeAnimation(),
                    Catch::StartsWith("the visibility structures of 65535 frames (estimated): "));
  // Windows as long as the animation: the setup itself is refused.
  settings.windowFrames = kMaxFrames;
  settings.given = std::set<std::string>{"window_frames"};
  CHECK_THROWS_WITH(SolveSetup(scene, settings),
                    Catch::StartsWith("the placement and visibility structures of 65535 frames "
                                      "(estimated): "));
}

TEST_CASE("the visibility estimate bounds what the default layout takes", "[memory]") {
  SceneBuilder builder("moving", 3000, 1.0);
  const uint32_t m = builder.material("m", 0.5, 1.0);
  builder.object("room").box(m, Vec3(0), Vec3(10), true, 4);
  builder.object("moving", Motion({{0.0, Pose{}}, {1.0, Pose{glm::dquat(1, 0, 0, 0), Vec3(1)}}}));
  for (int i = 0; i < 20; ++i) builder.square(m, Vec3(5, 5, 1 + 0.1 * i), 2, 0.5);
  const Scene scene = builder.build();
  const Placement placement(scene);
  // The heap's free pages go back first: what the structures took from pages that earlier
  // tests left resident would not show in the resident set.
  ::malloc_trim(0);
  const int64_t before = int64_t(residentSetBytes());
  const Visibility visibility(placement);
  // Signed: a resident set that shrank meanwhile is a negative growth, not a wrapped one.
  const int64_t used = int64_t(residentSetBytes()) - before;
  INFO("measured " << used << ", estimated " << Visibility::estimatedBytes(scene));
  // 20 moving quads at 3,000 frames, 48 bytes of vertices each: the estimate is not of nothing.
  CHECK(used > 20 * 3000 * 48);
  CHECK(int64_t(Visibility::estimatedBytes(scene)) >= used);
  // What Embree counts for itself, as the reports give it: the same structures.
  INFO("Embree's count " << visibility.bytes());
  CHECK(visibility.bytes() > uint64_t(20 * 3000 * 48));
  CHECK(visibility.bytes() <= Visibility::estimatedBytes(scene));
}

TEST_CASE("a solve that outgrows --max-memory exits 3 with no report", "[memory][cli]") {
  test::TempDir dir;
  const fs::path report = dir / "report.json";
  const std::string squares = test::sceneFile("analytic/parallel-squares.json");
  // --eps 0 and a subnormal --min-area refine without end: only the cap stops it.
  const test::Run run = test::runStrad("solve '" + squares +
                                           "' --mode static --eps 0 --min-area 1e-320 "
                                           "--max-memory 100M --report '" +
                                           report.string() + "'",
                                       dir);
  INFO(run.err);
  CHECK(run.exitCode == 3);
  CHECK(run.errLines() == 1);
  CHECK(run.err.rfind("error: resource limit: the hierarchy's elements and links after this "
                      "refinement round: ",
                      0) == 0);
  CHECK_FALSE(fs::exists(report));

  for (const char* bad : {"0", "-1G", "12X", "G", "1e30G"}) {
    const test::Run refused =
        test::runStrad("solve '" + squares + "' --mode static --max-memory " + bad, dir);
    INFO(bad << ": " << refused.err);
    CHECK(refused.exitCode == 2);
    CHECK(refused.err.rfind("error: --max-memory: ", 0) == 0);
  }
}

TEST_CASE("65,535 frames is the limit: one more is bad input, and visibility must fit the cap",
          "[memory][cli]") {
  test::TempDir dir;
  nlohmann::json scene =
      nlohmann::json::parse(test::readFile(test::sceneFile("analytic/parallel-squares.json")));
  scene["animation"] = {{"duration", 1.0}, {"frames", kMaxFrames + 1}};
  scene["objects"][1]["motion"] = {
      {"keyframes",
       {{{"time", 0}, {"translate", {0, 0, 0}}}, {{"time", 1}, {"translate", {0.1, 0, 0}}}}}};
  const fs::path path = dir / "frames.json";
  test::writeFile(path, scene.dump());
  const test::Run tooMany = test::runStrad("solve '" + path.string() + "' --mode spacetime", dir);
  CHECK(tooMany.exitCode == 2);
  CHECK(tooMany.err == "error: " + path.string() +
                           ":/animation/frames: frames must lie in [1, 65535], found 65536\n");

  // 40 moving faces (an OBJ grid): their vertices at every frame outweigh the two objects'
  // radiosity at every frame, which is checked before.
  std::string grid;
  for (int i = 0; i <= 40; ++i)
    grid += "v " + std::to_string(i) + " 0 0\nv " + std::to_string(i) + " 0 1\n";
  for (int i = 0; i < 40; ++i)
    grid += "f " + std::to_string(2 * i + 1) + " " + std::to_string(2 * i + 3) + " " +
            std::to_string(2 * i + 4) + " " + std::to_string(2 * i + 2) + "\n";
  test::writeFile(dir / "grid.obj", grid);
  scene["objects"][1]["shape"] = {{"type", "obj"}, {"path", "grid.obj"}};
  scene["animation"]["frames"] = kMaxFrames;
  test::writeFile(path, scene.dump());
  // Frame by frame needs the structures of every frame (space-time's windows would fit).
  const test::Run capped =
      test::runStrad("solve '" + path.string() + "' --mode static --max-memory 100M", dir);
  CHECK(capped.exitCode == 3);
  CHECK(capped.err.rfind("error: resource limit: the visibility structures of 65535 frames "
                         "(estimated): ",
                         0) == 0);
}

// The `strad` program against hostile inputs (SPEC section 4): cameras far beyond the scene,
// grids and images larger than the memory cap, inputs that are devices or FIFOs, OBJ files
// edited under a scene, the file size limit, stale and long temporary names, out-of-range and
// hexadecimal numbers, and outputs that cannot be written. Each refused with its exit code and
// one line naming the file or flag, none crashing.

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

// Runs strad with stdout redirected by `redirection` (">/dev/full", ">&-"); stderr is captured.
Run runWithStdout(const std::string& arguments, const std::string& redirection,
                  const TempDir& dir) {
  const fs::path err = dir / "err.txt";
  const std::string command = std::string("'") + STRAD_BINARY + "' " + arguments + " " +
                              redirection + " 2>" + shellArgument(err);
  const int status = std::system(command.c_str());
  Run run;
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.err = readFile(err);
  return run;
}

fs::path writeSampleReport(const TempDir& dir) {
  const fs::path report = dir / "r.json";
  writeFile(report, strad::makeSolveReport(strad::test::sampleSolution(),
                                           strad::test::sampleScene(), strad::test::sampleContext())
                        .dump());
  return report;
}

// A file name of `bytes` bytes, ending in ".json".
std::string nameOfLength(size_t bytes, char filler) {
  return std::string(bytes - 5, filler) + ".json";
}

// The directory's limit on names (255 on most file systems).
size_t nameMaxOf(const fs::path& directory) {
  const long nameMax = ::pathconf(directory.c_str(), _PC_NAME_MAX);
  REQUIRE(nameMax > 5);
  return size_t(nameMax);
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
TEST_CASE(
    "a camera beyond 1e9 m, a zero or parallel up, a look_at at the position or a field of view "
    "outside (0, 180) is exit 2 at its key",
    "[cli][hostile][scene]") {
  const TempDir dir;
  const std::pair<std::string, std::string> cases[] = {
      {"position", "1e19"}, {"position", "3.5e38"}, {"position", "1e160"}, {"look_at", "-2e9"}};
  for (const auto& [key, value] : cases) {
    INFO(key << " " << value);
    json scene = squares();
    scene["camera"][key][0] = std::stod(value);
    const fs::path path = writeScene(dir, "far.json", scene);
    requireOneErrorLine(runStrad(renderOf(path, dir), dir), 2,
                        path.string() + ":/camera/" + key + ": " + key +
                            " components must be at most 1e9 in magnitude");
  }
  json scene = squares();
  scene["camera"]["up"] = {0, 0, 0};
  fs::path path = writeScene(dir, "up.json", scene);
  requireOneErrorLine(runStrad(renderOf(path, dir), dir), 2,
                      path.string() + ":/camera/up: up must not be zero");
  scene = squares();
  scene["camera"]["look_at"] = scene["camera"]["position"];
  path = writeScene(dir, "at.json", scene);
  requireOneErrorLine(runStrad(renderOf(path, dir), dir), 2,
                      path.string() + ":/camera/look_at: look_at must differ from position");
  scene = squares();
  json& camera = scene["camera"];
  camera["up"] = json::array();
  for (int i = 0; i < 3; ++i)
    camera["up"].push_back(camera["look_at"][i].get<double>() -
                           camera["position"][i].get<double>());
  path = writeScene(dir, "parallel.json", scene);
  requireOneErrorLine(runStrad(renderOf(path, dir), dir), 2,
                      path.string() + ":/camera/up: up must not be parallel to the view direction");
  for (const double fov : {0.0, 180.0, -1e300}) {
    INFO("fov " << fov);
    scene = squares();
    scene["camera"]["fov_degrees"] = fov;
    path = writeScene(dir, "fov.json", scene);
    requireOneErrorLine(runStrad(renderOf(path, dir), dir), 2,
                        path.string() + ":/camera/fov_degrees: fov_degrees must lie in (0, 180)");
  }
  CHECK_FALSE(fs::exists(dir / "out.png"));
}

TEST_CASE("a camera at 1e9 m, and a huge or tiny up and view direction, render", "[render]") {
  const TempDir dir;
  json scene = squares();
  scene["camera"]["position"] = {1e9, 0.5, 0.5};
  scene["camera"]["up"] = {0, 1e300, 0};
  REQUIRE(runStrad(renderOf(writeScene(dir, "far.json", scene), dir), dir).exitCode == 0);
  scene["camera"]["position"] = {0.5, 0.5, 1e-300};
  scene["camera"]["look_at"] = {0.5, 0.5, 0};
  scene["camera"]["up"] = {0, 1e-310, 0};
  const Run tiny = runStrad(renderOf(writeScene(dir, "tiny.json", scene), dir), dir);
  INFO(tiny.err);
  CHECK(tiny.exitCode == 0);
}

TEST_CASE("inputs that are devices, FIFOs or over 1 GiB are exit 2 naming them, not read",
          "[cli][hostile][scene]") {
  const TempDir dir;
  REQUIRE(::mkfifo((dir / "fifo").c_str(), 0644) == 0);
  // A FIFO without a writer would block a reader for ever: `timeout` ends a hang.
  const auto run = [&dir](const std::string& arguments) {
    return runStrad(arguments, dir, "timeout 20 ");
  };
  const std::string solve = " --mode static" + kCoarse;
  requireOneErrorLine(run("solve " + shellArgument(dir / "fifo") + solve), 2,
                      (dir / "fifo").string() + ": is a FIFO, not a regular file");
  requireOneErrorLine(run("solve " + shellArgument(kSquares) + solve + " --reference " +
                          shellArgument(dir / "fifo")),
                      2, (dir / "fifo").string() + ": is a FIFO, not a regular file");
  // Sparse: a size past the bound takes no room on disk.
  const fs::path huge = dir / "huge.obj";
  writeFile(huge, "");
  fs::resize_file(huge, (uint64_t(1) << 30) + 1);
  const std::pair<std::string, std::string> objects[] = {
      {"/dev/zero", "is a character device, not a regular file"},
      {"fifo", "is a FIFO, not a regular file"},
      {"huge.obj", "is larger than the 1 GiB an input may have"}};
  for (const auto& [obj, what] : objects) {
    INFO(obj);
    const fs::path scene = writeScene(dir, "scene.json", squaresWithObj(obj));
    requireOneErrorLine(run("solve " + shellArgument(scene) + solve), 2,
                        scene.string() + ":/objects/2/shape/path: OBJ file \"" +
                            (obj[0] == '/' ? obj : (dir / obj).string()) + "\" " + what);
  }
}

TEST_CASE("scene_hash covers the OBJ files, and stays the file's hash without them",
          "[cli][hostile][scene]") {
  const TempDir dir;
  const auto hashOf = [&dir](const fs::path& scene) {
    const Run run = runStrad("solve " + shellArgument(scene) + " --mode static" + kCoarse, dir);
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    return json::parse(run.out)["scene_hash"].get<std::string>();
  };
  CHECK(hashOf(kSquares) == strad::fnv1a64Hex(readFile(kSquares)));
  CHECK(strad::loadScene(strad::test::sceneFile("actor.json")).contentHash == "95e09953d2a71940");

  const fs::path scene = writeScene(dir, "scene.json", squaresWithObj("mesh.obj"));
  writeFile(dir / "mesh.obj", "v 5 0 0\nv 6 0 0\nv 5 1 0\nf 1 2 3\n");
  const std::string before = hashOf(scene);
  CHECK(before != strad::fnv1a64Hex(readFile(scene)));
  writeFile(dir / "mesh.obj", "v 5 0 0\nv 6 0 0\nv 5 2 0\nf 1 2 3\n");
  CHECK(hashOf(scene) != before);
}

TEST_CASE("under ulimit -f a report is exit 3 naming it, and leaves no temporary file",
          "[cli][hostile][output]") {
  const TempDir dir, logs;
  const fs::path report = dir / "r.json";
  // 1 block of 512 bytes: a report is larger, the error line is not.
  const Run run = runStrad("solve " + shellArgument(kSquares) + " --mode static" + kCoarse +
                               " --report " + shellArgument(report),
                           logs, "ulimit -f 1; exec ");
  requireOneErrorLine(run, 3, "resource limit: " + report.string() + ": cannot write: ");
  CHECK(fs::is_empty(dir.path()));
  // A PNG alike (640 x 480 pixels compress to more than 512 bytes).
  const fs::path png = dir / "p.png";
  const Run render = runStrad("render " + shellArgument(kSquares) + " --mode static --frame 0" +
                                  kCoarse + " --out " + shellArgument(png),
                              logs, "ulimit -f 1; exec ");
  requireOneErrorLine(render, 3, "resource limit: " + png.string() + ": cannot write: ");
  CHECK(fs::is_empty(dir.path()));
}

TEST_CASE("strad solve passes over a stale temporary file that has its process id",
          "[cli][hostile][output]") {
  const TempDir dir, logs;
  const fs::path report = dir / "r.json";
  // The shell makes the file strad's temporary name would be, then becomes strad: same pid.
  const Run run = runStrad("solve " + shellArgument(kSquares) + " --mode static" + kCoarse +
                               " --report " + shellArgument(report),
                           logs, "echo stale >" + shellArgument(report) + ".tmp.$$; exec ");
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  CHECK(json::parse(readFile(report))["format"] == "strad-report/1");
  int stale = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir.path()))
    if (entry.path() != report) {
      ++stale;
      CHECK(entry.path().filename().string().rfind("r.json.tmp.", 0) == 0);
      CHECK(readFile(entry.path()) == "stale\n");
    }
  CHECK(stale == 1);
}

TEST_CASE("every command that writes a file refuses a missing directory before solving",
          "[cli][hostile][output]") {
  const TempDir dir;
  const fs::path missing = dir / "missing", report = missing / "r.json", png = missing / "p.png";
  const std::string scene = shellArgument(kSquares),
                    reportFlag = " --report " + shellArgument(report);
  // sweep checks its report before it reads the reference, which need not exist.
  const std::pair<std::string, fs::path> cases[] = {
      {"solve " + scene + " --mode static" + reportFlag, report},
      {"bench " + scene + reportFlag, report},
      {"lifetimes " + scene + reportFlag, report},
      {"reference " + scene + reportFlag, report},
      {"sweep " + scene + " --reference " + shellArgument(dir / "ref.json") + reportFlag, report},
      {"render " + scene + " --mode static --frame 0 --out " + shellArgument(png), png}};
  for (const auto& [arguments, output] : cases) {
    INFO("strad " << arguments);
    requireOneErrorLine(runStrad(arguments + kCoarse, dir), 2,
                        output.string() + ": directory " + missing.string() + " does not exist");
  }
  CHECK_FALSE(fs::exists(missing));
  // A file where the directory should be (report.json/r.json) is no directory.
  const fs::path file = dir / "report.json";
  writeFile(file, "{}");
  requireOneErrorLine(runStrad("solve " + scene + " --mode static --report " +
                                   shellArgument(file / "r.json") + kCoarse,
                               dir),
                      2, (file / "r.json").string() + ": " + file.string() + " is not a directory");
  CHECK(readFile(file) == "{}");
}

TEST_CASE("a stale temporary name is passed over, and the longest names are written",
          "[output][hostile]") {
  const TempDir dir;
  const fs::path path = dir / "r.json";
  // What an earlier process of this pid left: a file, and a directory at the next name.
  const fs::path stale = dir / ("r.json.tmp." + std::to_string(::getpid()));
  writeFile(stale, "stale");
  fs::create_directory(stale.string() + ".1");
  strad::writeFileAtomically(path, "report");
  CHECK(readFile(path) == "report");
  CHECK(readFile(stale) == "stale");
  CHECK(fs::is_directory(stale.string() + ".1"));
  CHECK_FALSE(fs::exists(stale.string() + ".2"));

  // 245 bytes (the longest the directory takes, if less), and the directory's limit.
  const size_t nameMax = nameMaxOf(dir.path());
  for (const size_t bytes : {std::min<size_t>(245, nameMax), nameMax}) {
    INFO(bytes << " bytes");
    const fs::path longest = dir / nameOfLength(bytes, 'r');
    CHECK_NOTHROW(strad::checkWritable(longest));
    strad::writeFileAtomically(longest, "report");
    CHECK(readFile(longest) == "report");
  }
}

TEST_CASE("a report name too long for the file system is exit 2 before solving",
          "[cli][hostile][output]") {
  const TempDir dir, logs;
  const size_t nameMax = nameMaxOf(dir.path());
  const fs::path report = dir / nameOfLength(nameMax + 1, 'r');
  const Run run = runStrad("solve " + shellArgument(kSquares) + " --mode static" + kCoarse +
                               " --report " + shellArgument(report),
                           logs);
  requireOneErrorLine(run, 2,
                      report.string() + ": file name longer than the " + std::to_string(nameMax) +
                          " bytes the file system allows");
  CHECK(fs::is_empty(dir.path()));
  // 245 bytes (the longest the directory takes, if less) and the limit itself are good names,
  // whose temporary names are shortened to fit.
  for (const size_t bytes : {std::min<size_t>(245, nameMax), nameMax}) {
    INFO(bytes << " bytes");
    const fs::path longest = dir / nameOfLength(bytes, 'r');
    REQUIRE(runStrad("solve " + shellArgument(kSquares) + " --mode static" + kCoarse +
                         " --report " + shellArgument(longest),
                     logs)
                .exitCode == 0);
    CHECK(json::parse(readFile(longest))["format"] == "strad-report/1");
  }
}

TEST_CASE("stdout that cannot be written is exit 3 when it has no room", "[cli][hostile]") {
  // Without the device the shell would make /dev/full a regular file, and the checks would
  // fail for another reason (Catch2 2 has no SKIP).
  struct stat full {};
  if (::stat("/dev/full", &full) != 0 || !S_ISCHR(full.st_mode))
    FAIL("/dev/full is not a character device here: the test needs it");
  const TempDir dir;
  const fs::path report = writeSampleReport(dir);
  for (const std::string& arguments :
       {"compare " + shellArgument(report) + " " + shellArgument(report),
        "solve " + shellArgument(kSquares) + " --mode static" + kCoarse, std::string("--help"),
        std::string("render --help")}) {
    INFO("strad " << arguments);
    requireOneErrorLine(runWithStdout(arguments, ">/dev/full", dir), 3,
                        "resource limit: stdout: cannot write: ");
  }
  const Run device = runStrad(
      "solve " + shellArgument(kSquares) + " --mode static" + kCoarse + " --report /dev/full", dir);
  requireOneErrorLine(device, 3, "resource limit: /dev/full: cannot write: ");
}

TEST_CASE("a closed stdout fails a command that prints to it, and no other", "[cli][hostile]") {
  const TempDir dir;
  const fs::path report = writeSampleReport(dir);
  requireOneErrorLine(
      runWithStdout("compare " + shellArgument(report) + " " + shellArgument(report), ">&-", dir),
      2, "stdout: cannot write: ");
  // Nothing goes to stdout: closing it at the end finds it never open, which is no failure.
  const fs::path written = dir / "written.json";
  const Run solve = runWithStdout("solve " + shellArgument(kSquares) + " --mode static" + kCoarse +
                                      " --report " + shellArgument(written),
                                  ">&-", dir);
  INFO(solve.err);
  CHECK(solve.exitCode == 0);
  CHECK(json::parse(readFile(written))["format"] == "strad-report/1");
}

TEST_CASE("an evaluation grid or images beyond --max-memory are exit 3 before they are built",
          "[cli][hostile][memory]") {
  const TempDir dir;
  const fs::path report = dir / "r.json";
  for (const char* spacing : {"1e-6", "1e-300"}) {
    INFO(spacing);
    const Run run = runStrad("reference " + shellArgument(kSquares) + " --grid-spacing " + spacing +
                                 " --max-memory 50M --report " + shellArgument(report) + kCoarse,
                             dir);
    requireOneErrorLine(run, 3, "resource limit: the evaluation grid of ");
    CHECK(run.err.find("(--max-memory)") != std::string::npos);
  }
  const Run images = runStrad("render " + shellArgument(kSquares) +
                                  " --side-by-side --frame 0 --width 4096 --height 4096 "
                                  "--max-memory 50M --out " +
                                  shellArgument(dir / "big.png") + kCoarse,
                              dir);
  requireOneErrorLine(images, 3, "resource limit: the images of a frame of 4096 x 4096 pixels");
  CHECK_FALSE(fs::exists(report));
  CHECK_FALSE(fs::exists(dir / "big.png"));
}

TEST_CASE("lifetimes thresholds and rendered frames given twice are refused, by value",
          "[cli][hostile]") {
  const TempDir dir;
  const fs::path report = dir / "r.json";
  requireOneErrorLine(
      runStrad("lifetimes " + shellArgument(kSquares) +
                   " --energy-threshold 0.1,0.2,1e-1 --report " + shellArgument(report) + kCoarse,
               dir),
      2, "--energy-threshold: 0.1 is given twice: ");
  requireOneErrorLine(runStrad("render " + shellArgument(kSquares) +
                                   " --mode static --frame 0,00 --width 8 --height 6 --out " +
                                   shellArgument(dir / "f{frame}.png") + kCoarse,
                               dir),
                      2, "--frame: 0 is given twice: ");
  CHECK_FALSE(fs::exists(report));
  CHECK_FALSE(fs::exists(dir / "f0.png"));
}

TEST_CASE("link lifetimes at thresholds beyond --max-memory are exit 3 before they are kept",
          "[cli][hostile][memory]") {
  const TempDir dir;
  const std::string blocker = strad::test::sceneFile("analytic/blocker-passing.json");
  // 4,000 thresholds keep a run per link each: 64 bytes a run, some 200 links a frame.
  std::string thresholds = "0.0001";
  for (int i = 2; i <= 4000; ++i) thresholds += "," + std::to_string(0.0001 * i);
  const std::string lifetimes = "lifetimes " + shellArgument(blocker) + " --energy-threshold " +
                                thresholds + kCoarse + " --report " + shellArgument(dir / "r.json");
  const Run run = runStrad(lifetimes + " --max-memory 30M", dir);
  requireOneErrorLine(run, 3, "resource limit: the link lifetimes of ");
  CHECK(run.err.find(" links at 4000 energy thresholds (estimated): ") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "r.json"));
  CHECK(runStrad(lifetimes, dir).exitCode == 0);
}

TEST_CASE("a report of many objects at many frames beyond --max-memory is exit 3 before solving",
          "[cli][hostile][memory]") {
  const TempDir dir;
  // 1,000 squares above a lamp over 257 frames: 257,257 object frames of radiosity, each some
  // 170 bytes solved and as JSON, pass 30 MiB.
  json scene = squares();
  scene["animation"] = {{"duration", 1.0}, {"frames", 257}};
  scene["objects"] = json::array({scene["objects"][0]});
  for (int i = 0; i < 1000; ++i) {
    const double x = 2 + (i % 25) * 0.4, z = (i / 25) * 0.25;
    scene["objects"].push_back(
        {{"name", "q" + std::to_string(i)},
         {"material", "receiver"},
         {"shape",
          {{"type", "quad"},
           {"vertices", {{x + 0.2, 1, z}, {x + 0.2, 1, z + 0.2}, {x, 1, z + 0.2}, {x, 1, z}}}}}});
  }
  const fs::path path = writeScene(dir, "many.json", scene);
  const fs::path report = dir / "r.json";
  for (const std::string& command :
       {"solve " + shellArgument(path) + " --mode spacetime", "bench " + shellArgument(path)}) {
    INFO(command);
    const std::string run = command + kCoarse + " --report " + shellArgument(report);
    requireOneErrorLine(runStrad(run + " --max-memory 30M", dir), 3,
                        "resource limit: the radiosity of 1001 objects at 257 frames, solved and "
                        "reported (estimated): ");
    CHECK_FALSE(fs::exists(report));
  }
  CHECK(runStrad("solve " + shellArgument(path) + " --mode spacetime" + kCoarse + " --report " +
                     shellArgument(report),
                 dir)
            .exitCode == 0);
}

TEST_CASE("an OBJ file beyond --max-memory is exit 3 before it is read or built",
          "[cli][hostile][memory]") {
  const TempDir dir;
  const fs::path scene = writeScene(dir, "s.json", squaresWithObj("mesh.obj"));
  const fs::path mesh = dir / "mesh.obj";
  const std::string solve = "solve " + shellArgument(scene) + " --mode static --max-memory 20M" +
                            kCoarse + " --report " + shellArgument(dir / "r.json");
  // 200,000 triangles in 1.6 MB: their faces, loops and indices, estimated, pass 20 MiB.
  std::string faces = "v 0 0.5 0\nv 0 0.5 1\nv 1 0.5 0\n";
  for (int i = 0; i < 200000; ++i) faces += "f 1 2 3\n";
  writeFile(mesh, faces);
  requireOneErrorLine(runStrad(solve, dir), 3,
                      "resource limit: OBJ file \"" + mesh.string() +
                          "\" of 200000 faces and 3 vertices (estimated): ");
  // 12 MiB of comments: the text and the copy tinyobjloader reads, refused before reading.
  writeFile(mesh, std::string(12 << 20, '#'));
  requireOneErrorLine(runStrad(solve, dir), 3,
                      "resource limit: OBJ file \"" + mesh.string() +
                          "\" of 12 MiB (estimated): 24 MiB, reaching the memory cap of 20 MiB");
  CHECK_FALSE(fs::exists(dir / "r.json"));
  // The same scene with one triangle fits.
  writeFile(mesh, "v 0 0.5 0\nv 0 0.5 1\nv 1 0.5 0\nf 1 2 3\n");
  CHECK(runStrad(solve, dir).exitCode == 0);
}

TEST_CASE("a JSON scene or reference beyond --max-memory is exit 3 as it is read",
          "[cli][hostile][memory]") {
  const TempDir dir;
  // A million numbers in 2 MB: their values, estimated at 32 bytes each, pass 20 MiB.
  std::string numbers = "[0";
  for (int i = 1; i < 1000000; ++i) numbers += ",0";
  const fs::path big = dir / "big.json";
  writeFile(big, numbers + "]");
  const std::string cap =
      " --max-memory 20M" + kCoarse + " --report " + shellArgument(dir / "r.json");
  const std::string asReference =
      "solve " + shellArgument(kSquares) + " --mode static --reference " + shellArgument(big) + cap;
  for (const std::string& command :
       {"solve " + shellArgument(big) + " --mode static" + cap, asReference}) {
    INFO(command);
    const Run run = runStrad(command, dir);
    requireOneErrorLine(run, 3, "resource limit: ");
    // Either the estimate or the resident set, whichever reaches the cap first.
    CHECK(run.err.find("the JSON of " + big.string() + ", parsed so far (estimated): ") !=
          std::string::npos);
  }
  // 24 MiB of blanks: refused before reading.
  writeFile(big, std::string(24 << 20, ' '));
  requireOneErrorLine(runStrad(asReference, dir), 3,
                      "resource limit: the JSON file " + big.string() +
                          ": 24 MiB, reaching the memory cap of 20 MiB");
  CHECK_FALSE(fs::exists(dir / "r.json"));
}

TEST_CASE(
    "a reference whose grid is beyond --max-memory or edited to a tiny spacing is refused "
    "before solving",
    "[cli][hostile][memory]") {
  const TempDir dir;
  const fs::path reference = dir / "ref.json";
  REQUIRE(runStrad("reference " + shellArgument(kSquares) + " --grid-spacing 0.5 --report " +
                       shellArgument(reference) + kCoarse,
                   dir)
              .exitCode == 0);
  const std::string judged = "solve " + shellArgument(kSquares) + " --mode static" + kCoarse;
  // Checked with the resident set, which 1 MiB is below: the grid's check is the first.
  const Run capped =
      runStrad(judged + " --reference " + shellArgument(reference) + " --max-memory 1M", dir);
  requireOneErrorLine(capped, 3, "resource limit: ");
  CHECK(capped.err.find("the evaluation grid of 8 points") != std::string::npos);

  // The grid is counted, not built: its points no longer match the file's.
  json edited = json::parse(readFile(reference));
  edited["grid"]["spacing_m"] = 1e-7;
  const fs::path tiny = writeScene(dir, "tiny-ref.json", edited);
  requireOneErrorLine(runStrad(judged + " --reference " + shellArgument(tiny), dir), 2,
                      tiny.string() + ":/grid/points: the scene's grid at this spacing has");
  requireOneErrorLine(
      runStrad("sweep " + shellArgument(kSquares) + " --reference " + shellArgument(tiny), dir), 2,
      tiny.string() + ":/grid/points");
}

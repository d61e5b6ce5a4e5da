// Solution files (strad solve --save-solution, strad render --solution): every hierarchy read
// back as it was solved, renders from a file the same as renders from a solve, and a file that
// is not a solution of the scene refused with a clear error, never a crash.

#include "solver/report/solution_file.h"

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "baseline/solve.h"
#include "solver/util/error.h"
#include "tests/cli_checks.h"
#include "tests/support.h"

using namespace strad;
namespace fs = std::filesystem;

namespace {

// A hierarchy's partition as its elements' splits, frames, areas and lines in pre-order: equal
// for two hierarchies exactly when they are the same solution, whatever order their pools hold
// the elements in.
struct ElementPrint {
  Split split;
  FrameSpan frames;
  double area;
  RadiosityLine line;
  bool operator==(const ElementPrint& o) const {
    return split == o.split && frames.begin == o.frames.begin && frames.end == o.frames.end &&
           area == o.area && line.mean == o.line.mean && line.slope == o.line.slope;
  }
};

void printSubtree(const Hierarchy& h, uint32_t e, std::vector<ElementPrint>& out) {
  out.push_back({h[e].split, h[e].frames(), h.areaOf(e), h.line(e)});
  for (int i = 0; i < childCount(h[e].split); ++i) printSubtree(h, h[e].firstChild + i, out);
}

std::vector<ElementPrint> printOf(const Hierarchy& h) {
  std::vector<ElementPrint> out;
  for (uint32_t root = 0; root < h.rootCount(); ++root) printSubtree(h, root, out);
  return out;
}

struct SavedSolve {
  std::vector<FrameWindow> windows;
  std::vector<std::vector<ElementPrint>> prints;  // per window
};

// Solves `scene` in `mode`, writing the solution file at `path` as the command does.
SavedSolve solveAndSave(const Scene& scene, Mode mode, const SolverSettings& settings,
                        const fs::path& path) {
  const SolveSetup setup(scene, settings);
  SolutionWriter writer(path.string(), scene, mode, setup.settings(mode));
  SavedSolve saved;
  solve(setup, mode, {}, [&](const HierarchicalSolver& solver, FrameWindow window) {
    writer.add(solver.hierarchy());
    saved.windows.push_back(window);
    saved.prints.push_back(printOf(solver.hierarchy()));
  });
  writer.commit();
  return saved;
}

// The message of the InputError that reading `path` for `scene` throws, or "" if none.
std::string readError(const fs::path& path, const Scene& scene) {
  const Placement placement(scene);
  try {
    SolutionFile file(path.string(), placement, 0);
    for (int k = 0; k < placement.frames(); ++k) file.hierarchyAt(k);
  } catch (const InputError& e) {
    return e.where() + ": " + e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a solution file reads back every hierarchy as it was solved, at the defaults",
          "[solution-file]") {
  const Scene scene = test::analyticScene("blocker-crossing");
  const test::TempDir dir;
  struct Case {
    Mode mode;
    std::optional<TimeBasis> basis;
    int windowFrames;
  };
  // Frame by frame; space-time at its default (linear here, where the blocker moves), constant,
  // and in windows.
  const Case cases[] = {{Mode::FrameByFrame, {}, 0},
                        {Mode::SpaceTime, {}, 0},
                        {Mode::SpaceTime, TimeBasis::Constant, 0},
                        {Mode::SpaceTime, {}, 15}};
  for (const Case& c : cases) {
    SolverSettings settings;
    settings.threads = 2;
    settings.timeBasis = c.basis;
    settings.windowFrames = c.windowFrames;
    settings.given->insert("window_frames");
    INFO(modeName(c.mode) << (c.basis ? timeBasisName(*c.basis) : "") << " windows of "
                          << c.windowFrames);
    const fs::path path = dir / "solution.bin";
    const SavedSolve saved = solveAndSave(scene, c.mode, settings, path);
    const Placement placement(scene);
    SolutionFile file(path.string(), placement, 0);
    CHECK(file.mode() == c.mode);
    REQUIRE(saved.windows.size() == (c.mode == Mode::FrameByFrame ? 40u
                                     : c.windowFrames             ? 3u
                                                                  : 1u));
    bool splitInTime = false;
    for (size_t w = 0; w < saved.windows.size(); ++w) {
      // Asked for by its last frame: any frame of a window answers with the whole window.
      const Hierarchy& read = file.hierarchyAt(saved.windows[w].end - 1);
      CHECK(read.window().begin == saved.windows[w].begin);
      CHECK(read.window().end == saved.windows[w].end);
      CHECK(printOf(read) == saved.prints[w]);
      for (const ElementPrint& e : saved.prints[w]) splitInTime |= e.split == Split::Time;
    }
    // The cases cover time splits and, under the linear basis, slopes.
    CHECK(splitInTime == (c.mode == Mode::SpaceTime));
  }
}

TEST_CASE("strad render --solution draws what rendering the solve draws, byte for byte",
          "[solution-file][render]") {
  const test::TempDir dir, logs;
  const std::string scene = test::quoted(test::sceneFile("analytic/blocker-crossing.json"));
  const std::string image = " --width 32 --height 24 --smooth --frame 3,12 --threads 2";
  const fs::path fbf = dir / "fbf.solution", st = dir / "st.solution";
  test::requireSuccess("solve " + scene + " --mode static --repeat 2 --save-solution " +
                           test::quoted(fbf) + " --report " + test::quoted(dir / "fbf.json"),
                       logs);
  test::requireSuccess("solve " + scene + " --mode spacetime --save-solution " + test::quoted(st) +
                           " --report " + test::quoted(dir / "st.json"),
                       logs);
  test::requireSuccess("render " + scene + " --side-by-side" + image + " --out " +
                           test::quoted(dir / "solved-{frame}.png"),
                       logs);
  // The files in either order.
  test::requireSuccess("render " + scene + " --side-by-side --solution " + test::quoted(st) + "," +
                           test::quoted(fbf) + image + " --out " +
                           test::quoted(dir / "read-{frame}.png"),
                       logs);
  for (const char* frame : {"3", "12"}) {
    INFO("frame " << frame);
    const std::string solved = test::readFile(dir / ("solved-" + std::string(frame) + ".png"));
    CHECK(!solved.empty());
    CHECK(test::readFile(dir / ("read-" + std::string(frame) + ".png")) == solved);
  }
  // One mode from its file.
  test::requireSuccess("render " + scene + " --mode spacetime" + image + " --out " +
                           test::quoted(dir / "st-solved-{frame}.png"),
                       logs);
  test::requireSuccess("render " + scene + " --solution " + test::quoted(st) + image + " --out " +
                           test::quoted(dir / "st-read-{frame}.png"),
                       logs);
  CHECK(test::readFile(dir / "st-read-12.png") == test::readFile(dir / "st-solved-12.png"));

  // What --solution cannot be given with: exit 2, naming the flag.
  const std::string out = " --out " + test::quoted(dir / "bad-{frame}.png");
  test::requireBadInput(
      "render " + scene + " --solution " + test::quoted(st) + " --eps 0.01" + image + out,
      "--solution", logs);
  test::requireBadInput(
      "render " + scene + " --mode static --solution " + test::quoted(fbf) + image + out, "--mode",
      logs);
  test::requireBadInput(
      "render " + scene + " --side-by-side --solution " + test::quoted(st) + image + out,
      "--solution", logs);
  test::requireBadInput("render " + scene + " --side-by-side --solution " + test::quoted(st) + "," +
                            test::quoted(st) + image + out,
                        "--solution", logs);
  test::requireBadInput("solve " + scene + " --mode static --save-solution " +
                            test::quoted(dir / "same.json") + " --report " +
                            test::quoted(dir / "same.json"),
                        "--save-solution", logs);
}

TEST_CASE("a file that is not a solution of the scene is refused with a clear error",
          "[solution-file]") {
  const Scene scene = test::analyticScene("blocker-crossing");
  const test::TempDir dir;
  const fs::path path = dir / "solution.bin";
  SolverSettings settings;
  settings.threads = 2;
  solveAndSave(scene, Mode::SpaceTime, settings, path);
  const std::string bytes = test::readFile(path);
  REQUIRE(readError(path, scene).empty());

  // Another scene's.
  CHECK(readError(path, test::analyticScene("blocker-passing")).find("scene_hash") !=
        std::string::npos);
  // Not a solution file at all.
  test::writeFile(dir / "report.json", "{\"format\": \"strad-report/1\"}");
  CHECK(readError(dir / "report.json", scene).find("is not a solution file") != std::string::npos);
  // Cut short anywhere: refused, the frames it lacks named or its last hierarchy cut.
  for (size_t length : {size_t(0), size_t(10), size_t(20), bytes.size() / 2, bytes.size() - 1}) {
    INFO("cut at " << length << " of " << bytes.size());
    test::writeFile(dir / "cut.bin", bytes.substr(0, length));
    CHECK(!readError(dir / "cut.bin", scene).empty());
  }
  // Its elements' bytes changed: an unknown split, a number that is not finite, a time split
  // of a frame, or a tree that ends early or late is refused; any other change is a solution
  // still. Each byte of the first elements, set to each of a few values, is one or the other.
  // The magic line, the header's length and the header, then the first window's 16 bytes.
  uint32_t headerBytes = 0;
  const size_t magic = std::string(kSolutionFormat).size() + 1;
  std::memcpy(&headerBytes, bytes.data() + magic, 4);
  const size_t elementsStart = magic + 4 + headerBytes + 16;
  for (size_t at = elementsStart; at < elementsStart + 200; ++at)
    for (unsigned char value : {0x00, 0x01, 0x02, 0x03, 0x7f, 0xff}) {
      std::string changed = bytes;
      changed[at] = char(value);
      test::writeFile(dir / "changed.bin", changed);
      CHECK_NOTHROW(readError(dir / "changed.bin", scene));
    }
  std::string unknownSplit = bytes;
  unknownSplit[elementsStart] = 7;
  test::writeFile(dir / "split.bin", unknownSplit);
  CHECK(readError(dir / "split.bin", scene).find("unknown split 7") != std::string::npos);
}

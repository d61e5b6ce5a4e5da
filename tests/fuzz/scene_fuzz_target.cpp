// The scene fuzzer's entry point (libFuzzer's LLVMFuzzerTestOneInput): any input must load as a
// scene or be refused as bad input, and a scene that loads must solve in both modes and write
// its report, or stop at a resource limit (SPEC section 4); a scene with a camera is rendered
// at frame 0, as `strad render` would. Anything else, an other exception, a
// sanitizer report or an abort, is a crash. scripts/fuzz.sh runs it under ASan and UBSan;
// strad_fuzz_replay runs its seeds in every build.
//
// An input is a scene's JSON, optionally followed by a line "---obj---" and the text of an OBJ
// file that the scene can name as "fuzz.obj".

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "baseline/frame_by_frame.h"
#include "baseline/space_time.h"
#include "solver/render/pinhole_camera.h"
#include "solver/render/renderer.h"
#include "solver/report/report.h"
#include "solver/scene/scene_loader.h"
#include "solver/util/error.h"
#include "solver/util/parallel.h"
#include "tests/support.h"

namespace {

using namespace strad;

constexpr std::string_view kObjSeparator = "\n---obj---\n";
// Solving is for what loading lets through, not for long runs: larger scenes are loaded only.
constexpr int kMaxSolvedFrames = 16;
constexpr size_t kMaxSolvedFaces = 48;

// Coarse settings, relative to the scene so that any scale refines to a few levels.
SolverSettings fuzzSettings(const Scene& scene) {
  double largestArea = 0;
  for (const Face& face : scene.faces) {
    Polygon p;
    p.count = face.vertexCount;
    std::copy(face.local.begin(), face.local.end(), p.vertices.begin());
    largestArea = std::max(largestArea, p.area());
  }
  SolverSettings settings;
  settings.eps = 0.05;
  settings.minArea = largestArea / 64;
  settings.maxIterations = 20;
  settings.raysPerLink = 4;
  settings.quadratureOrder = 2;
  settings.threads = 1;
  settings.maxMemoryBytes = uint64_t(1) << 30;
  return settings;
}

void solveAndReport(const Scene& scene, const test::TempDir& dir) {
  const SolverSettings settings = fuzzSettings(scene);
  const ThreadLimit threads(settings.threads);
  const SolveSetup setup(scene, settings);
  const ReportContext context{"fuzz.json", RunInfo{}};
  // A small image, sharp and smooth: what the camera's rays meet is what is fuzzed.
  const RenderSettings render{16, 12, false};
  const auto renderFrame0 = [&](const HierarchicalSolver& solver, FrameWindow window) {
    if (!scene.camera || window.begin != 0) return;
    try {
      PinholeCamera(*scene.camera, render.width, render.height);
    } catch (const std::invalid_argument&) {
      return;  // strad render refuses such a camera as bad input
    }
    renderRadiosity(solver.hierarchy(), *scene.camera, 0, render);
    renderRadiosity(solver.hierarchy(), *scene.camera, 0, RenderSettings{16, 12, true});
  };
  writeReport(makeSolveReport(solveFrameByFrame(setup, {}, renderFrame0), scene, context),
              (dir / "static.json").string());
  writeReport(makeSolveReport(solveSpaceTime(setup), scene, context),
              (dir / "spacetime.json").string());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const size_t separator = input.find(kObjSeparator);
  const test::TempDir dir;
  if (separator != std::string_view::npos)
    test::writeFile(dir / "fuzz.obj", std::string(input.substr(separator + kObjSeparator.size())));
  try {
    const Scene scene = parseScene(std::string(input.substr(0, separator)), dir / "fuzz.json");
    if (scene.animation.frames <= kMaxSolvedFrames && scene.faces.size() <= kMaxSolvedFaces)
      solveAndReport(scene, dir);
  } catch (const InputError&) {
  } catch (const ResourceError&) {
  }
  return 0;
}

// strad render SCENE --mode static|spacetime|--side-by-side --frame K[,K...] --out FILE.png
//   [--smooth] [--continuous-time] [--width W --height H] [--exposure X] [--difference-scale X]
//   [settings]: the
// solution at frame K seen from the scene's camera, written as an 8-bit sRGB PNG; with
// --side-by-side, both modes' renderings and their difference in one image (the paper's Fig. 4).
// Several frames share one solve, which matters for space-time: it solves the whole animation.

#include <stdexcept>
#include <string>
#include <vector>

#include "baseline/solve.h"
#include "cli/commands.h"
#include "cli/solver_options.h"
#include "solver/render/image.h"
#include "solver/render/pinhole_camera.h"
#include "solver/render/renderer.h"
#include "solver/report/report.h"
#include "solver/scene/scene_loader.h"
#include "solver/util/atomic_file.h"
#include "solver/util/error.h"
#include "solver/util/memory_cap.h"
#include "solver/util/parallel.h"

namespace strad {

namespace {

// Larger images are surely a typo, and would take gigabytes.
constexpr int kMaxImageSide = 16384;
// In --out, stands for the frame number when --frame lists several frames.
const std::string kFramePlaceholder = "{frame}";

// The file of one frame: `destination` with every {frame} replaced by the frame number.
std::string framePath(std::string destination, int frame) {
  const std::string number = std::to_string(frame);
  for (size_t at = destination.find(kFramePlaceholder); at != std::string::npos;
       at = destination.find(kFramePlaceholder, at + number.size()))
    destination.replace(at, kFramePlaceholder.size(), number);
  return destination;
}

}  // namespace

int runRenderCommand(const Arguments& arguments) {
  std::string scenePath, destination;
  std::optional<Mode> mode;
  std::vector<int> frames;
  float exposure = 1.0f, differenceScale = 4.0f;
  bool sideBySide = false;
  RenderSettings render;
  SolverSettings settings;
  CommandLine commandLine(
      "render SCENE --mode static|spacetime --frame K[,K...] --out FILE.png [options]",
      "Solves SCENE in one mode and writes frame K as seen from the scene's camera: each pixel\n"
      "shows the radiosity of the surface its central ray meets (black for nothing or the back\n"
      "of a face), times the exposure, clamped to [0, 1] and sRGB-encoded. static solves frame\n"
      "K alone, as the frame-by-frame baseline does; spacetime solves the whole animation.\n"
      "--side-by-side solves both and writes static | spacetime | their difference in one\n"
      "image, as the paper's Fig. 4. Several frames share one space-time solve.");
  commandLine.addPositional("SCENE", "the scene file (strad-scene/1 JSON), with a camera",
                            &scenePath);
  addModeOption(commandLine, &mode);
  commandLine.addOption("--frame", "K[,K...]",
                        "the frame to render, 0 to frames - 1, or a comma-separated list of "
                        "frames (required)",
                        [&frames](const std::string& v) {
                          frames = parseDistinctList(
                              "--frame", v,
                              [](const std::string& flag, const std::string& item) {
                                return parseInteger(flag, item, 0);
                              },
                              [](int k) { return std::to_string(k); },
                              "each frame is rendered once, to its own file");
                        });
  commandLine.addOption("--out", "FILE",
                        "the PNG to write, whole or not at all (required); with several "
                        "frames, " +
                            kFramePlaceholder + " in FILE stands for the frame number",
                        [&destination](const std::string& v) {
                          if (v.empty() || v == "-") throw InputError("--out", "needs a file name");
                          destination = v;
                        });
  commandLine.addSwitch("--side-by-side",
                        "solve in both modes and write, left to right, the frame-by-frame and "
                        "the space-time renderings and their absolute difference",
                        &sideBySide);
  commandLine.addOption("--difference-scale", "X",
                        "with --side-by-side, the difference is multiplied by X before the "
                        "exposure (> 0; default " +
                            formatNumber(differenceScale) + ")",
                        [&differenceScale](const std::string& v) {
                          differenceScale = float(parsePositiveNumber("--difference-scale", v));
                        });
  commandLine.addSwitch("--smooth",
                        "interpolate the radiosity between elements instead of showing each "
                        "element's constant value",
                        &render.smooth);
  commandLine.addSwitch("--continuous-time",
                        "blend each time leaf into its neighbours at its ends, so that an "
                        "animation does not step where a point's time leaf changes (the "
                        "solution's own values, which errors are measured on, step there)",
                        &render.continuousTime);
  const std::string sideRange = "1 to " + std::to_string(kMaxImageSide);
  commandLine.addOption(
      "--width", "W",
      "image width in pixels (" + sideRange + "; default " + std::to_string(render.width) + ")",
      [&render](const std::string& v) {
        render.width = parseInteger("--width", v, 1, kMaxImageSide);
      });
  commandLine.addOption("--height", "H",
                        "image height in pixels; the camera's field of view spans it (" +
                            sideRange + "; default " + std::to_string(render.height) + ")",
                        [&render](const std::string& v) {
                          render.height = parseInteger("--height", v, 1, kMaxImageSide);
                        });
  commandLine.addOption("--exposure", "X",
                        "radiosity (W/m^2) is multiplied by X before clamping to [0, 1] (> 0; "
                        "default " +
                            formatNumber(exposure) + ")",
                        [&exposure](const std::string& v) {
                          exposure = float(parsePositiveNumber("--exposure", v));
                        });
  addSolverOptions(commandLine, &settings);
  if (!commandLine.parse(arguments)) return 0;
  if (sideBySide && mode)
    throw InputError("--mode", "not with --side-by-side, which renders both modes");
  if (!sideBySide && !mode)
    throw InputError("--mode", "missing (static or spacetime, or --side-by-side)");
  if (frames.empty()) throw InputError("--frame", "missing (the frame to render)");
  if (destination.empty()) throw InputError("--out", "missing (the PNG to write)");
  if (frames.size() > 1 && destination.find(kFramePlaceholder) == std::string::npos)
    throw InputError("--out", "needs " + kFramePlaceholder +
                                  " in the file name when --frame lists several frames");
  for (int frame : frames) checkReportDestination(framePath(destination, frame));

  const Scene scene = loadScene(scenePath, settings.maxMemoryBytes);
  for (int frame : frames) checkNotAnInput(framePath(destination, frame), scene.sourceFiles);
  if (!scene.camera) throw InputError(scenePath, "the scene has no camera to render from");
  try {
    PinholeCamera(*scene.camera, render.width, render.height);
  } catch (const std::invalid_argument& e) {
    throw InputError(scenePath + ":/camera", e.what());
  }
  const int frameCount = scene.animation.frames;
  for (int frame : frames)
    if (frame >= frameCount)
      throw InputError("--frame",
                       "frame " + std::to_string(frame) + " is outside the animation (" +
                           (frameCount == 1 ? std::string("frame 0 only")
                                            : "frames 0 to " + std::to_string(frameCount - 1)) +
                           ")");

  enforceMemoryCap(settings.maxMemoryBytes,
                   estimatedFrameBytes(render.width, render.height, sideBySide),
                   "the images of a frame of " + std::to_string(render.width) + " x " +
                       std::to_string(render.height) + " pixels (estimated)");
  const ThreadLimit threads(settings.threads);
  const SolveSetup setup(scene, settings);
  // Static frames are solved one at a time, each freed before the next; a space-time solve
  // serves every frame from its one hierarchy, rendered while the observer holds it.
  const auto renderFrames = [&](const HierarchicalSolver* spaceTime) {
    for (int frame : frames) {
      Image image;
      if (!spaceTime || sideBySide)
        image =
            renderRadiosity(solveOneFrame(setup, frame)->hierarchy(), *scene.camera, frame, render);
      if (spaceTime) {
        Image spaceTimeImage =
            renderRadiosity(spaceTime->hierarchy(), *scene.camera, frame, render);
        image = sideBySide ? composeSideBySide(image, spaceTimeImage, differenceScale)
                           : std::move(spaceTimeImage);
      }
      writePng(toneMap(image, exposure), framePath(destination, frame));
    }
  };
  if (sideBySide || mode == Mode::SpaceTime)
    solveSpaceTime(setup, {},
                   [&](const HierarchicalSolver& solver, FrameWindow) { renderFrames(&solver); });
  else
    renderFrames(nullptr);
  return 0;
}

}  // namespace strad

// strad render SCENE --mode static|spacetime|--side-by-side (--frame K[,A-B...] --out FILE.png
//   | --movie FILE.png|FILE.mp4 [--frame ...]) [--smooth] [--continuous-time] [--width W
//   --height H] [--exposure X] [--difference-scale X] [--solution FILE[,FILE] | settings]: the
//   solution at frame K (solved, or read from strad solve --save-solution's files) seen
// from the scene's camera, written as an 8-bit sRGB PNG, or the frames in order as one movie;
// with --side-by-side, both modes' renderings and their difference in one image (the paper's
// Fig. 4). Several frames share one solve, which matters for space-time: it solves the whole
// animation. The exposure is the same at every frame: one colour scale over a movie.

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "baseline/solve.h"
#include "cli/commands.h"
#include "cli/solver_options.h"
#include "solver/render/animated_png.h"
#include "solver/render/ffmpeg_video.h"
#include "solver/render/image.h"
#include "solver/render/pinhole_camera.h"
#include "solver/render/renderer.h"
#include "solver/report/report.h"
#include "solver/report/solution_file.h"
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

// --frame's list: frames and ranges A-B (both ends included), each frame once.
std::vector<int> parseFrames(const std::string& text) {
  const auto ranges =
      parseList("--frame", text, [](const std::string& flag, const std::string& item) {
        const size_t dash = item.find('-', 1);
        if (dash == std::string::npos) {
          const int k = parseInteger(flag, item, 0);
          return std::pair(k, k);
        }
        const int first = parseInteger(flag, item.substr(0, dash), 0);
        const int last = parseInteger(flag, item.substr(dash + 1), first);
        return std::pair(first, last);
      });
  std::vector<int> frames;
  std::set<int> seen;
  for (const auto& [first, last] : ranges)
    for (int k = first; k <= last; ++k) {
      if (!seen.insert(k).second)
        throw InputError("--frame",
                         std::to_string(k) + " is given twice: each frame is rendered once");
      frames.push_back(k);
    }
  return frames;
}

// How long a movie shows each frame, in milliseconds: the scene's duration / frames, or 1/25 s
// when it has no duration; 1 ms to 65.535 s (an animated PNG's 16-bit delay).
uint16_t frameMilliseconds(const Animation& animation) {
  const double ms = animation.duration > 0 ? 1000.0 * animation.duration / animation.frames : 40;
  return uint16_t(std::clamp(std::lround(ms), 1L, 65535L));
}

// Where rendered frames go: a PNG each, or one movie.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void add(int frame, const Image8& image) = 0;
  virtual void finish() {}
};

class PngFiles : public FrameSink {
 public:
  explicit PngFiles(std::string destination) : destination_(std::move(destination)) {}
  void add(int frame, const Image8& image) override {
    writePng(image, framePath(destination_, frame));
  }

 private:
  std::string destination_;
};

class AnimatedPngMovie : public FrameSink {
 public:
  AnimatedPngMovie(std::string destination, int width, int height, int frames, uint16_t ms)
      : destination_(std::move(destination)), movie_(width, height, frames, ms, 1000) {}
  void add(int, const Image8& image) override { movie_.addFrame(image); }
  void finish() override { writeFileAtomically(destination_, movie_.bytes()); }

 private:
  std::string destination_;
  AnimatedPng movie_;
};

class Mp4Movie : public FrameSink {
 public:
  Mp4Movie(std::string destination, int width, int height, uint16_t ms)
      : destination_(std::move(destination)), video_(width, height, 1000, ms) {}
  void add(int, const Image8& image) override { video_.addFrame(image); }
  void finish() override { video_.finish(destination_); }

 private:
  std::string destination_;
  FfmpegVideo video_;
};

// A frame as rendered from the hierarchies that answer it: one mode's (the other null), or with
// both, frame by frame | space-time | their difference.
Image frameImage(const Hierarchy* frameByFrame, const Hierarchy* spaceTime, const Camera& camera,
                 int frame, const RenderSettings& render, float differenceScale) {
  Image image;
  if (frameByFrame) image = renderRadiosity(*frameByFrame, camera, frame, render);
  if (!spaceTime) return image;
  Image spaceTimeImage = renderRadiosity(*spaceTime, camera, frame, render);
  return frameByFrame ? composeSideBySide(image, spaceTimeImage, differenceScale) : spaceTimeImage;
}

// --solution's files, opened for `placement`'s scene and put by mode; two of one mode are
// refused (the command checked how many there are).
std::array<std::unique_ptr<SolutionFile>, kModes.size()> openSolutions(
    const std::vector<std::string>& paths, const Placement& placement, uint64_t maxMemoryBytes) {
  std::array<std::unique_ptr<SolutionFile>, kModes.size()> byMode;
  for (const std::string& path : paths) {
    auto file = std::make_unique<SolutionFile>(path, placement, maxMemoryBytes);
    std::unique_ptr<SolutionFile>& slot = byMode[size_t(file->mode())];
    if (slot)
      throw InputError("--solution", slot->path() + " and " + path + " are both " +
                                         modeName(file->mode()) +
                                         " solutions: --side-by-side takes one of each mode");
    slot = std::move(file);
  }
  return byMode;
}

}  // namespace

int runRenderCommand(const Arguments& arguments) {
  std::string scenePath, destination, movie;
  std::optional<Mode> mode;
  std::vector<int> frames;
  std::vector<std::string> solutionPaths;
  float exposure = 1.0f, differenceScale = 4.0f;
  bool sideBySide = false;
  RenderSettings render;
  SolverSettings settings;
  CommandLine commandLine(
      "render SCENE --mode static|spacetime (--frame K[,K...] --out FILE.png | --movie FILE) "
      "[options]",
      "Solves SCENE in one mode and writes frame K as seen from the scene's camera: each pixel\n"
      "shows the radiosity of the surface its central ray meets (black for nothing or the back\n"
      "of a face), times the exposure, clamped to [0, 1] and sRGB-encoded. static solves frame\n"
      "K alone, as the frame-by-frame baseline does; spacetime solves the whole animation.\n"
      "--side-by-side solves both and writes static | spacetime | their difference in one\n"
      "image, as the paper's Fig. 4. Several frames share one space-time solve. --movie writes\n"
      "the frames in order as one movie, on one colour scale (the exposure), each shown for\n"
      "the scene's duration / frames. --solution renders saved solutions instead of solving.");
  commandLine.addPositional("SCENE", "the scene file (strad-scene/1 JSON), with a camera",
                            &scenePath);
  addModeOption(commandLine, &mode);
  commandLine.addOption("--frame", "K[,A-B...]",
                        "the frame to render, 0 to frames - 1, or a comma-separated list of "
                        "frames and ranges A-B (required with --out; with --movie, every frame "
                        "unless given)",
                        [&frames](const std::string& v) { frames = parseFrames(v); });
  commandLine.addOption("--out", "FILE",
                        "the PNG to write, whole or not at all (required); with several "
                        "frames, " +
                            kFramePlaceholder + " in FILE stands for the frame number",
                        [&destination](const std::string& v) {
                          if (v.empty() || v == "-") throw InputError("--out", "needs a file name");
                          destination = v;
                        });
  commandLine.addOption("--movie", "FILE",
                        "write the frames as one movie, whole or not at all, instead of --out: "
                        "FILE.png, an animated PNG (APNG) that browsers and Markdown viewers "
                        "play, or FILE.mp4, H.264 made by ffmpeg, which must be on PATH",
                        [&movie](const std::string& v) {
                          if (!v.ends_with(".png") && !v.ends_with(".mp4"))
                            throw InputError("--movie",
                                             "expected FILE.png (an animated PNG) or "
                                             "FILE.mp4, got \"" +
                                                 v + "\"");
                          movie = v;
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
  commandLine.addOption(
      "--solution", "FILE[,FILE]",
      "render the solution in FILE (strad solve --save-solution) instead of solving: its mode "
      "is the file's, its settings too; with --side-by-side, two files, one of each mode",
      [&solutionPaths](const std::string& v) {
        solutionPaths = parseList("--solution", v,
                                  [](const std::string&, const std::string& item) { return item; });
      });
  addSolverOptions(commandLine, &settings);
  if (!commandLine.parse(arguments)) return 0;
  if (sideBySide && mode)
    throw InputError("--mode", "not with --side-by-side, which renders both modes");
  if (!solutionPaths.empty()) {
    if (mode) throw InputError("--mode", "not with --solution: the file says its mode");
    if (solutionPaths.size() != (sideBySide ? 2u : 1u))
      throw InputError("--solution", sideBySide ? "needs two files with --side-by-side, one of "
                                                  "each mode"
                                                : "takes one file (two with --side-by-side)");
    for (const std::string& key : *settings.given)
      if (key != "threads")
        throw InputError("--solution", "solves nothing, but a solver setting (" + key +
                                           ") was given: the file's are its solve's");
  } else if (!sideBySide && !mode) {
    throw InputError("--mode", "missing (static or spacetime, or --side-by-side)");
  }
  if (!movie.empty() && !destination.empty())
    throw InputError("--out", "not with --movie, which writes the frames as one file");
  if (movie.empty()) {
    if (frames.empty()) throw InputError("--frame", "missing (the frame to render)");
    if (destination.empty()) throw InputError("--out", "missing (the PNG to write, or --movie)");
    if (frames.size() > 1 && destination.find(kFramePlaceholder) == std::string::npos)
      throw InputError("--out", "needs " + kFramePlaceholder +
                                    " in the file name when --frame lists several frames");
    for (int frame : frames) checkReportDestination(framePath(destination, frame));
  } else {
    checkReportDestination(movie);
    if (movie.ends_with(".mp4")) requireFfmpeg("--movie");
  }

  const Scene scene = loadScene(scenePath, settings.maxMemoryBytes);
  if (movie.empty()) {
    for (int frame : frames) checkNotAnInput(framePath(destination, frame), scene.sourceFiles);
  } else {
    checkNotAnInput(movie, scene.sourceFiles);
    if (frames.empty())
      for (int k = 0; k < scene.animation.frames; ++k) frames.push_back(k);
  }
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

  const int imageWidth = sideBySide ? sideBySideWidth(render.width) : render.width;
  const bool animatedPng = movie.ends_with(".png");
  enforceMemoryCap(
      settings.maxMemoryBytes,
      estimatedFrameBytes(render.width, render.height, sideBySide) +
          (animatedPng ? AnimatedPng::boundBytes(imageWidth, render.height, int(frames.size()))
                       : 0),
      (animatedPng ? "the animated PNG of " + std::to_string(frames.size()) +
                         " frames and the images of a frame of "
                   : std::string("the images of a frame of ")) +
          std::to_string(render.width) + " x " + std::to_string(render.height) +
          " pixels (estimated)");
  const uint16_t ms = frameMilliseconds(scene.animation);
  std::unique_ptr<FrameSink> sink;
  if (movie.empty())
    sink = std::make_unique<PngFiles>(destination);
  else if (animatedPng)
    sink = std::make_unique<AnimatedPngMovie>(movie, imageWidth, render.height, int(frames.size()),
                                              ms);
  else
    sink = std::make_unique<Mp4Movie>(movie, imageWidth, render.height, ms);
  const ThreadLimit threads(settings.threads);
  if (!solutionPaths.empty()) {
    const Placement placement(scene);
    const auto solutions = openSolutions(solutionPaths, placement, settings.maxMemoryBytes);
    const auto hierarchyAt = [&](Mode m, int frame) -> const Hierarchy* {
      SolutionFile* file = solutions[size_t(m)].get();
      return file ? &file->hierarchyAt(frame) : nullptr;
    };
    for (int frame : frames)
      sink->add(frame, toneMap(frameImage(hierarchyAt(Mode::FrameByFrame, frame),
                                          hierarchyAt(Mode::SpaceTime, frame), *scene.camera, frame,
                                          render, differenceScale),
                               exposure));
    sink->finish();
    return 0;
  }
  const SolveSetup setup(scene, settings);
  const bool solvesSpaceTime = sideBySide || mode == Mode::SpaceTime;
  // Windows are solved in order, and each renders its own frames.
  if (!movie.empty() && solvesSpaceTime && setup.settings(Mode::SpaceTime).windowFrames != 0 &&
      !std::is_sorted(frames.begin(), frames.end()))
    throw InputError("--frame",
                     "a movie of a space-time solve in windows shows its frames in "
                     "increasing order: give them so, or --window-frames 0");
  // Static frames are solved one at a time, each freed before the next; a space-time solve
  // serves the frames of each window from its hierarchy, rendered while the observer holds it.
  const auto renderFrames = [&](const HierarchicalSolver* spaceTime, FrameWindow window) {
    for (int frame : frames) {
      if (frame < window.begin || frame >= window.end) continue;
      std::unique_ptr<HierarchicalSolver> frameByFrame;
      if (!spaceTime || sideBySide) frameByFrame = solveOneFrame(setup, frame);
      sink->add(frame, toneMap(frameImage(frameByFrame ? &frameByFrame->hierarchy() : nullptr,
                                          spaceTime ? &spaceTime->hierarchy() : nullptr,
                                          *scene.camera, frame, render, differenceScale),
                               exposure));
    }
  };
  if (solvesSpaceTime)
    solveSpaceTime(setup, {}, [&](const HierarchicalSolver& solver, FrameWindow window) {
      renderFrames(&solver, window);
    });
  else
    renderFrames(nullptr, {0, setup.frames()});
  sink->finish();
  return 0;
}

}  // namespace strad

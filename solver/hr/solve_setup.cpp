#include "solver/hr/solve_setup.h"

#include <algorithm>

#include "solver/hr/frame_windows.h"
#include "solver/util/memory_cap.h"

namespace strad {

namespace {

// The frames of the smallest visibility structures a solve of `scene` builds: a space-time
// window's where its solve is in windows (frame by frame builds every frame's on first use).
int smallestWindowFrames(const Scene& scene, const SolverSettings& given) {
  const int frames = scene.animation.frames;
  const bool wasGiven = given.given && given.given->count("window_frames") != 0;
  const int window = resolvedWindowFrames(given.windowFrames, wasGiven, frames);
  return window > 0 ? std::min(window, frames) : frames;
}

// The scene, once it is known that its placement and the smallest visibility structures a solve
// builds fit the memory cap: with many frames and moving faces they could take more than the
// machine has.
const Scene* fittingMemoryCap(const Scene& scene, const SolverSettings& settings) {
  const int frames = smallestWindowFrames(scene, settings);
  enforceMemoryCap(settings.maxMemoryBytes,
                   Placement::estimatedBytes(scene) + Visibility::estimatedBytes(scene, frames),
                   "the placement and visibility structures of " + std::to_string(frames) +
                       " frames (estimated)");
  return &scene;
}

// The name, once checked: an unknown oracle is refused before anything is built.
std::string knownOracle(const std::string& name) {
  checkOracleName(name);
  return name;
}

static_assert(kModes[size_t(Mode::FrameByFrame)] == Mode::FrameByFrame &&
              kModes[size_t(Mode::SpaceTime)] == Mode::SpaceTime);

}  // namespace

WindowStructures::WindowStructures(const Placement& placement, FrameWindow window,
                                   const std::string& oracle, const SolverSettings& settings)
    : visibility_(placement, window),
      oracle_(makeOracle(oracle, visibility_, settings)),
      buildSeconds_(secondsSince(start_)) {}

// The oracle reads what both modes share (rays, quadrature, time samples) and the time basis,
// which only elements of more than one frame can tell apart: space-time's settings make it, and
// frame by frame's one-frame links are estimated the same under either basis, to the bit.
SolveSetup::SolveSetup(const Scene& scene, const SolverSettings& given)
    : scene_(fittingMemoryCap(scene, given)),
      placement_(scene),
      settings_{resolveSettings(given, Mode::FrameByFrame, placement_),
                resolveSettings(given, Mode::SpaceTime, placement_)},
      oracleName_(knownOracle(given.oracle)),
      placementSeconds_(secondsSince(start_)) {}

const WindowStructures& SolveSetup::wholeAnimation() const {
  std::call_once(wholeBuilt_, [this] { whole_ = structuresFor({0, frames()}); });
  return *whole_;
}

std::unique_ptr<WindowStructures> SolveSetup::structuresFor(FrameWindow window) const {
  const SolverSettings& settings = settings_[size_t(Mode::SpaceTime)];
  enforceMemoryCap(
      settings.maxMemoryBytes, Visibility::estimatedBytes(*scene_, window.count()),
      "the visibility structures of " + std::to_string(window.count()) + " frames (estimated)");
  return std::make_unique<WindowStructures>(placement_, window, oracleName_, settings);
}

}  // namespace strad

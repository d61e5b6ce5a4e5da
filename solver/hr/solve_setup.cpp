#include "solver/hr/solve_setup.h"

#include "solver/util/memory_cap.h"

namespace strad {

namespace {

// The scene, once it is known that its placement and visibility over every frame fit the
// memory cap: with many frames and moving faces they could take more than the machine has.
const Scene* fittingMemoryCap(const Scene& scene, const SolverSettings& settings) {
  enforceMemoryCap(settings.maxMemoryBytes,
                   Placement::estimatedBytes(scene) + Visibility::estimatedBytes(scene),
                   "the placement and visibility structures of " +
                       std::to_string(scene.animation.frames) + " frames (estimated)");
  return &scene;
}

static_assert(kModes[size_t(Mode::FrameByFrame)] == Mode::FrameByFrame &&
              kModes[size_t(Mode::SpaceTime)] == Mode::SpaceTime);

}  // namespace

// The oracle reads what both modes share (rays, quadrature, time samples) and the time basis,
// which only elements of more than one frame can tell apart: space-time's settings make it, and
// frame by frame's one-frame links are estimated the same under either basis, to the bit.
SolveSetup::SolveSetup(const Scene& scene, const SolverSettings& given)
    : scene_(fittingMemoryCap(scene, given)),
      placement_(scene),
      settings_{resolveSettings(given, Mode::FrameByFrame, placement_),
                resolveSettings(given, Mode::SpaceTime, placement_)},
      visibility_(placement_),
      oracle_(makeOracle(given.oracle, visibility_, settings(Mode::SpaceTime))),
      buildSeconds_(secondsSince(start_)) {}

}  // namespace strad

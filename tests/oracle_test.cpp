// The oracles against what each promises (docs/oracles.md): the motion-volume oracle misses no
// transient shadow, the receiver-aware one refines dim receivers, and every name in the
// registry makes its oracle.
#include "solver/hr/oracle.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "baseline/frame_by_frame.h"
#include "baseline/space_time.h"
#include "solver/analysis/evaluation_grid.h"
#include "solver/analysis/radiosity_lookup.h"
#include "solver/scene/scene_builder.h"
#include "solver/util/error.h"
#include "tests/support.h"

using namespace strad;

namespace {

// The receiver square's mean radiosity at each frame (the pair scenes' object 1).
std::vector<double> receiverPerFrame(const Solution& solution) {
  std::vector<double> perFrame;
  for (const Rgb& b : solution.objects[1].perFrame) perFrame.push_back(b.x);
  return perFrame;
}

}  // namespace

TEST_CASE(
    "the motion-volume oracle sees a one-frame shadow at that frame, as per-frame "
    "visibility does",
    "[oracle]") {
  // blocker-blink: the blocker is between the squares at frame 10 only. Frame by frame casts
  // rays at every frame: the brute force. The description gives F = 0.199825 unshadowed; at
  // frame 10, where the blocker is as at blocker-crossing's frames 10 to 14, 0.1260452 (that
  // scene's description, a quadrature converged to 1e-8; this one's Monte Carlo says about
  // 0.1266 +- 0.001).
  const Scene scene = test::analyticScene("blocker-blink");
  SolverSettings settings;
  settings.oracle = "volumes";
  const SolveSetup setup(scene, settings);
  const std::vector<double> perFrame = receiverPerFrame(solveFrameByFrame(setup));
  const std::vector<double> spaceTime = receiverPerFrame(solveSpaceTime(setup));
  for (int k = 0; k < scene.animation.frames; ++k) {
    INFO("frame " << k);
    CHECK(spaceTime[k] == Approx(perFrame[k]).epsilon(0.02));
    if (k == 10) {
      CHECK(perFrame[k] == Approx(0.1260452).epsilon(0.03));
      CHECK(spaceTime[k] == Approx(0.1260452).epsilon(0.03));
    } else {
      CHECK(spaceTime[k] == Approx(0.199825).epsilon(0.002));
    }
  }
}

TEST_CASE(
    "space-time approaches frame by frame where motion volumes split time: ACTOR over 5 frames",
    "[oracle]") {
  // The two actors cross the room in 5 frames, so motion volumes enter the shafts of most
  // links and `volumes` splits them down to one-frame elements: its space-time hierarchy is
  // then close to the frame-by-frame one, and so is its solution (the equivalence of
  // docs/formulation.md). A link that asked to split a lamp already split in space in time once
  // went down the lamp's children instead, leaving whole walls flat: 22 % with volumes, 6.7 %
  // with bf, over the faces that do not emit.
  Scene scene = loadScene(test::sceneFile("actor.json"));
  scene.animation.frames = 5;
  const EvaluationGrid grid(scene, 4);
  // One-frame links take no time machinery: frame by frame is the same with either oracle.
  // Both modes at one eps: the equivalence is at equal settings.
  SolverSettings settings;
  settings.eps = kFrameByFrameEps;
  std::vector<std::vector<Rgb>> perFrame;
  solveFrameByFrame(SolveSetup(scene, settings), {}, grid.sampler(&perFrame));
  for (const auto& [oracle, tolerance] : {std::pair{"volumes", 0.04}, std::pair{"bf", 0.05}}) {
    settings.oracle = oracle;
    std::vector<std::vector<Rgb>> spaceTime;
    solveSpaceTime(SolveSetup(scene, settings), {}, grid.sampler(&spaceTime));
    INFO("oracle " << oracle);
    CHECK(grid.relativeRms(perFrame, spaceTime, false).max < tolerance);
  }
}

TEST_CASE("the receiver-aware oracle refines a dim receiver that bf leaves coarse", "[oracle]") {
  // An emitter square (2 W/m^2) lights a parallel unit square 1 m away whose reflectance is
  // 0.02: its radiosity, about 0.008, is 1/250 of the brightest, so BF's threshold, relative
  // to the brightest, lets one link light it evenly. Its centre is brighter than its mean by
  // a fifth: 0.02 * 2 * F(centre), F(centre) = 4 (1 / 2 pi) (2 x / sqrt(1 + x^2))
  // atan(x / sqrt(1 + x^2)) at x = 1/2, the point form factor of four 0.5 m squares.
  SceneBuilder b("dim-receiver");
  const uint32_t emitter = b.material("emitter", 0, 2), dim = b.material("dim", 0.02);
  b.object("emitter").quad(emitter, {0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0});
  b.object("receiver").quad(dim, {0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1});
  const Scene scene = b.build();
  const double x = 0.5 / std::sqrt(1.25);
  const double centre = 0.02 * 2 * (4 / (2 * M_PI)) * 2 * x * std::atan(x);
  const auto centreError = [&](const std::string& oracle, uint64_t& elements) {
    SolverSettings settings;
    settings.oracle = oracle;
    settings.eps = 0.01;
    const SolveSetup setup(scene, settings);
    const auto solver = solveOneFrame(setup, 0);
    elements = solver->hierarchy().size();
    const Rgb b = RadiosityLookup(solver->hierarchy()).radiosity(1, Vec2(0.5), 0);
    return std::abs(b.x - centre) / centre;
  };
  uint64_t bfElements = 0, receiverElements = 0;
  const double bfError = centreError("bf", bfElements);
  const double receiverError = centreError("bf-receiver", receiverElements);
  CHECK(bfElements == 2);  // neither square split
  CHECK(bfError > 0.1);
  CHECK(receiverElements > 2);
  CHECK(receiverError < 0.05);
}

TEST_CASE("every registered oracle is made by its name, and an unknown name lists them",
          "[oracle]") {
  const Scene scene = test::analyticScene("parallel-squares");
  const Placement placement(scene);
  const Visibility visibility(placement);
  const SolverSettings settings = resolveSettings(SolverSettings{}, Mode::SpaceTime, placement);
  const std::vector<std::string> names = knownOracleNames();
  CHECK(names.size() == oracleRegistry().size());
  for (const std::string& name : names)
    CHECK(makeOracle(name, visibility, settings)->name() == name);
  try {
    makeOracle("nonsense", visibility, settings);
    FAIL("an unknown oracle was made");
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& name : names) CHECK(message.find(name) != std::string::npos);
  }
}

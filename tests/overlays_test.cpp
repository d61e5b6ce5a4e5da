// Overlays (hr/overlays.h): a time-split element split in space over its whole life. Their
// geometry is the partition's at the same domain, their light lands on the partition without
// loss, and only links that cannot vary in time go to them. Solves with overlays against the
// analytic answers and the energy balance are in space_time_test.cpp.
#include "solver/hr/overlays.h"

#include <catch2/catch.hpp>

#include "solver/hr/hierarchical_solver.h"
#include "solver/hr/solve_setup.h"
#include "solver/scene/scene_builder.h"
#include "tests/support.h"

using namespace strad;

namespace {

// One unit square over 8 frames, split in time at 4 and its first half again at 2.
struct SplitSquare {
  Scene scene;
  Placement placement;
  Hierarchy h;
  uint32_t early, late;  // the root's time children; early is split again

  SplitSquare() : scene(build()), placement(scene), h(placement, {0, 8}) {
    early = h.splitInTime(0);
    late = early + 1;
    h.splitInTime(early);
  }
  static Scene build() {
    SceneBuilder b("square", 8, 1.0);
    b.object("o").quad(b.material("m", 0.5), {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
    return b.build();
  }
};

}  // namespace

TEST_CASE("overlays are the quadrants of a time-split element over its life", "[overlays]") {
  SplitSquare s;
  Hierarchy& h = s.h;
  const uint32_t first = h.overlaysOf(0);
  CHECK(h.overlaysOf(0) == first);  // made once
  const ParamPolygon whole = ParamPolygon::wholeFace(4);
  for (uint32_t q = 0; q < 4; ++q) {
    const uint32_t o = first + q;
    CHECK(h[o].isOverlay());
    CHECK(h[o].parent == 0);
    CHECK(h.faceOf(o) == 0);
    CHECK(h.keyOf(o).level == 1);
    CHECK(h.keyOf(o).path == q);
    CHECK(h[o].frameBegin == 0);
    CHECK(h[o].frameEnd == 8);
    CHECK(h.areaOf(o) == Approx(0.25));
    for (int c = 0; c < 4; ++c) CHECK(h.domainOf(o).corners[c] == whole.spaceChild(q).corners[c]);
  }
  CHECK_THROWS(h.overlaysOf(s.late));  // a leaf: not split in time
  CHECK_THROWS(h.splitInTime(first));
}

TEST_CASE("an overlay's light lands on the partition whole, and it reads their mean",
          "[overlays]") {
  SplitSquare s;
  Hierarchy& h = s.h;
  const uint32_t first = h.overlaysOf(0);
  // The three time leaves ([0, 2), [2, 4), [4, 8)) are split in space once.
  CHECK(coverInPartition(h, first + 2) == 3);
  CHECK(coverInPartition(h, first + 1) == 0);
  OverlayCover cover;
  cover.rebuild(h);
  std::vector<glm::dvec3> gathered(h.size(), glm::dvec3(0.0));
  gathered[first + 2] = glm::dvec3(1.0, 2.0, 3.0);
  std::vector<glm::dvec3> noSlopes;
  cover.scatter(h, gathered, noSlopes);
  // Each covered element, at quadrant 2 of a time leaf, gets the overlay's light per unit area.
  const uint32_t leaves[3] = {h[s.early].firstChild, h[s.early].firstChild + 1, s.late};
  for (uint32_t leaf : leaves) {
    const uint32_t covered = h[leaf].firstChild + 2;
    CHECK(gathered[covered].y == 2.0);
    CHECK(gathered[h[leaf].firstChild].y == 0.0);
  }
  // Its radiosity is their mean over its life, frames weighted: (2 * 1 + 2 * 2 + 4 * 4) / 8.
  const float values[3] = {1.0f, 2.0f, 4.0f};
  for (int i = 0; i < 3; ++i) h[h[leaves[i]].firstChild + 2].radiosity = Rgb(values[i]);
  cover.pull(h);
  CHECK(h[first + 2].radiosity.x == Approx(22.0 / 8.0));
}

TEST_CASE("an overlay's time halves: the partition where no time split is above, else overlays",
          "[overlays]") {
  SplitSquare s;
  Hierarchy& h = s.h;
  const uint32_t first = h.overlaysOf(0);
  coverInPartition(h, first + 3);
  const std::array<uint32_t, 2> halves = timeHalvesOf(h, first + 3);
  CHECK(halves[1] == h[s.late].firstChild + 3);
  CHECK(h[halves[0]].isOverlay());
  CHECK(h[halves[0]].parent == s.early);
  CHECK(h.keyOf(halves[0]).path == 3);
  CHECK(h[halves[0]].frameEnd == 4);
}

TEST_CASE("forced to one-frame leaves, overlays give pushdown's solution", "[overlays]") {
  // Every link then starts on a one-frame leaf, which splits in space itself: no link is left
  // on a time-split element, and both policies make the same hierarchy.
  const Scene scene = test::analyticScene("blocker-crossing");
  std::vector<std::vector<Rgb>> solutions[2];
  Counts counts[2];
  for (int policy = 0; policy < 2; ++policy) {
    SolverSettings settings;
    settings.oracle = policy == 0 ? "bf" : "bf-overlay";
    const SolveSetup setup(scene, settings);
    HierarchicalSolver solver(setup.placement(), setup.oracle(), setup.settings(Mode::FrameByFrame),
                              {0, setup.frames()});
    solver.splitToOneFrameLeaves();
    solver.solve();
    for (int k = 0; k < setup.frames(); ++k) solutions[policy].push_back(solver.objectRadiosity(k));
    counts[policy] = solver.counts();
  }
  CHECK(counts[1].overlaySplits == 0);
  CHECK(counts[1].links == counts[0].links);
  for (size_t k = 0; k < solutions[0].size(); ++k)
    for (size_t o = 0; o < solutions[0][k].size(); ++o)
      CHECK(solutions[1][k][o] == solutions[0][k][o]);
}

TEST_CASE("bf: a form factor may vary in time only where a motion volume enters the shaft",
          "[overlays]") {
  // blocker-crossing: face 0 the emitter, 1 the receiver, the blocker crossing between them;
  // static-room: nothing moves.
  for (const char* name : {"blocker-crossing", "static-room"}) {
    const Scene scene = test::analyticScene(name);
    SolverSettings settings;
    settings.oracle = "bf-overlay";
    const SolveSetup setup(scene, settings);
    const Hierarchy h(setup.placement(), {0, setup.frames()});
    INFO(name);
    CHECK(setup.oracle().mayVaryInTime(h, 1, 0) == (std::string(name) == "blocker-crossing"));
  }
}

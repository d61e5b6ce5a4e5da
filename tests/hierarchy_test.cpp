#include "solver/hr/hierarchy.h"

#include <catch2/catch.hpp>

#include "baseline/frame_by_frame.h"
#include "baseline/space_time.h"
#include "solver/hr/link.h"
#include "solver/scene/scene_builder.h"
#include "tests/support.h"

using namespace strad;

TEST_CASE("space children tile their parent and keep its orientation", "[hierarchy]") {
  SceneBuilder b;
  const uint32_t m = b.material("m", 0.5);
  b.object("o")
      .quad(m, {0, 0, 0}, {2, 0, 0}, {2.5, 1, 0}, {0, 1.5, 0})  // not a parallelogram
      .triangle(m, {0, 0, 1}, {1, 0, 1}, {0, 2, 1});
  const Scene scene = b.build();
  const Placement placement(scene);
  Hierarchy h(placement, {0, 1});
  for (uint32_t face : {0u, 1u}) {
    const double parentArea = h.areaOf(face);
    const Vec3 parentNormal = h.polygonAt(face, 0).normal();
    const uint32_t first = h.splitInSpace(face);
    double sum = 0;
    for (uint32_t c = 0; c < 4; ++c) {
      sum += h.areaOf(first + c);
      CHECK(glm::dot(h.polygonAt(first + c, 0).normal(), parentNormal) == Approx(1.0));
      CHECK(h.faceOf(first + c) == face);
      CHECK(h.keyOf(first + c).level == 1);
      CHECK(h.keyOf(first + c).path == c);
    }
    CHECK(sum == Approx(parentArea).epsilon(1e-12));
  }
}

TEST_CASE("time children share geometry and split at the middle frame boundary", "[hierarchy]") {
  SceneBuilder b("t", 5, 1.0);
  const uint32_t m = b.material("m", 0.5);
  b.object("o").quad(m, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  const Scene scene = b.build();
  const Placement placement(scene);
  Hierarchy h(placement, {0, 5});
  const uint32_t first = h.splitInTime(0);
  CHECK(h[first].frameBegin == 0);
  CHECK(h[first].frameEnd == 3);
  CHECK(h[first + 1].frameBegin == 3);
  CHECK(h[first + 1].frameEnd == 5);
  CHECK(h.areaOf(first) == Approx(1.0));
  CHECK(h.keyOf(first + 1).level == 0);
  CHECK(h.keyOf(first + 1).frameBegin == 3);
}

TEST_CASE("elements and links stay compact", "[hierarchy]") {
  // Geometry is derived from the face and the path: an element holds links to its parent
  // and children, its life span, its split and its colour (what it gathers is the solver's);
  // a link two indices and two numbers.
  CHECK(sizeof(Element) == 28);
  CHECK(sizeof(Link) == 16);
}

TEST_CASE("hierarchy bytes by kind: what each mode, basis and clustering holds", "[hierarchy]") {
  const Scene scene = test::analyticScene("blocker-crossing");
  const auto solve = [&](Mode mode, TimeBasis basis, Clustering clustering) {
    SolverSettings settings;
    settings.eps = 0.01;
    settings.timeBasis = basis;
    settings.clustering = clustering;
    const SolveSetup setup(scene, settings);
    return mode == Mode::SpaceTime ? solveSpaceTime(setup) : solveFrameByFrame(setup);
  };
  for (Mode mode : {Mode::FrameByFrame, Mode::SpaceTime})
    for (TimeBasis basis : {TimeBasis::Constant, TimeBasis::Linear})
      for (Clustering clustering : {Clustering::Off, Clustering::Oriented}) {
        INFO(modeName(mode) << ", " << timeBasisName(basis) << ", " << clusteringName(clustering));
        const Solution s = solve(mode, basis, clustering);
        const HierarchyBytes& b = s.hierarchyByKind;
        CHECK(b.total() == s.hierarchyBytes);
        CHECK(b.elements > 0);
        CHECK(b.links > 0);
        CHECK(b.gatherSums > 0);
        // Slopes only where an element can span several frames, one per element and link.
        const bool slopes = mode == Mode::SpaceTime && basis == TimeBasis::Linear;
        CHECK(b.elementSlopes == (slopes ? b.elements / sizeof(Element) * sizeof(Rgb) : 0));
        CHECK(b.linkSlopes == (slopes ? b.links / sizeof(Link) * sizeof(float) : 0));
        CHECK((b.clusterTree > 0) == (clustering == Clustering::Oriented));
      }
}

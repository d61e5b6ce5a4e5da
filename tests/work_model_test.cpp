// The modelled work (solver/analysis/work_model.h): the gather count it weighs, its sum, and its
// determinism, which is what it is for.
#include "solver/analysis/work_model.h"

#include <catch2/catch.hpp>
#include <optional>

#include "baseline/frame_by_frame.h"
#include "solver/hr/hierarchical_solver.h"
#include "solver/scene/scene_builder.h"
#include "solver/util/parallel.h"
#include "tests/support.h"

using namespace strad;

namespace {

// A closed box of one material with a block inside.
Scene furnaceWithBlock() {
  SceneBuilder b;
  const uint32_t m = b.material("glow", 0.7, 1.0);
  b.object("box").box(m, {0, 0, 0}, {1, 2, 3}, true);
  b.object("block").box(m, {0.3, 0.3, 0.3}, {0.7, 0.9, 1.2}, false);
  return b.build();
}

// Frame 0 solved at the defaults, but for `minArea` when it is given.
Counts solvedCounts(const Scene& scene, int threads, std::optional<double> minArea = {}) {
  const ThreadLimit limit(threads);
  SolverSettings settings;
  if (minArea) settings.minArea = *minArea;
  const SolveSetup setup(scene, settings);
  const auto solver = solveOneFrame(setup, 0);
  REQUIRE(solver->converged());
  return solver->counts();
}

}  // namespace

TEST_CASE("every step gathers over every link once", "[work]") {
  // At the defaults the closed box of furnace-0.5 is exact with its initial links (one per
  // pair of faces), so none is made after the first step: the links gathered are the steps
  // times the links.
  const Counts exact = solvedCounts(test::analyticScene("furnace-0.5"), 1);
  CHECK(exact.links == 30);
  CHECK(exact.gatheredLinks == exact.iterations * exact.links);
  // With the block the links grow from pass to pass: fewer than the steps times the last.
  const Counts refined = solvedCounts(furnaceWithBlock(), 1, 0.05);
  CHECK(refined.gatheredLinks > refined.iterations);
  CHECK(refined.gatheredLinks < refined.iterations * refined.links);
}

TEST_CASE("modelled work is each count times its unit cost", "[work]") {
  Counts counts;
  counts.rays = 1000000;
  counts.formFactors = 20000;
  counts.gatheredLinks = 300000000;
  counts.links = 12345;  // weighs nothing: gathered_links holds gather's work
  const UnitCosts costs{1e-7, 2e-6, 1e-8};
  const ModelledWork work = modelledWork(counts, costs);
  CHECK(work.rays_s == Approx(0.1));
  CHECK(work.formFactors_s == Approx(0.04));
  CHECK(work.gather_s == Approx(3.0));
  CHECK(work.total_s() == Approx(3.14));
}

TEST_CASE("the same input gives the same modelled work, whatever the thread count", "[work]") {
  const Scene scene = furnaceWithBlock();
  const Counts one = solvedCounts(scene, 1, 0.05), two = solvedCounts(scene, 2, 0.05);
  CHECK(one.rays == two.rays);
  CHECK(one.formFactors == two.formFactors);
  CHECK(one.gatheredLinks == two.gatheredLinks);
  for (Mode mode : kModes) {
    CHECK(modelledWork(one, mode).total_s() == modelledWork(two, mode).total_s());
    CHECK(modelledWork(one, mode).total_s() > 0);
  }
}

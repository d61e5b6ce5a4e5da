// The static solver against ground truth beyond the analytic scenes (analytic_test.cpp): a
// furnace with an occluder, energy balance, determinism.
#include "solver/hr/hierarchical_solver.h"

#include <catch2/catch.hpp>

#include "baseline/frame_by_frame.h"
#include "solver/scene/scene_builder.h"
#include "solver/util/parallel.h"

using namespace strad;

namespace {

// One frame solved with the defaults unless said otherwise.
std::vector<Rgb> solveFrame(const Scene& scene, const SolverSettings& settings = {}) {
  const SolveSetup setup(scene, settings);
  const auto solver = solveOneFrame(setup, 0);
  REQUIRE(solver->converged());
  return solver->objectRadiosity(0);
}

// A closed box glowing and reflecting uniformly, with a block inside or not.
Scene furnace(double rho, bool block) {
  SceneBuilder b;
  const uint32_t m = b.material("glow", rho, 1.0);
  b.object("box").box(m, {0, 0, 0}, {1, 2, 3}, true);
  if (block) b.object("block").box(m, {0.3, 0.3, 0.3}, {0.7, 0.9, 1.2}, false);
  return b.build();
}

}  // namespace

TEST_CASE("furnace with an occluding block: B = E / (1 - rho) everywhere", "[solver]") {
  SolverSettings settings;
  settings.minArea = 0.01;
  for (const Rgb& b : solveFrame(furnace(0.5, true), settings)) {
    CHECK(b.x == Approx(2.0).epsilon(0.01));
    CHECK(b.z == Approx(b.x));
  }
}

TEST_CASE("energy balance in a closed room", "[solver]") {
  // Everything that leaves a surface lands on one, so the irradiance summed over the room,
  // sum A (B - E) / rho, equals the power leaving, sum A B.
  SceneBuilder b;
  const uint32_t wall = b.material("wall", 0.7), floor = b.material("floor", 0.3),
                 lamp = b.material("lamp", 0.2, 10.0);
  b.object("room").box(wall, {0, 0, 0}, {4, 3, 5}, true);
  // Closed solids only, so that every shadow ray ends on the front of some face.
  b.object("lamp").box(lamp, {1.5, 2.5, 2}, {2.5, 2.6, 3}, false);
  b.object("table").box(floor, {1.2, 0.02, 3.5}, {2.8, 0.8, 4.5}, false);
  const Scene scene = b.build();
  const auto radiosity = solveFrame(scene);
  const Placement placement(scene);
  double received = 0, leaving = 0, areaOverRho = 0;
  for (uint32_t f = 0; f < scene.faces.size(); ++f) {
    const uint32_t o = scene.faces[f].object;
    const double area = placement.facePolygon(f, 0).area();
    const Material& m = scene.materialOf(f);
    // Per-object means suffice: reflectance and emission are uniform on each object.
    received += area * (radiosity[o].x - m.emission.x) / m.reflectance.x;
    leaving += area * radiosity[o].x;
    areaOverRho += area / m.reflectance.x;
  }
  // What the solve can leave unbalanced. The solve's books balance as well as its form factors'
  // row sums: were they exact, reciprocity would turn the light arriving from each sender s,
  // sum_r A_r F_rs B_s, into A_s B_s sum_r F_sr = A_s B_s, so that (received - leaving) /
  // leaving is the power-weighted mean of the errors of the row sums, sum_l F_l - 1, that the
  // estimated form factors leave. The refinement stops a receiver's links once what they bring
  // together strays by no more than the threshold, eps x brightest x (1 - rho_max)
  // (docs/formulation.md, section 4); that stray counts 2 c rho_r |1 - sum_l F_l|, c the light
  // arriving (the senders' mean radiosity weighted by form factor), so the power the row sum
  // misplaces, A_r c |1 - sum_l F_l|, is at most A_r eps brightest (1 - rho_max) / (2 rho_r).
  // A receiver whose links are judged alone stops once each is under the threshold, its row
  // sum as good as their estimates, whose spreads bound the error of their means several times
  // over. Summed over the room at the defaults (eps 0.001, the lamp's emission as brightest, a
  // little under its radiosity): 0.26 W, 0.36 % of the 70 W leaving, a 0.85 % error in the
  // walls' light where 2 % allowed 4.7 %. The solve leaves 0.03 %: each receiver's error is
  // bounded alone and they differ in sign. The bound holds at the defaults, not at every eps:
  // below eps 5e-4 the imbalance stops falling, at 0.06 % to 0.07 % whatever the min area, rays,
  // quadrature order or tolerance (eps 2e-4), where the bound would be 0.07 %.
  double brightest = 0, rhoMax = 0;
  for (const Material& m : scene.materials) {
    brightest = std::max(brightest, double(m.emission.x));
    rhoMax = std::max(rhoMax, double(m.reflectance.x));
  }
  const double bound = kFrameByFrameEps * brightest * (1 - rhoMax) * areaOverRho / 2;
  INFO("received " << received << " W, leaving " << leaving << " W, bound " << bound << " W");
  CHECK(std::abs(received - leaving) <= bound);
}

TEST_CASE("a scene scaled by 0.1, 1 and 10 refines alike at the defaults", "[solver]") {
  // The default smallest element is a fraction of the scene's area, eps is relative and every
  // geometric tolerance is relative to the sizes involved: the same room at any scale makes
  // the same elements and the same radiosity (form factors do not depend on scale).
  const auto room = [](double scale) {
    SceneBuilder b;
    const uint32_t wall = b.material("wall", 0.7), crate = b.material("crate", 0.4),
                   lamp = b.material("lamp", 0.0, 10.0);
    b.object("room").box(wall, Vec3(0.0), scale * Vec3(4, 3, 5), true);
    b.object("lamp").box(lamp, scale * Vec3(1.5, 2.5, 2), scale * Vec3(2.5, 2.6, 3), false);
    b.object("crate").box(crate, scale * Vec3(1.2, 0.02, 3.5), scale * Vec3(2.8, 0.8, 4.5), false);
    return b.build();
  };
  const Scene unit = room(1.0);
  const SolveSetup setup(unit, SolverSettings{});
  const auto reference = solveOneFrame(setup, 0);
  for (double scale : {0.1, 10.0}) {
    INFO("scale " << scale);
    const Scene scaled = room(scale);
    const SolveSetup scaledSetup(scaled, SolverSettings{});
    const auto solver = solveOneFrame(scaledSetup, 0);
    CHECK(double(solver->counts().elements) ==
          Approx(double(reference->counts().elements)).epsilon(0.03));
    const std::vector<Rgb> b = solver->objectRadiosity(0), expected = reference->objectRadiosity(0);
    for (size_t o = 0; o < b.size(); ++o) CHECK(b[o].x == Approx(expected[o].x).epsilon(0.005));
  }
}

TEST_CASE("the same input gives the same numbers, whatever the thread count", "[solver]") {
  const Scene scene = furnace(0.7, true);
  SolverSettings settings;
  settings.minArea = 0.05;  // determinism does not need fine elements
  std::vector<Rgb> one, two;
  {
    const ThreadLimit limit(1);
    one = solveFrame(scene, settings);
  }
  {
    const ThreadLimit limit(2);
    two = solveFrame(scene, settings);
  }
  REQUIRE(one.size() == two.size());
  for (size_t i = 0; i < one.size(); ++i) CHECK(one[i] == two[i]);
  CHECK(solveFrame(scene, settings) == two);
}

TEST_CASE("a solve times its direct light inside its total, all of it when it stops there",
          "[solver]") {
  SolverSettings settings;
  settings.minArea = 0.01;
  const Scene scene = furnace(0.5, true);
  const SolveSetup setup(scene, settings);
  const auto full = solveOneFrame(setup, 0);
  REQUIRE(full->counts().iterations > 2);
  CHECK(full->timing().direct_s > 0);
  CHECK(full->timing().direct_s <= full->timing().total_s);
  // Stopped before a refinement pass: the whole solve is its direct light's.
  settings.maxIterations = 1;
  const SolveSetup once(scene, settings);
  const auto first = solveOneFrame(once, 0);
  CHECK(first->timing().direct_s == first->timing().total_s);
}

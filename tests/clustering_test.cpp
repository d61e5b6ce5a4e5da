// Clusters (docs/formulation.md, section 9) against ground truth: the tree over the faces, one
// initial link however many faces, a cluster link's form factor against the sum of its faces',
// the furnaces (static, and with a moving block in space-time), the analytic parallel squares
// cut into triangles, and the unclustered solution.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "baseline/frame_by_frame.h"
#include "baseline/space_time.h"
#include "solver/hr/initial_links.h"
#include "solver/hr/solve_state.h"
#include "solver/report/sweep_report.h"
#include "solver/scene/scene_builder.h"
#include "tests/cli_checks.h"
#include "tests/closed_forms.h"
#include "tests/solution_checks.h"
#include "tests/support.h"

using namespace strad;

namespace {

SolverSettings clustered(SolverSettings settings = {}) {
  settings.clustering = Clustering::Oriented;
  return settings;
}

// A closed box glowing and reflecting uniformly, each side cut into n x n quads, with a block
// inside or not.
Scene furnace(double rho, int n, bool block) {
  SceneBuilder b;
  const uint32_t m = b.material("glow", rho, 1.0);
  b.object("box").box(m, {0, 0, 0}, {1, 2, 3}, true, n);
  if (block) b.object("block").box(m, {0.3, 0.3, 0.3}, {0.7, 0.9, 1.2}, false, n);
  return b.build();
}

// Two parallel unit squares a distance 1 apart facing each other, each cut into 2 m^2
// triangles: the lower one emits 1 and reflects nothing, the upper one reflects 0.5.
Scene triangulatedSquares(int m) {
  SceneBuilder b;
  const uint32_t lamp = b.material("lamp", 0.0, 1.0), white = b.material("white", 0.5);
  for (int side = 0; side < 2; ++side) {
    b.object(side == 0 ? "lamp" : "receiver");
    const double z = side;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        const Vec3 a(double(i) / m, double(j) / m, z), bx(double(i + 1) / m, double(j) / m, z),
            c(double(i + 1) / m, double(j + 1) / m, z), d(double(i) / m, double(j + 1) / m, z);
        // Counter-clockwise seen from the other square.
        if (side == 0) {
          b.triangle(lamp, a, bx, c).triangle(lamp, a, c, d);
        } else {
          b.triangle(white, a, c, bx).triangle(white, a, d, c);
        }
      }
  }
  return b.build();
}

std::vector<uint32_t> facesBelow(const Hierarchy& h, uint32_t e) {
  if (!h.isCluster(e)) return {e};
  std::vector<uint32_t> faces;
  for (uint32_t child : h.clusters().node(e).children) {
    const std::vector<uint32_t> below = facesBelow(h, child);
    faces.insert(faces.end(), below.begin(), below.end());
  }
  return faces;
}

}  // namespace

TEST_CASE("clusters: a tree over n faces has n - 1 clusters, each face once below its top",
          "[clusters]") {
  const Scene scene = furnace(0.5, 4, true);
  const Placement placement(scene);
  const Hierarchy h(placement, {0, 1}, TimeBasis::Constant, Clustering::Oriented);
  const uint32_t n = uint32_t(scene.faces.size());
  REQUIRE(h.clusters().size() == n - 1);
  REQUIRE(h.size() == 2 * n - 1);
  std::vector<uint32_t> faces = facesBelow(h, h.clusters().top());
  std::sort(faces.begin(), faces.end());
  REQUIRE(faces.size() == n);
  for (uint32_t f = 0; f < n; ++f) CHECK(faces[f] == f);
  // Each cluster's area is its faces', and its box holds them.
  for (uint32_t c = n; c < h.size(); ++c) {
    double area = 0;
    for (uint32_t f : facesBelow(h, c)) {
      area += h.areaOf(f);
      const Polygon p = placement.facePolygon(f, 0);
      for (int i = 0; i < p.count; ++i)
        for (int a = 0; a < 3; ++a) {
          CHECK(p.vertices[i][a] >= h.clusters().node(c).box.lo[a]);
          CHECK(p.vertices[i][a] <= h.clusters().node(c).box.hi[a]);
        }
    }
    CHECK(h.areaOf(c) == Approx(area).epsilon(1e-12));
  }
  CHECK(h.keyOf(n).face == Hierarchy::kClusterKeyFace);
  CHECK_THROWS_AS(h.faceOf(n), std::logic_error);
}

TEST_CASE("clusters: faces moving in a window stay outside the tree, and a frame holds them all",
          "[clusters]") {
  const Scene scene = test::analyticScene("furnace-moving-block");
  const Placement placement(scene);
  const Hierarchy window(placement, {0, placement.frames()}, TimeBasis::Constant,
                         Clustering::Oriented);
  uint32_t moving = 0;
  for (uint32_t f = 0; f < scene.faces.size(); ++f) moving += placement.faceMotionGroup(f) != 0;
  REQUIRE(moving > 0);
  CHECK(window.clusters().movingFaces().size() == moving);
  CHECK(window.clusters().size() == scene.faces.size() - moving - 1);
  const Hierarchy frame(placement, {3, 4}, TimeBasis::Constant, Clustering::Oriented);
  CHECK(frame.clusters().movingFaces().empty());
  CHECK(frame.clusters().size() == scene.faces.size() - 1);
}

TEST_CASE("clusters: 100,000 faces start with one link", "[clusters]") {
  // Without clusters every pair that faces each other would: about 10^10.
  SceneBuilder b;
  b.object("room").box(b.material("white", 0.5, 1.0), {0, 0, 0}, {4, 3, 5}, true, 130);
  const Scene scene = b.build();
  REQUIRE(scene.faces.size() > 100000);
  const SolveSetup setup(scene, clustered());
  const SolveState state(setup.placement(), setup.oracle(), setup.settings(Mode::FrameByFrame),
                         {0, 1});
  const auto pairs = initialLinkPairs(state);
  REQUIRE(pairs.size() == 1);
  CHECK(pairs[0].first == state.hierarchy.clusters().top());
  CHECK(pairs[0].second == pairs[0].first);
}

TEST_CASE("clusters: a cluster link carries what its faces' links carry, both ways", "[clusters]") {
  // Two plates of 16 quads each, 2 m apart and facing each other: the tree's top splits them,
  // and the link between the two clusters, sampled at 256 points, carries the light the links
  // between their faces carry, each integrated by the oracle. Reciprocity follows:
  // A_C F_CD = A_D F_DC.
  SceneBuilder b;
  const uint32_t m = b.material("white", 0.5, 1.0);
  b.object("near");
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) b.square(m, {0.25 * i, 0.25 * j, 0}, 2, 0.25);
  b.object("far");
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec3 c(0.3 + 0.3 * i, 0.1 + 0.3 * j, 2);
      b.quad(m, c + Vec3(-0.15, -0.15, 0), c + Vec3(-0.15, 0.15, 0), c + Vec3(0.15, 0.15, 0),
             c + Vec3(0.15, -0.15, 0));
    }
  const Scene scene = b.build();
  SolverSettings settings = clustered();
  settings.raysPerLink = 256;
  const SolveSetup setup(scene, settings);
  const SolveState state(setup.placement(), setup.oracle(), setup.settings(Mode::FrameByFrame),
                         {0, 1});
  const Hierarchy& h = state.hierarchy;
  const auto [c, d] = h.clusters().node(h.clusters().top()).children;
  REQUIRE(facesBelow(h, c).size() == 16);
  REQUIRE(facesBelow(h, d).size() == 16);
  OracleWork work;
  const auto transfer = [&](uint32_t r, uint32_t s) {
    return h.areaOf(r) * setup.oracle().estimate(h, r, s, work).formFactor;
  };
  double faces = 0;
  for (uint32_t f : facesBelow(h, c))
    for (uint32_t g : facesBelow(h, d)) faces += transfer(f, g);
  REQUIRE(faces > 0);
  CHECK(transfer(c, d) == Approx(faces).epsilon(0.03));
  CHECK(transfer(d, c) == Approx(faces).epsilon(0.03));
  // The error bounds the transfer: at most formFactor + error.
  const LinkEstimate e = setup.oracle().estimate(h, c, d, work);
  CHECK(faces / h.areaOf(c) <= e.formFactor + e.spaceError);
}

TEST_CASE("clusters: furnaces give E / (1 - rho) everywhere", "[clusters]") {
  // Empty boxes at the defaults; with the block at min area 0.01, as the unclustered furnace
  // test (the shadow rays' noise refines it as it does unclustered: docs/known-limits.md).
  for (const auto& [rho, block] :
       {std::pair{0.5, false}, std::pair{0.9, false}, std::pair{0.5, true}}) {
    SolverSettings settings = clustered();
    if (block) settings.minArea = 0.01;
    const Scene scene = furnace(rho, 4, block);
    const SolveSetup setup(scene, settings);
    const auto solver = solveOneFrame(setup, 0);
    REQUIRE(solver->converged());
    for (const Rgb& b : solver->objectRadiosity(0)) {
      INFO("rho " << rho << (block ? " with the block" : ""));
      CHECK(b.x == Approx(1 / (1 - rho)).epsilon(0.01));
    }
  }
}

TEST_CASE("clusters: the moving-block furnace gives E / (1 - rho) at every frame in space-time",
          "[clusters]") {
  const Scene scene = test::analyticScene("furnace-moving-block");
  SolverSettings settings = clustered();
  settings.minArea = 0.04;  // as the unclustered furnace tests: time, not space, here
  const Solution st = solveSpaceTime(SolveSetup(scene, settings));
  test::checkEveryFrame(st, scene, 2.0, 0.02, "clustered");
}

TEST_CASE("clusters: parallel squares of 1,152 triangles each give the analytic form factor",
          "[clusters]") {
  // At the defaults: B = rho F E on the receiver, F the closed form of unit squares 1 apart.
  const Scene scene = triangulatedSquares(24);
  const SolveSetup setup(scene, clustered());
  const auto solver = solveOneFrame(setup, 0);
  REQUIRE(solver->converged());
  const double f = test::parallelRectangles(0, 1, 0, 1, 0, 1, 0, 1, 1);
  CHECK(solver->objectRadiosity(0)[1].x == Approx(0.5 * f).epsilon(0.01));
  CHECK(solver->counts().links < 200000);  // against 1.3M face pairs unclustered
}

TEST_CASE("clusters: the Cornell box is the unclustered one's at the defaults", "[clusters]") {
  const Scene scene = loadScene(test::sceneFile("cornell.json"));
  // Both within the eps of the defaults: errors are judged against the brightest reflector.
  const auto off = solveOneFrame(SolveSetup(scene, {}), 0)->objectRadiosity(0);
  const auto on = solveOneFrame(SolveSetup(scene, clustered()), 0)->objectRadiosity(0);
  REQUIRE(on.size() == off.size());
  double brightest = 0;
  for (size_t o = 0; o < on.size(); ++o)
    if (!scene.materialOf(scene.objects[o].firstFace).emits())
      brightest = std::max(brightest, double(off[o].y));
  for (size_t o = 0; o < on.size(); ++o) {
    INFO(scene.objects[o].name);
    CHECK(std::abs(on[o].y - off[o].y) <= 0.01 * brightest);
  }
}

TEST_CASE(
    "clusters: --clustering is recorded, an unknown name lists the known ones, and sweeps "
    "name the variant",
    "[clusters][cli]") {
  test::TempDir dir;
  const std::string scene = "'" + test::sceneFile("analytic/parallel-squares.json") + "'";
  test::requireSuccess("solve " + scene + " --mode static --clustering oriented --report '" +
                           (dir / "r.json").string() + "'",
                       dir);
  const auto report = nlohmann::json::parse(test::readFile(dir / "r.json"));
  CHECK(report["settings"]["clustering"] == "oriented");
  CHECK(report["counts"]["clusters"].get<int>() > 0);
  const test::Run bad = test::requireBadInput(
      "solve " + scene + " --mode static --clustering isotropic", "--clustering", dir);
  CHECK(bad.err.find("known: off, oriented") != std::string::npos);
  SolverSettings settings = clustered();
  // A run's settings as its report holds them, the time basis resolved.
  settings.timeBasis = TimeBasis::Constant;
  CHECK(refinementVariant(settings) == "bf+clusters");
  settings.timeBasis = TimeBasis::Linear;
  CHECK(refinementVariant(settings) == "bf+linear+clusters");
}

TEST_CASE("clusters: faces facing away from a light receive nothing from it", "[clusters]") {
  // A lamp facing down over a group of 16 squares that also face down: no face of the group is
  // in front of the lamp, so no link at the group's cluster carries light (C6), and the group
  // stays black, as every face's own link would leave it.
  SceneBuilder b;
  const uint32_t lamp = b.material("lamp", 0.0, 1.0), white = b.material("white", 0.8);
  b.object("lamp").quad(lamp, {0, 2, 0}, {1, 2, 0}, {1, 2, 1}, {0, 2, 1});  // faces -y
  b.object("away");
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = 0.25 * i, z = 0.25 * j;
      b.quad(white, {x, 0, z}, {x + 0.25, 0, z}, {x + 0.25, 0, z + 0.25}, {x, 0, z + 0.25});
    }
  const Scene scene = b.build();
  const Placement placement(scene);
  REQUIRE(placement.facePolygon(0, 0).normal().y < 0);
  REQUIRE(placement.facePolygon(1, 0).normal().y < 0);
  const SolveSetup setup(scene, clustered());
  const auto solver = solveOneFrame(setup, 0);
  REQUIRE(solver->converged());
  CHECK(solver->objectRadiosity(0)[1].x == 0.0f);
}

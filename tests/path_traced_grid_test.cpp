// Path tracing on the evaluation grid against closed forms, at its default paths: the exact
// point radiosity under parallel squares (direct light alone) and the furnace's B = E / (1 -
// rho) (light of every order), each point within a few of its own standard errors; the same
// numbers whatever the thread count, and at every frame where nothing moves.
#include "solver/analysis/path_traced_grid.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "solver/util/parallel.h"
#include "tests/closed_forms.h"
#include "tests/support.h"

using namespace strad;

namespace {

// Some point of a grid falls this many of its standard errors from the truth once in about
// 10^6 draws: with the seeded streams, a failure is a bias, not bad luck.
constexpr double kSigmas = 5;

PathTracedFrame traceFrame(const Scene& scene, int frame, int threads = 0, double spacing = 0.25) {
  const ThreadLimit limit(threads);
  const Placement placement(scene);
  const Visibility visibility(placement);
  const EvaluationGrid grid = EvaluationGrid::withSpacing(scene, spacing);
  return GridPathTracer(visibility, grid).trace(frame, PathTracingSettings{});
}

}  // namespace

TEST_CASE("path tracing matches the point form factor under parallel squares", "[path_tracing]") {
  const Scene scene = test::analyticScene("parallel-squares");
  const EvaluationGrid grid = EvaluationGrid::withSpacing(scene, 0.25);
  const PathTracedFrame traced = traceFrame(scene, 0);
  int receivers = 0;
  for (size_t i = 0; i < grid.points().size(); ++i) {
    const GridPoint& p = grid.points()[i];
    if (p.emits) {
      CHECK(traced.radiosity[i].x == 2.0f);  // black: its emission alone
      continue;
    }
    // The receiver quad maps (u, v) to x = 1 - v, z = u, 1 m above the emitter [0, 1]^2.
    const double x = 1 - p.uv.y, z = p.uv.x;
    double f = 0;
    for (double a : {x, 1 - x})
      for (double b : {z, 1 - z}) f += test::elementToCornerRectangle(a, b, 1);
    const double exact = 0.5 * 2 * f, sigma = traced.standardError[i].x;
    INFO("point " << i << ": " << traced.radiosity[i].x << " against " << exact << ", sigma "
                  << sigma);
    CHECK(sigma < 0.01 * exact);
    CHECK(std::abs(traced.radiosity[i].x - exact) < kSigmas * sigma);
    ++receivers;
  }
  CHECK(receivers == 16);
}

TEST_CASE("path tracing gives the furnace's E / (1 - rho) at every point", "[path_tracing]") {
  for (const char* name : {"furnace-0.5", "furnace-0.9"}) {
    const Scene scene = test::analyticScene(name);
    const double rho = scene.materials[0].reflectance.x;
    const double exact = scene.materials[0].emission.x / (1 - rho);
    const PathTracedFrame traced = traceFrame(scene, 0);
    REQUIRE(traced.radiosity.size() == 96);
    double sum = 0, variance = 0;
    for (size_t i = 0; i < traced.radiosity.size(); ++i) {
      const double b = traced.radiosity[i].x, sigma = traced.standardError[i].x;
      INFO(name << " point " << i << ": " << b << " against " << exact << ", sigma " << sigma);
      CHECK(sigma > 0);
      CHECK(std::abs(b - exact) < kSigmas * sigma);
      sum += b;
      variance += sigma * sigma;
    }
    const double n = double(traced.radiosity.size());
    // The mean over the points, whose error is independent from point to point.
    CHECK(std::abs(sum / n - exact) < kSigmas * std::sqrt(variance) / n);
  }
}

TEST_CASE("path tracing gives the same numbers on 1 and 2 threads, and at still frames",
          "[path_tracing]") {
  const Scene scene = test::analyticScene("blocker-crossing");
  REQUIRE(scene.animation.frames > 20);
  const PathTracedFrame one = traceFrame(scene, 3, 1), two = traceFrame(scene, 3, 2);
  CHECK(one.radiosity == two.radiosity);
  CHECK(one.standardError == two.standardError);
  // The blocker holds still, far to the side, over frames 0 to 9: every point's paths repeat,
  // so the estimates do.
  CHECK(traceFrame(scene, 0).radiosity == one.radiosity);
}

TEST_CASE("path tracing gives the occluded form factor while the blocker crosses",
          "[path_tracing]") {
  const Scene scene = test::analyticScene("blocker-crossing");
  // Points 5 cm apart: their mean over the receiver is the integral to within some 0.1 %.
  const EvaluationGrid grid = EvaluationGrid::withSpacing(scene, 0.05);
  for (const auto& [frame, exact] : {std::pair{12, 0.1260452}, std::pair{20, 0.199825}}) {
    const PathTracedFrame traced = traceFrame(scene, frame, 0, 0.05);
    double sum = 0, variance = 0;
    int receivers = 0;
    for (size_t i = 0; i < grid.points().size(); ++i) {
      if (grid.points()[i].face != 1) continue;  // the receiver square
      sum += traced.radiosity[i].x;
      variance += traced.standardError[i].x * traced.standardError[i].x;
      ++receivers;
    }
    REQUIRE(receivers == 400);
    const double mean = sum / receivers, sigma = std::sqrt(variance) / receivers;
    INFO("frame " << frame << ": " << mean << " against " << exact << ", sigma " << sigma);
    CHECK(sigma < 0.001 * exact);
    CHECK(std::abs(mean - exact) < 0.002 * exact + kSigmas * sigma);
  }
}

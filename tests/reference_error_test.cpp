// The error against a reference on hand-made grid values with known answers (SPEC section 5):
// relative RMS over the non-emitting faces, its quantiles over frames, and flicker.
#include "solver/analysis/reference_error.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support.h"

using namespace strad;

namespace {

// Parallel squares on a 2 x 2 grid: 4 points on the emitter (face 0), 4 on the receiver.
struct HandMade {
  Scene scene = test::analyticScene("parallel-squares");
  EvaluationGrid grid{scene, 2};

  // A reference whose receiver varies over its points and over `frames` frames; the emitter
  // holds its emission.
  GridFrames reference(int frames) const {
    GridFrames r;
    for (int k = 0; k < frames; ++k) {
      std::vector<Rgb> values;
      for (size_t i = 0; i < grid.points().size(); ++i)
        values.push_back(grid.points()[i].emits
                             ? Rgb(2.0f)
                             : Rgb(0.1f + 0.02f * float(i), 0.2f, 0.05f + 0.01f * float(k)));
      r.frames.push_back(3 * k);
      r.radiosity.push_back(values);
      r.smooth.push_back(values);
    }
    return r;
  }

  // `r` with each receiver value mapped by f(value, frame index); emitters unchanged, or
  // changed to `emitter` to show that they do not count.
  GridFrames mapped(const GridFrames& r, auto f, Rgb emitter = Rgb(2.0f)) const {
    GridFrames out = r;
    for (size_t k = 0; k < r.frames.size(); ++k)
      for (size_t i = 0; i < grid.points().size(); ++i) {
        Rgb& b = out.radiosity[k][i];
        b = grid.points()[i].emits ? emitter : f(b, int(k));
        out.smooth[k][i] = b;
      }
    return out;
  }
};

}  // namespace

TEST_CASE("identical solutions are 0 from each other, whatever the emitters hold",
          "[reference-error]") {
  const HandMade h;
  REQUIRE(h.grid.points().size() == 8);
  const GridFrames reference = h.reference(4);
  const GridFrames same = h.mapped(
      reference, [](Rgb b, int) { return b; }, Rgb(7.0f));
  const ReferenceError e = errorAgainstReference(h.grid, reference, same);
  CHECK(e.error.max == 0);
  CHECK(e.smoothError.max == 0);
  CHECK(e.flicker == 0);
  CHECK(e.error.perFrame.size() == 4);
}

TEST_CASE("a constant relative offset x gives the error x at every frame, and no flicker",
          "[reference-error]") {
  const HandMade h;
  const GridFrames reference = h.reference(5);
  for (float x : {0.01f, 0.1f, -0.25f}) {
    const ReferenceError e = errorAgainstReference(
        h.grid, reference, h.mapped(reference, [x](Rgb b, int) { return b * (1 + x); }));
    for (double perFrame : e.error.perFrame) CHECK(perFrame == Approx(std::abs(x)).epsilon(1e-5));
    CHECK(e.error.mean == Approx(std::abs(x)).epsilon(1e-5));
    CHECK(e.error.p95 == Approx(std::abs(x)).epsilon(1e-5));
    CHECK(e.smoothError.max == Approx(std::abs(x)).epsilon(1e-5));
  }
}

TEST_CASE("a steady bias gives zero flicker, and x (1 +- x) alternating gives 2x",
          "[reference-error]") {
  const HandMade h;
  const GridFrames reference = h.reference(6);
  const Rgb bias(0.03f, -0.01f, 0.02f);
  const ReferenceError biased = errorAgainstReference(
      h.grid, reference, h.mapped(reference, [bias](Rgb b, int) { return b + bias; }));
  CHECK(biased.error.max > 0.01);
  CHECK(biased.flicker == Approx(0).margin(1e-6));

  // Alternation about a reference that stands still: every change is +-2x R, against R.
  GridFrames still = h.reference(1);
  for (int k = 1; k < 6; ++k) {
    still.frames.push_back(k);
    still.radiosity.push_back(still.radiosity[0]);
    still.smooth.push_back(still.smooth[0]);
  }
  const float x = 0.05f;
  const ReferenceError alternating = errorAgainstReference(
      h.grid, still, h.mapped(still, [x](Rgb b, int k) { return b * (k % 2 ? 1 - x : 1 + x); }));
  CHECK(alternating.flicker == Approx(2 * x).epsilon(1e-5));
  CHECK(alternating.error.max == Approx(x).epsilon(1e-5));
}

TEST_CASE("mean, max and 95th percentile over frames", "[reference-error]") {
  const RadiosityDifference d = RadiosityDifference::of({0.1, 0.4, 0.2, 0.3, 0.0});
  CHECK(d.mean == Approx(0.2));
  CHECK(d.max == 0.4);
  // Sorted 0, 0.1, 0.2, 0.3, 0.4: position 0.95 * 4 = 3.8, between 0.3 and 0.4.
  CHECK(d.p95 == Approx(0.38));
  CHECK(quantile({}, 0.95) == 0);
  CHECK(quantile({5}, 0.95) == 5);
  CHECK(quantile({1, 2, 3}, 0.5) == 2);
}

TEST_CASE("a solution at other frames than the reference's is refused", "[reference-error]") {
  const HandMade h;
  GridFrames other = h.reference(3);
  other.frames[1] = 4;
  CHECK_THROWS_AS(errorAgainstReference(h.grid, h.reference(3), other), std::invalid_argument);
}

TEST_CASE("a grid by spacing spreads points by area", "[reference-error]") {
  const Scene scene = test::analyticScene("parallel-squares-2x2");
  // 2 x 2 m squares at 0.25 m: 8 points per side on each of the two faces.
  const EvaluationGrid grid = EvaluationGrid::withSpacing(scene, 0.25);
  CHECK(grid.points().size() == 2 * 64);
  double area = 0;
  for (const GridPoint& p : grid.points()) area += p.weight;
  CHECK(area == Approx(8.0));
  // Never fewer than 2 per side.
  CHECK(EvaluationGrid::withSpacing(scene, 100.0).points().size() == 2 * 4);
}

TEST_CASE("against a black reference flicker is 0 for a still solution and 1 for a changing one",
          "[reference-error]") {
  const HandMade h;
  const GridFrames black = h.mapped(h.reference(3), [](Rgb, int) { return Rgb(0.0f); });
  const GridFrames lit = h.mapped(black, [](Rgb, int) { return Rgb(0.4f); });
  CHECK(errorAgainstReference(h.grid, black, black).flicker == 0);
  CHECK(errorAgainstReference(h.grid, black, lit).flicker == 0);
  CHECK(errorAgainstReference(h.grid, black, lit).error.max == 1);
  // Lit at the first frame only: the first pair changes (1), the second does not (0).
  const GridFrames flash = h.mapped(black, [](Rgb, int k) { return Rgb(k == 0 ? 0.4f : 0.0f); });
  CHECK(errorAgainstReference(h.grid, black, flash).flicker == Approx(std::sqrt(0.5)));
}

// BfOracle on single links whose form factors are known: the estimate over space, the mean
// and spread over time where a blocker crosses, and the share of light a receiver that outlives
// its sender misplaces in time.
#include "solver/hr/bf_oracle.h"

#include <catch2/catch.hpp>

#include "tests/support.h"

using namespace strad;

namespace {

// The scenes' faces: 0 the emitter square, 1 the receiver square (then the blocker's).
constexpr uint32_t kEmitter = 0, kReceiver = 1;
// Unoccluded form factor of the scenes' unit squares 1 m apart.
constexpr double kSquares = 0.199825;
// With the blocker between them (frames 10 to 14): the scene's description, a quadrature
// converged to 1e-8.
constexpr double kBlocked = 0.1260452;

struct OracleCase {
  Scene scene;
  Placement placement;
  Visibility visibility;

  explicit OracleCase(const std::string& name)
      : scene(test::analyticScene(name)), placement(scene), visibility(placement) {}

  LinkEstimate estimate(TimeSampling sampling, const Hierarchy& h, uint32_t receiver,
                        uint32_t sender) const {
    const BfOracle oracle(visibility, test::constantBasisSettings(), BfOptions{"test", sampling});
    OracleWork work;
    return oracle.estimate(h, receiver, sender, work);
  }
};

}  // namespace

TEST_CASE("bf oracle: parallel squares, their form factor and its spread over the receiver",
          "[oracle]") {
  const OracleCase c("parallel-squares");
  const Hierarchy h(c.placement, {0, 1});
  for (TimeSampling sampling : {TimeSampling::MotionVolumes, TimeSampling::Uniform}) {
    const LinkEstimate e = c.estimate(sampling, h, kReceiver, kEmitter);
    CHECK(e.formFactor == Approx(kSquares).epsilon(2e-3));
    // The point form factor falls from the centre (0.24) to the corners: a constant element
    // cannot hold that.
    CHECK(e.spaceError > 0.05);
    CHECK(e.timeError == 0.0);
  }
}

TEST_CASE("bf oracle: perpendicular squares sharing an edge: a large spread", "[oracle]") {
  const OracleCase c("perpendicular-squares");
  const Hierarchy h(c.placement, {0, 1});
  const LinkEstimate e = c.estimate(TimeSampling::MotionVolumes, h, kReceiver, kEmitter);
  CHECK(e.formFactor == Approx(0.200044).epsilon(1e-2));
  CHECK(e.spaceError > 0.2);  // from about 0 far from the edge to 0.5 at it
}

TEST_CASE("bf oracle: a blocker crossing a static pair", "[oracle]") {
  const OracleCase c("blocker-crossing");
  SECTION("over the whole animation: the mean over frames, and a temporal error") {
    const Hierarchy h(c.placement, {0, 40});
    for (TimeSampling sampling : {TimeSampling::MotionVolumes, TimeSampling::Uniform}) {
      const LinkEstimate e = c.estimate(sampling, h, kReceiver, kEmitter);
      INFO("sampling " << (sampling == TimeSampling::Uniform ? "uniform" : "motion volumes"));
      // Motion volumes sample the crossing frames; even samples may miss them.
      if (sampling == TimeSampling::MotionVolumes)
        CHECK(e.formFactor == Approx((35 * kSquares + 5 * kBlocked) / 40).epsilon(0.01));
      CHECK(e.timeError > 0.5 * (kSquares - kBlocked));
    }
  }
  SECTION("where nothing crosses: one frame stands for all, and no temporal error") {
    const Hierarchy h(c.placement, {20, 40});
    const LinkEstimate e = c.estimate(TimeSampling::MotionVolumes, h, kReceiver, kEmitter);
    CHECK(e.formFactor == Approx(kSquares).epsilon(2e-3));
    CHECK(e.timeError == 0.0);
  }
}

TEST_CASE("bf oracle: a receiver that outlives its sender misplaces light in time", "[oracle]") {
  const OracleCase c("blocker-crossing");
  Hierarchy h(c.placement, {20, 40});
  const uint32_t firstHalf = h.splitInTime(kEmitter);  // [20, 30) and [30, 40)
  const LinkEstimate e = c.estimate(TimeSampling::MotionVolumes, h, kReceiver, firstHalf);
  // F = (1 / n_r) sum over the 10 shared frames: half the per-frame form factor; the other
  // half of what the receiver gathers belongs to frames the sender does not cover.
  CHECK(e.formFactor == Approx(kSquares / 2).epsilon(2e-3));
  CHECK(e.timeError == Approx(kSquares / 2).epsilon(2e-3));
}

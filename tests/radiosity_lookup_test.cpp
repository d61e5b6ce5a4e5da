// Reading a point's radiosity at a frame from its time leaf: the leaf's line, and the reading
// continuous in time that blends leaves into their neighbours (analysis/radiosity_lookup.h).
#include "solver/analysis/radiosity_lookup.h"

#include <catch2/catch.hpp>

#include "solver/scene/placement.h"
#include "solver/scene/scene_builder.h"

using namespace strad;

namespace {

// One quad over 8 frames, split in time into [0, 4) and [4, 8) with radiosities 1 and 3.
struct TwoTimeLeaves {
  Scene scene = [] {
    SceneBuilder b("two-leaves", 8, 1.0);
    const uint32_t m = b.material("m", 0.5);
    b.object("o").quad(m, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
    return b.build();
  }();
  Placement placement{scene};
  Hierarchy h;
  uint32_t first;
  explicit TwoTimeLeaves(TimeBasis basis) : h(placement, {0, 8}, basis), first(h.splitInTime(0)) {
    h[first].radiosity = Rgb(1.0f);
    h[first + 1].radiosity = Rgb(3.0f);
  }
  std::vector<float> read(TimeReading time) const {
    const RadiosityLookup lookup(h, time);
    std::vector<float> values;
    for (int k = 0; k < 8; ++k) values.push_back(lookup.radiosity(0, Vec2(0.5, 0.5), k).x);
    return values;
  }
};

}  // namespace

TEST_CASE("leaves read their own values, and the continuous reading ramps across the boundary",
          "[lookup]") {
  const TwoTimeLeaves leaves(TimeBasis::Constant);
  CHECK(leaves.read(TimeReading::Leaves) == std::vector<float>{1, 1, 1, 1, 3, 3, 3, 3});
  // Half the jump of 2 at frame 3.5 on each side, fading to nothing at the leaves' centres
  // (1.5 and 5.5): 1 + 0.75, 1 + 0.25 before; 3 - 0.75, 3 - 0.25 after.
  const std::vector<float> ramp = leaves.read(TimeReading::Continuous);
  const std::vector<float> expected{1, 1, 1.25f, 1.75f, 2.25f, 2.75f, 3, 3};
  for (int k = 0; k < 8; ++k) {
    INFO("frame " << k);
    CHECK(ramp[k] == Approx(expected[k]));
  }
}

TEST_CASE("under the linear basis, leaves that continue one line read it both ways", "[lookup]") {
  // The line 2 + 0.5 (k - 3.5) restricted to both halves: no jump, nothing to blend.
  TwoTimeLeaves leaves(TimeBasis::Linear);
  Hierarchy& h = leaves.h;
  h[leaves.first].radiosity = Rgb(2.0f - 0.5f * 2.0f);  // its centre 1.5 is 2 frames before 3.5
  h[leaves.first + 1].radiosity = Rgb(2.0f + 0.5f * 2.0f);
  h.setSlope(leaves.first, Rgb(0.5f));
  h.setSlope(leaves.first + 1, Rgb(0.5f));
  const std::vector<float> own = leaves.read(TimeReading::Leaves);
  const std::vector<float> continuous = leaves.read(TimeReading::Continuous);
  for (int k = 0; k < 8; ++k) {
    INFO("frame " << k);
    CHECK(own[k] == Approx(2.0 + 0.5 * (k - 3.5)));
    CHECK(continuous[k] == Approx(own[k]));
  }
}

// The frame sample memo: what one round keeps, the next finds, and an estimate that finds its
// frames there is the estimate it would have computed.
#include "solver/hr/frame_sample_memo.h"

#include <catch2/catch.hpp>

#include "solver/hr/bf_oracle.h"
#include "tests/support.h"

using namespace strad;

TEST_CASE("frame sample memo: a round finds what the round before kept, and only that", "[memo]") {
  FrameSampleMemo memo;
  memo.forWorkers();
  const FrameSampleKey kept{1, 2, 3}, forgotten{1, 2, 4};
  memo.begin();
  memo.add(kept, {0.25, 0.125, 0.5});
  memo.keep();
  const uint64_t oneEntry = memo.bytes();  // what the memo holds: entries, not capacities
  CHECK(oneEntry >= sizeof(FrameSampleKey) + sizeof(FrameSample));
  memo.begin();  // an estimate whose link will not be split: not kept
  memo.add(forgotten, {1, 1, 1});
  CHECK(memo.bytes() == oneEntry);
  CHECK(memo.find(kept) == nullptr);  // not before the round ends
  memo.nextRound();
  CHECK(memo.bytes() == oneEntry);
  const FrameSample* found = memo.find(kept);
  REQUIRE(found != nullptr);
  CHECK(found->formFactor == 0.25);
  CHECK(found->spaceError == 0.125);
  CHECK(found->unoccluded == 0.5);
  CHECK(memo.find(forgotten) == nullptr);
  CHECK(memo.find(FrameSampleKey{2, 1, 3}) == nullptr);  // the reverse link is another
  memo.nextRound();
  CHECK(memo.find(kept) == nullptr);
  CHECK(memo.bytes() == 0);
  memo.begin();
  memo.add(kept, {0.25, 0.125, 0.5});
  memo.keep();
  memo.clear();
  CHECK(memo.bytes() == 0);
}

namespace {

struct MemoCase {
  Scene scene;
  Placement placement;
  Visibility visibility;
  BfOracle oracle;

  explicit MemoCase(const std::string& name)
      : scene(test::analyticScene(name)),
        placement(scene),
        visibility(placement),
        oracle(visibility, SolverSettings{}) {}

  LinkEstimate estimate(const Hierarchy& h, uint32_t receiver, uint32_t sender,
                        FrameSampleMemo* memo, uint64_t* reused = nullptr) const {
    OracleWork work;
    work.memo = memo;
    if (memo) memo->begin();
    const LinkEstimate e = oracle.estimate(h, receiver, sender, work);
    if (memo) memo->keep();
    if (reused) *reused += work.reusedSamples;
    return e;
  }

  // Estimates receiver <- sender with the memo, splits the receiver in time, and checks that
  // its time children find frames there and estimate exactly what they would without it.
  void checkTimeChildren(Hierarchy& h, uint32_t receiver, uint32_t sender) const {
    FrameSampleMemo memo;
    memo.forWorkers();
    estimate(h, receiver, sender, &memo);
    memo.nextRound();
    const uint32_t first = h.splitInTime(receiver);
    uint64_t reused = 0;
    for (uint32_t child : {first, first + 1}) {
      const LinkEstimate with = estimate(h, child, sender, &memo, &reused);
      const LinkEstimate without = estimate(h, child, sender, nullptr);
      CHECK(with.formFactor == without.formFactor);
      CHECK(with.spaceError == without.spaceError);
      CHECK(with.timeError == without.timeError);
    }
    CHECK(reused > 0);
  }
};

}  // namespace

TEST_CASE("frame sample memo: time children reuse their parent's frames, to the bit", "[memo]") {
  SECTION("a static pair that a blocker crosses at frames 10 to 14") {
    const MemoCase c("blocker-crossing");
    Hierarchy h(c.placement, {8, 16});
    c.checkTimeChildren(h, 1, 0);  // the receiver square, the emitter square
  }
  SECTION("a tumbling block and the wall of the furnace it lights") {
    const MemoCase c("furnace-moving-block");
    const Object& room = c.scene.objects[0];
    const Object& block = c.scene.objects[1];
    REQUIRE(c.placement.objectMoves(1));
    // A face of the block that the first wall sees over the first eight frames.
    Hierarchy h(c.placement, {0, 8});
    uint32_t face = block.firstFace;
    while (face < block.firstFace + block.faceCount &&
           c.estimate(h, room.firstFace, face, nullptr).formFactor <= 0)
      ++face;
    REQUIRE(face < block.firstFace + block.faceCount);
    c.checkTimeChildren(h, room.firstFace, face);
  }
}

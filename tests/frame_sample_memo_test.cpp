// The frame sample memo: what one round keeps, the next finds, and an estimate that finds its
// frames there is the estimate it would have computed.
#include "solver/hr/frame_sample_memo.h"

#include <catch2/catch.hpp>

#include "baseline/space_time.h"
#include "solver/hr/bf_oracle.h"
#include "solver/util/parallel.h"
#include "tests/support.h"

using namespace strad;

TEST_CASE("frame sample memo: a round finds what the round before kept, and only that", "[memo]") {
  FrameSampleMemo memo;
  memo.forWorkers();
  const FrameSampleKey kept{1, 2, 3}, forgotten{1, 2, 4};
  memo.begin();
  memo.add(kept, {0.25, 0.125, 0.5});
  memo.keep();
  CHECK(memo.bytes() == 0);  // a block in flight is not held yet
  memo.endBlock();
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

TEST_CASE("frame sample memo: a budget holds the smallest keys of each block while they fit",
          "[memo]") {
  FrameSampleMemo memo;
  memo.forWorkers();
  const auto keepFrames = [&memo](uint32_t receiver, std::initializer_list<uint32_t> frames) {
    memo.begin();
    for (uint32_t k : frames) memo.add({receiver, 0, k}, {double(k), 0, 0});
    memo.keep();
  };
  keepFrames(1, {0, 1, 2});
  memo.endBlock();
  const uint64_t entry = memo.bytes() / 3;
  memo.setBudget(5 * entry);
  // The next block's five keys find room for two, its smallest: receiver 0 before receiver 2.
  keepFrames(2, {0, 1});
  keepFrames(0, {4, 5, 6});
  memo.endBlock();
  CHECK(memo.bytes() == 5 * entry);
  keepFrames(3, {0});  // no room left
  memo.endBlock();
  memo.nextRound();
  CHECK(memo.bytes() == 5 * entry);
  CHECK(memo.find({1, 0, 2}) != nullptr);
  CHECK(memo.find({0, 0, 4}) != nullptr);
  CHECK(memo.find({0, 0, 5}) != nullptr);
  CHECK(memo.find({0, 0, 6}) == nullptr);
  CHECK(memo.find({2, 0, 0}) == nullptr);
  CHECK(memo.find({3, 0, 0}) == nullptr);
  // The round before's five fill the budget: this round keeps nothing, the next all it can.
  keepFrames(4, {0});
  memo.endBlock();
  memo.nextRound();
  CHECK(memo.bytes() == 0);
  keepFrames(4, {0});
  memo.endBlock();
  memo.nextRound();
  CHECK(memo.bytes() == entry);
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
        oracle(visibility, test::constantBasisSettings()) {}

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
    memo.endBlock();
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

TEST_CASE("frame sample memo: any budget, 0 included, gives the same radiosities at any threads",
          "[memo]") {
  // The transient blocker at the defaults: its links split in time around frames 10 to 14.
  const Scene scene = test::analyticScene("blocker-crossing");
  const auto solveWith = [&scene](uint64_t budget, int threads) {
    SolverSettings settings;
    settings.memoBudgetBytes = budget;
    settings.threads = threads;
    const ThreadLimit limit(threads);
    const SolveSetup setup(scene, settings);
    return solveSpaceTime(setup);
  };
  const Solution unbounded = solveWith(kDefaultMemoBudget, 2);
  REQUIRE(unbounded.counts.reusedSamples > 0);
  REQUIRE(unbounded.sampleMemoBytes > 0);
  for (const uint64_t budget : {unbounded.sampleMemoBytes / 4, uint64_t(0)}) {
    for (int threads : {1, 2}) {
      INFO("budget " << budget << " bytes, " << threads << " threads");
      const Solution s = solveWith(budget, threads);
      CHECK(s.sampleMemoBytes <= budget);
      for (size_t o = 0; o < s.objects.size(); ++o)
        for (int k = 0; k < s.frames; ++k)
          CHECK(s.objects[o].perFrame[k] == unbounded.objects[o].perFrame[k]);
      CHECK(s.counts.links == unbounded.counts.links);
      CHECK(s.counts.reusedSamples < unbounded.counts.reusedSamples);
      CHECK(s.counts.rays >= unbounded.counts.rays);  // what was not found is traced again
      if (budget == 0) CHECK(s.counts.reusedSamples == 0);
    }
    // The same work at either thread count.
    CHECK(solveWith(budget, 1).counts.rays == solveWith(budget, 2).counts.rays);
  }
}

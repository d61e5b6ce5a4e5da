// The per-frame estimates of one refinement round, kept for the next. A link that a round
// splits in time (or pushes down to time children) is replaced in the next round by links over
// its halves, between the same pieces of surface: time children share their parent's
// geometry, and shadow rays are seeded by the space keys alone, so an estimate at a frame the
// parent sampled is the same number. Those are looked up instead of computed again, and kept
// again for the link's own time children. On LIGHT (`bf`, eps 0.0005) that halves the form
// factors (11.0M to 5.5M) and the shadow rays (186M to 97M), for a memo of at most 48 MB of
// vector capacity beside a hierarchy of 45 MB when it was measured
// (docs/measurements/2026-12-17-frame-sample-memo.md); bytes() now counts the entries held.
//
// A hit returns what the estimate would compute, so the solution is the same with the memo
// or without it, with any number of threads, and at any budget. The budget bounds the entries
// held: estimates run in blocks, and after each block its kept samples join the memo, smallest
// keys first, while they fit; so which are kept does not depend on the threads either.
#pragma once

#include <cstdint>
#include <vector>

namespace strad {

// What an estimate at one frame depends on: the pieces of surface of both elements, named by
// their time roots (Hierarchy::timeRootOf), and the frame; not the elements' time ranges.
struct FrameSampleKey {
  uint32_t receiver = 0, sender = 0;
  uint32_t frame = 0;
  auto operator<=>(const FrameSampleKey&) const = default;
};

// An oracle's estimate of a link at one frame.
struct FrameSample {
  double formFactor = 0, spaceError = 0;
  double unoccluded = 0;  // the form factor without visibility
};

class FrameSampleMemo {
 public:
  // Sizes the per-thread buffers for the worker slots now: before a loop that estimates.
  void forWorkers();

  // The sample kept in the round before, or null. Thread-safe during a round.
  const FrameSample* find(const FrameSampleKey& key) const;

  // The calling worker thread's estimate in progress: begin() forgets the samples of its last
  // estimate, add() notes one, keep() sets them aside for the next round.
  void begin();
  void add(const FrameSampleKey& key, const FrameSample& sample);
  void keep();

  // The bytes of entries the memo may hold (bytes()); without, no bound.
  void setBudget(uint64_t bytes) { budgetEntries_ = bytes / sizeof(Entry); }
  // Ends a block of estimates, serially: the samples its estimates set aside join this round's,
  // those of the smallest keys first while the budget allows, and the rest are dropped.
  void endBlock();
  // Ends a round, after its last endBlock(): what it kept is what find() sees in the next, and
  // the rest (a block not ended) is dropped.
  void nextRound();
  void clear();
  // The entries held, the round before's and those kept in this one, times sizeof(Entry): the
  // same for any number of threads. It leaves out what depends on which worker ran which
  // estimate: the vectors' spare capacity, each worker's buffer of its last estimate, and the
  // samples of the block under way, not yet kept.
  uint64_t bytes() const { return (previous_.size() + kept_.size()) * sizeof(Entry); }

 private:
  struct Entry {
    FrameSampleKey key;
    FrameSample sample;
  };
  struct PerThread {
    std::vector<Entry> estimate, kept;  // kept: set aside in the block under way
  };
  std::vector<PerThread> threads_;
  std::vector<Entry> previous_;  // sorted by key
  std::vector<Entry> kept_;      // this round's, block after block, each block's sorted by key
  uint64_t budgetEntries_ = UINT64_MAX;
};

}  // namespace strad

// Refinement (docs/formulation.md): the initial links between the top elements of faces that
// may exchange light, then passes over the links that ask for it, in rounds. What to do with a
// link is hr/refinement_plan.h's, the splits are hr/splitter.h's, and a new link is made from
// its estimate by hr/link_transport.h.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "solver/hr/refinement_plan.h"
#include "solver/hr/sample_memo_rounds.h"
#include "solver/hr/solution.h"
#include "solver/hr/solve_state.h"
#include "solver/hr/splitter.h"

namespace strad {

class Refiner {
 public:
  explicit Refiner(SolveState& state);

  // Before linkFaces(): splits every element in time down to one-frame leaves.
  void splitToOneFrameLeaves() { splitter_.splitToOneFrameLeaves(); }
  // The initial links, between the hierarchy's leaves.
  void linkFaces();
  // Before a pass: the thresholds follow `brightest`, the largest radiosity now.
  void beginPass(double brightest) { planner_.beginPass(brightest); }
  // One pass over the links that ask for it, breadth first in rounds; returns the number of
  // links refined. `solveBytes`, what the linear solve holds, counts against the memory cap
  // with the rest; `roundDone` hears the end of every round.
  uint64_t refine(uint64_t solveBytes, const std::function<void()>& roundDone);
  // After the solve: the frame samples kept for a next round are dropped.
  void endSolve() { frameSamples_.clear(); }

  // The splits made and the oracle's work; the estimates' work itself.
  Counts counts() const;
  const OracleWork& work() const { return work_; }
  // Accounted bytes of what refinement keeps between passes (the frame samples are not).
  uint64_t bytes() const { return planner_.bytes(); }
  uint64_t peakSampleMemoBytes() const { return frameSamples_.peakBytes(); }

 private:
  class WorkPerThread;

  MadeLink makeLink(uint32_t receiver, uint32_t sender, OracleWork& work) const;
  // Checks the memory cap (util/memory_cap.h) for the round plans_ holds.
  void capRound(uint64_t solveBytes);
  // Splits the planned elements of pending_[j] serially, in order; returns the offsets in
  // childElements_ (and children_) of the elements that take each link over.
  void splitPlanned(std::vector<uint32_t>& childStart);
  // Estimates, in parallel, the links of each refined link's other end to the elements that
  // take it over.
  void linkChildren(const std::vector<uint32_t>& childStart, WorkPerThread& work);
  // Puts the children in place of their parents: the first in its parent's slot, the others
  // at the end; holes left by parents without children are filled at the end of refine().
  void placeChildren(const std::vector<uint32_t>& childStart, std::vector<uint32_t>& holes);

  SolveState& state_;
  RefinementPlanner planner_;
  Splitter splitter_;
  SampleMemoRounds frameSamples_;
  // Refinement's working arrays, kept from pass to pass: whether each link asks, the links of
  // a round, their plans, and the child links they make.
  std::vector<uint8_t> asks_;
  std::vector<uint32_t> pending_;
  std::vector<Refinement> plans_;
  std::vector<MadeLink> children_;
  std::vector<uint8_t> childExists_;
  std::vector<uint32_t> childElements_;
  OracleWork work_;
};

}  // namespace strad

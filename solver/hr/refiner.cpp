#include "solver/hr/refiner.h"

#include <algorithm>

#include "solver/hr/initial_links.h"
#include "solver/hr/link_transport.h"
#include "solver/util/memory_cap.h"
#include "solver/util/parallel.h"

namespace strad {

// Oracle work accumulated per worker thread, summed when the loop is done.
class Refiner::WorkPerThread {
 public:
  explicit WorkPerThread(FrameSampleMemo* memo) : work_(size_t(workerSlots())) {
    for (OracleWork& w : work_) w.memo = memo;
  }
  OracleWork& local() { return work_[size_t(workerIndex())]; }
  void addTo(OracleWork& total) const {
    for (const OracleWork& w : work_) total += w;
  }

 private:
  std::vector<OracleWork> work_;
};

Refiner::Refiner(SolveState& state)
    : state_(state),
      planner_(state),
      splitter_(state.hierarchy),
      frameSamples_(state.hierarchy, state.settings.memoBudgetBytes) {}

MadeLink Refiner::makeLink(uint32_t receiver, uint32_t sender, OracleWork& work) const {
  const Hierarchy& hierarchy = state_.hierarchy;
  // A cluster's link to itself splits into its children's, one of them a face's link to itself,
  // which carries no light. Nor does a link whose receiver reflects none or whose sender can
  // never be bright. Without clusters the initial links leave these out already, and their
  // children join the same faces.
  if (!hierarchy.clusters().empty() && ((receiver == sender && !hierarchy.isCluster(receiver)) ||
                                        !state_.reflects(receiver) || !state_.maySend(sender)))
    return {};
  if (work.memo) work.memo->begin();
  const LinkEstimate e = state_.oracle.estimate(hierarchy, receiver, sender, work);
  const double rho = state_.largestReflectance(receiver);
  // Only the error a split can still reduce counts: an element at the smallest area or a
  // one-frame element keeps the rest.
  const bool canSpace = planner_.splittableInSpace(receiver) || planner_.splittableInSpace(sender);
  const bool canTime = hierarchy[receiver].frameCount() > 1 || hierarchy[sender].frameCount() > 1;
  const MadeLink made = linkFromEstimate(receiver, sender, e, rho, canSpace, canTime);
  if (work.memo && planner_.resamplesItsFrames(made.link)) work.memo->keep();
  return made;
}

void Refiner::linkFaces() {
  const std::vector<std::pair<uint32_t, uint32_t>> pairs = initialLinkPairs(state_);
  std::vector<MadeLink> candidates(pairs.size());
  WorkPerThread work(frameSamples_.forRound());
  frameSamples_.inBlocks(pairs.size(), [&](size_t begin, size_t end) {
    parallelFor(end - begin, [&](size_t j) {
      const size_t i = begin + j;
      candidates[i] = makeLink(pairs[i].first, pairs[i].second, work.local());
    });
  });
  work.addTo(work_);
  frameSamples_.endRound();
  for (const MadeLink& made : candidates)
    if (made.link.carriesAnything()) state_.appendLink(made);
}

uint64_t Refiner::refine(uint64_t solveBytes, const std::function<void()>& roundDone) {
  // Breadth first, in rounds: round 0 takes the links that ask, each later round the links
  // the previous one made. Decisions are made in parallel, splits serially in link order, the
  // children estimated in parallel: the result does not depend on the number of threads.
  // Links that do not ask are neither copied nor moved.
  std::vector<Link>& links = state_.links;
  pending_.clear();
  asks_.resize(links.size());
  parallelFor(links.size(), [&](size_t i) { asks_[i] = planner_.asks(links[i]); });
  for (uint32_t i = 0; i < links.size(); ++i)
    if (asks_[i]) pending_.push_back(i);
  uint64_t refined = 0;
  WorkPerThread work(frameSamples_.forRound());
  std::vector<uint32_t> childStart, holes;
  while (!pending_.empty()) {
    plans_.resize(pending_.size());
    parallelFor(pending_.size(),
                [&](size_t j) { plans_[j] = planner_.planFor(links[pending_[j]]); });
    capRound(solveBytes);
    splitPlanned(childStart);
    refined += childStart.size() - 1;
    linkChildren(childStart, work);
    placeChildren(childStart, holes);
    frameSamples_.endRound();
    roundDone();
  }
  state_.removeLinks(holes);
  work.addTo(work_);
  if (refined > 0) state_.overlayCover.rebuild(state_.hierarchy);
  return refined;
}

void Refiner::capRound(uint64_t solveBytes) {
  // The memory cap, before the round allocates: each refined link adds at most 4 elements and
  // 4 links, whose estimates are the round's slow part.
  const uint64_t refining = uint64_t(std::count_if(
      plans_.begin(), plans_.end(), [](const Refinement& r) { return r.element != kNoElement; }));
  // The memo only saves time: near the cap it goes first.
  const uint64_t elementBytes = state_.bytesPerElement(), linkBytes = state_.bytesPerLink();
  const uint64_t next = state_.bytes() + bytes() + solveBytes + frameSamples_.bytes() +
                        4 * refining * (elementBytes + linkBytes);
  const uint64_t cap = state_.settings.maxMemoryBytes;
  if (cap != 0 && next > cap / 2) frameSamples_.clear();
  enforceMemoryCap(cap,
                   state_.hierarchy.bytes() + 4 * refining * elementBytes +
                       (state_.links.size() + 4 * refining) * linkBytes,
                   "the hierarchy's elements and links after this refinement round");
}

void Refiner::splitPlanned(std::vector<uint32_t>& childStart) {
  childStart.assign(1, 0);
  childElements_.clear();
  for (size_t j = 0; j < pending_.size(); ++j) {
    const Refinement& plan = plans_[j];
    Link& link = state_.links[pending_[j]];
    if (plan.element == kNoElement) {
      // At the smallest elements already: no later pass need look at it again.
      if (plan.asked) link.error = 0;
      continue;
    }
    splitter_.splitFor(plan, childElements_);
    childStart.push_back(uint32_t(childElements_.size()));
  }
}

void Refiner::linkChildren(const std::vector<uint32_t>& childStart, WorkPerThread& work) {
  children_.resize(childStart.back());
  childExists_.assign(children_.size(), 0);
  // Each refined link's children link the other end to each child of the planned element.
  std::vector<uint32_t> refinedLinks;
  for (size_t j = 0; j < pending_.size(); ++j)
    if (plans_[j].element != kNoElement) refinedLinks.push_back(uint32_t(j));
  const auto linkChildrenOf = [&](size_t r) {
    const size_t j = refinedLinks[r];
    const Link& parent = state_.links[pending_[j]];
    const bool receiverSide = plans_[j].element == parent.receiver;
    const Element& other = state_.hierarchy[receiverSide ? parent.sender : parent.receiver];
    for (uint32_t c = 0; c < childStart[r + 1] - childStart[r]; ++c) {
      const uint32_t child = childElements_[childStart[r] + c];
      const Element& ce = state_.hierarchy[child];
      // Links join elements whose lives overlap.
      if (ce.frameEnd <= other.frameBegin || other.frameEnd <= ce.frameBegin) continue;
      MadeLink& made = children_[childStart[r] + c];
      made = receiverSide ? makeLink(child, parent.sender, work.local())
                          : makeLink(parent.receiver, child, work.local());
      childExists_[childStart[r] + c] = made.link.carriesAnything();
    }
  };
  frameSamples_.inBlocks(refinedLinks.size(), [&](size_t begin, size_t end) {
    parallelFor(end - begin, [&](size_t b) { linkChildrenOf(begin + b); });
  });
}

void Refiner::placeChildren(const std::vector<uint32_t>& childStart, std::vector<uint32_t>& holes) {
  std::vector<uint32_t> next;
  size_t r = 0;
  for (size_t j = 0; j < pending_.size(); ++j) {
    if (plans_[j].element == kNoElement) continue;
    uint32_t slot = pending_[j];  // the parent's, free for its first child
    for (uint32_t c = childStart[r]; c < childStart[r + 1]; ++c) {
      if (!childExists_[c]) continue;
      planner_.linkMadeFor(children_[c].link.receiver);
      if (slot == kNoElement) {
        slot = uint32_t(state_.links.size());
        state_.appendLink(children_[c]);
      } else {
        state_.setLink(slot, children_[c]);
      }
      next.push_back(slot);
      slot = kNoElement;
    }
    if (slot != kNoElement) holes.push_back(slot);
    ++r;
  }
  pending_.swap(next);
}

Counts Refiner::counts() const {
  Counts c;
  splitter_.count(c);
  c.rays = work_.rays;
  c.formFactors = work_.formFactors;
  c.clearShafts = work_.clearShafts;
  c.reusedSamples = work_.reusedSamples;
  return c;
}

}  // namespace strad

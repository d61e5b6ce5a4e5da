#include "solver/hr/hierarchical_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/hr/link_transport.h"
#include "solver/hr/overlays.h"
#include "solver/util/gmres.h"
#include "solver/util/memory_cap.h"
#include "solver/util/parallel.h"
#include "solver/util/timer.h"

namespace strad {

namespace {

// GMRES's Krylov basis size: its vectors hold every leaf's radiosity.
constexpr int kGmresRestart = 8;

// Oracle work accumulated per worker thread, summed when the loop is done.
class WorkPerThread {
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

}  // namespace

HierarchicalSolver::HierarchicalSolver(const Placement& placement, const Oracle& oracle,
                                       const SolverSettings& settings, FrameWindow window)
    : placement_(&placement),
      oracle_(&oracle),
      settings_(withDefaultEps(resolvedFor(settings, placement.scene()), kFrameByFrameEps)),
      hierarchy_(placement, window) {
  const Scene& scene = placement.scene();
  double maxEmission = 0;
  for (uint32_t f = 0; f < scene.faces.size(); ++f) {
    const Material& m = scene.materialOf(f);
    reflectance_.push_back(m.reflectance);
    emission_.push_back(m.emission);
    maxEmission = std::max(maxEmission, maxComponent(m.emission));
    maxReflectance_ = std::max(maxReflectance_, maxComponent(m.reflectance));
  }
  brightest_ = maxEmission;
  threshold_ = thresholdFor(maxEmission);
}

double HierarchicalSolver::thresholdFor(double brightest) const {
  // Relative to the brightest element, so that eps means the same at any exitance; an error
  // in a gathered radiosity is amplified by about 1 / (1 - rho) through the bounces that
  // follow, so the threshold shrinks with the scene's largest reflectance.
  return *settings_.eps * brightest * (1 - maxReflectance_);
}

Link HierarchicalSolver::makeLink(uint32_t receiver, uint32_t sender, OracleWork& work) const {
  if (work.memo) work.memo->begin();
  const LinkEstimate e = oracle_->estimate(hierarchy_, receiver, sender, work);
  const double rho = maxComponent(reflectance_[hierarchy_.faceOf(receiver)]);
  // Only the error a split can still reduce counts: an element at the smallest area or a
  // one-frame element keeps the rest.
  const bool canSpace = splittableInSpace(receiver) || splittableInSpace(sender);
  const bool canTime = hierarchy_[receiver].frameCount() > 1 || hierarchy_[sender].frameCount() > 1;
  const Link link = linkFromEstimate(receiver, sender, e, rho, canSpace, canTime);
  if (work.memo && resamplesItsFrames(link)) work.memo->keep();
  return link;
}

bool HierarchicalSolver::resamplesItsFrames(const Link& link) const {
  const Refinement plan = refinementOf(link);
  return plan.element != kNoElement &&
         (plan.split == Split::Time || hierarchy_[plan.element].split == Split::Time);
}

bool HierarchicalSolver::keepsFrameSamples() const {
  // A one-frame window has no time children to find its samples.
  return hierarchy_.window().count() > 1;
}

FrameSampleMemo* HierarchicalSolver::sampleMemo() {
  if (!keepsFrameSamples()) return nullptr;
  frameSamples_.forWorkers();
  return &frameSamples_;
}

void HierarchicalSolver::endEstimateRound() {
  if (!keepsFrameSamples()) return;
  // At its largest now: the round before's samples and this round's.
  peakSampleMemoBytes_ = std::max(peakSampleMemoBytes_, frameSamples_.bytes());
  frameSamples_.nextRound();
}

void HierarchicalSolver::splitToOneFrameLeaves() {
  for (uint32_t e = 0; e < hierarchy_.size(); ++e)
    if (hierarchy_[e].isLeaf() && hierarchy_[e].frameCount() > 1) {
      hierarchy_.splitInTime(e);
      ++timeSplits_;
    }
}

std::vector<uint32_t> HierarchicalSolver::leavesOf(uint32_t face) const {
  std::vector<uint32_t> leaves, stack{face};
  while (!stack.empty()) {
    const uint32_t e = stack.back();
    stack.pop_back();
    const Element& el = hierarchy_[e];
    if (el.isLeaf()) {
      leaves.push_back(e);
      continue;
    }
    for (int c = childCount(el.split) - 1; c >= 0; --c) stack.push_back(el.firstChild + c);
  }
  return leaves;
}

void HierarchicalSolver::linkFaces() {
  const Scene& scene = placement_->scene();
  const uint32_t faces = uint32_t(scene.faces.size());
  std::vector<std::vector<uint32_t>> tops(faces);
  for (uint32_t f = 0; f < faces; ++f) tops[f] = leavesOf(f);
  // Top elements of two faces are linked when their lives overlap and the faces face each
  // other at some frame of the overlap, the receiver reflects and the sender can ever be
  // bright.
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  for (uint32_t r = 0; r < faces; ++r) {
    if (maxComponent(reflectance_[r]) <= 0) continue;
    for (uint32_t s = 0; s < faces; ++s) {
      if (s == r || (maxComponent(reflectance_[s]) <= 0 && maxComponent(emission_[s]) <= 0))
        continue;
      for (uint32_t er : tops[r])
        for (uint32_t es : tops[s])
          if (mayExchangeLight(r, s, hierarchy_[er], hierarchy_[es])) pairs.emplace_back(er, es);
    }
  }
  std::vector<Link> candidates(pairs.size());
  WorkPerThread work(sampleMemo());
  parallelFor(pairs.size(), [&](size_t i) {
    candidates[i] = makeLink(pairs[i].first, pairs[i].second, work.local());
  });
  work.addTo(work_);
  endEstimateRound();
  for (const Link& l : candidates)
    if (l.carriesAnything()) links_.push_back(l);
}

bool HierarchicalSolver::mayExchangeLight(uint32_t r, uint32_t s, const Element& er,
                                          const Element& es) const {
  const int begin = std::max(er.frameBegin, es.frameBegin),
            end = std::min(er.frameEnd, es.frameEnd);
  for (int k = begin; k < end; ++k) {
    const Polygon pr = placement_->facePolygon(r, k), ps = placement_->facePolygon(s, k);
    if (faceEachOther(pr, ps)) return true;
    if (placement_->moveTogether(r, s)) break;  // the same at every frame
  }
  return false;
}

bool HierarchicalSolver::wantsRefinement(const Link& link) const {
  return oracle_->mustRefine(errorInReceiver(link, hierarchy_), threshold_, brightest_,
                             receiverBudget(link.receiver));
}

ReceiverBudget HierarchicalSolver::receiverBudget(uint32_t e) const {
  if (budgets_.empty()) return {};
  // Elements made in this pass take their nearest ancestor's budget.
  while (e >= budgets_.size()) e = hierarchy_[e].parent;
  ReceiverBudget budget = budgets_[e];
  budget.radiosity = maxAbs(hierarchy_[e].radiosity);
  return budget;
}

void HierarchicalSolver::collectBudgets() {
  // Per element the errors and count of the links it receives; then down each face's tree the
  // sums along the path from the root (what reaches a leaf); then up again the largest of its
  // leaves' (the most crowded leaf an element's links reach).
  budgets_.assign(hierarchy_.size(), ReceiverBudget{});
  for (const Link& link : links_) {
    if (link.errorMagnitude() == 0) continue;
    budgets_[link.receiver].totalError += errorInReceiver(link, hierarchy_);
    budgets_[link.receiver].links += 1;
  }
  const auto down = [&](auto&& self, uint32_t e, double error, uint32_t links) -> void {
    ReceiverBudget& b = budgets_[e];
    b.totalError += error;
    b.links += links;
    const Element& el = hierarchy_[e];
    if (el.isLeaf()) return;
    double worst = 0;
    uint32_t most = 0;
    for (int c = 0; c < childCount(el.split); ++c) {
      self(self, el.firstChild + c, b.totalError, b.links);
      worst = std::max(worst, budgets_[el.firstChild + c].totalError);
      most = std::max(most, budgets_[el.firstChild + c].links);
    }
    b.totalError = worst;
    b.links = most;
  };
  for (uint32_t f = 0; f < hierarchy_.rootCount(); ++f) down(down, f, 0.0, 0);
}

bool HierarchicalSolver::senderTooCoarse(const Link& link) const {
  // The link carries the sender's mean radiosity; where the sender's children differ from it,
  // the receiver gets the wrong light (the paper samples the sender's radiosity too). The
  // receiver's reflectance is looked up only when the bound without it is exceeded.
  // Elements made since the last push-pull are leaves: they have no spread yet.
  if (link.sender >= radiositySpread_.size()) return false;
  const double bound = senderSpreadInReceiver(link, radiositySpread_[link.sender]);
  return bound > threshold_ &&
         bound * maxComponent(reflectance_[hierarchy_.faceOf(link.receiver)]) > threshold_;
}

bool HierarchicalSolver::splittableInSpace(uint32_t e) const {
  return hierarchy_[e].split == Split::Space || hierarchy_.areaOf(e) / 4 >= settings_.minArea;
}

HierarchicalSolver::Refinement HierarchicalSolver::refinementOf(const Link& link) const {
  const uint32_t r = link.receiver, s = link.sender;
  if (!wantsRefinement(link)) {
    // Not for its own error: when the sender's children differ from its mean, the link moves
    // to them (they are split already).
    // An overlay's finer parts in time are its time halves.
    if (senderTooCoarse(link))
      return {s, hierarchy_[s].isLeaf() ? Split::Time : hierarchy_[s].split, false};
    return {};
  }
  if (link.errorIsTemporal()) {
    // The element with the longer life is split (the receiver on a tie): a one-frame element
    // cannot be. A sender split in space already would take the link down its space children,
    // each with a part of the form factor and the same life: link by link the error falls
    // under the threshold while the light of them all stays on a receiver too coarse in time
    // and space (a wall lit through a finely split lamp, flat). The receiver is split instead
    // when it can be: its own space children would keep the form factor whole.
    const int nr = hierarchy_[r].frameCount(), ns = hierarchy_[s].frameCount();
    if (ns > nr && hierarchy_[s].split == Split::Space && nr > 1) return {r, Split::Time, true};
    if (nr > 1 || ns > 1) return {ns > nr ? s : r, Split::Time, true};
  }
  const bool canR = splittableInSpace(r), canS = splittableInSpace(s);
  if (canR && canS)
    return {hierarchy_.areaOf(r) >= hierarchy_.areaOf(s) ? r : s, Split::Space, true};
  if (canR || canS) return {canR ? r : s, Split::Space, true};
  return {kNoElement, Split::None, true};
}

uint64_t HierarchicalSolver::refine() {
  // Breadth first, in rounds: round 0 takes the links that ask, each later round the links
  // the previous one made. Decisions are made in parallel, splits serially in link order, the
  // children estimated in parallel: the result does not depend on the number of threads.
  // Links that do not ask are neither copied nor moved.
  pending_.clear();
  asks_.resize(links_.size());
  parallelFor(links_.size(), [&](size_t i) {
    asks_[i] = wantsRefinement(links_[i]) || senderTooCoarse(links_[i]);
  });
  for (uint32_t i = 0; i < links_.size(); ++i)
    if (asks_[i]) pending_.push_back(i);
  uint64_t refined = 0;
  WorkPerThread work(sampleMemo());
  std::vector<uint32_t> childStart, holes;
  while (!pending_.empty()) {
    plans_.resize(pending_.size());
    parallelFor(pending_.size(), [&](size_t j) {
      const Link& link = links_[pending_[j]];
      plans_[j] = refinementOf(link);
      plans_[j].toOverlays = overlaysTake(link, plans_[j]);
    });
    // The memory cap, before the round allocates: each refined link adds at most 4 elements and
    // 4 links, whose estimates are the round's slow part.
    const uint64_t refining = uint64_t(std::count_if(
        plans_.begin(), plans_.end(), [](const Refinement& r) { return r.element != kNoElement; }));
    // The memo only saves time: near the cap it goes first.
    const uint64_t next =
        bytes() + frameSamples_.bytes() + 4 * refining * (sizeof(Element) + sizeof(Link));
    if (settings_.maxMemoryBytes != 0 && next > settings_.maxMemoryBytes / 2) frameSamples_.clear();
    enforceMemoryCap(settings_.maxMemoryBytes,
                     hierarchy_.bytes() + 4 * refining * sizeof(Element) +
                         (links_.size() + 4 * refining) * sizeof(Link),
                     "the hierarchy's elements and links after this refinement round");
    splitPlanned(childStart);
    refined += childStart.size() - 1;
    children_.resize(childStart.back());
    childExists_.assign(children_.size(), 0);
    // Each refined link's children link the other end to each child of the planned element.
    std::vector<uint32_t> refinedLinks;
    for (size_t j = 0; j < pending_.size(); ++j)
      if (plans_[j].element != kNoElement) refinedLinks.push_back(uint32_t(j));
    parallelFor(refinedLinks.size(), [&](size_t r) {
      const size_t j = refinedLinks[r];
      const Link& parent = links_[pending_[j]];
      const bool receiverSide = plans_[j].element == parent.receiver;
      const Element& other = hierarchy_[receiverSide ? parent.sender : parent.receiver];
      for (uint32_t c = 0; c < childStart[r + 1] - childStart[r]; ++c) {
        const uint32_t child = childElements_[childStart[r] + c];
        const Element& ce = hierarchy_[child];
        // Links join elements whose lives overlap.
        if (ce.frameEnd <= other.frameBegin || other.frameEnd <= ce.frameBegin) continue;
        Link& made = children_[childStart[r] + c];
        made = receiverSide ? makeLink(child, parent.sender, work.local())
                            : makeLink(parent.receiver, child, work.local());
        childExists_[childStart[r] + c] = made.carriesAnything();
      }
    });
    placeChildren(childStart, holes);
    endEstimateRound();
    reportProgress();
  }
  fillHoles(holes);
  work.addTo(work_);
  if (refined > 0) overlayCover_.rebuild(hierarchy_);
  return refined;
}

void HierarchicalSolver::splitPlanned(std::vector<uint32_t>& childStart) {
  childStart.assign(1, 0);
  childElements_.clear();
  for (size_t j = 0; j < pending_.size(); ++j) {
    const Refinement& plan = plans_[j];
    Link& link = links_[pending_[j]];
    if (plan.element == kNoElement) {
      // At the smallest elements already: no later pass need look at it again.
      if (plan.asked) link.error = 0;
      continue;
    }
    splitFor(plan);
    childStart.push_back(uint32_t(childElements_.size()));
  }
}

bool HierarchicalSolver::overlaysTake(const Link& link, const Refinement& plan) const {
  const uint32_t e = plan.element;
  if (e == kNoElement || plan.split != Split::Space || hierarchy_[e].split != Split::Time ||
      hierarchy_[e].isOverlay() || oracle_->competingSplits() != CompetingSplits::Overlay)
    return false;
  // The other end must live whenever the element does: then the overlays' links, over its
  // whole life, carry what its time children's would.
  const Element& other = hierarchy_[e == link.receiver ? link.sender : link.receiver];
  if (other.frameBegin > hierarchy_[e].frameBegin || other.frameEnd < hierarchy_[e].frameEnd)
    return false;
  return !oracle_->mayVaryInTime(hierarchy_, link.receiver, link.sender);
}

void HierarchicalSolver::splitFor(const Refinement& plan) {
  const uint32_t e = plan.element;
  const Split split = plan.split;
  if (hierarchy_[e].isOverlay()) return splitOverlayFor(e, split);
  if (hierarchy_[e].isLeaf()) {
    if (split == Split::Space) {
      hierarchy_.splitInSpace(e);
      ++spaceSplits_;
    } else {
      hierarchy_.splitInTime(e);
      ++timeSplits_;
    }
  } else if (hierarchy_[e].split != split) {
    // Competing subdivisions: the element is split the other way already. A time-split
    // element's overlays take a link that asks for a space split, where the oracle says so;
    // otherwise the link moves down to the children, where the split it asked for can be made
    // (the paper's approach, and its main cost on LIGHT).
    if (plan.toOverlays) {
      const uint32_t before = hierarchy_.size();
      const uint32_t first = hierarchy_.overlaysOf(e);
      if (hierarchy_.size() > before) coverOverlays(first);
      for (uint32_t c = 0; c < 4; ++c) childElements_.push_back(first + c);
      return;
    }
    ++pushdowns_;
  }
  for (int c = 0; c < childCount(hierarchy_[e].split); ++c)
    childElements_.push_back(hierarchy_[e].firstChild + uint32_t(c));
}

void HierarchicalSolver::splitOverlayFor(uint32_t overlay, Split split) {
  if (split == Split::Time) {
    for (uint32_t half : timeHalvesOf(hierarchy_, overlay)) childElements_.push_back(half);
    return;
  }
  if (hierarchy_[overlay].isLeaf()) coverOverlays(hierarchy_.splitInSpace(overlay));
  for (uint32_t c = 0; c < 4; ++c) childElements_.push_back(hierarchy_[overlay].firstChild + c);
}

void HierarchicalSolver::coverOverlays(uint32_t first) {
  ++overlaySplits_;
  for (uint32_t c = 0; c < 4; ++c) spaceSplits_ += coverInPartition(hierarchy_, first + c);
}

void HierarchicalSolver::placeChildren(const std::vector<uint32_t>& childStart,
                                       std::vector<uint32_t>& holes) {
  std::vector<uint32_t> next;
  size_t r = 0;
  for (size_t j = 0; j < pending_.size(); ++j) {
    if (plans_[j].element == kNoElement) continue;
    uint32_t slot = pending_[j];  // the parent's, free for its first child
    for (uint32_t c = childStart[r]; c < childStart[r + 1]; ++c) {
      if (!childExists_[c]) continue;
      if (slot == kNoElement) {
        slot = uint32_t(links_.size());
        links_.push_back(children_[c]);
      } else {
        links_[slot] = children_[c];
      }
      next.push_back(slot);
      slot = kNoElement;
    }
    if (slot != kNoElement) holes.push_back(slot);
    ++r;
  }
  pending_.swap(next);
}

void HierarchicalSolver::fillHoles(std::vector<uint32_t>& holes) {
  // From the highest hole down, each is filled with the last link (or dropped when it is the
  // last slot itself): deterministic, and no link moves but those that fill a hole.
  std::sort(holes.begin(), holes.end());
  for (auto it = holes.rbegin(); it != holes.rend(); ++it) {
    if (*it != links_.size() - 1) links_[*it] = links_.back();
    links_.pop_back();
  }
}

void HierarchicalSolver::gather() {
  // In link order, one thread: every receiver's sum has a fixed order whatever the threads,
  // and the links need no grouping (at about 3 ns a link, this is a small part of a solve).
  // The sums are kept in double: a receiver of a thousand links would otherwise round its
  // gathered light by about 1e-6, above what convergence at high reflectance needs.
  gatherSums_.assign(hierarchy_.size(), glm::dvec3(0.0));
  for (const Link& link : links_) gatherSums_[link.receiver] += transportedLight(link, hierarchy_);
  overlayCover_.scatter(gatherSums_);
  parallelFor(hierarchy_.size(),
              [&](size_t e) { hierarchy_[uint32_t(e)].gathered = Rgb(gatherSums_[e]); });
}

Rgb HierarchicalSolver::pushPull(uint32_t e, uint32_t face, const ParamPolygon& domain,
                                 const Rgb& down, bool emit, double& maxChange) {
  Element& el = hierarchy_[e];
  const Rgb total = down + Rgb(reflectance_[face]) * el.gathered;
  Rgb b;
  if (el.isLeaf()) {
    b = emit ? Rgb(emission_[face]) + total : total;
    maxChange = std::max(maxChange, double(maxAbs(b - el.radiosity)));
    radiositySpread_[e] = 0.0f;
  } else if (el.split == Split::Space) {
    glm::dvec3 sum(0.0);
    double area = 0;
    for (int c = 0; c < 4; ++c) {
      const ParamPolygon child = domain.spaceChild(c);
      const double a = hierarchy_.areaOf(face, child);
      sum += a * glm::dvec3(pushPull(el.firstChild + c, face, child, total, emit, maxChange));
      area += a;
    }
    b = Rgb(sum / area);
  } else {
    glm::dvec3 sum(0.0);
    for (int c = 0; c < 2; ++c) {
      const uint32_t child = el.firstChild + c;
      sum += double(hierarchy_[child].frameCount()) *
             glm::dvec3(pushPull(child, face, domain, total, emit, maxChange));
    }
    b = Rgb(sum / double(el.frameCount()));
  }
  if (!el.isLeaf()) {
    // A bound on how far any descendant strays: symmetric subdivisions can hide a bright
    // spot from the children's means.
    float spread = 0.0f;
    for (int c = 0; c < childCount(el.split); ++c) {
      const uint32_t child = el.firstChild + c;
      spread = std::max(spread, maxAbs(hierarchy_[child].radiosity - b) + radiositySpread_[child]);
    }
    radiositySpread_[e] = spread;
  }
  hierarchy_[e].radiosity = b;
  return b;
}

double HierarchicalSolver::pushPull() {
  return pushPull(true);
}

double HierarchicalSolver::pushPull(bool emit) {
  const Scene& scene = placement_->scene();
  radiositySpread_.resize(hierarchy_.size());
  std::vector<double> faceChange(hierarchy_.rootCount(), 0.0);
  parallelFor(
      hierarchy_.rootCount(),
      [&](size_t f) {
        pushPull(uint32_t(f), uint32_t(f), ParamPolygon::wholeFace(scene.faces[f].vertexCount),
                 Rgb(0.0f), emit, faceChange[f]);
      },
      1);
  overlayCover_.pull(hierarchy_);
  overlayCover_.spread(hierarchy_, radiositySpread_);
  double largest = 0;
  for (double change : faceChange) largest = std::max(largest, change);
  return largest;
}

Rgb HierarchicalSolver::pull(uint32_t e, uint32_t face, const ParamPolygon& domain) {
  Element& el = hierarchy_[e];
  if (el.isLeaf()) return el.radiosity;
  glm::dvec3 sum(0.0);
  double weight = 0;
  for (int c = 0; c < childCount(el.split); ++c) {
    const uint32_t child = el.firstChild + c;
    const bool space = el.split == Split::Space;
    const ParamPolygon childDomain = space ? domain.spaceChild(c) : domain;
    const double w =
        space ? hierarchy_.areaOf(face, childDomain) : double(hierarchy_[child].frameCount());
    sum += w * glm::dvec3(pull(child, face, childDomain));
    weight += w;
  }
  el.radiosity = Rgb(sum / weight);
  return el.radiosity;
}

void HierarchicalSolver::collectLeaves() {
  leaves_.clear();
  for (uint32_t e = 0; e < hierarchy_.size(); ++e)
    if (hierarchy_[e].isLeaf() && !hierarchy_[e].isOverlay()) leaves_.push_back(e);
}

void HierarchicalSolver::setLeaves(const std::vector<double>& x) {
  for (size_t i = 0; i < leaves_.size(); ++i)
    hierarchy_[leaves_[i]].radiosity = Rgb(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
  const Scene& scene = placement_->scene();
  parallelFor(
      hierarchy_.rootCount(),
      [&](size_t f) {
        pull(uint32_t(f), uint32_t(f), ParamPolygon::wholeFace(scene.faces[f].vertexCount));
      },
      1);
  overlayCover_.pull(hierarchy_);
}

void HierarchicalSolver::getLeaves(std::vector<double>& x) const {
  x.resize(3 * leaves_.size());
  for (size_t i = 0; i < leaves_.size(); ++i)
    for (int c = 0; c < 3; ++c) x[3 * i + c] = hierarchy_[leaves_[i]].radiosity[c];
}

double HierarchicalSolver::jacobiStep(bool emit) {
  auto phase = Clock::now();
  gather();
  timing_.gather_s += secondsSince(phase);
  phase = Clock::now();
  const double change = pushPull(emit);
  timing_.pushPull_s += secondsSince(phase);
  ++iterations_;
  return change;
}

double HierarchicalSolver::changeTarget(double largest) const {
  // The error left after a step is at most its change / (1 - rho) (the step contracts by the
  // largest reflectance); single precision storage bounds how small the change can get.
  const double floor = 4 * std::numeric_limits<float>::epsilon() * largest;
  return std::max(settings_.tolerance * largest * (1 - maxReflectance_), floor);
}

double HierarchicalSolver::converge() {
  // Steps left before the cap: GMRES needs one for the uniform mode's response, a cycle and
  // the final step below.
  const auto remaining = [&] { return int64_t(settings_.maxIterations) - int64_t(iterations_); };
  if (remaining() < 3) return jacobiStep();
  // One step B' = E + M B (gather and push-pull) is affine in the leaves' radiosities, so the
  // fixed point solves (I - M) B = E: GMRES on A x = x - M x, with b = E. M x is a step without
  // the emission: with it, single precision would lose M x next to a bright E.
  collectLeaves();
  std::vector<double> x, b, step;
  getLeaves(x);
  b.resize(x.size());
  for (size_t i = 0; i < leaves_.size(); ++i)
    for (int c = 0; c < 3; ++c) b[3 * i + c] = emission_[hierarchy_.faceOf(leaves_[i])][c];
  const auto apply = [&](const std::vector<double>& v, std::vector<double>& av) {
    setLeaves(v);
    jacobiStep(false);
    getLeaves(step);
    av.resize(v.size());
    for (size_t i = 0; i < v.size(); ++i) av[i] = v[i] - step[i];
  };
  noteBytes(uint64_t(kGmresRestart + 6) * x.size() * sizeof(double));
  // At high reflectance the slowest mode is the uniform one (in a closed scene of one
  // reflectance, exactly: row sums are 1): each cycle first removes the residual's weighted
  // mean (area times frames) with a uniform correction, channel by channel.
  std::vector<double> ones(x.size(), 1.0), aOnes, weight(leaves_.size());
  apply(ones, aOnes);
  for (size_t i = 0; i < leaves_.size(); ++i)
    weight[i] = hierarchy_.areaOf(leaves_[i]) * hierarchy_[leaves_[i]].frameCount();
  const auto uniformCorrection = [&](std::vector<double>& v, std::vector<double>& r) {
    for (int c = 0; c < 3; ++c) {
      double residual = 0, response = 0;
      for (size_t i = 0; i < weight.size(); ++i) {
        residual += weight[i] * r[3 * i + c];
        response += weight[i] * aOnes[3 * i + c];
      }
      if (!(response > 0)) continue;
      const double shift = residual / response;
      for (size_t i = 0; i < weight.size(); ++i) {
        v[3 * i + c] += shift;
        r[3 * i + c] -= shift * aOnes[3 * i + c];
      }
    }
  };
  // One GMRES cycle at a time, the target following the radiosities found so far: GMRES
  // minimises the 2-norm of the residual, and the target is on its largest entry (which the
  // step below checks), so an RMS residual at the target is asked for.
  while (remaining() > 2) {
    double largest = 0;
    for (double v : x) largest = std::max(largest, std::abs(v));
    const double target = changeTarget(largest) * std::sqrt(double(x.size()));
    const int budget = int(std::min<int64_t>(kGmresRestart + 1, remaining() - 1));
    const GmresResult cycle = gmres(apply, b, x, target, kGmresRestart, budget, uniformCorrection);
    // The RMS residual stands for the change a step would make.
    noteChange(cycle.residual / std::sqrt(double(x.size())));
    if (cycle.reached) break;
  }
  // The radiosities GMRES found, then one more step, whose change bounds the error left.
  setLeaves(x);
  return jacobiStep();
}

double HierarchicalSolver::largestRadiosity() const {
  double largest = 0;
  for (uint32_t f = 0; f < hierarchy_.rootCount(); ++f)
    largest = std::max(largest, double(maxAbs(hierarchy_[f].radiosity)));
  return largest;
}

void HierarchicalSolver::noteBytes(uint64_t scratch) {
  peakBytes_ = std::max(peakBytes_, bytes() + scratch);
}

uint64_t HierarchicalSolver::bytes() const {
  return hierarchy_.bytes() + links_.size() * sizeof(Link) +
         radiositySpread_.size() * sizeof(float) + gatherSums_.size() * sizeof(glm::dvec3) +
         budgets_.size() * sizeof(ReceiverBudget) + overlayCover_.bytes();
}

void HierarchicalSolver::noteChange(double change) {
  const double largest = largestRadiosity();
  lastChange_ = largest > 0 ? change / largest : 0.0;
  reportProgress();
}

void HierarchicalSolver::reportProgress() const {
  if (!progress_) return;
  ProgressReport report;
  report.pass = passes_;
  report.links = links_.size();
  report.iteration = iterations_;
  report.change = lastChange_;
  report.target = changeTarget(1.0);
  progress_(report);
}

void HierarchicalSolver::solve(const Progress& progress) {
  progress_ = progress;
  const auto start = Clock::now();
  auto phase = Clock::now();
  linkFaces();
  timing_.refine_s += secondsSince(phase);
  // Radiosities start at 0: the first step, with nothing gathered, sets B = E.
  noteChange(jacobiStep());
  // Each pass refines the links that ask for it at the current radiosities, then solves: one
  // step while links are still being made, to convergence once a pass made none. A pass that
  // refines nothing at a converged solution ends the solve.
  bool solved = false;
  while (iterations_ < uint64_t(settings_.maxIterations)) {
    brightest_ = largestRadiosity();
    threshold_ = thresholdFor(brightest_);
    if (oracle_->needsReceiverBudget()) collectBudgets();
    phase = Clock::now();
    ++passes_;
    const uint64_t refined = refine();
    timing_.refine_s += secondsSince(phase);
    noteBytes();
    if (refined == 0 && solved) {
      converged_ = true;
      break;
    }
    const double change = refined > 0 ? jacobiStep() : converge();
    solved = change <= changeTarget(largestRadiosity());
    noteChange(change);
  }
  frameSamples_.clear();
  timing_.visibility_s = double(work_.visibilityTicks) * secondsPerTick();
  timing_.formFactor_s = double(work_.formFactorTicks) * secondsPerTick();
  // PhaseTimes says why. The tick rate, measured over a millisecond, could take a near-zero
  // overhead below zero.
  timing_.refineOverhead_s = std::max(
      0.0, timing_.refine_s - (timing_.visibility_s + timing_.formFactor_s) / workerThreads());
  timing_.total_s = secondsSince(start);
  progress_ = {};
}

Counts HierarchicalSolver::counts() const {
  Counts c;
  c.elements = hierarchy_.size();
  c.links = links_.size();
  c.spaceSplits = spaceSplits_;
  c.timeSplits = timeSplits_;
  c.pushdowns = pushdowns_;
  c.overlaySplits = overlaySplits_;
  c.rays = work_.rays;
  c.formFactors = work_.formFactors;
  c.clearShafts = work_.clearShafts;
  c.reusedSamples = work_.reusedSamples;
  c.iterations = iterations_;
  c.refinePasses = passes_;
  return c;
}

std::vector<Rgb> HierarchicalSolver::objectRadiosity(int frame) const {
  const Scene& scene = placement_->scene();
  std::vector<Rgb> result;
  for (const Object& object : scene.objects) {
    glm::dvec3 sum(0.0);
    double area = 0;
    for (uint32_t f = object.firstFace; f < object.firstFace + object.faceCount; ++f) {
      // Depth-first over the leaves of this face whose time range holds the frame.
      std::vector<std::pair<uint32_t, ParamPolygon>> stack{
          {f, ParamPolygon::wholeFace(scene.faces[f].vertexCount)}};
      while (!stack.empty()) {
        auto [e, domain] = stack.back();
        stack.pop_back();
        const Element& el = hierarchy_[e];
        if (frame < el.frameBegin || frame >= el.frameEnd) continue;
        if (el.isLeaf()) {
          const double a = hierarchy_.areaOf(f, domain);
          sum += a * glm::dvec3(el.radiosity);
          area += a;
        } else {
          for (int c = 0; c < childCount(el.split); ++c)
            stack.emplace_back(el.firstChild + c,
                               el.split == Split::Space ? domain.spaceChild(c) : domain);
        }
      }
    }
    result.push_back(area > 0 ? Rgb(sum / area) : Rgb(0.0f));
  }
  return result;
}

}  // namespace strad

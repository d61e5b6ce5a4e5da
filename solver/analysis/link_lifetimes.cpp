#include "solver/analysis/link_lifetimes.h"

#include <algorithm>
#include <cmath>
#include <compare>
#include <stdexcept>
#include <string>

#include "solver/hr/hierarchical_solver.h"
#include "solver/util/ratio.h"

namespace strad {

namespace {

SurfaceKey surfaceKeyOf(const Hierarchy& hierarchy, uint32_t e) {
  const ElementKey key = hierarchy.keyOf(e);
  return {key.face, key.level, key.path};
}

double meanChannel(const Rgb& b) {
  return (double(b.x) + double(b.y) + double(b.z)) / 3.0;
}

// Orders links and runs by their pair: receiver, then sender.
template <class A, class B>
std::strong_ordering pairOrder(const A& a, const B& b) {
  if (const auto byReceiver = a.receiver <=> b.receiver; byReceiver != 0) return byReceiver;
  return a.sender <=> b.sender;
}

// Whether each link's pair comes after the one before: sorted, each pair once.
bool inPairOrder(const std::vector<FrameLink>& links) {
  for (size_t i = 1; i < links.size(); ++i)
    if (pairOrder(links[i - 1], links[i]) >= 0) return false;
  return true;
}

// Sorts by pair and merges links joining the same pair, adding their energies.
void mergeDuplicatePairs(std::vector<FrameLink>& links) {
  std::sort(links.begin(), links.end(),
            [](const FrameLink& a, const FrameLink& b) { return pairOrder(a, b) < 0; });
  size_t kept = 0;
  for (size_t i = 0; i < links.size(); ++i) {
    if (kept > 0 && pairOrder(links[kept - 1], links[i]) == 0) {
      links[kept - 1].energy += links[i].energy;
      links[kept - 1].direct = links[kept - 1].direct || links[i].direct;
    } else {
      links[kept++] = links[i];
    }
  }
  links.resize(kept);
}

// Whether the element's face emits, or one of a cluster's faces.
bool emitsLight(const Scene& scene, const Hierarchy& hierarchy, uint32_t e) {
  if (!hierarchy.isCluster(e)) return scene.materialOf(hierarchy.faceOf(e)).emits();
  const ClusterTree& clusters = hierarchy.clusters();
  return std::any_of(
      clusters.facesBegin(e), clusters.facesEnd(e),
      [&](const ClusterTree::Member& m) { return scene.materialOf(m.face).emits(); });
}

}  // namespace

std::vector<FrameLink> frameLinksOf(const Scene& scene, const HierarchicalSolver& solver) {
  const Hierarchy& hierarchy = solver.hierarchy();
  std::vector<FrameLink> links;
  links.reserve(solver.links().size());
  for (const Link& link : solver.links()) {
    FrameLink f;
    f.receiver = surfaceKeyOf(hierarchy, link.receiver);
    f.sender = surfaceKeyOf(hierarchy, link.sender);
    f.energy = hierarchy.areaOf(link.receiver) * double(link.formFactor) *
               meanChannel(hierarchy[link.sender].radiosity);
    f.direct = emitsLight(scene, hierarchy, link.sender);
    links.push_back(f);
  }
  mergeDuplicatePairs(links);
  return links;
}

double LifetimeHistogram::constantFraction() const {
  return ratioOrZero(constantEnergy, totalEnergy);
}

double LinkLifetimes::coherenceBound() const {
  return ratioOrZero(double(linkFrames), double(runs));
}

LinkLifetimeAnalysis::LinkLifetimeAnalysis(int frames, double energyThreshold) {
  if (frames < 1) throw std::invalid_argument("link lifetimes need at least one frame");
  if (!(energyThreshold >= 0)) throw std::invalid_argument("energy threshold must be >= 0");
  result_.frames = frames;
  result_.energyThreshold = energyThreshold;
}

bool LinkLifetimeAnalysis::continues(const OpenRun& run, double energy) const {
  return std::abs(energy - run.firstEnergy) <= result_.energyThreshold * std::abs(run.firstEnergy);
}

void LinkLifetimeAnalysis::close(const OpenRun& run, int lastFrame) {
  const int length = lastFrame - run.firstFrame + 1;
  LifetimeHistogram& h = run.direct ? result_.direct : result_.indirect;
  h.energy[length] += run.energySum / result_.frames;
  h.runs[length] += 1;
  h.totalEnergy += run.energySum;
  if (length == result_.frames) h.constantEnergy += run.energySum;
  result_.runs += 1;
}

void LinkLifetimeAnalysis::addFrame(const std::vector<FrameLink>& links) {
  if (nextFrame_ >= result_.frames)
    throw std::logic_error("more frames than the " + std::to_string(result_.frames) + " announced");
  if (inPairOrder(links)) return addSortedFrame(links);
  std::vector<FrameLink> sorted = links;
  mergeDuplicatePairs(sorted);
  addSortedFrame(sorted);
}

// One merge walk over the open runs and the frame's links, both in pair order.
void LinkLifetimeAnalysis::addSortedFrame(const std::vector<FrameLink>& links) {
  const int frame = nextFrame_++;
  result_.linkFrames += links.size();
  std::vector<OpenRun> next;
  next.reserve(links.size());
  size_t o = 0;
  for (const FrameLink& link : links) {
    // Runs whose pair comes before this link's are absent from this frame: they end.
    while (o < open_.size() && pairOrder(open_[o], link) < 0) close(open_[o++], frame - 1);
    if (o < open_.size() && pairOrder(open_[o], link) == 0) {
      OpenRun run = open_[o++];
      if (continues(run, link.energy)) {
        run.energySum += link.energy;
        next.push_back(run);
        continue;
      }
      close(run, frame - 1);
    }
    next.push_back({link.receiver, link.sender, frame, link.energy, link.energy, link.direct});
  }
  while (o < open_.size()) close(open_[o++], frame - 1);
  open_ = std::move(next);
}

uint64_t LinkLifetimeAnalysis::runBytesForFrame(size_t links) const {
  // The runs open from the frame before and the next frame's, one per link.
  return (open_.size() + links) * sizeof(OpenRun);
}

LinkLifetimes LinkLifetimeAnalysis::finish() {
  if (nextFrame_ != result_.frames)
    throw std::logic_error("link lifetimes were given " + std::to_string(nextFrame_) + " of " +
                           std::to_string(result_.frames) + " frames");
  for (const OpenRun& run : open_) close(run, result_.frames - 1);
  open_.clear();
  return result_;
}

}  // namespace strad

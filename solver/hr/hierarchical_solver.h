// Hierarchical radiosity over a window of frames: initial links between faces that can see each
// other, then passes of refinement, each followed by the solution of the linear system on the
// links made so far, until a pass refines nothing at a converged solution (docs/formulation.md).
// The frame-by-frame baseline runs it on one-frame windows; the space-time mode on the whole
// animation.
#pragma once

#include <vector>

#include "solver/hr/frame_sample_memo.h"
#include "solver/hr/hierarchy.h"
#include "solver/hr/link.h"
#include "solver/hr/oracle.h"
#include "solver/hr/overlays.h"
#include "solver/hr/solution.h"

namespace strad {

class HierarchicalSolver {
 public:
  HierarchicalSolver(const Placement& placement, const Oracle& oracle,
                     const SolverSettings& settings, FrameWindow window);

  // Before solve(): splits every element in time down to one-frame leaves. The space-time
  // hierarchy then holds one independent frame-by-frame solution per frame (an equivalence of
  // docs/formulation.md, and the space-time method's worst case).
  void splitToOneFrameLeaves();

  // Links the hierarchy's leaves, then iterates to convergence; progress, if given, hears
  // every refinement round and every iteration (its frames fields left to the caller).
  void solve(const Progress& progress = {});

  const Hierarchy& hierarchy() const { return hierarchy_; }
  const std::vector<Link>& links() const { return links_; }
  const PhaseTimes& timing() const { return timing_; }
  Counts counts() const;
  bool converged() const { return converged_; }
  // The last step's largest change, relative to the largest radiosity.
  double lastChange() const { return lastChange_; }
  // Accounted bytes of the elements and links held now.
  uint64_t bytes() const;
  uint64_t peakBytes() const { return peakBytes_; }
  // The peak bytes of the frame sample memo, which bytes() does not count.
  uint64_t peakSampleMemoBytes() const { return peakSampleMemoBytes_; }

  // Area-weighted mean radiosity of every object at a frame of the window, from the leaves
  // whose time range holds the frame.
  std::vector<Rgb> objectRadiosity(int frame) const;

  // Two phases of an iteration, public so that benchmarks can time them on a solved
  // hierarchy: gather over every link (sum F B_sender into each receiver, in link order), then
  // push-pull (returns the largest change of a leaf's radiosity).
  void gather();
  double pushPull();

 private:
  void linkFaces();
  std::vector<uint32_t> leavesOf(uint32_t face) const;
  bool mayExchangeLight(uint32_t r, uint32_t s, const Element& er, const Element& es) const;

  // Refinement: one pass over the links that ask for it,
  // breadth first in rounds; returns the number of links refined.
  uint64_t refine();
  // What to do with a link: the element whose children take it over and the split asked of
  // it (none when the link is kept), and whether its own error asked (a link asking with
  // nothing left to split keeps its form factor with its error set to 0).
  struct Refinement {
    uint32_t element = kNoElement;
    Split split = Split::None;
    bool asked = false;
    bool toOverlays = false;  // a space split of a time-split element that its overlays take
  };
  // Whether the plan's element is time-split, asked for a space split, and its overlays take
  // the link (CompetingSplits::Overlay, and a form factor that does not vary in time).
  bool overlaysTake(const Link& link, const Refinement& plan) const;
  Refinement refinementOf(const Link& link) const;
  bool wantsRefinement(const Link& link) const;
  ReceiverBudget receiverBudget(uint32_t e) const;
  // For oracles that ask: every element's ReceiverBudget at the current radiosities.
  void collectBudgets();
  bool senderTooCoarse(const Link& link) const;
  bool splittableInSpace(uint32_t e) const;
  Link makeLink(uint32_t receiver, uint32_t sender, OracleWork& work) const;
  // Whether the link's refinement in the next round re-estimates the same pair of surfaces
  // over parts of its life: a time split, or a push down to an element's time children.
  bool resamplesItsFrames(const Link& link) const;
  // Whether estimates keep their frame samples for the next round: where the window has more
  // than one frame.
  bool keepsFrameSamples() const;
  // The memo estimates use, sized for the worker threads now; none in a one-frame window.
  FrameSampleMemo* sampleMemo();
  // Ends a round of estimates: what its links will resample is kept for the next.
  void endEstimateRound();
  // Splits the planned elements of pending_[j] serially, in order; returns the offsets in
  // childElements_ (and children_) of the elements that take each link over.
  void splitPlanned(std::vector<uint32_t>& childStart);
  // Makes the split the plan asks of its element where it is missing and appends to
  // childElements_ the elements that take the link over.
  void splitFor(const Refinement& plan);
  void splitOverlayFor(uint32_t overlay, Split split);
  // Counts a new group of four overlays from `first` and covers them in the partition.
  void coverOverlays(uint32_t first);
  // Puts the children in place of their parents: the first in its parent's slot, the others
  // at the end; holes left by parents without children are filled at the end of refine().
  void placeChildren(const std::vector<uint32_t>& childStart, std::vector<uint32_t>& holes);
  void fillHoles(std::vector<uint32_t>& holes);

  // Records a step's change (relative to the largest radiosity) and reports progress.
  void noteChange(double change);
  void reportProgress() const;

  // The iteration: B = E + rho F B solved on the current links.
  double thresholdFor(double brightest) const;
  double largestRadiosity() const;
  // Gathers and push-pulls once (without the emission: M B alone); returns the largest change
  // of a leaf.
  double jacobiStep(bool emit = true);
  double pushPull(bool emit);
  // The change of a step below which the solution has converged, for a largest radiosity.
  double changeTarget(double largest) const;
  // Solves the linear system of the current links with GMRES from the current radiosities
  // until the change one more step would make is below changeTarget; returns that change.
  double converge();
  Rgb pushPull(uint32_t e, uint32_t face, const ParamPolygon& domain, const Rgb& down, bool emit,
               double& maxChange);
  // Leaves' radiosities to and from GMRES's vectors, and the pull of leaves to their parents.
  void collectLeaves();
  void setLeaves(const std::vector<double>& x);
  void getLeaves(std::vector<double>& x) const;
  Rgb pull(uint32_t e, uint32_t face, const ParamPolygon& domain);
  void noteBytes(uint64_t scratch = 0);

  const Placement* placement_;
  const Oracle* oracle_;
  SolverSettings settings_;
  Hierarchy hierarchy_;
  std::vector<Link> links_;                         // in the order refinement left them
  std::vector<glm::dvec3> reflectance_, emission_;  // per face, from its material
  // Per element, a bound on how far its descendants' radiosities stray from its own
  // (push-pull's by-product).
  std::vector<float> radiositySpread_;
  std::vector<glm::dvec3> gatherSums_;   // per element, gather's sums in double
  double maxReflectance_ = 0;            // largest reflectance component of any face
  double threshold_ = 0;                 // see solve()
  double brightest_ = 0;                 // the largest radiosity threshold_ follows
  std::vector<ReceiverBudget> budgets_;  // per element, when the oracle asks
  // Refinement's working arrays, kept from pass to pass: whether each link asks, the links of
  // a round, their plans, and the child links they make.
  std::vector<uint8_t> asks_;
  std::vector<uint32_t> pending_;
  std::vector<Refinement> plans_;
  std::vector<Link> children_;
  std::vector<uint8_t> childExists_;
  std::vector<uint32_t> childElements_;
  std::vector<uint32_t> leaves_;  // of the partition, in element order, for GMRES
  OverlayCover overlayCover_;
  FrameSampleMemo frameSamples_;  // used only where keepsFrameSamples()
  PhaseTimes timing_;
  OracleWork work_;
  uint64_t spaceSplits_ = 0, timeSplits_ = 0, pushdowns_ = 0, overlaySplits_ = 0;
  uint64_t iterations_ = 0, passes_ = 0;
  uint64_t peakBytes_ = 0, peakSampleMemoBytes_ = 0;
  bool converged_ = false;
  double lastChange_ = 0;
  Progress progress_;
};

}  // namespace strad

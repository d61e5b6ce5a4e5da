// How long links stay valid across independent per-frame solutions: the experiment of the
// paper's section 3.1 (Table 1 and Figure 2) behind `strad lifetimes` (SPEC section 2).
//
// Definitions:
// - A link's energy at frame k is the power it carries to its receiver, A_r * F * B_s, with F
//   the form factor F_{r <- s}, A_r the receiver's area and B_s the sender's converged radiosity
//   at frame k, B being the mean of the three RGB channels (a luminance-like average).
// - A link is direct when its sender's face emits, indirect otherwise.
// - A link of frame k+1 continues a link of frame k when both join the same receiver and the
//   same sender (face, quadtree level and path of both ends; the frame range is ignored) and
//   its energy is within a relative threshold of the energy at the first frame of the run:
//   |E - E_first| <= threshold * E_first. Comparing to the run's first frame rather than to the
//   previous frame lets a slow drift end a run.
// - A validity run is a maximal sequence of consecutive frames over which a link exists and
//   continues; its length is its number of frames.
// - The histogram gives, for each run length L, the energy carried by the runs of length L,
//   summed over their frames and divided by the animation's frame count: the average power per
//   frame that travels through links valid for L frames. Its entries add up to the mean total
//   link power per frame.
// - The constant fraction (Table 1) of direct (indirect) light is the direct (indirect) energy of
//   the runs spanning every frame over all direct (indirect) energy, summed over all frames.
// - The coherence bound is the number of links summed over frames over the number of runs: how
//   many times fewer links a method computing each run once would compute.
// Two links of one frame between the same pair of elements count as one, with their energies
// added.
//
// Memory is one open run per link of the previous frame plus the histogram: runs are closed as
// frames go by. Open runs are kept in pair order, so that a frame's links (sorted once) are
// matched to them by one merge walk, with no hashing or allocation per link.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "solver/hr/element.h"
#include "solver/scene/scene.h"

namespace strad {

class HierarchicalSolver;

// An element's identity across frame-by-frame solutions: its ElementKey without the frame range.
struct SurfaceKey {
  uint32_t face = 0;
  uint8_t level = 0;
  uint64_t path = 0;
  bool operator==(const SurfaceKey&) const = default;
  auto operator<=>(const SurfaceKey&) const = default;
};

// One link of one frame, as the analysis sees it.
struct FrameLink {
  SurfaceKey receiver, sender;
  double energy = 0;  // A_r * F * mean(B_s), W
  bool direct = false;
};

// The links of a converged one-frame solver as FrameLinks, with their energies at that frame,
// in pair order (receiver, then sender) and each pair once, as addFrame takes them.
std::vector<FrameLink> frameLinksOf(const Scene& scene, const HierarchicalSolver& solver);

// Energy (per frame of the animation) and number of runs for each run length, for direct or
// indirect links.
struct LifetimeHistogram {
  std::map<int, double> energy;  // run length -> sum of run energies / frames
  std::map<int, uint64_t> runs;  // run length -> number of runs
  double totalEnergy = 0;        // summed over all frames (not divided)
  double constantEnergy = 0;     // of the runs spanning every frame, summed over frames
  // constantEnergy / totalEnergy; 0 when there is no energy (totalEnergy says which).
  double constantFraction() const;
};

struct LinkLifetimes {
  int frames = 0;
  double energyThreshold = 0;
  LifetimeHistogram direct, indirect;
  uint64_t linkFrames = 0;  // number of links summed over frames
  uint64_t runs = 0;
  double coherenceBound() const;  // linkFrames / runs; 0 without links (runs is 0)
};

// Feeds frames in order, then finish(). Frames are 0 .. frames-1.
class LinkLifetimeAnalysis {
 public:
  LinkLifetimeAnalysis(int frames, double energyThreshold);

  // The links of the next frame, in any order; links joining the same pair count as one, with
  // their energies added. Links in frameLinksOf's order are read as they are, others copied.
  void addFrame(const std::vector<FrameLink>& links);
  // The bytes of runs addFrame holds at most for a frame of `links` links: those open from the
  // frame before and one more per link. A copy of links out of order is the caller's to count
  // (freed on return, so one at a time over several analyses).
  uint64_t runBytesForFrame(size_t links) const;
  // Closes the runs still open; throws std::logic_error if not every frame was added.
  LinkLifetimes finish();

 private:
  struct OpenRun {
    SurfaceKey receiver, sender;
    int firstFrame = 0;
    double firstEnergy = 0, energySum = 0;
    bool direct = false;
  };

  bool continues(const OpenRun& run, double energy) const;
  void close(const OpenRun& run, int lastFrame);
  void addSortedFrame(const std::vector<FrameLink>& links);

  LinkLifetimes result_;
  int nextFrame_ = 0;
  std::vector<OpenRun> open_;  // the runs that reached the last frame added, in pair order
};

}  // namespace strad

// Hanrahan-style BF refinement over space and time (the paper's section 5.2). At each sampled
// frame: the form factor from the exact point-to-polygon integral, a quadrature over the
// smaller element and a visibility fraction from shadow rays; its spatial error is the spread
// of the point form factors over the receiver plus the uncertainty of a partial visibility.
// Over time: elements that move together have a constant kernel, and where no motion volume
// crosses their shaft, a constant visibility too, so one frame stands for all; otherwise
// frames are sampled and their spread is the temporal error. A link whose elements share one
// frame (every link of the frame-by-frame baseline) takes none of the time machinery. A link
// with a cluster end is estimated as every oracle does (hr/cluster_transfer.h).
#pragma once

#include "solver/accel/occluders.h"
#include "solver/hr/cluster_transfer.h"
#include "solver/hr/frame_sample_memo.h"
#include "solver/hr/oracle.h"
#include "solver/hr/time_fit.h"

namespace strad {

// Where the frames of a link whose shaft moving objects cross are sampled.
enum class TimeSampling {
  // Only among the frames at which a motion volume may enter the shaft, plus one frame
  // standing for all the others ("bf").
  MotionVolumes,
  // Evenly over the frames both elements cover, as the paper did ("bf-uniform").
  Uniform,
};

struct BfOptions {
  std::string name = "bf";
  TimeSampling sampling = TimeSampling::MotionVolumes;
  // Bound the change of visibility over a link's life by motion volumes ("volumes"): where a
  // mover may enter the link's shaft at some frame, the temporal error is at least the whole
  // unoccluded form factor, so a shadow no sample saw is not missed.
  bool boundVisibility = false;
  CompetingSplits competing = CompetingSplits::Pushdown;
};

class BfOracle : public Oracle {
 public:
  BfOracle(const Visibility& visibility, const SolverSettings& settings, BfOptions options = {});
  std::string name() const override { return options_.name; }
  CompetingSplits competingSplits() const override { return options_.competing; }
  bool mayVaryInTime(const Hierarchy& hierarchy, uint32_t receiver, uint32_t sender) const override;
  uint64_t bytes() const override { return occluders_.bytes(); }
  LinkEstimate estimate(const Hierarchy& hierarchy, uint32_t receiver, uint32_t sender,
                        OracleWork& work) const override;

 private:
  struct Pair;  // the two elements of a link, placed on demand
  // The form factor without visibility and its spread over the receiver: the same at every
  // frame for a static pair, so computed once for all its samples.
  struct Unoccluded {
    double formFactor = 0, spread = 0;
  };
  // A static pair's polygons and Unoccluded, computed on the first frame not in the memo.
  struct StaticPolygons {
    bool placed = false;
    Polygon receiver, sender;
    Unoccluded unoccluded;
  };
  Unoccluded unoccludedOf(const Polygon& receiver, const Polygon& sender, OracleWork& work) const;
  // The estimate at a frame: the memo's when the round before made it, computed otherwise.
  FrameSample sampleAt(const Pair& pair, int frame, StaticPolygons& fixed, OracleWork& work) const;
  FrameSample estimateAtFrame(const Pair& pair, const Polygon& receiver, const Polygon& sender,
                              const Unoccluded& unoccluded, int frame, OracleWork& work) const;
  double visibleFraction(const Pair& pair, const Polygon& receiver, const Polygon& sender,
                         int frame, OracleWork& work) const;
  // Calls visit(frame, frames) for each frame of [begin, end) at which to estimate the link,
  // `frames` being those it stands for (their number is its weight).
  template <typename Visit>
  void forEachTimeSample(const Pair& pair, int begin, int end, Visit&& visit) const;
  // The same among the frames at which the pair's elements face each other (elsewhere their
  // form factor is 0); returns the frames at which they do not.
  template <typename Visit>
  FitFrames forEachFacingFrame(const Pair& pair, int begin, int end, Visit&& visit) const;
  // Whether a face may block the link at one frame of [begin, end) and not at another: a
  // motion volume enters the shaft of a static pair, or any face the shaft between the boxes
  // a moving pair sweeps.
  bool visibilityMayChange(const Pair& pair, int begin, int end) const;

  const Visibility* visibility_;
  Occluders occluders_;
  ClusterTransfer clusterTransfer_;
  BfOptions options_;
  int rays_;  // shadow rays per link
  int quadratureOrder_;
  int timeSamples_;
  bool linearTime_;  // the linear time basis: fit a line to the samples (hr/time_fit.h)
};

}  // namespace strad

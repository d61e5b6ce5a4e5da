// The frame sample memo (hr/frame_sample_memo.h) over a solve's rounds of estimates: used only
// where the window has more than one frame, its peak noted at the end of each round.
#pragma once

#include <cstdint>

#include "solver/hr/frame_sample_memo.h"
#include "solver/hr/hierarchy.h"

namespace strad {

class SampleMemoRounds {
 public:
  explicit SampleMemoRounds(const Hierarchy& hierarchy) : hierarchy_(hierarchy) {}

  // The memo estimates use, sized for the worker threads now; none in a one-frame window.
  FrameSampleMemo* forRound();
  // Ends a round of estimates: what its links will resample is kept for the next.
  void endRound();
  void clear() { memo_.clear(); }
  uint64_t bytes() const { return memo_.bytes(); }
  uint64_t peakBytes() const { return peakBytes_; }

 private:
  // Whether estimates keep their frame samples for the next round: where the window has more
  // than one frame.
  bool keepsFrameSamples() const;

  const Hierarchy& hierarchy_;
  FrameSampleMemo memo_;  // used only where keepsFrameSamples()
  uint64_t peakBytes_ = 0;
};

}  // namespace strad

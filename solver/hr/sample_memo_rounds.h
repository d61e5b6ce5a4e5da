// The frame sample memo (hr/frame_sample_memo.h) over a solve's rounds of estimates: used only
// where the window has more than one frame and the budget is not 0, its peak noted at the end
// of each block of estimates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

#include "solver/hr/frame_sample_memo.h"
#include "solver/hr/hierarchy.h"

namespace strad {

class SampleMemoRounds {
 public:
  // `budgetBytes` bounds the entries the memo holds (settings.memoBudgetBytes).
  SampleMemoRounds(const Hierarchy& hierarchy, uint64_t budgetBytes);

  // The memo estimates use, sized for the worker threads now; none in a one-frame window.
  FrameSampleMemo* forRound();
  // Runs body(begin, end) over [0, n) in blocks, each but the last (endRound's) followed by the
  // memo's endBlock(): the whole range in one where the memo is unused, so that nothing waits.
  void inBlocks(size_t n, const std::function<void(size_t, size_t)>& body);
  // Ends a round of estimates: what its links will resample is kept for the next.
  void endRound();
  void clear() { memo_.clear(); }
  uint64_t bytes() const { return memo_.bytes(); }
  uint64_t peakBytes() const { return peakBytes_; }

 private:
  // Whether estimates keep their frame samples for the next round: where the window has more
  // than one frame and the budget is not 0.
  bool keepsFrameSamples() const;

  void notePeak();

  const Hierarchy& hierarchy_;
  uint64_t budgetBytes_;
  FrameSampleMemo memo_;  // used only where keepsFrameSamples()
  uint64_t peakBytes_ = 0;
};

}  // namespace strad

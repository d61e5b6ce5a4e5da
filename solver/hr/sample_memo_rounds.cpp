#include "solver/hr/sample_memo_rounds.h"

#include <algorithm>

namespace strad {

bool SampleMemoRounds::keepsFrameSamples() const {
  // A one-frame window has no time children to find its samples.
  return hierarchy_.window().count() > 1;
}

FrameSampleMemo* SampleMemoRounds::forRound() {
  if (!keepsFrameSamples()) return nullptr;
  memo_.forWorkers();
  return &memo_;
}

void SampleMemoRounds::endRound() {
  if (!keepsFrameSamples()) return;
  // At its largest now: the round before's samples and this round's.
  peakBytes_ = std::max(peakBytes_, memo_.bytes());
  memo_.nextRound();
}

}  // namespace strad

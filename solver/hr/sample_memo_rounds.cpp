#include "solver/hr/sample_memo_rounds.h"

#include <algorithm>

namespace strad {

namespace {

// Estimates per block where the memo is used: the samples of one block in flight are what it may
// hold beyond its budget, and a block is large enough that the wait at its end is small.
constexpr size_t kBlock = 4096;

}  // namespace

SampleMemoRounds::SampleMemoRounds(const Hierarchy& hierarchy, uint64_t budgetBytes)
    : hierarchy_(hierarchy), budgetBytes_(budgetBytes) {
  memo_.setBudget(budgetBytes);
}

bool SampleMemoRounds::keepsFrameSamples() const {
  // A one-frame window has no time children to find its samples; a budget of 0 is no memo.
  return hierarchy_.window().count() > 1 && budgetBytes_ > 0;
}

FrameSampleMemo* SampleMemoRounds::forRound() {
  if (!keepsFrameSamples()) return nullptr;
  memo_.forWorkers();
  return &memo_;
}

void SampleMemoRounds::inBlocks(size_t n, const std::function<void(size_t, size_t)>& body) {
  const size_t block = keepsFrameSamples() ? kBlock : std::max<size_t>(n, 1);
  for (size_t begin = 0; begin < n; begin += block) {
    const size_t end = std::min(n, begin + block);
    body(begin, end);
    if (!keepsFrameSamples() || end == n) continue;
    memo_.endBlock();
    notePeak();
  }
}

void SampleMemoRounds::notePeak() {
  peakBytes_ = std::max(peakBytes_, memo_.bytes());
}

void SampleMemoRounds::endRound() {
  if (!keepsFrameSamples()) return;
  memo_.endBlock();
  // At its largest now: the round before's samples and this round's.
  notePeak();
  memo_.nextRound();
}

}  // namespace strad

#include "solver/hr/frame_sample_memo.h"

#include <algorithm>

#include "solver/util/parallel.h"

namespace strad {

void FrameSampleMemo::forWorkers() {
  if (threads_.size() < size_t(workerSlots())) threads_.resize(size_t(workerSlots()));
}

const FrameSample* FrameSampleMemo::find(const FrameSampleKey& key) const {
  const auto it =
      std::lower_bound(previous_.begin(), previous_.end(), key,
                       [](const Entry& e, const FrameSampleKey& k) { return e.key < k; });
  return it != previous_.end() && it->key == key ? &it->sample : nullptr;
}

void FrameSampleMemo::begin() {
  threads_[size_t(workerIndex())].estimate.clear();
}

void FrameSampleMemo::add(const FrameSampleKey& key, const FrameSample& sample) {
  threads_[size_t(workerIndex())].estimate.push_back({key, sample});
}

void FrameSampleMemo::keep() {
  PerThread& t = threads_[size_t(workerIndex())];
  t.kept.insert(t.kept.end(), t.estimate.begin(), t.estimate.end());
}

void FrameSampleMemo::nextRound() {
  previous_ = std::vector<Entry>();
  size_t kept = 0;
  for (const PerThread& t : threads_) kept += t.kept.size();
  previous_.reserve(kept);
  for (PerThread& t : threads_) {
    previous_.insert(previous_.end(), t.kept.begin(), t.kept.end());
    t.kept = std::vector<Entry>();  // its capacity too: the memo holds one round's samples, not two
  }
  // Equal keys hold equal samples, so which of them stays does not matter.
  const auto byKey = [](const Entry& a, const Entry& b) { return a.key < b.key; };
  std::sort(previous_.begin(), previous_.end(), byKey);
  previous_.erase(std::unique(previous_.begin(), previous_.end(),
                              [](const Entry& a, const Entry& b) { return a.key == b.key; }),
                  previous_.end());
}

void FrameSampleMemo::clear() {
  previous_ = std::vector<Entry>();
  for (PerThread& t : threads_) t = {};
}

uint64_t FrameSampleMemo::bytes() const {
  uint64_t entries = previous_.size();
  for (const PerThread& t : threads_) entries += t.kept.size();
  return entries * sizeof(Entry);
}

}  // namespace strad

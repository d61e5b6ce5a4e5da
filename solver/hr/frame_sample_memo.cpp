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

namespace {

constexpr auto byKey = [](const auto& a, const auto& b) { return a.key < b.key; };
constexpr auto sameKey = [](const auto& a, const auto& b) { return a.key == b.key; };

}  // namespace

void FrameSampleMemo::endBlock() {
  const size_t start = kept_.size();
  for (PerThread& t : threads_) {
    kept_.insert(kept_.end(), t.kept.begin(), t.kept.end());
    t.kept.clear();
  }
  // Equal keys hold equal samples, so which of them stays does not matter.
  std::sort(kept_.begin() + ptrdiff_t(start), kept_.end(), byKey);
  kept_.erase(std::unique(kept_.begin() + ptrdiff_t(start), kept_.end(), sameKey), kept_.end());
  // What the blocks before left of the budget: the block's smallest keys take it.
  const uint64_t held = previous_.size() + start;
  const uint64_t room = budgetEntries_ > held ? budgetEntries_ - held : 0;
  if (kept_.size() - start > room) kept_.resize(start + size_t(room));
}

void FrameSampleMemo::nextRound() {
  // Blocks may keep the same key twice; each is sorted, so a stable merge of them is sorted.
  std::stable_sort(kept_.begin(), kept_.end(), byKey);
  kept_.erase(std::unique(kept_.begin(), kept_.end(), sameKey), kept_.end());
  previous_.swap(kept_);
  kept_ = std::vector<Entry>();  // its capacity too: the memo holds one round's samples, not two
  for (PerThread& t : threads_) t.kept = std::vector<Entry>();
}

void FrameSampleMemo::clear() {
  previous_ = std::vector<Entry>();
  kept_ = std::vector<Entry>();
  for (PerThread& t : threads_) t = {};
}

}  // namespace strad

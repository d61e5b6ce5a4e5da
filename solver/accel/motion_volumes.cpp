#include "solver/accel/motion_volumes.h"

#include <algorithm>
#include <bit>

namespace strad {

MotionVolumes::MotionVolumes(const Placement& placement, FrameWindow window)
    : firstFrame_(window.begin) {
  const Scene& scene = placement.scene();
  const int frames = window.count();
  for (uint32_t o = 0; o < scene.objects.size(); ++o) {
    if (!placement.objectMoves(o)) continue;
    const Object& object = scene.objects[o];
    movers_.push_back({placement.motionGroup(o), object.firstFace, object.faceCount});
    std::vector<std::vector<BoundingBox>> sweep;
    std::vector<BoundingBox> boxes(frames);
    for (int k = 0; k < frames; ++k)
      for (uint32_t f = object.firstFace; f < object.firstFace + object.faceCount; ++f)
        boxes[k].extend(placement.facePolygon(f, window.begin + k));
    sweep.push_back(std::move(boxes));
    for (int width = 2; width <= frames; width *= 2) {
      const auto& half = sweep.back();
      std::vector<BoundingBox> level(frames - width + 1);
      for (int k = 0; k + width <= frames; ++k) {
        level[k] = half[k];
        level[k].extend(half[k + width / 2]);
      }
      sweep.push_back(std::move(level));
    }
    sweeps_.push_back(std::move(sweep));
  }
}

uint64_t MotionVolumes::bytes() const {
  uint64_t boxes = 0;
  for (const auto& sweep : sweeps_)
    for (const auto& level : sweep) boxes += level.size();
  return boxes * sizeof(BoundingBox);
}

BoundingBox MotionVolumes::swept(size_t m, int begin, int end) const {
  const int level = std::bit_width(unsigned(end - begin)) - 1;
  BoundingBox box = sweeps_[m][level][begin - firstFrame_];
  box.extend(sweeps_[m][level][end - firstFrame_ - (1 << level)]);
  return box;
}

void MotionVolumes::framesCrossing(const Shaft& shaft, uint32_t group, int begin, int end,
                                   std::vector<int>& frames) const {
  frames.clear();
  for (size_t m = 0; m < movers_.size(); ++m) {
    if (movers_[m].group == group || shaft.excludes(swept(m, begin, end))) continue;
    for (int k = begin; k < end; ++k)
      if (!shaft.excludes(sweeps_[m][0][k - firstFrame_])) frames.push_back(k);
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
}

}  // namespace strad

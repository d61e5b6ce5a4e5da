#include "solver/accel/occluders.h"

#include <algorithm>
#include <numeric>

namespace strad {

namespace {

constexpr uint32_t kLeafFaces = 4;

BoundingBox boxOf(const Polygon& p) {
  BoundingBox b;
  b.extend(p);
  return b;
}

}  // namespace

Occluders::Occluders(const Placement& placement, FrameWindow window)
    : placement_(&placement), volumes_(placement, window) {
  const Scene& scene = placement.scene();
  for (uint32_t o = 0; o < scene.objects.size(); ++o) {
    if (placement.objectMoves(o)) continue;
    const Object& object = scene.objects[o];
    for (uint32_t f = object.firstFace; f < object.firstFace + object.faceCount; ++f)
      faces_.push_back(f);
  }
  if (!faces_.empty()) build(0, uint32_t(faces_.size()));
  for (uint32_t f : faces_) boxes_.push_back(boxOf(placement.facePolygon(f, 0)));
}

uint64_t Occluders::bytes() const {
  return volumes_.bytes() + faces_.size() * sizeof(uint32_t) + boxes_.size() * sizeof(BoundingBox) +
         nodes_.size() * sizeof(Node);
}

uint32_t Occluders::build(uint32_t first, uint32_t count) {
  const uint32_t index = uint32_t(nodes_.size());
  nodes_.emplace_back();
  BoundingBox box;
  for (uint32_t i = first; i < first + count; ++i)
    box.extend(placement_->facePolygon(faces_[i], 0));
  nodes_[index].box = box;
  if (count <= kLeafFaces) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  // Median split of the centroids along the box's longest axis.
  const Vec3 extent = box.hi - box.lo;
  const int axis =
      extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  const auto centre = [&](uint32_t f) { return placement_->facePolygon(f, 0).centroid()[axis]; };
  const auto begin = faces_.begin() + first, middle = begin + count / 2;
  std::nth_element(begin, middle, begin + count, [&](uint32_t a, uint32_t b) {
    return centre(a) < centre(b) || (centre(a) == centre(b) && a < b);
  });
  build(first, count / 2);
  nodes_[index].right = build(first + count / 2, count - count / 2);
  return index;
}

bool Occluders::staticFaceMayBlock(const Shaft& shaft, uint32_t faceA, uint32_t faceB) const {
  if (nodes_.empty()) return false;
  uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const uint32_t index = stack[--top];
    const Node& node = nodes_[index];
    if (shaft.outsideBox(node.box)) continue;
    if (node.count == 0) {
      stack[top++] = node.right;
      stack[top++] = index + 1;
      continue;
    }
    for (uint32_t i = node.first; i < node.first + node.count; ++i)
      if (faces_[i] != faceA && faces_[i] != faceB && !shaft.excludes(boxes_[i])) return true;
  }
  return false;
}

bool Occluders::mayBlock(const Shaft& shaft, int frame, uint32_t faceA, uint32_t faceB) const {
  if (staticFaceMayBlock(shaft, faceA, faceB)) return true;
  for (size_t m = 0; m < volumes_.movers().size(); ++m) {
    const MotionVolumes::Mover& mover = volumes_.movers()[m];
    if (shaft.excludes(volumes_.swept(m, frame, frame + 1))) continue;
    for (uint32_t f = mover.firstFace; f < mover.firstFace + mover.faceCount; ++f)
      if (f != faceA && f != faceB && !shaft.excludes(boxOf(placement_->facePolygon(f, frame))))
        return true;
  }
  return false;
}

bool Occluders::mayBlockDuring(const Shaft& shaft, int begin, int end, uint32_t faceA,
                               uint32_t faceB) const {
  if (staticFaceMayBlock(shaft, faceA, faceB)) return true;
  for (size_t m = 0; m < volumes_.movers().size(); ++m) {
    const MotionVolumes::Mover& mover = volumes_.movers()[m];
    // A mover that is one of the link's own faces blocks with its other faces.
    const bool own = (faceA >= mover.firstFace && faceA < mover.firstFace + mover.faceCount) ||
                     (faceB >= mover.firstFace && faceB < mover.firstFace + mover.faceCount);
    if (own && mover.faceCount == 1) continue;
    if (!shaft.excludes(volumes_.swept(m, begin, end))) return true;
  }
  return false;
}

}  // namespace strad

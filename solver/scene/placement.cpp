#include "solver/scene/placement.h"

#include <algorithm>
#include <functional>

namespace strad {

Placement::Placement(const Scene& scene) : scene_(&scene) {
  const int frames = scene.animation.frames;
  for (const Object& object : scene.objects) {
    const bool moves = !object.motion.isStatic();
    moves_.push_back(moves);
    std::vector<Pose> poses;
    for (int k = 0; k < (moves ? frames : 1); ++k)
      poses.push_back(object.motion.poseAt(scene.animation.frameTime(k)));
    poses_.push_back(std::move(poses));
  }
  // Group g > 0 is the g-th distinct sampled motion.
  std::vector<uint32_t> representative;  // an object of each moving group
  for (uint32_t o = 0; o < poses_.size(); ++o) {
    uint32_t group = 0;
    if (moves_[o]) {
      auto same = [&](uint32_t other) { return poses_[other] == poses_[o]; };
      auto it = std::find_if(representative.begin(), representative.end(), same);
      if (it == representative.end()) it = representative.insert(representative.end(), o);
      group = uint32_t(it - representative.begin()) + 1;
    }
    groups_.push_back(group);
  }
  for (uint32_t f = 0; f < scene.faces.size(); ++f)
    for (int k = 0; k < (faceMoves(f) ? frames : 1); ++k) bounds_.extend(facePolygon(f, k));
}

uint64_t Placement::estimatedBytes(const Scene& scene) {
  uint64_t moving = 0;
  for (const Object& object : scene.objects) moving += !object.motion.isStatic();
  return moving * uint64_t(scene.animation.frames) * sizeof(Pose);
}

bool Placement::hasRelativeMotion() const {
  return std::adjacent_find(groups_.begin(), groups_.end(), std::not_equal_to<>()) != groups_.end();
}

Vec3 Placement::centre() const {
  return bounds_.lo.x <= bounds_.hi.x ? 0.5 * (bounds_.lo + bounds_.hi) : Vec3(0.0);  // no faces
}

const Pose& Placement::pose(uint32_t object, int frame) const {
  const auto& poses = poses_[object];
  return poses.size() == 1 ? poses[0] : poses[frame];
}

Polygon Placement::facePolygon(uint32_t face, int frame) const {
  const Face& f = scene_->faces[face];
  const Pose& p = pose(f.object, frame);
  Polygon polygon;
  polygon.count = f.vertexCount;
  for (int i = 0; i < f.vertexCount; ++i) polygon.vertices[i] = p.applyToPoint(f.local[i]);
  return polygon;
}

}  // namespace strad

// MotionVolumes against brute force: the frames at which a moving object's box may enter a
// shaft, over any range of frames, and the motion group that is left out.
#include "solver/accel/motion_volumes.h"

#include <catch2/catch.hpp>
#include <random>

#include "solver/scene/scene_builder.h"

using namespace strad;

namespace {

Keyframe at(double time, Vec3 translation, double degrees = 0) {
  return {time, Pose{glm::angleAxis(glm::radians(degrees), Vec3(0, 1, 0)), translation}};
}

// A static floor, a cube that slides along x at y = 1 over 20 frames while turning, and a
// second cube that slides along z at y = 3.
Scene slidingCubes() {
  SceneBuilder b("sliding", 20, 2.0);
  const uint32_t m = b.material("grey", 0.5);
  b.object("floor").quad(m, {-5, 0, -5}, {-5, 0, 5}, {5, 0, 5}, {5, 0, -5});
  b.object("x-cube", Motion({at(0.0, {-4, 1, 0}), at(2.0, {4, 1, 0}, 90)}))
      .box(m, Vec3(-0.25), Vec3(0.25), false);
  b.object("z-cube", Motion({at(0.0, {0, 3, -4}), at(2.0, {0, 3, 4})}))
      .box(m, Vec3(-0.25), Vec3(0.25), false);
  return b.build();
}

// The frames of [begin, end) at which an object outside `group` overlaps the shaft, one frame
// and one face at a time.
std::vector<int> bruteForce(const Placement& placement, const Shaft& shaft, uint32_t group,
                            int begin, int end) {
  std::vector<int> frames;
  const Scene& scene = placement.scene();
  for (int k = begin; k < end; ++k) {
    bool crossed = false;
    for (uint32_t o = 0; o < scene.objects.size(); ++o) {
      if (!placement.objectMoves(o) || placement.motionGroup(o) == group) continue;
      BoundingBox box;
      for (uint32_t f = scene.objects[o].firstFace;
           f < scene.objects[o].firstFace + scene.objects[o].faceCount; ++f)
        box.extend(placement.facePolygon(f, k));
      crossed = crossed || !shaft.excludes(box);
    }
    if (crossed) frames.push_back(k);
  }
  return frames;
}

BoundingBox boxOf(Vec3 lo, Vec3 hi) {
  BoundingBox b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

}  // namespace

TEST_CASE("motion volumes: the frames a mover crosses a shaft, as brute force finds them",
          "[motion-volumes]") {
  const Scene scene = slidingCubes();
  const Placement placement(scene);
  // Over every frame, and over a window of them, whose frames keep their numbers.
  const FrameWindow window = GENERATE(FrameWindow{0, 20}, FrameWindow{5, 17});
  const MotionVolumes volumes(placement, window);
  // Its bytes: two movers, a box per frame at each width 1, 2, 4, ... that fits the window
  // (20 frames: 20 + 19 + 17 + 13 + 5; 12 frames: 12 + 11 + 9 + 5).
  const uint64_t boxes = window.count() == 20 ? 74 : 37;
  CHECK(volumes.bytes() == 2 * boxes * sizeof(BoundingBox));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> where(-4.5, 4.5), size(0.05, 2.0);
  std::uniform_int_distribution<int> frame(window.begin, window.end - 1);
  std::vector<int> frames;
  for (int trial = 0; trial < 500; ++trial) {
    const Vec3 lo(where(rng), where(rng) * 0.6 + 2, where(rng));
    // A shaft between two boxes: their union cut by the planes joining them.
    const Vec3 hi = lo + Vec3(size(rng), size(rng), size(rng));
    const Vec3 far(where(rng), where(rng) * 0.6 + 2, where(rng));
    const Shaft shaft(boxOf(lo, hi), boxOf(far, far + Vec3(0.3)));
    int begin = frame(rng), end = frame(rng) + 1;
    if (begin >= end) std::swap(begin, end);
    if (begin == end) ++end;
    volumes.framesCrossing(shaft, 0, begin, end, frames);
    INFO("trial " << trial << ": frames [" << begin << ", " << end << ")");
    CHECK(frames == bruteForce(placement, shaft, 0, begin, end));
  }
}

TEST_CASE("motion volumes: a shaft on a mover's path, and the mover's own group left out",
          "[motion-volumes]") {
  const Scene scene = slidingCubes();
  const Placement placement(scene);
  const MotionVolumes volumes(placement, {0, placement.frames()});
  // A thin shaft across x = 0 at the x-cube's height, below the z-cube's path: the x-cube
  // (centre x = -4 + 0.4 k, half width at most 0.25 sqrt 2) meets it at frame 10 only.
  const BoundingBox thin = boxOf({-0.01, 0.9, -0.1}, {0.01, 1.1, 0.1});
  const Shaft shaft(thin, thin);
  std::vector<int> frames;
  volumes.framesCrossing(shaft, 0, 0, 20, frames);
  CHECK(frames == std::vector<int>{10});
  volumes.framesCrossing(shaft, placement.motionGroup(1), 0, 20, frames);
  CHECK(frames.empty());
  volumes.framesCrossing(shaft, 0, 12, 20, frames);
  CHECK(frames.empty());
}

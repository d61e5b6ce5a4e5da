#include "solver/accel/visibility.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "solver/scene/scene_builder.h"

using namespace strad;

namespace {

constexpr double kEndOffset = 1e-4;  // the relative offset the header promises at each end

Pose pose(Vec3 translation, double degrees = 0.0, Vec3 axis = Vec3(0, 0, 1)) {
  Pose p;
  p.rotation = glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
  p.translation = translation;
  return p;
}

Motion motion(double t0, Pose a, double t1, Pose b) {
  return Motion({{t0, a}, {t1, b}});
}

// A room of subdivided walls with a static box, a translating box, a rotating square and a
// spinning tetrahedron (triangles); 11 frames over one second, every frame between keyframes.
Scene animatedRoom() {
  SceneBuilder b("animated-room", 11, 1.0);
  const uint32_t m = b.material("grey", 0.5);
  b.object("walls").box(m, Vec3(-2.0), Vec3(2.0), true, 3);
  b.object("crate").box(m, Vec3(0.5, -1.7, 0.3), Vec3(1.2, -1.1, 1.0), false);
  b.object("slider", motion(0.0, pose(Vec3(-1.2, 0.0, 0.0)), 1.0, pose(Vec3(1.2, 0.6, -0.4))))
      .box(m, Vec3(-0.3), Vec3(0.3), false);
  b.object("turner", motion(0.1, pose(Vec3(0.0, 1.0, 0.5), 0.0, Vec3(1, 1, 0)), 0.9,
                            pose(Vec3(0.4, 1.0, 0.5), 150.0, Vec3(1, 1, 0))))
      .square(m, Vec3(0.0), 2, 1.2);
  const Vec3 p0(0.5, 0.0, -0.3), p1(-0.3, 0.5, -0.3), p2(-0.3, -0.5, -0.3), p3(0.0, 0.0, 0.5);
  b.object("spinner",
           motion(0.0, pose(Vec3(0.0, -1.0, -1.0)), 1.0, pose(Vec3(0.0, -0.8, 1.0), 180.0)))
      .triangle(m, p0, p2, p1)
      .triangle(m, p0, p1, p3)
      .triangle(m, p1, p2, p3)
      .triangle(m, p2, p0, p3);
  return b.build();
}

// Ground truth by brute force: does the open segment (the same relative end offsets as the
// header's) cross a face? nullopt when the answer is within rounding of changing: the crossing
// lies near a face's boundary or near an end of the open segment.
std::optional<bool> bruteForceOccluded(const Placement& placement, const Segment& s, int frame) {
  const Vec3 o = s.from, d = s.to - s.from;
  const double tNear = kEndOffset, tFar = 1.0 - kEndOffset, length = glm::length(d);
  bool blocked = false;
  for (uint32_t f = 0; f < placement.scene().faces.size(); ++f) {
    const Polygon poly = placement.facePolygon(f, frame);
    const Vec3 n = poly.normal();
    const double cosine = glm::dot(n, d) / length;
    // Möller-Trumbore over the face's triangles (0, 1, 2) and (0, 2, 3).
    for (int tri = 0; tri + 2 < poly.count; ++tri) {
      const Vec3 v0 = poly.vertices[0], e1 = poly.vertices[tri + 1] - v0,
                 e2 = poly.vertices[tri + 2] - v0;
      const Vec3 p = glm::cross(d, e2);
      const double det = glm::dot(e1, p);
      if (std::abs(det) < 1e-14) continue;
      const Vec3 q = o - v0;
      const double u = glm::dot(q, p) / det;
      const Vec3 r = glm::cross(q, e1);
      const double v = glm::dot(d, r) / det, t = glm::dot(e2, r) / det;
      if (u >= 0 && v >= 0 && u + v <= 1 && t > tNear && t < tFar) blocked = true;
    }
    // Ambiguity: where the segment's line meets the face's plane, how far from its boundary?
    if (std::abs(cosine) < 1e-9) continue;
    const double t = glm::dot(n, poly.vertices[0] - o) / glm::dot(n, d);
    constexpr double kNear = 1e-5;
    if (t < tNear - kNear || t > tFar + kNear) continue;
    const Vec3 x = o + t * d;
    bool inside = true;
    double edgeDistance = std::numeric_limits<double>::infinity();
    for (int i = 0; i < poly.count; ++i) {
      const Vec3 a = poly.vertices[i], e = poly.vertices[(i + 1) % poly.count] - a;
      const double signedDistance = glm::dot(glm::cross(e, x - a), n) / glm::length(e);
      inside = inside && signedDistance >= 0.0;
      edgeDistance = std::min(edgeDistance, std::abs(signedDistance));
    }
    // A grazing segment moves its crossing far along the plane for a small error across it.
    if (edgeDistance < kNear / std::max(std::abs(cosine), 1e-2)) return std::nullopt;
    if (inside && (std::abs(t - tNear) < kNear || std::abs(t - tFar) < kNear)) return std::nullopt;
  }
  return blocked;
}

Vec3 randomPoint(std::mt19937& rng, double extent) {
  std::uniform_real_distribution<double> u(-extent, extent);
  return Vec3(u(rng), u(rng), u(rng));
}

// A point strictly inside a face's world polygon.
Vec3 randomPointOn(const Polygon& poly, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.02, 0.98);
  if (poly.count == 4) {
    const double a = u(rng), b = u(rng);
    return glm::mix(glm::mix(poly.vertices[0], poly.vertices[1], a),
                    glm::mix(poly.vertices[3], poly.vertices[2], a), b);
  }
  double a = u(rng), b = u(rng);
  if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
  return poly.vertices[0] + a * (poly.vertices[1] - poly.vertices[0]) +
         b * (poly.vertices[2] - poly.vertices[0]);
}

const auto kLayouts = {VisibilityLayout::MotionBlur, VisibilityLayout::PerFrame};

// Requires `count` random segments through the room to be blocked at `frame` as brute force
// finds them, where it can tell; counts those compared and those blocked.
struct Agreement {
  int compared = 0, blocked = 0;
};
Agreement requireRandomSegmentsAgree(const Visibility& visibility, const Placement& placement,
                                     std::mt19937& rng, int frame, int count) {
  Agreement agreement;
  for (int i = 0; i < count; ++i) {
    const Segment s{randomPoint(rng, 1.95), randomPoint(rng, 1.95)};
    const std::optional<bool> expected = bruteForceOccluded(placement, s, frame);
    if (!expected) continue;
    ++agreement.compared, agreement.blocked += *expected;
    INFO("frame " << frame << " segment " << i);
    REQUIRE(visibility.occluded(s, frame) == *expected);
  }
  return agreement;
}

}  // namespace

TEST_CASE("Random segments agree with brute force at every tested frame", "[visibility]") {
  const VisibilityLayout layout = GENERATE(values(kLayouts));
  const Scene scene = animatedRoom();
  const Placement placement(scene);
  const Visibility visibility(placement, layout);
  std::mt19937 rng(20240611);
  // First, last, and frames mid-way through the rotations.
  for (int frame : {0, 3, 5, 10}) {
    const auto [compared, blocked] =
        requireRandomSegmentsAgree(visibility, placement, rng, frame, 3000);
    CHECK(compared > 2950);  // few segments are too close to call
    CHECK(blocked > 300);    // the test exercises both answers
    CHECK(blocked < compared - 300);
  }
}

TEST_CASE("A window of frames answers as brute force does, and only at its own frames",
          "[visibility]") {
  const VisibilityLayout layout = GENERATE(values(kLayouts));
  const Scene scene = animatedRoom();
  const Placement placement(scene);
  // Frames 3 to 7 keep their numbers.
  const Visibility visibility(placement, FrameWindow{3, 8}, layout);
  CHECK(visibility.window().begin == 3);
  CHECK(visibility.window().end == 8);
  std::mt19937 rng(11);
  Agreement total;
  for (int frame = 3; frame < 8; ++frame) {
    const Agreement at = requireRandomSegmentsAgree(visibility, placement, rng, frame, 1000);
    total.compared += at.compared, total.blocked += at.blocked;
  }
  CHECK(total.compared > 4900);
  CHECK(total.blocked > 500);
  const Segment s{Vec3(0.1, 0.2, 0.3), Vec3(-0.4, 0.5, 0.6)};
  CHECK_THROWS_AS(visibility.occluded(s, 2), std::out_of_range);
  CHECK_THROWS_AS(visibility.occluded(s, 8), std::out_of_range);
  CHECK_THROWS_AS(Visibility(placement, FrameWindow{5, 5}, layout), std::invalid_argument);
  CHECK_THROWS_AS(Visibility(placement, FrameWindow{0, placement.frames() + 1}, layout),
                  std::invalid_argument);
}

TEST_CASE("Segments between points on faces agree with brute force", "[visibility]") {
  const VisibilityLayout layout = GENERATE(values(kLayouts));
  const Scene scene = animatedRoom();
  const Placement placement(scene);
  const Visibility visibility(placement, layout);
  std::mt19937 rng(7);
  std::uniform_int_distribution<uint32_t> anyFace(0, uint32_t(scene.faces.size() - 1));
  for (int frame : {0, 5, 10}) {
    int compared = 0;
    for (int i = 0; i < 2000; ++i) {
      const uint32_t a = anyFace(rng), b = anyFace(rng);
      if (a == b) continue;
      const Segment s{randomPointOn(placement.facePolygon(a, frame), rng),
                      randomPointOn(placement.facePolygon(b, frame), rng)};
      const std::optional<bool> expected = bruteForceOccluded(placement, s, frame);
      if (!expected) continue;
      ++compared;
      INFO("frame " << frame << " faces " << a << ", " << b);
      REQUIRE(visibility.occluded(s, frame) == *expected);
    }
    CHECK(compared > 1900);
  }
}

TEST_CASE("End points on faces are not blocked by those faces", "[visibility]") {
  const VisibilityLayout layout = GENERATE(values(kLayouts));
  SceneBuilder b("test", 9, 1.0);
  const uint32_t m = b.material("grey", 0.5);
  b.object("floor").square(m, Vec3(0.0), 2, 2.0);  // facing +z
  // A square tumbling above the floor: after rounding to single precision its corners are off
  // the exact plane, which the end offset must absorb.
  b.object("tumbler", motion(0.0, pose(Vec3(0.1, 0.0, 1.0), 180.0, Vec3(1, 0.3, 0)), 1.0,
                             pose(Vec3(-0.2, 0.3, 1.5), 37.0, Vec3(1, 0.3, 0))))
      .square(m, Vec3(0.0), 2, 1.0);
  const Scene scene = b.build();
  const Placement placement(scene);
  const Visibility visibility(placement, layout);
  std::mt19937 rng(3);
  for (int frame = 0; frame < scene.animation.frames; ++frame) {
    const Polygon floor = placement.facePolygon(0, frame),
                  tumbler = placement.facePolygon(1, frame);
    int tested = 0;
    for (int i = 0; i < 300; ++i) {
      const Segment s{randomPointOn(floor, rng), randomPointOn(tumbler, rng)};
      // A segment grazing its end face (here the tumbler seen edge-on) comes closer to that face
      // than single-precision rounding within the end offset; its form-factor kernel is ~0.
      const Vec3 dir = glm::normalize(s.to - s.from);
      if (std::abs(glm::dot(dir, tumbler.normal())) < 1e-2) continue;
      ++tested;
      INFO("frame " << frame << " segment " << i);
      REQUIRE_FALSE(visibility.occluded(s, frame));
      REQUIRE_FALSE(visibility.occluded({s.to, s.from}, frame));
    }
    CHECK(tested > 200);
  }
}

TEST_CASE("A blocker moving between two squares blocks only while between them", "[visibility]") {
  const VisibilityLayout layout = GENERATE(values(kLayouts));
  SceneBuilder b("test", 13, 1.3);  // frame k at k / 10 s: the blocker's centre at x = -3 + 6k / 13
  const uint32_t m = b.material("grey", 0.5);
  b.object("lower").square(m, Vec3(0.0, 0.0, 0.0), 2, 1.0);
  b.object("upper").square(m, Vec3(0.0, 0.0, 2.0), 2, 1.0);
  b.object("blocker", motion(0.0, pose(Vec3(-3.0, 0.0, 0.0)), 1.3, pose(Vec3(3.0, 0.0, 0.0))))
      .square(m, Vec3(0.0, 0.0, 1.0), 2, 1.0);
  const Scene scene = b.build();
  const Placement placement(scene);
  const Visibility visibility(placement, layout);
  // 4 x 4 stratified points on each square; the blocker halfway covers |x - centre| < 0.5.
  std::vector<Segment> segments;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      const Vec3 a(-0.375 + 0.25 * (i % 4), -0.375 + 0.25 * (i / 4), 0.0);
      const Vec3 b(-0.375 + 0.25 * (j % 4), -0.375 + 0.25 * (j / 4), 2.0);
      segments.push_back({a, b});
    }
  for (int frame = 0; frame < 13; ++frame) {
    const double centre = -3.0 + 6.0 * frame / 13.0;
    INFO("frame " << frame);
    CHECK(visibility.occluded({Vec3(0.0), Vec3(0.0, 0.0, 2.0)}, frame) == (std::abs(centre) < 0.5));
    int expectedUnoccluded = 0;
    std::vector<char> expected;
    for (const Segment& s : segments) {
      const double crossing = (s.from.x + s.to.x) / 2.0;
      expected.push_back(std::abs(crossing - centre) < 0.5);
      expectedUnoccluded += !expected.back();
    }
    bool flags[256];
    CHECK(visibility.traceOccluded(segments, frame, flags) == expectedUnoccluded);
    for (size_t i = 0; i < segments.size(); ++i) REQUIRE(flags[i] == bool(expected[i]));
  }
}

TEST_CASE("Packets agree with single rays", "[visibility]") {
  const VisibilityLayout layout = GENERATE(values(kLayouts));
  const Scene scene = animatedRoom();
  const Placement placement(scene);
  const Visibility visibility(placement, layout);
  std::mt19937 rng(11);
  std::vector<Segment> segments;
  for (int i = 0; i < 1003; ++i) {  // not a multiple of the packet size
    const Vec3 a = randomPoint(rng, 1.95);
    segments.push_back({a, i % 97 == 0 ? a : randomPoint(rng, 1.95)});  // some of length 0
  }
  for (int frame = 0; frame < scene.animation.frames; ++frame) {
    std::vector<char> flags(segments.size());
    std::span<bool> out(reinterpret_cast<bool*>(flags.data()), flags.size());
    int unoccluded = 0;
    for (const Segment& s : segments) unoccluded += !visibility.occluded(s, frame);
    REQUIRE(visibility.traceOccluded(segments, frame, out) == unoccluded);
    for (size_t i = 0; i < segments.size(); ++i)
      REQUIRE(out[i] == visibility.occluded(segments[i], frame));
  }
}

TEST_CASE("Queries from several threads agree with one thread", "[visibility]") {
  const Scene scene = animatedRoom();
  const Placement placement(scene);
  const Visibility visibility(placement);
  std::mt19937 rng(5);
  std::vector<Segment> segments;
  for (int i = 0; i < 4000; ++i) segments.push_back({randomPoint(rng, 1.9), randomPoint(rng, 1.9)});
  std::vector<char> serial(segments.size()), parallel(segments.size());
  for (size_t i = 0; i < segments.size(); ++i) serial[i] = visibility.occluded(segments[i], 4);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (size_t i = t; i < segments.size(); i += 4)
        parallel[i] = visibility.occluded(segments[i], 4);
    });
  for (std::thread& thread : threads) thread.join();
  CHECK(serial == parallel);
}

TEST_CASE("Invalid queries are refused, not passed to Embree", "[visibility]") {
  const VisibilityLayout layout = GENERATE(values(kLayouts));
  const Scene scene = animatedRoom();
  const Placement placement(scene);
  const Visibility visibility(placement, layout);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Segment good{Vec3(-1.0), Vec3(1.0)};
  const Segment bad[] = {{Vec3(nan, 0, 0), Vec3(1.0)},
                         {Vec3(0.0), Vec3(0, nan, 0)},
                         {Vec3(0.0), Vec3(0, 0, inf)},
                         {Vec3(-1e300), Vec3(1e300)},  // beyond single precision
                         // Finite floats, but beyond the 1.8e18 Embree asserts rays within.
                         {Vec3(1e19, 0, 0), Vec3(0.0)},
                         {Vec3(0.0), Vec3(0, 0, -2e18)}};
  for (const Segment& s : bad) {
    CHECK_THROWS_AS(visibility.occluded(s, 0), std::invalid_argument);
    const Segment batch[] = {good, s};
    bool flags[2];
    CHECK_THROWS_AS(visibility.traceOccluded(batch, 0, flags), std::invalid_argument);
  }
  CHECK_FALSE(visibility.occluded({Vec3(0.5), Vec3(0.5)}, 0));  // zero length
  CHECK_THROWS_AS(visibility.occluded(good, -1), std::out_of_range);
  CHECK_THROWS_AS(visibility.occluded(good, scene.animation.frames), std::out_of_range);
  bool flag[1];
  CHECK_THROWS_AS(visibility.traceOccluded({&good, 1}, scene.animation.frames, flag),
                  std::out_of_range);
  CHECK_NOTHROW(visibility.occluded(good, scene.animation.frames - 1));
}

TEST_CASE("A static scene answers at every frame", "[visibility]") {
  const VisibilityLayout layout = GENERATE(values(kLayouts));
  SceneBuilder b("test", 4, 1.0);
  const uint32_t m = b.material("grey", 0.5);
  b.object("square").square(m, Vec3(0.0, 0.0, 1.0), 2, 1.0);
  const Scene scene = b.build();
  const Placement placement(scene);
  const Visibility visibility(placement, layout);
  for (int frame = 0; frame < 4; ++frame) {
    CHECK(visibility.occluded({Vec3(0.0), Vec3(0.0, 0.0, 2.0)}, frame));
    CHECK_FALSE(visibility.occluded({Vec3(0.0), Vec3(2.0, 0.0, 2.0)}, frame));
  }
}

TEST_CASE("Motion blur beyond Embree's 129 frames runs as several BVHs, exact at every frame",
          "[visibility]") {
  // 199 frames: two runs (100 and 99 frames); 300 frames: three of 100. Frame k at k / 100 s;
  // the square's centre never at +-0.5.
  for (int frames : {199, 300}) {
    SceneBuilder b("test", frames, frames / 100.0);
    const uint32_t m = b.material("grey", 0.5);
    b.object("square",
             motion(0.0, pose(Vec3(-2.0, 0.0, 0.0)), frames / 100.0, pose(Vec3(2.0, 0.0, 0.0))))
        .square(m, Vec3(0.0, 0.0, 1.0), 2, 1.0);
    const Scene scene = b.build();
    const Placement placement(scene);
    for (const VisibilityLayout layout : kLayouts) {
      const Visibility visibility(placement, layout);
      const Segment axis{Vec3(0.0), Vec3(0.0, 0.0, 2.0)};
      for (int frame = 0; frame < frames; ++frame) {
        const double centre = -2.0 + 4.0 * frame / double(frames);
        INFO(frames << " frames, layout " << int(layout) << ", frame " << frame);
        REQUIRE(visibility.occluded(axis, frame) == (std::abs(centre) < 0.5));
      }
    }
  }
}

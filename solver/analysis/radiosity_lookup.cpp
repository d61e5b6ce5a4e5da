#include "solver/analysis/radiosity_lookup.h"

#include <algorithm>
#include <iterator>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

namespace strad {

namespace {

// A point this close outside a child (in parameter units) still counts as inside it: points on
// a shared edge go to the first child, whichever side rounding put them on.
constexpr double kContainTolerance = 1e-9;
// How far from a corner the points that find the leaves touching it are looked up. Much larger
// than the tolerance, much smaller than any element the solver makes.
constexpr double kCornerProbe = 1e-6;

// Probe directions around a corner, one inside each sector that the element edges through a
// corner can bound: quad elements have edges along u and v; triangle elements also along the
// hypotenuse direction (1, -1).
constexpr Vec2 kQuadProbes[] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
constexpr Vec2 kTriangleProbes[] = {{1, 1}, {-1, 2}, {-2, 1}, {-1, -1}, {1, -2}, {2, -1}};

double cross(const Vec2& a, const Vec2& b) {
  return a.x * b.y - a.y * b.x;
}

// insideDistance(polygon, p) >= -tolerance, without its square roots: the test a lookup makes
// at every level of its descent, most of a render's time.
bool containsWithin(const ParamPolygon& polygon, const Vec2& p, double tolerance) {
  const auto& c = polygon.corners;
  double twiceArea = 0;
  for (int i = 0; i < polygon.count; ++i) twiceArea += cross(c[i], c[(i + 1) % polygon.count]);
  const double orientation = twiceArea < 0 ? -1.0 : 1.0;
  for (int i = 0; i < polygon.count; ++i) {
    const Vec2 edge = c[(i + 1) % polygon.count] - c[i];
    const double side = orientation * cross(edge, p - c[i]);  // the distance times |edge|
    if (side < 0 && side * side > tolerance * tolerance * glm::dot(edge, edge)) return false;
  }
  return true;
}

}  // namespace

double insideDistance(const ParamPolygon& polygon, const Vec2& p) {
  const auto& c = polygon.corners;
  double twiceArea = 0;
  for (int i = 0; i < polygon.count; ++i) twiceArea += cross(c[i], c[(i + 1) % polygon.count]);
  const double orientation = twiceArea < 0 ? -1.0 : 1.0;
  double distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < polygon.count; ++i) {
    const Vec2 edge = c[(i + 1) % polygon.count] - c[i];
    const double length = glm::length(edge);
    if (length == 0) continue;
    distance = std::min(distance, orientation * cross(edge, p - c[i]) / length);
  }
  return distance;
}

namespace {

// The space child nearest a point that rounding put outside all four (the first of equals).
int nearestSpaceChild(const ParamPolygon& domain, const Vec2& uv) {
  int nearest = 0;
  double distance = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < childCount(Split::Space); ++i) {
    const double d = insideDistance(domain.spaceChild(i), uv);
    if (d > distance) distance = d, nearest = i;
  }
  return nearest;
}

}  // namespace

LeafAt RadiosityLookup::leafAt(uint32_t face, const Vec2& uv, int frame) const {
  const Hierarchy& h = *hierarchy_;
  if (face >= h.rootCount())
    throw std::out_of_range("radiosity lookup: no face " + std::to_string(face));
  const FrameWindow window = h.window();
  if (frame < window.begin || frame >= window.end)
    throw std::out_of_range("radiosity lookup: frame " + std::to_string(frame) +
                            " outside the hierarchy's window [" + std::to_string(window.begin) +
                            ", " + std::to_string(window.end) + ")");
  LeafAt leaf{face, ParamPolygon::wholeFace(h.placement().scene().faces[face].vertexCount)};
  while (!h[leaf.element].isLeaf()) {
    const Element& e = h[leaf.element];
    if (e.split == Split::Time) {
      leaf.element = e.firstChild + (frame >= h[e.firstChild].frameEnd ? 1 : 0);
      continue;
    }
    int chosen = -1;
    for (int i = 0; i < childCount(Split::Space) && chosen < 0; ++i)
      if (containsWithin(leaf.domain.spaceChild(i), uv, kContainTolerance)) chosen = i;
    if (chosen < 0) chosen = nearestSpaceChild(leaf.domain, uv);
    leaf.element = e.firstChild + uint32_t(chosen);
    leaf.domain = leaf.domain.spaceChild(chosen);
  }
  return leaf;
}

Rgb RadiosityLookup::valueAt(uint32_t leaf, uint32_t face, const Vec2& uv, int frame) const {
  const Hierarchy& h = *hierarchy_;
  if (time_ == TimeReading::Leaves) return h.radiosityAt(leaf, frame);
  // Each end's jump to the neighbouring leaf, half a frame past the end, is shared halfway:
  // its half is added at the end, fading to nothing at the leaf's centre.
  const FrameSpan span = h[leaf].frames();
  const double half = 0.5 * span.count();
  glm::dvec3 value = h.lineAt(leaf, frame);
  const FrameWindow window = h.window();
  if (span.begin > window.begin) {
    const double t = span.begin - 0.5, fade = 1 - (frame - t) / half;
    const uint32_t before = leafAt(face, uv, span.begin - 1).element;
    if (fade > 0) value += fade * 0.5 * (h.lineAt(before, t) - h.lineAt(leaf, t));
  }
  if (span.end < window.end) {
    const double t = span.end - 0.5, fade = 1 - (t - frame) / half;
    const uint32_t after = leafAt(face, uv, span.end).element;
    if (fade > 0) value += fade * 0.5 * (h.lineAt(after, t) - h.lineAt(leaf, t));
  }
  return glm::max(Rgb(value), Rgb(0.0f));
}

Rgb RadiosityLookup::radiosity(uint32_t face, const Vec2& uv, int frame) const {
  return valueAt(leafAt(face, uv, frame).element, face, uv, frame);
}

Rgb RadiosityLookup::cornerRadiosity(uint32_t face, const Vec2& corner, int frame) const {
  const Hierarchy& h = *hierarchy_;
  const int vertexCount = h.placement().scene().faces[face].vertexCount;
  const ParamPolygon wholeFace = ParamPolygon::wholeFace(vertexCount);
  const std::span<const Vec2> probes = vertexCount == 4 ? std::span<const Vec2>(kQuadProbes)
                                                        : std::span<const Vec2>(kTriangleProbes);
  uint32_t seen[std::size(kTriangleProbes)];
  int seenCount = 0;
  glm::dvec3 sum(0.0);
  double weight = 0;
  for (const Vec2& direction : probes) {
    const Vec2 probe = corner + kCornerProbe * glm::normalize(direction);
    // Probes leaving the face see no leaf of it.
    if (insideDistance(wholeFace, probe) <= 1e-3 * kCornerProbe) continue;
    const LeafAt leaf = leafAt(face, probe, frame);
    if (std::find(seen, seen + seenCount, leaf.element) != seen + seenCount) continue;
    seen[seenCount++] = leaf.element;
    const double area = h.areaOf(face, leaf.domain);
    sum += area * glm::dvec3(valueAt(leaf.element, face, probe, frame));
    weight += area;
  }
  if (weight > 0) return Rgb(sum / weight);
  return radiosity(face, corner, frame);
}

Rgb RadiosityLookup::smoothRadiosity(uint32_t face, const Vec2& uv, int frame) const {
  const LeafAt leaf = leafAt(face, uv, frame);
  const auto& c = leaf.domain.corners;
  Rgb corner[4];
  for (int i = 0; i < leaf.domain.count; ++i) corner[i] = cornerRadiosity(face, c[i], frame);
  if (leaf.domain.count == 4) {
    // Quad elements are axis-aligned rectangles in the face's parameter square, corners
    // counter-clockwise from (u0, v0).
    const float s = float(std::clamp((uv.x - c[0].x) / (c[1].x - c[0].x), 0.0, 1.0));
    const float t = float(std::clamp((uv.y - c[0].y) / (c[3].y - c[0].y), 0.0, 1.0));
    return (1 - s) * (1 - t) * corner[0] + s * (1 - t) * corner[1] + s * t * corner[2] +
           (1 - s) * t * corner[3];
  }
  // Barycentric weights in the element triangle (which may be an inverted centre child).
  const Vec2 e1 = c[1] - c[0], e2 = c[2] - c[0], d = uv - c[0];
  const double det = cross(e1, e2);
  double b1 = std::max(cross(d, e2) / det, 0.0), b2 = std::max(cross(e1, d) / det, 0.0);
  double b0 = std::max(1 - b1 - b2, 0.0);
  const double total = b0 + b1 + b2;
  b0 /= total, b1 /= total, b2 /= total;
  return float(b0) * corner[0] + float(b1) * corner[1] + float(b2) * corner[2];
}

}  // namespace strad

#include "solver/hr/hierarchy.h"

#include <limits>
#include <stdexcept>

namespace strad {

ParamPolygon ParamPolygon::wholeFace(int vertexCount) {
  ParamPolygon p;
  p.count = vertexCount;
  if (vertexCount == 4)
    p.corners = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  else
    p.corners = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(0, 0)};
  return p;
}

ParamPolygon ParamPolygon::spaceChild(int index) const {
  const auto& c = corners;
  const auto mid = [](const Vec2& a, const Vec2& b) { return 0.5 * (a + b); };
  ParamPolygon child;
  child.count = count;
  if (count == 4) {
    const Vec2 centre = 0.25 * (c[0] + c[1] + c[2] + c[3]);
    const Vec2 m01 = mid(c[0], c[1]), m12 = mid(c[1], c[2]), m23 = mid(c[2], c[3]),
               m30 = mid(c[3], c[0]);
    // Each child keeps the parent's counter-clockwise order.
    switch (index) {
      case 0:
        child.corners = {c[0], m01, centre, m30};
        break;
      case 1:
        child.corners = {m01, c[1], m12, centre};
        break;
      case 2:
        child.corners = {centre, m12, c[2], m23};
        break;
      default:
        child.corners = {m30, centre, m23, c[3]};
        break;
    }
  } else {
    const Vec2 m01 = mid(c[0], c[1]), m12 = mid(c[1], c[2]), m20 = mid(c[2], c[0]);
    switch (index) {
      case 0:
        child.corners = {c[0], m01, m20, Vec2(0)};
        break;
      case 1:
        child.corners = {m01, c[1], m12, Vec2(0)};
        break;
      case 2:
        child.corners = {m20, m12, c[2], Vec2(0)};
        break;
      default:
        child.corners = {m12, m20, m01, Vec2(0)};
        break;  // the inverted centre
    }
  }
  return child;
}

static Vec3 mapPoint(const Polygon& face, const Vec2& uv) {
  const auto& v = face.vertices;
  if (face.count == 4) return bilinear(v, uv);
  return v[0] + uv.x * (v[1] - v[0]) + uv.y * (v[2] - v[0]);
}

Polygon ParamPolygon::mapOnto(const Polygon& face) const {
  Polygon p;
  p.count = count;
  for (int i = 0; i < count; ++i) p.vertices[i] = mapPoint(face, corners[i]);
  return p;
}

Hierarchy::Hierarchy(const Placement& placement, FrameWindow window, TimeBasis basis,
                     Clustering clustering)
    : placement_(&placement),
      window_(window),
      // One frame has no slope: the constant basis is the linear one there.
      basis_(window.count() > 1 ? basis : TimeBasis::Constant),
      rootCount_(uint32_t(placement.scene().faces.size())) {
  static_assert(kMaxFrames <= std::numeric_limits<decltype(Element::frameEnd)>::max());
  if (window.begin < 0 || window.end > placement.frames() || window.count() < 1 ||
      window.end > kMaxFrames)
    throw std::out_of_range("frame window outside the animation");
  Element root;
  root.frameBegin = uint16_t(window.begin);
  root.frameEnd = uint16_t(window.end);
  elements_.assign(rootCount_, root);
  if (hasSlopes()) slopes_.assign(rootCount_, Rgb(0.0f));
  for (uint32_t f = 0; f < rootCount_; ++f) jacobians_.push_back(areaJacobian(localFace(f)));
  if (clustering == Clustering::Off) return;
  std::vector<double> faceAreas(rootCount_);
  for (uint32_t f = 0; f < rootCount_; ++f)
    faceAreas[f] = areaOf(f, ParamPolygon::wholeFace(placement.scene().faces[f].vertexCount));
  clusters_ = ClusterTree(placement, window.begin, window.end, faceAreas, rootCount_);
  Element cluster = root;
  cluster.split = Split::Cluster;
  elements_.resize(rootCount_ + clusters_.size(), cluster);
  if (hasSlopes()) slopes_.resize(elements_.size(), Rgb(0.0f));
}

Hierarchy::AreaJacobian Hierarchy::areaJacobian(const Polygon& face) {
  // The bilinear map's area element |dx/du x dx/dv| on a planar quad, at the four corners of
  // the parameter square: it is bilinear in (u, v) in between. A triangle's is constant.
  const auto& v = face.vertices;
  const Vec3 n = face.normal();
  if (face.count == 3) {
    const double twice = glm::dot(n, glm::cross(v[1] - v[0], v[2] - v[0]));
    return {{twice, twice, twice, twice}};
  }
  const Vec3 du0 = v[1] - v[0], du1 = v[2] - v[3], dv0 = v[3] - v[0], dv1 = v[2] - v[1];
  return {{glm::dot(n, glm::cross(du0, dv0)), glm::dot(n, glm::cross(du0, dv1)),
           glm::dot(n, glm::cross(du1, dv1)), glm::dot(n, glm::cross(du1, dv0))}};
}

Rgb Hierarchy::radiosityAt(uint32_t e, int frame) const {
  const Element& el = elements_[e];
  if (!hasSlopes()) return el.radiosity;
  // A line through light that changes faster than the oracle saw can dip below 0 at an end
  // frame; no radiosity is negative.
  return glm::max(el.radiosity + float(frame - el.frames().centre()) * slopes_[e], Rgb(0.0f));
}

uint32_t Hierarchy::faceOf(uint32_t e) const {
  if (isCluster(e)) throw std::logic_error("the face of a cluster");
  while (elements_[e].parent != kNoElement) e = elements_[e].parent;
  return e;
}

namespace {

// The child indices of the space splits from the root down to e, and the face.
struct SpacePath {
  uint32_t face = 0;
  int levels = 0;
  uint8_t child[Hierarchy::kMaxSpaceLevels];
};

SpacePath spacePathOf(const std::vector<Element>& elements, uint32_t e) {
  SpacePath path;
  uint8_t reversed[Hierarchy::kMaxSpaceLevels];
  int n = 0;
  for (uint32_t p = elements[e].parent; p != kNoElement; e = p, p = elements[p].parent)
    if (elements[e].isOverlay())
      reversed[n++] = elements[e].overlayQuadrant;
    else if (elements[p].split == Split::Space)
      reversed[n++] = uint8_t(e - elements[p].firstChild);
  path.face = e;
  path.levels = n;
  for (int i = 0; i < n; ++i) path.child[i] = reversed[n - 1 - i];
  return path;
}

}  // namespace

ElementLocation Hierarchy::locate(uint32_t e) const {
  if (isCluster(e)) throw std::logic_error("the location of a cluster");
  const SpacePath path = spacePathOf(elements_, e);
  ElementLocation where;
  ElementKey& key = where.key;
  key.face = path.face;
  key.level = uint8_t(path.levels);
  for (int i = 0; i < path.levels && i < 32; ++i) key.path = (key.path << 2) | path.child[i];
  key.frameBegin = elements_[e].frameBegin;
  key.frameEnd = elements_[e].frameEnd;
  where.domain = ParamPolygon::wholeFace(placement_->scene().faces[path.face].vertexCount);
  for (int i = 0; i < path.levels; ++i) where.domain = where.domain.spaceChild(path.child[i]);
  return where;
}

uint32_t Hierarchy::timeRootOf(uint32_t e) const {
  // An overlay's parent is split in time, but the overlay is a quadrant of it.
  while (!elements_[e].isOverlay() && elements_[e].parent != kNoElement &&
         elements_[elements_[e].parent].split == Split::Time)
    e = elements_[e].parent;
  return e;
}

ParamPolygon Hierarchy::domainOf(uint32_t e) const {
  return locate(e).domain;
}

ElementKey Hierarchy::keyOf(uint32_t e) const {
  if (isCluster(e))
    return {kClusterKeyFace, 0, e - rootCount_, elements_[e].frameBegin, elements_[e].frameEnd};
  return locate(e).key;
}

Polygon Hierarchy::polygonAt(uint32_t e, int frame) const {
  return domainOf(e).mapOnto(placement_->facePolygon(faceOf(e), frame));
}

Polygon Hierarchy::localFace(uint32_t face) const {
  const Face& f = placement_->scene().faces[face];
  Polygon p;
  p.count = f.vertexCount;
  for (int i = 0; i < f.vertexCount; ++i) p.vertices[i] = f.local[i];
  return p;
}

double Hierarchy::areaOf(uint32_t face, const ParamPolygon& domain) const {
  // The area element averaged over the domain: for a rectangle of the parameter square, the
  // bilinear area element's value at its centre; for a triangle, the constant one.
  const auto& c = domain.corners;
  const int n = domain.count;
  Vec2 centre(0.0);
  double twiceParamArea = 0;
  for (int i = 0; i < n; ++i) {
    centre += c[i] / double(n);
    const Vec2& a = c[i];
    const Vec2& b = c[(i + 1) % n];
    twiceParamArea += a.x * b.y - a.y * b.x;
  }
  const std::array<double, 4>& j = jacobians_[face].corners;
  const double areaElement =
      n == 3 ? j[0]
             : (1 - centre.x) * (1 - centre.y) * j[0] + centre.x * (1 - centre.y) * j[1] +
                   centre.x * centre.y * j[2] + (1 - centre.x) * centre.y * j[3];
  return areaElement * 0.5 * std::abs(twiceParamArea);
}

double Hierarchy::areaOf(uint32_t e) const {
  if (isCluster(e)) return clusters_.node(e).area;
  const ElementLocation where = locate(e);
  return areaOf(where.key.face, where.domain);
}

uint32_t Hierarchy::appendChildren(uint32_t e, Split split, int count) {
  if (!elements_[e].isLeaf()) throw std::logic_error("splitting an element that is split");
  const uint32_t first = uint32_t(elements_.size());
  Element child = elements_[e];
  child.parent = e;
  child.firstChild = kNoElement;
  for (int i = 0; i < count; ++i) {
    if (child.isOverlay()) child.overlayQuadrant = uint8_t(i);
    elements_.push_back(child);
    if (hasSlopes()) slopes_.push_back(slopes_[e]);
  }
  elements_[e].split = split;
  elements_[e].firstChild = first;
  return first;
}

uint32_t Hierarchy::splitInSpace(uint32_t e) {
  return appendChildren(e, Split::Space, 4);
}

uint32_t Hierarchy::splitInTime(uint32_t e) {
  const Element parent = elements_[e];
  if (parent.frameCount() < 2) throw std::logic_error("time split of a single frame");
  if (parent.isOverlay()) throw std::logic_error("time split of an overlay");
  const uint32_t first = appendChildren(e, Split::Time, 2);
  const uint16_t middle = uint16_t(parent.frameBegin + (parent.frameCount() + 1) / 2);
  elements_[first].frameEnd = middle;
  elements_[first + 1].frameBegin = middle;
  // Each half starts with the parent's line restricted to its frames.
  for (uint32_t c = first; hasSlopes() && c < first + 2; ++c)
    elements_[c].radiosity +=
        float(elements_[c].frames().centre() - parent.frames().centre()) * slopes_[e];
  return first;
}

uint32_t Hierarchy::overlaysOf(uint32_t e) {
  if (elements_[e].split != Split::Time || elements_[e].isOverlay())
    throw std::logic_error("overlays of an element not split in time");
  const auto [it, made] = overlays_.try_emplace(e, uint32_t(elements_.size()));
  if (!made) return it->second;
  Element overlay = elements_[e];
  overlay.parent = e;
  overlay.firstChild = kNoElement;
  overlay.split = Split::None;
  for (int i = 0; i < 4; ++i) {
    overlay.overlayQuadrant = uint8_t(i);
    elements_.push_back(overlay);
    if (hasSlopes()) slopes_.push_back(slopes_[e]);
  }
  return it->second;
}

}  // namespace strad

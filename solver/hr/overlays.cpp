#include "solver/hr/overlays.h"

#include <algorithm>
#include <stdexcept>

#include "solver/hr/radiosity_line.h"

namespace strad {

namespace {

// Where an overlay lies: its anchor in the partition and the quadrants down to it, root first.
struct OverlayPath {
  uint32_t anchor = kNoElement;
  std::vector<uint8_t> quadrants;
};

OverlayPath pathOf(const Hierarchy& h, uint32_t overlay) {
  OverlayPath path;
  uint32_t e = overlay;
  for (; h[e].isOverlay(); e = h[e].parent) path.quadrants.push_back(h[e].overlayQuadrant);
  std::reverse(path.quadrants.begin(), path.quadrants.end());
  path.anchor = e;
  return path;
}

// Walks the partition from the anchor down to the overlay's domain along every time path:
// reached(x) for each element with the domain, coarser(x) for each leaf above it, which
// returns whether to go on into x (it may have split x in space).
template <typename H, typename Reached, typename Coarser>
void walkToDomain(H& h, const OverlayPath& path, Reached&& reached, Coarser&& coarser) {
  const auto visit = [&](auto&& self, uint32_t x, size_t depth) -> void {
    if (depth == path.quadrants.size()) return reached(x);
    if (h[x].isLeaf() && !coarser(x)) return;
    if (h[x].split == Split::Space)
      return self(self, h[x].firstChild + path.quadrants[depth], depth + 1);
    for (uint32_t c = 0; c < 2; ++c) self(self, h[x].firstChild + c, depth);
  };
  visit(visit, path.anchor, 0);
}

}  // namespace

uint64_t coverInPartition(Hierarchy& h, uint32_t overlay) {
  uint64_t splits = 0;
  walkToDomain(
      h, pathOf(h, overlay), [](uint32_t) {},
      [&](uint32_t x) {
        h.splitInSpace(x);
        ++splits;
        return true;
      });
  return splits;
}

std::array<uint32_t, 2> timeHalvesOf(Hierarchy& h, uint32_t overlay) {
  const OverlayPath path = pathOf(h, overlay);
  const size_t n = path.quadrants.size();
  std::array<uint32_t, 2> halves{};
  for (uint32_t t = 0; t < 2; ++t) {
    uint32_t x = h[path.anchor].firstChild + t;
    size_t depth = 0;
    while (depth < n && h[x].split == Split::Space) x = h[x].firstChild + path.quadrants[depth++];
    if (depth < n) {
      // A time split above the domain: the half is an overlay of it.
      if (h[x].split != Split::Time) throw std::logic_error("an overlay's domain left uncovered");
      x = h.overlaysOf(x) + path.quadrants[depth++];
      for (; depth < n; ++depth) {
        if (h[x].isLeaf()) h.splitInSpace(x);
        x = h[x].firstChild + path.quadrants[depth];
      }
    }
    halves[t] = x;
  }
  return halves;
}

void OverlayCover::rebuild(const Hierarchy& h) {
  overlays_.clear();
  start_.assign(1, 0);
  covered_.clear();
  for (uint32_t e = 0; e < h.size(); ++e) {
    if (!h[e].isOverlay()) continue;
    const double area = h.areaOf(e);
    walkToDomain(
        h, pathOf(h, e),
        [&](uint32_t x) {
          covered_.push_back({x, 1.0f});
        },
        [&](uint32_t x) {
          // A leaf coarser than the domain (an overlay no link reaches): its share of it.
          covered_.push_back({x, float(area / h.areaOf(x))});
          return false;
        });
    overlays_.push_back(e);
    start_.push_back(uint32_t(covered_.size()));
  }
}

void OverlayCover::scatter(const Hierarchy& h, std::vector<glm::dvec3>& gathered,
                           std::vector<glm::dvec3>& slopes) const {
  for (size_t i = 0; i < overlays_.size(); ++i) {
    const glm::dvec3 light = gathered[overlays_[i]];
    const glm::dvec3 slope = slopes.empty() ? glm::dvec3(0.0) : slopes[overlays_[i]];
    const double centre = h[overlays_[i]].frames().centre();
    for (uint32_t c = start_[i]; c < start_[i + 1]; ++c) {
      const uint32_t x = covered_[c].element;
      const double share = covered_[c].share;
      if (slopes.empty()) {
        gathered[x] += share * light;
        continue;
      }
      gathered[x] += share * (light + (h[x].frames().centre() - centre) * slope);
      slopes[x] += share * slope;
    }
  }
}

void OverlayCover::pull(Hierarchy& h) const {
  for (size_t i = 0; i < overlays_.size(); ++i) {
    const uint32_t o = overlays_[i];
    if (h.hasSlopes()) {
      TimeProjection projection(h[o].frames());
      for (uint32_t c = start_[i]; c < start_[i + 1]; ++c) {
        const uint32_t x = covered_[c].element;
        projection.add(h.line(x), h[x].frames());
      }
      h.setLine(o, projection.line());
      continue;
    }
    glm::dvec3 sum(0.0);
    double frames = 0;
    for (uint32_t c = start_[i]; c < start_[i + 1]; ++c) {
      const Element& x = h[covered_[c].element];
      sum += double(x.frameCount()) * glm::dvec3(x.radiosity);
      frames += x.frameCount();
    }
    h[o].radiosity = Rgb(sum / frames);
  }
}

void OverlayCover::spread(const Hierarchy& h, std::vector<float>& spread) const {
  for (size_t i = 0; i < overlays_.size(); ++i) {
    const uint32_t o = overlays_[i];
    const RadiosityLine b = h.line(o);
    float stray = 0.0f;
    for (uint32_t c = start_[i]; c < start_[i + 1]; ++c) {
      const uint32_t x = covered_[c].element;
      const float off = h.hasSlopes()
                            ? float(lineDeviation(h.line(x), h[x].frames(), b, h[o].frames()))
                            : maxAbs(h[x].radiosity - b.mean);
      stray = std::max(stray, off + spread[x]);
    }
    spread[o] = stray;
  }
}

uint64_t OverlayCover::bytes() const {
  return (overlays_.size() + start_.size()) * sizeof(uint32_t) + covered_.size() * sizeof(Covered);
}

}  // namespace strad

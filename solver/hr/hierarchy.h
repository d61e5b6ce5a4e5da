// The element hierarchy over a window of frames: one root per input face, quadtree children in
// space and binary children in time, stored in one pool; with clustering, the clusters of a
// tree over the faces (hr/cluster_tree.h) right after the roots. Geometry is derived on demand from
// the face, the element's path of space splits and the placement at a frame.
#pragma once

#include <unordered_map>
#include <vector>

#include "solver/hr/cluster_tree.h"
#include "solver/hr/clustering.h"
#include "solver/hr/element.h"
#include "solver/hr/hierarchy_bytes.h"
#include "solver/hr/radiosity_line.h"
#include "solver/scene/frame_window.h"
#include "solver/scene/placement.h"

namespace strad {

// A piece of a face in the face's parameter space: (u, v) in the unit square for quads
// (bilinear map of the four vertices), barycentric (u, v) for triangles (v0 + u e1 + v e2).
struct ParamPolygon {
  std::array<Vec2, 4> corners{};
  int count = 0;

  static ParamPolygon wholeFace(int vertexCount);
  // The four quadtree children: corners and edge midpoints (and the centre for quads).
  ParamPolygon spaceChild(int index) const;
  // Maps the corners onto a face polygon (world or local space).
  Polygon mapOnto(const Polygon& face) const;
};

// Where an element is: its key and its piece of the face's parameter space.
struct ElementLocation {
  ElementKey key;
  ParamPolygon domain;
};

class Hierarchy {
 public:
  Hierarchy(const Placement& placement, FrameWindow window, TimeBasis basis = TimeBasis::Constant,
            Clustering clustering = Clustering::Off);

  // Space splits from a face's root to any element: far beyond any min area (4^-64 of the face).
  static constexpr int kMaxSpaceLevels = 64;

  const Placement& placement() const { return *placement_; }
  FrameWindow window() const { return window_; }
  uint32_t rootCount() const { return rootCount_; }  // roots are elements [0, faces)
  // The clusters above the roots (empty without clustering), elements from rootCount().
  const ClusterTree& clusters() const { return clusters_; }
  bool isCluster(uint32_t e) const { return clusters_.holds(e); }
  uint32_t size() const { return uint32_t(elements_.size()); }
  const Element& operator[](uint32_t e) const { return elements_[e]; }
  Element& operator[](uint32_t e) { return elements_[e]; }

  // Under the linear time basis each element's radiosity is a line over its frames: its mean
  // (Element::radiosity) and a slope per frame, held beside the elements (none under the
  // constant basis, where the slope is 0).
  bool hasSlopes() const { return basis_ == TimeBasis::Linear; }
  Rgb slope(uint32_t e) const { return hasSlopes() ? slopes_[e] : Rgb(0.0f); }
  void setSlope(uint32_t e, const Rgb& slope) { slopes_[e] = slope; }
  RadiosityLine line(uint32_t e) const { return {elements_[e].radiosity, slope(e)}; }
  // Sets the mean, and the slope where the hierarchy holds slopes.
  void setLine(uint32_t e, const RadiosityLine& line) {
    elements_[e].radiosity = line.mean;
    if (hasSlopes()) slopes_[e] = line.slope;
  }
  // The line at any time, frames apart included, unclamped: where two lines meet or jump.
  glm::dvec3 lineAt(uint32_t e, double time) const {
    return glm::dvec3(elements_[e].radiosity) +
           (time - elements_[e].frames().centre()) * glm::dvec3(slope(e));
  }
  // The radiosity at a frame of the element's range: mean + slope (frame - centre), and never
  // below 0.
  Rgb radiosityAt(uint32_t e, int frame) const;

  // An element's face; std::logic_error for a cluster, which has many.
  uint32_t faceOf(uint32_t e) const;
  // One walk up the parent chain finds both the key and the domain (not of a cluster).
  ElementLocation locate(uint32_t e) const;
  ParamPolygon domainOf(uint32_t e) const;
  // A cluster's key has face kClusterKeyFace and its number in the tree as path.
  ElementKey keyOf(uint32_t e) const;
  static constexpr uint32_t kClusterKeyFace = ~0u;
  // The highest ancestor of e reached through time splits alone (e itself when its parent is
  // not split in time): e and it cover the same piece of surface.
  uint32_t timeRootOf(uint32_t e) const;
  // The element's world polygon at a frame of its time range.
  Polygon polygonAt(uint32_t e, int frame) const;
  // Area is invariant under rigid motion: computed exactly from the face's local vertices (a
  // cluster's: its faces').
  double areaOf(uint32_t e) const;
  double areaOf(uint32_t face, const ParamPolygon& domain) const;

  // Splits a leaf; returns its first child. Children start with the parent's radiosity over
  // their frames. An overlay's space children are overlays; an overlay is never split in time.
  uint32_t splitInSpace(uint32_t e);
  uint32_t splitInTime(uint32_t e);
  // The first of the four overlays of a time-split element (element.h), made on first use.
  uint32_t overlaysOf(uint32_t e);

  // Adds the accounted bytes (the pool's spare capacity shows in the peak RSS only): the
  // elements, their slopes, the overlays' index and the cluster tree.
  void addBytes(HierarchyBytes& bytes) const {
    bytes.elements += elements_.size() * sizeof(Element);
    bytes.elementSlopes += slopes_.size() * sizeof(Rgb);
    bytes.overlays += overlays_.size() * 2 * sizeof(uint32_t);
    bytes.clusterTree += clusters_.bytes();
  }
  uint64_t bytes() const {
    HierarchyBytes b;
    addBytes(b);
    return b.total();
  }

 private:
  // A face's area element at the four corners of its parameter square (bilinear between).
  struct AreaJacobian {
    std::array<double, 4> corners;
  };
  static AreaJacobian areaJacobian(const Polygon& face);
  Polygon localFace(uint32_t face) const;
  uint32_t appendChildren(uint32_t e, Split split, int count);

  const Placement* placement_;
  FrameWindow window_;
  TimeBasis basis_;
  uint32_t rootCount_;
  std::vector<AreaJacobian> jacobians_;  // per face
  std::vector<Element> elements_;
  std::vector<Rgb> slopes_;  // per element under the linear basis, empty otherwise
  std::unordered_map<uint32_t, uint32_t> overlays_;  // time-split element -> its first overlay
  ClusterTree clusters_;
};

}  // namespace strad

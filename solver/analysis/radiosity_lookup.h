// The solution at a point of a surface: the leaf of the hierarchy that holds a face's parameter
// point at a frame, and its radiosity, constant per leaf or interpolated between leaves.
#pragma once

#include <cstdint>

#include "solver/hr/hierarchy.h"

namespace strad {

// Which element holds a point, with the piece of the face it covers.
struct LeafAt {
  uint32_t element = kNoElement;
  ParamPolygon domain;
};

// How a point's value at a frame is read from its time leaf: the leaf's own (its line, or its
// mean under the constant basis), or continuous in time, each leaf's line bent at its ends
// towards its neighbours' so that they meet halfway between the frames either side of the
// boundary (docs/formulation.md 8.6). Leaves are what the solver computed, and what errors,
// flicker and temporal_jump read; the continuous reading is for watching an animation.
enum class TimeReading { Leaves, Continuous };

class RadiosityLookup {
 public:
  explicit RadiosityLookup(const Hierarchy& hierarchy, TimeReading time = TimeReading::Leaves)
      : hierarchy_(&hierarchy), time_(time) {}

  // Descends from the face's root through the time child holding `frame` and the space child
  // holding `uv` (the first that does, within a small tolerance, so points on shared edges are
  // answered deterministically; the nearest child when rounding put the point outside all).
  // Throws std::out_of_range when the frame is outside the hierarchy's window or the face
  // does not exist.
  LeafAt leafAt(uint32_t face, const Vec2& uv, int frame) const;

  // The leaf's radiosity at the frame: constant over each element's surface, as the solution
  // defines it (and over its frames under the constant time basis), read as TimeReading says.
  Rgb radiosity(uint32_t face, const Vec2& uv, int frame) const;

  // Interpolated across the face: each corner of the leaf holding `uv` takes the area-weighted
  // mean radiosity of the leaves of the same face touching that corner (found by looking up
  // points just around it), and the point interpolates the corner values (bilinearly on quads,
  // barycentrically on triangles). Continuous where leaves meet corner to corner; a large
  // leaf's edge next to smaller ones (a T-junction) can still show a small step. Faces are not
  // blended with their neighbours.
  Rgb smoothRadiosity(uint32_t face, const Vec2& uv, int frame) const;

 private:
  Rgb cornerRadiosity(uint32_t face, const Vec2& corner, int frame) const;
  // The value of the leaf that holds (face, uv) at `frame`, read as time_ says.
  Rgb valueAt(uint32_t leaf, uint32_t face, const Vec2& uv, int frame) const;

  const Hierarchy* hierarchy_;
  TimeReading time_;
};

// How far inside the convex parameter polygon a point is: the smallest signed distance to its
// edges, positive inside, whichever way the corners turn.
double insideDistance(const ParamPolygon& polygon, const Vec2& p);

}  // namespace strad

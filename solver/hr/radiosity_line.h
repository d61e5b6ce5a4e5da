// An element's radiosity over its frames under the linear time basis: a mean and a slope per
// frame (docs/formulation.md, section 8.3). Push-pull moves lines down the hierarchy by
// restriction and up by projection; overlays relay them the same way. Under the constant basis
// the slope is 0 throughout and these are the constant basis's own operations.
#pragma once

#include "solver/hr/time_basis.h"
#include "solver/util/geometry.h"

namespace strad {

struct RadiosityLine {
  Rgb mean{0.0f}, slope{0.0f};
};

// The line over `to`, a part of `from`: the same values at the same frames.
inline RadiosityLine restrictTo(const RadiosityLine& line, FrameSpan from, FrameSpan to) {
  return {line.mean + float(to.centre() - from.centre()) * line.slope, line.slope};
}

// The largest channel of |a(k) - b(k)| over a's frames, b's line held over b's: a line's
// difference is largest at an end frame.
inline double lineDeviation(const RadiosityLine& a, FrameSpan aSpan, const RadiosityLine& b,
                            FrameSpan bSpan) {
  const RadiosityLine bOnA = restrictTo(b, bSpan, aSpan);
  return maxComponent(glm::abs(glm::dvec3(a.mean - bOnA.mean)) +
                      aSpan.halfWidth() * glm::abs(glm::dvec3(a.slope - bOnA.slope)));
}

// The projection onto a span's line of lines that tile it in time: it keeps their frame sum and
// their frame-weighted sum, sum_k B(k) and sum_k k B(k).
class TimeProjection {
 public:
  explicit TimeProjection(FrameSpan span) : span_(span) {}
  void add(const RadiosityLine& part, FrameSpan partSpan) {
    const double n = partSpan.count();
    const glm::dvec3 mean(part.mean);
    sum_ += n * mean;
    moment_ += n * (partSpan.centre() - span_.centre()) * mean +
               partSpan.slopeNorm() * glm::dvec3(part.slope);
  }
  RadiosityLine line() const {
    const double s = span_.slopeNorm();
    return {Rgb(sum_ / double(span_.count())), s > 0 ? Rgb(moment_ / s) : Rgb(0.0f)};
  }

 private:
  FrameSpan span_;
  glm::dvec3 sum_{0.0}, moment_{0.0};
};

}  // namespace strad

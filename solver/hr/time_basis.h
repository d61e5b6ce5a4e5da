// The time basis of an element's radiosity (docs/formulation.md, section 8; --time-basis):
// constant over its frames (the paper's Haar basis), or linear in the frame number. The linear
// basis holds a mean and a slope, the discrete Legendre polynomials of degrees 0 and 1 over the
// element's frames; this is their arithmetic over frame ranges, derived from the ranges where
// used and never stored.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace strad {

enum class TimeBasis { Constant, Linear };

// The contract's names: "constant" and "linear".
const char* timeBasisName(TimeBasis basis);
std::optional<TimeBasis> timeBasisNamed(std::string_view name);
std::vector<std::string> timeBasisNames();

// A range of whole frames [begin, end).
struct FrameSpan {
  int begin = 0, end = 1;
  int count() const { return end - begin; }
  // c = (begin + end - 1) / 2, the mean frame: phi1(k) = k - c is orthogonal to 1 over the span.
  double centre() const { return 0.5 * (begin + end - 1); }
  // S = sum over the span of (k - c)^2 = n (n^2 - 1) / 12; 0 for one frame.
  double slopeNorm() const {
    const double n = count();
    return n * (n * n - 1) / 12;
  }
  // How far the end frames lie from the centre, (n - 1) / 2: a line deviates most there.
  double halfWidth() const { return 0.5 * (count() - 1); }
  bool holds(int k) const { return k >= begin && k < end; }
};

// The frames both spans cover (empty, count() <= 0, when they do not overlap).
FrameSpan overlapOf(FrameSpan a, FrameSpan b);

// The projections of a link's light over its receiver's frames, per unit of the sender's mean
// and slope: with K the frames both cover and G(k) = g0 + g1 (k - c_K) the form factor at
// frame k on K (0 off it), m00 = sum_K G, m01 = sum_K G (k - c_sender), m10 = sum_K G (k -
// c_receiver), m11 = sum_K G (k - c_receiver)(k - c_sender), in closed form.
struct LinkMoments {
  double m00 = 0, m01 = 0, m10 = 0, m11 = 0;
};
LinkMoments linkMoments(FrameSpan receiver, FrameSpan sender, double g0, double g1);

// The largest difference, over the receiver's frames, between the light h(k) = G(k) on K (0 off
// it) and h's projection onto the receiver's mean and slope: what a line over the receiver
// cannot hold of a linear form factor that lives on part of its frames. 0 when K is the
// receiver's span.
double projectionDefect(FrameSpan receiver, FrameSpan overlap, double g0, double g1);

}  // namespace strad

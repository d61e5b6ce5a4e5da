// The line through a link's form factor samples over the frames its ends share, for the linear
// time basis (docs/formulation.md 8.2): a weighted least-squares fit of G(k) = g0 + g1 (k - c)
// and the largest residual it leaves, which stands for the link's error over time (8.5).
#pragma once

#include <vector>

namespace strad {

// The frames one sample's value stands for in the fit: their number (its weight) and the sums
// of k and k^2 over them, with the first and last of them (a line's largest residual over a set
// of frames is at one of those).
struct FitFrames {
  double weight = 0, sumK = 0, sumKK = 0;
  int first = 0, last = 0;
  // One frame standing for `weight` frames, at its own frame number (a sample of a stratum).
  static FitFrames at(int k, double weight) { return {weight, weight * k, weight * k * k, k, k}; }
  // Every frame of [begin, end) but the sorted `excluded` ones, each at its own frame number.
  static FitFrames allBut(int begin, int end, const std::vector<int>& excluded);
};

class TimeFit {
 public:
  struct Line {
    double atCentre = 0, slope = 0;  // g0, the value at the centre c, and g1 per frame
  };
  void clear() { entries_.clear(); }
  void add(double value, const FitFrames& frames) {
    if (frames.weight > 0) entries_.push_back({value, frames});
  }
  // The weighted least-squares line; its slope is 0 when the frames are all one.
  Line fit(double centre) const;
  // The largest |value - line(k)| over every frame of every sample (0 with at most 2 distinct
  // frames, which the line passes through).
  double largestResidual(const Line& line, double centre) const;

 private:
  struct Entry {
    double value;
    FitFrames frames;
  };
  std::vector<Entry> entries_;
};

}  // namespace strad

#include "solver/hr/time_fit.h"

#include <algorithm>
#include <cmath>

namespace strad {

FitFrames FitFrames::allBut(int begin, int end, const std::vector<int>& excluded) {
  // The range's sums in closed form, less the excluded frames'.
  const double n = end - begin, first = begin, last = end - 1;
  FitFrames f{n, n * (first + last) / 2,
              (last * (last + 1) * (2 * last + 1) - (first - 1) * first * (2 * first - 1)) / 6,
              begin, end - 1};
  for (int k : excluded) f.weight -= 1, f.sumK -= k, f.sumKK -= double(k) * k;
  // The first and last frames not excluded (excluded is sorted).
  for (auto it = excluded.begin(); it != excluded.end() && *it == f.first; ++it) ++f.first;
  for (auto it = excluded.rbegin(); it != excluded.rend() && *it == f.last; ++it) --f.last;
  return f;
}

TimeFit::Line TimeFit::fit(double centre) const {
  double w = 0, sk = 0, sv = 0;
  for (const Entry& e : entries_) {
    w += e.frames.weight;
    sk += e.frames.sumK;
    sv += e.frames.weight * e.value;
  }
  if (!(w > 0)) return {};
  const double kbar = sk / w, vbar = sv / w;
  // Centred sums: sum w (k - kbar)^2 and sum w (k - kbar)(v - vbar), each entry's value being
  // the same at all its frames.
  double sxx = 0, sxy = 0;
  for (const Entry& e : entries_) {
    const FitFrames& f = e.frames;
    sxx += f.sumKK - 2 * kbar * f.sumK + kbar * kbar * f.weight;
    sxy += (e.value - vbar) * (f.sumK - kbar * f.weight);
  }
  // Rounding leaves sxx a little off 0 when every frame is the same one.
  const double slope = sxx > 1e-9 * w ? sxy / sxx : 0.0;
  return {vbar + slope * (centre - kbar), slope};
}

double TimeFit::largestResidual(const Line& line, double centre) const {
  double largest = 0;
  for (const Entry& e : entries_)
    for (int k : {e.frames.first, e.frames.last})
      largest = std::max(largest, std::abs(e.value - line.atCentre - line.slope * (k - centre)));
  return largest;
}

}  // namespace strad

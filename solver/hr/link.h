// A link carries light from a sender element to a receiver element whose time ranges overlap.
#pragma once

#include <cstdint>

namespace strad {

struct Link {
  uint32_t receiver = 0;
  uint32_t sender = 0;
  // F_{receiver <- sender}: (1 / (A_r n_r)) * sum over the frames both cover of the integral
  // of the kernel times visibility over both elements (docs/formulation.md).
  float formFactor = 0.0f;
  // The oracle's estimate of the form factor's error times the receiver's largest reflectance:
  // times the sender's radiosity, the error it makes in the receiver's radiosity, which decides
  // whether the link is refined. Negative when the error is mostly over time (a refinement
  // then splits in time); zero once no end may be split.
  float error = 0.0f;

  // A link with no light and nothing to refine is not kept.
  bool carriesAnything() const { return formFactor > 0 || error != 0; }
  double errorMagnitude() const { return error < 0 ? -double(error) : double(error); }
  bool errorIsTemporal() const { return error < 0; }
  static float signedError(double magnitude, bool temporal) {
    return float(temporal ? -magnitude : magnitude);
  }
};

// A link as refinement makes it, with the slope of its form factor per frame over the frames
// its ends share (the linear time basis's g1, docs/formulation.md 8.2; 0 under the constant
// basis, which does not keep it).
struct MadeLink {
  Link link;
  float formFactorSlope = 0.0f;
};

}  // namespace strad

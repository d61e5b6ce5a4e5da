#include "solver/hr/bf_oracle.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "solver/hr/form_factor.h"
#include "solver/util/sampling.h"
#include "solver/util/timer.h"

namespace strad {

namespace {

// Frames per time sample, at most, for pairs that do not move together.
constexpr int kMovingFramesPerSample = 8;
// Shadow ray end points are lifted this fraction of the ray's length off their surfaces.
constexpr double kSurfaceLift = 1e-4;
// A line's largest miss over all the frames, against its largest residual at the samples: up
// to 1.7x for a step, 1.25x for a parabola (docs/formulation.md 8.10). 2 bounds both, and puts
// the linear basis on the constant one's footing, whose range is up to twice its own largest
// residual about the mean.
constexpr double kResidualToMiss = 2.0;

uint64_t keySeed(const ElementKey& k) {
  uint64_t h = hashCombine(k.face, k.level);
  return hashCombine(h, k.path);
}

// Centroids further apart than four times the sum of the bounding radii.
bool wellSeparated(const Polygon& a, const Polygon& b) {
  const double reach = 4 * (a.boundingRadius() + b.boundingRadius());
  const Vec3 d = a.centroid() - b.centroid();
  return glm::dot(d, d) > reach * reach;
}

}  // namespace

// The receiver and sender of a link: their faces, domains and polygons at a frame.
struct BfOracle::Pair {
  const Placement& placement;
  ElementLocation receiver, sender;
  uint64_t seed;
  bool bothStatic;                          // then the polygons are the same at every frame
  uint32_t receiverSurface, senderSurface;  // their time roots, which name them in the memo

  Pair(const Hierarchy& h, uint32_t r, uint32_t s)
      : placement(h.placement()),
        receiver(h.locate(r)),
        sender(h.locate(s)),
        // The same element pair draws the same rays at every frame and in every solve.
        seed(hashCombine(keySeed(receiver.key), keySeed(sender.key))),
        bothStatic(placement.faceMotionGroup(receiver.key.face) == 0 &&
                   placement.faceMotionGroup(sender.key.face) == 0),
        receiverSurface(h.timeRootOf(r)),
        senderSurface(h.timeRootOf(s)) {}
  Polygon receiverAt(int k) const {
    return receiver.domain.mapOnto(placement.facePolygon(receiver.key.face, k));
  }
  Polygon senderAt(int k) const {
    return sender.domain.mapOnto(placement.facePolygon(sender.key.face, k));
  }
};

BfOracle::BfOracle(const Visibility& visibility, const SolverSettings& settings, BfOptions options)
    : visibility_(&visibility),
      occluders_(visibility.placement(), visibility.window()),
      clusterTransfer_(visibility, settings),
      options_(std::move(options)),
      rays_(std::clamp(settings.raysPerLink, 1, kSobolPoints)),
      quadratureOrder_(settings.quadratureOrder),
      timeSamples_(std::max(2, settings.timeSamples)),
      linearTime_(settings.timeBasis.value() == TimeBasis::Linear) {}

double BfOracle::visibleFraction(const Pair& pair, const Polygon& receiver, const Polygon& sender,
                                 int frame, OracleWork& work) const {
  const uint64_t start = ticks();
  // Nothing in the shaft between them: every segment is clear, no ray needed.
  if (!occluders_.mayBlock(Shaft(receiver, sender), frame, pair.receiver.key.face,
                           pair.sender.key.face)) {
    work.visibilityTicks += ticks() - start;
    ++work.clearShafts;
    return 1.0;
  }
  const Vec3 nr = receiver.normal(), ns = sender.normal();
  PointPair points[kSobolPoints];
  sobolPairs(pair.seed, rays_, points);
  Segment segments[kSobolPoints];
  int valid = 0;
  for (int i = 0; i < rays_; ++i) {
    const Vec3 x = pointOnPolygon(receiver, points[i].first);
    const Vec3 y = pointOnPolygon(sender, points[i].second);
    const Vec3 d = y - x;
    // Only rays along which light can pass carry information about this link's visibility.
    if (!(glm::dot(d, nr) > 0 && glm::dot(d, ns) < 0)) continue;
    // End points lifted off their surfaces: a grazing ray would otherwise meet its own end
    // face in single precision, well before the segment's relative end offset.
    const double lift = kSurfaceLift * glm::length(d);
    segments[valid++] = {x + lift * nr, y + lift * ns};
  }
  if (valid == 0) return 1.0;
  bool occluded[kSobolPoints];
  const int visible =
      visibility_->traceOccluded({segments, size_t(valid)}, frame, {occluded, size_t(valid)});
  work.visibilityTicks += ticks() - start;
  work.rays += uint64_t(valid);
  return double(visible) / valid;
}

BfOracle::Unoccluded BfOracle::unoccludedOf(const Polygon& receiver, const Polygon& sender,
                                            OracleWork& work) const {
  const uint64_t start = ticks();
  // Well apart (relative to their sizes) the integrand is smooth enough for a rule of one
  // order less. Close up, the rule runs over the smaller polygon: a fixed rule over a large
  // receiver fails next to a small sender, so that case goes through reciprocity, and its
  // spread over the receiver is sampled apart.
  const int order =
      wellSeparated(receiver, sender) ? std::max(1, quadratureOrder_ - 1) : quadratureOrder_;
  Unoccluded u;
  if (sender.area() < receiver.area()) {
    u.formFactor = adaptivePolygonToPolygonFormFactor(receiver, sender, order, 0);
    u.spread = pointFormFactorSpread(receiver, sender);
  } else {
    const ReceiverIntegral integral = integrateOverReceiver(receiver, sender, order);
    u.formFactor = integral.formFactor;
    u.spread = integral.spread;
  }
  work.formFactorTicks += ticks() - start;
  work.formFactors += 1;
  return u;
}

FrameSample BfOracle::sampleAt(const Pair& pair, int frame, StaticPolygons& fixed,
                               OracleWork& work) const {
  const FrameSampleKey key{pair.receiverSurface, pair.senderSurface, uint32_t(frame)};
  const FrameSample* found = work.memo ? work.memo->find(key) : nullptr;
  FrameSample s;
  if (found) {
    ++work.reusedSamples;
    s = *found;
  } else if (pair.bothStatic) {
    if (!fixed.placed) {
      fixed.receiver = pair.receiverAt(frame);
      fixed.sender = pair.senderAt(frame);
      fixed.unoccluded = unoccludedOf(fixed.receiver, fixed.sender, work);
      fixed.placed = true;
    }
    s = estimateAtFrame(pair, fixed.receiver, fixed.sender, fixed.unoccluded, frame, work);
  } else {
    const Polygon receiver = pair.receiverAt(frame), sender = pair.senderAt(frame);
    s = estimateAtFrame(pair, receiver, sender, unoccludedOf(receiver, sender, work), frame, work);
  }
  // Found or computed, for this link's own time children.
  if (work.memo) work.memo->add(key, s);
  return s;
}

FrameSample BfOracle::estimateAtFrame(const Pair& pair, const Polygon& receiver,
                                      const Polygon& sender, const Unoccluded& u, int frame,
                                      OracleWork& work) const {
  const double unoccluded = u.formFactor, spread = u.spread;
  if (unoccluded <= 0 && spread <= 0) return {};
  const double v = visibleFraction(pair, receiver, sender, frame, work);
  // A partly visible link may hide a shadow boundary: its uncertainty is greatest at v = 1/2.
  const double visibilityError = unoccluded * 2.0 * std::sqrt(v * (1.0 - v));
  return {unoccluded * v, spread * v + visibilityError, unoccluded};
}

// `count` of the indices [0, n), each with the number of indices it stands for (all of them,
// each for itself, when n <= count). Without ends: the middles of `count` equal strata (the
// midpoint rule), for a mean. With ends: evenly from the first index to the last, each standing
// for the indices nearest to it, for a line, which is read at the end frames and is then
// checked there.
template <typename Visit>
void evenlySpaced(int n, int count, bool withEnds, Visit&& visit) {
  if (n <= count) {
    for (int i = 0; i < n; ++i) visit(i, 1.0);
    return;
  }
  if (!withEnds) {
    for (int j = 0; j < count; ++j)
      visit(int((int64_t(2 * j + 1) * n) / (2 * count)), double(n) / count);
    return;
  }
  const auto at = [&](int j) {
    return int((int64_t(j) * (n - 1) * 2 + (count - 1)) / (2 * (count - 1)));
  };
  int from = 0;
  for (int j = 0; j < count; ++j) {
    const int to = j + 1 < count ? (at(j) + at(j + 1)) / 2 + 1 : n;
    visit(at(j), double(to - from));
    from = to;
  }
}

template <typename Visit>
void BfOracle::forEachTimeSample(const Pair& pair, int begin, int end, Visit&& visit) const {
  const int all = end - begin;
  // Elements moving together have a constant kernel; when both are static, a shaft that no
  // motion volume enters means a constant visibility too, and one frame stands for all. (A
  // pair moving together through static geometry is sampled: its shaft moves.)
  if (pair.bothStatic) {
    thread_local std::vector<int> crossing;
    occluders_.volumes().framesCrossing(Shaft(pair.receiverAt(begin), pair.senderAt(begin)), 0,
                                        begin, end, crossing);
    const int crossed = int(crossing.size());
    if (crossed == 0) {
      visit(begin, FitFrames::allBut(begin, end, crossing));
      return;
    }
    if (options_.sampling == TimeSampling::MotionVolumes) {
      evenlySpaced(crossed, timeSamples_, linearTime_, [&](int i, double weight) {
        visit(crossing[i], FitFrames::at(crossing[i], weight));
      });
      // The first frame nothing crosses stands for all such frames.
      for (int k = begin, i = 0; k < end && crossed < all; ++k) {
        if (i < crossed && crossing[i] == k) {
          ++i;
          continue;
        }
        visit(k, FitFrames::allBut(begin, end, crossing));
        break;
      }
      return;
    }
  }
  // A moving pair's kernel changes along the whole range: one sample per kMovingFramesPerSample
  // frames at the least keeps the average over a long life accurate.
  const int count = std::max(timeSamples_, all / kMovingFramesPerSample);
  evenlySpaced(all, count, linearTime_,
               [&](int i, double weight) { visit(begin + i, FitFrames::at(begin + i, weight)); });
}

bool BfOracle::visibilityMayChange(const Pair& pair, int begin, int end) const {
  if (pair.bothStatic) {
    thread_local std::vector<int> crossing;
    occluders_.volumes().framesCrossing(Shaft(pair.receiverAt(begin), pair.senderAt(begin)), 0,
                                        begin, end, crossing);
    return !crossing.empty();
  }
  // The boxes the two elements sweep over the range, and the shaft between them.
  BoundingBox receiverBox, senderBox;
  for (int k = begin; k < end; ++k) {
    receiverBox.extend(pair.receiverAt(k));
    senderBox.extend(pair.senderAt(k));
  }
  return occluders_.mayBlockDuring(Shaft(receiverBox, senderBox), begin, end,
                                   pair.receiver.key.face, pair.sender.key.face);
}

template <typename Visit>
FitFrames BfOracle::forEachFacingFrame(const Pair& pair, int begin, int end, Visit&& visit) const {
  thread_local std::vector<int> facing;
  facing.clear();
  for (int k = begin; k < end; ++k)
    if (faceEachOther(pair.receiverAt(k), pair.senderAt(k))) facing.push_back(k);
  const int n = int(facing.size());
  const int count = std::max(timeSamples_, n / kMovingFramesPerSample);
  if (n > 0)
    evenlySpaced(n, count, linearTime_,
                 [&](int i, double weight) { visit(facing[i], FitFrames::at(facing[i], weight)); });
  return FitFrames::allBut(begin, end, facing);
}

bool BfOracle::mayVaryInTime(const Hierarchy& hierarchy, uint32_t receiver, uint32_t sender) const {
  // As forEachTimeSample: a static pair whose shaft no motion volume enters is the same at
  // every frame.
  const Pair pair(hierarchy, receiver, sender);
  if (!pair.bothStatic) return true;
  const int begin = std::max(hierarchy[receiver].frameBegin, hierarchy[sender].frameBegin),
            end = std::min(hierarchy[receiver].frameEnd, hierarchy[sender].frameEnd);
  return visibilityMayChange(pair, begin, end);
}

LinkEstimate BfOracle::estimate(const Hierarchy& hierarchy, uint32_t receiver, uint32_t sender,
                                OracleWork& work) const {
  if (hierarchy.isCluster(receiver) || hierarchy.isCluster(sender))
    return clusterTransfer_.estimate(hierarchy, receiver, sender, work);
  const Element& r = hierarchy[receiver];
  const Element& s = hierarchy[sender];
  const Pair pair(hierarchy, receiver, sender);
  const FrameSpan shared = overlapOf(r.frames(), s.frames());
  const int begin = shared.begin, end = shared.end;
  LinkEstimate total;
  double lo = 1, hi = 0, sum = 0, unoccluded = 0;
  int samples = 0;
  StaticPolygons fixed;
  thread_local TimeFit fit;
  fit.clear();
  const int overlap = end - begin;
  const bool fitLine = linearTime_ && overlap > 1;
  const auto sample = [&](int k, const FitFrames& frames) {
    const FrameSample e = sampleAt(pair, k, fixed, work);
    sum += frames.weight * e.formFactor;
    total.spaceError = std::max(total.spaceError, e.spaceError);
    lo = std::min(lo, e.formFactor);
    hi = std::max(hi, e.formFactor);
    unoccluded = std::max(unoccluded, e.unoccluded);
    ++samples;
    // Only a line needs the samples kept: one shared frame has its value.
    if (fitLine) fit.add(e.formFactor, frames);
  };
  // One shared frame (the frame-by-frame baseline's every link) needs no sampling in time.
  if (overlap == 1) {
    sample(begin, FitFrames::at(begin, 1.0));
  } else {
    forEachTimeSample(pair, begin, end, sample);
    // A moving pair's samples may all fall where it faces away while it faces itself at other
    // frames: then its light is there, and the samples go where the pair faces.
    if (!pair.bothStatic && hi <= 0 && samples < overlap) {
      lo = 1, hi = 0, sum = 0, samples = 0;
      fit.clear();
      const FitFrames away = forEachFacingFrame(pair, begin, end, sample);
      if (fitLine) fit.add(0.0, away);
      if (samples > 0 && samples < overlap) lo = 0;  // the pair faces away at some frame
    }
  }
  // F_rs = (1 / n_r) sum over the frames both cover; a one-frame receiver divides by one.
  total.formFactor = sum / r.frameCount();
  total.timeError = samples > 1 ? hi - lo : 0.0;
  // Under the linear basis the form factor is the fitted line's, and the error over time what
  // the line leaves (docs/formulation.md 8.5).
  TimeFit::Line line{sum, 0.0};  // one shared frame: its value
  if (fitLine) {
    line = fit.fit(shared.centre());
    total.formFactor = overlap * line.atCentre / r.frameCount();
    total.formFactorSlope = line.slope;
    total.timeError = kResidualToMiss * fit.largestResidual(line, shared.centre());
  }
  // Bounded by motion volumes: where one may enter the link's shaft, a blocker could take all
  // of the unoccluded form factor at frames no sample saw, beside the spread over space. The
  // sum exceeds the error over space, so the link splits in time first, until the frames a
  // volume crosses are apart from those it does not.
  if (options_.boundVisibility && overlap > 1 && visibilityMayChange(pair, begin, end))
    total.timeError = std::max(total.timeError, unoccluded) + total.spaceError;
  // A receiver that outlives the sender spreads what it gathers over frames the sender does
  // not exist in: that share of the light is misplaced in time. A line over the receiver's
  // frames holds part of it: what it cannot hold is the projection's defect.
  if (overlap < r.frameCount()) {
    if (linearTime_)
      total.timeError += projectionDefect(r.frames(), shared, line.atCentre, line.slope);
    else
      total.timeError =
          std::max(total.timeError, sum / overlap * (1.0 - double(overlap) / r.frameCount()));
  }
  return total;
}

}  // namespace strad

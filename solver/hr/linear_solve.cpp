#include "solver/hr/linear_solve.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/hr/link_transport.h"
#include "solver/util/gmres.h"
#include "solver/util/parallel.h"
#include "solver/util/timer.h"

namespace strad {

namespace {

// GMRES's Krylov basis size: its vectors hold every leaf's radiosity.
constexpr int kGmresRestart = 8;

}  // namespace

LinearSolve::LinearSolve(SolveState& state, PhaseTimes& timing) : state_(state), timing_(timing) {}

void LinearSolve::gather() {
  // In link order, one thread: every receiver's sum has a fixed order whatever the threads,
  // and the links need no grouping (at about 3 ns a link, this is a small part of a solve).
  // The sums are kept in double: a receiver of a thousand links would otherwise round its
  // gathered light by about 1e-6, above what convergence at high reflectance needs.
  Hierarchy& hierarchy = state_.hierarchy;
  gatherSums_.assign(hierarchy.size(), glm::dvec3(0.0));
  for (const Link& link : state_.links)
    gatherSums_[link.receiver] += transportedLight(link, hierarchy);
  state_.overlayCover.scatter(gatherSums_);
  parallelFor(hierarchy.size(),
              [&](size_t e) { hierarchy[uint32_t(e)].gathered = Rgb(gatherSums_[e]); });
}

Rgb LinearSolve::pushPull(uint32_t e, uint32_t face, const ParamPolygon& domain, const Rgb& down,
                          bool emit, double& maxChange) {
  Hierarchy& hierarchy = state_.hierarchy;
  Element& el = hierarchy[e];
  const Rgb total = down + Rgb(state_.reflectance[face]) * el.gathered;
  Rgb b;
  if (el.isLeaf()) {
    b = emit ? Rgb(state_.emission[face]) + total : total;
    maxChange = std::max(maxChange, double(maxAbs(b - el.radiosity)));
    state_.radiositySpread[e] = 0.0f;
  } else if (el.split == Split::Space) {
    glm::dvec3 sum(0.0);
    double area = 0;
    for (int c = 0; c < 4; ++c) {
      const ParamPolygon child = domain.spaceChild(c);
      const double a = hierarchy.areaOf(face, child);
      sum += a * glm::dvec3(pushPull(el.firstChild + c, face, child, total, emit, maxChange));
      area += a;
    }
    b = Rgb(sum / area);
  } else {
    glm::dvec3 sum(0.0);
    for (int c = 0; c < 2; ++c) {
      const uint32_t child = el.firstChild + c;
      sum += double(hierarchy[child].frameCount()) *
             glm::dvec3(pushPull(child, face, domain, total, emit, maxChange));
    }
    b = Rgb(sum / double(el.frameCount()));
  }
  if (!el.isLeaf()) {
    // A bound on how far any descendant strays: symmetric subdivisions can hide a bright
    // spot from the children's means.
    float spread = 0.0f;
    for (int c = 0; c < childCount(el.split); ++c) {
      const uint32_t child = el.firstChild + c;
      spread =
          std::max(spread, maxAbs(hierarchy[child].radiosity - b) + state_.radiositySpread[child]);
    }
    state_.radiositySpread[e] = spread;
  }
  hierarchy[e].radiosity = b;
  return b;
}

double LinearSolve::pushPull(bool emit) {
  Hierarchy& hierarchy = state_.hierarchy;
  const Scene& scene = state_.scene();
  state_.radiositySpread.resize(hierarchy.size());
  std::vector<double> faceChange(hierarchy.rootCount(), 0.0);
  parallelFor(
      hierarchy.rootCount(),
      [&](size_t f) {
        pushPull(uint32_t(f), uint32_t(f), ParamPolygon::wholeFace(scene.faces[f].vertexCount),
                 Rgb(0.0f), emit, faceChange[f]);
      },
      1);
  state_.overlayCover.pull(hierarchy);
  state_.overlayCover.spread(hierarchy, state_.radiositySpread);
  double largest = 0;
  for (double change : faceChange) largest = std::max(largest, change);
  return largest;
}

Rgb LinearSolve::pull(uint32_t e, uint32_t face, const ParamPolygon& domain) {
  Hierarchy& hierarchy = state_.hierarchy;
  Element& el = hierarchy[e];
  if (el.isLeaf()) return el.radiosity;
  glm::dvec3 sum(0.0);
  double weight = 0;
  for (int c = 0; c < childCount(el.split); ++c) {
    const uint32_t child = el.firstChild + c;
    const bool space = el.split == Split::Space;
    const ParamPolygon childDomain = space ? domain.spaceChild(c) : domain;
    const double w =
        space ? hierarchy.areaOf(face, childDomain) : double(hierarchy[child].frameCount());
    sum += w * glm::dvec3(pull(child, face, childDomain));
    weight += w;
  }
  el.radiosity = Rgb(sum / weight);
  return el.radiosity;
}

void LinearSolve::collectLeaves() {
  const Hierarchy& hierarchy = state_.hierarchy;
  leaves_.clear();
  for (uint32_t e = 0; e < hierarchy.size(); ++e)
    if (hierarchy[e].isLeaf() && !hierarchy[e].isOverlay()) leaves_.push_back(e);
}

void LinearSolve::setLeaves(const std::vector<double>& x) {
  Hierarchy& hierarchy = state_.hierarchy;
  for (size_t i = 0; i < leaves_.size(); ++i)
    hierarchy[leaves_[i]].radiosity = Rgb(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
  const Scene& scene = state_.scene();
  parallelFor(
      hierarchy.rootCount(),
      [&](size_t f) {
        pull(uint32_t(f), uint32_t(f), ParamPolygon::wholeFace(scene.faces[f].vertexCount));
      },
      1);
  state_.overlayCover.pull(hierarchy);
}

void LinearSolve::getLeaves(std::vector<double>& x) const {
  x.resize(3 * leaves_.size());
  for (size_t i = 0; i < leaves_.size(); ++i)
    for (int c = 0; c < 3; ++c) x[3 * i + c] = state_.hierarchy[leaves_[i]].radiosity[c];
}

double LinearSolve::jacobiStep(bool emit) {
  auto phase = Clock::now();
  gather();
  timing_.gather_s += secondsSince(phase);
  phase = Clock::now();
  const double change = pushPull(emit);
  timing_.pushPull_s += secondsSince(phase);
  ++iterations_;
  return change;
}

double LinearSolve::toleranceTarget(double largest) const {
  return state_.settings.tolerance * largest * (1 - state_.maxReflectance);
}

bool LinearSolve::withinTolerance(double change, double largest) const {
  const double resolution = 0.5 * std::numeric_limits<float>::epsilon() * largest;
  return change <= toleranceTarget(largest) && toleranceTarget(largest) >= resolution;
}

double LinearSolve::changeTarget(double largest) const {
  const double floor = 4 * std::numeric_limits<float>::epsilon() * largest;
  return std::max(toleranceTarget(largest), floor);
}

double LinearSolve::converge(const std::function<void(uint64_t)>& scratch,
                             const std::function<void(double)>& cycleDone) {
  const Hierarchy& hierarchy = state_.hierarchy;
  // Steps left before the cap: GMRES needs one for the uniform mode's response, a cycle and
  // the final step below.
  const auto remaining = [&] {
    return int64_t(state_.settings.maxIterations) - int64_t(iterations_);
  };
  if (remaining() < 3) return jacobiStep();
  // One step B' = E + M B (gather and push-pull) is affine in the leaves' radiosities, so the
  // fixed point solves (I - M) B = E: GMRES on A x = x - M x, with b = E. M x is a step without
  // the emission: with it, single precision would lose M x next to a bright E.
  collectLeaves();
  std::vector<double> x, b, step;
  getLeaves(x);
  b.resize(x.size());
  for (size_t i = 0; i < leaves_.size(); ++i)
    for (int c = 0; c < 3; ++c) b[3 * i + c] = state_.emission[hierarchy.faceOf(leaves_[i])][c];
  const auto apply = [&](const std::vector<double>& v, std::vector<double>& av) {
    setLeaves(v);
    jacobiStep(false);
    getLeaves(step);
    av.resize(v.size());
    for (size_t i = 0; i < v.size(); ++i) av[i] = v[i] - step[i];
  };
  scratch(uint64_t(kGmresRestart + 6) * x.size() * sizeof(double));
  // At high reflectance the slowest mode is the uniform one (in a closed scene of one
  // reflectance, exactly: row sums are 1): each cycle first removes the residual's weighted
  // mean (area times frames) with a uniform correction, channel by channel.
  std::vector<double> ones(x.size(), 1.0), aOnes, weight(leaves_.size());
  apply(ones, aOnes);
  for (size_t i = 0; i < leaves_.size(); ++i)
    weight[i] = hierarchy.areaOf(leaves_[i]) * hierarchy[leaves_[i]].frameCount();
  const auto uniformCorrection = [&](std::vector<double>& v, std::vector<double>& r) {
    for (int c = 0; c < 3; ++c) {
      double residual = 0, response = 0;
      for (size_t i = 0; i < weight.size(); ++i) {
        residual += weight[i] * r[3 * i + c];
        response += weight[i] * aOnes[3 * i + c];
      }
      if (!(response > 0)) continue;
      const double shift = residual / response;
      for (size_t i = 0; i < weight.size(); ++i) {
        v[3 * i + c] += shift;
        r[3 * i + c] -= shift * aOnes[3 * i + c];
      }
    }
  };
  // One GMRES cycle at a time, the target following the radiosities found so far: GMRES
  // minimises the 2-norm of the residual, and the target is on its largest entry (which the
  // step below checks), so an RMS residual at the target is asked for.
  while (remaining() > 2) {
    double largest = 0;
    for (double v : x) largest = std::max(largest, std::abs(v));
    const double target = changeTarget(largest) * std::sqrt(double(x.size()));
    const int budget = int(std::min<int64_t>(kGmresRestart + 1, remaining() - 1));
    const GmresResult cycle = gmres(apply, b, x, target, kGmresRestart, budget, uniformCorrection);
    // The RMS residual stands for the change a step would make.
    cycleDone(cycle.residual / std::sqrt(double(x.size())));
    if (cycle.reached) break;
  }
  // The radiosities GMRES found, then one more step, whose change bounds the error left.
  setLeaves(x);
  return jacobiStep();
}

}  // namespace strad

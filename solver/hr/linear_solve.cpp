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
  if (hierarchy.hasSlopes()) {
    gatherSlopes_.assign(hierarchy.size(), glm::dvec3(0.0));
    for (uint32_t i = 0; i < state_.links.size(); ++i) {
      const Link& link = state_.links[i];
      const TransportedLine line = transportedLine(link, state_.formFactorSlope(i), hierarchy);
      gatherSums_[link.receiver] += line.mean;
      gatherSlopes_[link.receiver] += line.slope;
    }
  } else {
    for (const Link& link : state_.links)
      gatherSums_[link.receiver] += transportedLight(link, hierarchy);
  }
  state_.overlayCover.scatter(hierarchy, gatherSums_, gatherSlopes_);
}

RadiosityLine LinearSolve::parentLine(uint32_t e, uint32_t face, const ParamPolygon& domain,
                                      const RadiosityLine* children) const {
  const Hierarchy& hierarchy = state_.hierarchy;
  const Element& el = hierarchy[e];
  if (el.split == Split::Time) {
    if (!hierarchy.hasSlopes()) {
      glm::dvec3 sum(0.0);
      for (int c = 0; c < 2; ++c)
        sum += double(hierarchy[el.firstChild + c].frameCount()) * glm::dvec3(children[c].mean);
      return {Rgb(sum / double(el.frameCount())), Rgb(0.0f)};
    }
    TimeProjection projection(el.frames());
    for (int c = 0; c < 2; ++c) projection.add(children[c], hierarchy[el.firstChild + c].frames());
    return projection.line();
  }
  glm::dvec3 mean(0.0), slope(0.0);
  double area = 0;
  for (int c = 0; c < 4; ++c) {
    const double a = hierarchy.areaOf(face, domain.spaceChild(c));
    mean += a * glm::dvec3(children[c].mean);
    slope += a * glm::dvec3(children[c].slope);
    area += a;
  }
  return {Rgb(mean / area), Rgb(slope / area)};
}

RadiosityLine LinearSolve::pushPull(uint32_t e, uint32_t face, const ParamPolygon& domain,
                                    const RadiosityLine& down, bool emit, double& maxChange) {
  Hierarchy& hierarchy = state_.hierarchy;
  const Element& el = hierarchy[e];
  const Rgb rho(state_.reflectance[face]);
  RadiosityLine total{down.mean + rho * Rgb(gatherSums_[e]), down.slope};
  if (hierarchy.hasSlopes()) total.slope += rho * Rgb(gatherSlopes_[e]);
  RadiosityLine b;
  if (el.isLeaf()) {
    b.mean = emit ? Rgb(state_.emission[face]) + total.mean : total.mean;
    if (el.frameCount() > 1) b.slope = total.slope;
    const double change = hierarchy.hasSlopes()
                              ? lineDeviation(b, el.frames(), hierarchy.line(e), el.frames())
                              : double(maxAbs(b.mean - el.radiosity));
    maxChange = std::max(maxChange, change);
    state_.radiositySpread[e] = 0.0f;
    hierarchy.setLine(e, b);
    return b;
  }
  RadiosityLine children[4];
  for (int c = 0; c < childCount(el.split); ++c) {
    const uint32_t child = el.firstChild + c;
    children[c] =
        el.split == Split::Space
            ? pushPull(child, face, domain.spaceChild(c), total, emit, maxChange)
            : pushPull(child, face, domain,
                       restrictTo(total, el.frames(), hierarchy[child].frames()), emit, maxChange);
  }
  b = parentLine(e, face, domain, children);
  // A bound on how far any descendant strays: symmetric subdivisions can hide a bright
  // spot from the children's means.
  float spread = 0.0f;
  for (int c = 0; c < childCount(el.split); ++c) {
    const uint32_t child = el.firstChild + c;
    const float stray =
        hierarchy.hasSlopes()
            ? float(lineDeviation(children[c], hierarchy[child].frames(), b, el.frames()))
            : maxAbs(children[c].mean - b.mean);
    spread = std::max(spread, stray + state_.radiositySpread[child]);
  }
  state_.radiositySpread[e] = spread;
  hierarchy.setLine(e, b);
  return b;
}

void LinearSolve::pushClusters(uint32_t e, const RadiosityLine& above) {
  const Hierarchy& hierarchy = state_.hierarchy;
  if (!hierarchy.isCluster(e)) {
    const Rgb rho(state_.reflectance[e]);
    rootDown_[e] = {rho * above.mean, rho * above.slope};
    return;
  }
  RadiosityLine total{above.mean + Rgb(gatherSums_[e]), above.slope};
  if (hierarchy.hasSlopes()) total.slope += Rgb(gatherSlopes_[e]);
  for (uint32_t child : hierarchy.clusters().node(e).children) pushClusters(child, total);
}

RadiosityLine LinearSolve::pullClusters(uint32_t e) {
  Hierarchy& hierarchy = state_.hierarchy;
  if (!hierarchy.isCluster(e)) return hierarchy.line(e);
  glm::dvec3 mean(0.0), slope(0.0);
  for (uint32_t child : hierarchy.clusters().node(e).children) {
    const RadiosityLine b = pullClusters(child);
    const double a = hierarchy.areaOf(child);
    mean += a * glm::dvec3(b.mean);
    slope += a * glm::dvec3(b.slope);
  }
  const double area = hierarchy.areaOf(e);
  const RadiosityLine b{Rgb(mean / area), Rgb(slope / area)};
  hierarchy.setLine(e, b);
  return b;
}

double LinearSolve::pushPull(bool emit) {
  Hierarchy& hierarchy = state_.hierarchy;
  const Scene& scene = state_.scene();
  state_.radiositySpread.resize(hierarchy.size());
  // What the clusters above each face gathered reaches it reflected by the face, as its
  // parent's would (docs/formulation.md 9.2).
  rootDown_.assign(hierarchy.rootCount(), RadiosityLine{});
  const uint32_t top = hierarchy.clusters().top();
  if (top != ClusterTree::kNoFace) pushClusters(top, RadiosityLine{});
  std::vector<double> faceChange(hierarchy.rootCount(), 0.0);
  parallelFor(
      hierarchy.rootCount(),
      [&](size_t f) {
        pushPull(uint32_t(f), uint32_t(f), ParamPolygon::wholeFace(scene.faces[f].vertexCount),
                 rootDown_[f], emit, faceChange[f]);
      },
      1);
  if (top != ClusterTree::kNoFace) pullClusters(top);
  state_.overlayCover.pull(hierarchy);
  state_.overlayCover.spread(hierarchy, state_.radiositySpread);
  double largest = 0;
  for (double change : faceChange) largest = std::max(largest, change);
  return largest;
}

RadiosityLine LinearSolve::pull(uint32_t e, uint32_t face, const ParamPolygon& domain) {
  Hierarchy& hierarchy = state_.hierarchy;
  const Element& el = hierarchy[e];
  if (el.isLeaf()) return hierarchy.line(e);
  RadiosityLine children[4];
  for (int c = 0; c < childCount(el.split); ++c)
    children[c] =
        pull(el.firstChild + c, face, el.split == Split::Space ? domain.spaceChild(c) : domain);
  const RadiosityLine b = parentLine(e, face, domain, children);
  hierarchy.setLine(e, b);
  return b;
}

void LinearSolve::collectLeaves() {
  const Hierarchy& hierarchy = state_.hierarchy;
  leaves_.clear();
  slopedLeaves_.clear();
  for (uint32_t e = 0; e < hierarchy.size(); ++e) {
    if (!hierarchy[e].isLeaf() || hierarchy[e].isOverlay()) continue;
    leaves_.push_back(e);
    if (hierarchy.hasSlopes() && hierarchy[e].frameCount() > 1) slopedLeaves_.push_back(e);
  }
}

// GMRES's vector: every leaf's mean, then under the linear basis the slope of every leaf of more
// than one frame times its half width, (n - 1) / 2: the slope as the deviation it makes at the
// end frames, so that the residual's largest entry means the same for both kinds of entry.
void LinearSolve::setLeaves(const std::vector<double>& x) {
  Hierarchy& hierarchy = state_.hierarchy;
  for (size_t i = 0; i < leaves_.size(); ++i)
    hierarchy[leaves_[i]].radiosity = Rgb(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
  const size_t offset = 3 * leaves_.size();
  for (size_t i = 0; i < slopedLeaves_.size(); ++i) {
    const double width = hierarchy[slopedLeaves_[i]].frames().halfWidth();
    const size_t at = offset + 3 * i;
    hierarchy.setSlope(slopedLeaves_[i], Rgb(glm::dvec3(x[at], x[at + 1], x[at + 2]) / width));
  }
  const Scene& scene = state_.scene();
  parallelFor(
      hierarchy.rootCount(),
      [&](size_t f) {
        pull(uint32_t(f), uint32_t(f), ParamPolygon::wholeFace(scene.faces[f].vertexCount));
      },
      1);
  if (hierarchy.clusters().top() != ClusterTree::kNoFace) pullClusters(hierarchy.clusters().top());
  state_.overlayCover.pull(hierarchy);
}

void LinearSolve::getLeaves(std::vector<double>& x) const {
  const Hierarchy& hierarchy = state_.hierarchy;
  x.resize(3 * (leaves_.size() + slopedLeaves_.size()));
  for (size_t i = 0; i < leaves_.size(); ++i)
    for (int c = 0; c < 3; ++c) x[3 * i + c] = hierarchy[leaves_[i]].radiosity[c];
  const size_t offset = 3 * leaves_.size();
  for (size_t i = 0; i < slopedLeaves_.size(); ++i) {
    const double width = hierarchy[slopedLeaves_[i]].frames().halfWidth();
    const Rgb slope = hierarchy.slope(slopedLeaves_[i]);
    for (int c = 0; c < 3; ++c) x[offset + 3 * i + c] = width * slope[c];
  }
}

double LinearSolve::jacobiStep(bool emit) {
  auto phase = Clock::now();
  gather();
  timing_.gather_s += secondsSince(phase);
  phase = Clock::now();
  const double change = pushPull(emit);
  timing_.pushPull_s += secondsSince(phase);
  ++iterations_;
  gatheredLinks_ += state_.links.size();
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
  std::vector<double> x, b;
  getLeaves(x);
  // Emission is constant in time: no slope.
  b.assign(x.size(), 0.0);
  for (size_t i = 0; i < leaves_.size(); ++i)
    for (int c = 0; c < 3; ++c) b[3 * i + c] = state_.emission[hierarchy.faceOf(leaves_[i])][c];
  // av = v - M v, M v made in av itself.
  const auto apply = [&](const std::vector<double>& v, std::vector<double>& av) {
    setLeaves(v);
    jacobiStep(false);
    getLeaves(av);
    for (size_t i = 0; i < v.size(); ++i) av[i] = v[i] - av[i];
  };
  // x, b, the uniform mode's response and GMRES's basis of restart + 1 vectors; a weight per
  // leaf.
  scratch((uint64_t(kGmresRestart + 4) * x.size() + leaves_.size()) * sizeof(double));
  // At high reflectance the slowest mode is the uniform one (in a closed scene of one
  // reflectance, exactly: row sums are 1): each cycle first removes the residual's weighted
  // mean (area times frames) with a uniform correction, channel by channel: the means 1, the
  // slopes 0.
  std::vector<double> aOnes, weight(leaves_.size());
  {
    std::vector<double> ones(x.size(), 0.0);
    std::fill(ones.begin(), ones.begin() + 3 * leaves_.size(), 1.0);
    apply(ones, aOnes);
  }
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
      for (size_t i = 0; i < weight.size(); ++i) v[3 * i + c] += shift;
      for (size_t i = 0; 3 * i < r.size(); ++i) r[3 * i + c] -= shift * aOnes[3 * i + c];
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

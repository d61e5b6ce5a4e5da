// The solver's convergence claim against a direct solve: after solve(), the leaves' radiosities
// are within lastChange x largest / (1 - rho) of the exact solution of the linear system its
// final links define (LinearSolve::toleranceTarget), that system built here from hierarchy()
// and links() in double and solved by Gaussian elimination.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "baseline/frame_by_frame.h"
#include "solver/hr/hierarchical_solver.h"
#include "solver/scene/scene_builder.h"
#include "tests/support.h"

using namespace strad;

namespace {

// B = E + K B over the leaves, one channel: what a step (gather, push-pull) computes, in
// double. A link adds F B_sender to its receiver's gathered light; push-pull hands every
// element's rho x gathered down to all the leaves below it; an element's radiosity is the
// area-weighted mean of its leaves'. So K[L][L'] = rho(L) x sum over the links l into L or an
// ancestor of L of F_l x (area of L' / area of the leaves under l's sender), L' under it.
// Reflectance and emission are taken as the solver stores them, in float.
struct LeafSystem {
  std::vector<uint32_t> leaves;  // element of each leaf
  std::vector<int> depth;        // space splits from the face's root
  std::vector<double> k, e;      // k[n x n], e[n]
  size_t n() const { return leaves.size(); }
  double& at(size_t i, size_t j) { return k[i * n() + j]; }
  double at(size_t i, size_t j) const { return k[i * n() + j]; }
};

LeafSystem leafSystem(const HierarchicalSolver& solver, const Scene& scene, int channel) {
  const Hierarchy& h = solver.hierarchy();
  LeafSystem s;
  std::vector<int64_t> index(h.size(), -1);
  for (uint32_t el = 0; el < h.size(); ++el)
    if (h[el].isLeaf()) {
      index[el] = int64_t(s.leaves.size());
      s.leaves.push_back(el);
      int d = 0;
      for (uint32_t a = el; h[a].parent != kNoElement; a = h[a].parent) ++d;
      s.depth.push_back(d);
    }
  const size_t n = s.n();
  // Each element's leaves and their area weights.
  std::vector<std::vector<std::pair<size_t, double>>> under(h.size());
  for (uint32_t el = 0; el < h.size(); ++el) {
    std::vector<uint32_t> stack{el};
    double total = 0;
    while (!stack.empty()) {
      const uint32_t x = stack.back();
      stack.pop_back();
      if (h[x].isLeaf()) {
        under[el].push_back({size_t(index[x]), h.areaOf(x)});
        total += h.areaOf(x);
      } else {
        for (int c = 0; c < childCount(h[x].split); ++c) stack.push_back(h[x].firstChild + c);
      }
    }
    for (auto& [leaf, weight] : under[el]) weight /= total;
  }
  // Per element, the light its links gather from a unit radiosity of each leaf.
  std::vector<std::vector<double>> gathers(h.size());
  for (const Link& link : solver.links()) {
    std::vector<double>& row = gathers[link.receiver];
    row.resize(n, 0.0);
    for (const auto& [leaf, weight] : under[link.sender])
      row[leaf] += double(link.formFactor) * weight;
  }
  s.k.assign(n * n, 0.0);
  s.e.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t face = h.faceOf(s.leaves[i]);
    const double rho = double(float(scene.materialOf(face).reflectance[channel]));
    s.e[i] = double(float(scene.materialOf(face).emission[channel]));
    for (uint32_t a = s.leaves[i]; a != kNoElement; a = h[a].parent)
      for (size_t j = 0; j < gathers[a].size(); ++j) s.at(i, j) += rho * gathers[a][j];
  }
  return s;
}

// (I - K) B = E by Gaussian elimination with partial pivoting, in double.
std::vector<double> solveDirect(const LeafSystem& s) {
  const size_t n = s.n();
  std::vector<double> a(n * n), b = s.e;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) a[i * n + j] = (i == j ? 1.0 : 0.0) - s.at(i, j);
  for (size_t col = 0; col < n; ++col) {
    size_t pivot = col;
    for (size_t r = col + 1; r < n; ++r)
      if (std::abs(a[r * n + col]) > std::abs(a[pivot * n + col])) pivot = r;
    if (pivot != col) {
      for (size_t j = 0; j < n; ++j) std::swap(a[col * n + j], a[pivot * n + j]);
      std::swap(b[col], b[pivot]);
    }
    for (size_t r = col + 1; r < n; ++r) {
      const double f = a[r * n + col] / a[col * n + col];
      for (size_t j = col; j < n; ++j) a[r * n + j] -= f * a[col * n + j];
      b[r] -= f * b[col];
    }
  }
  std::vector<double> x(n);
  for (size_t i = n; i-- > 0;) {
    double sum = b[i];
    for (size_t j = i + 1; j < n; ++j) sum -= a[i * n + j] * x[j];
    x[i] = sum / a[i * n + i];
  }
  return x;
}

// The largest row sum of K: the contraction factor of a step in the max norm.
double contraction(const LeafSystem& s) {
  double q = 0;
  for (size_t i = 0; i < s.n(); ++i) {
    double row = 0;
    for (size_t j = 0; j < s.n(); ++j) row += std::abs(s.at(i, j));
    q = std::max(q, row);
  }
  return q;
}

// Solves one frame of `scene` and checks every leaf and channel against the direct solution;
// returns how many it checked.
int checkAgainstDirect(const Scene& scene, double minArea, double tolerance) {
  SolverSettings settings;
  settings.minArea = minArea;
  settings.tolerance = tolerance;
  settings.threads = 1;
  const SolveSetup setup(scene, settings);
  const auto solver = solveOneFrame(setup, 0);
  REQUIRE(solver->converged());
  const Hierarchy& h = solver->hierarchy();
  // One frame: no time splits, so no overlays (element.h); the system above is all of it.
  for (uint32_t el = 0; el < h.size(); ++el) {
    REQUIRE_FALSE(h[el].isOverlay());
    REQUIRE(h[el].split != Split::Time);
  }
  // The change of the last step, from lastChange and the largest face radiosity it is
  // relative to (HierarchicalSolver::largestRadiosity: the largest channel of a root's).
  double largest = 0;
  for (uint32_t f = 0; f < h.rootCount(); ++f)
    largest = std::max(largest, double(maxAbs(h[f].radiosity)));
  const double change = solver->lastChange() * largest;
  double rho = 0;
  for (uint32_t f = 0; f < scene.faces.size(); ++f)
    for (int c = 0; c < 3; ++c) rho = std::max(rho, scene.materialOf(f).reflectance[c]);

  int checked = 0;
  for (int c = 0; c < 3; ++c) {
    const LeafSystem s = leafSystem(*solver, scene, c);
    const std::vector<double> directB = solveDirect(s);
    const double q = contraction(s);
    const int depth = *std::max_element(s.depth.begin(), s.depth.end());
    double largestLeaf = 0;
    for (double v : directB) largestLeaf = std::max(largestLeaf, std::abs(v));
    // Float rounding of the last step, per leaf, at most (2 depth + 3) u largestLeaf with
    // u = 2^-24: the senders' radiosities pulled up through depth float roundings (reaching
    // the leaf times K's row sum q < 1), the gathered sums rounded to float, rho x gathered
    // rounded, and depth + 1 float additions pushing the light down and adding E (each within
    // u of a partial sum, all terms non-negative, so of the leaf's radiosity); the last is
    // the leaf's float storage. Twice that covers largestLeaf standing for the solver's own
    // largest (they differ by the error being bounded, well under a half).
    const double delta = 2 * (2 * depth + 3) * 0x1p-24 * largestLeaf;
    // The step B' = E + K B + delta (delta its rounding) from the stored B: with B* exact,
    // B' - B* = K (B - B*) + delta and |B - B*| <= |B' - B| + |B' - B*|, so
    // |B - B*| <= (change + delta) / (1 - q) and |B' - B*| <= (q change + delta) / (1 - q),
    // q the contraction of a step: K's largest row sum, computed here from the links.
    // Gaussian elimination adds about n u cond(I - K) |B| <= 200 x 1.1e-16 x 20 |B|, 5e-13 of
    // the largest: 1e-10 of it allows that.
    REQUIRE(q < 1);
    const double direct = 1e-10 * largestLeaf;
    const double bound = (q * change + delta) / (1 - q) + direct;
    // What the solver claims (toleranceTarget): an error within change / (1 - rho), the step
    // contracting by the largest reflectance. That follows from the above only where the form
    // factors of every leaf sum to at most 1 (q <= rho); at coarse minimum areas they need not
    // (the room's floor under its table sums to 1.13, q = 0.79 at rho 0.7), so the claim is
    // checked too, and holds on these scenes, but the guaranteed bound is the one with q.
    const double claimed = (change + delta) / (1 - rho) + direct;
    double worst = 0;
    for (size_t i = 0; i < s.n(); ++i) {
      const double b = double(h[s.leaves[i]].radiosity[c]);
      worst = std::max(worst, std::abs(b - directB[i]));
      INFO("leaf " << s.leaves[i] << " channel " << c << ": solver " << b << ", direct "
                   << directB[i]);
      CHECK(std::abs(b - directB[i]) <= bound);
      CHECK(std::abs(b - directB[i]) <= claimed);
      ++checked;
    }
    INFO("channel " << c << ", " << s.n() << " leaves, depth " << depth << ", q " << q << ", rho "
                    << rho << ", change " << change << ", largest " << largestLeaf << ": worst "
                    << worst << " of bound " << bound);
    // Neither bound is vacuous: the change is within changeTarget, so the claim is within
    // --tolerance of the largest (tolerance x largest x (1 - rho) / (1 - rho)), or of the
    // float floor's 4 epsilons / (1 - rho), plus the rounding; 1 % covers the largest face's
    // mean standing for the largest leaf.
    CHECK(claimed <= std::max(tolerance, 4 * 0x1p-23 / (1 - rho)) * largestLeaf * 1.01 +
                         delta / (1 - rho) + direct);
    // And the guaranteed bound is not far looser than the claim: the form factors' excess
    // over 1 is a few tenths of rho's distance from 1 here, not more.
    CHECK(bound <= 2 * claimed);
  }
  return checked;
}

// A closed room with a lamp and a table: radiosity varies over the walls.
Scene room() {
  SceneBuilder b;
  const uint32_t wall = b.material("wall", 0.7), table = b.material("table", 0.3),
                 lamp = b.material("lamp", 0.2, 10.0);
  b.object("room").box(wall, {0, 0, 0}, {2, 2, 2}, true);
  b.object("lamp").box(lamp, {0.8, 1.7, 0.8}, {1.2, 1.8, 1.2}, false);
  b.object("table").box(table, {0.5, 0.1, 0.5}, {1.5, 0.6, 1.5}, false);
  return b.build();
}

}  // namespace

TEST_CASE("the furnace's leaves are within the solver's convergence bound of a direct solve",
          "[convergence]") {
  const Scene scene = test::analyticScene("furnace-0.9");
  int checked = 0, solves = 0;
  for (const double tolerance : {1e-3, 1e-4, 1e-6}) {
    INFO("tolerance " << tolerance);
    const int n = checkAgainstDirect(scene, 0.25, tolerance);
    CHECK(n >= 3 * 6);  // three channels of every face, split or not
    checked += n;
    ++solves;
  }
  CHECK(solves == 3);
  CHECK(checked >= 3 * 3 * 6);
}

TEST_CASE("a lit room's leaves are within the solver's convergence bound of a direct solve",
          "[convergence]") {
  const Scene scene = room();
  int checked = 0, solves = 0;
  for (const double tolerance : {1e-3, 1e-4, 1e-6}) {
    INFO("tolerance " << tolerance);
    const int n = checkAgainstDirect(scene, 0.1, tolerance);
    CHECK(n >= 3 * int(scene.faces.size()));
    checked += n;
    ++solves;
  }
  CHECK(solves == 3);
  CHECK(checked >= 3 * 3 * int(scene.faces.size()));
}

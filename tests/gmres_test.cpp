// GMRES on systems with known solutions: a nonsymmetric one solved exactly, a nearly singular
// one (the furnace's: I - rho K with rho close to 1) that the uniform correction solves in a few
// cycles, and a nonsymmetric shifted Laplacian that needs many restarts, on which the reported
// residual and reached are held to |b - A x| computed apart.
#include "solver/util/gmres.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace strad;

namespace {

// A = I - M with M[i][j] = rho * w_j / sum w (every row sums to rho): b = (1 - rho) * 1 has
// the solution x = 1.
LinearMap furnaceLike(double rho, const std::vector<double>& w) {
  return [rho, w](const std::vector<double>& x, std::vector<double>& ax) {
    double total = 0, weighted = 0;
    for (size_t j = 0; j < w.size(); ++j) total += w[j], weighted += w[j] * x[j];
    ax.resize(x.size());
    // A perturbation that moves with i keeps the operator from being rank one.
    for (size_t i = 0; i < x.size(); ++i)
      ax[i] = x[i] - rho * (0.9 * weighted / total + 0.1 * x[(i + 1) % x.size()]);
  };
}

}  // namespace

TEST_CASE("gmres solves a small nonsymmetric system", "[gmres]") {
  // A = [[4, 1, 0], [2, 5, 1], [0, 3, 6]], x = (1, 2, 3).
  const LinearMap apply = [](const std::vector<double>& x, std::vector<double>& ax) {
    ax = {4 * x[0] + x[1], 2 * x[0] + 5 * x[1] + x[2], 3 * x[1] + 6 * x[2]};
  };
  const std::vector<double> b = {6, 15, 24};
  std::vector<double> x(3, 0.0);
  const GmresResult result = gmres(apply, b, x, 1e-12, 3, 20);
  CHECK(result.reached);
  CHECK(x[0] == Approx(1.0));
  CHECK(x[1] == Approx(2.0));
  CHECK(x[2] == Approx(3.0));
}

TEST_CASE("gmres with a correction of the slow mode converges at rho = 0.999", "[gmres]") {
  const double rho = 0.999;
  std::vector<double> w(50);
  for (size_t i = 0; i < w.size(); ++i) w[i] = 1.0 + 0.5 * std::sin(double(i));
  const LinearMap apply = furnaceLike(rho, w);
  const std::vector<double> b(w.size(), 1.0 - rho), ones(w.size(), 1.0);
  std::vector<double> aOnes;
  apply(ones, aOnes);
  const ResidualCorrection uniform = [&](std::vector<double>& x, std::vector<double>& r) {
    double residual = 0, response = 0;
    for (size_t i = 0; i < w.size(); ++i) residual += w[i] * r[i], response += w[i] * aOnes[i];
    const double shift = residual / response;
    for (size_t i = 0; i < w.size(); ++i) x[i] += shift, r[i] -= shift * aOnes[i];
  };
  std::vector<double> plain(w.size(), 0.0), corrected(w.size(), 0.0);
  const GmresResult slow = gmres(apply, b, plain, 1e-9, 4, 40);
  const GmresResult fast = gmres(apply, b, corrected, 1e-9, 4, 40, uniform);
  CHECK(fast.reached);
  CHECK(fast.applications < slow.applications);
  for (double v : corrected) CHECK(v == Approx(1.0).epsilon(1e-6));
}

namespace {

// A convection-diffusion operator on n points, nonsymmetric and shifted: A = tridiag(-1 - c,
// 2 + s, -1 + c). Its symmetric part is tridiag(-1, 2 + s, -1), whose smallest eigenvalue is
// s + 2 - 2 cos(pi / (n + 1)) > s, so x^T A x >= s |x|^2 and |A x| >= s |x|: |A^-1|_2 <= 1 / s.
// |A|_2 <= |A|_1 = (2 + s) + (1 + c) + |1 - c| (the largest column sum, rows alike).
struct Tridiagonal {
  size_t n;
  double s, c;

  void apply(const std::vector<double>& x, std::vector<double>& ax) const {
    ax.assign(n, 0.0);
    for (size_t i = 0; i < n; ++i) {
      double sum = (2 + s) * x[i];
      if (i > 0) sum += (-1 - c) * x[i - 1];
      if (i + 1 < n) sum += (-1 + c) * x[i + 1];
      ax[i] = sum;
    }
  }
  LinearMap map() const {
    return [this](const std::vector<double>& x, std::vector<double>& ax) { apply(x, ax); };
  }
  double inverseNormBound() const { return 1 / s; }
  double normBound() const { return (2 + s) + (1 + c) + std::abs(1 - c); }
};

double norm(const std::vector<double>& v) {
  double sum = 0;
  for (double e : v) sum += e * e;
  return std::sqrt(sum);
}

// |b - A x|_2 computed here, in double, apart from GMRES's recurrences.
double trueResidual(const Tridiagonal& a, const std::vector<double>& b,
                    const std::vector<double>& x) {
  std::vector<double> ax;
  a.apply(x, ax);
  for (size_t i = 0; i < ax.size(); ++i) ax[i] = b[i] - ax[i];
  return norm(ax);
}

// What rounding allows between GMRES's residual and the residual computed here, as an absolute
// error. Computing b - A x in double errs by at most 3 u (|b| + |A| |x|) per row (three terms,
// u = 2^-53); GMRES's estimate |g_k+1| equals |b - A x| only up to the rounding of modified
// Gram-Schmidt over k <= restart basis vectors and of the update x += V y, of order
// k n u |A| |x| (Higham, Accuracy and Stability, 19.8; Paige, Rozloznik and Strakos 2006). With
// n = 100 and k = 8 that is about 1e-13 |A| |x|; 1e-12 (|b| + |A| |x|) allows ten times that
// and still rejects an estimate that is wrong by a part in 1e10 of a residual of 1e-2 |b|.
double roundingAllowance(const Tridiagonal& a, const std::vector<double>& b,
                         const std::vector<double>& x) {
  return 1e-12 * (norm(b) + a.normBound() * norm(x));
}

// x_true and b = A x_true.
void knownSolution(const Tridiagonal& a, std::vector<double>& xTrue, std::vector<double>& b) {
  xTrue.resize(a.n);
  for (size_t i = 0; i < a.n; ++i) xTrue[i] = 1.0 + std::sin(0.3 * double(i)) + 0.01 * double(i);
  a.apply(xTrue, b);
}

}  // namespace

TEST_CASE("gmres(8) needs several cycles on a nonsymmetric shifted Laplacian of 100 points",
          "[gmres]") {
  const Tridiagonal a{100, 0.3, 0.4};
  const int restart = 8, cycleApplications = restart + 1;  // one residual, `restart` basis
  std::vector<double> xTrue, b;
  knownSolution(a, xTrue, b);
  const double target = 1e-10 * norm(b);
  // A correction that changes nothing counts the cycles: gmres calls it once at every start.
  int cycles = 0;
  const ResidualCorrection count = [&](std::vector<double>&, std::vector<double>&) { ++cycles; };

  // One cycle's budget does not reach the target.
  std::vector<double> once(a.n, 0.0);
  const GmresResult short_ = gmres(a.map(), b, once, target, restart, cycleApplications, count);
  CHECK_FALSE(short_.reached);
  CHECK(short_.residual > target);
  CHECK(cycles == 1);

  // Enough budget does, after several cycles.
  cycles = 0;
  std::vector<double> x(a.n, 0.0);
  const GmresResult result = gmres(a.map(), b, x, target, restart, 100 * cycleApplications, count);
  REQUIRE(result.reached);
  INFO("cycles " << cycles << ", applications " << result.applications);
  CHECK(cycles >= 3);
  CHECK(cycles < 100);
  // Every cycle but the last two applied A restart + 1 times; the one before the last may stop
  // early where GMRES's estimate met the target, and the last only recomputes the residual at
  // x and finds it met (reached is only said at a cycle's start, on a residual b - A x).
  CHECK(result.applications > (cycles - 2) * cycleApplications + 1);
  CHECK(result.applications <= (cycles - 1) * cycleApplications + 1);
  CHECK(result.residual <= target);

  // The residual at x, computed here, is at the target up to rounding (roundingAllowance).
  const double residual = trueResidual(a, b, x);
  CHECK(residual <= target + roundingAllowance(a, b, x));
  // x - x_true = A^-1 (b - A x), so |x - x_true|_2 <= |A^-1|_2 |b - A x|_2 <= residual / s.
  // b = A x_true was rounded to double, which moves the exact solution by at most
  // |A^-1| 3 u |A| |x_true| (about 1e-14 here): the bound allows that and no more.
  std::vector<double> error(a.n);
  for (size_t i = 0; i < a.n; ++i) error[i] = x[i] - xTrue[i];
  const double bound =
      a.inverseNormBound() * (residual + 3 * 0x1p-53 * a.normBound() * norm(xTrue));
  INFO("|x - x_true| " << norm(error) << ", bound " << bound << ", |x_true| " << norm(xTrue));
  CHECK(norm(error) <= bound);
  // And the bound is a real one: 1e-10 |b| / s, about 1e-9 of |x_true| here.
  CHECK(bound <= 1e-8 * norm(xTrue));
}

TEST_CASE("gmres reports an exhausted budget as not reached, with the residual at its x",
          "[gmres]") {
  const Tridiagonal a{100, 0.3, 0.4};
  const int restart = 8;
  std::vector<double> xTrue, b;
  knownSolution(a, xTrue, b);
  const double target = 1e-10 * norm(b);
  // Every budget from one application (the start's residual alone) to three cycles and a bit:
  // stops at the start of a cycle, inside one, and at its end.
  int checked = 0;
  for (int budget = 1; budget <= 3 * (restart + 1) + 4; ++budget) {
    std::vector<double> x(a.n, 0.0);
    const GmresResult result = gmres(a.map(), b, x, target, restart, budget);
    INFO("budget " << budget << ": residual " << result.residual);
    CHECK_FALSE(result.reached);
    CHECK(result.applications == budget);
    // The reported residual is |b - A x| at the returned x, not the one before the last
    // update: relative 1e-10, as these residuals are 4e-4 |b| or more and the rounding
    // (roundingAllowance, about 1e-12 |b|) is below 1e-9 of them.
    const double residual = trueResidual(a, b, x);
    CHECK(result.residual > target);
    CHECK(std::abs(result.residual - residual) <= 1e-10 * residual);
    ++checked;
  }
  CHECK(checked == 3 * (restart + 1) + 4);
}

TEST_CASE("gmres's reported residual is the true |b - A x| to what rounding allows", "[gmres]") {
  // Targets from loose to tight, on operators from well to badly conditioned.
  int checked = 0;
  for (const double shift : {1.0, 0.3, 0.05}) {
    const Tridiagonal a{100, shift, 0.4};
    std::vector<double> xTrue, b;
    knownSolution(a, xTrue, b);
    for (const double relative : {1e-2, 1e-6, 1e-10}) {
      std::vector<double> x(a.n, 0.0);
      const double target = relative * norm(b);
      const GmresResult result = gmres(a.map(), b, x, target, 8, 20000);
      const double residual = trueResidual(a, b, x);
      INFO("shift " << shift << ", target " << relative << " |b|: reported " << result.residual
                    << ", true " << residual);
      CHECK(result.reached);
      // Relative 1e-10 where the residual is large; an absolute allowance where it is small:
      // at 1e-10 |b| the rounding of b - A x alone (3 u |A| |x|, about 1e-15 |b| / s) is a
      // part in 1e5 to 1e4 of the residual, so no relative 1e-10 is possible there.
      CHECK(std::abs(result.residual - residual) <=
            std::max(1e-10 * residual, roundingAllowance(a, b, x)));
      ++checked;
    }
  }
  CHECK(checked == 9);
}

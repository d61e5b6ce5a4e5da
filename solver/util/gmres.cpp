#include "solver/util/gmres.h"

#include <cmath>

namespace strad {

namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += a[i] * b[i];
  return sum;
}

// y += s x
void addScaled(std::vector<double>& y, double s, const std::vector<double>& x) {
  for (size_t i = 0; i < y.size(); ++i) y[i] += s * x[i];
}

// The Givens rotation (c, s) that zeroes b in (a, b).
void rotation(double a, double b, double& c, double& s) {
  const double r = std::hypot(a, b);
  c = r > 0 ? a / r : 1.0;
  s = r > 0 ? b / r : 0.0;
}

}  // namespace

GmresResult gmres(const LinearMap& apply, const std::vector<double>& b, std::vector<double>& x,
                  double target, int restart, int maxApplications,
                  const ResidualCorrection& correct) {
  const size_t n = b.size();
  const int m = restart < 1 ? 1 : restart;
  GmresResult result;
  // Each new direction is made in the slot it is kept in: A v_k goes to basis[k + 1], where it
  // is orthogonalised and normalised, so no vector besides the basis is needed.
  std::vector<std::vector<double>> basis(size_t(m) + 1, std::vector<double>(n));
  const size_t columns = size_t(m);
  std::vector<double> h((columns + 1) * columns), cs(columns), sn(columns), g(columns + 1);
  const auto H = [&](int i, int j) -> double& { return h[size_t(i) * size_t(m) + size_t(j)]; };
  while (true) {
    // r = b - A x starts a cycle.
    std::vector<double>& v0 = basis[0];
    apply(x, v0);
    ++result.applications;
    for (size_t i = 0; i < n; ++i) v0[i] = b[i] - v0[i];
    if (correct) correct(x, v0);
    const double beta = std::sqrt(dot(v0, v0));
    result.residual = beta;
    if (beta <= target) {
      result.reached = true;
      return result;
    }
    if (result.applications >= maxApplications) return result;
    for (double& v : v0) v /= beta;
    std::fill(g.begin(), g.end(), 0.0);
    g[0] = beta;
    int k = 0;
    for (; k < m && result.applications < maxApplications; ++k) {
      // Arnoldi with modified Gram-Schmidt.
      std::vector<double>& w = basis[size_t(k) + 1];
      apply(basis[size_t(k)], w);
      ++result.applications;
      for (int i = 0; i <= k; ++i) {
        H(i, k) = dot(w, basis[size_t(i)]);
        addScaled(w, -H(i, k), basis[size_t(i)]);
      }
      H(k + 1, k) = std::sqrt(dot(w, w));
      for (int i = 0; i < k; ++i) {
        const double a = H(i, k), c = H(i + 1, k);
        H(i, k) = cs[size_t(i)] * a + sn[size_t(i)] * c;
        H(i + 1, k) = -sn[size_t(i)] * a + cs[size_t(i)] * c;
      }
      rotation(H(k, k), H(k + 1, k), cs[size_t(k)], sn[size_t(k)]);
      H(k, k) = cs[size_t(k)] * H(k, k) + sn[size_t(k)] * H(k + 1, k);
      H(k + 1, k) = 0;
      g[size_t(k) + 1] = -sn[size_t(k)] * g[size_t(k)];
      g[size_t(k)] *= cs[size_t(k)];
      result.residual = std::abs(g[size_t(k) + 1]);
      const double norm = std::sqrt(dot(w, w));
      const bool breakdown = !(norm > 0);
      if (!breakdown)
        for (double& v : w) v /= norm;
      if (result.residual <= target || breakdown) {
        ++k;
        break;
      }
    }
    // x += V y, with H y = g solved by back substitution.
    std::vector<double> y(size_t(k), 0.0);
    for (int i = k - 1; i >= 0; --i) {
      double s = g[size_t(i)];
      for (int j = i + 1; j < k; ++j) s -= H(i, j) * y[size_t(j)];
      y[size_t(i)] = H(i, i) != 0 ? s / H(i, i) : 0.0;
    }
    for (int i = 0; i < k; ++i) addScaled(x, y[size_t(i)], basis[size_t(i)]);
    if (result.applications >= maxApplications) {
      result.reached = result.residual <= target;
      return result;
    }
  }
}

}  // namespace strad

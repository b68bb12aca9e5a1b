#include "core/gram_singular_values.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace vmsim {

namespace {

// The body of symmetricEigenvalues for a size k known at compile time (the loops unroll).
template <int k>
void eigenvaluesOfSize(const double* a_in, double* ev) {
  constexpr int N = k;
  double a[N][N];  // the lower triangle, a[r][c] with r >= c
  for (int c = 0; c < k; ++c)
    for (int r = c; r < k; ++r) a[r][c] = a_in[c * k + r];
  double d[N], e[N] = {};
  // Householder tridiagonalization: for column j, reflect a[j+1.., j] onto its first entry.
  for (int j = 0; j + 2 < k; ++j) {
    double tail = 0;
    for (int r = j + 2; r < k; ++r) tail += a[r][j] * a[r][j];
    const double x0 = a[j + 1][j];
    if (tail == 0) {
      e[j] = x0;
      continue;
    }
    const double norm = std::sqrt(x0 * x0 + tail);
    const double alpha = x0 > 0 ? -norm : norm;
    double v[N];
    v[j + 1] = x0 - alpha;
    for (int r = j + 2; r < k; ++r) v[r] = a[r][j];
    const double beta = 2.0 / (v[j + 1] * v[j + 1] + tail);  // H = I - beta v v^T
    // A <- H A H on the trailing block: p = beta A v, w = p - (beta/2)(v.p) v, A -= v w^T + w v^T.
    double p[N], vp = 0;
    for (int r = j + 1; r < k; ++r) {
      double s = 0;
      for (int c = j + 1; c <= r; ++c) s += a[r][c] * v[c];
      for (int c = r + 1; c < k; ++c) s += a[c][r] * v[c];
      p[r] = beta * s;
      vp += v[r] * p[r];
    }
    const double half = 0.5 * beta * vp;
    for (int r = j + 1; r < k; ++r) p[r] -= half * v[r];
    for (int c = j + 1; c < k; ++c)
      for (int r = c; r < k; ++r) a[r][c] -= v[r] * p[c] + p[r] * v[c];
    e[j] = alpha;
  }
  for (int i = 0; i < k; ++i) d[i] = a[i][i];
  if constexpr (k >= 2) e[k - 2] = a[k - 1][k - 2];
  // Implicit symmetric QR steps with a Wilkinson shift on the unreduced trailing block.
  const double eps = std::numeric_limits<double>::epsilon();
  int q = k - 1;
  for (int iter = 0; q > 0 && iter < 64 * N; ++iter) {
    for (int i = 0; i < q; ++i) {
      if (std::abs(e[i]) <= eps * (std::abs(d[i]) + std::abs(d[i + 1]))) e[i] = 0;
    }
    while (q > 0 && e[q - 1] == 0) --q;
    if (q == 0) break;
    int p = q - 1;
    while (p > 0 && e[p - 1] != 0) --p;
    const double dd = 0.5 * (d[q - 1] - d[q]);
    const double eq = e[q - 1];
    const double mu = d[q] - eq * eq / (dd + (dd >= 0 ? 1.0 : -1.0) * std::sqrt(dd * dd + eq * eq));
    double x = d[p] - mu, z = e[p];
    for (int i = p; i < q; ++i) {
      // Rotation in the (i, i+1) plane with G^T [x; z] = [r; 0].
      const double r = std::sqrt(x * x + z * z);
      const double c = r > 0 ? x / r : 1.0, s = r > 0 ? z / r : 0.0;
      if (i > p) e[i - 1] = r;  // the bulge is gone
      const double ai = d[i], bi = e[i], di = d[i + 1];
      d[i] = c * c * ai + 2 * c * s * bi + s * s * di;
      d[i + 1] = s * s * ai - 2 * c * s * bi + c * c * di;
      e[i] = c * s * (di - ai) + (c * c - s * s) * bi;
      if (i + 1 < q) {
        z = s * e[i + 1];  // the new bulge at (i, i+2)
        e[i + 1] *= c;
        x = e[i];
      }
    }
  }
  std::copy(d, d + k, ev);
  std::sort(ev, ev + k);
}

}  // namespace

void GramSingularValues::symmetricEigenvalues(const double* a, int k, double* ev) {
  switch (k) {
    case 1: ev[0] = a[0]; return;
    case 2: eigenvaluesOfSize<2>(a, ev); return;
    case 3: eigenvaluesOfSize<3>(a, ev); return;
    case 4: eigenvaluesOfSize<4>(a, ev); return;
    case 5: eigenvaluesOfSize<5>(a, ev); return;
    case 6: eigenvaluesOfSize<6>(a, ev); return;
    default: throw std::invalid_argument("symmetricEigenvalues: size " + std::to_string(k) + " is not 1..6");
  }
}

void GramSingularValues::compute(const Eigen::MatrixXd& J, Eigen::VectorXd* s, const Eigen::MatrixXd* gram_jjt) {
  const Eigen::Index k = std::min(J.rows(), J.cols());
  s->resize(k);
  if (k == 0) return;
  if (k <= 6) {
    const Eigen::MatrixXd* g = gram_jjt;
    if (!g) {
      if (J.rows() <= J.cols()) {
        gram_.noalias() = J * J.transpose();
      } else {
        gram_.noalias() = J.transpose() * J;
      }
      g = &gram_;
    }
    double ev[6];
    symmetricEigenvalues(g->data(), static_cast<int>(k), ev);
    // Well conditioned: sigma_i = sqrt(lambda_i), descending.
    if (ev[0] > kSvdBelowRatio * kSvdBelowRatio * ev[k - 1]) {
      for (Eigen::Index i = 0; i < k; ++i) (*s)[i] = std::sqrt(ev[k - 1 - i]);
      return;
    }
  }
  svd_.compute(J);
  *s = svd_.singularValues();
}

}  // namespace vmsim

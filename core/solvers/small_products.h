// The small dense products of the control tick as plain loops (m <= 6 task rows, n <= ~50 DOFs):
// at these sizes Eigen's dynamic-size products spend more on set-up (GEMM packing, the
// coefficient-based path's per-entry overhead) than on arithmetic. The row count m is a
// compile-time constant up to kUnrolledRows (the loops over it unroll), a runtime one above.
// The symmetric ones compute one triangle and mirror it, so their results are exactly
// symmetric. Sizes: B, J, Y m x n, N n x n, G and L m x m. No allocation once the outputs have
// their size.
#pragma once

#include <type_traits>

#include <Eigen/Core>

namespace vmsim {

constexpr Eigen::Index kUnrolledRows = 6;

namespace small_products {

// Calls f(std::integral_constant<Eigen::Index, M>) for m = M in 1..kUnrolledRows, else f(0) with
// the runtime count.
template <typename F>
void withRows(Eigen::Index m, F&& f) {
  switch (m) {
    case 1: f(std::integral_constant<Eigen::Index, 1>()); return;
    case 2: f(std::integral_constant<Eigen::Index, 2>()); return;
    case 3: f(std::integral_constant<Eigen::Index, 3>()); return;
    case 4: f(std::integral_constant<Eigen::Index, 4>()); return;
    case 5: f(std::integral_constant<Eigen::Index, 5>()); return;
    case 6: f(std::integral_constant<Eigen::Index, 6>()); return;
    default: f(std::integral_constant<Eigen::Index, 0>()); return;
  }
}

// The rows: M where known at compile time, else m.
template <typename M>
constexpr Eigen::Index rows(M, Eigen::Index m) {
  return M::value ? M::value : m;
}

}  // namespace small_products

// G = B B^T (m x m, symmetric). G may be any (fixed or dynamic) m x m matrix.
template <typename Gram>
void gramOfRows(const Eigen::MatrixXd& B, Gram* G) {
  G->resize(B.rows(), B.rows());
  small_products::withRows(B.rows(), [&](auto M) {
    const Eigen::Index m = small_products::rows(M, B.rows()), n = B.cols();
    const double* b = B.data();  // column-major: B(i, k) = b[i + k m]
    for (Eigen::Index j = 0; j < m; ++j) {
      for (Eigen::Index i = j; i < m; ++i) {
        double s = 0;
        for (Eigen::Index k = 0; k < n; ++k) s += b[i + k * m] * b[j + k * m];
        (*G)(i, j) = s;
        (*G)(j, i) = s;
      }
    }
  });
}

// A = J N (m x n): a column of A summed in registers, in k order.
inline void multiplyRowsBy(const Eigen::MatrixXd& J, const Eigen::MatrixXd& N, Eigen::MatrixXd* A) {
  A->resize(J.rows(), N.cols());
  small_products::withRows(J.rows(), [&](auto M) {
    if constexpr (M.value == 0) {
      A->noalias() = J.lazyProduct(N);
    } else {
      const Eigen::Index p = J.cols(), n = N.cols();
      for (Eigen::Index c = 0; c < n; ++c) {
        double acc[M.value] = {};
        const double* nc = N.data() + c * N.rows();  // column c of N
        for (Eigen::Index k = 0; k < p; ++k) {
          const double* jk = J.data() + k * M.value;  // column k of J
          for (Eigen::Index i = 0; i < M.value; ++i) acc[i] += jk[i] * nc[k];
        }
        for (Eigen::Index i = 0; i < M.value; ++i) (*A)(i, c) = acc[i];
      }
    }
  });
}

// Y = L^-1 Y in place (L lower triangular m x m, its upper part not read; Y m x n): forward
// substitution column by column.
inline void forwardSubstitute(const Eigen::MatrixXd& L, Eigen::MatrixXd* Y) {
  small_products::withRows(Y->rows(), [&](auto M) {
    const Eigen::Index m = small_products::rows(M, Y->rows()), n = Y->cols();
    for (Eigen::Index c = 0; c < n; ++c) {
      double* y = Y->data() + c * m;
      for (Eigen::Index i = 0; i < m; ++i) {
        double s = y[i];
        for (Eigen::Index k = 0; k < i; ++k) s -= L(i, k) * y[k];
        y[i] = s * (1.0 / L(i, i));
      }
    }
  });
}

// N -= Y^T Y for a symmetric N (n x n): one triangle from the dot products of Y's columns, mirrored.
inline void subtractGramOfColumns(const Eigen::MatrixXd& Y, Eigen::MatrixXd* N) {
  small_products::withRows(Y.rows(), [&](auto M) {
    const Eigen::Index m = small_products::rows(M, Y.rows()), n = Y.cols();
    const double* y = Y.data();  // column i of Y: y + i m
    double* nd = N->data();      // N(i, j) = nd[i + j n]
    for (Eigen::Index j = 0; j < n; ++j) {
      const double* yj = y + j * m;
      for (Eigen::Index i = j; i < n; ++i) {
        const double* yi = y + i * m;
        double s = 0;
        for (Eigen::Index r = 0; r < m; ++r) s += yi[r] * yj[r];
        nd[i + j * n] -= s;
        nd[j + i * n] = nd[i + j * n];
      }
    }
  });
}

}  // namespace vmsim

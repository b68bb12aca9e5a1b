#include "core/solvers/in_order_products.h"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace vmsim {

namespace {

// A = J N with R rows: the R sums of a column of A in registers, each in k order.
template <int R>
void multiplyInOrderRows(const Eigen::MatrixXd& J, const Eigen::MatrixXd& N, Eigen::MatrixXd* A) {
  const Eigen::Index n = J.cols();
  const double* __restrict jp = J.data();
  for (Eigen::Index j = 0; j < N.cols(); ++j) {
    const double* __restrict nj = N.col(j).data();
    double acc[R];
    for (int i = 0; i < R; ++i) acc[i] = jp[i] * nj[0];
    for (Eigen::Index k = 1; k < n; ++k) {
      const double nkj = nj[k];
      for (int i = 0; i < R; ++i) acc[i] += jp[k * R + i] * nkj;
    }
    double* __restrict a = A->col(j).data();
    for (int i = 0; i < R; ++i) a[i] = acc[i];
  }
}

}  // namespace

void multiplyInOrder(const Eigen::MatrixXd& J, const Eigen::MatrixXd& N, Eigen::MatrixXd* A) {
  A->resize(J.rows(), N.cols());  // a no-op once sized (reserve())
  switch (J.rows()) {
    case 1: multiplyInOrderRows<1>(J, N, A); return;
    case 2: multiplyInOrderRows<2>(J, N, A); return;
    case 3: multiplyInOrderRows<3>(J, N, A); return;
    case 4: multiplyInOrderRows<4>(J, N, A); return;
    case 5: multiplyInOrderRows<5>(J, N, A); return;
    case 6: multiplyInOrderRows<6>(J, N, A); return;
    default: A->noalias() = J.lazyProduct(N); return;
  }
}

namespace {

// G = B B^T with R rows: a column's R sums in registers, each in k order.
template <int R, typename Gram>
void gramInOrderRows(const Eigen::MatrixXd& B, Gram* G) {
  const Eigen::Index n = B.cols();
  if (n == 0) {  // no products: Eigen's zeros
    G->setZero();
    return;
  }
  const double* __restrict b = B.data();  // B(i, k) = b[i + k R]
  for (int j = 0; j < R; ++j) {
    double* __restrict g = G->col(j).data();
    // Eigen's two-row packets of this column: from its first 16-byte aligned coefficient
    const int peel = static_cast<int>((reinterpret_cast<std::uintptr_t>(g) / sizeof(double)) % 2);
    const int packets_end = peel + 2 * ((R - peel) / 2);
    double acc[R];
    for (int i = 0; i < R; ++i) acc[i] = b[i] * b[j];
    for (int i = peel; i < packets_end; ++i) acc[i] = 0.0 + acc[i];
    for (Eigen::Index k = 1; k < n; ++k) {
      const double bjk = b[j + k * R];
      for (int i = 0; i < R; ++i) acc[i] += b[i + k * R] * bjk;
    }
    for (int i = 0; i < R; ++i) g[i] = acc[i];
  }
}

}  // namespace

void gramInOrder(const Eigen::MatrixXd& B, Eigen::MatrixXd* G) {
  const Eigen::Index m = B.rows();
  G->resize(m, m);  // a no-op once sized
  switch (m) {
    case 0: return;
    case 1: gramInOrderRows<1>(B, G); return;
    case 2: gramInOrderRows<2>(B, G); return;
    case 3: gramInOrderRows<3>(B, G); return;
    case 4: gramInOrderRows<4>(B, G); return;
    case 5: gramInOrderRows<5>(B, G); return;
    default: G->noalias() = B.lazyProduct(B.transpose()); return;  // the expression itself
  }
}

namespace {

template <int R, typename Gram>
void fixedGramInOrder(const Eigen::MatrixXd& B, Gram* G) {
  if (B.rows() != R) {
    throw std::invalid_argument("gramInOrder: " + std::to_string(B.rows()) + " rows for a " + std::to_string(R) + " x " +
                                std::to_string(R) + " result");
  }
  gramInOrderRows<R>(B, G);
}

}  // namespace

void gramInOrder(const Eigen::MatrixXd& B, Eigen::Matrix2d* G) { fixedGramInOrder<2>(B, G); }
void gramInOrder(const Eigen::MatrixXd& B, Eigen::Matrix3d* G) { fixedGramInOrder<3>(B, G); }

void forwardSubstituteInOrder(const Eigen::MatrixXd& L, Eigen::MatrixXd* Y) {
  const Eigen::Index m = Y->rows();
  for (Eigen::Index c = 0; c < Y->cols(); ++c) {
    double* y = Y->col(c).data();
    for (Eigen::Index i = 0; i < m; ++i) {
      double v = y[i];
      for (Eigen::Index k = 0; k < i; ++k) v -= L(i, k) * y[k];
      y[i] = v * (1.0 / L(i, i));
    }
  }
}

namespace {

// N -= Y^T Y with R rows of Y: each coefficient's sum in k order, then subtracted.
template <int R>
void subtractGramInOrderRows(const Eigen::MatrixXd& Y, Eigen::MatrixXd* N) {
  const Eigen::Index n = Y.cols();
  const double* __restrict y = Y.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double* __restrict yj = y + j * R;
    double* __restrict nj = N->col(j).data();
    for (Eigen::Index i = 0; i < n; ++i) {
      const double* __restrict yi = y + i * R;
      double s = yi[0] * yj[0];
      for (int k = 1; k < R; ++k) s += yi[k] * yj[k];
      nj[i] -= s;
    }
  }
}

}  // namespace

void subtractGramInOrder(const Eigen::MatrixXd& Y, Eigen::MatrixXd* N) {
  switch (Y.rows()) {
    case 1: subtractGramInOrderRows<1>(Y, N); return;
    case 2: subtractGramInOrderRows<2>(Y, N); return;
    default: subtractGramInOrderRows<3>(Y, N); return;
  }
}

}  // namespace vmsim

// Small products of the task-priority tick as plain loops, each coefficient summed (or
// subtracted) in the order Eigen's own code uses for these shapes, so the numbers are the
// same bit for bit (tests/core/solvers/in_order_products_test.cc; and every shipped config's
// log.csv), without Eigen's dynamic-size per-coefficient overhead (the 3-level UVMS tick
// ~20% fewer instructions, docs/performance.md). Sizes: J, Y m x n, N n x n, L m x m.
#pragma once

#include <Eigen/Core>

namespace vmsim {

// A = J N: A(i, j) = J(i, 0) N(0, j) + J(i, 1) N(1, j) + ... in k order, as J.lazyProduct(N)
// (any m; the sums of a column of A in registers up to 6 rows). A is resized to m x n_cols(N).
void multiplyInOrder(const Eigen::MatrixXd& J, const Eigen::MatrixXd& N, Eigen::MatrixXd* A);

// G = B B^T (m x m), as G.noalias() = B.lazyProduct(B.transpose()) and as B * B.transpose(),
// as a loop up to kInOrderGramRows rows (above, Eigen's GEMM orders the sums differently, and
// the lazy expression itself runs). Each coefficient summed in k order. Eigen computes the rows of a column of G
// two at a time from its first 16-byte aligned coefficient on, and those sums start from 0
// (0 + B(i,0) B(j,0): a -0 becomes +0); the other rows start from the first product. The
// same here, from G's own addresses, so that signed zeros agree too. G is resized.
void gramInOrder(const Eigen::MatrixXd& B, Eigen::MatrixXd* G);
constexpr Eigen::Index kInOrderGramRows = 5;
// The same into a fixed-size G (B has 2 or 3 rows), as G.noalias() = B * B.transpose() (the dls
// solver's fixed-size paths): the same rule, from G's own (stack) addresses.
void gramInOrder(const Eigen::MatrixXd& B, Eigen::Matrix2d* G);
void gramInOrder(const Eigen::MatrixXd& B, Eigen::Matrix3d* G);

// Rows up to which the two below follow Eigen's order (above it Eigen blocks and pairs the
// sums differently: callers use Eigen's own code there).
constexpr Eigen::Index kInOrderRows = 3;

// Y = L^-1 Y in place, L lower triangular (its strictly upper part is not read): per column,
// y_i = (y_i - L(i,0) y_0 - L(i,1) y_1 - ...) * (1 / L(i,i)), as L.triangularView<Lower>()
// .solveInPlace(Y) for m <= kInOrderRows.
void forwardSubstituteInOrder(const Eigen::MatrixXd& L, Eigen::MatrixXd* Y);

// N -= Y^T Y: N(i, j) -= (Y(0,i) Y(0,j) + Y(1,i) Y(1,j) + ...), as
// N.noalias() -= Y.transpose().lazyProduct(Y) for m <= kInOrderRows (1 <= m).
void subtractGramInOrder(const Eigen::MatrixXd& Y, Eigen::MatrixXd* N);

}  // namespace vmsim

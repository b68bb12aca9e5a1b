// The in-order loops against the Eigen expressions they replace, bit for bit, on random
// matrices of the task-priority tick's shapes (m rows of n = 5..14 DOFs), with exact zeros
// among the entries: a build whose compiler flags let the two orders part (FMA contraction,
// reassociation) fails here rather than changing log.csv's last digits unnoticed.
#include "core/solvers/in_order_products.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <random>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace vmsim {
namespace {

Eigen::MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, std::mt19937* rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < M.size(); ++i) M(i) = (*rng)() % 7 == 0 ? 0.0 : g(*rng);
  return M;
}

// The same doubles, bit for bit (also the sign of a zero).
void expectIdentical(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    ASSERT_TRUE(a(i) == b(i) && std::signbit(a(i)) == std::signbit(b(i)))
        << what << " coefficient " << i << ": " << a(i) << " vs " << b(i);
  }
}

TEST(InOrderProducts, MultiplyIsEigensLazyProductBitForBit) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 400; ++trial) {
    const int m = 1 + trial % 8, n = 5 + trial % 10;  // 7 and 8 rows: Eigen's own product
    const Eigen::MatrixXd J = randomMatrix(m, n, &rng), N = randomMatrix(n, n, &rng);
    Eigen::MatrixXd expected(m, n), got;
    expected.noalias() = J.lazyProduct(N);
    multiplyInOrder(J, N, &got);
    expectIdentical(got, expected, std::to_string(m) + "x" + std::to_string(n));
  }
}

// Mostly zeros of both signs, so that whole sums are zeros and their signs tell the orders
// (and where a sum starts from 0) apart.
Eigen::MatrixXd sparseSignedMatrix(Eigen::Index rows, Eigen::Index cols, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < M.size(); ++i) {
    const double r = u(*rng);
    M(i) = r < -0.4 ? 0.0 : r < 0.0 ? -0.0 : u(*rng) * std::pow(10.0, 3 * u(*rng));
  }
  return M;
}

TEST(InOrderProducts, GramIsEigensProductBitForBitSignedZerosIncluded) {
  std::mt19937 rng(9);
  for (int m = 1; m <= kInOrderGramRows; ++m) {
    for (int n = 1; n <= 14; ++n) {
      for (int trial = 0; trial < 40; ++trial) {
        const Eigen::MatrixXd B = trial < 20 ? sparseSignedMatrix(m, n, &rng) : randomMatrix(m, n, &rng);
        const std::string what = std::to_string(m) + "x" + std::to_string(n) + " trial " + std::to_string(trial);
        Eigen::MatrixXd lazy(m, m), product(m, m), got;
        lazy.noalias() = B.lazyProduct(B.transpose());
        gramInOrder(B, &got);
        expectIdentical(got, lazy, what + " (lazyProduct)");
        product.noalias() = B * B.transpose();
        expectIdentical(got, product, what + " (operator*)");
      }
    }
  }
  for (int n = 15; n <= 64; ++n) {  // long chains (48-joint DH benches), up to the rows bound
    const Eigen::MatrixXd B = randomMatrix(kInOrderGramRows, n, &rng);
    Eigen::MatrixXd product(B.rows(), B.rows()), got;
    product.noalias() = B * B.transpose();
    gramInOrder(B, &got);
    expectIdentical(got, product, "5x" + std::to_string(n));
  }
}

// A fixed-size result on the stack is 16-byte aligned or not, as it falls: both placements,
// each against Eigen's own product into that same object (Matrix2d is always aligned: Eigen
// declares it so).
template <typename Gram>
void expectFixedGramAsEigen(const Eigen::MatrixXd& B, Gram* G, const std::string& what) {
  G->noalias() = B * B.transpose();
  const Eigen::MatrixXd expected = *G;
  G->setConstant(7.0);
  gramInOrder(B, G);
  expectIdentical(Eigen::MatrixXd(*G), expected, what);
}

template <int M, typename Gram>
void fixedGramTrials(std::mt19937* rng) {
  struct alignas(16) Aligned { Gram g; } aligned;
  struct alignas(16) Offset { double pad; Gram g; } offset;  // g at 8 bytes past a 16-byte boundary
  const bool may_be_offset = alignof(Gram) < 16;
  ASSERT_EQ(reinterpret_cast<std::uintptr_t>(aligned.g.data()) % 16, 0u);
  ASSERT_EQ(reinterpret_cast<std::uintptr_t>(offset.g.data()) % 16, may_be_offset ? 8u : 0u);
  for (int n = 1; n <= 14; ++n) {
    for (int trial = 0; trial < 40; ++trial) {
      const Eigen::MatrixXd B = trial < 20 ? sparseSignedMatrix(M, n, rng) : randomMatrix(M, n, rng);
      const std::string what = std::to_string(M) + "x" + std::to_string(n) + " trial " + std::to_string(trial);
      expectFixedGramAsEigen(B, &aligned.g, what + " (aligned)");
      expectFixedGramAsEigen(B, &offset.g, what + " (offset)");
    }
  }
  EXPECT_THROW(gramInOrder(Eigen::MatrixXd::Ones(M + 1, 4), &aligned.g), std::invalid_argument);
}

TEST(InOrderProducts, FixedSizeGramIsEigensProductBitForBitAtEitherAlignment) {
  std::mt19937 rng(10);
  fixedGramTrials<2, Eigen::Matrix2d>(&rng);
  fixedGramTrials<3, Eigen::Matrix3d>(&rng);
}

TEST(InOrderProducts, ForwardSubstitutionIsEigensTriangularSolveBitForBit) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 300; ++trial) {
    const int m = 1 + trial % static_cast<int>(kInOrderRows), n = 5 + trial % 10;
    const Eigen::MatrixXd B = randomMatrix(m, n, &rng);
    Eigen::MatrixXd G = B * B.transpose();
    G.diagonal().array() += 0.1;
    const Eigen::LLT<Eigen::MatrixXd> llt(G);
    Eigen::MatrixXd expected = B, got = B;
    llt.matrixL().solveInPlace(expected);
    forwardSubstituteInOrder(llt.matrixLLT(), &got);  // its upper part holds other numbers: not read
    expectIdentical(got, expected, std::to_string(m) + "x" + std::to_string(n));
  }
}

TEST(InOrderProducts, SubtractGramIsEigensLazyProductBitForBit) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 300; ++trial) {
    const int m = 1 + trial % static_cast<int>(kInOrderRows), n = 5 + trial % 10;
    const Eigen::MatrixXd Y = randomMatrix(m, n, &rng), N = randomMatrix(n, n, &rng);
    Eigen::MatrixXd expected = N, got = N;
    expected.noalias() -= Y.transpose().lazyProduct(Y);
    subtractGramInOrder(Y, &got);
    expectIdentical(got, expected, std::to_string(m) + "x" + std::to_string(n));
  }
}

}  // namespace
}  // namespace vmsim

// Tests of lp::MarkowitzLu: the factors multiply back to the permuted matrix, keep the shape
// and the pivot threshold they promise, add no fill on triangular matrices, and find exactly
// n - rank(B) dependent columns (rank by Eigen's full-pivoting LU).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "lp/markowitz_lu.hpp"

using discern::lp::MarkowitzLu;
using discern::lp::MarkowitzOptions;
using discern::lp::TriangularFactors;

namespace {

/// A square matrix by compressed columns, and its dense copy.
struct Matrix {
  int n = 0;
  std::vector<int> start{0}, index;
  std::vector<double> value;
  Eigen::MatrixXd dense() const {
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, n);
    for (int j = 0; j < n; ++j)
      for (int t = start[j]; t < start[j + 1]; ++t) b(index[t], j) += value[t];
    return b;
  }
};

Matrix fromDense(const Eigen::MatrixXd& b) {
  Matrix m;
  m.n = static_cast<int>(b.rows());
  for (int j = 0; j < m.n; ++j) {
    for (int i = 0; i < m.n; ++i)
      if (b(i, j) != 0.0) m.index.push_back(i), m.value.push_back(b(i, j));
    m.start.push_back(static_cast<int>(m.index.size()));
  }
  return m;
}

/// Random sparse n x n matrix with about `per_column` entries a column, values in [-1, 1], and
/// a share of unit columns (logicals), rows and columns shuffled.
Eigen::MatrixXd randomSparse(int n, int per_column, double unit_share, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), p(0.0, 1.0);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    if (p(rng) < unit_share) {
      b(j, j) = 1.0;
      continue;
    }
    b(j, j) = 2.0 + u(rng);  // a diagonal keeps most of these nonsingular
    for (int e = 1; e < per_column; ++e) b(static_cast<int>(rng() % n), j) = u(rng);
  }
  std::vector<int> rows(n), cols(n);
  for (int k = 0; k < n; ++k) rows[k] = cols[k] = k;
  std::shuffle(rows.begin(), rows.end(), rng);
  std::shuffle(cols.begin(), cols.end(), rng);
  Eigen::MatrixXd out(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) out(rows[i], cols[j]) = b(i, j);
  return out;
}

/// Checks the contract of a nonsingular factorization: permutations, the triangular shape,
/// |l_ik| <= 1 / threshold, and P B Q = L U to rounding.
void checkFactors(const Eigen::MatrixXd& b, const TriangularFactors& f, double threshold) {
  const int n = static_cast<int>(b.rows());
  REQUIRE(f.n == n);
  std::vector<int> rows = f.row_of_pivot, cols = f.column_of_pivot;
  std::sort(rows.begin(), rows.end());
  std::sort(cols.begin(), cols.end());
  for (int k = 0; k < n; ++k) {
    REQUIRE(rows[k] == k);
    REQUIRE(cols[k] == k);
  }
  Eigen::MatrixXd l = Eigen::MatrixXd::Identity(n, n), u = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) {
    for (int t = f.l_start[k]; t < f.l_start[k + 1]; ++t) {
      REQUIRE(f.l_index[t] > k);
      CHECK(std::abs(f.l_value[t]) <= 1.0 / threshold * (1.0 + 1e-12));
      l(f.l_index[t], k) = f.l_value[t];
    }
    for (int t = f.u_start[k]; t < f.u_start[k + 1]; ++t) {
      REQUIRE(f.u_index[t] < k);
      u(f.u_index[t], k) = f.u_value[t];
    }
    u(k, k) = f.u_diagonal[k];
  }
  Eigen::MatrixXd pbq(n, n);
  for (int k = 0; k < n; ++k)
    for (int c = 0; c < n; ++c) pbq(k, c) = b(f.row_of_pivot[k], f.column_of_pivot[c]);
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  CHECK((l * u - pbq).cwiseAbs().maxCoeff() <= 1e-12 * scale * n);
}

int rankOf(const Eigen::MatrixXd& b) {
  Eigen::FullPivLU<Eigen::MatrixXd> lu(b);
  lu.setThreshold(1e-10);
  return static_cast<int>(lu.rank());
}

}  // namespace

TEST_CASE("Markowitz LU: L U is the permuted matrix, with the threshold's bound on L",
          "[lp][markowitz]") {
  std::mt19937_64 rng(20261224);
  MarkowitzLu lu;
  for (int n : {1, 2, 7, 30, 120}) {
    for (int per_column : {1, 2, 4, 8}) {
      for (double unit_share : {0.0, 0.5}) {
        const Eigen::MatrixXd b = randomSparse(n, per_column, unit_share, rng);
        if (rankOf(b) < n) continue;
        INFO("n = " << n << ", " << per_column << " per column, units " << unit_share);
        const Matrix m = fromDense(b);
        TriangularFactors f;
        REQUIRE(lu.factorize(n, m.start.data(), m.index.data(), m.value.data(),
                             MarkowitzOptions{}, f) == 0);
        checkFactors(b, f, MarkowitzOptions{}.pivot_threshold);
      }
    }
  }
}

TEST_CASE("Markowitz LU: a dense matrix, and the threshold 1 (partial pivoting)",
          "[lp][markowitz]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 40;
  Eigen::MatrixXd b(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) b(i, j) = u(rng);
  const Matrix m = fromDense(b);
  for (double threshold : {0.1, 1.0}) {
    MarkowitzOptions options;
    options.pivot_threshold = threshold;
    MarkowitzLu lu;
    TriangularFactors f;
    REQUIRE(lu.factorize(n, m.start.data(), m.index.data(), m.value.data(), options, f) == 0);
    checkFactors(b, f, threshold);
  }
}

TEST_CASE("Markowitz LU: permuted triangular matrices factor without fill", "[lp][markowitz]") {
  // A lower triangular matrix with rows and columns shuffled: every step has a row or column
  // singleton (Markowitz count 0), so L + U hold exactly the matrix's entries.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.5, 1.0);
  for (int n : {5, 50, 400}) {
    Eigen::MatrixXd t = Eigen::MatrixXd::Zero(n, n);
    long entries = 0;
    for (int j = 0; j < n; ++j) {
      t(j, j) = u(rng);
      for (int e = 0; e < 3; ++e) {
        const int i = j + 1 + static_cast<int>(rng() % 10);
        if (i < n) t(i, j) = -u(rng);
      }
    }
    std::vector<int> rows(n), cols(n);
    for (int k = 0; k < n; ++k) rows[k] = cols[k] = k;
    std::shuffle(rows.begin(), rows.end(), rng);
    std::shuffle(cols.begin(), cols.end(), rng);
    Eigen::MatrixXd b(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) b(rows[i], cols[j]) = t(i, j);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) entries += b(i, j) != 0.0;
    const Matrix m = fromDense(b);
    MarkowitzLu lu;
    TriangularFactors f;
    REQUIRE(lu.factorize(n, m.start.data(), m.index.data(), m.value.data(), MarkowitzOptions{},
                         f) == 0);
    CHECK(f.nonzeros() == entries);
    checkFactors(b, f, 0.1);
  }
}

TEST_CASE("Markowitz LU: dependent columns are n - rank, and logicals of the unpivoted rows "
          "complete the rest to a nonsingular matrix", "[lp][markowitz][singular]") {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MarkowitzLu lu;
  for (int rep = 0; rep < 40; ++rep) {
    const int n = 5 + static_cast<int>(rng() % 60);
    Eigen::MatrixXd b = randomSparse(n, 1 + static_cast<int>(rng() % 3), 0.2, rng);
    // Dependent columns: copies, combinations and empty columns.
    const int dependent = 1 + static_cast<int>(rng() % 4);
    for (int d = 0; d < dependent; ++d) {
      const int target = static_cast<int>(rng() % n);
      const int a = static_cast<int>(rng() % n), c = static_cast<int>(rng() % n);
      switch (rng() % 3) {
        case 0: b.col(target) = -2.0 * b.col(a); break;
        case 1: b.col(target) = b.col(a) + 0.5 * b.col(c); break;
        default: b.col(target).setZero(); break;
      }
    }
    const int rank = rankOf(b);
    const Matrix m = fromDense(b);
    TriangularFactors f;
    INFO("n = " << n << ", rank " << rank);
    const int found = lu.factorize(n, m.start.data(), m.index.data(), m.value.data(),
                                   MarkowitzOptions{}, f);
    REQUIRE(found == n - rank);
    if (found == 0) continue;
    REQUIRE(static_cast<int>(lu.unpivotedRows().size()) == found);
    Eigen::MatrixXd repaired = b;
    for (int t = 0; t < found; ++t) {
      repaired.col(lu.dependentColumns()[t]).setZero();
      repaired(lu.unpivotedRows()[t], lu.dependentColumns()[t]) = 1.0;
    }
    CHECK(rankOf(repaired) == n);
    const Matrix r = fromDense(repaired);
    TriangularFactors g;
    REQUIRE(lu.factorize(n, r.start.data(), r.index.data(), r.value.data(), MarkowitzOptions{},
                         g) == 0);
    checkFactors(repaired, g, 0.1);
  }
}

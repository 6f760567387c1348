// Tests of core::SparseMatrix: fromTriplets (duplicates summed, zeros dropped, rows sorted), the
// transpose, and the products, all against a dense computation.
#include <catch2/catch.hpp>
#include <random>

#include "core/sparse_matrix.hpp"

using namespace discern::core;

namespace {
using Dense = std::vector<std::vector<double>>;  // [row][col]

Dense toDense(const SparseMatrix& a) {
  Dense d(a.rows, std::vector<double>(a.cols, 0.0));
  for (int j = 0; j < a.cols; ++j)
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) d[a.index[k]][j] += a.value[k];
  return d;
}

/// The structural promises of the CSC form: sizes, sorted unique rows, no explicit zeros.
void requireWellFormed(const SparseMatrix& a) {
  REQUIRE(a.start.size() == static_cast<std::size_t>(a.cols + 1));
  REQUIRE(a.start.front() == 0);
  REQUIRE(a.start.back() == a.nonzeros());
  REQUIRE(a.value.size() == a.index.size());
  for (int j = 0; j < a.cols; ++j) {
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) {
      CHECK(a.index[k] >= 0);
      CHECK(a.index[k] < a.rows);
      CHECK(a.value[k] != 0.0);
      if (k > a.start[j]) CHECK(a.index[k - 1] < a.index[k]);
    }
  }
}

/// A random matrix with duplicates and explicit zeros among its triplets, and its dense twin.
std::pair<std::vector<Triplet>, Dense> randomTriplets(int rows, int cols, int count,
                                                      unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> r(0, rows - 1), c(0, cols - 1), v(-3, 3);
  std::vector<Triplet> t;
  Dense d(rows, std::vector<double>(cols, 0.0));
  for (int k = 0; k < count; ++k) {
    const Triplet e{r(gen), c(gen), static_cast<double>(v(gen))};  // small integers: exact sums
    t.push_back(e);
    d[e.row][e.col] += e.value;
  }
  return {t, d};
}
}  // namespace

TEST_CASE("fromTriplets sums duplicates and drops zeros", "[sparse]") {
  const SparseMatrix a = SparseMatrix::fromTriplets(
      3, 3,
      {{2, 0, 1.0}, {0, 0, 2.0}, {2, 0, 4.0}, {1, 1, 0.0}, {0, 2, 3.0}, {0, 2, -3.0}, {1, 2, 7.0}});
  requireWellFormed(a);
  CHECK(a.start == std::vector<int>{0, 2, 2, 3});
  CHECK(a.index == std::vector<int>{0, 2, 1});
  CHECK(a.value == std::vector<double>{2.0, 5.0, 7.0});
  CHECK(a.columnLength(0) == 2);
  CHECK(a.columnLength(1) == 0);  // only an explicit zero
  CHECK(a.columnLength(2) == 1);  // 3 - 3 cancelled
}

TEST_CASE("empty matrices", "[sparse]") {
  const SparseMatrix a = SparseMatrix::fromTriplets(2, 0, {});
  requireWellFormed(a);
  const SparseMatrix b = SparseMatrix::fromTriplets(0, 3, {});
  requireWellFormed(b);
  const SparseMatrix t = b.transposed();
  CHECK(t.rows == 3);
  CHECK(t.cols == 0);
  std::vector<double> y(2, 1.0);
  a.multiplyAdd({}, y);
  CHECK(y == std::vector<double>{1.0, 1.0});
}

TEST_CASE("random matrices agree with the dense computation", "[sparse]") {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const int rows = 7 + seed, cols = 11 - seed;
    auto [triplets, d] = randomTriplets(rows, cols, 60, seed);
    const SparseMatrix a = SparseMatrix::fromTriplets(rows, cols, triplets);
    requireWellFormed(a);
    CHECK(toDense(a) == d);

    const SparseMatrix t = a.transposed();
    requireWellFormed(t);
    CHECK(t.rows == cols);
    CHECK(t.cols == rows);
    CHECK(t.nonzeros() == a.nonzeros());
    const Dense dt = toDense(t);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) CHECK(dt[j][i] == d[i][j]);
    CHECK(toDense(t.transposed()) == d);

    std::vector<double> x(cols), u(rows);
    for (int j = 0; j < cols; ++j) x[j] = 0.5 * j - 1.0;
    for (int i = 0; i < rows; ++i) u[i] = 2.0 - 0.25 * i;

    // y = 1 + 2 A x, dense: y_i = 1 + 2 sum_j d_ij x_j
    std::vector<double> y(rows, 1.0);
    a.multiplyAdd(x, y, 2.0);
    for (int i = 0; i < rows; ++i) {
      double s = 1.0;
      for (int j = 0; j < cols; ++j) s += 2.0 * d[i][j] * x[j];
      CHECK(y[i] == Approx(s));
    }
    // z = -1 - A^T u, dense: z_j = -1 - sum_i d_ij u_i; columnDot gives sum_i d_ij u_i
    std::vector<double> z(cols, -1.0);
    a.transposeMultiplyAdd(u, z, -1.0);
    for (int j = 0; j < cols; ++j) {
      double s = 0.0;
      for (int i = 0; i < rows; ++i) s += d[i][j] * u[i];
      CHECK(z[j] == Approx(-1.0 - s));
      CHECK(a.columnDot(j, u) == Approx(s));
    }
  }
}

// Tests of lp::BasisFactorization: a Markowitz or KLU factorization + Forrest-Tomlin updates, or
// KLU + product-form updates, checked against dense Eigen LU solves of the same basis, fresh
// factorizations after every update, and each other (the update tests run once per method).
#include <catch2/catch.hpp>
#include <zlib.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/sparse_matrix.hpp"
#include "lp/basis_factorization.hpp"
#include "tests/support/test_data.hpp"

using discern::core::SparseMatrix;
using discern::core::Triplet;
using discern::lp::BasisFactorization;
using discern::lp::BasisUpdate;
using discern::lp::FreshLu;
using discern::lp::ScatteredVector;

namespace {

/// The three ways the factors are kept: a fresh LU (Markowitz or KLU) and an update.
enum class Method { MarkowitzForrestTomlin, KluForrestTomlin, KluProductForm };

void useMethod(BasisFactorization& f, Method method) {
  auto options = f.options();
  options.update = method == Method::KluProductForm ? BasisUpdate::ProductForm
                                                    : BasisUpdate::ForrestTomlin;
  options.fresh_lu = method == Method::MarkowitzForrestTomlin ? FreshLu::Markowitz : FreshLu::Klu;
  f.setOptions(options);
}
void useUpdate(BasisFactorization& f, BasisUpdate update) {
  useMethod(f, update == BasisUpdate::ForrestTomlin ? Method::MarkowitzForrestTomlin
                                                    : Method::KluProductForm);
}

const char* nameOf(Method method) {
  switch (method) {
    case Method::MarkowitzForrestTomlin: return "Markowitz + Forrest-Tomlin";
    case Method::KluForrestTomlin: return "KLU + Forrest-Tomlin";
    case Method::KluProductForm: return "KLU + product form";
  }
  return "";
}

constexpr double kSolveTol = 1e-10;  // relative error of a solve against the dense reference

// ---------------------------------------------------------------------------------------------
// Helpers: dense B, B x, random vectors, errors.

Eigen::MatrixXd denseBasis(const SparseMatrix& a, const std::vector<int>& basic) {
  const int m = a.rows;
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, m);
  for (int k = 0; k < m; ++k) {
    const int j = basic[k];
    if (j < a.cols) {
      for (int t = a.start[j]; t < a.start[j + 1]; ++t) b(a.index[t], k) = a.value[t];
    } else {
      b(j - a.cols, k) = 1.0;
    }
  }
  return b;
}

// y = B x, sparse.
std::vector<double> basisTimes(const SparseMatrix& a, const std::vector<int>& basic,
                               const std::vector<double>& x) {
  std::vector<double> y(a.rows, 0.0);
  for (int k = 0; k < a.rows; ++k) {
    const int j = basic[k];
    if (j < a.cols) {
      for (int t = a.start[j]; t < a.start[j + 1]; ++t) y[a.index[t]] += a.value[t] * x[k];
    } else {
      y[j - a.cols] += x[k];
    }
  }
  return y;
}

// y = B^T x, sparse.
std::vector<double> basisTransposeTimes(const SparseMatrix& a, const std::vector<int>& basic,
                                        const std::vector<double>& x) {
  std::vector<double> y(a.rows, 0.0);
  for (int k = 0; k < a.rows; ++k) {
    const int j = basic[k];
    y[k] = j < a.cols ? a.columnDot(j, x) : x[j - a.cols];
  }
  return y;
}

double infNorm(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s = std::max(s, std::abs(x));
  return s;
}

// ||x - ref||_inf / max(1, ||ref||_inf)
double relativeError(const std::vector<double>& x, const Eigen::VectorXd& ref) {
  double err = 0.0;
  for (int i = 0; i < ref.size(); ++i) err = std::max(err, std::abs(x[i] - ref[i]));
  return err / std::max(1.0, ref.lpNorm<Eigen::Infinity>());
}

// ||B x - b||_inf / (||b||_inf + ||x||_inf max|B|): the backward error of a solve.
double residual(const std::vector<double>& bx, const std::vector<double>& b,
                const std::vector<double>& x, double b_max) {
  double r = 0.0;
  for (size_t i = 0; i < b.size(); ++i) r = std::max(r, std::abs(bx[i] - b[i]));
  return r / (infNorm(b) + infNorm(x) * b_max + 1e-300);
}

std::vector<double> randomVector(int m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(m);
  for (double& x : v) x = u(rng);
  return v;
}

Eigen::VectorXd toEigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<double> column(const SparseMatrix& a, int j) {
  std::vector<double> c(a.rows, 0.0);
  if (j < a.cols) {
    for (int t = a.start[j]; t < a.start[j + 1]; ++t) c[a.index[t]] = a.value[t];
  } else {
    c[j - a.cols] = 1.0;
  }
  return c;
}

int denseRank(const Eigen::MatrixXd& b) {
  Eigen::FullPivLU<Eigen::MatrixXd> lu(b);
  lu.setThreshold(1e-9);
  return static_cast<int>(lu.rank());
}

// FTRAN and BTRAN of a few right-hand sides against a dense LU of the same B.
void checkSolvesAgainstDense(const BasisFactorization& f, const SparseMatrix& a,
                             const std::vector<int>& basic, std::mt19937_64& rng,
                             double tol = kSolveTol) {
  const Eigen::MatrixXd b = denseBasis(a, basic);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(b);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lut(b.transpose());
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<double> rhs = randomVector(a.rows, rng);
    if (trial == 2) {  // a sparse right-hand side: a unit vector, as in BTRAN of e_r
      std::fill(rhs.begin(), rhs.end(), 0.0);
      rhs[rng() % a.rows] = 1.0;
    }
    std::vector<double> x = rhs;
    f.ftran(x);
    CHECK(relativeError(x, lu.solve(toEigen(rhs))) < tol);
    std::vector<double> y = rhs;
    f.btran(y);
    CHECK(relativeError(y, lut.solve(toEigen(rhs))) < tol);
  }
}


// The listing invariant of a scattered vector: every nonzero is listed, no entry twice.
void checkListing(const ScatteredVector& x) {
  std::vector<int> listed(x.size(), 0);
  for (int i : x.index) {
    REQUIRE(i >= 0);
    REQUIRE(i < x.size());
    ++listed[i];
  }
  int unlisted_nonzeros = 0, twice = 0;
  for (int i = 0; i < x.size(); ++i) {
    if (x.value[i] != 0.0 && listed[i] == 0) ++unlisted_nonzeros;
    if (listed[i] > 1) ++twice;
  }
  CHECK(unlisted_nonzeros == 0);
  CHECK(twice == 0);
}

// The scattered FTRAN and BTRAN (hyper-sparse below 10% nonzeros, the plain loop above) against
// a dense LU of the same B, for right-hand sides from 1 nonzero to all m. One scattered vector
// serves every solve, so a listing or clearing error of one solve spoils the next.
void checkScatteredSolves(const BasisFactorization& f, const SparseMatrix& a,
                          const std::vector<int>& basic, std::mt19937_64& rng,
                          double tol = kSolveTol) {
  const int m = a.rows;
  const Eigen::MatrixXd b = denseBasis(a, basic);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(b);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lut(b.transpose());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ScatteredVector x;
  x.resize(m);
  std::vector<int> rows(m);
  for (int i = 0; i < m; ++i) rows[i] = i;
  for (int nonzeros : {1, 2, 5, m / 20, m / 8, m / 2, m}) {
    if (nonzeros < 1 || nonzeros > m) continue;
    std::shuffle(rows.begin(), rows.end(), rng);
    std::vector<double> rhs(m, 0.0);
    for (int t = 0; t < nonzeros; ++t) rhs[rows[t]] = u(rng);
    for (const bool forward : {true, false}) {
      INFO("m = " << m << ", " << nonzeros << " nonzeros, " << (forward ? "FTRAN" : "BTRAN"));
      x.clear();
      for (int t = 0; t < nonzeros; ++t) x.add(rows[t], rhs[rows[t]]);
      checkListing(x);
      if (forward) f.ftran(x);
      else f.btran(x);
      const Eigen::VectorXd ref = forward ? lu.solve(toEigen(rhs)) : lut.solve(toEigen(rhs));
      CHECK(relativeError(x.value, ref) < tol);
      checkListing(x);
    }
  }
}


// On bases too large for a dense LU: the scattered solves against the plain (dense-vector)
// solves of the same factorization, and their backward error with B itself.
void checkScatteredAgainstPlain(const BasisFactorization& f, const SparseMatrix& a,
                                const std::vector<int>& basic, std::mt19937_64& rng,
                                double b_max) {
  const int m = a.rows;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ScatteredVector x;
  x.resize(m);
  for (int nonzeros : {1, 3, m / 50, m / 5, m}) {
    if (nonzeros < 1) continue;
    std::vector<double> rhs(m, 0.0);
    x.clear();
    for (int t = 0; t < nonzeros; ++t) {
      const int i = static_cast<int>(rng() % m);
      const double v = u(rng);
      rhs[i] += v;
      x.add(i, v);
    }
    const std::vector<double> b = x.value;  // rhs up to the kListedZero of a cancellation
    for (const bool forward : {true, false}) {
      INFO(nonzeros << " nonzeros, " << (forward ? "FTRAN" : "BTRAN"));
      ScatteredVector y = x;
      std::vector<double> plain = b;
      if (forward) {
        f.ftran(y);
        f.ftran(plain);
      } else {
        f.btran(y);
        f.btran(plain);
      }
      checkListing(y);
      CHECK(relativeError(y.value, toEigen(plain)) < 1e-10);
      const std::vector<double> back = forward ? basisTimes(a, basic, y.value)
                                               : basisTransposeTimes(a, basic, y.value);
      CHECK(residual(back, b, y.value, b_max) < 1e-12);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Random test problems.

// An m x 2m matrix whose columns j and m + j have their largest entry (|.| in [1, 2]) in row j
// and at most 3 more entries of |.| <= 0.3 in other rows: column diagonally dominant. A basis that
// takes for every row r one of {column r, column m + r, logical r} is therefore nonsingular and
// well conditioned, whatever the order of its positions.
SparseMatrix dominantMatrix(int m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> big(1.0, 2.0), small(-0.3, 0.3);
  std::vector<Triplet> t;
  for (int j = 0; j < 2 * m; ++j) {
    const int r = j % m;
    t.push_back({r, j, (rng() % 2 ? 1.0 : -1.0) * big(rng)});
    const int extra = m > 1 ? static_cast<int>(rng() % 4) : 0;
    for (int e = 0; e < extra; ++e) {
      const int i = static_cast<int>(rng() % m);
      if (i != r) t.push_back({i, j, small(rng)});
    }
  }
  // fromTriplets sums duplicates; the off-diagonal sum stays <= 3 * 0.3 < 1 <= |dominant|.
  return SparseMatrix::fromTriplets(m, 2 * m, t);
}

// A nonsingular basis of dominantMatrix(m): a random choice per row, positions shuffled.
std::vector<int> dominantBasis(int m, std::mt19937_64& rng, double logical_share = 0.3) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<int> basic(m);
  for (int r = 0; r < m; ++r) {
    const double p = u(rng);
    basic[r] = p < logical_share ? 2 * m + r : (p < 0.5 + logical_share / 2 ? r : m + r);
  }
  std::shuffle(basic.begin(), basic.end(), rng);
  return basic;
}

// ---------------------------------------------------------------------------------------------
// A small reader of the COLUMNS section of a (gzipped, fixed or free) MPS file: enough to get the
// constraint matrix of a Netlib LP (objective rows dropped). Returns rows = 0 if the file is absent.

SparseMatrix readMpsMatrix(const std::string& path) {
  SparseMatrix empty;
  gzFile in = gzopen(path.c_str(), "rb");
  if (in == nullptr) return empty;
  std::map<std::string, int> row_of;  // constraint rows; objective rows map to -1
  std::vector<Triplet> t;
  std::string section, last_col;
  int rows = 0, cols = -1;
  char buf[512];
  while (gzgets(in, buf, sizeof buf) != nullptr) {
    std::string line(buf);
    if (line.empty() || line[0] == '*' || line[0] == '\n' || line[0] == '\r') continue;
    std::istringstream ss(line);
    if (line[0] != ' ') {
      ss >> section;
      if (section == "RHS" || section == "RANGES" || section == "BOUNDS" || section == "ENDATA") break;
      continue;
    }
    std::vector<std::string> tok;
    for (std::string s; ss >> s;) tok.push_back(s);
    if (section == "ROWS" && tok.size() >= 2) {
      row_of[tok[1]] = (tok[0] == "N") ? -1 : rows++;
    } else if (section == "COLUMNS" && tok.size() >= 3) {
      if (tok[1] == "'MARKER'") continue;
      if (tok[0] != last_col) {
        last_col = tok[0];
        ++cols;
      }
      for (size_t p = 1; p + 1 < tok.size(); p += 2) {
        const auto it = row_of.find(tok[p]);
        REQUIRE(it != row_of.end());
        if (it->second >= 0) t.push_back({it->second, cols, std::stod(tok[p + 1])});
      }
    }
  }
  gzclose(in);
  return SparseMatrix::fromTriplets(rows, cols + 1, t);
}

// Lower-triangular crash: take structural columns in random order; accept column j with pivot row
// r if r is still open and |a_rj| >= 0.1 max|a_j|, then close every row of column j. The pivot rows
// of later columns are then absent from earlier columns, so B is triangular with nonzero pivots.
// Rows left uncovered get their logical.
std::vector<int> triangularCrash(const SparseMatrix& a, std::mt19937_64& rng) {
  std::vector<int> order(a.cols);
  for (int j = 0; j < a.cols; ++j) order[j] = j;
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<char> closed(a.rows, 0);
  std::vector<int> pivot_col(a.rows, -1);
  for (int j : order) {
    double cmax = 0.0;
    for (int t = a.start[j]; t < a.start[j + 1]; ++t) cmax = std::max(cmax, std::abs(a.value[t]));
    int best = -1;
    for (int t = a.start[j]; t < a.start[j + 1]; ++t) {
      if (!closed[a.index[t]] && std::abs(a.value[t]) >= 0.1 * cmax) best = a.index[t];
    }
    if (best < 0) continue;
    pivot_col[best] = j;
    for (int t = a.start[j]; t < a.start[j + 1]; ++t) closed[a.index[t]] = 1;
  }
  std::vector<int> basic;
  for (int r = 0; r < a.rows; ++r) basic.push_back(pivot_col[r] >= 0 ? pivot_col[r] : a.cols + r);
  std::shuffle(basic.begin(), basic.end(), rng);
  return basic;
}

double maxAbs(const SparseMatrix& a) {
  double s = 1.0;  // the logicals
  for (double v : a.value) s = std::max(s, std::abs(v));
  return s;
}

// Checks factorize()'s contract on a possibly singular basis: the positions it changed are now
// logicals, their number is the return value, and the new B is nonsingular with accurate solves.
int factorizeAndCheckRepair(BasisFactorization& f, const SparseMatrix& a, std::vector<int>& basic,
                            std::mt19937_64& rng) {
  const std::vector<int> before = basic;
  const int replaced = f.factorize(basic);
  int changed = 0;
  for (int k = 0; k < a.rows; ++k) {
    if (basic[k] != before[k]) {
      ++changed;
      CHECK(basic[k] >= a.cols);
    }
  }
  CHECK(changed == replaced);
  std::vector<int> sorted = basic;
  std::sort(sorted.begin(), sorted.end());
  CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());  // no variable twice
  CHECK(denseRank(denseBasis(a, basic)) == a.rows);
  checkSolvesAgainstDense(f, a, basic, rng, 1e-9);
  return replaced;
}

}  // namespace

// =============================================================================================

TEST_CASE("FTRAN and BTRAN match a dense LU on random sparse bases", "[lp][factorization]") {
  const Method method =
      GENERATE(Method::MarkowitzForrestTomlin, Method::KluForrestTomlin, Method::KluProductForm);
  INFO(nameOf(method));
  std::mt19937_64 rng(20261214);
  for (int m : {1, 5, 12, 40, 100, 300}) {
    for (int rep = 0; rep < 4; ++rep) {
      const SparseMatrix a = dominantMatrix(m, rng);
      std::vector<int> basic = dominantBasis(m, rng, 0.1 + 0.25 * rep);
      BasisFactorization f;
      useMethod(f, method);
      f.setMatrix(a);
      const std::vector<int> before = basic;
      REQUIRE(f.factorize(basic) == 0);
      CHECK(basic == before);
      CHECK(f.size() == m);
      CHECK(f.updatesSinceFactorization() == 0);
      CHECK(f.factorNonzeros() >= m);
      checkSolvesAgainstDense(f, a, basic, rng);
      checkScatteredSolves(f, a, basic, rng);
      // ftranForUpdate gives the same as ftran
      std::vector<double> c1 = column(a, static_cast<int>(rng() % (3 * m))), c2 = c1;
      f.ftran(c1);
      f.ftranForUpdate(c2);
      CHECK(c1 == c2);
    }
  }
}

TEST_CASE("150 updates agree with fresh factorizations", "[lp][factorization]") {
  // (Odd steps take the entering column through ftranForUpdateWith, the fused two-vector FTRAN.)
  const Method method =
      GENERATE(Method::MarkowitzForrestTomlin, Method::KluForrestTomlin, Method::KluProductForm);
  INFO(nameOf(method));
  std::mt19937_64 rng(7);
  const int m = 80;
  const SparseMatrix a = dominantMatrix(m, rng);
  std::vector<int> basic = dominantBasis(m, rng, 0.5);
  BasisFactorization f;
  useMethod(f, method);
  f.setMatrix(a);
  REQUIRE(f.factorize(basic) == 0);
  std::vector<char> is_basic(a.cols + m, 0);
  for (int j : basic) is_basic[j] = 1;

  for (int step = 0; step < 150; ++step) {
    int q;
    do q = static_cast<int>(rng() % (a.cols + m)); while (is_basic[q]);
    std::vector<double> alpha = column(a, q);
    if (step % 4 == 0) {
      f.ftranForUpdate(alpha);
    } else if (step % 4 == 2) {
      // The scattered entering column and a scattered second vector (as the dual simplex's
      // B^{-1} a_q and tau = B^{-1} rho_r) give what the dense FTRAN gives.
      ScatteredVector col, other;
      col.resize(m);
      other.resize(m);
      for (int i = 0; i < m; ++i)
        if (alpha[i] != 0.0) col.add(i, alpha[i]);
      const int spread = 1 + static_cast<int>(rng() % 3);
      std::vector<double> other_dense(m, 0.0);
      for (int t = 0; t < spread; ++t) {
        const int i = static_cast<int>(rng() % m);
        other_dense[i] += 0.5 + t;
        other.add(i, 0.5 + t);
      }
      std::vector<double> single = alpha;
      f.ftran(single);
      f.ftran(other_dense);
      f.ftranForUpdateWith(col, other);
      checkListing(col);
      checkListing(other);
      CHECK(relativeError(col.value, toEigen(single)) < 1e-12);
      CHECK(relativeError(other.value, toEigen(other_dense)) < 1e-12);
      alpha = col.value;
    } else {
      // The fused FTRAN of two vectors gives what two single ones give.
      std::vector<double> other = randomVector(m, rng), alone = other, single = alpha;
      f.ftranForUpdateWith(alpha, other);
      f.ftran(alone);
      f.ftran(single);
      CHECK(relativeError(alpha, toEigen(single)) < 1e-14);
      CHECK(relativeError(other, toEigen(alone)) < 1e-14);
    }
    // Leaving position: a random one among |alpha_p| >= 0.1 max|alpha| (a stand-in for a ratio
    // test with a pivot tolerance; it keeps the eta columns bounded by 10).
    const double amax = infNorm(alpha);
    std::vector<int> candidates;
    for (int p = 0; p < m; ++p) if (std::abs(alpha[p]) >= 0.1 * amax) candidates.push_back(p);
    const int pos = candidates.empty() ? -1 : candidates[rng() % candidates.size()];
    REQUIRE(pos >= 0);
    REQUIRE(f.update(pos));
    is_basic[basic[pos]] = 0;
    is_basic[q] = 1;
    basic[pos] = q;
    REQUIRE(f.updatesSinceFactorization() == step + 1);

    // The updated factorization against a fresh one of the new basis, and against dense LU.
    BasisFactorization fresh;
    fresh.setMatrix(a);
    std::vector<int> copy = basic;
    REQUIRE(fresh.factorize(copy) == 0);
    // The scattered BTRAN of a unit vector (rho_r = B^{-T} e_r: the eta file's row-wise path)
    // and of a dense vector (its plain loop) against the fresh factorization.
    for (const bool unit : {true, false}) {
      ScatteredVector y;
      y.resize(m);
      if (unit) y.add(static_cast<int>(rng() % m), 1.0);
      else
        for (int i = 0; i < m; ++i) y.add(i, 1.0 + 0.01 * i);
      std::vector<double> reference = y.value;
      fresh.btran(reference);
      f.btran(y);
      checkListing(y);
      CHECK(relativeError(y.value, toEigen(reference)) < 1e-9);
    }
    for (int trial = 0; trial < 2; ++trial) {
      const std::vector<double> rhs = randomVector(m, rng);
      std::vector<double> x1 = rhs, x2 = rhs, y1 = rhs, y2 = rhs;
      f.ftran(x1);
      fresh.ftran(x2);
      f.btran(y1);
      fresh.btran(y2);
      CHECK(relativeError(x1, toEigen(x2)) < 1e-9);
      CHECK(relativeError(y1, toEigen(y2)) < 1e-9);
    }
    if (step % 10 == 9) {
      checkSolvesAgainstDense(f, a, basic, rng, 1e-9);
      checkScatteredSolves(f, a, basic, rng, 1e-9);
    }
  }
  CHECK(f.etaNonzeros() > 0);
  // Refactorization clears the eta file.
  REQUIRE(f.factorize(basic) == 0);
  CHECK(f.updatesSinceFactorization() == 0);
  CHECK(f.etaNonzeros() == 0);
  checkSolvesAgainstDense(f, a, basic, rng);
}

TEST_CASE("Forrest-Tomlin and product form agree through 400 updates", "[lp][factorization]") {
  // Both factorizations of one basis take the same 400 exchanges (refactorizing together every
  // 100, as the simplex does), on bases whose BTF has large blocks (L and the folded F of the
  // Forrest-Tomlin factors are not trivial). Their solves must agree with each other at every
  // step, and with a dense LU every 20 steps, for dense and scattered right-hand sides.
  std::mt19937_64 rng(11);
  const int m = 150;
  const SparseMatrix a = dominantMatrix(m, rng);
  std::vector<int> basic = dominantBasis(m, rng, 0.7);
  BasisFactorization ft, pf;
  useUpdate(ft, BasisUpdate::ForrestTomlin);
  useUpdate(pf, BasisUpdate::ProductForm);
  ft.setMatrix(a);
  pf.setMatrix(a);
  {
    std::vector<int> copy = basic;
    REQUIRE(ft.factorize(basic) == 0);
    REQUIRE(pf.factorize(copy) == 0);
  }
  REQUIRE(ft.currentUpdate() == BasisUpdate::ForrestTomlin);
  CHECK(pf.currentUpdate() == BasisUpdate::ProductForm);
  std::vector<char> is_basic(a.cols + m, 0);
  for (int j : basic) is_basic[j] = 1;
  int refused = 0;
  for (int step = 0; step < 400; ++step) {
    int q;
    do q = static_cast<int>(rng() % (a.cols + m)); while (is_basic[q]);
    ScatteredVector col_ft, col_pf;
    col_ft.resize(m);
    col_pf.resize(m);
    const std::vector<double> aq = column(a, q);
    for (int i = 0; i < m; ++i)
      if (aq[i] != 0.0) col_ft.add(i, aq[i]), col_pf.add(i, aq[i]);
    ft.ftranForUpdate(col_ft);
    pf.ftranForUpdate(col_pf);
    checkListing(col_ft);
    REQUIRE(relativeError(col_ft.value, toEigen(col_pf.value)) < 1e-9);
    const double amax = infNorm(col_pf.value);
    std::vector<int> candidates;
    for (int p = 0; p < m; ++p)
      if (std::abs(col_pf.value[p]) >= 0.05 * amax) candidates.push_back(p);
    REQUIRE_FALSE(candidates.empty());
    const int pos = candidates[rng() % candidates.size()];
    const bool ok_pf = pf.update(pos);
    const bool ok_ft = ft.update(pos);
    REQUIRE(ok_pf);
    is_basic[basic[pos]] = 0;
    is_basic[q] = 1;
    basic[pos] = q;
    if (!ok_ft) ++refused;
    if (!ok_ft || step % 100 == 99) {
      std::vector<int> copy = basic;
      REQUIRE(ft.factorize(basic) == 0);
      REQUIRE(pf.factorize(copy) == 0);
      CHECK(ft.currentUpdate() == BasisUpdate::ForrestTomlin);  // no fill-in fallback here
    }
    for (const bool sparse_rhs : {true, false}) {
      ScatteredVector x, y;
      x.resize(m);
      if (sparse_rhs) x.add(static_cast<int>(rng() % m), 1.0);
      else
        for (int i = 0; i < m; ++i) x.add(i, std::sin(1.0 + i + step));
      y = x;
      ScatteredVector x2 = x, y2 = y;
      ft.ftran(x);
      pf.ftran(x2);
      ft.btran(y);
      pf.btran(y2);
      checkListing(x);
      checkListing(y);
      CHECK(relativeError(x.value, toEigen(x2.value)) < 1e-9);
      CHECK(relativeError(y.value, toEigen(y2.value)) < 1e-9);
    }
    if (step % 20 == 19) {
      checkSolvesAgainstDense(ft, a, basic, rng, 1e-9);
      checkScatteredSolves(ft, a, basic, rng, 1e-9);
    }
  }
  // A refused update is legal (the simplex refactorizes), but on these well-conditioned bases
  // the new pivot of U agrees with alpha_p u_pp to 1e-7.
  CHECK(refused == 0);
}

TEST_CASE("a Forrest-Tomlin factorization whose fold fills in takes the product form",
          "[lp][factorization]") {
  // B = [D F; 0 2I]: D a dense 60 x 60 block (dense L and U), and 240 singleton columns with
  // one entry each in a row of D. Folding F into U gives each such column L_D^{-1} e_i, about
  // 30 entries instead of 1: U would grow from about 1,800 + 240 off-diagonal entries to about
  // 9,000, past the limit of ForrestTomlinLu::kFoldGrowth. The factorization then uses the
  // product form, and its solves and updates stay right.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int k = 60, m = 300;
  std::vector<Triplet> t;
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) t.push_back({i, j, u(rng) + (i == j ? 2.0 * k : 0.0)});
  for (int j = k; j < m; ++j) {
    t.push_back({j, j, 2.0});
    t.push_back({static_cast<int>(rng() % k), j, 1.0});
  }
  const SparseMatrix a = SparseMatrix::fromTriplets(m, m, t);
  std::vector<int> basic(m);
  for (int j = 0; j < m; ++j) basic[j] = j;
  BasisFactorization f;
  useMethod(f, Method::KluForrestTomlin);
  f.setMatrix(a);
  REQUIRE(f.factorize(basic) == 0);
  CHECK(f.currentUpdate() == BasisUpdate::ProductForm);
  checkSolvesAgainstDense(f, a, basic, rng);
  checkScatteredSolves(f, a, basic, rng);
  // Exchanges through the product form: logical j replaces the column at position j (j >= k).
  for (int j = k; j < k + 20; ++j) {
    std::vector<double> alpha = column(a, m + j);  // e_j
    f.ftranForUpdate(alpha);
    REQUIRE(f.update(j));
    basic[j] = m + j;
  }
  checkSolvesAgainstDense(f, a, basic, rng, 1e-9);
  // Without the singleton columns the same D factors with Forrest-Tomlin.
  std::vector<int> small(m);
  for (int j = 0; j < m; ++j) small[j] = j < k ? j : m + j;
  REQUIRE(f.factorize(small) == 0);
  CHECK(f.currentUpdate() == BasisUpdate::ForrestTomlin);
  checkSolvesAgainstDense(f, a, small, rng);
}

TEST_CASE("update() refuses tiny and zero pivots", "[lp][factorization]") {
  const Method method =
      GENERATE(Method::MarkowitzForrestTomlin, Method::KluForrestTomlin, Method::KluProductForm);
  INFO(nameOf(method));
  // B = I (all logicals); the entering column e_0 + 1e-12 e_1 has alpha = (1, 1e-12, 0, 0).
  const SparseMatrix a = SparseMatrix::fromTriplets(4, 1, {{0, 0, 1.0}, {1, 0, 1e-12}});
  BasisFactorization f;
  useMethod(f, method);
  f.setMatrix(a);
  std::vector<int> basic = {1, 2, 3, 4};
  REQUIRE(f.factorize(basic) == 0);
  CHECK_FALSE(f.update(0));  // no ftranForUpdate yet
  std::vector<double> alpha = column(a, 0);
  f.ftranForUpdate(alpha);
  CHECK(alpha[1] == Approx(1e-12));
  CHECK_FALSE(f.update(1));  // |alpha_1| = 1e-12 * max|alpha|: unsafe
  CHECK_FALSE(f.update(2));  // alpha_2 = 0
  CHECK_FALSE(f.update(-1));
  CHECK(f.updatesSinceFactorization() == 0);
  CHECK(f.update(0));  // alpha_0 = 1 is fine
  CHECK(f.updatesSinceFactorization() == 1);
  CHECK_FALSE(f.update(0));  // the remembered column was used up
  basic[0] = 0;
  std::mt19937_64 rng(3);
  checkSolvesAgainstDense(f, a, basic, rng);

  // A fresh factorization forgets the remembered column.
  alpha = column(a, 0);
  f.ftranForUpdate(alpha);
  REQUIRE(f.factorize(basic) == 0);
  CHECK_FALSE(f.update(1));
  CHECK(f.updatesSinceFactorization() == 0);

  // The limit on the eta file length.
  auto opt = f.options();
  opt.max_updates = 1;
  f.setOptions(opt);
  alpha = column(a, 0);
  f.ftranForUpdate(alpha);
  CHECK(f.update(0));  // the first eta fits (a_0 replaces itself: alpha = e_0)
  alpha = column(a, 0);
  f.ftranForUpdate(alpha);
  CHECK(alpha[0] == Approx(1.0));
  CHECK_FALSE(f.update(0));  // the second does not
  CHECK(f.updatesSinceFactorization() == 1);
}

TEST_CASE("singular bases are repaired with logicals", "[lp][factorization][singular]") {
  const Method method = GENERATE(Method::MarkowitzForrestTomlin, Method::KluForrestTomlin);
  INFO(nameOf(method));
  std::mt19937_64 rng(11);
  const int m = 50;
  const SparseMatrix base = dominantMatrix(m, rng);
  BasisFactorization f;
  useMethod(f, method);

  SECTION("duplicate structural column") {
    std::vector<int> basic = dominantBasis(m, rng, 0.2);
    int s = 0;
    while (basic[s] >= base.cols) ++s;
    const int dup = (s + 17) % m;
    basic[dup] = basic[s];
    f.setMatrix(base);
    const std::vector<int> before = basic;
    CHECK(factorizeAndCheckRepair(f, base, basic, rng) == 1);
    CHECK((basic[s] != before[s] || basic[dup] != before[dup]));
  }
  SECTION("duplicate logical") {
    std::vector<int> basic = dominantBasis(m, rng, 0.5);
    int s = 0;
    while (basic[s] < base.cols) ++s;
    basic[(s + 1) % m] = basic[s];
    f.setMatrix(base);
    CHECK(factorizeAndCheckRepair(f, base, basic, rng) == 1);
  }
  SECTION("zero columns") {
    // Append two empty structural columns to A and put them into the basis.
    std::vector<Triplet> t;
    for (int j = 0; j < base.cols; ++j)
      for (int p = base.start[j]; p < base.start[j + 1]; ++p) t.push_back({base.index[p], j, base.value[p]});
    const SparseMatrix a = SparseMatrix::fromTriplets(m, base.cols + 2, t);
    std::vector<int> basic = dominantBasis(m, rng, 0.3);
    for (int& j : basic) j = j >= base.cols ? j + 2 : j;  // logicals shift by the two new columns
    basic[4] = base.cols;
    basic[30] = base.cols + 1;
    f.setMatrix(a);
    CHECK(factorizeAndCheckRepair(f, a, basic, rng) == 2);
    CHECK(basic[4] >= a.cols);
    CHECK(basic[30] >= a.cols);
  }
  SECTION("rank m - 3: three columns are combinations of other basic columns") {
    std::vector<int> basic = dominantBasis(m, rng, 0.0);  // all structural
    // New columns: b_0 + b_1, 2 b_2 - b_3, b_4 + 0.5 b_0 - b_5 (b_k = column at position k).
    std::vector<Triplet> t;
    for (int j = 0; j < base.cols; ++j)
      for (int p = base.start[j]; p < base.start[j + 1]; ++p) t.push_back({base.index[p], j, base.value[p]});
    auto add = [&](int new_col, int pos, double w) {
      const int j = basic[pos];
      for (int p = base.start[j]; p < base.start[j + 1]; ++p) t.push_back({base.index[p], new_col, w * base.value[p]});
    };
    const int c = base.cols;
    add(c, 0, 1.0), add(c, 1, 1.0);
    add(c + 1, 2, 2.0), add(c + 1, 3, -1.0);
    add(c + 2, 4, 1.0), add(c + 2, 0, 0.5), add(c + 2, 5, -1.0);
    const SparseMatrix a = SparseMatrix::fromTriplets(m, c + 3, t);
    for (int& j : basic) j = j >= base.cols ? j + 3 : j;
    basic[10] = c, basic[20] = c + 1, basic[40] = c + 2;
    REQUIRE(denseRank(denseBasis(a, basic)) == m - 3);
    f.setMatrix(a);
    CHECK(factorizeAndCheckRepair(f, a, basic, rng) == 3);
  }
  SECTION("all columns empty: B becomes a permuted identity") {
    const SparseMatrix a = SparseMatrix::fromTriplets(m, m, {});
    std::vector<int> basic(m);
    for (int k = 0; k < m; ++k) basic[k] = k;
    f.setMatrix(a);
    CHECK(factorizeAndCheckRepair(f, a, basic, rng) == m);
  }
  SECTION("random sparse bases: exactly m - rank(B) replacements") {
    for (int rep = 0; rep < 20; ++rep) {
      const int mm = 20 + 15 * rep;
      // Unstructured random columns with 1..3 entries: often structurally and numerically rank
      // deficient; some columns are duplicates of others.
      std::vector<Triplet> t;
      const int nn = 2 * mm;
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      for (int j = 0; j < nn; ++j) {
        const int len = 1 + static_cast<int>(rng() % 3);
        for (int e = 0; e < len; ++e) t.push_back({static_cast<int>(rng() % mm), j, u(rng)});
      }
      for (int d = 0; d < 4; ++d) {  // a few exact duplicates and multiples
        const int src = static_cast<int>(rng() % (nn / 2)), dst = nn / 2 + static_cast<int>(rng() % (nn / 2));
        std::vector<Triplet> kept;
        for (const Triplet& x : t) if (x.col != dst) kept.push_back(x);
        for (const Triplet& x : t) if (x.col == src) kept.push_back({x.row, dst, -3.0 * x.value});
        t = kept;
      }
      const SparseMatrix a = SparseMatrix::fromTriplets(mm, nn, t);
      std::vector<int> basic;
      std::vector<int> all(nn + mm);
      for (int j = 0; j < nn + mm; ++j) all[j] = j;
      std::shuffle(all.begin(), all.end(), rng);
      // 80% structurals
      for (int j : all) {
        if (static_cast<int>(basic.size()) == mm) break;
        if (j < nn || rng() % 5 == 0) basic.push_back(j);
      }
      while (static_cast<int>(basic.size()) < mm) basic.push_back(all[basic.size()]);  // unreachable in practice
      const int rank = denseRank(denseBasis(a, basic));
      f.setMatrix(a);
      INFO("m = " << mm << ", rank = " << rank);
      CHECK(factorizeAndCheckRepair(f, a, basic, rng) == mm - rank);
    }
  }
}

TEST_CASE("bases from Netlib matrices", "[lp][factorization][netlib][netlib-data]") {
  const Method method =
      GENERATE(Method::MarkowitzForrestTomlin, Method::KluForrestTomlin, Method::KluProductForm);
  INFO(nameOf(method));
  struct Case {
    const char* name;
    bool dense_check;
  };
  // afiro 27 rows, sc205 205, bandm 305, scfxm2 660, pilot87 2030, fit2p 3000, dfl001 6071.
  for (const Case& c : {Case{"afiro", true}, Case{"sc205", true}, Case{"bandm", true},
                        Case{"scfxm2", true}, Case{"pilot87", false}, Case{"fit2p", false},
                        Case{"dfl001", false}}) {
    const std::string path = discern::test::netlibFile(c.name);
    const SparseMatrix a = readMpsMatrix(path);
    INFO(path);
    REQUIRE(a.rows > 0);  // the file is there and has rows
    INFO(c.name << ": " << a.rows << " x " << a.cols);
    std::mt19937_64 rng(42);
    const double b_max = maxAbs(a);
    using clock = std::chrono::steady_clock;
    auto ms = [](clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };

    // 1. A triangular crash basis: nonsingular, no replacements.
    std::vector<int> basic = triangularCrash(a, rng);
    BasisFactorization f;
    useMethod(f, method);
    f.setMatrix(a);
    auto t0 = clock::now();
    REQUIRE(f.factorize(basic) == 0);
    const double t_crash = ms(clock::now() - t0);

    // 2. 100 updates with entering structurals, leaving position = argmax |alpha_p|.
    std::vector<char> is_basic(a.cols + a.rows, 0);
    for (int j : basic) is_basic[j] = 1;
    double t_ftran = 0.0, t_btran = 0.0, t_update = 0.0;
    int updates = 0;
    std::vector<double> alpha(a.rows), rho(a.rows);
    for (int step = 0; step < 100; ++step) {
      int q;
      do q = static_cast<int>(rng() % a.cols); while (is_basic[q]);
      alpha = column(a, q);
      t0 = clock::now();
      f.ftranForUpdate(alpha);
      t_ftran += ms(clock::now() - t0);
      int pos = 0;
      for (int p = 1; p < a.rows; ++p) if (std::abs(alpha[p]) > std::abs(alpha[pos])) pos = p;
      std::fill(rho.begin(), rho.end(), 0.0);
      rho[pos] = 1.0;
      t0 = clock::now();
      f.btran(rho);
      t_btran += ms(clock::now() - t0);
      t0 = clock::now();
      const bool ok = f.update(pos);
      t_update += ms(clock::now() - t0);
      REQUIRE(ok);
      ++updates;
      is_basic[basic[pos]] = 0;
      is_basic[q] = 1;
      basic[pos] = q;
    }
    // The updated representation solves with the new B (backward error).
    for (int trial = 0; trial < 3; ++trial) {
      const std::vector<double> b = randomVector(a.rows, rng);
      std::vector<double> x = b, y = b;
      f.ftran(x);
      f.btran(y);
      CHECK(residual(basisTimes(a, basic, x), b, x, b_max) < 1e-12);
      CHECK(residual(basisTransposeTimes(a, basic, y), b, y, b_max) < 1e-12);
    }
    const long eta_nz = f.etaNonzeros();
    checkScatteredAgainstPlain(f, a, basic, rng, b_max);  // through the eta file
    if (c.dense_check) checkScatteredSolves(f, a, basic, rng, 1e-9);

    // 3. Refactorize the updated (no longer triangular) basis.
    t0 = clock::now();
    const int rep = f.factorize(basic);
    const double t_refactor = ms(clock::now() - t0);
    CHECK(rep == 0);
    const long lu_nz = f.factorNonzeros();
    const std::vector<double> b = randomVector(a.rows, rng);
    std::vector<double> x = b, y = b;
    t0 = clock::now();
    f.ftran(x);
    const double t_ftran_fresh = ms(clock::now() - t0);
    f.btran(y);
    CHECK(residual(basisTimes(a, basic, x), b, x, b_max) < 1e-12);
    CHECK(residual(basisTransposeTimes(a, basic, y), b, y, b_max) < 1e-12);
    if (c.dense_check) checkSolvesAgainstDense(f, a, basic, rng, 1e-9);
    if (c.dense_check) checkScatteredSolves(f, a, basic, rng, 1e-9);
    checkScatteredAgainstPlain(f, a, basic, rng, b_max);

    // 4. A random basis (60% structurals): typically singular; repaired with logicals.
    std::vector<int> rnd;
    {
      std::vector<char> used(a.cols, 0);
      for (int r = 0; r < a.rows; ++r) {
        int j = static_cast<int>(rng() % a.cols);
        if (rng() % 10 < 6 && !used[j]) {
          used[j] = 1;
          rnd.push_back(j);
        } else {
          rnd.push_back(a.cols + r);
        }
      }
    }
    const std::vector<int> rnd_before = rnd;
    t0 = clock::now();
    const int replaced = f.factorize(rnd);
    const double t_singular = ms(clock::now() - t0);
    int changed = 0;
    for (int k = 0; k < a.rows; ++k) {
      if (rnd[k] != rnd_before[k]) {
        ++changed;
        CHECK(rnd[k] >= a.cols);
      }
    }
    CHECK(changed == replaced);
    {
      std::vector<double> xr = b, yr = b;
      f.ftran(xr);
      f.btran(yr);
      CHECK(residual(basisTimes(a, rnd, xr), b, xr, b_max) < 1e-11);
      CHECK(residual(basisTransposeTimes(a, rnd, yr), b, yr, b_max) < 1e-11);
    }
    if (c.dense_check) {
      CHECK(replaced == a.rows - denseRank(denseBasis(a, rnd_before)));
      CHECK(denseRank(denseBasis(a, rnd)) == a.rows);
    }
    // The repaired random basis is far from triangular: time its factorization and solves.
    t0 = clock::now();
    CHECK(f.factorize(rnd) == 0);
    const double t_random_fact = ms(clock::now() - t0);
    std::vector<double> xr = b;
    t0 = clock::now();
    f.ftran(xr);
    const double t_random_ftran = ms(clock::now() - t0);
    std::vector<double> yr = b;
    t0 = clock::now();
    f.btran(yr);
    const double t_random_btran = ms(clock::now() - t0);
    CHECK(residual(basisTimes(a, rnd, xr), b, xr, b_max) < 1e-11);
    checkScatteredAgainstPlain(f, a, rnd, rng, b_max);  // a basis with large BTF blocks
    std::printf(
        "%-14s %-8s m=%5d n=%6d nnz(A)=%7d | crash fact %.2f ms | 100 upd: ftran %.3f btran %.3f "
        "update %.3f ms avg, eta nnz %ld | refactor %.2f ms, nnz(LU) %ld, ftran %.3f ms | "
        "random basis: %d replaced, %.1f ms; then factorize %.2f ms, nnz(LU) %ld, ftran %.3f, "
        "btran %.3f ms\n",
        nameOf(method), c.name, a.rows, a.cols, a.nonzeros(), t_crash, t_ftran / updates, t_btran / updates,
        t_update / updates, eta_nz, t_refactor, lu_nz, t_ftran_fresh, replaced,
        t_singular, t_random_fact, f.factorNonzeros(), t_random_ftran, t_random_btran);
  }
}

/// \file basis_factorization.cpp
/// Fresh LU of the basis with KLU; updates by Forrest-Tomlin (lp/forrest_tomlin_lu.hpp, the
/// default) or in product form (an eta file, below).
///
/// Fresh factorization (Davis & Palamadai Natarajan 2010, "Algorithm 907: KLU"):
///   KLU permutes B to block upper triangular form (BTF, Duff's maximum transversal + Tarjan's
///   strongly connected components), orders each diagonal block with AMD, row-scales, and factors
///   every block by left-looking Gilbert-Peierls LU with threshold partial pivoting:
///       P R^{-1} B Q = L U   (+ the off-diagonal blocks, used as they are).
///   Basis positions are the columns of B, so B^{-1} b is indexed by position. The solves run on
///   a copy of these factors that skips zero entries (lp/klu_factors.hpp), not on klu_solve.
///
/// Updates in product form (Dantzig & Orchard-Hays 1954; Chvatal 1983 ch. 24):
///   when the column at position p is replaced by a_q, with alpha = B^{-1} a_q,
///       B_new = B E,   E = I + (alpha - e_p) e_p^T,
///       E^{-1} = I - (alpha - e_p) e_p^T / alpha_p,
///   so after k updates B_k^{-1} = E_k^{-1} ... E_1^{-1} B_0^{-1}. Each E_i^{-1} is stored as an
///   "eta column": position p_i, pivot alpha_{p_i}, and the off-pivot entries alpha_j (j != p_i).
///     FTRAN  x := B_k^{-1} b:  x := B_0^{-1} b, then for i = 1..k:
///                               x_p := x_p / alpha_p;  x_j -= alpha_j x_p  (j != p)
///     BTRAN  y := B_k^{-T} c:  for i = k..1:  y_p := (y_p - sum_{j != p} alpha_j y_j) / alpha_p,
///                               then y := B_0^{-T} y.
///   Cost: O(nnz(L+U) + nnz(eta file)) per solve. On scattered vectors (hyper-sparse FTRAN,
///   Hall & McKinnon 2005) an eta with x_p = 0 costs O(1) and the entries that become
///   nonzero are listed as they appear; BTRAN runs on a row-wise copy of the eta file, so it
///   touches only the eta entries in the positions of y's nonzeros (EtaFile::btran).
///
/// Singular bases: KLU runs with halt_if_singular = false; a pivot |u_kk| that is tiny relative
/// to the (scaled) column it came from means B is singular. A rank-revealing LU
/// (lu_dependent_columns.hpp) then names the dependent columns and the rows no independent column
/// needs; the dependent columns are replaced by those rows' logicals (see factorize()).
#include "lp/basis_factorization.hpp"

#include <klu.h>

#include "lp/forrest_tomlin_lu.hpp"
#include "lp/klu_factors.hpp"
#include "lp/lu_dependent_columns.hpp"
#include "lp/markowitz_lu.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace discern::lp {
namespace {

/// The build work of a factorization beyond the LU itself, per entry of the factors: the copies
/// by row and column of ForrestTomlinLu::load; for KLU (its work is not counted) the whole.
constexpr long kLoadWorkPerEntry = 3;
constexpr long kKluWorkPerEntry = 8;
/// A unit of factorization work (the search and the bookkeeping of the Markowitz LU around each
/// entry it counts) costs about twice a unit of solve work.
constexpr long kBuildWorkScale = 2;
/// Repairs of a singular basis before the fallback to the slack basis (one is the normal case).
constexpr int kMaxRepairs = 5;
/// Factor on the repair tolerance from one repair attempt to the next.
constexpr double kRepairTolGrowth = 100.0;
/// A scattered vector with more nonzeros than this fraction of m goes through the eta file's
/// plain FTRAN, and is listed anew by one pass afterwards.
constexpr double kDenseFraction = 0.1;
/// Solves whose results are expected to have more nonzeros than this fraction of m skip the
/// hyper-sparse search (Hall & McKinnon 2005 switch near 10%; HiGHS uses 10-15%).
constexpr double kHyperSparseDensity = 0.15;

/// The expected density of one kind of solve's result: a running average of the densities
/// seen, as HiGHS keeps for each of its vectors (weight 0.05 on the newest).
struct DensityEstimate {
  double value = 0.0;
  void record(int nonzeros, int m) {
    constexpr double kWeight = 0.05;
    value = (1.0 - kWeight) * value + kWeight * nonzeros / std::max(1, m);
  }
  bool hyperSparse() const { return value < kHyperSparseDensity; }
};

/// The product-form eta file: E_1^{-1}, ..., E_k^{-1} (see the file comment).
class EtaFile {
 public:
  void clear() {
    pos_.clear();
    pivot_.clear();
    start_.assign(1, 0);
    index_.clear();
    value_.clear();
    next_.clear();
    eta_of_.clear();
    std::fill(head_.begin(), head_.end(), -1);
  }
  /// The size m of the vectors (positions 0..m-1).
  void setSize(int m) {
    head_.assign(m, -1);
    clear();
  }
  /// Sizes the storage once per factorization so appends do not allocate in the usual case.
  void reserve(int max_etas, long nonzeros) {
    pos_.reserve(max_etas);
    pivot_.reserve(max_etas);
    start_.reserve(max_etas + 1);
    index_.reserve(nonzeros);
    value_.reserve(nonzeros);
    next_.reserve(nonzeros);
    eta_of_.reserve(nonzeros);
  }
  int count() const { return static_cast<int>(pos_.size()); }
  long nonzeros() const { return static_cast<long>(index_.size()); }

  /// Appends E^{-1} for the pivot alpha_p; entries |alpha_j| <= drop are left out.
  void append(int p, const ScatteredVector& alpha, double drop) {
    pos_.push_back(p);
    pivot_.push_back(alpha.value[p]);
    const int eta = count() - 1;
    for (int j : alpha.index) {
      if (j != p && std::abs(alpha.value[j]) > drop) {
        next_.push_back(head_[j]);  // entry t joins the front of position j's list
        head_[j] = static_cast<int>(index_.size());
        eta_of_.push_back(eta);
        index_.push_back(j);
        value_.push_back(alpha.value[j]);
      }
    }
    start_.push_back(static_cast<int>(index_.size()));
  }

  /// The eta part of FTRAN on a scattered x whose listed entries are nonzero (as the LU solve
  /// leaves them): entries that become nonzero are listed, exact cancellations leave
  /// kListedZero so that the listing stays unique.
  /// The new entries are collected without a branch (the test v_j == 0 is unpredictable):
  /// j is always written to the scratch list and the list grows only if v_j was zero.
  void ftran(ScatteredVector& x) const {
    if (x.count() > kDenseFraction * x.size()) {  // dense x: the plain loop, then list anew
      ftran(x.value.data());
      x.rebuildIndex();
      return;
    }
    double* v = x.value.data();
    fresh_.resize(x.value.size() + 1);
    int* fresh = fresh_.data();
    int fresh_count = 0;
    const int k = count();
    for (int i = 0; i < k; ++i) {
      const int p = pos_[i];
      if (v[p] == 0.0) continue;
      const double xp = v[p] / pivot_[i];
      v[p] = xp != 0.0 ? xp : kListedZero;
      for (int t = start_[i]; t < start_[i + 1]; ++t) {
        const int j = index_[t];
        fresh[fresh_count] = j;
        fresh_count += v[j] == 0.0;
        const double updated = v[j] - value_[t] * xp;
        v[j] = updated != 0.0 ? updated : kListedZero;
      }
    }
    x.index.insert(x.index.end(), fresh, fresh + fresh_count);
  }

  /// The eta part of BTRAN on a scattered y, by the row-wise copy (hyper-sparse BTRAN of the
  /// eta file, cf. Hall & McKinnon 2005). Eta i needs s_i = sum_{j != p_i} eta_ij y_j
  /// with the values y_j have when it is applied (newest eta first). Those are the values on
  /// entry plus the changes of y_{p_l} by the newer etas l > i, so
  ///     s_i = sum over listed j of eta_ij y_j  +  sum over l > i of eta_{i p_l} (change of y_{p_l}),
  /// both collected through the lists of the entries in position j (head_, next_): the cost is
  /// that of the entries in the rows of y's nonzeros, not of the whole file.
  /// y_p, when it turns nonzero, is listed; a dense y, or one the caller expects to turn
  /// dense (hyper_sparse false), takes the plain loop.
  void btran(ScatteredVector& y, bool hyper_sparse) const {
    if (!hyper_sparse || y.count() > kDenseFraction * y.size()) {
      btran(y.value.data());
      y.rebuildIndex();
      return;
    }
    double* v = y.value.data();
    const int k = count();
    sum_.assign(k, 0.0);
    for (int j : y.index) {
      const double yj = v[j];
      if (yj == 0.0) continue;
      for (int t = head_[j]; t >= 0; t = next_[t]) sum_[eta_of_[t]] += value_[t] * yj;
    }
    for (int i = k - 1; i >= 0; --i) {
      const int p = pos_[i];
      const double old = v[p];
      const double yp = (old - sum_[i]) / pivot_[i];
      if (yp == old) continue;
      if (old == 0.0) y.index.push_back(p);
      v[p] = yp != 0.0 ? yp : kListedZero;
      const double change = v[p] - old;
      for (int t = head_[p]; t >= 0; t = next_[t])  // the older etas with an entry in p
        if (eta_of_[t] < i) sum_[eta_of_[t]] += value_[t] * change;
    }
  }

  /// x := E_k^{-1} ... E_1^{-1} x (the eta part of FTRAN). An eta with x_p = 0 costs O(1).
  void ftran(double* x) const {
    const int k = count();
    for (int i = 0; i < k; ++i) {
      const int p = pos_[i];
      if (x[p] == 0.0) continue;
      const double xp = x[p] / pivot_[i];
      x[p] = xp;
      for (int t = start_[i]; t < start_[i + 1]; ++t) x[index_[t]] -= value_[t] * xp;
    }
  }

  /// y := E_1^{-T} ... E_k^{-T} y (the eta part of BTRAN, newest eta first).
  void btran(double* y) const {
    for (int i = count() - 1; i >= 0; --i) {
      const int p = pos_[i];
      double s = y[p];
      for (int t = start_[i]; t < start_[i + 1]; ++t) s -= value_[t] * y[index_[t]];
      y[p] = s / pivot_[i];
    }
  }

 private:
  std::vector<int> pos_;
  std::vector<double> pivot_;
  std::vector<int> start_{0};
  std::vector<int> index_;
  std::vector<double> value_;
  mutable std::vector<int> fresh_;  ///< scratch of ftran: entries that became nonzero
  /// The row-wise copy, as linked lists through the entries: the entries t in position j are
  /// head_[j], next_[head_[j]], ... (newest first, -1 ends), entry t belongs to eta eta_of_[t].
  std::vector<int> head_, next_, eta_of_;
  mutable std::vector<double> sum_;  ///< scratch of btran: s_i per eta
};

}  // namespace

struct BasisFactorization::Impl {
  const core::SparseMatrix* a = nullptr;
  int m = 0;  ///< rows of A = size of B
  int n = 0;  ///< structural columns of A
  BasisFactorizationOptions options;

  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  long lu_nonzeros = 0;
  bool factored = false;  ///< factorize() has succeeded since setMatrix()
  /// Which update the current factorization uses (options.update when it was factored).
  bool forrest_tomlin = true;
  ForrestTomlinLu ft;         ///< the factors with Forrest-Tomlin updates, or
  KluFactors factors;         ///< a copy of KLU's factors for the product form's solves
  std::vector<double> work, work2;  ///< size m, scratch of the solves
  ScatteredVector sparse_work;      ///< size m, all zero between solves
  /// Expected result densities of the scattered solves (of the LU part): entering columns, the
  /// second vector of ftranForUpdateWith, other FTRANs, BTRANs; and of the eta part of BTRAN.
  DensityEstimate column_density, other_density, ftran_density, btran_density, eta_btran_density;

  // B in CSC (column k = variable basic[k]), rebuilt by each factorize().
  std::vector<int> b_start, b_index;
  std::vector<double> b_value;
  std::vector<int> b_position;  ///< column c of the CSC B is basis position b_position[c]
  std::vector<int> factored_basic;         ///< basic[] at the last factorization
  std::vector<int> pivot_row_of_position;  ///< row each position was pivoted on then

  const SolveBudget* budget = nullptr;
  /// The work clock of refactorizationPays(): the last factorization's work, the solves' work
  /// at the first update, and the work of the iteration between the first and second update.
  long build_work = 0, work_at_first_update = 0, iteration_work = 0;
  MarkowitzLu markowitz;       ///< the Markowitz LU and its result
  TriangularFactors triangular;

  EtaFile etas;
  ScatteredVector alpha;  ///< B^{-1} a_q from the last ftranForUpdate()
  bool alpha_valid = false;

  bool pure_partial_pivoting = false;  ///< KLU tol = 1 (set during a repair only)

  Impl() {
    klu_defaults(&common);
    common.halt_if_singular = 0;  // finish the factorization; we inspect Udiag ourselves
  }
  ~Impl() { freeFactors(); }

  /// FTRAN of a scattered vector, hyper-sparse when `density` expects a sparse result.
  void ftranScattered(ScatteredVector& rhs, DensityEstimate& density, bool keep_spike = false) {
    assert(rhs.size() == m && (m == 0 || factored));
    if (m == 0) return;
    if (forrest_tomlin) {
      ft.ftran(rhs, density.hyperSparse(), keep_spike);
      density.record(rhs.count(), m);
      return;
    }
    factors.ftran(rhs, sparse_work, density.hyperSparse());  // x := B_0^{-1} b
    density.record(rhs.count(), m);
    etas.ftran(rhs);  // x := E_k^{-1}..E_1^{-1} x
  }

  void freeFactors() {
    if (numeric != nullptr) klu_free_numeric(&numeric, &common);
    if (symbolic != nullptr) klu_free_symbolic(&symbolic, &common);
  }

  /// B in CSC, its columns in an order that spares KLU's maximum transversal (Duff 1981, run
  /// by klu_analyze for the BTF) its long augmenting paths: column c of this matrix is basis
  /// position b_position[c]. Positions that kept their variable since the last factorization
  /// come first, each with the row it was pivoted on then listed first, so the transversal's
  /// cheap assignment matches all of them at once; the slacks of a first factorization likewise.
  /// The columns that entered since are left last, and only they search augmenting paths.
  /// (In position order, on staircase LPs, every structural column can take a row a later one
  /// needs, and the augmenting paths run the length of the chain.)
  void buildB(const std::vector<int>& basic) {
    const bool known = static_cast<int>(pivot_row_of_position.size()) == m;
    auto kept = [&](int k) {
      return known ? factored_basic[k] == basic[k] : basic[k] >= n;
    };
    b_position.clear();
    for (int k = 0; k < m; ++k)
      if (kept(k)) b_position.push_back(k);
    for (int k = 0; k < m; ++k)
      if (!kept(k)) b_position.push_back(k);
    b_start.assign(m + 1, 0);
    b_index.clear();
    b_value.clear();
    for (int c = 0; c < m; ++c) {
      const int k = b_position[c];
      const int j = basic[k];
      if (j < n) {
        const int first = static_cast<int>(b_index.size());
        for (int t = a->start[j]; t < a->start[j + 1]; ++t) {
          b_index.push_back(a->index[t]);
          b_value.push_back(a->value[t]);
          if (known && kept(k) && a->index[t] == pivot_row_of_position[k]) {
            std::swap(b_index[first], b_index.back());
            std::swap(b_value[first], b_value.back());
          }
        }
      } else {
        b_index.push_back(j - n);
        b_value.push_back(1.0);
      }
      b_start[c + 1] = static_cast<int>(b_index.size());
    }
    // KLU rejects null index arrays, which an empty std::vector may hand out.
    if (b_index.capacity() == 0) b_index.reserve(1);
    if (b_value.capacity() == 0) b_value.reserve(1);
  }

  /// Remembers the pivot row of each basis position for the next buildB().
  void rememberMatching(const std::vector<int>& basic) {
    factored_basic = basic;
    pivot_row_of_position.assign(m, -1);
    for (int k = 0; k < m; ++k) {
      if (forrest_tomlin) pivot_row_of_position[ft.positionOfPivot(k)] = ft.rowOfPivot(k);
      else pivot_row_of_position[factors.positionOfPivot(k)] = factors.rowOfPivot(k);
    }
  }

  /// Fresh LU of the current B (klu_analyze: BTF + AMD; klu_factor). Throws only on KLU errors
  /// other than singularity.
  void factorB() {
    freeFactors();
    common.tol = pure_partial_pivoting ? 1.0 : options.klu_pivot_tol;
    symbolic = klu_analyze(m, b_start.data(), b_index.data(), &common);
    if (symbolic == nullptr) {
      throw std::runtime_error("BasisFactorization: klu_analyze failed, status " +
                               std::to_string(common.status));
    }
    numeric = klu_factor(b_start.data(), b_index.data(), b_value.data(), symbolic, &common);
    if (numeric == nullptr) {
      throw std::runtime_error("BasisFactorization: klu_factor failed, status " +
                               std::to_string(common.status));
    }
    lu_nonzeros = static_cast<long>(numeric->lnz) + numeric->unz + symbolic->nzoff;
  }

  /// Fresh Markowitz LU of B for the Forrest-Tomlin updates. Dependent columns are swapped for
  /// the logicals of the rows left without a pivot and B is factored again (at most kMaxRepairs
  /// times, then the slack basis).
  void factorMarkowitz(std::vector<int>& basic) {
    MarkowitzOptions mo;
    mo.pivot_threshold = options.markowitz_threshold;
    mo.search_limit = options.markowitz_search_limit;
    mo.singular_tol = options.singular_tol;
    build_work = 0;
    for (int attempt = 0;; ++attempt) {
      buildB(basic);
      const int dependent = markowitz.factorize(m, b_start.data(), b_index.data(),
                                                b_value.data(), mo, triangular, budget);
      build_work += markowitz.work();
      if (dependent == 0) break;
      if (attempt >= kMaxRepairs) {
        for (int k = 0; k < m; ++k) basic[k] = n + k;
        continue;
      }
      const std::vector<int>& columns = markowitz.dependentColumns();
      const std::vector<int>& rows = markowitz.unpivotedRows();
      for (std::size_t t = 0; t < columns.size(); ++t) basic[b_position[columns[t]]] = n + rows[t];
    }
    ft.load(triangular, b_position.data());
    lu_nonzeros = triangular.nonzeros();
    build_work += kLoadWorkPerEntry * lu_nonzeros;
  }

  /// True if some pivot of the fresh factorization is tiny: pivot step k eliminates column Q[k]
  /// of B with row Pnum[k], and is bad when |u_kk| <= singular_tol * max_i |(R^{-1} B)(i, Q[k])|
  /// (u_kk belongs to the row-scaled B): column Q[k] then lies (numerically) in the span of the
  /// columns pivoted before it.
  bool hasBadPivot() const {
    const auto* udiag = static_cast<const double*>(numeric->Udiag);
    // Row scale factors, or null. klu_factor leaves them by pivot position: row i's factor is
    // rs[Pinv[i]].
    const double* rs = numeric->Rs;
    const int* pinv = numeric->Pinv;
    for (int k = 0; k < m; ++k) {
      const int col = symbolic->Q[k];
      double col_max = 0.0;
      for (int t = b_start[col]; t < b_start[col + 1]; ++t) {
        const double v = rs != nullptr ? b_value[t] / rs[pinv[b_index[t]]] : b_value[t];
        col_max = std::max(col_max, std::abs(v));
      }
      if (!(std::abs(udiag[k]) > options.singular_tol * col_max)) return true;  // NaN is bad
    }
    return false;
  }
};

BasisFactorization::BasisFactorization() : impl_(std::make_unique<Impl>()) {}
BasisFactorization::~BasisFactorization() = default;

void BasisFactorization::setMatrix(const core::SparseMatrix& a) {
  impl_->a = &a;
  impl_->m = a.rows;
  impl_->n = a.cols;
  impl_->freeFactors();
  impl_->factored = false;
  impl_->factored_basic.clear();
  impl_->pivot_row_of_position.clear();
  impl_->etas.setSize(a.rows);
  impl_->alpha.resize(a.rows);
  impl_->sparse_work.resize(a.rows);
  impl_->alpha_valid = false;
}

void BasisFactorization::setBudget(const SolveBudget* budget) { impl_->budget = budget; }

void BasisFactorization::setOptions(const BasisFactorizationOptions& options) {
  impl_->options = options;
}
const BasisFactorizationOptions& BasisFactorization::options() const { return impl_->options; }

int BasisFactorization::factorize(std::vector<int>& basic) {
  Impl& f = *impl_;
  if (f.a == nullptr) throw std::logic_error("BasisFactorization::factorize before setMatrix");
  if (static_cast<int>(basic.size()) != f.m) {
    throw std::invalid_argument("BasisFactorization::factorize: basis size " +
                                std::to_string(basic.size()) + " != rows " + std::to_string(f.m));
  }
  for (int j : basic) {
    if (j < 0 || j >= f.n + f.m) {
      throw std::invalid_argument("BasisFactorization::factorize: variable index out of range");
    }
  }
  f.etas.clear();
  f.alpha_valid = false;
  f.factored = false;  // until this factorization is complete
  if (f.m == 0) return 0;
  if (SimplexOutcome why; f.budget != nullptr && f.budget->stopNow(why)) throw SolveStopped(why);

  const std::vector<int> original = basic;
  if (f.options.update == BasisUpdate::ForrestTomlin && f.options.fresh_lu == FreshLu::Markowitz) {
    f.forrest_tomlin = true;
    f.freeFactors();
    f.factorMarkowitz(basic);
    f.rememberMatching(basic);
    f.work.assign(f.m, 0.0);
    f.factored = true;
    int replaced = 0;
    for (int k = 0; k < f.m; ++k) replaced += basic[k] != original[k];
    return replaced;
  }
  for (int attempt = 0;; ++attempt) {
    f.buildB(basic);
    f.factorB();  // KLU: BTF + AMD ordering, partial pivoting with diagonal preference
    if (!f.hasBadPivot()) break;
    if (attempt >= kMaxRepairs) {
      // Should not happen; last resort B = I (the slack basis), always nonsingular.
      for (int k = 0; k < f.m; ++k) basic[k] = f.n + k;
      continue;
    }
    // Repair (cf. Koberstein 2005, sec. 5.4; Suhl & Suhl 1990): a rank-revealing LU in KLU's
    // column order finds the dependent columns and the rows left over; each dependent column is
    // replaced by the logical of one such row. The next attempt factors and checks the result.
    // Should KLU still see a tiny pivot afterwards (the two pivot sequences differ), the next
    // attempt uses pure partial pivoting in KLU and a 100 times larger tolerance here.
    std::vector<int> order(f.symbolic->Q, f.symbolic->Q + f.m);
    const double tol = f.options.singular_tol * std::pow(kRepairTolGrowth, attempt);
    const DependentColumns dep = findDependentColumns(f.m, f.b_start.data(), f.b_index.data(),
                                                      f.b_value.data(), order, tol);
    for (size_t t = 0; t < dep.columns.size(); ++t)
      basic[f.b_position[dep.columns[t]]] = f.n + dep.rows[t];
    f.pure_partial_pivoting = true;
  }
  f.pure_partial_pivoting = false;
  // Forrest-Tomlin unless asked otherwise, or unless folding F into U fills it in (then this
  // factorization takes the product form; ForrestTomlinLu::extract).
  bool extracted = true;
  f.forrest_tomlin = f.options.update == BasisUpdate::ForrestTomlin;
  if (f.forrest_tomlin) {
    const auto result = f.ft.extract(f.symbolic, f.numeric, &f.common, f.b_position.data());
    extracted = result != ForrestTomlinLu::Extract::KluFailed;
    f.forrest_tomlin = result == ForrestTomlinLu::Extract::Ok;
  }
  if (extracted && !f.forrest_tomlin)
    extracted = f.factors.extract(f.symbolic, f.numeric, &f.common, f.b_position.data());
  if (!extracted) {
    throw std::runtime_error("BasisFactorization: klu_extract failed, status " +
                             std::to_string(f.common.status));
  }
  f.rememberMatching(basic);
  f.work.assign(f.m, 0.0);
  f.factored = true;
  f.build_work = kKluWorkPerEntry * f.lu_nonzeros;
  int replaced = 0;
  for (int k = 0; k < f.m; ++k) {
    if (basic[k] != original[k]) ++replaced;
  }
  if (f.forrest_tomlin) return replaced;
  // The eta file gets room for max_updates columns of average density nnz(B)/m + a margin.
  const long per_eta = 2 + static_cast<long>(f.b_index.size()) / std::max(1, f.m);
  f.etas.reserve(f.options.max_updates,
                 std::min<long>(static_cast<long>(f.options.max_updates) * per_eta * 8,
                                static_cast<long>(f.options.max_updates) * f.m));
  return replaced;
}

void BasisFactorization::ftran(std::vector<double>& rhs) const {
  Impl& f = *impl_;
  assert(static_cast<int>(rhs.size()) == f.m && (f.m == 0 || f.factored));
  if (f.m == 0) return;
  if (f.forrest_tomlin) return f.ft.ftran(rhs, false);
  f.factors.ftran(rhs, f.work);  // x := B_0^{-1} b
  f.etas.ftran(rhs.data());     // x := E_k^{-1}..E_1^{-1} x
}

void BasisFactorization::ftranForUpdate(std::vector<double>& rhs) {
  if (impl_->forrest_tomlin && impl_->m > 0) impl_->ft.ftran(rhs, true);
  else ftran(rhs);
  impl_->alpha.value = rhs;  // same size m: copies without allocating
  impl_->alpha.rebuildIndex();
  impl_->alpha_valid = true;
}

void BasisFactorization::ftranForUpdateWith(std::vector<double>& column,
                                            std::vector<double>& other) {
  Impl& f = *impl_;
  assert(static_cast<int>(column.size()) == f.m && static_cast<int>(other.size()) == f.m);
  if (f.m == 0) return;
  if (f.forrest_tomlin) {
    f.ft.ftran(other, false);
    f.ft.ftran(column, true);
  } else {
    if (f.work2.size() != column.size()) f.work2.assign(f.m, 0.0);
    f.factors.ftran2(column, other, f.work, f.work2);  // both := B_0^{-1} (both)
    f.etas.ftran(column.data());
    f.etas.ftran(other.data());
  }
  f.alpha.value = column;
  f.alpha.rebuildIndex();
  f.alpha_valid = true;
}

void BasisFactorization::ftran(ScatteredVector& rhs) const {
  impl_->ftranScattered(rhs, impl_->ftran_density);
}

void BasisFactorization::ftranForUpdate(ScatteredVector& column) {
  impl_->ftranScattered(column, impl_->column_density, true);
  impl_->alpha.copyFrom(column);
  impl_->alpha_valid = true;
}

void BasisFactorization::ftranForUpdateWith(ScatteredVector& column, ScatteredVector& other,
                                            ScatteredVector* third) {
  Impl& f = *impl_;
  const bool dense = f.m > 0 && !f.column_density.hyperSparse() && !f.other_density.hyperSparse() &&
                     (third == nullptr || !f.ftran_density.hyperSparse());
  if (dense && f.forrest_tomlin) {
    // Every result dense: one plain pass over the factors serves all of them.
    ScatteredVector* xs[3] = {&column, &other, third};
    f.ft.ftranDense(xs, third != nullptr ? 3 : 2, true);
    f.column_density.record(column.count(), f.m);
    f.other_density.record(other.count(), f.m);
    if (third != nullptr) f.ftran_density.record(third->count(), f.m);
    f.alpha.copyFrom(column);
    f.alpha_valid = true;
    return;
  }
  if (third != nullptr) f.ftranScattered(*third, f.ftran_density);
  if (dense && !f.forrest_tomlin) {
    // Both results dense: one plain pass over the factors serves both (as the dense API).
    if (f.work2.size() != column.value.size()) f.work2.assign(f.m, 0.0);
    f.factors.ftran2(column.value, other.value, f.work, f.work2);
    column.rebuildIndex();
    other.rebuildIndex();
    f.column_density.record(column.count(), f.m);  // of B_0^{-1} alone, as ftranScattered
    f.other_density.record(other.count(), f.m);
    f.etas.ftran(column);
    f.etas.ftran(other);
    f.alpha.copyFrom(column);
    f.alpha_valid = true;
    return;
  }
  f.ftranScattered(other, f.other_density);
  ftranForUpdate(column);
}

void BasisFactorization::btran(ScatteredVector& rhs) const {
  Impl& f = *impl_;
  assert(rhs.size() == f.m && (f.m == 0 || f.factored));
  if (f.m == 0) return;
  if (f.forrest_tomlin) {
    f.ft.btran(rhs, f.btran_density.hyperSparse());
    f.btran_density.record(rhs.count(), f.m);
    return;
  }
  f.etas.btran(rhs, f.eta_btran_density.hyperSparse());  // y := E_1^{-T}..E_k^{-T} c
  f.eta_btran_density.record(rhs.count(), f.m);
  f.factors.btran(rhs, f.sparse_work, f.btran_density.hyperSparse());  // y := B_0^{-T} y
  f.btran_density.record(rhs.count(), f.m);
}

void BasisFactorization::btran(std::vector<double>& rhs) const {
  Impl& f = *impl_;
  assert(static_cast<int>(rhs.size()) == f.m && (f.m == 0 || f.factored));
  if (f.m == 0) return;
  if (f.forrest_tomlin) return f.ft.btran(rhs);
  f.etas.btran(rhs.data());     // y := E_1^{-T}..E_k^{-T} c
  f.factors.btran(rhs, f.work);  // y := B_0^{-T} y
}

bool BasisFactorization::update(int pos) {
  Impl& f = *impl_;
  if (!f.alpha_valid || pos < 0 || pos >= f.m) return false;
  if (updatesSinceFactorization() >= f.options.max_updates) return false;
  // Stability test: alpha_p is the pivot of E; a tiny one relative to the column makes E^{-1}
  // blow up every later solve.
  double alpha_max = 0.0;
  for (int i : f.alpha.index) alpha_max = std::max(alpha_max, std::abs(f.alpha.value[i]));
  const double pivot = f.alpha.value[pos];
  if (!(std::abs(pivot) >= f.options.update_pivot_tol * alpha_max) || pivot == 0.0) return false;
  if (f.forrest_tomlin) {
    // Refused when U's new pivot disagrees with alpha_p u_pp (lost accuracy): refactorize.
    if (!f.ft.update(pos, pivot, f.options.eta_drop_tol)) return false;
    f.alpha_valid = false;
    if (f.ft.updates() == 1) f.work_at_first_update = f.ft.solveWork();
    if (f.ft.updates() == 2) f.iteration_work = f.ft.solveWork() - f.work_at_first_update;
    return true;
  }
  f.etas.append(pos, f.alpha, f.options.eta_drop_tol * alpha_max);
  f.alpha_valid = false;
  return true;
}

bool BasisFactorization::refactorizationPays() const {
  const Impl& f = *impl_;
  if (!f.forrest_tomlin || f.ft.updates() < 3) return false;
  const long since = f.ft.solveWork() - f.work_at_first_update;
  return since - f.iteration_work * (f.ft.updates() - 1) > kBuildWorkScale * f.build_work;
}

BasisUpdate BasisFactorization::currentUpdate() const {
  return impl_->forrest_tomlin ? BasisUpdate::ForrestTomlin : BasisUpdate::ProductForm;
}

int BasisFactorization::updatesSinceFactorization() const {
  return impl_->forrest_tomlin ? impl_->ft.updates() : impl_->etas.count();
}
int BasisFactorization::size() const { return impl_->m; }
long BasisFactorization::factorNonzeros() const { return impl_->lu_nonzeros; }
long BasisFactorization::etaNonzeros() const {
  return impl_->forrest_tomlin ? impl_->ft.updateNonzeros() : impl_->etas.nonzeros();
}

}  // namespace discern::lp

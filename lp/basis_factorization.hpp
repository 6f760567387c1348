#pragma once
/// \file basis_factorization.hpp
/// LU factorization of the simplex basis B and its updates between refactorizations.
///
/// The variables of the computational form are the n columns of A followed by the m logicals:
/// variable j < n is column j of A, variable n + i is the unit column e_i. B is m x m; its k-th
/// column is the column of variable basic[k].
///
/// \code
///   BasisFactorization f;
///   f.setMatrix(a);                    // a: m x n CSC, kept by reference
///   std::vector<int> basic = ...;      // m variable indices
///   f.factorize(basic);                // may swap dependent columns for logicals
///   std::vector<double> col = ...;     // a_q, dense size m
///   f.ftranForUpdate(col);             // col = B^{-1} a_q, and remembers what update() needs
///   f.update(r);                       // column at position r leaves, q enters
///   std::vector<double> e_r(m, 0.0); e_r[r] = 1.0;
///   f.btran(e_r);                      // e_r = B^{-T} e_r  (row r of B^{-1})
/// \endcode
#include <memory>
#include <vector>

#include "core/sparse_matrix.hpp"
#include "lp/lp_options.hpp"
#include "lp/scattered_vector.hpp"
#include "lp/solve_budget.hpp"

namespace discern::lp {

/// The fresh LU behind the Forrest-Tomlin updates:
///   Markowitz: Markowitz pivoting with a threshold after the triangular parts (lp/markowitz_lu.hpp),
///              one triangular pair P B Q = L U;
///   Klu:       KLU (BTF + AMD, partial pivoting), its off-diagonal blocks folded into U; a fold
///              that fills in takes the product form for that factorization.
/// The product form (BasisUpdate::ProductForm) always factors with KLU.
enum class FreshLu { Markowitz, Klu };

/// Tolerances of the factorization (all relative, see basis_factorization.cpp for their use).
struct BasisFactorizationOptions {
  /// A pivot u_kk of the fresh LU with |u_kk| <= singular_tol * max|B(:,k)| marks column k of B
  /// as linearly dependent on the columns pivoted before it; factorize() then swaps it out.
  double singular_tol = 1e-11;
  /// update() refuses the pivot alpha_r = (B^{-1} a_q)_r when
  /// |alpha_r| < update_pivot_tol * max_i |alpha_i| (the eta column would be ill-conditioned).
  double update_pivot_tol = 1e-9;
  /// update() returns false once this many eta columns are stored (the caller refactorizes).
  int max_updates = 1000;
  /// Eta entries with |alpha_j| <= eta_drop_tol * max_i |alpha_i| are not stored.
  double eta_drop_tol = 1e-14;
  /// Threshold partial pivoting in KLU (klu_common::tol): the "diagonal" pivot is kept while
  /// |u_kk| >= klu_pivot_tol * max |column|. KLU's default 1e-3 lost 1e-10 of accuracy on
  /// well-conditioned random bases; 0.1 is the usual choice for simplex bases (Suhl & Suhl 1990).
  double klu_pivot_tol = 0.1;
  /// Markowitz LU (lp/markowitz_lu.hpp): the pivot threshold |a_pq| >= this * max_i |a_iq|
  /// (HiGHS and Suhl & Suhl 1990: 0.1) and the lines searched once a pivot is found.
  double markowitz_threshold = 0.1;
  int markowitz_search_limit = 8;
  FreshLu fresh_lu = FreshLu::Markowitz;
  /// How the factors follow basis changes between refactorizations (lp/lp_options.hpp): U
  /// changed in place plus a row eta (lp/forrest_tomlin_lu.hpp), or an eta column B^{-1} a_q per
  /// update. Read by factorize().
  BasisUpdate update = BasisUpdate::ForrestTomlin;
};

class BasisFactorization {
 public:
  BasisFactorization();
  ~BasisFactorization();
  BasisFactorization(const BasisFactorization&) = delete;
  BasisFactorization& operator=(const BasisFactorization&) = delete;

  /// The structural matrix; must outlive this object (or the next setMatrix call).
  void setMatrix(const core::SparseMatrix& a);

  /// Fresh factorization of B. If B is (numerically) singular, the dependent columns are replaced
  /// by logicals of rows no basic column covers: `basic` is changed in place. Returns the number
  /// of replacements (0 when B was nonsingular).
  int factorize(std::vector<int>& basic);

  /// FTRAN: rhs := B^{-1} rhs (dense, size m).
  void ftran(std::vector<double>& rhs) const;
  /// FTRAN of the entering column; also keeps what the next update() needs.
  void ftranForUpdate(std::vector<double>& rhs);
  /// ftranForUpdate(column) and ftran(other) in one pass over the factors (the dual simplex's
  /// entering column and its steepest-edge vector tau = B^{-1} rho_r; HiGHS does the same).
  void ftranForUpdateWith(std::vector<double>& column, std::vector<double>& other);
  /// BTRAN: rhs := B^{-T} rhs (dense, size m).
  void btran(std::vector<double>& rhs) const;

  /// The same four on scattered vectors of size m (lp/scattered_vector.hpp): only the listed
  /// entries of the right-hand side are read, a sparse one takes the hyper-sparse paths of the
  /// factors and their updates, and the result lists its entries (Hall & McKinnon 2005).
  void ftran(ScatteredVector& rhs) const;
  void ftranForUpdate(ScatteredVector& column);
  /// ... and a third vector, if given (the dual simplex's B^{-1} of its bound flips): with
  /// Forrest-Tomlin factors and every result expected dense, one plain pass over the factors
  /// serves all of them.
  void ftranForUpdateWith(ScatteredVector& column, ScatteredVector& other,
                          ScatteredVector* third = nullptr);
  void btran(ScatteredVector& rhs) const;

  /// Replaces the column at basis position `pos` by the column last passed to ftranForUpdate().
  /// Returns false if the update is numerically unsafe (|alpha_pos| < update_pivot_tol *
  /// max|alpha|), if no column is remembered, if max_updates are stored, or (Forrest-Tomlin) if U's
  /// new pivot disagrees with alpha_pos u_pp; nothing is changed then
  /// and the caller must refactorize (with basic[pos] = q, if it still wants the exchange).
  bool update(int pos);

  int updatesSinceFactorization() const;
  /// Whether the updates have cost the solves more work than a fresh factorization costs: the
  /// entries the solves visited since the first update, beyond what the iteration after it
  /// visited (with one update) times the updates since, exceed the entries the last
  /// factorization visited (Forrest-Tomlin only; HiGHS refactorizes on the same balance of
  /// its "synthetic clock").
  bool refactorizationPays() const;
  /// The update the current factorization uses: options().update, except that a
  /// Forrest-Tomlin factorization whose fold of the BTF's off-diagonal blocks into U fills in
  /// takes the product form (lp/forrest_tomlin_lu.hpp).
  BasisUpdate currentUpdate() const;
  int size() const;

  void setOptions(const BasisFactorizationOptions& options);
  /// The budget a fresh factorization checks (or null): when it says stop, factorize() throws
  /// SolveStopped (lp/solve_budget.hpp) and the factors are not valid.
  void setBudget(const SolveBudget* budget);
  const BasisFactorizationOptions& options() const;
  /// Nonzeros of the fresh factors L + U (KLU, incl. off-diagonal BTF blocks), and those the
  /// updates added since (the eta file; or the row etas and new columns of U).
  long factorNonzeros() const;
  long etaNonzeros() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace discern::lp

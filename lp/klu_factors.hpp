#pragma once
/// \file klu_factors.hpp
/// The factors of one KLU factorization as plain compressed arrays, with FTRAN and BTRAN that
/// skip zero entries of the vector they work on.
///
/// KLU (Davis & Palamadai Natarajan 2010) factors a basis B as
///     M = P R^{-1} B Q = L U + F,
/// where P, Q are permutations, R = diag(r) the row scaling, L U the LU factors of the diagonal
/// blocks of a block upper triangular form, and F the entries above the diagonal blocks.
/// klu_solve runs its loops over every entry whether the vector entry it multiplies is zero or
/// not, and spends three passes over the vector on permuting and scaling. Simplex vectors are
/// sparse (B^{-1} a_q, B^{-T} e_r), so here
///   - every scatter loop first asks whether the value it spreads is zero (the "hyper-sparsity
///     lite" of Hall & McKinnon 2005, without their symbolic pass);
///   - the row scaling is folded into the copies: with D = diag(r by pivot position),
///     D M = (D L D^{-1}) (D U) + D F = P B Q is again "unit lower x upper + F";
///   - the copies' indices name the vector slots directly (FTRAN works on b indexed by the rows
///     of B, BTRAN on c indexed by basis positions), so a solve needs a single permutation pass
///     at its end.
///
///   FTRAN  B x = b, with b's slot of pivot k = row P(k):   for the blocks from last to first:
///            v_k := L_k^{-1} v_k,  v_k := U_k^{-1} v_k  (column-wise scatters),
///            v_earlier -= F(:, block k) v_k;            then x(Q(k)) = v(P(k)).
///   BTRAN  B^T y = c, with c's slot of pivot k = position Q(k): for the blocks from first to last:
///            w_k := U_k^{-T} w_k,  w_k := L_k^{-T} w_k  (row-wise scatters),
///            w_later -= F(block k, :)^T w_k;            then y(P(k)) = w(Q(k)).
/// The copies (by column and by row) are built once per factorization, in O(nnz) time.
///
/// Usage:
/// \code
///   KluFactors f;
///   f.extract(symbolic, numeric, &common);   // after klu_factor
///   f.ftran(x, work);                        // x := B^{-1} x (x and work swap storage)
///   f.btran(y, work);                        // y := B^{-T} y
/// \endcode
#include <vector>

namespace discern::lp {

class KluFactors {
 public:
  /// Copies the factors of klu_factor's result. The arguments are KLU's klu_symbolic*,
  /// klu_numeric* and klu_common* (untyped here so that this header needs no SuiteSparse
  /// include path). `column_map` (or null for the identity) names the basis position of each
  /// column of the matrix KLU factored, when that matrix is B with its columns permuted.
  /// Returns false if klu_extract fails (out of memory).
  bool extract(void* symbolic, void* numeric, void* common, const int* column_map = nullptr);

  int size() const { return n_; }
  /// Pivot k eliminated row rowOfPivot(k) of B, in the column of basis position
  /// positionOfPivot(k).
  int rowOfPivot(int k) const { return row_of_pivot_[k]; }
  int positionOfPivot(int k) const { return col_of_pivot_[k]; }
  /// x := B^{-1} x. `work` must have size(); the result is written into it and the two vectors
  /// then swap their storage (no copy), so `work` holds garbage on return.
  void ftran(std::vector<double>& x, std::vector<double>& work) const;
  /// x1 := B^{-1} x1 and x2 := B^{-1} x2 in one pass over the factors (each pivot's index and
  /// value arrays are read once for both), with work1, work2 as for ftran.
  void ftran2(std::vector<double>& x1, std::vector<double>& x2, std::vector<double>& work1,
              std::vector<double>& work2) const;
  /// y := B^{-T} y, with `work` as for ftran.
  void btran(std::vector<double>& y, std::vector<double>& work) const;

 private:
  /// A sparse matrix in compressed form (by column or by row, as named where used). Its outer
  /// index is the pivot position, its inner indices are vector slots (see the file comment).
  struct Compressed {
    std::vector<int> start, index;
    std::vector<double> value;
  };

  static void scatterColumn(const Compressed& m, int k, double value, double* x);
  static void scatterColumn2(const Compressed& m, int k, double v1, double* x1, double v2,
                             double* x2);
  double divideByPivot(double& z, int k) const;

  int n_ = 0;
  std::vector<int> block_start_;  ///< block k holds pivot positions [start[k], start[k+1])
  std::vector<int> row_of_pivot_;  ///< P: pivot k eliminates row row_of_pivot_[k] of B
  std::vector<int> col_of_pivot_;  ///< Q: pivot k is column col_of_pivot_[k] of B
  std::vector<double> u_diagonal_;  ///< of D U, by pivot position
  Compressed l_cols_, u_cols_, f_cols_;  ///< strict parts of L and U, and F, by column
  Compressed l_rows_, u_rows_, f_rows_;  ///< the same, by row
};

}  // namespace discern::lp

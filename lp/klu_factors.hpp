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
/// Hyper-sparse solves (Gilbert & Peierls 1988; Hall & McKinnon 2005): a right-hand
/// side with few nonzeros changes only the pivots it reaches in the graph of the factors. Here
/// the nodes are KLU's diagonal blocks (almost all of one pivot in simplex bases); FTRAN has an
/// edge from block k to every block holding a row of F(:, block k), BTRAN one from block k to
/// every block holding a column of F(block k, :). A depth-first search from the blocks of the
/// nonzeros of b gives the reached blocks in topological order, and the solve runs the same
/// block steps as above on them alone, in O(reach + its edges) instead of O(m). A right-hand
/// side with more than kDenseInputFraction * m nonzeros takes the plain loop (its reach would
/// be a large part of the blocks anyway), and so does one whose reach turns out larger than
/// kDenseReachFraction * m (the switch of Hall & McKinnon 2005 at a predicted density).
///
/// Usage:
/// \code
///   KluFactors f;
///   f.extract(symbolic, numeric, &common);   // after klu_factor
///   f.ftran(x, work);                        // x := B^{-1} x (x and work swap storage)
///   f.btran(y, work);                        // y := B^{-T} y
/// \endcode
#include <vector>

#include "lp/depth_first_reach.hpp"
#include "lp/scattered_vector.hpp"

namespace discern::lp {

/// The parts of one KLU factorization as klu_extract hands them out, in pivot space: L and U
/// of the diagonal blocks and F above them by compressed columns (inner indices are pivot
/// positions, diagonals of L and U included), P (the row of B of each pivot), Q (the column of
/// each pivot), KLU's row scale factors r by pivot, and the block starts. Both factor copies
/// (KluFactors for the product form, ForrestTomlinLu) are built from these.
struct KluParts {
  int n = 0;
  std::vector<int> lp, li, up, ui, fp, fi, p, q, blocks;
  std::vector<double> lx, ux, fx, r;
  long unz = 0, nzoff = 0;  ///< entries of U (with its diagonal) and of F
  /// From klu_symbolic*, klu_numeric*, klu_common*; false if klu_extract fails.
  bool extract(void* symbolic, void* numeric, void* common);
};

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

  /// The same solves on scattered vectors (x indexed by rows of B on entry, by basis positions
  /// on return; y the other way round). `work` must be all zero of size(); it is all zero
  /// again on return (x and work swap storage). The result lists only its nonzeros, and a
  /// sparse right-hand side takes the hyper-sparse path (see the file comment) unless
  /// `hyper_sparse` is false (the caller expects a dense result: the search would not pay).
  void ftran(ScatteredVector& x, ScatteredVector& work, bool hyper_sparse = true) const;
  void btran(ScatteredVector& y, ScatteredVector& work, bool hyper_sparse = true) const;
  /// Right-hand sides with more nonzeros than this fraction of m take the plain loop.
  static constexpr double kDenseInputFraction = 0.1;
  /// The search gives up, and the plain loop runs, once its reach exceeds this fraction of m
  /// (each reached pivot then costs more than its share of the plain loop).
  static constexpr double kDenseReachFraction = 0.25;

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
  void solveBlock(int b, double* x, bool forward) const;  ///< block b's step of FTRAN or BTRAN
  /// Edges between blocks: block b points to index[start[b] .. start[b+1]).
  struct BlockGraph {
    std::vector<int> start, index;
  };
  void buildBlockGraph(const Compressed& f, const std::vector<int>& pivot_of_slot,
                       BlockGraph& graph) const;
  /// The blocks reached from those of the listed slots (lp/depth_first_reach.hpp), in
  /// topological order, into search_.reach[top..blocks); returns top, or -1 (marks cleared)
  /// once the reached blocks hold more than max_pivots pivots.
  int reach(const BlockGraph& graph, const std::vector<int>& block_of_slot,
            const std::vector<int>& slots, int max_pivots) const;
  /// FTRAN (forward) or BTRAN on x by the plain loop or the hyper-sparse one, then the
  /// permutation into work (which lists the nonzeros), clearing x; then x and work swap.
  void solve(ScatteredVector& x, ScatteredVector& work, bool forward, bool hyper_sparse) const;

  int n_ = 0;
  std::vector<int> block_start_;  ///< block k holds pivot positions [start[k], start[k+1])
  std::vector<int> row_of_pivot_;  ///< P: pivot k eliminates row row_of_pivot_[k] of B
  std::vector<int> col_of_pivot_;  ///< Q: pivot k is column col_of_pivot_[k] of B
  std::vector<double> u_diagonal_;  ///< of D U, by pivot position
  std::vector<double> u_inverse_;   ///< 1 / u_diagonal_: solves multiply (a division is slow)
  Compressed l_cols_, u_cols_, f_cols_;  ///< strict parts of L and U, and F, by column
  Compressed l_rows_, u_rows_, f_rows_;  ///< the same, by row
  std::vector<int> block_of_pivot_;
  std::vector<int> block_of_row_;       ///< block of the pivot that eliminated row i of B
  std::vector<int> block_of_position_;  ///< block of the pivot of basis position k
  BlockGraph ftran_graph_, btran_graph_;
  // Scratch of the depth-first search (all marks 0 between calls).
  mutable ReachScratch search_;
};

}  // namespace discern::lp

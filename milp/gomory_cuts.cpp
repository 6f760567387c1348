#include "milp/gomory_cuts.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

namespace discern::milp {

void separateGomory(const CutRows& rows, const lp::Basis& basis, const MirPoint& p,
                    double integrality_tol, int max_rows, const MirOptions& opt,
                    std::vector<Cut>& out) {
  const int n = rows.numColumns(), m = rows.size();
  if (static_cast<int>(basis.columns.size()) != n || static_cast<int>(basis.rows.size()) != m)
    return;
  // The basis matrix, transposed: row `pos` of B^T is the column of the pos-th basic variable.
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<int> position(n, -1);
  std::vector<int> col_rows;
  std::vector<double> col_vals;
  int pos = 0;
  for (int j = 0; j < n; ++j) {
    if (basis.columns[j] != lp::BasisStatus::Basic) continue;
    if (pos >= m) return;
    rows.column(j, col_rows, col_vals);
    for (std::size_t k = 0; k < col_rows.size(); ++k) entries.emplace_back(pos, col_rows[k], col_vals[k]);
    position[j] = pos++;
  }
  for (int i = 0; i < m; ++i) {
    if (basis.rows[i] != lp::BasisStatus::Basic) continue;
    if (pos >= m) return;
    entries.emplace_back(pos++, i, -1.0);
  }
  if (pos != m) return;
  // candidates: fractional basic integer columns, most fractional first
  std::vector<std::pair<double, int>> cand;
  for (int j = 0; j < n; ++j) {
    if (position[j] < 0 || !rows.isInteger(j)) continue;
    const double f = p.x[j] - std::floor(p.x[j]);
    if (f < opt.min_fraction || f > 1.0 - opt.min_fraction) continue;
    if (f <= integrality_tol || f >= 1.0 - integrality_tol) continue;
    cand.push_back({std::abs(f - 0.5), j});
  }
  if (cand.empty()) return;
  std::sort(cand.begin(), cand.end());
  if (static_cast<int>(cand.size()) > max_rows) cand.resize(max_rows);

  Eigen::SparseMatrix<double> bt(m, m);
  bt.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(bt);
  if (lu.info() != Eigen::Success) return;

  // nonbasic columns move to the bound they sit at; basic ones to the closest bound
  std::vector<char> complement_upper(n, 0);
  for (int j = 0; j < n; ++j)
    complement_upper[j] = basis.columns[j] == lp::BasisStatus::AtUpper ||
                          (basis.columns[j] == lp::BasisStatus::Basic &&
                           p.up[j] - p.x[j] < p.x[j] - p.lo[j]);
  Aggregation agg(n);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(m);
  constexpr double kZeroMultiplier = 1e-12;
  for (const auto& [score, j] : cand) {
    (void)score;
    e.setZero();
    e[position[j]] = 1.0;
    // B u' = e_r with B = (B^T)^T: row r of B^{-1} is u^T with B^T u = e_r
    const Eigen::VectorXd u = lu.solve(e);
    if (lu.info() != Eigen::Success || !u.allFinite()) continue;
    agg.clear();
    bool ok = true;
    for (int i = 0; i < m && ok; ++i) {
      if (std::abs(u[i]) <= kZeroMultiplier) continue;
      // the side the activity sits at (nonbasic) or the closest finite one
      bool upper_side;
      if (basis.rows[i] == lp::BasisStatus::AtUpper) upper_side = true;
      else if (basis.rows[i] == lp::BasisStatus::AtLower) upper_side = false;
      else {
        const double a = rows.activity(i, p.x);
        upper_side = !std::isfinite(rows.lower(i)) ||
                     (std::isfinite(rows.upper(i)) && rows.upper(i) - a <= a - rows.lower(i));
      }
      if (!agg.addRow(rows, i, u[i], upper_side)) ok = agg.addRow(rows, i, u[i], !upper_side);
    }
    if (!ok) continue;
    if (auto c = mirCut(agg, rows, p, 1.0, complement_upper, opt)) out.push_back(std::move(*c));
  }
}

}  // namespace discern::milp

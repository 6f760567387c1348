/// \file certificate_checker.cpp
/// The independent LP certificate checker; the math of every check is stated in
/// certificate_checker.hpp. Written apart from the simplex: only core/* and lp_result.hpp.
#include "lp/certificate_checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace discern::lp {

std::string_view toString(Check check) {
  switch (check) {
    case Check::Sizes: return "sizes";
    case Check::NotFinite: return "not_finite";
    case Check::ColumnBound: return "primal_column_bound";
    case Check::RowBound: return "primal_row_bound";
    case Check::RowActivity: return "row_activity_mismatch";
    case Check::ReducedCost: return "reduced_cost_mismatch";
    case Check::DualSignRow: return "dual_sign_row";
    case Check::DualSignColumn: return "dual_sign_column";
    case Check::Objective: return "objective_mismatch";
    case Check::DualityGap: return "duality_gap";
    case Check::FarkasEmpty: return "farkas_empty";
    case Check::FarkasRowBound: return "farkas_row_bound";
    case Check::FarkasColumnBound: return "farkas_column_bound";
    case Check::FarkasMargin: return "farkas_margin";
    case Check::RayEmpty: return "ray_empty";
    case Check::RayColumnBound: return "ray_column_bound";
    case Check::RayRowBound: return "ray_row_bound";
    case Check::RayDirection: return "ray_direction";
  }
  return "unknown";
}

bool CheckReport::failed(Check check) const {
  return std::any_of(details.begin(), details.end(),
                     [check](const Failure& f) { return f.check == check; });
}

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

bool finite(double v) { return std::isfinite(v); }

/// The worst offender of one check over all rows or columns.
struct Worst {
  double amount = 0.0;  ///< largest relative measure seen (also below the tolerance)
  int index = -1;       ///< where it was seen
  double value = 0.0;   ///< the offending value (for the message)
  double bound = 0.0;   ///< the bound it was compared with (for the message)
  int count = 0;        ///< how many exceeded the tolerance

  void offer(double rel, double tol, int i, double v, double b) {
    if (rel > tol) ++count;
    if (rel > amount) {
      amount = rel;
      index = i;
      value = v;
      bound = b;
    }
  }
};

class Checker {
 public:
  Checker(const core::Model& model, const Result& result, const CheckTolerances& tol)
      : model_(model),
        r_(result),
        tol_(tol),
        a_(model.matrix()),
        m_(model.numRows()),
        n_(model.numColumns()),
        sigma_(model.sense() == core::ObjectiveSense::Minimize ? 1.0 : -1.0) {
    rep_.status = result.status;
  }

  CheckReport run() {
    using core::Status;
    switch (r_.status) {
      case Status::Optimal: checkOptimal(); break;
      case Status::Feasible: checkFeasible(); break;
      case Status::Infeasible: checkFarkas(); break;
      case Status::Unbounded: checkUnbounded(); break;
      case Status::DualInfeasible: checkRay(); break;
      default: rep_.notes.push_back("nothing to check: status makes no claim"); break;
    }
    rep_.ok = rep_.details.empty();
    return std::move(rep_);
  }

 private:
  // ---- helpers -------------------------------------------------------------------------
  /// "column #j 'name'" (or "row #i ..."), the name if the model has one.
  static std::string lineName(const char* kind, int k, const std::vector<std::string>& names) {
    std::string s = std::string(kind) + " #" + std::to_string(k);
    if (k >= 0 && k < static_cast<int>(names.size()) && !names[k].empty()) s += " '" + names[k] + "'";
    return s;
  }
  std::string colName(int j) const { return lineName("column", j, model_.columnNames()); }
  std::string rowName(int i) const { return lineName("row", i, model_.rowNames()); }

  void fail(Check check, double amount, double tolerance, int index, int count,
            const std::string& details) {
    Failure f{.check = check, .amount = amount, .tolerance = tolerance, .index = index,
              .count = count, .message = std::string(toString(check)) + ": " + details};
    rep_.failures.push_back(f.message);
    rep_.details.push_back(std::move(f));
  }

  /// Reports the worst offender of a per-row / per-column check if it exceeds the tolerance.
  void failIfOver(Check check, const Worst& w, double tol, bool is_row, const std::string& what) {
    if (w.count == 0) return;
    const std::string where = is_row ? rowName(w.index) : colName(w.index);
    std::string msg = std::to_string(w.count) + (is_row ? " row(s)" : " column(s)") +
                      "; worst " + where + ": " + what + " value " + num(w.value) + " vs " +
                      num(w.bound) + ", relative " + num(w.amount) + " > tol " + num(tol);
    fail(check, w.amount, tol, w.index, w.count, msg);
  }

  bool checkSize(const std::vector<double>& v, int expected, const char* what) {
    if (static_cast<int>(v.size()) == expected) return true;
    fail(Check::Sizes, static_cast<double>(v.size()), expected, -1, 1,
         std::string(what) + " has " + std::to_string(v.size()) + " entries, expected " +
             std::to_string(expected));
    return false;
  }

  bool checkFinite(const std::vector<double>& v, const char* what) {
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!finite(v[k])) {
        fail(Check::NotFinite, v[k], 0.0, static_cast<int>(k), 1,
             std::string(what) + "[" + std::to_string(k) + "] = " + num(v[k]));
        return false;
      }
    }
    return true;
  }

  // ---- primal --------------------------------------------------------------------------
  /// Checks l <= x <= u and rl <= A x <= ru with A x recomputed; violation of a bound b is
  /// measured as (amount outside) / (1 + |b|). Fills activity_ = A x. Returns false if x is
  /// unusable (wrong size, not finite).
  bool checkPrimal() {
    const std::vector<double>& x = r_.x;
    if (!checkSize(x, n_, "x") || !checkFinite(x, "x")) return false;
    const auto& l = model_.colLower();
    const auto& u = model_.colUpper();
    const auto& rl = model_.rowLower();
    const auto& ru = model_.rowUpper();

    Worst col;
    for (int j = 0; j < n_; ++j) {
      if (x[j] < l[j]) col.offer((l[j] - x[j]) / (1.0 + std::fabs(l[j])), tol_.primal, j, x[j], l[j]);
      if (x[j] > u[j]) col.offer((x[j] - u[j]) / (1.0 + std::fabs(u[j])), tol_.primal, j, x[j], u[j]);
    }

    // activity a = A x and the size of its terms, sum_j |A_ij x_j|
    activity_.assign(m_, 0.0);
    std::vector<double> terms(m_, 0.0);
    for (int j = 0; j < n_; ++j)
      for (int k = a_.start[j]; k < a_.start[j + 1]; ++k) {
        activity_[a_.index[k]] += a_.value[k] * x[j];
        terms[a_.index[k]] += std::fabs(a_.value[k] * x[j]);
      }

    Worst row;
    for (int i = 0; i < m_; ++i) {
      const double ai = activity_[i];
      if (ai < rl[i]) row.offer((rl[i] - ai) / (1.0 + std::fabs(rl[i])), tol_.primal, i, ai, rl[i]);
      if (ai > ru[i]) row.offer((ai - ru[i]) / (1.0 + std::fabs(ru[i])), tol_.primal, i, ai, ru[i]);
    }
    rep_.primal_violation = std::max(col.amount, row.amount);
    failIfOver(Check::ColumnBound, col, tol_.primal, false, "x");
    failIfOver(Check::RowBound, row, tol_.primal, true, "A x");

    // reported activity (optional) must agree with the recomputed one
    if (!r_.row_activity.empty() && checkSize(r_.row_activity, m_, "row_activity") &&
        checkFinite(r_.row_activity, "row_activity")) {
      Worst diff;
      for (int i = 0; i < m_; ++i)
        diff.offer(std::fabs(r_.row_activity[i] - activity_[i]) / (1.0 + terms[i]),
                   tol_.consistency, i, r_.row_activity[i], activity_[i]);
      failIfOver(Check::RowActivity, diff, tol_.consistency, true, "reported A x");
    }

    // P = c^T x + c0
    rep_.primal_objective = model_.objectiveConstant();
    for (int j = 0; j < n_; ++j) rep_.primal_objective += model_.cost()[j] * x[j];
    return true;
  }

  /// |reported objective - P| / (1 + |P|) <= objective tolerance.
  void checkReportedObjective() {
    const double p = rep_.primal_objective;
    if (!finite(r_.objective)) {
      fail(Check::NotFinite, r_.objective, 0.0, -1, 1, "objective = " + num(r_.objective));
      return;
    }
    rep_.objective_error = std::fabs(r_.objective - p) / (1.0 + std::fabs(p));
    if (rep_.objective_error > tol_.objective)
      fail(Check::Objective, rep_.objective_error, tol_.objective, -1, 1,
           "reported " + num(r_.objective) + " vs c^T x + c0 = " + num(p) + ", relative " +
               num(rep_.objective_error) + " > tol " + num(tol_.objective));
  }

  void checkFeasible() {
    if (checkPrimal()) checkReportedObjective();
  }

  // ---- optimal: primal + dual + gap ------------------------------------------------------
  void checkOptimal() {
    const bool primal_ok = checkPrimal();
    if (primal_ok) checkReportedObjective();

    const std::vector<double>& y = r_.row_dual;
    if (!checkSize(y, m_, "row_dual") || !checkFinite(y, "row_dual")) return;
    const auto& c = model_.cost();
    const auto& l = model_.colLower();
    const auto& u = model_.colUpper();
    const auto& rl = model_.rowLower();
    const auto& ru = model_.rowUpper();

    // d = c - A^T y, with the size of the cancelling terms per column
    std::vector<double> d(n_), term_max(n_, 0.0), term_sum(n_, 0.0);
    double cnorm = 0.0;
    std::vector<double> row_norm(m_, 0.0);  // max_j |A_ij|
    for (int j = 0; j < n_; ++j) {
      double s = c[j];
      for (int k = a_.start[j]; k < a_.start[j + 1]; ++k) {
        const double t = a_.value[k] * y[a_.index[k]];
        s -= t;
        term_max[j] = std::max(term_max[j], std::fabs(t));
        term_sum[j] += std::fabs(t);
        row_norm[a_.index[k]] = std::max(row_norm[a_.index[k]], std::fabs(a_.value[k]));
      }
      d[j] = s;
      cnorm = std::max(cnorm, std::fabs(c[j]));
    }

    if (!r_.reduced_cost.empty() && checkSize(r_.reduced_cost, n_, "reduced_cost") &&
        checkFinite(r_.reduced_cost, "reduced_cost")) {
      Worst diff;
      for (int j = 0; j < n_; ++j)
        diff.offer(std::fabs(r_.reduced_cost[j] - d[j]) / (1.0 + std::fabs(c[j]) + term_sum[j]),
                   tol_.consistency, j, r_.reduced_cost[j], d[j]);
      failIfOver(Check::ReducedCost, diff, tol_.consistency, false, "reported d");
    }

    // Dual feasibility in min form (ys = sigma y, ds = sigma d) and the dual objective
    //   D = sum_i (ys_i > 0 ? y_i rl_i : y_i ru_i) + sum_j (ds_j > 0 ? d_j l_j : d_j u_j) + c0.
    // A multiplier pointing at an infinite bound is a sign violation; its term is left out of D
    // (it would be infinite) and reported by the sign check instead.
    double dual = model_.objectiveConstant();
    Worst row_sign, col_sign;
    for (int i = 0; i < m_; ++i) {
      const double ys = sigma_ * y[i];
      if (ys > 0.0) {
        if (finite(rl[i])) dual += y[i] * rl[i];
        else row_sign.offer(ys * row_norm[i] / (1.0 + cnorm), tol_.dual, i, y[i], rl[i]);
      } else if (ys < 0.0) {
        if (finite(ru[i])) dual += y[i] * ru[i];
        else row_sign.offer(-ys * row_norm[i] / (1.0 + cnorm), tol_.dual, i, y[i], ru[i]);
      }
    }
    for (int j = 0; j < n_; ++j) {
      const double ds = sigma_ * d[j];
      const double scale = 1.0 + std::max(std::fabs(c[j]), term_max[j]);
      if (ds > 0.0) {
        if (finite(l[j])) dual += d[j] * l[j];
        else col_sign.offer(ds / scale, tol_.dual, j, d[j], l[j]);
      } else if (ds < 0.0) {
        if (finite(u[j])) dual += d[j] * u[j];
        else col_sign.offer(-ds / scale, tol_.dual, j, d[j], u[j]);
      }
    }
    rep_.dual_violation = std::max(row_sign.amount, col_sign.amount);
    rep_.dual_objective = dual;
    failIfOver(Check::DualSignRow, row_sign, tol_.dual, true, "y (towards infinite bound)");
    failIfOver(Check::DualSignColumn, col_sign, tol_.dual, false, "d (towards infinite bound)");

    // Weak duality gap: P - D = sum of complementarity terms (>= 0 for min when both feasible).
    if (!primal_ok) return;
    const double p = rep_.primal_objective;
    rep_.relative_gap = std::fabs(p - dual) / (1.0 + std::fabs(p));
    if (rep_.relative_gap > tol_.gap)
      fail(Check::DualityGap, rep_.relative_gap, tol_.gap, -1, 1,
           "primal " + num(p) + " vs dual " + num(dual) + ", relative gap " +
               num(rep_.relative_gap) + " > tol " + num(tol_.gap));
  }

  // ---- infeasible: Farkas ----------------------------------------------------------------
  /// The largest |v_i| of a certificate vector that should have `size` entries: -1 when its
  /// size or an entry is wrong, 0 when it is zero (`empty` fails), both reported.
  double certificateScale(const std::vector<double>& v, int size, const char* name, Check empty) {
    if (!checkSize(v, size, name) || !checkFinite(v, name)) return -1.0;
    double vmax = 0.0;
    for (double x : v) vmax = std::max(vmax, std::fabs(x));
    if (vmax == 0.0) fail(empty, 0.0, 0.0, -1, 1, std::string(name) + " is zero");
    return vmax;
  }

  void checkFarkas() {
    const std::vector<double>& y0 = r_.farkas_row;
    const double ymax = certificateScale(y0, m_, "farkas_row", Check::FarkasEmpty);
    if (ymax == 0.0) rep_.farkas_margin = -core::kInf;
    if (ymax <= 0.0) return;
    const auto& l = model_.colLower();
    const auto& u = model_.colUpper();
    const auto& rl = model_.rowLower();
    const auto& ru = model_.rowUpper();

    // y scaled to ||y||_inf = 1; tiny entries towards an infinite bound are set to zero: the
    // Farkas argument holds for any y, so testing the cleaned y is exact.
    std::vector<double> y(m_);
    double lower = 0.0, s = 0.0;
    Worst row_bad;
    int cleaned = 0;
    for (int i = 0; i < m_; ++i) {
      y[i] = y0[i] / ymax;
      const double b = y[i] > 0.0 ? rl[i] : ru[i];
      if (y[i] == 0.0) continue;
      if (!finite(b)) {
        row_bad.offer(std::fabs(y[i]), tol_.dual, i, y[i], b);
        if (std::fabs(y[i]) <= tol_.dual) ++cleaned;
        y[i] = 0.0;
        continue;
      }
      lower += y[i] * b;
      s += std::fabs(y[i] * b);
    }
    failIfOver(Check::FarkasRowBound, row_bad, tol_.dual, true, "y (towards infinite bound)");
    if (cleaned > 0)
      rep_.notes.push_back(std::to_string(cleaned) +
                           " tiny Farkas entries on infinite row bounds set to zero");

    // z = A^T y; upper(z) = sum_j max(z_j l_j, z_j u_j)
    double upper = 0.0;
    Worst col_bad;
    for (int j = 0; j < n_; ++j) {
      double z = 0.0, zabs = 0.0;
      for (int k = a_.start[j]; k < a_.start[j + 1]; ++k) {
        z += a_.value[k] * y[a_.index[k]];
        zabs += std::fabs(a_.value[k] * y[a_.index[k]]);
      }
      if (z == 0.0) continue;
      const double b = z > 0.0 ? u[j] : l[j];
      if (finite(b)) {
        upper += z * b;
        s += zabs * std::fabs(b);
      } else if (std::fabs(z) <= tol_.dual * zabs) {
        // rounding-level z_j on an infinite bound: treated as zero, reported
        rep_.farkas_dropped = std::max(rep_.farkas_dropped, std::fabs(z) / zabs);
      } else {
        col_bad.offer(std::fabs(z) / zabs, tol_.dual, j, z, b);
      }
    }
    failIfOver(Check::FarkasColumnBound, col_bad, tol_.dual, false, "z = A^T y (towards infinite bound)");
    if (rep_.farkas_dropped > 0.0)
      rep_.notes.push_back("z_j of relative size <= " + num(rep_.farkas_dropped) +
                           " on infinite column bounds treated as zero");

    if (row_bad.count > 0 || col_bad.count > 0) {
      rep_.farkas_margin = -core::kInf;  // lower(y) = -inf or upper(z) = +inf
      return;
    }
    rep_.farkas_margin = (lower - upper) / (1.0 + s);
    if (!(rep_.farkas_margin > tol_.farkas_margin))
      fail(Check::FarkasMargin, rep_.farkas_margin, tol_.farkas_margin, -1, 1,
           "lower(y) = " + num(lower) + " vs upper(A^T y) = " + num(upper) +
               " (||y||_inf = 1), relative margin " + num(rep_.farkas_margin) + " <= tol " +
               num(tol_.farkas_margin));
  }

  // ---- unbounded: feasible x + improving recession direction ----------------------------
  void checkUnbounded() {
    checkPrimal();
    checkRay();
  }

  void checkRay() {
    const std::vector<double>& r0 = r_.primal_ray;
    const double rmax = certificateScale(r0, n_, "primal_ray", Check::RayEmpty);
    if (rmax <= 0.0) return;
    const auto& c = model_.cost();
    const auto& l = model_.colLower();
    const auto& u = model_.colUpper();
    const auto& rl = model_.rowLower();
    const auto& ru = model_.rowUpper();

    // r scaled to ||r||_inf = 1: r_j > 0 needs u_j = +inf, r_j < 0 needs l_j = -inf
    std::vector<double> r(n_);
    Worst col_bad;
    double descent = 0.0, cabs = 0.0;
    for (int j = 0; j < n_; ++j) {
      r[j] = r0[j] / rmax;
      if (r[j] > 0.0 && finite(u[j])) col_bad.offer(r[j], tol_.primal, j, r[j], u[j]);
      if (r[j] < 0.0 && finite(l[j])) col_bad.offer(-r[j], tol_.primal, j, r[j], l[j]);
      descent += sigma_ * c[j] * r[j];
      cabs += std::fabs(c[j] * r[j]);
    }
    failIfOver(Check::RayColumnBound, col_bad, tol_.primal, false, "r");

    // A r: (A r)_i > 0 needs ru_i = +inf, (A r)_i < 0 needs rl_i = -inf;
    // measured as |(A r)_i| / (1 + max_j |A_ij r_j|)
    std::vector<double> ar(m_, 0.0), armax(m_, 0.0);
    for (int j = 0; j < n_; ++j)
      for (int k = a_.start[j]; k < a_.start[j + 1]; ++k) {
        const double t = a_.value[k] * r[j];
        ar[a_.index[k]] += t;
        armax[a_.index[k]] = std::max(armax[a_.index[k]], std::fabs(t));
      }
    Worst row_bad;
    for (int i = 0; i < m_; ++i) {
      const double rel = std::fabs(ar[i]) / (1.0 + armax[i]);
      if (ar[i] > 0.0 && finite(ru[i])) row_bad.offer(rel, tol_.primal, i, ar[i], ru[i]);
      if (ar[i] < 0.0 && finite(rl[i])) row_bad.offer(rel, tol_.primal, i, ar[i], rl[i]);
    }
    failIfOver(Check::RayRowBound, row_bad, tol_.primal, true, "A r");

    // improving: sigma c^T r < -dual * sum_j |c_j r_j|  (strictly negative)
    rep_.ray_descent = cabs > 0.0 ? descent / cabs : 0.0;
    if (!(descent < 0.0 && descent < -tol_.dual * cabs))
      fail(Check::RayDirection, rep_.ray_descent, -tol_.dual, -1, 1,
           std::string("c^T r = ") + num(sigma_ * descent) + " (||r||_inf = 1) is not " +
               (sigma_ > 0 ? "negative" : "positive") + " enough: relative " +
               num(rep_.ray_descent) + ", needs < " + num(-tol_.dual));
  }

  const core::Model& model_;
  const Result& r_;
  const CheckTolerances& tol_;
  const core::SparseMatrix& a_;
  const int m_, n_;
  const double sigma_;
  std::vector<double> activity_;
  CheckReport rep_;
};

}  // namespace

std::string CheckReport::summary() const {
  std::string s(core::toString(status));
  if (ok) {
    s += ": certified";
    switch (status) {
      case core::Status::Optimal:
        s += " (primal viol " + num(primal_violation) + ", dual viol " + num(dual_violation) +
             ", rel gap " + num(relative_gap) + ", P = " + num(primal_objective) +
             ", D = " + num(dual_objective) + ")";
        break;
      case core::Status::Feasible:
        s += " (primal viol " + num(primal_violation) + ")";
        break;
      case core::Status::Infeasible:
        s += " (Farkas margin " + num(farkas_margin) + ")";
        break;
      case core::Status::Unbounded:
      case core::Status::DualInfeasible:
        s += " (primal viol " + num(primal_violation) + ", ray descent " + num(ray_descent) + ")";
        break;
      default:
        s = std::string(core::toString(status)) + ": nothing to check";
        break;
    }
    return s;
  }
  s += ": FAILED " + std::to_string(failures.size()) + " check(s): ";
  for (std::size_t k = 0; k < failures.size(); ++k) s += (k ? "; " : "") + failures[k];
  return s;
}

CheckReport checkResult(const core::Model& model, const Result& result,
                        const CheckTolerances& tolerances) {
  return Checker(model, result, tolerances).run();
}

}  // namespace discern::lp

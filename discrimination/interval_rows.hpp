#pragma once
/// \file interval_rows.hpp
/// Interval bound tightening (FBBT) of a box by linear rows A x <= b: the activity bounds of
/// each row (interval arithmetic over the box) give, per variable k with a_k != 0,
///     a_k x_k <= b - min_{x in box} sum_{l != k} a_l x_l,
/// and a row whose minimum activity exceeds b proves the box (intersected with the rows) empty.
/// Internal to discrimination/ (used by the domain computation and bound_tightening.cpp).
#include "discrimination/inclusion_model.hpp"

namespace discern::discrimination {

struct RowSet {
  Matrix A;  ///< rows x dim
  Vector b;  ///< rows
};

/// Tightens `box` by rows A x <= b, `rounds` times over all rows. Returns false if it proves
/// the set empty (some row's minimum activity > b + tol (1 + |b|)). Bounds move only inward.
bool tightenByRows(const RowSet& rows, Box& box, int rounds, double tol);

/// max over the box of a . x (may be +inf).
double maxActivity(const Eigen::Ref<const Vector>& a, const Box& box);
/// min over the box of a . x (may be -inf).
double minActivity(const Eigen::Ref<const Vector>& a, const Box& box);

}  // namespace discern::discrimination

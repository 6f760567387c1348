#pragma once
/// \file norm.hpp
/// The norms i in {1, 2, inf} of eqs. (2), (3) and (16), and the distances the spatial index
/// needs: point to point, point to box, box to box.
///
/// Every function computes its sum over the dimensions in the same order (k = 0, 1, ...), and a
/// box distance uses per-dimension gaps that are never larger (in floating point) than the
/// corresponding |x_k - y_k| for any y in the box. So boxDistance(x, box) <= distance(x, y) holds
/// exactly in floating point, which is what lets the k-d tree searches return bit-for-bit the
/// brute-force result.
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>

namespace discern::abstraction {

enum class Norm { One, Two, Inf };

std::string_view toString(Norm norm);
/// "1", "2", "inf" (also "one", "two", "infinity"); throws core::InputError otherwise.
Norm parseNorm(std::string_view text);

/// Combines per-dimension absolute differences d_k >= 0 into the norm (same order always).
inline double combine(Norm norm, const double* d, int n) {
  double s = 0.0;
  switch (norm) {
    case Norm::One:
      for (int k = 0; k < n; ++k) s += d[k];
      return s;
    case Norm::Two:
      for (int k = 0; k < n; ++k) s += d[k] * d[k];
      return std::sqrt(s);
    case Norm::Inf:
      for (int k = 0; k < n; ++k) s = std::max(s, d[k]);
      return s;
  }
  return s;
}

/// ||a - b||_i.
inline double distance(Norm norm, const double* a, const double* b, int n) {
  double s = 0.0;
  switch (norm) {
    case Norm::One:
      for (int k = 0; k < n; ++k) s += std::abs(a[k] - b[k]);
      return s;
    case Norm::Two:
      for (int k = 0; k < n; ++k) {
        const double d = std::abs(a[k] - b[k]);
        s += d * d;
      }
      return std::sqrt(s);
    case Norm::Inf:
      for (int k = 0; k < n; ++k) s = std::max(s, std::abs(a[k] - b[k]));
      return s;
  }
  return s;
}

/// Gap between a coordinate x and an interval [lo, hi]: 0 inside, else the distance to the
/// nearer end. For y in [lo, hi], gap <= |x - y| also in floating point (rounding is monotone).
inline double gap(double x, double lo, double hi) {
  if (x < lo) return lo - x;
  if (x > hi) return x - hi;
  return 0.0;
}

/// Gap between the intervals [lo1, hi1] and [lo2, hi2].
inline double gap(double lo1, double hi1, double lo2, double hi2) {
  if (hi1 < lo2) return lo2 - hi1;
  if (hi2 < lo1) return lo1 - hi2;
  return 0.0;
}

/// min over y in the box [lo, hi] of ||x - y||_i (a lower bound on the distance to any point in it).
inline double boxDistance(Norm norm, const double* x, const double* lo, const double* hi, int n) {
  double s = 0.0;
  switch (norm) {
    case Norm::One:
      for (int k = 0; k < n; ++k) s += gap(x[k], lo[k], hi[k]);
      return s;
    case Norm::Two:
      for (int k = 0; k < n; ++k) {
        const double d = gap(x[k], lo[k], hi[k]);
        s += d * d;
      }
      return std::sqrt(s);
    case Norm::Inf:
      for (int k = 0; k < n; ++k) s = std::max(s, gap(x[k], lo[k], hi[k]));
      return s;
  }
  return s;
}

/// Factor c with ||x||_2-Lipschitz constant <= c * (constant in `norm`) (docs/paper-reading.md,
/// Prop. 2): |f(x)-f(y)| <= L ||x-y||_i <= L c ||x-y||_2 with c = 1 for i = inf, 2 and
/// c = sqrt(n) for i = 1.
inline double toTwoNormFactor(Norm norm, int n) {
  return norm == Norm::One ? std::sqrt(static_cast<double>(n)) : 1.0;
}

}  // namespace discern::abstraction

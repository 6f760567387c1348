#pragma once
/// \file sample_set.hpp
/// `SampleSet`: the data set D = {(q_j, p_j)} of Section II-B with per-point noise bounds
/// eps_q,j (on the input, in the norm used) and eps_p,j (on the output). After Algorithm 1 each
/// merged point carries its own bounds (eq. (16); docs/paper-reading.md, (16)), so they are stored
/// per point.
///
/// \code
///   SampleSet s(2);                       // q in R^2
///   s.add({0.0, 1.0}, 0.5);               // eps_q = eps_p = 0
///   s.add({1.0, 1.0}, 0.7, 0.01, 0.02);   // with noise bounds
///   const double* q = s.q(1);             // s.p(1), s.epsQ(1), s.epsP(1)
/// \endcode
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace discern::abstraction {

class SampleSet {
 public:
  explicit SampleSet(int dim = 0) : dim_(dim) {}

  /// Appends a point. Throws core::InputError on a size mismatch, a non-finite value or a
  /// negative noise bound.
  void add(std::span<const double> q, double p, double eps_q = 0.0, double eps_p = 0.0);
  void add(std::initializer_list<double> q, double p, double eps_q = 0.0, double eps_p = 0.0) {
    add(std::span<const double>(q.begin(), q.size()), p, eps_q, eps_p);
  }
  void reserve(std::size_t count);

  int dim() const { return dim_; }
  std::size_t size() const { return p_.size(); }
  bool empty() const { return p_.empty(); }

  const double* q(std::size_t j) const { return q_.data() + j * static_cast<std::size_t>(dim_); }
  double p(std::size_t j) const { return p_[j]; }
  double epsQ(std::size_t j) const { return eps_q_[j]; }
  double epsP(std::size_t j) const { return eps_p_[j]; }

  /// All inputs, row-major (size() x dim()).
  const std::vector<double>& inputs() const { return q_; }
  const std::vector<double>& outputs() const { return p_; }
  const std::vector<double>& epsQ() const { return eps_q_; }
  const std::vector<double>& epsP() const { return eps_p_; }

  /// Column names (kept from the CSV; "q0", "q1", ... and "p" when not given).
  std::vector<std::string> input_names;
  std::string output_name = "p";

  /// Smallest and largest output, and the per-input data range (empty set: zeros).
  double minOutput() const;
  double maxOutput() const;
  void inputRange(std::vector<double>& lo, std::vector<double>& hi) const;

 private:
  int dim_ = 0;
  std::vector<double> q_, p_, eps_q_, eps_p_;
};

}  // namespace discern::abstraction

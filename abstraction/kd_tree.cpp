#include "abstraction/kd_tree.hpp"

#include <algorithm>
#include <numeric>

namespace discern::abstraction {

KdTree::KdTree(const double* points, std::size_t count, int dim, int leaf_size) : dim_(dim) {
  order_.resize(count);
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  // Build on the original points through the permutation, then copy them in tree order.
  points_.assign(points, points + count * static_cast<std::size_t>(dim));
  nodes_.reserve(count / std::max(1, leaf_size) * 2 + 2);
  if (count > 0) build(0, count, std::max(1, leaf_size));
  std::vector<double> permuted(points_.size());
  for (std::size_t i = 0; i < count; ++i)
    std::copy_n(points + order_[i] * dim, dim, permuted.data() + i * dim);
  points_.swap(permuted);
}

int KdTree::build(std::size_t begin, std::size_t end, int leaf_size) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{begin, end, -1, -1});
  box_lo_.resize(box_lo_.size() + dim_);
  box_hi_.resize(box_hi_.size() + dim_);
  // points_ still holds the original (unpermuted) points here.
  auto coord = [&](std::size_t orig, int k) { return points_[orig * dim_ + k]; };
  double* lo = box_lo_.data() + static_cast<std::size_t>(id) * dim_;
  double* hi = box_hi_.data() + static_cast<std::size_t>(id) * dim_;
  for (int k = 0; k < dim_; ++k) lo[k] = hi[k] = coord(order_[begin], k);
  for (std::size_t i = begin + 1; i < end; ++i)
    for (int k = 0; k < dim_; ++k) {
      lo[k] = std::min(lo[k], coord(order_[i], k));
      hi[k] = std::max(hi[k], coord(order_[i], k));
    }
  if (end - begin <= static_cast<std::size_t>(leaf_size)) return id;
  int split = 0;
  for (int k = 1; k < dim_; ++k)
    if (hi[k] - lo[k] > hi[split] - lo[split]) split = k;
  if (!(hi[split] > lo[split])) return id;  // all points equal: keep as a leaf
  const std::size_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::size_t a, std::size_t b) { return coord(a, split) < coord(b, split); });
  const int left = build(begin, mid, leaf_size);
  const int right = build(mid, end, leaf_size);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

std::vector<double> KdTree::nodeMinimum(std::span<const double> v) const {
  std::vector<double> out(nodes_.size());
  for (int id = static_cast<int>(nodes_.size()) - 1; id >= 0; --id) {
    const Node& nd = nodes_[id];
    if (nd.leaf()) {
      double m = v[nd.begin];
      for (std::size_t i = nd.begin + 1; i < nd.end; ++i) m = std::min(m, v[i]);
      out[id] = m;
    } else {
      out[id] = std::min(out[nd.left], out[nd.right]);
    }
  }
  return out;
}

std::vector<double> KdTree::nodeMaximum(std::span<const double> v) const {
  std::vector<double> out(nodes_.size());
  for (int id = static_cast<int>(nodes_.size()) - 1; id >= 0; --id) {
    const Node& nd = nodes_[id];
    if (nd.leaf()) {
      double m = v[nd.begin];
      for (std::size_t i = nd.begin + 1; i < nd.end; ++i) m = std::max(m, v[i]);
      out[id] = m;
    } else {
      out[id] = std::max(out[nd.left], out[nd.right]);
    }
  }
  return out;
}

}  // namespace discern::abstraction
